//! Automatic seeding (docs/algorithms.md#automatic-seeding): AutoBFG (Algorithm 3) and TopoBFG
//! (Algorithm 4). Both run a *primer* BFG from one vertex per connected
//! component, distil it, and seed the *final* BFG at the tips of the primer's
//! caps — two traversals in all.

use std::borrow::Cow;

use crate::bfg::{Bfg, FrontKind};
use crate::components::Components;
use crate::dijkstra::{dijkstra, TwoRing};
use crate::distill::{DistillRule, RoundTrace};
use crate::graph::{Csr, Geometry, Graph};
use crate::levels::{banded_levels, LevelRule};
use crate::persistence::maxima_persistence;
use crate::rng::SplitMix64;

/// Which vertices of each primer cap seed the final BFG (docs/algorithms.md#tip-rules).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum TipRule {
    /// The cap's own level-set vertices (the default).
    #[default]
    Core,
    /// All of `vert(cap)`: core and absorbed (the dissertation's words).
    Vert,
    /// The vertices of `vert(cap)` at the highest primer level in it.
    Deepest,
}

impl TipRule {
    /// `core`, `vert` or `deepest`.
    pub fn name(self) -> &'static str {
        match self {
            TipRule::Core => "core",
            TipRule::Vert => "vert",
            TipRule::Deepest => "deepest",
        }
    }
}

impl std::str::FromStr for TipRule {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "core" => Ok(TipRule::Core),
            "vert" => Ok(TipRule::Vert),
            "deepest" => Ok(TipRule::Deepest),
            _ => Err(format!(
                "unknown tip rule {s:?} (expected core, vert or deepest)"
            )),
        }
    }
}

/// Which caps of the primer BFG seed the final BFG
/// (docs/segmentation.md#resolution-stable-seeding).
///
/// [`CapRule::Sigma`] is AutoBFG as SPEC §4 has it; the others are beyond
/// the dissertation and aim at seeds that stay the same when the same
/// surface is meshed finer or coarser (decision D61; the refined pipeline
/// uses [`CapRule::Geodesic`], [`SeedOptions::refined`], D62). `τ` is a
/// share of the component's depth (deepest primer level) or of its largest
/// geodesic distance, so the rules are scale-free: a 4× subdivision doubles
/// every branch and the depth alike.
///
/// Odd input, for every rule: seeding is per connected component (each its
/// own primer seed, depth and threshold); a component without a surviving
/// cap (a single vertex, a cycle whose top is not a cap, `τ` too large) is
/// seeded at its primer seed alone, as SPEC §4 does when the primer has no
/// tips. `τ ≤ 0` keeps every cap (every maximum); `τ > 1` or NaN keeps only
/// the oldest of each component. Ties — equal levels or distances — are
/// broken by the smallest front or vertex id, and nothing depends on
/// hashing, threads or time, so the same input gives the same seeds on
/// every run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum CapRule {
    /// The caps of the σ-distilled primer (SPEC §4, the default).
    #[default]
    Sigma,
    /// The caps of the *undistilled* primer whose branch rises at least
    /// `τ × depth` levels above the level where it merges into an older
    /// branch (0-dimensional persistence of the level on the primer's front
    /// graph; elder rule: the higher cap is older, ties the smaller front
    /// id, i.e. the smaller vertex id). The deepest cap of each component
    /// always survives. Cost: O(F log F) on top of the primer.
    Persistence(f64),
    /// [`CapRule::Persistence`] applied to the σ-distilled primer's caps.
    SigmaPersistence(f64),
    /// No primer caps: the final seeds are the maxima of the geodesic
    /// distance from the primer seed (Dijkstra with Euclidean edge lengths;
    /// [`topo_bfg`] has no geometry and uses unit lengths) whose persistence
    /// is at least `τ ×` the component's largest distance, one vertex each
    /// ([`TipRule`] does not apply). The farthest vertex of each component
    /// always survives. Cost: O(E log V).
    Geodesic(f64),
}

impl CapRule {
    /// `sigma`, `persist:τ`, `sigma-persist:τ` or `geodesic:τ`.
    pub fn name(self) -> String {
        match self {
            CapRule::Sigma => "sigma".into(),
            CapRule::Persistence(t) => format!("persist:{t}"),
            CapRule::SigmaPersistence(t) => format!("sigma-persist:{t}"),
            CapRule::Geodesic(t) => format!("geodesic:{t}"),
        }
    }
}

impl std::str::FromStr for CapRule {
    type Err = String;
    /// Parses [`CapRule::name`]'s forms; `τ` must be a finite number ≥ 0.
    ///
    /// ```
    /// use bfg::CapRule;
    /// assert_eq!("persist:0.1".parse::<CapRule>(), Ok(CapRule::Persistence(0.1)));
    /// assert!("geodesic:-1".parse::<CapRule>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, String> {
        match crate::distill::parse_rule(s, &["persist", "sigma-persist", "geodesic"]) {
            Some((None, _)) => Ok(CapRule::Sigma),
            Some((Some(0), t)) => Ok(CapRule::Persistence(t)),
            Some((Some(1), t)) => Ok(CapRule::SigmaPersistence(t)),
            Some((Some(_), t)) => Ok(CapRule::Geodesic(t)),
            None => Err(format!(
                "unknown cap rule {s:?} (expected sigma, persist:T, sigma-persist:T or geodesic:T with T a number >= 0)"
            )),
        }
    }
}

/// Options of [`auto_bfg`] and [`topo_bfg`]. The default is SPEC §4.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SeedOptions {
    /// How primer caps become final seeds.
    pub tips: TipRule,
    /// Which primer caps seed the final BFG.
    pub caps: CapRule,
    /// How the final BFG is distilled ([`DistillRule::Sigma`], SPEC §3, by
    /// default). The primer, where a [`CapRule`] distils it, always uses σ.
    pub distill: DistillRule,
    /// How the final BFG's levels are measured ([`LevelRule::Hops`], SPEC
    /// §1, by default). The primer always counts hops.
    pub levels: LevelRule,
}

impl SeedOptions {
    /// The refined pipeline's seeding: what `bfg segment` without
    /// `--literal` and `bfg_mesh::analyse::AnalyseOptions::default()` use
    /// (decision D62, docs/segmentation.md#resolution-stable-seeding):
    /// core tips, [`CapRule::Geodesic`] with τ = 0.2, σ distillation of the
    /// final BFG. [`SeedOptions::default`] stays SPEC §4.
    ///
    /// ```
    /// use bfg::{CapRule, SeedOptions};
    /// assert_eq!(SeedOptions::refined().caps, CapRule::Geodesic(0.2));
    /// assert_eq!(SeedOptions::default().caps, CapRule::Sigma);
    /// ```
    pub fn refined() -> SeedOptions {
        SeedOptions {
            caps: CapRule::Geodesic(0.2),
            ..SeedOptions::default()
        }
    }

    /// [`SeedOptions::refined`] with the final BFG on geodesic levels,
    /// [`LevelRule::Geodesic`]`(10)` (decision D89,
    /// docs/segmentation.md#geodesic-levels): 10 bands across the
    /// largest surface distance from the seeds, chosen on half A of the
    /// Princeton benchmark's classes and reported on half B. An option, not
    /// the default; pair it with
    /// [`RefineOptions::geodesic_levels`](crate::RefineOptions::geodesic_levels).
    ///
    /// ```
    /// use bfg::{LevelRule, SeedOptions};
    /// assert_eq!(SeedOptions::geodesic_levels().levels, LevelRule::Geodesic(10.0));
    /// assert_eq!(SeedOptions::refined().levels, LevelRule::Hops);
    /// ```
    pub fn geodesic_levels() -> SeedOptions {
        SeedOptions {
            levels: LevelRule::Geodesic(10.0),
            ..SeedOptions::refined()
        }
    }
}

/// What happened in one connected component.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ComponentRun {
    /// Smallest vertex id of the component (components come in this order).
    pub first_vertex: u32,
    /// Number of vertices.
    pub vertex_count: usize,
    /// The primer seed.
    pub primer_seed: u32,
    /// Number of final seeds (tips) from this component.
    pub tip_count: usize,
    /// True when the primer had no tips (it distilled to a single cap holding
    /// the seed, or to a lone front) and the final BFG is the primer's.
    pub final_is_primer: bool,
    /// Distillation rounds of the primer (0 when the [`CapRule`] does not
    /// distil it).
    pub primer_rounds: u32,
    /// Distillation rounds of the final BFG (equal to `primer_rounds` when
    /// `final_is_primer` under [`CapRule::Sigma`] and
    /// [`CapRule::SigmaPersistence`], which distil the primer by σ too).
    pub distill_rounds: u32,
}

/// The result of [`auto_bfg`] or [`topo_bfg`]: the final distilled BFG and
/// how it was reached.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// The final, distilled BFG; fronts numbered component by component.
    pub bfg: Bfg,
    /// Distillation rounds of the final BFG, the maximum over components (0
    /// for a graph without vertices, where nothing is distilled).
    pub distill_rounds: u32,
    /// One entry per connected component, in order of smallest vertex id.
    pub components: Vec<ComponentRun>,
    /// The final BFG's seeds.
    pub final_seeds: Vec<u32>,
    /// The final distillation, round by round.
    pub trace: Vec<RoundTrace>,
}

/// AutoBFG (Algorithm 3): per connected component, the primer seed is the
/// vertex nearest (Euclidean) to the mean position of the component's
/// vertices (ties: smallest id); the final BFG is seeded at the distilled
/// primer's cap tips and distilled.
///
/// Invariant to rigid motions of `geometry` (up to floating-point rounding
/// on near-ties). A graph without vertices gives an empty BFG.
///
/// Cost: two BFG traversals, O(V + E); a third traversal (component
/// labelling) only when the graph is not connected. [`CapRule::Geodesic`]
/// replaces the primer BFG by a Dijkstra from the primer seed (O(E log V)),
/// and [`LevelRule::Geodesic`] adds one from the final seeds before the
/// final BFG; with geodesic levels both Dijkstras walk the edges and the
/// two-hop chords, whose deduplicated targets and lengths are built once
/// (O(Σ deg²), about 220 bytes a vertex of a triangle mesh) and shared.
///
/// ```
/// use bfg::{auto_bfg, Csr, SeedOptions};
/// // A path of 7 vertices on the x axis: the primer seed is the middle one,
/// // its caps are the two ends, and the final BFG runs between them.
/// let g = Csr::from_edges(7, (0..6).map(|i| (i, i + 1))).unwrap();
/// let pos: Vec<[f64; 3]> = (0..7).map(|i| [i as f64, 0.0, 0.0]).collect();
/// let a = auto_bfg(&g, &pos, &SeedOptions::default());
/// assert_eq!(a.components[0].primer_seed, 3);
/// assert_eq!(a.final_seeds, vec![0, 6]);
/// assert_eq!(a.bfg.kind_counts(), [0, 2, 5, 0]);
/// ```
pub fn auto_bfg<G, P>(graph: &G, geometry: &P, opts: &SeedOptions) -> Analysis
where
    G: Graph + ?Sized,
    P: Geometry + ?Sized,
{
    let csr = as_csr(graph);
    let pos = |v: usize| geometry.position(v);
    run(&csr, opts, Some(&pos), |comps| {
        (0..comps.count())
            .map(|c| nearest_to_mean(comps.vertices_of(c), geometry))
            .collect()
    })
}

/// TopoBFG (Algorithm 4): like [`auto_bfg`] but the primer seed of each
/// component is drawn at random — SplitMix64 seeded with `seed`, one draw per
/// component in component order, index `next_u64() mod n_c` into the
/// component's vertices sorted by id. Reads no geometry at all.
///
/// Cost: as [`auto_bfg`].
///
/// ```
/// use bfg::{topo_bfg, Csr, SeedOptions};
/// let g = Csr::from_edges(7, (0..6).map(|i| (i, i + 1))).unwrap();
/// let a = topo_bfg(&g, 0, &SeedOptions::default());
/// // Whatever the primer seed, the final BFG of a path runs end to end.
/// assert_eq!(a.bfg.kind_counts()[1], 2);
/// assert_eq!(a.bfg.loops(), 0);
/// ```
pub fn topo_bfg<G: Graph + ?Sized>(graph: &G, seed: u64, opts: &SeedOptions) -> Analysis {
    let csr = as_csr(graph);
    run(&csr, opts, None, |comps| {
        let mut rng = SplitMix64::new(seed);
        (0..comps.count())
            .map(|c| {
                let vs = comps.vertices_of(c);
                vs[(rng.next_u64() % vs.len() as u64) as usize]
            })
            .collect()
    })
}

fn as_csr<G: Graph + ?Sized>(graph: &G) -> Cow<'_, Csr> {
    match graph.as_csr() {
        Some(c) => Cow::Borrowed(c),
        None => Cow::Owned(Csr::from_graph(graph)),
    }
}

/// The vertex of `vs` nearest to their mean position (ties: first in `vs`).
fn nearest_to_mean<P: Geometry + ?Sized>(vs: &[u32], geometry: &P) -> u32 {
    let mut sum = [0.0f64; 3];
    for &v in vs {
        let p = geometry.position(v as usize);
        for k in 0..3 {
            sum[k] += p[k];
        }
    }
    let n = vs.len() as f64;
    let mean = sum.map(|s| s / n);
    let mut best = vs[0];
    let mut best_d = f64::INFINITY;
    for &v in vs {
        let p = geometry.position(v as usize);
        let d = (p[0] - mean[0]).powi(2) + (p[1] - mean[1]).powi(2) + (p[2] - mean[2]).powi(2);
        if d < best_d {
            best_d = d;
            best = v;
        }
    }
    best
}

type Positions<'a> = Option<&'a dyn Fn(usize) -> [f64; 3]>;

/// What the first traversal left for the cap rule: the primer BFG, or for
/// [`CapRule::Geodesic`]`(τ)` the Dijkstra distances from the primer seeds
/// and `τ`.
enum Primer {
    Bfg(Box<Bfg>),
    Distances(Vec<f64>, f64),
}

fn run(
    g: &Csr,
    opts: &SeedOptions,
    positions: Positions<'_>,
    primer_seeds: impl Fn(&Components) -> Vec<u32>,
) -> Analysis {
    let n = g.vertex_count();
    if n == 0 {
        return Analysis {
            bfg: Bfg::empty(),
            distill_rounds: 0,
            components: Vec::new(),
            final_seeds: Vec::new(),
            trace: Vec::new(),
        };
    }
    // Assume the graph is connected: then one primer traversal (or, for the
    // geodesic rule, the Dijkstra it needs anyway) tells, and a connected
    // graph pays no component labelling.
    let single = Components::single(n);
    let seeds = primer_seeds(&single);
    // The positions, copied once where a Dijkstra will read them (one
    // indexed load per relaxation instead of a dynamic call).
    let needs_distances =
        matches!(opts.caps, CapRule::Geodesic(_)) || matches!(opts.levels, LevelRule::Geodesic(_));
    let points: Option<Vec<[f64; 3]>> = positions
        .filter(|_| needs_distances)
        .map(|p| (0..n).map(p).collect());
    let length = |u: usize, v: usize| points.as_ref().map_or(1.0, |q| distance(q[u], q[v]));
    // Geodesic levels read distances with the two-ring chords (D89), the
    // seeding's included; the default (BFS levels) uses the edge path.
    // The chords and their lengths are built once and shared by every
    // Dijkstra of this run (the seeding's and the levels').
    let two_ring = (matches!(opts.levels, LevelRule::Geodesic(_)) && points.is_some())
        .then(|| TwoRing::new(g, length));
    let distances = |seeds: &[u32]| match &two_ring {
        Some(ring) => ring.dijkstra(seeds),
        None => dijkstra(g, seeds, length),
    };
    let (comps, seeds, primer) = match opts.caps {
        CapRule::Geodesic(tau) => {
            // No primer BFG: the distances alone say whether the graph is
            // connected (an infinite edge length can hide that; then the
            // component labelling below finds one component all the same).
            let dist = distances(&seeds);
            if dist.iter().all(|d| d.is_finite()) {
                (single, seeds, Primer::Distances(dist, tau))
            } else {
                drop(dist);
                let comps = Components::new(g);
                let seeds = primer_seeds(&comps);
                let dist = distances(&seeds);
                (comps, seeds, Primer::Distances(dist, tau))
            }
        }
        _ => {
            let primer = build(g, &seeds, None, None);
            if primer.unreached().is_empty() {
                (single, seeds, Primer::Bfg(Box::new(primer)))
            } else {
                drop(primer);
                let comps = Components::new(g);
                let seeds = primer_seeds(&comps);
                let primer = build(g, &seeds, Some(&comps), None);
                (comps, seeds, Primer::Bfg(Box::new(primer)))
            }
        }
    };
    let grouped = comps.count() > 1;

    // Tips per component.
    let mut tips: Vec<u32> = Vec::new();
    let mut tip_count = vec![0usize; comps.count()];
    let mut primer_rounds = vec![0u32; comps.count()];
    match primer {
        Primer::Distances(dist, tau) => {
            let mut far = vec![0.0f64; comps.count()];
            for (v, &d) in dist.iter().enumerate() {
                let c = comps.of[v] as usize;
                far[c] = far[c].max(d);
            }
            let pers =
                maxima_persistence(&dist, |v, out| out.extend_from_slice(g.neighbors_slice(v)));
            for (v, &p) in pers.iter().enumerate() {
                let c = comps.of[v] as usize;
                if survives(p, tau, far[c]) && v as u32 != seeds[c] {
                    tips.push(v as u32);
                    tip_count[c] += 1;
                }
            }
        }
        Primer::Bfg(primer) => {
            let primer = *primer;
            let rule = opts.caps;
            let primer = match rule {
                CapRule::Persistence(_) => primer,
                _ => {
                    let d = primer.into_distilled();
                    primer_rounds = d.group_rounds;
                    d.bfg
                }
            };
            let keep = match rule {
                CapRule::Persistence(t) | CapRule::SigmaPersistence(t) => {
                    persistent_caps(&primer, comps.count(), t)
                }
                _ => (0..primer.front_count())
                    .map(|f| primer.kind(f) == FrontKind::Cap)
                    .collect(),
            };
            collect_tips(&primer, &keep, &seeds, opts.tips, &mut tips, &mut tip_count);
        }
    }
    let mut final_seeds = tips;
    for (c, &k) in tip_count.iter().enumerate() {
        if k == 0 {
            // The final BFG is the primer: seeding it again at the primer seed
            // rebuilds the same BFG, and distilling that repeats the primer's
            // distillation exactly (same fronts, same rounds).
            final_seeds.push(seeds[c]);
        }
    }
    final_seeds.sort_unstable();
    final_seeds.dedup();

    let group = grouped.then_some(&comps);
    let fin = match (opts.levels, positions) {
        (LevelRule::Geodesic(k), Some(_)) => {
            let dist = distances(&final_seeds);
            let far = dist
                .iter()
                .filter(|d| d.is_finite())
                .fold(0.0f64, |a, &d| a.max(d));
            let width = far / k;
            let (levels, order) = banded_levels(g, &dist, width);
            drop(dist);
            build(g, &final_seeds, group, Some((&levels, order, width)))
        }
        _ => build(g, &final_seeds, group, None),
    }
    .into_distilled_with(opts.distill);
    let components = (0..comps.count())
        .map(|c| ComponentRun {
            first_vertex: comps.vertices_of(c)[0],
            vertex_count: comps.vertices_of(c).len(),
            primer_seed: seeds[c],
            tip_count: tip_count[c],
            final_is_primer: tip_count[c] == 0,
            primer_rounds: primer_rounds[c],
            distill_rounds: fin.group_rounds[c],
        })
        .collect();
    Analysis {
        distill_rounds: fin.rounds,
        bfg: fin.bfg,
        components,
        final_seeds,
        trace: fin.trace,
    }
}

/// The primer's vertices of the kept caps that seed the final BFG.
fn collect_tips(
    pb: &Bfg,
    keep: &[bool],
    seeds: &[u32],
    rule: TipRule,
    tips: &mut Vec<u32>,
    tip_count: &mut [usize],
) {
    let mut scratch: Vec<u32> = Vec::new();
    for f in 0..pb.front_count() {
        if !keep[f] {
            continue;
        }
        let c = pb.front_group(f) as usize;
        let seed = seeds[c];
        scratch.clear();
        match rule {
            TipRule::Core => scratch.extend_from_slice(pb.core(f)),
            TipRule::Vert => scratch.extend(pb.vert(f)),
            TipRule::Deepest => {
                let levels = pb.levels();
                let deepest = pb.vert(f).map(|v| levels[v as usize]).max().unwrap_or(0);
                scratch.extend(pb.vert(f).filter(|&v| levels[v as usize] == deepest));
            }
        }
        for &v in &scratch {
            if v != seed {
                tips.push(v);
                tip_count[c] += 1;
            }
        }
    }
}

/// A maximum of persistence `p` survives a threshold `τ × scale`: always
/// when it is the oldest (`+∞`), never when NaN `τ`.
fn survives(p: f64, tau: f64, scale: f64) -> bool {
    p == f64::INFINITY || (p > f64::NEG_INFINITY && p >= tau * scale)
}

/// Per front: a cap whose level persistence is at least `τ × depth` of its
/// group (component).
fn persistent_caps(b: &Bfg, groups: usize, tau: f64) -> Vec<bool> {
    let levels: Vec<f64> = (0..b.front_count())
        .map(|f| b.front_level(f) as f64)
        .collect();
    let mut depth = vec![0.0f64; groups];
    for f in 0..b.front_count() {
        let c = b.front_group(f) as usize;
        depth[c] = depth[c].max(levels[f]);
    }
    let pers = maxima_persistence(&levels, |f, out| {
        out.extend_from_slice(b.front_neighbors(f))
    });
    (0..b.front_count())
        .map(|f| {
            b.kind(f) == FrontKind::Cap && survives(pers[f], tau, depth[b.front_group(f) as usize])
        })
        .collect()
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// The BFG of `seeds` on `g`, per component when `comps` is given; on BFS
/// levels, or on `preset` levels (with their settling order) of band
/// width `h` (D89).
fn build(
    g: &Csr,
    seeds: &[u32],
    comps: Option<&Components>,
    preset: Option<(&[u32], Vec<u32>, f64)>,
) -> Bfg {
    let seeds: Vec<usize> = seeds.iter().map(|&s| s as usize).collect();
    let group = comps.map(|c| (&c.of[..], c.count() as u32));
    match preset {
        None => Bfg::build(g, &seeds, group),
        Some((levels, order, h)) => Bfg::build_on_levels(g, &seeds, (levels, order), h, group),
    }
    .expect("seeds are in range and non-empty")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix_known_values() {
        let mut r = SplitMix64::new(1234567);
        assert_eq!(r.next_u64(), 6457827717110365317);
        assert_eq!(r.next_u64(), 3203168211198807973);
    }

    #[test]
    fn multi_component_runs_each_on_its_own() {
        // Two paths (0..5 and 5..8) and an isolated vertex 8.
        let mut e: Vec<(usize, usize)> = (0..4).map(|i| (i, i + 1)).collect();
        e.extend((5..7).map(|i| (i, i + 1)));
        let g = Csr::from_edges(9, e).unwrap();
        let pos: Vec<[f64; 3]> = (0..9).map(|i| [i as f64, 0.0, 0.0]).collect();
        let a = auto_bfg(&g, &pos, &SeedOptions::default());
        assert_eq!(a.components.len(), 3);
        assert_eq!(a.components[0].primer_seed, 2);
        assert_eq!(a.components[1].primer_seed, 6);
        assert_eq!(a.components[2].primer_seed, 8);
        assert!(a.components[2].final_is_primer);
        assert_eq!(a.final_seeds, vec![0, 4, 5, 7, 8]);
        assert!(a.bfg.unreached().is_empty());
        // Fronts numbered component by component: component 0's first.
        let firsts: Vec<u32> = (0..a.bfg.front_count())
            .map(|f| a.bfg.front_group(f))
            .collect();
        let mut sorted = firsts.clone();
        sorted.sort();
        assert_eq!(firsts, sorted);
        assert_eq!(a.bfg.component_count(), 3);
    }
}

#[cfg(test)]
#[path = "seeding_cap_tests.rs"]
mod cap_tests;
