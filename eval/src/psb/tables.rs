//! CSV and Markdown writers of the benchmark's tables. Every function
//! returns the text (deterministic: fixed decimals, fixed row order); the
//! caller writes it to a file.
//!
//! CSV numbers have 6 decimals, Markdown ones 3 (percentages 1); an
//! undefined value (the Cut Discrepancy of None) is an empty CSV field and
//! `–` in Markdown.

use std::fmt::Write;

use crate::aggregation::{Aggregate, Aggregation};
use crate::metrics::Scores;

use crate::psb::run::MeshResult;
use crate::psb::skeleton_measures::{dissertation, pearson, InsideRow, PartRow, DISSERTATION};

/// The header of `segmentation.csv`.
pub const SEGMENTATION_HEADER: &str = "method,class,CD,HD,Rm,Rf,RI,GCE,LCE";

/// One method's aggregated scores and context for the tables.
#[derive(Clone, Debug, PartialEq)]
pub struct MethodRow {
    /// Method name.
    pub method: String,
    /// Per-class means and `ALL`.
    pub agg: Aggregate,
    /// Mean face segments per mesh (mean of class means), if known.
    pub segments: Option<f64>,
    /// Median analysis milliseconds per mesh, if the method was run.
    pub median_ms: Option<f64>,
}

/// `x` with `prec` decimals, or `""` for NaN.
fn num(x: f64, prec: usize) -> String {
    if x.is_nan() {
        String::new()
    } else {
        format!("{x:.prec$}")
    }
}

fn opt(x: Option<f64>, prec: usize, missing: &str) -> String {
    x.map_or_else(|| missing.to_string(), |v| num(v, prec))
}

/// The seven figures as CSV fields (CD empty when undefined).
fn score_fields(s: &Scores) -> String {
    format!(
        "{},{},{},{},{},{},{}",
        opt(s.cd, 6, ""),
        num(s.hd, 6),
        num(s.rm, 6),
        num(s.rf, 6),
        num(s.ri, 6),
        num(s.gce, 6),
        num(s.lce, 6)
    )
}

fn score_cells(s: &Scores) -> Vec<String> {
    vec![
        opt(s.cd, 3, "–"),
        num(s.hd, 3),
        num(s.rm, 3),
        num(s.rf, 3),
        num(s.ri, 3),
        num(s.gce, 3),
        num(s.lce, 3),
    ]
}

/// `segmentation.csv`: [`SEGMENTATION_HEADER`], then per method (in the
/// given order) one row per class and a last row `ALL`. `RI` is `1 − RI`.
///
/// ```
/// use bfg_eval::aggregation::Aggregation;
/// use bfg_eval::metrics::Scores;
/// use bfg_eval::psb::tables::{segmentation_csv, MethodRow};
/// let s = Scores { cd: None, hd: 0.25, rm: 0.0, rf: 0.5, ri: 0.5, gce: 0.0, lce: 0.0 };
/// let row = MethodRow { method: "None".into(), agg: Aggregation::BENCHMARK.aggregate(&[("Ant", s)]), segments: None, median_ms: None };
/// let csv = segmentation_csv(&[row]);
/// assert_eq!(csv.lines().nth(1), Some("None,Ant,,0.250000,0.000000,0.500000,0.500000,0.000000,0.000000"));
/// assert!(csv.lines().nth(2).unwrap().starts_with("None,ALL,,0.25"));
/// ```
pub fn segmentation_csv(rows: &[MethodRow]) -> String {
    let mut s = String::new();
    s.push_str(SEGMENTATION_HEADER);
    s.push('\n');
    for r in rows {
        for c in &r.agg.classes {
            let _ = writeln!(s, "{},{},{}", r.method, c.class, score_fields(&c.mean));
        }
        let _ = writeln!(s, "{},ALL,{}", r.method, score_fields(&r.agg.all));
    }
    s
}

/// `topo_spread.csv`: per TopoBFG domain, the standard deviation over seeds
/// of each `ALL` figure (sample std, `n − 1`; empty with fewer than two
/// seeds or, for CD, fewer than two defined values).
///
/// ```
/// use bfg_eval::metrics::Scores;
/// let a = Scores { cd: Some(0.3), hd: 0.2, rm: 0.1, rf: 0.3, ri: 0.3, gce: 0.1, lce: 0.1 };
/// let b = Scores { cd: Some(0.5), hd: 0.4, ..a };
/// let csv = bfg_eval::psb::tables::spread_csv(&[("topo-fan".into(), vec![a, b])]);
/// assert_eq!(csv.lines().nth(1), Some("topo-fan,2,0.141421,0.141421,0.000000,0.000000,0.000000,0.000000,0.000000"));
/// ```
pub fn spread_csv(per_domain: &[(String, Vec<Scores>)]) -> String {
    let mut s = String::from("method,seeds,CD,HD,Rm,Rf,RI,GCE,LCE\n");
    for (name, seeds) in per_domain {
        let cds: Vec<f64> = seeds.iter().filter_map(|x| x.cd).collect();
        let col = |f: fn(&Scores) -> f64| num(std_dev(&seeds.iter().map(f).collect::<Vec<_>>()), 6);
        let _ = writeln!(
            s,
            "{name},{},{},{},{},{},{},{},{}",
            seeds.len(),
            num(std_dev(&cds), 6),
            col(|x| x.hd),
            col(|x| x.rm),
            col(|x| x.rf),
            col(|x| x.ri),
            col(|x| x.gce),
            col(|x| x.lce)
        );
    }
    s
}

/// Sample standard deviation (`n − 1`); NaN with fewer than two values.
pub fn std_dev(v: &[f64]) -> f64 {
    if v.len() < 2 {
        return f64::NAN;
    }
    let m = v.iter().sum::<f64>() / v.len() as f64;
    (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
}

/// The median of `v` (mean of the two middle values for an even count);
/// NaN for an empty slice. NaNs sort last.
///
/// ```
/// assert_eq!(bfg_eval::psb::tables::median(&[3.0, 1.0, 2.0, 10.0]), 2.5);
/// ```
pub fn median(v: &[f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let mut v = v.to_vec();
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// `timing.csv`: per mesh `id,class,faces`, then the analysis seconds of
/// each variant (`names`, in the results' variant order).
pub fn timing_csv(names: &[String], results: &[MeshResult]) -> String {
    let mut s = String::from("id,class,faces");
    for n in names {
        s.push(',');
        s.push_str(n);
    }
    s.push('\n');
    for r in results {
        let _ = write!(s, "{},{},{}", r.id, r.class, r.faces);
        for t in &r.seconds {
            let _ = write!(s, ",{t:.6}");
        }
        s.push('\n');
    }
    s
}

/// A Markdown table: header row, separator (numbers right-aligned: every
/// column but the first), then the rows.
///
/// ```
/// let t = bfg_eval::psb::tables::markdown_table(&["a", "b"], &[vec!["x".into(), "1".into()]]);
/// assert_eq!(t, "| a | b |\n|---|---:|\n| x | 1 |\n");
/// ```
pub fn markdown_table(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "| {} |", header.join(" | "));
    let seps: Vec<&str> = (0..header.len())
        .map(|i| if i == 0 { "---" } else { "---:" })
        .collect();
    let _ = writeln!(s, "|{}|", seps.join("|"));
    for r in rows {
        let _ = writeln!(s, "| {} |", r.join(" | "));
    }
    s
}

/// Peers and the benchmark's own human baseline, for context:
/// `(name, [CD, HD, Rm, Rf, 1−RI, GCE, LCE])` (NaN = not given).
pub const PEERS: [(&str, [f64; 7]); 2] = [
    (
        "CGAL SDF (peer)",
        [0.401, 0.227, 0.188, 0.266, 0.317, 0.154, 0.086],
    ),
    (
        "Human (Chen et al. 2009)",
        [0.172, 0.099, f64::NAN, f64::NAN, 0.103, 0.067, 0.045],
    ),
];

const SCORE_HEADER: [&str; 7] = ["CD", "HD", "Rm", "Rf", "1−RI", "GCE", "LCE"];

/// The `ALL` table sorted by `1 − RI` (then by name), with mean segments
/// per mesh and median analysis ms, as Markdown rows.
pub fn all_table(rows: &[MethodRow]) -> String {
    let mut order: Vec<&MethodRow> = rows.iter().collect();
    order.sort_by(|a, b| {
        a.agg
            .all
            .ri
            .total_cmp(&b.agg.all.ri)
            .then(a.method.cmp(&b.method))
    });
    let mut header = vec!["method"];
    header.extend(SCORE_HEADER);
    header.extend(["segs/mesh", "median ms"]);
    let body: Vec<Vec<String>> = order
        .iter()
        .map(|r| {
            let mut c = vec![r.method.clone()];
            c.extend(score_cells(&r.agg.all));
            c.push(opt(r.segments, 1, ""));
            c.push(opt(r.median_ms, 1, ""));
            c
        })
        .collect();
    markdown_table(&header, &body)
}

/// `segmentation.md`: the `ALL` table of every method sorted by `1 − RI`,
/// the peers, and the per-class table of method `best`. The caption states
/// the aggregation rule of the first row ([`Aggregation::rule`]).
pub fn segmentation_md(rows: &[MethodRow], best: &str, meshes: usize, failed: usize) -> String {
    let mut s = String::from("# Princeton segmentation benchmark: BFG segmentation\n\n");
    let _ = writeln!(
        s,
        "{meshes} meshes scored{}. Each figure is a distance (lower is better): \
         per mesh the mean over its human segmentations, {}. RI is reported as 1 − RI. CD is \
         averaged over the pairs where it is defined (– : never). `median ms`: median \
         analysis time per mesh (graph + BFGs + segmentation + skeleton; reading and \
         scoring excluded). `topo-<domain>` is the mean over its seeds (spread in \
         topo_spread.csv); Human scores each human segmentation against the other \
         humans of the same mesh.\n",
        if failed > 0 {
            format!(" ({failed} failed, see stderr)")
        } else {
            String::new()
        },
        rows.first()
            .map_or(Aggregation::BENCHMARK, |r| r.agg.rule)
            .rule()
    );
    s.push_str("## ALL, sorted by 1 − RI\n\n");
    s.push_str(&all_table(rows));
    s.push_str("\n## For context\n\n");
    let mut header = vec!["method"];
    header.extend(SCORE_HEADER);
    let peers: Vec<Vec<String>> = PEERS
        .iter()
        .map(|(n, v)| {
            let mut c = vec![n.to_string()];
            c.extend(v.iter().map(|x| {
                if x.is_nan() {
                    "–".into()
                } else {
                    format!("{x:.3}")
                }
            }));
            c
        })
        .collect();
    s.push_str(&markdown_table(&header, &peers));
    if let Some(b) = rows.iter().find(|r| r.method == best) {
        let _ = writeln!(
            s,
            "\n## Per class: {best} (best AutoBFG variant by 1 − RI)\n"
        );
        let mut header = vec!["class", "meshes"];
        header.extend(SCORE_HEADER);
        let mut body: Vec<Vec<String>> = b
            .agg
            .classes
            .iter()
            .map(|c| {
                let mut r = vec![c.class.clone(), c.meshes.to_string()];
                r.extend(score_cells(&c.mean));
                r
            })
            .collect();
        let mut all = vec![
            "ALL".to_string(),
            b.agg
                .classes
                .iter()
                .map(|c| c.meshes)
                .sum::<usize>()
                .to_string(),
        ];
        all.extend(score_cells(&b.agg.all));
        body.push(all);
        s.push_str(&markdown_table(&header, &body));
    }
    s
}

/// `table6_1.csv`: `class,meshes,mean_samples,pct_inside,dissertation_pct_inside`.
pub fn table6_1_csv(rows: &[InsideRow]) -> String {
    let mut s = String::from("class,meshes,mean_samples,pct_inside,dissertation_pct_inside\n");
    for r in rows {
        let d = dissertation(&r.class).map(|d| d.inside).or_else(|| {
            (r.class == "ALL").then(|| DISSERTATION.iter().map(|d| d.inside).sum::<f64>() / 19.0)
        });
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

fn dissertation_mean(f: fn(&crate::psb::skeleton_measures::Dissertation) -> f64) -> f64 {
    DISSERTATION.iter().map(f).sum::<f64>() / DISSERTATION.len() as f64
}

/// `table6_2.csv` (`topo = false`) or `table6_3.csv` (`topo = true`):
/// `class,meshes,Avg_F,Avg_J,Avg_C,J_pm1,C_pm1,dissertation_J_pm1,dissertation_C_pm1`
/// (percentages).
///
/// ```
/// use bfg_eval::psb::skeleton_measures::{part_table, BfgCounts};
/// let c = BfgCounts { fronts: 7, junctions: 1, caps: 2, distill_rounds: 1, loops: 0 };
/// let csv = bfg_eval::psb::tables::parts_csv(&part_table(&[("Cup", c)]), false);
/// assert_eq!(csv.lines().nth(1), Some("Cup,1,7.000,1.000,2.000,100.0,100.0,90,100"));
/// ```
pub fn parts_csv(rows: &[PartRow], topo: bool) -> String {
    let mut s = String::from(
        "class,meshes,Avg_F,Avg_J,Avg_C,J_pm1,C_pm1,dissertation_J_pm1,dissertation_C_pm1\n",
    );
    for r in rows {
        let (dj, dc) = dissertation_parts(&r.class, topo);
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{}",
            r.class,
            r.meshes,
            num(r.avg_f, 3),
            num(r.avg_j, 3),
            num(r.avg_c, 3),
            num(r.j_pm1, 1),
            num(r.c_pm1, 1),
            opt(dj, 0, ""),
            opt(dc, 0, "")
        );
    }
    s
}

fn dissertation_parts(class: &str, topo: bool) -> (Option<f64>, Option<f64>) {
    if class == "ALL" {
        return if topo {
            (
                Some(dissertation_mean(|d| d.topo_j)),
                Some(dissertation_mean(|d| d.topo_c)),
            )
        } else {
            (
                Some(dissertation_mean(|d| d.auto_j)),
                Some(dissertation_mean(|d| d.auto_c)),
            )
        };
    }
    match dissertation(class) {
        Some(d) if topo => (Some(d.topo_j), Some(d.topo_c)),
        Some(d) => (Some(d.auto_j), Some(d.auto_c)),
        None => (None, None),
    }
}

fn dissertation_rounds(class: &str) -> Option<f64> {
    if class == "ALL" {
        Some(dissertation_mean(|d| d.rounds))
    } else {
        dissertation(class).map(|d| d.rounds)
    }
}

/// `table4_1.csv`: `class,meshes,rounds,dissertation_rounds` (AutoBFG).
pub fn table4_1_csv(rows: &[PartRow]) -> String {
    let mut s = String::from("class,meshes,rounds,dissertation_rounds\n");
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{}",
            r.class,
            r.meshes,
            num(r.rounds, 3),
            opt(dissertation_rounds(&r.class), 2, "")
        );
    }
    s
}

/// `loops.csv`: per mesh `id,class,genus,auto_loops,topo_loops,agree`
/// (`agree` compares the AutoBFG loops with the genus; empty genus when
/// unknown).
pub fn loops_csv(results: &[MeshResult]) -> String {
    let mut s = String::from("id,class,genus,auto_loops,topo_loops,agree\n");
    for r in results {
        let k = &r.skeleton;
        let _ = writeln!(
            s,
            "{},{},{},{},{},{}",
            r.id,
            r.class,
            k.genus.map_or(String::new(), |g| g.to_string()),
            k.auto.loops,
            k.topo.map_or(String::new(), |t| t.loops.to_string()),
            k.genus
                .map_or(String::new(), |g| (g as usize == k.auto.loops).to_string())
        );
    }
    s
}

/// Correlation across classes of our column with the dissertation's
/// (`ALL` left out); NaN if fewer than two classes match.
fn correlation(rows: &[(String, f64)], theirs: fn(&str) -> Option<f64>) -> f64 {
    let (a, b): (Vec<f64>, Vec<f64>) = rows
        .iter()
        .filter(|(c, _)| c != "ALL")
        .filter_map(|(c, v)| theirs(c).map(|t| (*v, t)))
        .unzip();
    pearson(&a, &b)
}

/// The loops-vs-genus figures: `(meshes with known genus, of which genus > 0,
/// AutoBFG agreements, TopoBFG agreements, TopoBFG meshes)`.
pub type LoopsSummary = (usize, usize, usize, usize, usize);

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
            let d = if r.class == "ALL" {
                Some(dissertation_mean(|d| d.inside))
            } else {
                dissertation(&r.class).map(|d| d.inside)
            };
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
    let corr = correlation(
        &inside
            .iter()
            .map(|r| (r.class.clone(), r.pct_inside))
            .collect::<Vec<_>>(),
        |c| dissertation(c).map(|d| d.inside),
    );
    let _ = writeln!(
        s,
        "\nCorrelation across classes with the dissertation: {}\n",
        num(corr, 2)
    );
    for (title, rows, topo) in [
        ("Table 6.2: AutoBFG part structure", auto, false),
        ("Table 6.3: TopoBFG (seed 0) part structure", topo, true),
    ] {
        let _ = writeln!(
            s,
            "## {title}\n\nJ±1 (C±1): % of the class's meshes whose junction (cap) count is \
             within 1 of the class mean (unrounded).\n"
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
                ]
            })
            .collect();
        s.push_str(&markdown_table(
            &[
                "class", "meshes", "Avg_F", "Avg_J", "Avg_C", "J±1 %", "diss.", "C±1 %", "diss.",
            ],
            &body,
        ));
        s.push('\n');
    }
    s.push_str("## Table 4.1: distillation rounds of the final AutoBFG\n\n");
    let body: Vec<Vec<String>> = auto
        .iter()
        .map(|r| {
            vec![
                r.class.clone(),
                num(r.rounds, 2),
                opt(dissertation_rounds(&r.class), 2, ""),
            ]
        })
        .collect();
    s.push_str(&markdown_table(&["class", "rounds", "dissertation"], &body));
    let corr = correlation(
        &auto
            .iter()
            .map(|r| (r.class.clone(), r.rounds))
            .collect::<Vec<_>>(),
        |c| dissertation(c).map(|d| d.rounds),
    );
    let _ = writeln!(
        s,
        "\nCorrelation across classes with the dissertation: {}\n",
        num(corr, 2)
    );
    let (known, positive, agree_auto, agree_topo, topo_n) = loops;
    let _ = writeln!(
        s,
        "## Skeleton loops vs surface genus\n\n\
         {known} meshes with a known genus, {positive} of genus > 0. Loops = genus: \
         AutoBFG {agree_auto} of {known} ({}%), TopoBFG seed 0 {agree_topo} of {topo_n} ({}%). \
         Per mesh in loops.csv.",
        num(pct(agree_auto, known), 1),
        num(pct(agree_topo, topo_n), 1),
    );
    s
}

/// `100 a / b`, NaN when `b = 0`.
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
    use crate::aggregation::Aggregation;

    fn s(ri: f64, cd: Option<f64>) -> Scores {
        Scores {
            cd,
            hd: 0.1,
            rm: 0.2,
            rf: 0.0,
            ri,
            gce: 0.05,
            lce: 0.025,
        }
    }

    #[test]
    fn csv_rows_per_class_then_all() {
        let a = MethodRow {
            method: "auto-fan".into(),
            agg: Aggregation::BENCHMARK.aggregate(&[
                ("B", s(0.3, Some(0.5))),
                ("A", s(0.1, None)),
                ("A", s(0.2, Some(1.0))),
            ]),
            segments: Some(4.0),
            median_ms: Some(12.0),
        };
        let csv = segmentation_csv(std::slice::from_ref(&a));
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], SEGMENTATION_HEADER);
        assert_eq!(
            lines[1],
            "auto-fan,A,1.000000,0.100000,0.200000,0.000000,0.150000,0.050000,0.025000"
        );
        assert!(lines[2].starts_with("auto-fan,B,0.500000,"));
        // ALL: RI = mean(0.15, 0.3), CD = mean(1.0, 0.5).
        assert!(lines[3].starts_with("auto-fan,ALL,0.750000,0.100000,0.200000,0.000000,0.225000,"));
        assert_eq!(lines.len(), 4);
    }

    #[test]
    fn all_table_sorts_by_ri_and_marks_undefined_cd() {
        let row = |m: &str, ri, cd| MethodRow {
            method: m.into(),
            agg: Aggregation::BENCHMARK.aggregate(&[("A", s(ri, cd))]),
            segments: None,
            median_ms: None,
        };
        let t = all_table(&[row("b", 0.5, None), row("a", 0.2, Some(0.3))]);
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines.len(), 4);
        assert!(lines[2].starts_with("| a | 0.300 |"), "{}", lines[2]);
        assert!(lines[3].starts_with("| b | – |"), "{}", lines[3]);
        let md = segmentation_md(&[row("a", 0.2, None)], "a", 1, 0);
        assert!(md.contains("CGAL SDF (peer) | 0.401 | 0.227"));
        assert!(md.contains("## Per class: a"));
    }

    #[test]
    fn spread_and_median() {
        assert!(std_dev(&[1.0]).is_nan());
        assert!((std_dev(&[1.0, 2.0, 3.0]) - 1.0).abs() < 1e-12);
        assert_eq!(median(&[5.0]), 5.0);
        assert!(median(&[]).is_nan());
        let csv = spread_csv(&[("topo-fan".into(), vec![s(0.3, None)])]);
        assert_eq!(csv.lines().nth(1), Some("topo-fan,1,,,,,,,"));
        assert_eq!(pct(59, 380), 100.0 * 59.0 / 380.0);
        assert!(pct(1, 0).is_nan());
    }

    #[test]
    fn skeleton_tables_carry_the_dissertation() {
        use crate::psb::skeleton_measures::{inside_table, part_table, BfgCounts};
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
        };
        let p = part_table(&[("Teddy", c)]);
        assert_eq!(table4_1_csv(&p).lines().nth(1), Some("Teddy,1,2.000,1.90"));
        assert_eq!(
            parts_csv(&p, true).lines().nth(1),
            Some("Teddy,1,3.000,0.000,2.000,100.0,100.0,55,40")
        );
        let md = skeleton_md(&t, &p, &p, (1, 1, 0, 1, 1));
        assert!(md.contains("| Cup | 1 | 100.0 | 40.00 | 39.58 |"));
        assert!(md.contains("AutoBFG 0 of 1 (0.0%), TopoBFG seed 0 1 of 1 (100.0%)"));
    }
}
