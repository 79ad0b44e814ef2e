//! Persistence of maxima (docs/segmentation.md#resolution-stable-seeding):
//! the elder-rule sweep behind [`crate::CapRule::Persistence`] and
//! [`crate::CapRule::Geodesic`], and the Dijkstra distance the latter sweeps.
//!
//! The sweep visits elements in decreasing value (ties: smallest id first)
//! and joins each to its already visited neighbours with a union–find. An
//! element with no visited neighbour is a local maximum and starts a
//! component; when an element joins two or more components, all but the
//! oldest (highest maximum, ties: earliest in the order) die there, and a
//! dead component's maximum gets the persistence `value(maximum) −
//! value(element)`. The oldest maximum of each connected set never dies:
//! its persistence is `+∞`. This is 0-dimensional persistence of the
//! superlevel sets (the merge tree's branch lengths).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use crate::graph::Csr;
use crate::union_find::UnionFind;

/// Persistence of every element: `+∞` for the oldest maximum of each
/// connected set, `value(max) − value(death)` for the other maxima,
/// `−∞` for elements that are not maxima. `neighbors(x, out)` pushes the
/// neighbours of `x` into `out` (cleared before each call).
///
/// Cost: O(n log n) for the order plus O((n + m) α(n)) for the sweep; one
/// scratch `Vec` for the neighbours, no per-element allocation.
pub(crate) fn maxima_persistence(
    value: &[f64],
    mut neighbors: impl FnMut(usize, &mut Vec<u32>),
) -> Vec<f64> {
    let n = value.len();
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_unstable_by(|&a, &b| {
        value[b as usize]
            .total_cmp(&value[a as usize])
            .then(a.cmp(&b))
    });
    let mut rank = vec![0u32; n];
    for (r, &x) in order.iter().enumerate() {
        rank[x as usize] = r as u32;
    }
    let mut pers = vec![f64::NEG_INFINITY; n];
    // The maximum of each component, stored at its root.
    let mut peak = vec![u32::MAX; n];
    let mut uf = UnionFind::new(n);
    let mut nb: Vec<u32> = Vec::new();
    let mut roots: Vec<u32> = Vec::new();
    for &x in &order {
        let x = x as usize;
        nb.clear();
        neighbors(x, &mut nb);
        roots.clear();
        for &y in &nb {
            if rank[y as usize] < rank[x] {
                roots.push(uf.find(y as usize) as u32);
            }
        }
        if roots.is_empty() {
            pers[x] = f64::INFINITY;
            peak[x] = x as u32;
            continue;
        }
        roots.sort_unstable();
        roots.dedup();
        // The oldest component: its maximum comes first in the order.
        let oldest = *roots
            .iter()
            .min_by_key(|&&r| rank[peak[r as usize] as usize])
            .expect("non-empty");
        let keep = peak[oldest as usize];
        for &r in &roots {
            let p = peak[r as usize];
            if p != keep {
                pers[p as usize] = value[p as usize] - value[x];
            }
            uf.union(r as usize, oldest as usize);
        }
        uf.union(x, oldest as usize);
        let root = uf.find(x);
        peak[root] = keep;
    }
    pers
}

/// Multi-source Dijkstra distance from `sources` with edge lengths
/// `length(u, v)`; `+∞` where no source reaches. Ties in the heap are
/// broken by the smaller vertex id, so the result does not depend on
/// anything but the input.
///
/// Cost: O(E log V) with a binary heap of `(distance, vertex)` and lazy
/// deletion. A negative or NaN length is read as 0; an infinite one
/// leaves the edge unused (a vertex reached only through such edges keeps
/// `+∞`, and the persistence sweep then sees it as the farthest).
pub(crate) fn dijkstra(g: &Csr, sources: &[u32], length: impl Fn(usize, usize) -> f64) -> Vec<f64> {
    dijkstra_on(g, sources, length, false)
}

/// [`dijkstra`] that also relaxes, from every vertex `u`, the chord to each
/// neighbour of a neighbour (`length(u, w)` for `w` two hops away): the
/// distance along the graph with a second ring of directions, closer to
/// the surface's geodesic distance than the edge path (whose detour
/// depends on how the surface is triangulated) and never longer. A chord
/// can cut across a fold two edges wide (it is shorter than the surface
/// path there). Used by geodesic levels (decision D89,
/// docs/segmentation.md#geodesic-levels). Cost: O(Σ deg² log V).
pub(crate) fn dijkstra_two_ring(
    g: &Csr,
    sources: &[u32],
    length: impl Fn(usize, usize) -> f64,
) -> Vec<f64> {
    dijkstra_on(g, sources, length, true)
}

fn dijkstra_on(
    g: &Csr,
    sources: &[u32],
    length: impl Fn(usize, usize) -> f64,
    two_ring: bool,
) -> Vec<f64> {
    let n = g.vertex_count();
    let mut dist = vec![f64::INFINITY; n];
    // Non-negative finite f64s order like their bit patterns.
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
            let l = length(u, v as usize);
            // NaN and negative lengths count as 0; +∞ (coordinates so
            // large their squared difference overflows) keeps v unreached
            // through this edge.
            let l = if l >= 0.0 { l } else { 0.0 };
            let nd = d + l;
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn path_valley_has_one_dying_maximum() {
        // Values along a path 0-1-2-3-4: 5 1 3 0 4. Maxima 0 (5), 2 (3), 4 (4).
        // Sweep: 0, 4, 2, 1 (joins 0 and 2: 2 dies at 1, persistence 2),
        // 3 (joins {0,1,2} and 4: 4 dies at 0, persistence 4).
        let v = [5.0, 1.0, 3.0, 0.0, 4.0];
        let p = maxima_persistence(&v, |x, out| {
            if x > 0 {
                out.push(x as u32 - 1);
            }
            if x < 4 {
                out.push(x as u32 + 1);
            }
        });
        assert_eq!(p[0], f64::INFINITY);
        assert_eq!(p[2], 2.0);
        assert_eq!(p[4], 4.0);
        assert_eq!(p[1], f64::NEG_INFINITY);
        assert_eq!(p[3], f64::NEG_INFINITY);
    }

    #[test]
    fn equal_maxima_smallest_id_is_oldest() {
        // 3 1 3 on a path: both ends tie; vertex 0 is older, 2 dies (2).
        let v = [3.0, 1.0, 3.0];
        let p = maxima_persistence(&v, |x, out| {
            if x > 0 {
                out.push(x as u32 - 1);
            }
            if x < 2 {
                out.push(x as u32 + 1);
            }
        });
        assert_eq!((p[0], p[2]), (f64::INFINITY, 2.0));
    }

    #[test]
    fn dijkstra_on_a_weighted_triangle() {
        let g = Csr::from_edges(3, [(0, 1), (1, 2), (0, 2)]).unwrap();
        // Lengths: 0-1 = 1, 1-2 = 1, 0-2 = 5: vertex 2 is reached through 1.
        let d = dijkstra(&g, &[0], |u, v| match (u.min(v), u.max(v)) {
            (0, 1) | (1, 2) => 1.0,
            _ => 5.0,
        });
        assert_eq!(d, vec![0.0, 1.0, 2.0]);
    }

    #[test]
    fn two_ring_takes_the_chord() {
        // A path 0-1-2 bent at a right angle: unit edges, chord √2.
        let g = Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
        let p = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0f64]];
        let len = |u: usize, v: usize| -> f64 {
            (0..3)
                .map(|k| (p[u][k] - p[v][k]).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        assert_eq!(dijkstra(&g, &[0], len), vec![0.0, 1.0, 2.0]);
        assert_eq!(
            dijkstra_two_ring(&g, &[0], len),
            vec![0.0, 1.0, 2f64.sqrt()]
        );
        // Nothing beyond two hops: a path of four unit edges in a line.
        let g = Csr::from_edges(4, [(0, 1), (1, 2), (2, 3)]).unwrap();
        let unit = |u: usize, v: usize| (u as f64 - v as f64).abs();
        assert_eq!(dijkstra_two_ring(&g, &[0], unit), vec![0.0, 1.0, 2.0, 3.0]);
    }
}
