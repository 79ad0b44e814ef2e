//! # bfg-petgraph — run [`bfg`] on petgraph graphs, get BFGs back as petgraph graphs
//!
//! **In:** [`PetGraph`] wraps a borrowed petgraph graph and implements
//! [`bfg::Graph`], so [`bfg::auto_bfg`], [`bfg::topo_bfg`], [`bfg::Bfg::new`],
//! [`bfg::segment`] … take it directly. **Out:** [`bfg_to_petgraph`] and
//! [`skeleton_to_petgraph`] turn a [`bfg::Bfg`] or a [`bfg::Skeleton`] into a
//! petgraph [`UnGraph`](petgraph::graph::UnGraph) for petgraph's own algorithms.
//!
//! ## Design
//!
//! The wrapper converts the graph **once**, at construction, into a
//! [`bfg::Csr`] it keeps, and its [`bfg::Graph::as_csr`] returns it, so the
//! algorithms skip their own conversion and never touch petgraph's adjacency
//! lists again. That costs O(V + E) time and `8 (V + 1) + 8 E` bytes for the
//! CSR, paid once however many analyses run on the wrapper. It is a wrapper
//! type, not a blanket implementation over petgraph's visit traits, because
//! the three graph families disagree on what a vertex id is (see the table),
//! and each rule has to be chosen and documented, not inferred.
//!
//! The wrapper borrows the graph for its whole life: the vertex ids are a
//! snapshot of the graph at construction, and the borrow stops the graph from
//! changing under them (a `GraphMap` renumbers on `remove_node`).
//!
//! ## Supported petgraph types
//!
//! | petgraph type | constructor | vertex id of a node | `vertex_count()` | index holes | direction |
//! |---|---|---|---|---|---|
//! | [`Graph<N, E, Ty, Ix>`](petgraph::graph::Graph) (`UnGraph`, `DiGraph`) | [`PetGraph::from_graph`] | `NodeIndex::index()` | `node_count()` | none (indices are always `0..n`) | symmetrised |
//! | [`StableGraph<N, E, Ty, Ix>`](petgraph::stable_graph::StableGraph) (`StableUnGraph`, `StableDiGraph`) | [`PetGraph::from_stable_graph`] | `NodeIndex::index()` | `node_bound()`: 1 + the highest live index | each hole below the bound is an **isolated vertex** | symmetrised |
//! | [`GraphMap<N, E, Ty, S>`](petgraph::graphmap::GraphMap) (`UnGraphMap`, `DiGraphMap`) | [`PetGraph::from_graphmap`] | position in `nodes()` order (= `NodeIndexable::to_index`) | `node_count()` | none (ids are dense `0..n` whatever the keys) | symmetrised |
//! | `MatrixGraph`, `csr::Csr`, `adj::List`, filtered / reversed views | not supported | — | — | — | — |
//!
//! On every type: edge weights and node weights are ignored; self-loops are
//! dropped; parallel edges count once; a **directed** graph is treated as its
//! undirected closure (an arc `u → v` makes each a neighbour of the other),
//! since the BFG is defined on undirected graphs. [`PetGraph::node_of`] and
//! [`PetGraph::id_of`] convert between vertex ids and petgraph nodes on each
//! type.
//!
//! A hole of a `StableGraph` becomes a vertex without neighbours: it gets its
//! own one-vertex component, hence a [`Lone`](bfg::FrontKind::Lone) front in
//! the BFG (filter fronts with [`PetGraph::node_of`] if that matters). A
//! [`bfg::Geometry`] for [`bfg::auto_bfg`] is indexed by vertex id, so for a
//! `StableGraph` it needs `node_bound()` entries (any position will do for a
//! hole).
//!
//! ## Example
//!
//! ```
//! use bfg::{auto_bfg, topo_bfg, FrontKind, SeedOptions};
//! use bfg_petgraph::{bfg_to_petgraph, PetGraph};
//! use petgraph::graph::UnGraph;
//!
//! // A "T": a bar 0 – 1 – … – 6 along x and a stem 7 – 8 – 9 below vertex 3.
//! //   0 ─ 1 ─ 2 ─ 3 ─ 4 ─ 5 ─ 6
//! //               │
//! //               7 ─ 8 ─ 9
//! let mut g = UnGraph::<[f64; 3], ()>::new_undirected();
//! for i in 0..7 {
//!     g.add_node([i as f64, 0.0, 0.0]);
//! }
//! for i in 1..=3 {
//!     g.add_node([3.0, -(i as f64), 0.0]);
//! }
//! g.extend_with_edges([(0, 1), (1, 2), (2, 3), (3, 4), (4, 5), (5, 6), (3, 7), (7, 8), (8, 9)]);
//!
//! let pg = PetGraph::from_graph(&g);
//! // Vertex ids are node indices, so the node weights are the geometry.
//! let pos: Vec<[f64; 3]> = g.node_weights().copied().collect();
//! let a = auto_bfg(&pg, &pos, &SeedOptions::default());
//! let [_lone, caps, _pipes, junctions] = a.bfg.kind_counts();
//! assert_eq!((caps, junctions), (3, 1)); // three arm ends and the middle
//!
//! let t = topo_bfg(&pg, 7, &SeedOptions::default());
//! assert_eq!(t.bfg.kind_counts()[1], 3);
//!
//! // Back to petgraph: one node per front, node index = front id.
//! let fronts = bfg_to_petgraph(&a.bfg);
//! assert_eq!(fronts.node_count(), a.bfg.front_count());
//! let junction = fronts.node_weights().filter(|n| n.kind == FrontKind::Junction).count();
//! assert_eq!(junction, 1);
//! ```
#![deny(missing_docs)]

mod export;
mod wrap;

pub use export::{bfg_to_petgraph, skeleton_to_petgraph, FrontNode, SkeletonNode};
pub use wrap::PetGraph;
