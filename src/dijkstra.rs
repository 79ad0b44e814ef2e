//! Multi-source Dijkstra distances (docs/segmentation.md#geodesic-levels):
//! the distance [`crate::CapRule::Geodesic`] sweeps for persistence and the
//! one [`crate::LevelRule::Geodesic`] cuts into bands.
//!
//! Two graphs are walked: the plain edge path ([`dijkstra`], lengths
//! computed as the edges are relaxed) and the edges plus the chords to each
//! vertex's second ring of neighbours ([`TwoRing`], built once with its
//! lengths and shared by every Dijkstra of one analysis). The queue is a
//! binary heap of the distances' bit patterns with lazy deletion (an
//! indexed 4-ary heap with decrease-key and a radix heap were measured and
//! were not faster on the PSB meshes).
//!
//! **Why the results do not depend on the queue or the walk order.** Each
//! relaxation computes `d(u) + l(u, v)` with `l ≥ 0`, and IEEE rounding is
//! monotone, so the sum is never below `d(u)`: the keys popped never
//! decrease, a vertex is final when it is popped, and its distance is the
//! least of the sums `d(u) + l(u, v)` over the final `d(u)` of its
//! candidate predecessors — a minimum, whatever order the candidates come
//! in and however often one repeats. [`TwoRing`] keeps each candidate once
//! with the length `length(u, w)` the plain walk computes (same function,
//! same argument order), so its distances are the plain walk's, bit for bit
//! (unit tests and a proptest against the plain walk below).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use crate::graph::Csr;

/// A relaxation's length: NaN and negative count as 0; `+∞` (coordinates
/// so large their squared difference overflows) stays and leaves the
/// target unreached through that edge.
fn clamp(l: f64) -> f64 {
    if l >= 0.0 {
        l
    } else {
        0.0
    }
}

/// Multi-source Dijkstra distance from `sources` along the edges of `g`
/// with lengths `length(u, v)`; `+∞` where no source reaches. The result
/// depends only on the input (module doc).
///
/// Cost: O(E log V) with a binary heap of `(distance, vertex)` and lazy
/// deletion; one `length` call per edge and direction. A negative or NaN
/// length is read as 0; an infinite one leaves the edge unused (a vertex
/// reached only through such edges keeps `+∞`, and the persistence sweep
/// then sees it as the farthest).
pub(crate) fn dijkstra(g: &Csr, sources: &[u32], length: impl Fn(usize, usize) -> f64) -> Vec<f64> {
    let (offsets, targets) = g.raw_parts();
    let length = &length;
    walk(g.vertex_count(), sources, |u| {
        targets[offsets[u]..offsets[u + 1]]
            .iter()
            .map(move |&v| (v, clamp(length(u, v as usize))))
    })
}

/// Settles the vertices from `sources` in distance order with a binary
/// heap and lazy deletion; `edges(u)` yields each candidate `v` of `u`
/// with its length `l ≥ 0` (or `+∞`).
fn walk<I: Iterator<Item = (u32, f64)>>(
    n: usize,
    sources: &[u32],
    edges: impl Fn(usize) -> I,
) -> Vec<f64> {
    let mut dist = vec![f64::INFINITY; n];
    // Non-negative finite f64s order like their bit patterns; an entry is
    // `bits · 2³² + vertex`, one integer (ties by the smaller id), which
    // the heap compares without a branch.
    let mut heap: BinaryHeap<Reverse<u128>> = BinaryHeap::new();
    let entry = |d: f64, v: u32| ((d.to_bits() as u128) << 32) | v as u128;
    for &s in sources {
        dist[s as usize] = 0.0;
        heap.push(Reverse(entry(0.0, s)));
    }
    while let Some(Reverse(e)) = heap.pop() {
        let d = f64::from_bits((e >> 32) as u64);
        let u = e as u32 as usize;
        if d > dist[u] {
            continue;
        }
        for (v, l) in edges(u) {
            let nd = d + l;
            if nd < dist[v as usize] {
                dist[v as usize] = nd;
                heap.push(Reverse(entry(nd, v)));
            }
        }
    }
    dist
}

/// The edges of a graph and the chords from every vertex `u` to each
/// neighbour of a neighbour (`w` two hops away, `w ≠ u`), each target once
/// per vertex, with its length `length(u, w)` computed once: the graph the
/// geodesic levels measure distance on (decision D89,
/// docs/segmentation.md#geodesic-levels). The chords give the path a
/// second ring of directions, so it is closer to the surface's geodesic
/// distance than the edge path (whose detour depends on how the surface is
/// triangulated) and never longer; a chord can cut across a fold two edges
/// wide (it is shorter than the surface path there).
///
/// Cost: O(Σ deg²) time to build (one `length` call per distinct target,
/// about 18 a vertex on a regular triangle mesh, where the plain walk over
/// neighbours of neighbours relaxes 36 with a length each), 12 bytes per
/// entry (about 220 a vertex). NaN and negative lengths are stored as 0,
/// `+∞` as is (it never relaxes).
pub(crate) struct TwoRing {
    offsets: Vec<usize>,
    targets: Vec<u32>,
    lengths: Vec<f64>,
}

impl TwoRing {
    pub(crate) fn new(g: &Csr, length: impl Fn(usize, usize) -> f64) -> TwoRing {
        let n = g.vertex_count();
        let (offsets, adj) = g.raw_parts();
        // Room for every step (an entry per neighbour and per neighbour's
        // neighbour, about 42 a vertex of degree 6; the distinct ones, kept,
        // are about 18): reserved once, so the arrays never move, and the
        // pages of the unused tail are never touched.
        let steps = |u: usize| {
            adj[offsets[u]..offsets[u + 1]]
                .iter()
                .map(|&v| offsets[v as usize + 1] - offsets[v as usize])
                .sum::<usize>()
                + (offsets[u + 1] - offsets[u])
        };
        let room: usize = (0..n).map(steps).sum();
        let mut out = TwoRing {
            offsets: Vec::with_capacity(n + 1),
            targets: Vec::with_capacity(room),
            lengths: Vec::with_capacity(room),
        };
        // `seen[w] == u` once `w` is a target of `u` (or `w == u`). The
        // targets of one vertex are written without a branch on `seen`
        // (it is taken about half the time, unpredictably; a repeat is
        // overwritten by the next target), then measured.
        let mut seen = vec![u32::MAX; n];
        out.offsets.push(0);
        for u in 0..n {
            seen[u] = u as u32;
            let start = out.targets.len();
            out.targets.resize(start + steps(u), 0);
            let buf = &mut out.targets[start..];
            let mut k = 0;
            let mut add = |w: u32| {
                buf[k] = w;
                k += (seen[w as usize] != u as u32) as usize;
                seen[w as usize] = u as u32;
            };
            let ring = &adj[offsets[u]..offsets[u + 1]];
            for &v in ring {
                add(v);
            }
            for &v in ring {
                for &w in &adj[offsets[v as usize]..offsets[v as usize + 1]] {
                    add(w);
                }
            }
            out.targets.truncate(start + k);
            out.lengths.extend(
                out.targets[start..]
                    .iter()
                    .map(|&w| clamp(length(u, w as usize))),
            );
            out.offsets.push(out.targets.len());
        }
        out
    }

    /// Multi-source Dijkstra distance from `sources` over the edges and
    /// chords; `+∞` where no source reaches. Bit for bit the distance of
    /// the plain walk that relaxes every neighbour and every neighbour's
    /// neighbour with `length` (module doc).
    ///
    /// Cost: one relaxation per stored entry (no length computed) and a
    /// heap push per improvement, O(Σ deg² + V log V); `V` distances.
    pub(crate) fn dijkstra(&self, sources: &[u32]) -> Vec<f64> {
        let n = self.offsets.len() - 1;
        walk(n, sources, |u| {
            let (a, b) = (self.offsets[u], self.offsets[u + 1]);
            self.targets[a..b]
                .iter()
                .copied()
                .zip(self.lengths[a..b].iter().copied())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;

    /// The plain walk this module replaced: a binary heap with ties by the
    /// smaller id, lengths computed at every relaxation, and for the two
    /// ring every neighbour's every neighbour relaxed (repeats included).
    fn reference(
        g: &Csr,
        sources: &[u32],
        length: impl Fn(usize, usize) -> f64,
        two_ring: bool,
    ) -> Vec<f64> {
        let mut dist = vec![f64::INFINITY; g.vertex_count()];
        let mut heap: BinaryHeap<Reverse<(u64, u32)>> = BinaryHeap::new();
        for &s in sources {
            dist[s as usize] = 0.0;
            heap.push(Reverse((0.0f64.to_bits(), s)));
        }
        while let Some(Reverse((bits, u))) = heap.pop() {
            let d = f64::from_bits(bits);
            let u = u as usize;
            if d > dist[u] {
                continue;
            }
            let mut relax = |v: u32| {
                let nd = d + clamp(length(u, v as usize));
                if nd < dist[v as usize] {
                    dist[v as usize] = nd;
                    heap.push(Reverse((nd.to_bits(), v)));
                }
            };
            for &v in g.neighbors_slice(u) {
                relax(v);
                if two_ring {
                    for &w in g.neighbors_slice(v as usize) {
                        if w as usize != u {
                            relax(w);
                        }
                    }
                }
            }
        }
        dist
    }

    fn bits(d: &[f64]) -> Vec<u64> {
        d.iter().map(|x| x.to_bits()).collect()
    }

    #[test]
    fn dijkstra_on_a_weighted_triangle() {
        // 0–1 length 1, 1–2 length 1, 0–2 length 5: 2 is reached via 1.
        let g = Csr::from_edges(3, [(0, 1), (1, 2), (0, 2)]).unwrap();
        let d = dijkstra(&g, &[0], |u, v| match (u.min(v), u.max(v)) {
            (0, 2) => 5.0,
            _ => 1.0,
        });
        assert_eq!(d, vec![0.0, 1.0, 2.0]);
    }

    #[test]
    fn two_ring_takes_the_chord() {
        // Path 0–1–2 with unit edges and the chord 0⋯2 of length 1.5.
        let g = Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
        let len = |u: usize, v: usize| if u.abs_diff(v) == 2 { 1.5 } else { 1.0 };
        assert_eq!(dijkstra(&g, &[0], len), vec![0.0, 1.0, 2.0]);
        let ring = TwoRing::new(&g, len);
        assert_eq!(ring.dijkstra(&[0]), vec![0.0, 1.0, 1.5]);
        // Each target once: 0 → 1, 2; 1 → 0, 2; 2 → 1, 0.
        assert_eq!(ring.targets, [1, 2, 0, 2, 1, 0]);
        // Unit lengths on a 4-path: the chords halve the hop count.
        let g = Csr::from_edges(4, [(0, 1), (1, 2), (2, 3)]).unwrap();
        let unit = |_: usize, _: usize| 1.0;
        assert_eq!(
            TwoRing::new(&g, unit).dijkstra(&[0]),
            vec![0.0, 1.0, 1.0, 2.0]
        );
    }

    #[test]
    fn odd_lengths_and_unreached_vertices() {
        // 0–1 NaN (read as 0), 1–2 +∞ (unused), 3 isolated.
        let g = Csr::from_edges(4, [(0, 1), (1, 2)]).unwrap();
        let len = |u: usize, v: usize| match (u.min(v), u.max(v)) {
            (0, 1) => f64::NAN,
            _ => f64::INFINITY,
        };
        let inf = f64::INFINITY;
        assert_eq!(dijkstra(&g, &[0], len), vec![0.0, 0.0, inf, inf]);
        let ring = TwoRing::new(&g, len);
        assert_eq!(ring.dijkstra(&[0]), vec![0.0, 0.0, inf, inf]);
        // 0 → 1, 2 (+∞); 1 → 0, 2 (+∞); 2 → 1 (+∞), 0 (+∞).
        assert_eq!(ring.targets, [1, 2, 0, 2, 1, 0]);
        assert_eq!(ring.dijkstra(&[]), vec![inf; 4]);
    }

    /// A random graph on `n ≤ 24` vertices with positions on a coarse grid
    /// (many equal lengths and sums, so ties are common), a few of them far
    /// out (infinite lengths) or NaN.
    fn graph_and_points() -> impl Strategy<Value = (Csr, Vec<[f64; 3]>, Vec<u32>)> {
        (1usize..24).prop_flat_map(|n| {
            (
                proptest::collection::vec((0..n, 0..n), 0..4 * n),
                proptest::collection::vec((0u8..8, 0u8..4, 0u8..4, 0u8..40), n),
                proptest::collection::vec(0..n as u32, 0..3),
            )
                .prop_map(move |(edges, pts, sources)| {
                    let g = Csr::from_edges(n, edges).unwrap();
                    let points = pts
                        .into_iter()
                        .map(|(x, y, z, odd)| match odd {
                            0 => [f64::NAN, 0.0, 0.0],
                            1 => [1e300, 0.0, 0.0],
                            _ => [x as f64 * 0.5, y as f64 * 0.3, z as f64],
                        })
                        .collect();
                    (g, points, sources)
                })
        })
    }

    fn euclid(p: &[[f64; 3]], u: usize, v: usize) -> f64 {
        let (a, b) = (p[u], p[v]);
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    }

    proptest! {
        #[test]
        fn same_bits_as_the_plain_walk((g, p, sources) in graph_and_points()) {
            let len = |u: usize, v: usize| euclid(&p, u, v);
            prop_assert_eq!(
                bits(&dijkstra(&g, &sources, len)),
                bits(&reference(&g, &sources, len, false))
            );
            prop_assert_eq!(
                bits(&TwoRing::new(&g, len).dijkstra(&sources)),
                bits(&reference(&g, &sources, len, true))
            );
        }
    }
}
