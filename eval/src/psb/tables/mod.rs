//! CSV and Markdown writers of the benchmark's tables. Every function
//! returns the text (deterministic: fixed decimals, fixed row order); the
//! caller writes it to a file. Each costs time linear in its rows and
//! never fails; NaN figures print as empty cells.
//!
//! CSV numbers have 6 decimals, Markdown ones 3 (percentages 1); an
//! undefined value (the Cut Discrepancy of None) is an empty CSV field and
//! `–` in Markdown.
//!
//! The segmentation tables (`segmentation.csv`, `segmentation.md`,
//! `topo_spread.csv`, `timing.csv`) are written by `segmentation.rs`, the
//! skeleton tables (`table6_1.csv` … `table4_1.csv`, `loops.csv`,
//! `skeleton.md`) by `skeleton.rs`; this file holds their shared cell
//! formatting and [`markdown_table`].

mod segmentation;
mod skeleton;

pub use segmentation::{
    all_table, median, segmentation_csv, segmentation_md, spread_csv, std_dev, timing_csv,
    MethodRow, PEERS, SEGMENTATION_HEADER,
};
pub use skeleton::{
    loops_csv, parts_csv, pct, skeleton_md, table4_1_csv, table6_1_csv, LoopsSummary,
};

use std::fmt::Write;

/// `x` with `prec` decimals, or `""` for NaN.
pub(crate) fn num(x: f64, prec: usize) -> String {
    if x.is_nan() {
        String::new()
    } else {
        format!("{x:.prec$}")
    }
}

/// `x` with `prec` decimals ([`num`]), or `missing` when `None`.
pub(crate) fn opt(x: Option<f64>, prec: usize, missing: &str) -> String {
    x.map_or_else(|| missing.to_string(), |v| num(v, prec))
}

/// A Markdown table: header row, separator (numbers right-aligned: every
/// column but the first), then the rows.
///
/// ```
/// let t = bfg_eval::psb::tables::markdown_table(&["a", "b"], &[vec!["x".into(), "1".into()]]);
/// assert_eq!(t, "| a | b |\n|---|---:|\n| x | 1 |\n");
/// ```
pub fn markdown_table(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "| {} |", header.join(" | "));
    let seps: Vec<&str> = (0..header.len())
        .map(|i| if i == 0 { "---" } else { "---:" })
        .collect();
    let _ = writeln!(s, "|{}|", seps.join("|"));
    for r in rows {
        let _ = writeln!(s, "| {} |", r.join(" | "));
    }
    s
}
