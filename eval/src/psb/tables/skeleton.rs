//! The skeleton tables beside the dissertation's figures: `table6_1.csv`,
//! `table6_2.csv`, `table6_3.csv`, `table4_1.csv`, `loops.csv` and
//! `skeleton.md`. Formatting only: the rows come from
//! [`skeleton_tables`](crate::psb::skeleton_tables), the published figures
//! from [`dissertation`](crate::psb::dissertation).

use std::fmt::Write;

use super::format::{markdown_table, num, opt};
use crate::psb::dissertation::{dissertation, dissertation_mean, Dissertation};
use crate::psb::run::MeshResult;
use crate::psb::skeleton_tables::{halves, pearson, InsideRow, LoopsSummary, PartRow};

/// `table6_1.csv`: `class,meshes,mean_samples,pct_inside,dissertation_pct_inside`
/// (3 decimals; the dissertation's figure empty for a class it lacks).
///
/// ```
/// use bfg_eval::psb::skeleton_tables::inside_table;
/// let csv = bfg_eval::psb::tables::table6_1_csv(&inside_table(&[("Cup", (100, 40))]));
/// assert_eq!(csv.lines().nth(1), Some("Cup,1,100.000,40.000,39.580"));
/// ```
pub fn table6_1_csv(rows: &[InsideRow]) -> String {
    let mut s = String::from("class,meshes,mean_samples,pct_inside,dissertation_pct_inside\n");
    for r in rows {
        let d = reference(&r.class, |d| d.inside);
        let _ = writeln!(
            s,
            "{},{},{},{},{}",
            r.class,
            r.meshes,
            num(r.mean_samples, 3),
            num(r.pct_inside, 3),
            opt(d, 3, "")
        );
    }
    s
}

/// The dissertation's figure `f` for `class`, or for `ALL` the mean over
/// its classes ([`dissertation_mean`]); `None` for a class it lacks.
fn reference(class: &str, f: fn(&Dissertation) -> f64) -> Option<f64> {
    if class == "ALL" {
        Some(dissertation_mean(f))
    } else {
        dissertation(class).map(f)
    }
}

/// `table6_2.csv` (`topo = false`) or `table6_3.csv` (`topo = true`):
/// `class,meshes,Avg_F,Avg_J,Avg_C,J_pm1,C_pm1,dissertation_J_pm1,dissertation_C_pm1,Avg_R,R_pm1`
/// (percentages; `R` = junction regions, docs/skeleton.md#junction-regions,
/// last so that the dissertation's columns keep their places).
///
/// ```
/// use bfg_eval::psb::{skeleton_measures::BfgCounts, skeleton_tables::part_table};
/// let c = BfgCounts { fronts: 7, junctions: 1, caps: 2, distill_rounds: 1, loops: 0, ..Default::default() };
/// let csv = bfg_eval::psb::tables::parts_csv(&part_table(&[("Cup", c)]), false);
/// assert_eq!(csv.lines().nth(1), Some("Cup,1,7.000,1.000,2.000,100.0,100.0,90,100,0.000,100.0"));
/// ```
pub fn parts_csv(rows: &[PartRow], topo: bool) -> String {
    let mut s = String::from(
        "class,meshes,Avg_F,Avg_J,Avg_C,J_pm1,C_pm1,dissertation_J_pm1,dissertation_C_pm1,Avg_R,R_pm1\n",
    );
    for r in rows {
        let (dj, dc) = dissertation_parts(&r.class, topo);
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{}",
            r.class,
            r.meshes,
            num(r.avg_f, 3),
            num(r.avg_j, 3),
            num(r.avg_c, 3),
            num(r.j_pm1, 1),
            num(r.c_pm1, 1),
            opt(dj, 0, ""),
            opt(dc, 0, ""),
            num(r.avg_r, 3),
            num(r.r_pm1, 1)
        );
    }
    s
}

/// The dissertation's `(J±1, C±1)` for `class` in Table 6.3 (`topo`) or
/// 6.2.
fn dissertation_parts(class: &str, topo: bool) -> (Option<f64>, Option<f64>) {
    if topo {
        (
            reference(class, |d| d.topo_j),
            reference(class, |d| d.topo_c),
        )
    } else {
        (
            reference(class, |d| d.auto_j),
            reference(class, |d| d.auto_c),
        )
    }
}

/// `table4_1.csv`: `class,meshes,rounds,dissertation_rounds` (AutoBFG; 3
/// and 2 decimals, the dissertation's figure empty for a class it lacks).
pub fn table4_1_csv(rows: &[PartRow]) -> String {
    let mut s = String::from("class,meshes,rounds,dissertation_rounds\n");
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{}",
            r.class,
            r.meshes,
            num(r.rounds, 3),
            opt(reference(&r.class, |d| d.rounds), 2, "")
        );
    }
    s
}

/// `loops.csv`: per mesh `id,class,genus,auto_loops,topo_loops,agree,bfg_loops`
/// (`agree` compares the AutoBFG skeleton's loops with the genus; empty
/// genus when unknown; `bfg_loops` the AutoBFG BFG's own, without bridges).
pub fn loops_csv(results: &[MeshResult]) -> String {
    let mut s = String::from("id,class,genus,auto_loops,topo_loops,agree,bfg_loops\n");
    for r in results {
        let k = &r.skeleton;
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{}",
            r.id,
            r.class,
            k.genus.map_or(String::new(), |g| g.to_string()),
            k.auto.loops,
            k.topo.map_or(String::new(), |t| t.loops.to_string()),
            k.genus
                .map_or(String::new(), |g| (g as usize == k.auto.loops).to_string()),
            k.auto.bfg_loops
        );
    }
    s
}

/// The Markdown line with the correlation across classes of our column
/// (`class`, value) with the dissertation's column `f` (`ALL` left out; NaN,
/// printed empty, if fewer than two classes match).
fn correlation_line<'a>(
    ours: impl Iterator<Item = (&'a str, f64)>,
    f: fn(&Dissertation) -> f64,
) -> String {
    let (a, b): (Vec<f64>, Vec<f64>) = ours
        .filter(|(c, _)| *c != "ALL")
        .filter_map(|(c, v)| dissertation(c).map(|d| (v, f(d))))
        .unzip();
    format!(
        "\nCorrelation across classes with the dissertation: {}\n",
        num(pearson(&a, &b), 2)
    )
}

/// `skeleton.md`: Tables 6.1, 6.2, 6.3, 4.1 beside the dissertation's
/// figures, correlations across classes, and loops vs genus.
pub fn skeleton_md(
    inside: &[InsideRow],
    auto: &[PartRow],
    topo: &[PartRow],
    loops: LoopsSummary,
) -> String {
    let mut s = String::from("# Princeton segmentation benchmark: BFG curve-skeletons\n\n");
    s.push_str(
        "Primal mesh graph, default options (tips core, no absorption, core centroids, \
         10 smoothing iterations). AutoBFG for Tables 6.1, 6.2 and 4.1; TopoBFG with \
         SplitMix64 seed 0 for Table 6.3. ALL rows are means of the class rows.\n\n",
    );
    s.push_str(
        "## Table 6.1: skeleton samples inside the mesh\n\n\
         Every skeleton edge sampled every 1/128 of the mesh's bounding-box diagonal; \
         nodes included once each (shared nodes deduplicated). Inside = exact \
         generalised winding number ≥ 0.5 (the dissertation voxelised). % inside is \
         the mean over the class's meshes of each mesh's percentage.\n\n",
    );
    let rows: Vec<Vec<String>> = inside
        .iter()
        .map(|r| {
            let d = reference(&r.class, |d| d.inside);
            vec![
                r.class.clone(),
                r.meshes.to_string(),
                num(r.mean_samples, 1),
                num(r.pct_inside, 2),
                opt(d, 2, ""),
            ]
        })
        .collect();
    s.push_str(&markdown_table(
        &["class", "meshes", "samples", "% inside", "dissertation"],
        &rows,
    ));
    let _ = writeln!(
        s,
        "{}",
        correlation_line(
            inside.iter().map(|r| (r.class.as_str(), r.pct_inside)),
            |d| d.inside
        )
    );
    for (title, rows, topo) in [
        ("Table 6.2: AutoBFG part structure", auto, false),
        ("Table 6.3: TopoBFG (seed 0) part structure", topo, true),
    ] {
        let _ = writeln!(
            s,
            "## {title}\n\nJ±1 (C±1): % of the class's meshes whose junction-front (cap) count is \
             within 1 of the class mean (unrounded), the dissertation's measure. R±1: the same \
             for junction regions (junction fronts within one another's tube radius counted \
             once; docs/skeleton.md#junction-regions).\n"
        );
        let body: Vec<Vec<String>> = rows
            .iter()
            .map(|r| {
                let (dj, dc) = dissertation_parts(&r.class, topo);
                vec![
                    r.class.clone(),
                    r.meshes.to_string(),
                    num(r.avg_f, 1),
                    num(r.avg_j, 2),
                    num(r.avg_c, 2),
                    num(r.j_pm1, 0),
                    opt(dj, 0, ""),
                    num(r.c_pm1, 0),
                    opt(dc, 0, ""),
                    num(r.avg_r, 2),
                    num(r.r_pm1, 0),
                ]
            })
            .collect();
        s.push_str(&markdown_table(
            &[
                "class", "meshes", "Avg_F", "Avg_J", "Avg_C", "J±1 %", "diss.", "C±1 %", "diss.",
                "Avg_R", "R±1 %",
            ],
            &body,
        ));
        if rows.len() > 1 {
            let (a, b) = halves(rows);
            let _ = writeln!(
                s,
                "\nHalves of the classes (alternately in name order; parameters are chosen on one \
                 and reported on the other, docs/skeleton.md#part-consistency): \
                 J±1 A {} / B {}, C±1 A {} / B {}, R±1 A {} / B {}.",
                num(a.j_pm1, 1),
                num(b.j_pm1, 1),
                num(a.c_pm1, 1),
                num(b.c_pm1, 1),
                num(a.r_pm1, 1),
                num(b.r_pm1, 1),
            );
        }
        s.push('\n');
    }
    s.push_str("## Table 4.1: distillation rounds of the final AutoBFG\n\n");
    let body: Vec<Vec<String>> = auto
        .iter()
        .map(|r| {
            vec![
                r.class.clone(),
                num(r.rounds, 2),
                opt(reference(&r.class, |d| d.rounds), 2, ""),
            ]
        })
        .collect();
    s.push_str(&markdown_table(&["class", "rounds", "dissertation"], &body));
    let _ = writeln!(
        s,
        "{}",
        correlation_line(auto.iter().map(|r| (r.class.as_str(), r.rounds)), |d| d
            .rounds)
    );
    let LoopsSummary {
        known,
        positive,
        agree_auto,
        agree_bfg,
        agree_topo,
        topo_n,
    } = loops;
    let _ = writeln!(
        s,
        "## Skeleton loops vs surface genus\n\n\
         {known} meshes with a known genus, {positive} of genus > 0. Loops = genus: \
         AutoBFG skeleton (with loop bridges) {agree_auto} of {known} ({}%), the BFG itself \
         (no bridges, literal) {agree_bfg} of {known} ({}%), TopoBFG seed 0 skeleton \
         {agree_topo} of {topo_n} ({}%). Per mesh in loops.csv.",
        num(pct(agree_auto, known), 1),
        num(pct(agree_bfg, known), 1),
        num(pct(agree_topo, topo_n), 1),
    );
    s
}

/// `100 a / b`, NaN when `b = 0`.
///
/// ```
/// assert_eq!(bfg_eval::psb::tables::pct(1, 4), 25.0);
/// assert!(bfg_eval::psb::tables::pct(1, 0).is_nan());
/// ```
pub fn pct(a: usize, b: usize) -> f64 {
    if b == 0 {
        f64::NAN
    } else {
        100.0 * a as f64 / b as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skeleton_tables_carry_the_dissertation() {
        use crate::psb::skeleton_measures::BfgCounts;
        use crate::psb::skeleton_tables::{inside_table, part_table};
        let t = inside_table(&[("Cup", (100, 40))]);
        let csv = table6_1_csv(&t);
        assert_eq!(csv.lines().nth(1), Some("Cup,1,100.000,40.000,39.580"));
        assert!(csv
            .lines()
            .nth(2)
            .unwrap()
            .starts_with("ALL,1,100.000,40.000,"));
        let c = BfgCounts {
            fronts: 3,
            junctions: 0,
            caps: 2,
            distill_rounds: 2,
            loops: 1,
            bfg_loops: 1,
            junction_regions: 0,
        };
        let p = part_table(&[("Teddy", c)]);
        assert_eq!(table4_1_csv(&p).lines().nth(1), Some("Teddy,1,2.000,1.90"));
        assert_eq!(
            parts_csv(&p, true).lines().nth(1),
            Some("Teddy,1,3.000,0.000,2.000,100.0,100.0,55,40,0.000,100.0")
        );
        let summary = LoopsSummary {
            known: 1,
            positive: 1,
            agree_auto: 0,
            agree_bfg: 0,
            agree_topo: 1,
            topo_n: 1,
        };
        let md = skeleton_md(&t, &p, &p, summary);
        assert!(md.contains("| Cup | 1 | 100.0 | 40.00 | 39.58 |"));
        assert!(md.contains("(with loop bridges) 0 of 1 (0.0%)"));
        assert!(md.contains("TopoBFG seed 0 skeleton 1 of 1 (100.0%)"));
        // One class: it is half A; half B is empty.
        assert!(md.contains("J±1 A 100.0 / B "), "{md}");
        assert_eq!(pct(59, 380), 100.0 * 59.0 / 380.0);
        assert!(pct(1, 0).is_nan());
    }
}
