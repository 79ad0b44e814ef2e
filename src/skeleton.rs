//! The BFG curve-skeleton (the dissertation's Section 4.3; docs/skeleton.md): one
//! node per front at the centroid of its vertices, one edge per front edge,
//! Laplacian-smoothed with caps and junctions locked.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::bfg::{Bfg, FrontKind};
use crate::graph::Geometry;
use crate::vec3::dist;

/// Which vertices a skeleton node is the centroid of.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NodePosition {
    /// The front's core (level-set) vertices: stays inside the shape (default).
    #[default]
    Core,
    /// All of `vert(f)`, core and absorbed: the dissertation's reading.
    Vert,
}

/// Options of [`Skeleton::new`]; the defaults are core centroids, 10
/// iterations, λ = 0.5.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SkeletonOptions {
    /// Node placement (default [`NodePosition::Core`]).
    pub position: NodePosition,
    /// Smoothing iterations, pipe nodes only (default 10; 0 keeps the
    /// centroids).
    pub iterations: u32,
    /// Smoothing weight λ in `p ← (1 − λ) p + λ · mean(neighbours)`
    /// (default 0.5). Not clamped: 0 leaves nodes in place, 1 moves them to
    /// the mean, values outside `[0, 1]` overshoot.
    pub lambda: f64,
}

impl Default for SkeletonOptions {
    fn default() -> Self {
        SkeletonOptions {
            position: NodePosition::Core,
            iterations: 10,
            lambda: 0.5,
        }
    }
}

/// An extra skeleton node on a loop the BFG misses ([`Skeleton::with_bridges`]):
/// placed at `position` with radius `radius`, joined to nodes `a` and `b`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bridge {
    /// One end (a node of the skeleton).
    pub a: u32,
    /// The other end (may equal `a`).
    pub b: u32,
    /// Where the new node goes.
    pub position: [f64; 3],
    /// Its radius (as [`Skeleton::radii`]).
    pub radius: f64,
}

/// A curve-skeleton: nodes (one per front) with positions, kinds and radii,
/// and edges (one per front edge).
///
/// Built only by [`Skeleton::new`], so its parts always agree: one position,
/// kind and radius per node, edges between existing nodes, and the
/// adjacency lists ([`Skeleton::neighbors`]) matching the edges. Read it
/// through the accessors.
#[derive(Clone, Debug, PartialEq)]
pub struct Skeleton {
    positions: Vec<[f64; 3]>,
    edges: Vec<[u32; 2]>,
    kinds: Vec<FrontKind>,
    radii: Vec<f64>,
    adj_offsets: Vec<usize>,
    adj: Vec<u32>,
}

impl Skeleton {
    /// The skeleton of a (distilled) BFG embedded by `geometry`: node `f` at
    /// the centroid of front `f`'s core vertices (or of all of `vert(f)`,
    /// by [`SkeletonOptions::position`]), one edge per front edge, and as
    /// radius the mean distance from that (unsmoothed) centroid to those
    /// vertices.
    ///
    /// Pipe nodes are then smoothed `iterations` times (all at once per
    /// iteration); caps, junctions and lone nodes stay where they are.
    /// `geometry` is read only at the BFG's reached vertices; non-finite
    /// positions propagate (as NaN or infinite coordinates) to the nodes
    /// that average them. A BFG without fronts gives an empty skeleton.
    ///
    /// Cost: O(V + iterations · (F + E_bfg)).
    ///
    /// # Panics
    /// When `geometry` has no position for a reached vertex.
    ///
    /// ```
    /// use bfg::{Bfg, Csr, Skeleton, SkeletonOptions};
    /// let g = Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
    /// let pos = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
    /// let b = Bfg::new(&g, &[0]).unwrap();
    /// let s = Skeleton::new(&b, &pos, &SkeletonOptions::default());
    /// assert_eq!(s.positions(), &pos[..]);
    /// assert_eq!(s.edges(), &[[0, 1], [1, 2]]);
    /// assert_eq!(s.radii(), &[0.0; 3]);
    /// assert_eq!(s.loops(), 0);
    /// assert_eq!(s.distances_from(0), vec![0.0, 1.0, 2.0]);
    /// ```
    pub fn new<P: Geometry + ?Sized>(bfg: &Bfg, geometry: &P, opts: &SkeletonOptions) -> Skeleton {
        let f = bfg.front_count();
        let mut positions = Vec::with_capacity(f);
        let mut radii = Vec::with_capacity(f);
        for i in 0..f {
            let verts: Box<dyn Iterator<Item = u32>> = match opts.position {
                NodePosition::Core => Box::new(bfg.core(i).iter().copied()),
                NodePosition::Vert => Box::new(bfg.vert(i)),
            };
            let mut sum = [0.0; 3];
            let mut count = 0usize;
            for v in verts {
                let p = geometry.position(v as usize);
                for k in 0..3 {
                    sum[k] += p[k];
                }
                count += 1;
            }
            let c = sum.map(|s| s / count.max(1) as f64);
            let verts: Box<dyn Iterator<Item = u32>> = match opts.position {
                NodePosition::Core => Box::new(bfg.core(i).iter().copied()),
                NodePosition::Vert => Box::new(bfg.vert(i)),
            };
            let r: f64 = verts
                .map(|v| dist(geometry.position(v as usize), c))
                .sum::<f64>()
                / count.max(1) as f64;
            positions.push(c);
            radii.push(r);
        }
        let mut adj_offsets = Vec::with_capacity(f + 1);
        let mut adj = Vec::with_capacity(2 * bfg.edges().len());
        adj_offsets.push(0);
        for i in 0..f {
            adj.extend_from_slice(bfg.front_neighbors(i));
            adj_offsets.push(adj.len());
        }
        let mut s = Skeleton {
            positions,
            edges: bfg.edges().to_vec(),
            kinds: bfg.kinds().to_vec(),
            radii,
            adj_offsets,
            adj,
        };
        s.smooth(opts.iterations, opts.lambda);
        s
    }

    fn smooth(&mut self, iterations: u32, lambda: f64) {
        let pipes: Vec<u32> = (0..self.node_count() as u32)
            .filter(|&i| self.kinds[i as usize] == FrontKind::Pipe)
            .collect();
        let mut next = self.positions.clone();
        for _ in 0..iterations {
            for &i in &pipes {
                let i = i as usize;
                let nb = self.neighbors(i);
                let mut m = [0.0; 3];
                for &j in nb {
                    let q = self.positions[j as usize];
                    for k in 0..3 {
                        m[k] += q[k];
                    }
                }
                let p = self.positions[i];
                let d = nb.len() as f64;
                next[i] = [0, 1, 2].map(|k| (1.0 - lambda) * p[k] + lambda * m[k] / d);
            }
            std::mem::swap(&mut self.positions, &mut next);
            for &i in &pipes {
                next[i as usize] = self.positions[i as usize];
            }
        }
    }

    /// This skeleton with one extra node per [`Bridge`]: a pipe node at the
    /// bridge's position with edges to its two ends, so each bridge adds one
    /// loop (`E − V + C` grows by one; a bridge whose ends are the same node
    /// adds a double edge, still one loop). Bridges carry loops the BFG
    /// cannot show (docs/algorithms.md#loops-and-genus); `bfg_mesh` finds
    /// them from the mesh's faces. The new nodes are numbered after the
    /// fronts, in the order given; existing nodes keep their positions and
    /// kinds (a front's kind is the BFG's, not its degree here). Edges stay
    /// sorted. Cost O(F + E + bridges).
    ///
    /// # Panics
    /// When a bridge names a node that does not exist.
    ///
    /// ```
    /// use bfg::{Bfg, Bridge, Csr, Skeleton, SkeletonOptions};
    /// let g = Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
    /// let pos = vec![[0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
    /// let s = Skeleton::new(&Bfg::new(&g, &[0]).unwrap(), &pos, &SkeletonOptions::default());
    /// let b = Bridge { a: 0, b: 1, position: [0.5, 1.0, 0.0], radius: 0.1 };
    /// let t = s.with_bridges(&[b]);
    /// assert_eq!((t.node_count(), t.loops()), (4, 1));
    /// assert_eq!(t.edges(), &[[0, 1], [0, 3], [1, 2], [1, 3]]);
    /// ```
    pub fn with_bridges(mut self, bridges: &[Bridge]) -> Skeleton {
        let n = self.node_count();
        for (k, br) in bridges.iter().enumerate() {
            assert!(
                (br.a as usize) < n && (br.b as usize) < n,
                "with_bridges: bridge {k} names a missing node"
            );
            let id = (n + k) as u32;
            self.positions.push(br.position);
            self.radii.push(br.radius);
            self.kinds.push(FrontKind::Pipe);
            self.edges.push([br.a, id]);
            self.edges.push([br.b, id]);
        }
        self.edges.sort_unstable();
        let m = self.node_count();
        let mut deg = vec![0usize; m];
        for &[a, b] in &self.edges {
            deg[a as usize] += 1;
            deg[b as usize] += 1;
        }
        self.adj_offsets = Vec::with_capacity(m + 1);
        self.adj_offsets.push(0);
        for d in &deg {
            let last = *self.adj_offsets.last().unwrap_or(&0);
            self.adj_offsets.push(last + d);
        }
        let mut fill = self.adj_offsets[..m].to_vec();
        self.adj = vec![0; self.adj_offsets[m]];
        for &[a, b] in &self.edges {
            self.adj[fill[a as usize]] = b;
            fill[a as usize] += 1;
            self.adj[fill[b as usize]] = a;
            fill[b as usize] += 1;
        }
        for i in 0..m {
            self.adj[self.adj_offsets[i]..self.adj_offsets[i + 1]].sort_unstable();
        }
        self
    }

    /// Number of nodes (the BFG's fronts). O(1).
    pub fn node_count(&self) -> usize {
        self.positions.len()
    }

    /// Node positions, smoothed, indexed by node (front id). O(1).
    pub fn positions(&self) -> &[[f64; 3]] {
        &self.positions
    }

    /// Edges `[a, b]` with `a < b`, sorted, as in [`Bfg::edges`]. O(1).
    pub fn edges(&self) -> &[[u32; 2]] {
        &self.edges
    }

    /// Kind of each node's front (lone, cap, pipe, junction), indexed by
    /// node. O(1).
    pub fn kinds(&self) -> &[FrontKind] {
        &self.kinds
    }

    /// Mean distance from each node's (unsmoothed) centroid to the vertices
    /// it is the centroid of, a rough tube radius, indexed by node. O(1).
    pub fn radii(&self) -> &[f64] {
        &self.radii
    }

    /// Nodes adjacent to `i`, ascending. O(1).
    ///
    /// # Panics
    /// When `i >= node_count()`.
    pub fn neighbors(&self, i: usize) -> &[u32] {
        &self.adj[self.adj_offsets[i]..self.adj_offsets[i + 1]]
    }

    /// Euclidean length of edge `e` (between the smoothed positions). O(1).
    ///
    /// # Panics
    /// When `e >= edges().len()`.
    pub fn edge_length(&self, e: usize) -> f64 {
        let [a, b] = self.edges[e];
        dist(self.positions[a as usize], self.positions[b as usize])
    }

    /// Total length of all edges, summed in edge order. O(E).
    pub fn total_length(&self) -> f64 {
        (0..self.edges.len()).map(|e| self.edge_length(e)).sum()
    }

    /// Number of connected components (an isolated node is one). O(F + E).
    pub fn component_count(&self) -> usize {
        let n = self.node_count();
        let mut seen = vec![false; n];
        let mut stack = Vec::new();
        let mut c = 0;
        for s in 0..n {
            if seen[s] {
                continue;
            }
            c += 1;
            seen[s] = true;
            stack.push(s);
            while let Some(x) = stack.pop() {
                for &y in self.neighbors(x) {
                    if !seen[y as usize] {
                        seen[y as usize] = true;
                        stack.push(y as usize);
                    }
                }
            }
        }
        c
    }

    /// Independent loops `E − V + C`: 0 for a genus-0 surface, `g` for a
    /// surface of genus `g` (usually; see docs/algorithms.md#loops-and-genus). O(F + E).
    pub fn loops(&self) -> usize {
        self.edges.len() + self.component_count() - self.node_count()
    }

    /// Graph distance `gd(source, ·)` along skeleton edges with Euclidean
    /// lengths (Dijkstra); `f64::INFINITY` for nodes in other components.
    /// Ties are settled by node id, so the result is deterministic; NaN
    /// edge lengths (from non-finite positions) never improve a distance.
    ///
    /// Cost: O((F + E) log F).
    ///
    /// # Panics
    /// When `source >= node_count()`.
    pub fn distances_from(&self, source: usize) -> Vec<f64> {
        let n = self.node_count();
        let mut d = vec![f64::INFINITY; n];
        let mut heap = BinaryHeap::new();
        d[source] = 0.0;
        heap.push(Entry(0.0, source as u32));
        while let Some(Entry(du, u)) = heap.pop() {
            let u = u as usize;
            if du > d[u] {
                continue;
            }
            for &v in self.neighbors(u) {
                let v = v as usize;
                let nd = du + dist(self.positions[u], self.positions[v]);
                if nd < d[v] {
                    d[v] = nd;
                    heap.push(Entry(nd, v as u32));
                }
            }
        }
        d
    }
}

/// Min-heap entry ordered by distance, then node id (deterministic).
#[derive(PartialEq)]
struct Entry(f64, u32);

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then_with(|| o.1.cmp(&self.1))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Csr;

    /// `vec3::dist` replaced a local `powi(2)` sum: the same operations in
    /// the same order (`powi(2)` is one multiplication), so bit-identical.
    #[test]
    fn dist_matches_the_powi_formula_bit_for_bit() {
        let mut r = crate::SplitMix64::new(7);
        let mut x = || (r.next_u64() as i64 as f64) * 1e-12 / (1.0 + (r.next_u64() % 1000) as f64);
        for _ in 0..10_000 {
            let (a, b) = ([x(), x(), x()], [x(), x(), x()]);
            let old =
                ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
            assert_eq!(dist(a, b).to_bits(), old.to_bits());
        }
    }

    #[test]
    fn smoothing_moves_pipes_only() {
        // Path 0-1-2 seeded at 0 with vertex 1 off the line: the pipe node
        // moves halfway to the mean of its neighbours each iteration.
        let g = Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
        let pos = vec![[0.0, 0.0, 0.0], [1.0, 4.0, 0.0], [2.0, 0.0, 0.0]];
        let b = Bfg::new(&g, &[0]).unwrap();
        let s = Skeleton::new(
            &b,
            &pos,
            &SkeletonOptions {
                iterations: 2,
                ..Default::default()
            },
        );
        assert_eq!(s.positions()[0], [0.0, 0.0, 0.0]);
        assert_eq!(s.positions()[2], [2.0, 0.0, 0.0]);
        // y: 4 → 2 → 1.
        assert_eq!(s.positions()[1], [1.0, 1.0, 0.0]);
    }

    #[test]
    fn cycle_has_one_loop_and_shortest_paths() {
        let g = Csr::from_edges(4, [(0, 1), (1, 2), (2, 3), (3, 0)]).unwrap();
        let pos = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        let b = Bfg::new(&g, &[0]).unwrap();
        let s = Skeleton::new(
            &b,
            &pos,
            &SkeletonOptions {
                iterations: 0,
                ..Default::default()
            },
        );
        assert_eq!(s.loops(), 1);
        // Fronts {0}, {1}, {3}, {2}: distance to {2} is 2 either way.
        assert_eq!(s.distances_from(0), vec![0.0, 1.0, 1.0, 2.0]);
        assert_eq!(s.radii(), &[0.0; 4]);
    }
}
