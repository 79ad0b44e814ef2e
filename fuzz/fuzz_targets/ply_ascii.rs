//! ASCII PLY reader: the input is the body of one of the header templates
//! (with drawn, sometimes absurd, counts), or with the first byte odd and
//! above 200, the whole file. Never a panic; accepted meshes pass
//! `check_mesh`.
#![no_main]
use bfg_fuzz::{header_count, ply_file, Draw};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut d = Draw::new(data);
    let sel = d.u8();
    let file = if sel > 200 && sel % 2 == 1 {
        d.rest().to_vec()
    } else {
        let (nv, nf) = (header_count(&mut d), header_count(&mut d));
        ply_file(usize::from(sel), "ascii", nv, nf, d.rest())
    };
    if let Ok(m) = bfg_mesh::read::read_ply(&file[..]) {
        bfg_fuzz::check_mesh(&m);
    }
});
