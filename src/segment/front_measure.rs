//! How refinement measures the size of a front ([`FrontMeasure`], decisions
//! D42 and D90; docs/segmentation.md#front-measure): its number of core
//! vertices, the geometric length of its core, or its area (both read from
//! vertex positions).
//!
//! The literal distillation never reads positions; only this optional
//! measure of the refinement does.

use crate::bfg::Bfg;
use crate::graph::{Geometry, Graph, NONE};

/// What [`RefineOptions`](crate::RefineOptions) calls the *size* of a front,
/// the quantity whose changes along a chain cut it
/// (docs/segmentation.md#front-measure).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FrontMeasure {
    /// The number of core vertices (decisions D13, D34). Reads only the BFG.
    #[default]
    Core,
    /// The *perimeter* of the front: the summed Euclidean length of the
    /// graph edges joining two core vertices of the front, in units of the
    /// mean length of all graph edges, rounded, at least 1. On a mesh meshed
    /// `k` times as finely it grows `k`-fold like the core count, but it does
    /// not count vertices, so a front through a densely meshed region is not
    /// "larger" than one through a coarse region of the same girth. Reads
    /// positions; without them (plain [`segment`](crate::segment)) it is
    /// [`FrontMeasure::Core`].
    Perimeter,
    /// The *area* of the front's core (decision D90): each vertex stands
    /// for `√3/12` times the summed squared lengths of its edges (a third
    /// of its triangles on an equilateral mesh), so the measure counts
    /// surface, not vertices. The size profile is the area in units of
    /// the mean vertex area (≈ the core count on a uniform mesh); the
    /// windows of [`WindowScale::FrontSize`](crate::WindowScale::FrontSize)
    /// are read in units of a level's own square — `(√3/2) h²` for bands
    /// of width `h` ([`Bfg::band_width`]), the mean vertex area for BFS
    /// levels — so a chain's median front size is its girth in levels on
    /// geodesic levels too. Without positions it is
    /// [`FrontMeasure::Core`].
    Area,
}

impl FrontMeasure {
    /// `core` or `perimeter`.
    pub fn name(self) -> &'static str {
        match self {
            FrontMeasure::Core => "core",
            FrontMeasure::Perimeter => "perimeter",
            FrontMeasure::Area => "area",
        }
    }
}

impl std::str::FromStr for FrontMeasure {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "core" => Ok(FrontMeasure::Core),
            "perimeter" => Ok(FrontMeasure::Perimeter),
            "area" => Ok(FrontMeasure::Area),
            _ => Err(format!(
                "unknown front measure {s:?} (expected core, perimeter or area)"
            )),
        }
    }
}

/// The size of every front of `bfg` under `measure` (see [`FrontMeasure`]).
/// `Perimeter` needs `geometry` (one position per graph vertex); with `None`,
/// or on a graph whose edges all have length 0 (or non-finite lengths), it
/// falls back to core counts. Only edges of finite length count. O(V + E).
pub(super) fn front_sizes<G: Graph + ?Sized>(
    graph: &G,
    bfg: &Bfg,
    geometry: Option<&dyn Geometry>,
    measure: FrontMeasure,
) -> Vec<usize> {
    let f = bfg.front_count();
    let counts = || (0..f).map(|x| bfg.core(x).len()).collect();
    if let (FrontMeasure::Area, Some(p)) = (measure, geometry) {
        return match front_areas(graph, bfg, p) {
            Some((area, mean)) => area_profile(&area, mean),
            None => counts(),
        };
    }
    let (FrontMeasure::Perimeter, Some(p)) = (measure, geometry) else {
        return counts();
    };
    let mut core_of = vec![NONE; graph.vertex_count()];
    for x in 0..f {
        for &v in bfg.core(x) {
            core_of[v as usize] = x as u32;
        }
    }
    let mut length = vec![0.0f64; f];
    let (mut total, mut edges) = (0.0f64, 0usize);
    for v in 0..graph.vertex_count() {
        let pv = p.position(v);
        for w in graph.neighbors(v) {
            if w <= v {
                continue;
            }
            let pw = p.position(w);
            let d = ((pv[0] - pw[0]).powi(2) + (pv[1] - pw[1]).powi(2) + (pv[2] - pw[2]).powi(2))
                .sqrt();
            if !d.is_finite() {
                continue;
            }
            total += d;
            edges += 1;
            let x = core_of[v];
            if x != NONE && x == core_of[w] {
                length[x as usize] += d;
            }
        }
    }
    let unit = total / edges.max(1) as f64;
    if !(unit > 0.0 && unit.is_finite()) {
        return counts();
    }
    length
        .iter()
        .map(|&l| ((l / unit).round() as usize).max(1))
        .collect()
}

/// The size profile of every front (as [`front_sizes`]) and, under
/// [`FrontMeasure::Area`] with positions, every front's area in units of a
/// level's square (see [`FrontMeasure::Area`]), the unit the windows are
/// converted with; `None` otherwise (the windows use core counts). The
/// areas are computed once for both. O(V + E).
pub(super) fn sizes_and_windows<G: Graph + ?Sized>(
    graph: &G,
    bfg: &Bfg,
    geometry: Option<&dyn Geometry>,
    measure: FrontMeasure,
) -> (Vec<usize>, Option<Vec<f64>>) {
    let area = match (measure, geometry) {
        (FrontMeasure::Area, Some(p)) => front_areas(graph, bfg, p),
        _ => None,
    };
    let Some((area, mean)) = area else {
        return (front_sizes(graph, bfg, geometry, measure), None);
    };
    let unit = match bfg.band_width() {
        Some(h) if (h * h).is_normal() => 3f64.sqrt() / 2.0 * h * h,
        _ => mean,
    };
    (
        area_profile(&area, mean),
        Some(area.iter().map(|&a| a / unit).collect()),
    )
}

/// Areas in mean vertex areas, rounded, at least 1.
fn area_profile(area: &[f64], mean: f64) -> Vec<usize> {
    area.iter()
        .map(|&a| ((a / mean).round() as usize).max(1))
        .collect()
}

/// Per front, the summed vertex areas of its core (`√3/12 · Σ e²` over each
/// vertex's edges of finite length), and the mean vertex area over all
/// vertices; `None` when that mean is 0 or not finite.
fn front_areas<G: Graph + ?Sized>(
    graph: &G,
    bfg: &Bfg,
    p: &dyn Geometry,
) -> Option<(Vec<f64>, f64)> {
    let n = graph.vertex_count();
    let k = 3f64.sqrt() / 12.0;
    let vertex_area: Vec<f64> = (0..n)
        .map(|v| {
            let pv = p.position(v);
            let sq: f64 = graph
                .neighbors(v)
                .map(|w| {
                    let pw = p.position(w);
                    (pv[0] - pw[0]).powi(2) + (pv[1] - pw[1]).powi(2) + (pv[2] - pw[2]).powi(2)
                })
                .filter(|d2| d2.is_finite())
                .sum();
            k * sq
        })
        .collect();
    let total: f64 = vertex_area.iter().sum();
    let area = (0..bfg.front_count())
        .map(|x| bfg.core(x).iter().map(|&v| vertex_area[v as usize]).sum())
        .collect();
    let mean = total / n.max(1) as f64;
    (mean > 0.0 && mean.is_finite()).then_some((area, mean))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::Csr;

    /// A ladder: rungs (0,1), (2,3), (4,5) at x = 0, 1, 2, 3 long; rails
    /// along x, 1 long; seeded at 0 and 1, so the levels are the rungs.
    fn ladder() -> (Csr, Vec<[f64; 3]>, Bfg) {
        let g =
            Csr::from_edges(6, [(0, 1), (2, 3), (4, 5), (0, 2), (2, 4), (1, 3), (3, 5)]).unwrap();
        let pos = (0..6)
            .map(|v| [(v / 2) as f64, 3.0 * (v % 2) as f64, 0.0])
            .collect();
        let b = Bfg::new(&g, &[0, 1]).unwrap();
        (g, pos, b)
    }

    #[test]
    fn perimeter_of_a_ladder_by_hand() {
        // A ladder: rungs (0,1), (2,3), (4,5) at x = 0, 1, 2; rails along x.
        // Seeded at 0 and 1 the levels are the rungs, each one front of two
        // core vertices joined by a rung of length 3. Edges: 3 rungs of 3 and
        // 4 rails of 1, mean 13/7; each front's perimeter 3 / (13/7) = 1.6 → 2.
        let (g, pos, b) = ladder();
        assert_eq!(b.front_count(), 3);
        let s = front_sizes(&g, &b, Some(&pos), FrontMeasure::Perimeter);
        assert_eq!(s, vec![2, 2, 2]);
        // Rungs of length 10: mean (30 + 4) / 7, 10 / (34/7) = 2.06 → 2;
        // the middle rung alone 20 long: mean (40 + 4)/7, 20·7/44 = 3.2 → 3,
        // the others 10·7/44 = 1.6 → 2.
        let mut wide = pos.clone();
        for v in [1, 5] {
            wide[v][1] = 10.0;
        }
        wide[3][1] = 20.0;
        let s = front_sizes(&g, &b, Some(&wide), FrontMeasure::Perimeter);
        // rail lengths change too: |(1,20)-(0,10)| = √101 and |(2,10)-(1,20)|
        // = √101; mean (10+20+10+1+1+2√101)/7 = 8.87; 10/8.87 → 1, 20/8.87 → 2.
        assert_eq!(s, vec![1, 2, 1]);
        // Core counts, and the fallback without positions.
        assert_eq!(
            front_sizes(&g, &b, None, FrontMeasure::Perimeter),
            vec![2, 2, 2]
        );
        assert_eq!(
            front_sizes(&g, &b, Some(&pos), FrontMeasure::Core),
            vec![2, 2, 2]
        );
    }

    #[test]
    fn area_of_a_ladder_by_hand() {
        // The ladder of the test above (rungs 3 long, rails 1): Σ e² is
        // 9 + 1 = 10 at the four end vertices and 9 + 1 + 1 = 11 at the two
        // middle ones; fronts (the rungs) 20k, 22k, 20k with k = √3/12,
        // the mean vertex area 62k/6. Profile: 1.94, 2.13, 1.94 → 2, 2, 2;
        // windows on BFS levels in mean vertex areas: 120/62, 132/62, 120/62.
        let (g, pos, b) = ladder();
        let (s, w) = sizes_and_windows(&g, &b, Some(&pos), FrontMeasure::Area);
        assert_eq!(s, vec![2, 2, 2]);
        let w = w.unwrap();
        for (got, want) in w.iter().zip([120.0 / 62.0, 132.0 / 62.0, 120.0 / 62.0]) {
            assert!((got - want).abs() < 1e-12, "{got} vs {want}");
        }
        // Without positions, or under another measure: no window sizes.
        assert_eq!(
            sizes_and_windows(&g, &b, None, FrontMeasure::Area),
            (vec![2, 2, 2], None)
        );
        assert!(sizes_and_windows(&g, &b, Some(&pos), FrontMeasure::Core)
            .1
            .is_none());
    }

    #[test]
    fn perimeter_does_not_change_with_scale() {
        let g =
            Csr::from_edges(6, [(0, 1), (2, 3), (4, 5), (0, 2), (2, 4), (1, 3), (3, 5)]).unwrap();
        let pos: Vec<[f64; 3]> = (0..6)
            .map(|v| [(v / 2) as f64 * 1.3, (v % 2) as f64 * (2.0 + v as f64), 0.0])
            .collect();
        let b = Bfg::new(&g, &[0, 1]).unwrap();
        let s = front_sizes(&g, &b, Some(&pos), FrontMeasure::Perimeter);
        for k in [1e-3, 7.0, 1e6] {
            let scaled: Vec<[f64; 3]> = pos.iter().map(|q| q.map(|c| c * k)).collect();
            assert_eq!(
                front_sizes(&g, &b, Some(&scaled), FrontMeasure::Perimeter),
                s
            );
        }
    }

    #[test]
    fn names_round_trip() {
        for m in [
            FrontMeasure::Core,
            FrontMeasure::Perimeter,
            FrontMeasure::Area,
        ] {
            assert_eq!(m.name().parse::<FrontMeasure>(), Ok(m));
        }
        assert!("volume".parse::<FrontMeasure>().is_err());
    }
}
