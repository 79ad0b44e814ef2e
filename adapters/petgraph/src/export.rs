//! BFGs and skeletons as petgraph graphs.

use bfg::{Bfg, FrontKind, Skeleton};
use petgraph::graph::{NodeIndex, UnGraph};

/// Node weight of [`bfg_to_petgraph`]: one front of a BFG.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FrontNode {
    /// The front's BFS level ([`Bfg::front_level`]).
    pub level: u32,
    /// Lone, cap, pipe or junction ([`Bfg::kind`]).
    pub kind: FrontKind,
    /// Number of graph vertices in the front, core and absorbed
    /// ([`Bfg::vert_len`]).
    pub size: usize,
}

/// The BFG as a petgraph graph: node `f` (index `f`) is front `f`, one
/// undirected edge per [`Bfg::edges`] entry, in the same order (edge index
/// `i` is `bfg.edges()[i]`).
///
/// Cost: O(F + E_bfg) time and memory.
///
/// ```
/// use bfg::{Bfg, Csr, FrontKind};
/// use bfg_petgraph::bfg_to_petgraph;
/// // The path 0 – 1 – 2 – 3 – 4 seeded at 2: fronts {2}, {1}, {3}, {0}, {4}.
/// let g = Csr::from_edges(5, [(0, 1), (1, 2), (2, 3), (3, 4)]).unwrap();
/// let b = Bfg::new(&g, &[2]).unwrap();
/// let p = bfg_to_petgraph(&b);
/// assert_eq!((p.node_count(), p.edge_count()), (5, 4));
/// assert_eq!(p[petgraph::graph::NodeIndex::new(3)].kind, FrontKind::Cap);
/// assert_eq!(p[petgraph::graph::NodeIndex::new(3)].level, 2);
/// ```
pub fn bfg_to_petgraph(bfg: &Bfg) -> UnGraph<FrontNode, ()> {
    let mut g = UnGraph::with_capacity(bfg.front_count(), bfg.edges().len());
    for f in 0..bfg.front_count() {
        g.add_node(FrontNode {
            level: bfg.front_level(f),
            kind: bfg.kind(f),
            size: bfg.vert_len(f),
        });
    }
    for &[a, b] in bfg.edges() {
        g.add_edge(NodeIndex::new(a as usize), NodeIndex::new(b as usize), ());
    }
    g
}

/// Node weight of [`skeleton_to_petgraph`]: one skeleton node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SkeletonNode {
    /// Position (smoothed), from [`Skeleton::positions`].
    pub position: [f64; 3],
    /// Kind of the node's front, from [`Skeleton::kinds`].
    pub kind: FrontKind,
    /// Rough tube radius, from [`Skeleton::radii`].
    pub radius: f64,
}

/// The skeleton as a petgraph graph: node `i` is skeleton node `i`, and edge
/// `i` is `skeleton.edges()[i]` weighted by its Euclidean length, so petgraph's
/// shortest-path algorithms measure along the skeleton.
///
/// Cost: O(nodes + edges) time and memory.
///
/// # Panics
/// When an edge of `skeleton` names a node beyond its positions (a
/// hand-built, inconsistent `Skeleton`).
///
/// ```
/// use bfg::{Bfg, Csr, Skeleton, SkeletonOptions};
/// use bfg_petgraph::skeleton_to_petgraph;
/// let g = Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
/// let pos = vec![[0.0, 0.0, 0.0], [3.0, 4.0, 0.0], [3.0, 4.0, 1.0]];
/// // No smoothing, so the nodes sit on the vertices.
/// let opts = SkeletonOptions { iterations: 0, ..SkeletonOptions::default() };
/// let s = Skeleton::new(&Bfg::new(&g, &[0]).unwrap(), &pos, &opts);
/// let p = skeleton_to_petgraph(&s);
/// use petgraph::graph::NodeIndex;
/// let d = petgraph::algo::dijkstra(&p, NodeIndex::new(0), None, |e| *e.weight());
/// assert_eq!(d[&NodeIndex::new(2)], 6.0); // 5 + 1
/// ```
pub fn skeleton_to_petgraph(skeleton: &Skeleton) -> UnGraph<SkeletonNode, f64> {
    let n = skeleton.node_count();
    let mut g = UnGraph::with_capacity(n, skeleton.edges().len());
    for i in 0..n {
        g.add_node(SkeletonNode {
            position: skeleton.positions()[i],
            kind: skeleton.kinds()[i],
            radius: skeleton.radii()[i],
        });
    }
    for &[a, b] in skeleton.edges() {
        let (pa, pb) = (
            skeleton.positions()[a as usize],
            skeleton.positions()[b as usize],
        );
        let len =
            ((pa[0] - pb[0]).powi(2) + (pa[1] - pb[1]).powi(2) + (pa[2] - pb[2]).powi(2)).sqrt();
        g.add_edge(NodeIndex::new(a as usize), NodeIndex::new(b as usize), len);
    }
    g
}
