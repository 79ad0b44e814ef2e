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
#![deny(missing_docs)]

mod graph;

pub use graph::{Csr, Geometry, Graph, GraphError, NONE};
