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
//! `skeleton.md`) by `skeleton.rs`; `format.rs` holds their shared cell
//! formatting and [`markdown_table`].

mod format;
mod segmentation;
mod skeleton;

pub use format::markdown_table;

pub use segmentation::{
    all_table, median, segmentation_csv, segmentation_md, spread_csv, std_dev, timing_csv,
    MethodRow, PEERS, SEGMENTATION_HEADER,
};
pub use skeleton::{loops_csv, parts_csv, pct, skeleton_md, table4_1_csv, table6_1_csv};
