//! Geodesic levels (docs/segmentation.md#geodesic-levels, decision D89):
//! BFG levels read from the distance along the graph's edges, in bands of a
//! fixed width, instead of the hop count.
//!
//! A BFS level counts edges, so the same surface meshed coarser or finer —
//! or just triangulated differently — has other level sets. Bands of the
//! distance `d` along the surface (a Dijkstra over edges and two-hop
//! chords, `dijkstra::TwoRing`) are a property of the surface
//! up to the path's detour, but two neighbours may lie more than one band apart
//! where an edge is longer than the band. The levels used are therefore
//! the largest function below `⌊d / h⌋` that changes by at most one along
//! every edge,
//!
//! `L(v) = min over u of (⌊d(u) / h⌋ + hops(u, v))`,
//!
//! which is `⌊d / h⌋` wherever the mesh is finer than the band and falls
//! back to hop counting where it is coarser. Every edge then joins equal
//! or consecutive levels, and every vertex at a level above 0 is joined,
//! within its level, to one with a neighbour a level lower (follow `d`'s
//! shortest-path tree down), so the BFG built on `L` keeps SPEC §2's
//! invariants I1–I3 and I5.

use crate::graph::{Csr, NONE};

/// How the final BFG of [`crate::auto_bfg`] measures its levels
/// ([`crate::SeedOptions::levels`]; decision D89,
/// docs/segmentation.md#geodesic-levels).
///
/// Odd input: a graph without positions ([`crate::topo_bfg`]) always
/// counts hops; a component whose largest distance is 0 or not finite (a
/// single vertex, coincident positions) has every vertex at level 0 that
/// the distances reach, and hop levels beyond.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum LevelRule {
    /// BFS levels, one hop each (SPEC §1; the default).
    #[default]
    Hops,
    /// Bands of the distance from the final seeds (a multi-source Dijkstra
    /// on Euclidean edge lengths and the chords to each vertex's second
    /// ring of neighbours, which the seeding's Dijkstra then uses too):
    /// `k` bands across
    /// the largest distance of the graph, so a band's width is a share of
    /// the shape, not of its edges; where an edge is longer than a band the
    /// levels count hops instead (see the module `levels.rs`). `k ≤ 0` or
    /// NaN is one band (every reached vertex at level 0, then hops).
    Geodesic(f64),
}

impl LevelRule {
    /// `hops` or `geodesic:k`.
    pub fn name(self) -> String {
        match self {
            LevelRule::Hops => "hops".into(),
            LevelRule::Geodesic(k) => format!("geodesic:{k}"),
        }
    }
}

impl std::str::FromStr for LevelRule {
    type Err = String;
    /// Parses [`LevelRule::name`]'s forms; `k` must be a finite number > 0.
    ///
    /// ```
    /// use bfg::LevelRule;
    /// assert_eq!("geodesic:64".parse::<LevelRule>(), Ok(LevelRule::Geodesic(64.0)));
    /// assert_eq!("hops".parse::<LevelRule>(), Ok(LevelRule::Hops));
    /// assert!("geodesic:0".parse::<LevelRule>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, String> {
        if s == "hops" {
            return Ok(LevelRule::Hops);
        }
        match s.split_once(':').map(|(n, k)| (n, k.parse::<f64>())) {
            Some(("geodesic", Ok(k))) if k.is_finite() && k > 0.0 => Ok(LevelRule::Geodesic(k)),
            _ => Err(format!(
                "unknown level rule {s:?} (expected hops or geodesic:K with K a number > 0)"
            )),
        }
    }
}

/// The levels `L` above for the distances `dist` (`+∞` where no source
/// reaches) and band width `width`. A vertex with an infinite distance
/// that an edge joins to a reached one (a `+∞` edge length) gets its level
/// from the hops; a vertex of a component no source reaches gets [`NONE`].
/// Sources must have distance 0 (they get level 0; so does every vertex
/// within `width` of one). A non-finite or non-positive `width` gives level
/// 0 to every finite distance. Bands are capped at the vertex count (no
/// level can be higher).
///
/// Returns the levels and the reached vertices grouped by level in
/// increasing order (the order the BFS settles them), which is the queue
/// `Bfg::build_on_levels` traverses.
///
/// Cost: O(V + E), one pass over the bands (a counting sort) and one
/// multi-start BFS; three `Vec`s of V entries.
pub(crate) fn banded_levels(g: &Csr, dist: &[f64], width: f64) -> (Vec<u32>, Vec<u32>) {
    let n = g.vertex_count();
    let cap = n.min(NONE as usize - 1) as u32;
    let mut lev: Vec<u32> = dist
        .iter()
        .map(|&d| {
            if !d.is_finite() {
                NONE
            } else if width > 0.0 && width.is_finite() {
                // Saturating float-to-int cast; NaN cannot occur here.
                ((d / width).floor() as u32).min(cap)
            } else {
                0
            }
        })
        .collect();
    // Counting sort of the vertices by band (ties: ascending id).
    let top = lev
        .iter()
        .filter(|&&l| l != NONE)
        .max()
        .copied()
        .unwrap_or(0) as usize;
    let mut start = vec![0usize; top + 2];
    for &l in &lev {
        if l != NONE {
            start[l as usize + 1] += 1;
        }
    }
    for i in 0..=top {
        start[i + 1] += start[i];
    }
    let mut order = vec![0u32; start[top + 1]];
    let mut fill = start.clone();
    for (v, &l) in lev.iter().enumerate() {
        if l != NONE {
            order[fill[l as usize]] = v as u32;
            fill[l as usize] += 1;
        }
    }
    drop(fill);
    // Level by level: the vertices lowered to `l` by a neighbour at `l - 1`,
    // then those whose band is `l` and that no neighbour lowered.
    let (offsets, targets) = g.raw_parts();
    let mut cur: Vec<u32> = Vec::new();
    let mut next: Vec<u32> = Vec::new();
    let mut settled: Vec<u32> = Vec::with_capacity(order.len());
    let mut l = 0usize;
    while l <= top || !cur.is_empty() {
        if l <= top {
            cur.extend(
                order[start[l]..start[l + 1]]
                    .iter()
                    .copied()
                    .filter(|&v| lev[v as usize] as usize == l),
            );
        }
        let up = l as u32 + 1;
        for &u in &cur {
            let u = u as usize;
            for &w in &targets[offsets[u]..offsets[u + 1]] {
                if lev[w as usize] > up {
                    lev[w as usize] = up;
                    next.push(w);
                }
            }
        }
        settled.extend_from_slice(&cur);
        std::mem::swap(&mut cur, &mut next);
        next.clear();
        l += 1;
    }
    (lev, settled)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn path(n: usize) -> Csr {
        Csr::from_edges(n, (0..n - 1).map(|i| (i, i + 1))).unwrap()
    }

    #[test]
    fn bands_where_the_graph_is_finer_than_the_band() {
        // A path with unit edges from vertex 0, bands of 2.5: ⌊d / 2.5⌋.
        let d: Vec<f64> = (0..8).map(|i| i as f64).collect();
        let (lev, order) = banded_levels(&path(8), &d, 2.5);
        assert_eq!(lev, [0, 0, 0, 1, 1, 2, 2, 2]);
        assert_eq!(order, [0, 1, 2, 3, 4, 5, 6, 7]);
    }

    #[test]
    fn hops_where_an_edge_is_longer_than_the_band() {
        // Edge lengths 1, 10, 1: distances 0, 1, 11, 12. Bands of 2 would
        // give 0, 0, 5, 6; the envelope makes them 0, 0, 1, 2.
        let d = [0.0, 1.0, 11.0, 12.0];
        let (lev, order) = banded_levels(&path(4), &d, 2.0);
        assert_eq!(lev, [0, 0, 1, 2]);
        assert_eq!(order, [0, 1, 2, 3]);
    }

    #[test]
    fn unreached_components_and_infinite_edges() {
        // 0-1-2 with d(2) = ∞ (an infinite edge), 3-4 not reached at all.
        let g = Csr::from_edges(5, [(0, 1), (1, 2), (3, 4)]).unwrap();
        let inf = f64::INFINITY;
        let d = [0.0, 5.0, inf, inf, inf];
        let (lev, order) = banded_levels(&g, &d, 1.0);
        assert_eq!(lev, [0, 1, 2, NONE, NONE]);
        // Vertex 2 (infinite distance) is settled by the hops; 3, 4 never.
        assert_eq!(order, [0, 1, 2]);
    }

    #[test]
    fn degenerate_widths_give_one_band() {
        let d = [0.0, 1.0, 2.0];
        for w in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(banded_levels(&path(3), &d, w).0, [0, 0, 0]);
        }
    }

    #[test]
    fn bands_are_capped_at_the_vertex_count() {
        // A tiny width would ask for ~1e12 bands; levels stay hop-bounded.
        let d = [0.0, 1.0, 2.0];
        assert_eq!(banded_levels(&path(3), &d, 1e-12).0, [0, 1, 2]);
    }
}
