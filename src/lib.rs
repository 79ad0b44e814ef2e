//! # bfg — breadth-first graphs
//!
//! The breadth-first graph (BFG) of B. D. O'Gwynn's dissertation *A Topological
//! Approach to Shape Analysis and Alignment*: a multi-seed breadth-first
//! traversal whose level sets, split into connected components (*fronts*),
//! become the vertices of a new graph. Distilled, its caps, pipes and junctions
//! give a segmentation and a curve-skeleton for the price of two traversals.
//!
//! Everything here is generic over the small [`Graph`] trait (dense `usize`
//! ids, `neighbors(v)`); positions come separately through [`Geometry`], and
//! only AutoBFG's primer seed and the skeleton embedding read them.
//!
//! Data flows one way: graph → [`Bfg`] → [`Bfg::distill`] → [`segment`]
//! (literally, or re-cut by front sizes: [`SegmentMethod`]) / [`Skeleton`];
//! [`auto_bfg`] and [`topo_bfg`] run the first steps.
//!
//! ```
//! use bfg::{auto_bfg, segment, Csr, SeedOptions, SegmentMethod, Skeleton, SkeletonOptions};
//! // A "T": a bar 0..=6 along x with a stem 7..=9 hanging from vertex 3.
//! let mut edges: Vec<(usize, usize)> = (0..6).map(|i| (i, i + 1)).collect();
//! edges.extend([(3, 7), (7, 8), (8, 9)]);
//! let g = Csr::from_edges(10, edges).unwrap();
//! let mut pos: Vec<[f64; 3]> = (0..7).map(|i| [i as f64, 0.0, 0.0]).collect();
//! pos.extend((1..=3).map(|i| [3.0, -(i as f64), 0.0]));
//!
//! let a = auto_bfg(&g, &pos, &SeedOptions::default());
//! let [_lone, caps, _pipes, junctions] = a.bfg.kind_counts();
//! assert_eq!((caps, junctions), (3, 1));
//! let seg = segment(&g, &a.bfg, &SegmentMethod::Literal);
//! assert_eq!(seg.segment_count(), 4); // three arms and the junction
//! let sk = Skeleton::new(&a.bfg, &pos, &SkeletonOptions::default());
//! assert_eq!(sk.loops(), 0);
//! ```
#![deny(missing_docs)]

mod bfg;
mod bfs;
mod components;
mod dijkstra;
mod distill;
mod graph;
mod grouping;
mod junction_regions;
mod levels;
mod persistence;
mod rng;
mod seeding;
mod segment;
mod skeleton;
mod union_find;
pub mod vec3;

pub use crate::bfg::{Bfg, BfgError, FrontGraph, FrontKind};
pub use bfs::bfs_levels;
pub use components::Components;
pub use distill::{DistillRule, Distilled, RoundTrace};
pub use graph::{Csr, Geometry, Graph, GraphError, NONE};
pub use levels::LevelRule;
pub use rng::SplitMix64;
pub use seeding::{auto_bfg, topo_bfg, Analysis, CapRule, ComponentRun, SeedOptions, TipRule};
pub use segment::{
    segment, segment_with_geometry, FrontMeasure, PartKind, RefineOptions, SegmentMethod,
    Segmentation, WindowScale,
};
pub use skeleton::{Bridge, NodePosition, Skeleton, SkeletonOptions};
pub use union_find::UnionFind;

/// The README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
