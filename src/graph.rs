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
    /// [`GraphError::VertexOutOfRange`] for an endpoint `>= n` (the first
    /// such edge), and [`GraphError::TooManyVertices`] when `n >= u32::MAX`.
    ///
    /// Cost: O(n + m) time for `m` edges given (two passes over `edges`,
    /// counting sorts, no comparison sort). Memory at peak, for fewer than
    /// `u32::MAX` edges given: `12 (n + 1) + 4 max(2m, 3E)` bytes for `E`
    /// distinct edges — 60 bytes a vertex for a closed triangle mesh, whose
    /// edges come twice — the result keeping `8 (n + 1) + 8E`
    /// (docs/robustness.md#memory).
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
        Self::from_pairs(n, |emit| {
            for (u, v) in edges.clone() {
                if u >= n || v >= n {
                    return Err(GraphError::VertexOutOfRange {
                        vertex: u.max(v),
                        vertex_count: n,
                    });
                }
                if u != v {
                    emit(u, v);
                }
            }
            Ok(())
        })
    }

    /// Converts any [`Graph`] to CSR, symmetrising its adjacency (an arc
    /// `u → v` makes `v` a neighbour of `u` and `u` of `v`), dropping
    /// self-loops, repeated neighbours and ids `>= vertex_count()`.
    ///
    /// A graph that already is a [`Csr`] ([`Graph::as_csr`]) is cloned.
    ///
    /// Cost: O(V + E) time, calling `neighbors` twice per vertex; memory as
    /// [`Csr::from_edges`] with `m` the number of arcs.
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
        let built = Self::from_pairs(n, |emit| {
            for u in 0..n {
                for v in g.neighbors(u) {
                    if v < n && v != u {
                        emit(u, v);
                    }
                }
            }
            Ok(())
        });
        built.expect("the pairs are filtered, so none is out of range")
    }

    /// The CSR of the undirected pairs `pairs` emits (each call must emit
    /// the same pairs, `u != v`, both `< n`; it may fail, on the first call
    /// only, with the error returned). Counts are `u32` when there are
    /// fewer than `u32::MAX` pairs (always, below ~700M mesh vertices),
    /// else `usize`, counted again.
    fn from_pairs(
        n: usize,
        pairs: impl Fn(&mut dyn FnMut(usize, usize)) -> Result<(), GraphError>,
    ) -> Result<Csr, GraphError> {
        Self::from_pairs_below(n, pairs, u32::MAX as usize)
    }

    /// [`Csr::from_pairs`] with `u32` counts only below `limit` pairs (the
    /// tests lower it to reach the `usize` path).
    fn from_pairs_below(
        n: usize,
        pairs: impl Fn(&mut dyn FnMut(usize, usize)) -> Result<(), GraphError>,
        limit: usize,
    ) -> Result<Csr, GraphError> {
        let mut up = vec![0u32; n + 1];
        let mut down = vec![0u32; n + 1];
        let mut total = 0usize;
        pairs(&mut |a, b| {
            let (lo, hi) = if a < b { (a, b) } else { (b, a) };
            up[lo] = up[lo].wrapping_add(1);
            down[hi] = down[hi].wrapping_add(1);
            total += 1;
        })?;
        if total < limit {
            return Ok(Self::fill(n, up, down, &pairs));
        }
        drop((up, down));
        let mut up = vec![0usize; n + 1];
        let mut down = vec![0usize; n + 1];
        pairs(&mut |a, b| {
            up[a.min(b)] += 1;
            down[a.max(b)] += 1;
        })?;
        Ok(Self::fill(n, up, down, &pairs))
    }

    /// Counting-sort fill from the number of pairs at each vertex as the
    /// smaller end (`up`) and as the larger (`down`), `n + 1` entries, the
    /// last 0. Rows of higher ends are filled by the smaller end, in the
    /// pairs' order; scattering them, smaller end by smaller end in
    /// increasing order, writes every vertex's *lower* neighbours sorted,
    /// repeats adjacent and dropped on the way. The full rows, lower
    /// neighbours then higher ones, are then written back to front from
    /// those lower lists. Linear passes only, no comparison sort:
    /// O(V + E). Memory: each pair is stored twice at most at once, as
    /// `u32` (`4 m` bytes each), plus three `I` arrays of `n + 1`.
    fn fill<I: Idx>(
        n: usize,
        up: Vec<I>,
        down: Vec<I>,
        pairs: &impl Fn(&mut dyn FnMut(usize, usize)) -> Result<(), GraphError>,
    ) -> Csr {
        // Higher ends by smaller end; afterwards `up_end[lo]` is the end of
        // row `lo` (and the start of row `lo + 1`).
        let mut up_end = up;
        let total = exclusive_prefix_sum(&mut up_end);
        let mut higher = vec![0u32; total];
        pairs(&mut |a, b| {
            let (lo, hi) = if a < b { (a, b) } else { (b, a) };
            let c = up_end[lo].get();
            higher[c] = hi as u32;
            up_end[lo] = I::of(c + 1);
        })
        .expect("the pairs were checked when counted");
        // Lower ends by larger end, sorted, without repeats.
        let mut low_start = down;
        exclusive_prefix_sum(&mut low_start);
        let mut low_end = low_start.clone();
        let mut lower = vec![0u32; total];
        let mut from = 0;
        for lo in 0..n {
            let to = up_end[lo].get();
            for &hi in &higher[from..to] {
                let hi = hi as usize;
                let c = low_end[hi].get();
                if c == low_start[hi].get() || lower[c - 1] != lo as u32 {
                    lower[c] = lo as u32;
                    low_end[hi] = I::of(c + 1);
                }
            }
            from = to;
        }
        drop(higher);
        drop(up_end);
        // Compact the lower lists (repeats left gaps).
        let mut write = 0;
        for v in 0..n {
            let (start, end) = (low_start[v].get(), low_end[v].get());
            low_start[v] = I::of(write);
            lower.copy_within(start..end, write);
            write += end - start;
        }
        low_start[n] = I::of(write);
        drop(low_end);
        lower.truncate(write);
        lower.shrink_to_fit();
        let low = |v: usize| &lower[low_start[v].get()..low_start[v + 1].get()];
        // Row v: its lower list, then the w > v whose lower list holds v.
        // `offsets[v]` starts at the end of row v and is decremented as the
        // row is written back to front, ending at its start.
        let mut offsets = vec![0usize; n + 1];
        for v in 0..n {
            offsets[v] += low(v).len();
            for &u in low(v) {
                offsets[u as usize] += 1;
            }
        }
        let mut sum = 0;
        for d in offsets[..n].iter_mut() {
            sum += *d;
            *d = sum;
        }
        offsets[n] = sum;
        let mut targets = vec![0u32; sum];
        for w in (0..n).rev() {
            for &u in low(w) {
                let u = u as usize;
                offsets[u] -= 1;
                targets[offsets[u]] = w as u32;
            }
        }
        for v in 0..n {
            for &u in low(v).iter().rev() {
                offsets[v] -= 1;
                targets[offsets[v]] = u;
            }
        }
        Csr { offsets, targets }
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

/// The index type of [`Csr::fill`]'s working arrays: `u32` while the counts
/// fit (half the memory), `usize` beyond.
trait Idx: Copy {
    fn get(self) -> usize;
    fn of(x: usize) -> Self;
}

impl Idx for u32 {
    #[inline]
    fn get(self) -> usize {
        self as usize
    }
    #[inline]
    fn of(x: usize) -> Self {
        x as u32
    }
}

impl Idx for usize {
    #[inline]
    fn get(self) -> usize {
        self
    }
    #[inline]
    fn of(x: usize) -> Self {
        x
    }
}

/// Replaces counts by the sum of the counts before them; returns the total.
fn exclusive_prefix_sum<I: Idx>(counts: &mut [I]) -> usize {
    let mut sum = 0;
    for d in counts.iter_mut() {
        let x = d.get();
        *d = I::of(sum);
        sum += x;
    }
    sum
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
    fn usize_counts_give_the_same_csr_as_u32_counts() {
        // A wheel: hub 0, rim 1..=6, each edge given twice and reversed once.
        let mut e: Vec<(usize, usize)> = (1..=6).flat_map(|i| [(0, i), (i, 0)]).collect();
        e.extend((1..=6).map(|i| (i, i % 6 + 1)));
        e.extend((1..=6).map(|i| (i % 6 + 1, i)));
        let pairs = |emit: &mut dyn FnMut(usize, usize)| {
            e.iter().for_each(|&(u, v)| emit(u, v));
            Ok(())
        };
        let narrow = Csr::from_pairs_below(7, pairs, usize::MAX).unwrap();
        let wide = Csr::from_pairs_below(7, pairs, 0).unwrap();
        assert_eq!(narrow, wide);
        assert_eq!(wide.neighbors_slice(0), &[1, 2, 3, 4, 5, 6]);
        assert_eq!(wide.neighbors_slice(3), &[0, 2, 4]);
        assert_eq!(wide.neighbors_slice(6), &[0, 1, 5]);
        assert_eq!(wide.edge_count(), 12);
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
