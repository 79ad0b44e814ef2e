//! The skeleton tables of a run (docs/benchmark.md#skeleton-measures), one
//! row per class plus `ALL` from the per-mesh [`SkeletonRecord`]s: the inside
//! test of Table 6.1, the part structure of Tables 6.2 and 6.3, the
//! distillation rounds of Table 4.1, and skeleton loops against surface
//! genus. Each costs at most O(m log m) for `m` meshes and never fails: with
//! no mesh a table is its `ALL` row alone, with NaN means, and [`pearson`]
//! of too few or constant series is NaN. The figures are formatted by
//! [`tables`](crate::psb::tables) beside the [`dissertation`](crate::psb::dissertation)'s.
//!
//! [`SkeletonRecord`]: crate::psb::skeleton_measures::SkeletonRecord

use crate::aggregation::by_class;

use crate::psb::run::MeshResult;
use crate::psb::skeleton_measures::BfgCounts;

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
    /// Mean junction regions (docs/skeleton.md#junction-regions).
    pub avg_r: f64,
    /// Percentage of meshes whose junction-region count is within 1 of
    /// `avg_r`.
    pub r_pm1: f64,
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
/// let t = bfg_eval::psb::skeleton_tables::inside_table(&[("A", (10, 5)), ("A", (30, 30)), ("B", (4, 4))]);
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
/// `|junctions − avg_j| ≤ 1` with the unrounded class mean; `C±1` and
/// `R±1` (junction regions) likewise.
/// Cost O(m log m) for `m` meshes.
///
/// [`Aggregation::BENCHMARK`]: crate::aggregation::Aggregation::BENCHMARK
///
/// ```
/// use bfg_eval::psb::{skeleton_measures::BfgCounts, skeleton_tables::part_table};
/// let c = |junctions, caps| BfgCounts { fronts: 10, junctions, caps, distill_rounds: 2, loops: 0, ..Default::default() };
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
            let avg_r = mean(v.iter().map(|c| c.junction_regions as f64));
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
                avg_r,
                r_pm1: within(avg_r, |c| c.junction_regions),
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
        avg_r: all(|r| r.avg_r),
        r_pm1: all(|r| r.r_pm1),
        rounds: all(|r| r.rounds),
    };
    rows.push(total);
    rows
}

/// The two halves of the classes that parameters are chosen on and
/// reported on (docs/skeleton.md#part-consistency): of `rows` (a
/// [`part_table`], class rows sorted by name, then `ALL`), half A is the
/// classes at even positions (Airplane, Armadillo, Bird, … on the
/// benchmark, as `eval/examples/res_research/` splits them) and half B
/// the odd ones; each returned row, named `A` or `B`, is the mean of its
/// class rows (its `meshes` the sum). An `ALL` row is left out; with no
/// class row a half has NaN means. Cost O(classes).
///
/// ```
/// use bfg_eval::psb::{skeleton_measures::BfgCounts, skeleton_tables::{part_table, halves}};
/// let c = |junctions| BfgCounts { junctions, ..Default::default() };
/// // Classes P (0, 1: both within 1 of 0.5), Q (0, 4: neither), R (2, 2).
/// let t = part_table(&[("P", c(0)), ("P", c(1)), ("Q", c(0)), ("Q", c(4)), ("R", c(2)), ("R", c(2))]);
/// let (a, b) = halves(&t);
/// assert_eq!((a.class.as_str(), a.meshes, a.j_pm1), ("A", 4, 100.0)); // P and R
/// assert_eq!((b.class.as_str(), b.meshes, b.j_pm1), ("B", 2, 0.0)); // Q
/// ```
pub fn halves(rows: &[PartRow]) -> (PartRow, PartRow) {
    let classes: Vec<&PartRow> = rows.iter().filter(|r| r.class != "ALL").collect();
    let half = |name: &str, parity: usize| {
        let v: Vec<&PartRow> = classes
            .iter()
            .enumerate()
            .filter(|(i, _)| i % 2 == parity)
            .map(|(_, r)| *r)
            .collect();
        let m = |f: fn(&PartRow) -> f64| mean(v.iter().map(|r| f(r)));
        PartRow {
            class: name.into(),
            meshes: v.iter().map(|r| r.meshes).sum(),
            avg_f: m(|r| r.avg_f),
            avg_j: m(|r| r.avg_j),
            avg_c: m(|r| r.avg_c),
            j_pm1: m(|r| r.j_pm1),
            c_pm1: m(|r| r.c_pm1),
            avg_r: m(|r| r.avg_r),
            r_pm1: m(|r| r.r_pm1),
            rounds: m(|r| r.rounds),
        }
    };
    (half("A", 0), half("B", 1))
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
        let (_, _, agree_bfg) = loops_agreement(
            &results
                .iter()
                .map(|r| (r.skeleton.genus, r.skeleton.auto.bfg_loops))
                .collect::<Vec<_>>(),
        );
        let loops = LoopsSummary {
            known,
            positive,
            agree_auto,
            agree_bfg,
            agree_topo,
            topo_n,
        };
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
/// let r = bfg_eval::psb::skeleton_tables::loops_agreement(&[(Some(0), 0), (Some(1), 0), (Some(2), 2), (None, 3)]);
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
/// let r = bfg_eval::psb::skeleton_tables::pearson(&[1.0, 2.0, 3.0], &[2.0, 4.0, 7.0]);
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

/// The loops-vs-genus figures of a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LoopsSummary {
    /// Meshes with a known genus.
    pub known: usize,
    /// Of which genus > 0.
    pub positive: usize,
    /// AutoBFG skeletons (with loop bridges) whose loops equal the genus.
    pub agree_auto: usize,
    /// AutoBFG BFGs (no bridges, the literal figure) whose loops equal the
    /// genus.
    pub agree_bfg: usize,
    /// TopoBFG seed-0 skeletons whose loops equal the genus.
    pub agree_topo: usize,
    /// Meshes with a known genus and a TopoBFG run.
    pub topo_n: usize,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_have_all_rows() {
        let c = |junctions, caps, r| BfgCounts {
            fronts: 4,
            junctions,
            caps,
            distill_rounds: r,
            loops: 0,
            bfg_loops: 0,
            junction_regions: junctions.min(1),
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
        assert!(pearson(&[1.0, 1.0], &[1.0, 2.0]).is_nan());
        // Classes A (J±1 0), B (100): half A is class A, half B class B;
        // rounds 2 and 1, meshes 2 and 1.
        let (ha, hb) = halves(&t);
        assert_eq!((ha.j_pm1, ha.rounds, ha.meshes), (0.0, 2.0, 2));
        assert_eq!((hb.j_pm1, hb.rounds, hb.meshes), (100.0, 1.0, 1));
        assert!(halves(&t[2..]).0.j_pm1.is_nan());
    }
}
