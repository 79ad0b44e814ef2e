//! The segmentation tables: `segmentation.csv`, `segmentation.md` (the
//! `ALL` table, the peers, the per-class table of the best variant),
//! `topo_spread.csv` and `timing.csv`.

use std::fmt::Write;

use super::format::{markdown_table, num, opt};
use crate::aggregation::{Aggregate, Aggregation};
use crate::metrics::Scores;
use crate::psb::run::MeshResult;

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

/// The seven figures as CSV fields, 6 decimals, CD empty when undefined.
fn score_fields(s: &Scores) -> String {
    score_cells_with(s, 6, "").join(",")
}

/// The seven figures as Markdown cells, 3 decimals, CD `–` when undefined.
fn score_cells(s: &Scores) -> Vec<String> {
    score_cells_with(s, 3, "–")
}

/// CD, HD, Rm, Rf, 1 − RI, GCE, LCE with `prec` decimals; an undefined CD
/// is `missing`.
fn score_cells_with(s: &Scores, prec: usize, missing: &str) -> Vec<String> {
    let mut cells = vec![opt(s.cd, prec, missing)];
    cells.extend([s.hd, s.rm, s.rf, s.ri, s.gce, s.lce].map(|x| num(x, prec)));
    cells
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
/// O(n).
///
/// ```
/// use bfg_eval::psb::tables::std_dev;
/// assert_eq!(std_dev(&[1.0, 3.0]), 2f64.sqrt());
/// assert!(std_dev(&[1.0]).is_nan());
/// ```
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
/// each variant (`names`, in the results' variant order), 6 decimals.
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
/// per mesh and median analysis ms, as Markdown rows (a missing figure is
/// an empty cell, an undefined CD `–`).
///
/// ```
/// use bfg_eval::aggregation::Aggregation;
/// use bfg_eval::metrics::Scores;
/// use bfg_eval::psb::tables::{all_table, MethodRow};
/// let s = Scores { cd: None, hd: 0.25, rm: 0.0, rf: 0.5, ri: 0.5, gce: 0.0, lce: 0.0 };
/// let row = MethodRow { method: "None".into(), agg: Aggregation::BENCHMARK.aggregate(&[("Ant", s)]), segments: Some(1.0), median_ms: None };
/// let t = all_table(&[row]);
/// assert_eq!(t.lines().nth(2), Some("| None | – | 0.250 | 0.000 | 0.500 | 0.500 | 0.000 | 0.000 | 1.0 |  |"));
/// ```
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

#[cfg(test)]
mod tests {
    use super::*;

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
    }
}
