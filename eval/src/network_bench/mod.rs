//! The network benchmark (`bfg network-bench`; docs/networks.md#benchmark):
//! for every network file in a folder, the BFG summary at each granularity
//! and site setting, its modularity, NMI/ARI against ground truth where a
//! `NAME.labels.csv` exists, the random-Voronoi baseline at the same number
//! of clusters, and the time of the summary; CSV and Markdown out.

mod run;
mod scores;

pub use run::{
    locate_networks, measure, network_files, run, BenchRow, NetworkResult, NETWORKS_ENV,
};
pub use scores::{ari, nmi, voronoi};
