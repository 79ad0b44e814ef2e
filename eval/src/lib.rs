//! Benchmarks of [`bfg`]: everything that scores the library rather than
//! serves its users.
//!
//! - [`metrics`]: the Princeton benchmark's segmentation metrics (Cut
//!   Discrepancy, Hamming, Rand index, GCE/LCE) of one mesh.
//! - [`aggregation`]: the rule that turns per-mesh figures into class means
//!   and `ALL` (the benchmark's: the mean of the class means).
//! - [`inside`]: the exact inside test of closed meshes that scores
//!   curve-skeletons (Table 6.1).
//! - [`psb`]: the Princeton segmentation benchmark run of the dissertation's
//!   Chapter 6 (`bfg psb-bench`): data layout, variants, tables, skeleton
//!   measures, gallery.
//! - [`align_bench`]: the alignment benchmark of the dissertation's
//!   Chapter 7 (`bfg align-bench`): protocol, cases, methods, tables,
//!   performance curves.
//! - [`network_bench`]: the network benchmark (`bfg network-bench`): BFG
//!   summaries of networks against ground truth and random Voronoi cells.
//! - [`charts`]: dependency-free SVG bar and line charts.
//! - [`data`]: where benchmark data is found.
#![deny(missing_docs)]

pub mod aggregation;
pub mod align_bench;
pub mod charts;
pub mod data;
pub mod inside;
pub mod metrics;
pub mod network_bench;
pub mod psb;
