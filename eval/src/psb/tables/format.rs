//! The cell formatting shared by the table writers: numbers with fixed
//! decimals ([`num`], [`opt`]; NaN an empty cell, `None` a given placeholder)
//! and [`markdown_table`]. Linear in the output, never fails.

use std::fmt::Write;

/// `x` with `prec` decimals, or `""` for NaN.
pub(super) fn num(x: f64, prec: usize) -> String {
    if x.is_nan() {
        String::new()
    } else {
        format!("{x:.prec$}")
    }
}

/// `x` with `prec` decimals ([`num`]), or `missing` when `None`.
pub(super) fn opt(x: Option<f64>, prec: usize, missing: &str) -> String {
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
