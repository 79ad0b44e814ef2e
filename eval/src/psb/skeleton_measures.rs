//! Skeleton measures (docs/benchmark.md#skeleton-measures): the inside test of Table 6.1, the part
//! structure of Tables 6.2 and 6.3, the distillation rounds of Table 4.1 and
//! skeleton loops against surface genus; with the dissertation's figures.

use crate::aggregation::by_class;
use crate::inside::{sample_segment, InsideTester};
use bfg_mesh::analyse::MeshAnalysis;
use rayon::prelude::*;

use crate::psb::run::{CpuClock, MeshResult};
use crate::psb::tables::LoopsSummary;

/// The shape of one final distilled BFG and its skeleton.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BfgCounts {
    /// Fronts of the final BFG.
    pub fronts: usize,
    /// Junction fronts.
    pub junctions: usize,
    /// Cap fronts.
    pub caps: usize,
    /// `distill_rounds` of the final BFG.
    pub distill_rounds: u32,
    /// Skeleton loops `E − V + C`.
    pub loops: usize,
}

impl BfgCounts {
    /// The counts of an analysis: fronts, `kind_counts()` (lone, cap, pipe,
    /// junction), rounds and skeleton loops. O(fronts).
    ///
    /// ```
    /// use bfg_mesh::analyse::{analyse, AnalyseOptions};
    /// let a = analyse(&bfg_mesh::shapes::figure(2_000), &AnalyseOptions::default());
    /// let c = bfg_eval::psb::skeleton_measures::BfgCounts::of(&a);
    /// assert!(c.caps >= 2 && c.junctions <= c.fronts && c.distill_rounds >= 1);
    /// assert_eq!(c.loops, 0); // the figure has genus 0
    /// ```
    pub fn of(a: &MeshAnalysis) -> BfgCounts {
        let k = a.analysis.bfg.kind_counts();
        BfgCounts {
            fronts: a.analysis.bfg.front_count(),
            junctions: k[3],
            caps: k[1],
            distill_rounds: a.analysis.distill_rounds,
            loops: a.skeleton.loops(),
        }
    }
}

/// The skeleton figures of one mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SkeletonRecord {
    /// Surface genus ([`bfg_mesh::report::MeshReport::genus_total`]).
    pub genus: Option<u32>,
    /// AutoBFG on the primal mesh graph, default options.
    pub auto: BfgCounts,
    /// TopoBFG seed 0 on the primal mesh graph (`None` when not run).
    pub topo: Option<BfgCounts>,
    /// Samples of the AutoBFG skeleton (see [`inside_samples`]).
    pub samples: usize,
    /// How many of them are inside the mesh.
    pub inside: usize,
    /// Wall seconds of the inside test.
    pub inside_seconds: f64,
}

/// The sample points of a skeleton (`positions` of its nodes, `edges`
/// between them) for Table 6.1: every node once, plus the interior points
/// of [`sample_segment`] on every edge with `step`. So a node
/// shared by several edges is counted once (deduplicated), which is what
/// "nodes included" means here; an edge of length `L` adds `⌈L/step⌉ − 1`
/// points. Cost O(samples).
///
/// # Panics
/// If `step` is not positive and finite, or an edge names a missing node.
///
/// ```
/// let positions = [[0.0; 3], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]];
/// // 3 nodes + 3 interior points on each unit edge at step 0.25.
/// let s = bfg_eval::psb::skeleton_measures::inside_samples(&positions, &[[0, 1], [1, 2]], 0.25);
/// assert_eq!(s.len(), 3 + 3 + 3);
/// ```
pub fn inside_samples(positions: &[[f64; 3]], edges: &[[u32; 2]], step: f64) -> Vec<[f64; 3]> {
    let mut out = positions.to_vec();
    for &[a, b] in edges {
        let pts = sample_segment(positions[a as usize], positions[b as usize], step);
        let m = pts.len();
        if m > 2 {
            out.extend(pts.skip(1).take(m - 2));
        }
    }
    out
}

/// `(samples, inside, cpu_seconds)`: the [`inside_samples`] of a skeleton
/// at 1/128 of `diagonal`, how many have winding number ≥ 0.5 under
/// `tester`, and the CPU seconds of the queries summed over the threads that
/// ran them. The queries run in parallel (rayon, chunks of 16); on a closed
/// mesh each is a ray-crossing count over one grid cell (O(F) only for a
/// ray through an edge or vertex, see [`InsideTester`]). A zero or
/// non-finite diagonal (a degenerate mesh) tests the nodes only.
///
/// # Panics
/// If an edge names a missing node.
///
/// ```
/// use bfg_eval::{inside::InsideTester, psb::skeleton_measures::inside_count};
/// let mesh = bfg_mesh::shapes::tetrahedron();
/// let tester = InsideTester::new(&mesh);
/// // A node at the centre and one far outside, no edge.
/// let nodes = [[0.0; 3], [9.0, 9.0, 9.0]];
/// let (samples, inside, _cpu) = inside_count(&tester, &nodes, &[], mesh.bounding_box_diagonal());
/// assert_eq!((samples, inside), (2, 1));
/// ```
pub fn inside_count(
    tester: &InsideTester,
    positions: &[[f64; 3]],
    edges: &[[u32; 2]],
    diagonal: f64,
) -> (usize, usize, f64) {
    let pts = if diagonal.is_finite() && diagonal > 0.0 {
        inside_samples(positions, edges, diagonal / 128.0)
    } else {
        positions.to_vec()
    };
    let (inside, cpu) = pts
        .par_chunks(16)
        .map(|chunk| {
            let clock = CpuClock::start();
            let n = chunk.iter().filter(|p| tester.is_inside(**p)).count();
            (n, clock.seconds())
        })
        .reduce(|| (0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
    (pts.len(), inside, cpu)
}

/// One class row of Table 6.1.
#[derive(Clone, Debug, PartialEq)]
pub struct InsideRow {
    /// Class name, or `ALL` (mean of the class rows).
    pub class: String,
    /// Meshes in the class.
    pub meshes: usize,
    /// Mean sample count per mesh.
    pub mean_samples: f64,
    /// Mean over meshes of each mesh's percentage of samples inside.
    pub pct_inside: f64,
}

/// One class row of Tables 6.2 / 6.3 (and 4.1).
#[derive(Clone, Debug, PartialEq)]
pub struct PartRow {
    /// Class name, or `ALL` (mean of the class rows).
    pub class: String,
    /// Meshes in the class.
    pub meshes: usize,
    /// Mean fronts.
    pub avg_f: f64,
    /// Mean junctions.
    pub avg_j: f64,
    /// Mean caps.
    pub avg_c: f64,
    /// Percentage of meshes whose junction count is within 1 of `avg_j`.
    pub j_pm1: f64,
    /// Percentage of meshes whose cap count is within 1 of `avg_c`.
    pub c_pm1: f64,
    /// Mean `distill_rounds` (Table 4.1).
    pub rounds: f64,
}

fn mean(v: impl IntoIterator<Item = f64>) -> f64 {
    let (s, n) = v
        .into_iter()
        .fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    s / n as f64
}

/// Table 6.1 from per-mesh `(class, (samples, inside))`: a row per class
/// (sorted by name) and an `ALL` row, the mean of the class rows (the
/// benchmark's rule, [`Aggregation::BENCHMARK`]). A mesh with no sample
/// counts 0% inside. Cost O(m log m) for `m` meshes.
///
/// [`Aggregation::BENCHMARK`]: crate::aggregation::Aggregation::BENCHMARK
///
/// ```
/// let t = bfg_eval::psb::skeleton_measures::inside_table(&[("A", (10, 5)), ("A", (30, 30)), ("B", (4, 4))]);
/// assert_eq!(t[0].mean_samples, 20.0);
/// assert_eq!(t[0].pct_inside, 75.0);
/// assert_eq!(t[2].class, "ALL");
/// assert_eq!(t[2].pct_inside, 87.5);
/// ```
pub fn inside_table(per_mesh: &[(&str, (usize, usize))]) -> Vec<InsideRow> {
    let mut rows: Vec<InsideRow> = by_class(per_mesh)
        .into_iter()
        .map(|(class, v)| InsideRow {
            class: class.to_string(),
            meshes: v.len(),
            mean_samples: mean(v.iter().map(|x| x.0 as f64)),
            pct_inside: mean(v.iter().map(|&(s, i)| {
                if s == 0 {
                    0.0
                } else {
                    100.0 * i as f64 / s as f64
                }
            })),
        })
        .collect();
    rows.push(InsideRow {
        class: "ALL".into(),
        meshes: rows.iter().map(|r| r.meshes).sum(),
        mean_samples: mean(rows.iter().map(|r| r.mean_samples)),
        pct_inside: mean(rows.iter().map(|r| r.pct_inside)),
    });
    rows
}

/// Tables 6.2 / 6.3 / 4.1 from per-mesh `(class, counts)`: a row per class
/// (sorted by name) and an `ALL` row, the mean of the class rows (the
/// benchmark's rule, [`Aggregation::BENCHMARK`]). `J±1` counts a mesh when
/// `|junctions − avg_j| ≤ 1` with the unrounded class mean; `C±1` likewise.
/// Cost O(m log m) for `m` meshes.
///
/// [`Aggregation::BENCHMARK`]: crate::aggregation::Aggregation::BENCHMARK
///
/// ```
/// use bfg_eval::psb::skeleton_measures::{part_table, BfgCounts};
/// let c = |junctions, caps| BfgCounts { fronts: 10, junctions, caps, distill_rounds: 2, loops: 0 };
/// // Junctions 0, 1, 5: mean 2, only the 1 is within 1 of it.
/// let t = part_table(&[("A", c(0, 2)), ("A", c(1, 2)), ("A", c(5, 2))]);
/// assert_eq!(t[0].avg_j, 2.0);
/// assert!((t[0].j_pm1 - 100.0 / 3.0).abs() < 1e-12);
/// assert_eq!(t[0].c_pm1, 100.0);
/// ```
pub fn part_table(per_mesh: &[(&str, BfgCounts)]) -> Vec<PartRow> {
    let mut rows: Vec<PartRow> = by_class(per_mesh)
        .into_iter()
        .map(|(class, v)| {
            let avg_j = mean(v.iter().map(|c| c.junctions as f64));
            let avg_c = mean(v.iter().map(|c| c.caps as f64));
            let within = |avg: f64, f: fn(&BfgCounts) -> usize| {
                100.0
                    * v.iter()
                        .filter(|c| (f(c) as f64 - avg).abs() <= 1.0)
                        .count() as f64
                    / v.len() as f64
            };
            PartRow {
                class: class.to_string(),
                meshes: v.len(),
                avg_f: mean(v.iter().map(|c| c.fronts as f64)),
                avg_j,
                avg_c,
                j_pm1: within(avg_j, |c| c.junctions),
                c_pm1: within(avg_c, |c| c.caps),
                rounds: mean(v.iter().map(|c| c.distill_rounds as f64)),
            }
        })
        .collect();
    let all = |f: fn(&PartRow) -> f64| mean(rows.iter().map(f));
    let total = PartRow {
        class: "ALL".into(),
        meshes: rows.iter().map(|r| r.meshes).sum(),
        avg_f: all(|r| r.avg_f),
        avg_j: all(|r| r.avg_j),
        avg_c: all(|r| r.avg_c),
        j_pm1: all(|r| r.j_pm1),
        c_pm1: all(|r| r.c_pm1),
        rounds: all(|r| r.rounds),
    };
    rows.push(total);
    rows
}

/// The skeleton tables of a run (Tables 6.1, 6.2, 6.3, 4.1 and loops vs
/// genus), from its per-mesh results.
#[derive(Clone, Debug, PartialEq)]
pub struct SkeletonTables {
    /// Table 6.1, [`inside_table`] of the AutoBFG skeletons.
    pub inside: Vec<InsideRow>,
    /// Tables 6.2 and 4.1, [`part_table`] of the AutoBFG runs.
    pub auto: Vec<PartRow>,
    /// Table 6.3, [`part_table`] of the TopoBFG seed-0 runs; empty when
    /// they did not run.
    pub topo: Vec<PartRow>,
    /// Loops vs genus ([`loops_agreement`] of AutoBFG and of TopoBFG).
    pub loops: LoopsSummary,
}

impl SkeletonTables {
    /// The tables of `results`. Cost O(m log m) for `m` meshes.
    pub fn of(results: &[MeshResult]) -> SkeletonTables {
        let inside = inside_table(
            &results
                .iter()
                .map(|r| (r.class.as_str(), (r.skeleton.samples, r.skeleton.inside)))
                .collect::<Vec<_>>(),
        );
        let auto = part_table(
            &results
                .iter()
                .map(|r| (r.class.as_str(), r.skeleton.auto))
                .collect::<Vec<_>>(),
        );
        let topo_counts: Vec<(&str, BfgCounts)> = results
            .iter()
            .filter_map(|r| r.skeleton.topo.map(|t| (r.class.as_str(), t)))
            .collect();
        let topo = if topo_counts.is_empty() {
            Vec::new()
        } else {
            part_table(&topo_counts)
        };
        let (known, positive, agree_auto) = loops_agreement(
            &results
                .iter()
                .map(|r| (r.skeleton.genus, r.skeleton.auto.loops))
                .collect::<Vec<_>>(),
        );
        let (topo_n, _, agree_topo) = loops_agreement(
            &results
                .iter()
                .filter_map(|r| r.skeleton.topo.map(|t| (r.skeleton.genus, t.loops)))
                .collect::<Vec<_>>(),
        );
        let loops = (known, positive, agree_auto, agree_topo, topo_n);
        SkeletonTables {
            inside,
            auto,
            topo,
            loops,
        }
    }
}

/// Loops against genus over meshes: `(meshes with a known genus, of which
/// genus > 0, of which loops == genus)`. Meshes whose genus is unknown
/// (`None`: not a closed orientable manifold) are left out.
///
/// ```
/// let r = bfg_eval::psb::skeleton_measures::loops_agreement(&[(Some(0), 0), (Some(1), 0), (Some(2), 2), (None, 3)]);
/// assert_eq!(r, (3, 2, 2));
/// ```
pub fn loops_agreement(per_mesh: &[(Option<u32>, usize)]) -> (usize, usize, usize) {
    let known: Vec<(u32, usize)> = per_mesh
        .iter()
        .filter_map(|&(g, l)| g.map(|g| (g, l)))
        .collect();
    (
        known.len(),
        known.iter().filter(|(g, _)| *g > 0).count(),
        known.iter().filter(|&&(g, l)| g as usize == l).count(),
    )
}

/// Pearson correlation of two equally long series; NaN if either is
/// constant or they are shorter than 2.
///
/// ```
/// let r = bfg_eval::psb::skeleton_measures::pearson(&[1.0, 2.0, 3.0], &[2.0, 4.0, 7.0]);
/// assert!(r > 0.98 && r < 1.0);
/// ```
pub fn pearson(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "pearson: series differ in length");
    if a.len() < 2 {
        return f64::NAN;
    }
    let (ma, mb) = (mean(a.iter().copied()), mean(b.iter().copied()));
    let mut sab = 0.0;
    let mut saa = 0.0;
    let mut sbb = 0.0;
    for (x, y) in a.iter().zip(b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    if saa == 0.0 || sbb == 0.0 {
        return f64::NAN;
    }
    sab / (saa * sbb).sqrt()
}

/// One class of the dissertation's figures (docs/benchmark.md#dissertation-figures).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dissertation {
    /// Class name.
    pub class: &'static str,
    /// Table 6.1: % inside.
    pub inside: f64,
    /// Table 6.2 (AutoBFG): J±1 %.
    pub auto_j: f64,
    /// Table 6.2: C±1 %.
    pub auto_c: f64,
    /// Table 6.3 (TopoBFG): J±1 %.
    pub topo_j: f64,
    /// Table 6.3: C±1 %.
    pub topo_c: f64,
    /// Table 4.1: mean distillation rounds.
    pub rounds: f64,
}

const fn d(
    class: &'static str,
    inside: f64,
    auto_j: f64,
    auto_c: f64,
    topo_j: f64,
    topo_c: f64,
    rounds: f64,
) -> Dissertation {
    Dissertation {
        class,
        inside,
        auto_j,
        auto_c,
        topo_j,
        topo_c,
        rounds,
    }
}

/// The dissertation's figures per class, copied from its Tables 4.1 and 6.1–6.3 (docs/benchmark.md#dissertation-figures).
pub const DISSERTATION: [Dissertation; 19] = [
    d("Airplane", 98.66, 90.0, 50.0, 85.0, 60.0, 1.1),
    d("Ant", 97.5, 95.0, 90.0, 95.0, 95.0, 2.25),
    d("Armadillo", 98.18, 90.0, 100.0, 95.0, 90.0, 2.9),
    d("Bearing", 93.37, 85.0, 85.0, 85.0, 95.0, 1.5),
    d("Bird", 91.6, 85.0, 60.0, 90.0, 55.0, 1.9),
    d("Bust", 90.27, 95.0, 95.0, 100.0, 100.0, 1.65),
    d("Chair", 95.5, 55.0, 90.0, 70.0, 90.0, 2.5),
    d("Cup", 39.58, 90.0, 100.0, 90.0, 100.0, 1.7),
    d("Fish", 97.71, 95.0, 90.0, 90.0, 90.0, 1.8),
    d("Fourleg", 96.85, 75.0, 80.0, 95.0, 95.0, 2.3),
    d("Glasses", 97.64, 95.0, 90.0, 90.0, 85.0, 1.4),
    d("Hand", 97.59, 80.0, 95.0, 85.0, 90.0, 2.6),
    d("Human", 97.0, 95.0, 90.0, 95.0, 100.0, 2.55),
    d("Mech", 85.21, 100.0, 100.0, 100.0, 100.0, 1.15),
    d("Octopus", 96.19, 65.0, 90.0, 80.0, 95.0, 2.0),
    d("Plier", 98.08, 95.0, 90.0, 95.0, 90.0, 1.6),
    d("Table", 87.83, 85.0, 65.0, 85.0, 45.0, 1.85),
    d("Teddy", 95.84, 75.0, 30.0, 55.0, 40.0, 1.9),
    d("Vase", 93.68, 90.0, 85.0, 60.0, 95.0, 2.1),
];

/// The dissertation's row of `class`, if it has one. O(classes).
///
/// ```
/// use bfg_eval::psb::skeleton_measures::dissertation;
/// assert_eq!(dissertation("Ant").map(|d| d.rounds), Some(2.25));
/// assert!(dissertation("Spaceship").is_none());
/// ```
pub fn dissertation(class: &str) -> Option<&'static Dissertation> {
    DISSERTATION.iter().find(|d| d.class == class)
}

/// The dissertation's `ALL` figure of column `f`: the mean over its 19
/// classes (the benchmark's rule, like our `ALL` rows).
///
/// ```
/// use bfg_eval::psb::skeleton_measures::dissertation_mean;
/// assert!((dissertation_mean(|d| d.rounds) - 1.934).abs() < 1e-3);
/// ```
pub fn dissertation_mean(f: fn(&Dissertation) -> f64) -> f64 {
    DISSERTATION.iter().map(f).sum::<f64>() / DISSERTATION.len() as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_dedupe_nodes_and_keep_lone_nodes() {
        let pos = [[0.0; 3], [0.0, 0.0, 1.0], [5.0, 5.0, 5.0]];
        // Each unit edge at step 0.5: ends + 1 interior point; 3 nodes + 2.
        let p = inside_samples(&pos, &[[0, 1], [1, 0]], 0.5);
        assert_eq!(p.len(), 5);
        assert_eq!(p[3], [0.0, 0.0, 0.5]);
    }

    #[test]
    fn inside_count_on_a_tetrahedron() {
        let mesh = bfg_mesh::shapes::tetrahedron();
        let t = InsideTester::new(&mesh);
        let pos = [[0.0; 3], [9.0, 9.0, 9.0]];
        let (n, inside, cpu) = inside_count(&t, &pos, &[], mesh.bounding_box_diagonal());
        assert_eq!((n, inside), (2, 1));
        assert!(cpu >= 0.0);
    }

    #[test]
    fn tables_have_all_rows_and_the_reference_is_complete() {
        let c = |junctions, caps, r| BfgCounts {
            fronts: 4,
            junctions,
            caps,
            distill_rounds: r,
            loops: 0,
        };
        let t = part_table(&[("B", c(2, 3, 1)), ("A", c(0, 0, 3)), ("A", c(4, 0, 1))]);
        assert_eq!(t.len(), 3);
        assert_eq!(
            (t[0].class.as_str(), t[0].avg_j, t[0].j_pm1),
            ("A", 2.0, 0.0)
        );
        assert_eq!(t[0].rounds, 2.0);
        assert_eq!(t[2].class, "ALL");
        assert_eq!(t[2].meshes, 3);
        assert_eq!(t[2].rounds, 1.5);
        assert_eq!(t[2].j_pm1, 50.0);
        assert_eq!(DISSERTATION.len(), 19);
        assert_eq!(dissertation("Cup").unwrap().inside, 39.58);
        let m = mean(DISSERTATION.iter().map(|d| d.rounds));
        assert!((m - 36.75 / 19.0).abs() < 1e-12, "{m}"); // docs/benchmark.md#dissertation-figures: 1.93
        assert!(pearson(&[1.0, 1.0], &[1.0, 2.0]).is_nan());
    }
}
