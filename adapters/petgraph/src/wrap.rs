//! The [`PetGraph`] wrapper: a petgraph graph seen as a [`bfg::Graph`].

use std::hash::BuildHasher;

use bfg::{Csr, Graph as BfgGraph};
use petgraph::graph::{EdgeIndex, Graph, IndexType, NodeIndex};
use petgraph::graphmap::{GraphMap, NodeTrait};
use petgraph::stable_graph::StableGraph;
use petgraph::visit::{EdgeIndexable, NodeIndexable};
use petgraph::EdgeType;

/// A borrowed petgraph graph converted once into a [`bfg::Csr`], usable
/// wherever `bfg` asks for a [`bfg::Graph`].
///
/// Build it with [`PetGraph::from_graph`], [`PetGraph::from_stable_graph`]
/// or [`PetGraph::from_graphmap`]; the crate docs tabulate how each maps
/// nodes to vertex ids. Directed graphs are symmetrised, self-loops dropped
/// and parallel edges merged. [`bfg::Graph::as_csr`] returns the stored CSR,
/// so the algorithms do no conversion of their own.
///
/// The borrow keeps the graph unchanged while the wrapper (and its ids)
/// lives.
#[derive(Clone, Debug)]
pub struct PetGraph<'a, G> {
    graph: &'a G,
    csr: Csr,
}

/// The CSR of `n` vertices and the given edges; every endpoint is `< n` by
/// construction, so the only failure is a graph too large for `u32` ids.
fn csr_of(n: usize, edges: impl Iterator<Item = (usize, usize)> + Clone) -> Csr {
    match Csr::from_edges(n, edges) {
        Ok(csr) => csr,
        Err(e) => panic!("bfg-petgraph: cannot convert the graph: {e}"),
    }
}

impl<'a, G> PetGraph<'a, G> {
    /// The wrapped petgraph graph (for its weights).
    pub fn graph(&self) -> &'a G {
        self.graph
    }

    /// The CSR the wrapper built: vertex ids as in the crate-level table.
    pub fn csr(&self) -> &Csr {
        &self.csr
    }

    /// Gives up the borrow and keeps only the CSR.
    pub fn into_csr(self) -> Csr {
        self.csr
    }
}

impl<G> BfgGraph for PetGraph<'_, G> {
    fn vertex_count(&self) -> usize {
        self.csr.vertex_count()
    }
    fn neighbors(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
        self.csr.neighbors_slice(v).iter().map(|&w| w as usize)
    }
    fn as_csr(&self) -> Option<&Csr> {
        Some(&self.csr)
    }
}

impl<'a, N, E, Ty: EdgeType, Ix: IndexType> PetGraph<'a, Graph<N, E, Ty, Ix>> {
    /// Wraps a [`Graph`] (also `UnGraph`, `DiGraph`): vertex `i` is the node
    /// with `NodeIndex::index() == i`, and `vertex_count() == node_count()`.
    /// Arcs of a directed graph become undirected edges.
    ///
    /// Cost: O(V + E) time, one pass over the edges twice; the CSR holds
    /// `8 (V + 1) + 8 E` bytes.
    ///
    /// # Panics
    /// When the graph has `u32::MAX` nodes or more.
    ///
    /// ```
    /// use bfg::Graph;
    /// use petgraph::graph::DiGraph;
    /// // 0 → 1 → 2 and a self-loop on 2: the path 0 – 1 – 2.
    /// let g = DiGraph::<(), ()>::from_edges([(0, 1), (1, 2), (2, 2)]);
    /// let pg = bfg_petgraph::PetGraph::from_graph(&g);
    /// assert_eq!(pg.vertex_count(), 3);
    /// assert_eq!(pg.neighbors(1).collect::<Vec<_>>(), vec![0, 2]);
    /// assert_eq!(pg.neighbors(2).collect::<Vec<_>>(), vec![1]);
    /// ```
    pub fn from_graph(graph: &'a Graph<N, E, Ty, Ix>) -> Self {
        let edges = graph
            .raw_edges()
            .iter()
            .map(|e| (e.source().index(), e.target().index()));
        PetGraph {
            graph,
            csr: csr_of(graph.node_count(), edges),
        }
    }

    /// The node of vertex `id`, or `None` when `id >= vertex_count()`.
    /// Cost: O(1).
    pub fn node_of(&self, id: usize) -> Option<NodeIndex<Ix>> {
        (id < self.graph.node_count()).then(|| NodeIndex::new(id))
    }

    /// The vertex id of `node` (its index), or `None` when it is not a node
    /// of the graph. Cost: O(1).
    pub fn id_of(&self, node: NodeIndex<Ix>) -> Option<usize> {
        (node.index() < self.graph.node_count()).then(|| node.index())
    }
}

impl<'a, N, E, Ty: EdgeType, Ix: IndexType> PetGraph<'a, StableGraph<N, E, Ty, Ix>> {
    /// Wraps a [`StableGraph`] (also `StableUnGraph`, `StableDiGraph`):
    /// vertex `i` is the node with `NodeIndex::index() == i`, and
    /// `vertex_count() == node_bound()` (1 + the highest live index, not
    /// `node_count()`). Every removed index below the bound is a vertex
    /// without neighbours; removed indices above the highest live one are
    /// not vertices. Arcs of a directed graph become undirected edges.
    ///
    /// Cost: O(V + E) time over `node_bound()` vertices and `edge_bound()`
    /// edge slots; the CSR holds
    /// `8 (node_bound() + 1) + 8 E` bytes.
    ///
    /// # Panics
    /// When `node_bound() >= u32::MAX`.
    ///
    /// ```
    /// use bfg::Graph;
    /// use petgraph::stable_graph::StableUnGraph;
    /// // 0 – 1 – 2 – 3, then node 1 is removed: a hole at index 1.
    /// let mut g = StableUnGraph::<(), ()>::from_edges([(0, 1), (1, 2), (2, 3)]);
    /// g.remove_node(1.into());
    /// let pg = bfg_petgraph::PetGraph::from_stable_graph(&g);
    /// assert_eq!(pg.vertex_count(), 4); // node_bound, not node_count (3)
    /// assert_eq!(pg.neighbors(1).count(), 0); // the hole is isolated
    /// assert_eq!(pg.neighbors(2).collect::<Vec<_>>(), vec![3]);
    /// assert_eq!(pg.node_of(1), None);
    /// ```
    pub fn from_stable_graph(graph: &'a StableGraph<N, E, Ty, Ix>) -> Self {
        // Edge indices have holes too; `edge_endpoints` skips them.
        let edges = (0..graph.edge_bound()).filter_map(|i| {
            let (a, b) = graph.edge_endpoints(EdgeIndex::new(i))?;
            Some((a.index(), b.index()))
        });
        PetGraph {
            graph,
            csr: csr_of(graph.node_bound(), edges),
        }
    }

    /// The node of vertex `id`, or `None` when `id` is a hole or
    /// `>= vertex_count()`. Cost: O(1).
    pub fn node_of(&self, id: usize) -> Option<NodeIndex<Ix>> {
        // `NodeIndex::new` panics on ids the index type cannot hold; such ids
        // are beyond `node_bound()` anyway.
        if id >= self.csr.vertex_count() {
            return None;
        }
        let n = NodeIndex::new(id);
        self.graph.contains_node(n).then_some(n)
    }

    /// The vertex id of `node` (its index), or `None` when it is not a live
    /// node. Cost: O(1).
    pub fn id_of(&self, node: NodeIndex<Ix>) -> Option<usize> {
        self.graph.contains_node(node).then(|| node.index())
    }
}

impl<'a, N: NodeTrait, E, Ty: EdgeType, S: BuildHasher> PetGraph<'a, GraphMap<N, E, Ty, S>> {
    /// Wraps a [`GraphMap`] (also `UnGraphMap`, `DiGraphMap`): whatever the
    /// node keys, vertex ids are dense, `0..node_count()`, in the order of
    /// `graph.nodes()` (petgraph's `NodeIndexable::to_index`). Arcs of a
    /// directed graph become undirected edges.
    ///
    /// Cost: O(V + E) time with two hash lookups per edge, plus a temporary
    /// edge list of `16 E` bytes; the CSR holds `8 (V + 1) + 8 E` bytes.
    ///
    /// # Panics
    /// When the graph has `u32::MAX` nodes or more.
    ///
    /// ```
    /// use bfg::Graph;
    /// use petgraph::graphmap::UnGraphMap;
    /// let g = UnGraphMap::<u64, ()>::from_edges([(100, 7), (7, 4000)]);
    /// let pg = bfg_petgraph::PetGraph::from_graphmap(&g);
    /// assert_eq!(pg.vertex_count(), 3);
    /// let id = pg.id_of(7).unwrap();
    /// assert_eq!(pg.node_of(id), Some(7));
    /// let mut keys: Vec<u64> = pg.neighbors(id).map(|w| pg.node_of(w).unwrap()).collect();
    /// keys.sort();
    /// assert_eq!(keys, vec![100, 4000]);
    /// ```
    pub fn from_graphmap(graph: &'a GraphMap<N, E, Ty, S>) -> Self {
        let edges: Vec<(usize, usize)> = graph
            .all_edges()
            .map(|(a, b, _)| {
                (
                    NodeIndexable::to_index(graph, a),
                    NodeIndexable::to_index(graph, b),
                )
            })
            .collect();
        PetGraph {
            graph,
            csr: csr_of(graph.node_count(), edges.iter().copied()),
        }
    }

    /// The node key of vertex `id`, or `None` when `id >= vertex_count()`.
    /// Cost: O(1).
    pub fn node_of(&self, id: usize) -> Option<N> {
        (id < self.graph.node_count()).then(|| NodeIndexable::from_index(self.graph, id))
    }

    /// The vertex id of node key `node`, or `None` when it is not a node.
    /// Cost: one hash lookup.
    pub fn id_of(&self, node: N) -> Option<usize> {
        self.graph
            .contains_node(node)
            .then(|| NodeIndexable::to_index(self.graph, node))
    }
}
