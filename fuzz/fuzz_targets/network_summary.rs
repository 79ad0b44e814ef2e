//! Network summaries on arbitrary graphs (multi-edges, self-loops, isolated
//! vertices, many components) with drawn options: `check_summary`.
#![no_main]
use bfg_fuzz::{check_summary, Draw};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut d = Draw::new(data);
    let n = usize::from(d.u8()) + 1;
    let m = d.below(4 * n + 1);
    let edges: Vec<(usize, usize)> = (0..m).map(|_| (d.below(n), d.below(n))).collect();
    let g = bfg::Csr::from_edges(n, edges).unwrap();
    check_summary(&g, &mut d);
});
