//! # bfg-network — networks in, BFG summaries out
//!
//! Readers and writers for the formats networks come in (GraphML, edge
//! lists, Matrix Market) and the *summary* of a network by its distilled
//! breadth-first graph: the quotient graph whose nodes are fronts, literal
//! segments or cluster sites (SPEC §8, the dissertation's Section 8.2),
//! with per-vertex labels and diagnostics that say whether the summary
//! means anything for the network (docs/networks.md).
//!
//! ```
//! use bfg_network::{read_edge_list_str, summarise, SiteRule, SummaryOptions};
//! // Two triangles joined by a path: 0-1-2-0, 2-3-4, 4-5-6-4.
//! let t = "0 1\n1 2\n2 0\n2 3\n3 4\n4 5\n5 6\n6 4\n";
//! let net = read_edge_list_str(t, &Default::default()).unwrap();
//! let s = summarise(net.graph(), &SummaryOptions::default());
//! assert_eq!(s.labels.front.len(), 7);
//! assert!(s.diagnostics.bfs_depth >= 1);
//! ```
#![deny(missing_docs)]

mod edgelist;
mod error;
mod export;
mod graphml;
mod mtx;
mod network;
mod quality;
mod read;
mod summary;
mod svg;

pub use edgelist::{read_edge_list_str, EdgeListOptions, IdMode};
pub use error::ReadError;
pub use export::{labelled_network, quotient_network};
pub use graphml::{read_graphml_bytes, write_graphml};
pub use mtx::read_matrix_market_str;
pub use network::{AttrType, AttrValue, Attribute, Ids, Network};
pub use quality::modularity;
pub use read::{read_graphml, read_network, Format};
pub use summary::{
    summarise, sweep, Diagnostics, Labels, Quotient, SiteMethod, SiteRule, Summary, SummaryOptions,
    SweepRow, SMALL_WORLD_SHARE,
};
pub use svg::summary_svg;
