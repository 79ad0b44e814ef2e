//! The graph trait every algorithm is written against, the optional geometry
//! trait, and the compressed sparse row (CSR) adjacency the algorithms run on.

/// An undirected graph with dense vertex ids `0..vertex_count()`.
///
/// The algorithms tolerate self-loops (ignored), repeated neighbours
/// (multi-edges, ignored), isolated vertices and several connected components.
/// Adjacency should be symmetric; [`Csr::from_graph`] symmetrises it anyway, so
/// an asymmetric implementation behaves as its undirected closure.
///
/// ```
/// use bfg::Graph;
/// /// A path 0 – 1 – 2.
/// struct Path3;
/// impl Graph for Path3 {
///     fn vertex_count(&self) -> usize { 3 }
///     fn neighbors(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
///         [v.wrapping_sub(1), v + 1].into_iter().filter(|&w| w < 3)
///     }
/// }
/// assert_eq!(Path3.neighbors(1).collect::<Vec<_>>(), vec![0, 2]);
/// ```
pub trait Graph {
    /// Number of vertices; ids are `0..vertex_count()`.
    fn vertex_count(&self) -> usize;
    /// The vertices adjacent to `v`. Ids `>= vertex_count()` are ignored by
    /// [`Csr::from_graph`].
    fn neighbors(&self, v: usize) -> impl Iterator<Item = usize> + '_;
    /// The graph as a [`Csr`] if it already is one (lets algorithms skip the
    /// conversion). Implementors other than [`Csr`] keep the default `None`.
    fn as_csr(&self) -> Option<&Csr> {
        None
    }
}

/// Vertex positions in 3-space, for the few steps that use geometry: AutoBFG's
/// primer seed, skeleton embedding and alignment.
///
/// Implemented for slices and vectors of `[f64; 3]`.
pub trait Geometry {
    /// Position of vertex `v`. The slice and `Vec` implementations panic
    /// when `v` is out of range.
    fn position(&self, v: usize) -> [f64; 3];
}

impl Geometry for [[f64; 3]] {
    fn position(&self, v: usize) -> [f64; 3] {
        self[v]
    }
}

impl Geometry for Vec<[f64; 3]> {
    fn position(&self, v: usize) -> [f64; 3] {
        self[v]
    }
}

impl<T: Geometry + ?Sized> Geometry for &T {
    fn position(&self, v: usize) -> [f64; 3] {
        (**self).position(v)
    }
}

impl<T: Graph + ?Sized> Graph for &T {
    fn vertex_count(&self) -> usize {
        (**self).vertex_count()
    }
    fn neighbors(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
        (**self).neighbors(v)
    }
    fn as_csr(&self) -> Option<&Csr> {
        (**self).as_csr()
    }
}

/// Compressed sparse row adjacency of a simple undirected graph: for each
/// vertex its neighbours, sorted, without duplicates or self-loops.
///
/// Memory: `8 (V + 1) + 4 · 2E` bytes. Vertex ids are stored as `u32`, so a
/// graph has at most `u32::MAX - 1` vertices.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Csr {
    offsets: Vec<usize>,
    targets: Vec<u32>,
}

/// The sentinel the crate uses for "none" in `u32` per-vertex arrays
/// (unreached levels, unlabelled vertices, absent fronts): `u32::MAX`, never
/// a valid id because graphs have fewer than `u32::MAX` vertices.
pub const NONE: u32 = u32::MAX;

impl Csr {
    /// Builds the CSR of an undirected graph with `n` vertices from an edge
    /// list. Each pair is taken in both directions; self-loops and repeated
    /// pairs are dropped.
    ///
    /// # Errors
    /// [`GraphError::VertexOutOfRange`] for an endpoint `>= n`, and
    /// [`GraphError::TooManyVertices`] when `n >= u32::MAX`.
    ///
    /// Cost: O(n + m) time (two counting passes), O(n + m) memory.
    ///
    /// ```
    /// let g = bfg::Csr::from_edges(3, [(0, 1), (1, 2), (2, 1), (2, 2)]).unwrap();
    /// assert_eq!(g.neighbors_slice(1), &[0, 2]);
    /// assert_eq!(g.edge_count(), 2);
    /// ```
    pub fn from_edges(
        n: usize,
        edges: impl IntoIterator<Item = (usize, usize)> + Clone,
    ) -> Result<Csr, GraphError> {
        if n >= NONE as usize {
            return Err(GraphError::TooManyVertices(n));
        }
        let mut degree = vec![0usize; n + 1];
        for (u, v) in edges.clone() {
            if u >= n || v >= n {
                return Err(GraphError::VertexOutOfRange {
                    vertex: u.max(v),
                    vertex_count: n,
                });
            }
            if u != v {
                degree[u] += 1;
                degree[v] += 1;
            }
        }
        Ok(Self::fill(n, degree, |emit| {
            for (u, v) in edges {
                if u != v {
                    emit(u, v);
                    emit(v, u);
                }
            }
        }))
    }

    /// Converts any [`Graph`] to CSR, symmetrising its adjacency (an arc
    /// `u → v` makes `v` a neighbour of `u` and `u` of `v`), dropping
    /// self-loops, repeated neighbours and ids `>= vertex_count()`.
    ///
    /// A graph that already is a [`Csr`] ([`Graph::as_csr`]) is cloned.
    ///
    /// Cost: O(V + E) time, calling `neighbors` twice per vertex.
    ///
    /// # Panics
    /// When `vertex_count() >= u32::MAX`.
    ///
    /// ```
    /// use bfg::{Csr, Graph};
    /// /// Arcs 0 → 1 and 1 → 2 only, plus a self-loop and an id out of range.
    /// struct Arcs;
    /// impl Graph for Arcs {
    ///     fn vertex_count(&self) -> usize { 3 }
    ///     fn neighbors(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
    ///         [v + 1, v, 9].into_iter()
    ///     }
    /// }
    /// let g = Csr::from_graph(&Arcs);
    /// assert_eq!(g.neighbors_slice(1), &[0, 2]); // symmetrised, cleaned
    /// assert_eq!(g.edge_count(), 2);
    /// ```
    pub fn from_graph<G: Graph + ?Sized>(g: &G) -> Csr {
        if let Some(csr) = g.as_csr() {
            return csr.clone();
        }
        let n = g.vertex_count();
        assert!(n < NONE as usize, "bfg: at most u32::MAX - 1 vertices");
        let mut degree = vec![0usize; n + 1];
        for u in 0..n {
            for v in g.neighbors(u) {
                if v < n && v != u {
                    degree[u] += 1;
                    degree[v] += 1;
                }
            }
        }
        Self::fill(n, degree, |emit| {
            for u in 0..n {
                for v in g.neighbors(u) {
                    if v < n && v != u {
                        emit(u, v);
                        emit(v, u);
                    }
                }
            }
        })
    }

    /// Counting-sort fill from per-vertex upper-bound degrees. `arcs` emits
    /// every arc in both directions, so the lists filled by source are also
    /// the transpose; scattering them once more, source by source in
    /// increasing order, writes every list sorted, and duplicates (now
    /// adjacent) are dropped on the way. Two linear passes, no comparison
    /// sort: O(V + E).
    fn fill(n: usize, degree: Vec<usize>, arcs: impl FnOnce(&mut dyn FnMut(usize, usize))) -> Csr {
        let mut offsets = degree;
        let mut sum = 0;
        for d in offsets.iter_mut() {
            let x = *d;
            *d = sum;
            sum += x;
        }
        let mut cursor = offsets.clone();
        let mut raw = vec![0u32; sum];
        arcs(&mut |u, v| {
            raw[cursor[u]] = v as u32;
            cursor[u] += 1;
        });
        // raw[v] lists the u of every arc u → v (symmetry): scatter v into
        // row u in increasing v, skipping a repeat of the row's last entry.
        cursor[..n].copy_from_slice(&offsets[..n]);
        let mut sorted = vec![0u32; sum];
        for v in 0..n {
            for &u in &raw[offsets[v]..offsets[v + 1]] {
                let u = u as usize;
                let c = cursor[u];
                if c == offsets[u] || sorted[c - 1] != v as u32 {
                    sorted[c] = v as u32;
                    cursor[u] = c + 1;
                }
            }
        }
        drop(raw);
        // Compact the rows (duplicates left gaps).
        let mut write = 0;
        for u in 0..n {
            let (start, end) = (offsets[u], cursor[u]);
            offsets[u] = write;
            sorted.copy_within(start..end, write);
            write += end - start;
        }
        offsets[n] = write;
        sorted.truncate(write);
        sorted.shrink_to_fit();
        Csr {
            offsets,
            targets: sorted,
        }
    }

    /// Number of vertices. O(1).
    pub fn vertex_count(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }

    /// Number of undirected edges (each counted once). O(1).
    pub fn edge_count(&self) -> usize {
        self.targets.len() / 2
    }

    /// Neighbours of `v`, sorted ascending, as the stored `u32` slice: the
    /// same vertices [`Graph::neighbors`] yields as `usize` (the name follows
    /// petgraph's `neighbors_slice`). O(1), no allocation.
    ///
    /// # Panics
    /// When `v >= vertex_count()`.
    ///
    /// ```
    /// use bfg::{Csr, Graph};
    /// let g = Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
    /// assert_eq!(g.neighbors_slice(1), &[0, 2]);
    /// assert_eq!(g.neighbors(1).collect::<Vec<_>>(), vec![0, 2]);
    /// ```
    #[inline]
    pub fn neighbors_slice(&self, v: usize) -> &[u32] {
        &self.targets[self.offsets[v]..self.offsets[v + 1]]
    }

    /// Degree of `v` (number of distinct neighbours). O(1).
    ///
    /// # Panics
    /// When `v >= vertex_count()`.
    #[inline]
    pub fn degree(&self, v: usize) -> usize {
        self.offsets[v + 1] - self.offsets[v]
    }

    /// The row offsets (`vertex_count() + 1` entries) and the concatenated
    /// neighbour lists, for callers that want raw access: the neighbours of
    /// `v` are `targets[offsets[v]..offsets[v + 1]]`. O(1).
    pub fn raw_parts(&self) -> (&[usize], &[u32]) {
        (&self.offsets, &self.targets)
    }

    /// Iterates every undirected edge once, as `(u, v)` with `u < v`, in
    /// lexicographic order. Lazy; O(V + E) to exhaust.
    pub fn edges(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        (0..self.vertex_count()).flat_map(move |u| {
            self.neighbors_slice(u)
                .iter()
                .map(|&v| v as usize)
                .filter(move |&v| v > u)
                .map(move |v| (u, v))
        })
    }

    /// Heap memory held, in bytes (capacities). O(1).
    pub fn heap_bytes(&self) -> usize {
        self.offsets.capacity() * std::mem::size_of::<usize>() + self.targets.capacity() * 4
    }
}

impl Graph for Csr {
    fn vertex_count(&self) -> usize {
        Csr::vertex_count(self)
    }
    fn neighbors(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
        Csr::neighbors_slice(self, v).iter().map(|&w| w as usize)
    }
    fn as_csr(&self) -> Option<&Csr> {
        Some(self)
    }
}

/// Errors from building a graph ([`Csr::from_edges`]); `Display` names the
/// offending vertex or count.
///
/// ```
/// let e = bfg::Csr::from_edges(2, [(0, 2)]).unwrap_err();
/// assert_eq!(e, bfg::GraphError::VertexOutOfRange { vertex: 2, vertex_count: 2 });
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum GraphError {
    /// An edge names a vertex outside `0..vertex_count`.
    VertexOutOfRange {
        /// The offending id.
        vertex: usize,
        /// The number of vertices.
        vertex_count: usize,
    },
    /// More vertices than the `u32` ids hold.
    TooManyVertices(usize),
}

impl std::fmt::Display for GraphError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            GraphError::VertexOutOfRange {
                vertex,
                vertex_count,
            } => write!(
                f,
                "edge endpoint {vertex} is out of range (the graph has {vertex_count} vertices)"
            ),
            GraphError::TooManyVertices(n) => {
                write!(f, "{n} vertices is more than the u32 ids hold")
            }
        }
    }
}

impl std::error::Error for GraphError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_edges_dedups_and_symmetrises() {
        let g = Csr::from_edges(4, [(0, 1), (1, 0), (1, 2), (3, 3), (2, 1)]).unwrap();
        assert_eq!(g.neighbors_slice(0), &[1]);
        assert_eq!(g.neighbors_slice(1), &[0, 2]);
        assert_eq!(g.neighbors_slice(2), &[1]);
        assert_eq!(g.neighbors_slice(3), &[] as &[u32]);
        assert_eq!(g.edge_count(), 2);
        assert_eq!(g.edges().collect::<Vec<_>>(), vec![(0, 1), (1, 2)]);
    }

    #[test]
    fn from_edges_rejects_out_of_range() {
        assert_eq!(
            Csr::from_edges(2, [(0, 5)]),
            Err(GraphError::VertexOutOfRange {
                vertex: 5,
                vertex_count: 2
            })
        );
    }

    struct Directed;
    impl Graph for Directed {
        fn vertex_count(&self) -> usize {
            3
        }
        fn neighbors(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
            // 0 -> 1 -> 2, plus an out-of-range id and a self-loop
            [v + 1, 7, v].into_iter().filter(move |&w| w < 3 || w == 7)
        }
    }

    #[test]
    fn from_graph_symmetrises_asymmetric_input() {
        let g = Csr::from_graph(&Directed);
        assert_eq!(g.neighbors_slice(0), &[1]);
        assert_eq!(g.neighbors_slice(1), &[0, 2]);
        assert_eq!(g.neighbors_slice(2), &[1]);
    }
}
