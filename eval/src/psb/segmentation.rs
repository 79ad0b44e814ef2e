//! The segmentation side of the run's report: one [`MethodRow`] per method
//! from the per-mesh results (every variant, the TopoBFG seed means, None,
//! Every and Human), the best AutoBFG variant, and the per-class charts.

use std::path::Path;

use crate::aggregation::Aggregation;
use crate::charts::{bar_chart, Series};
use crate::metrics::Scores;
use crate::psb::error::{write_file, BenchError};
use crate::psb::methods::{topo_groups, Variant};
use crate::psb::run::MeshResult;
use crate::psb::tables::{median, MethodRow};

/// The aggregated segmentation results of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct MethodTable {
    /// One row per method, in table order: the variants, the TopoBFG group
    /// means (`topo-<group>`), None, Every, and Human when some mesh has two
    /// human segmentations.
    pub rows: Vec<MethodRow>,
    /// Per TopoBFG group, the `ALL` scores of each of its seeds (for
    /// `topo_spread.csv`).
    pub spread: Vec<(String, Vec<Scores>)>,
    /// The best AutoBFG variant by `ALL` 1 − RI (empty if none was run).
    pub best: String,
}

/// Aggregates per-mesh `results` (scores in the order of `variants`) by
/// `rule`: a row per variant with its mean segment count and median
/// analysis time; a row per TopoBFG group of [`topo_groups`] whose seeds
/// ran, from the per-mesh mean over its seeds; the baselines None, Every and
/// Human (Human from the meshes with at least two human segmentations, and
/// left out when there is none). Cost O(methods · meshes · log meshes).
///
/// # Panics
/// If a result has fewer scores, segment counts or times than there are
/// `variants`.
pub fn method_table(
    results: &[MeshResult],
    variants: &[Variant],
    rule: Aggregation,
) -> MethodTable {
    let per = |f: &dyn Fn(&MeshResult) -> Option<Scores>| -> Vec<(&str, Scores)> {
        results
            .iter()
            .filter_map(|r| f(r).map(|s| (r.class.as_str(), s)))
            .collect()
    };
    let mut rows = Vec::new();
    for (k, v) in variants.iter().enumerate() {
        let segs: Vec<(&str, f64)> = results
            .iter()
            .map(|r| (r.class.as_str(), r.segments[k] as f64))
            .collect();
        let times: Vec<f64> = results.iter().map(|r| r.seconds[k]).collect();
        rows.push(MethodRow {
            method: v.name.clone(),
            agg: rule.aggregate(&per(&|r| Some(r.scores[k]))),
            segments: Some(rule.aggregate(&segs).all),
            median_ms: Some(1000.0 * median(&times)),
        });
    }
    let mut spread = Vec::new();
    for group in topo_groups() {
        let name = group.name.to_string();
        let prefix = format!("{name}-s");
        let ks: Vec<usize> = variants
            .iter()
            .enumerate()
            .filter(|(_, v)| v.name.starts_with(&prefix))
            .map(|(k, _)| k)
            .collect();
        if ks.is_empty() {
            continue;
        }
        let mean_of =
            |r: &MeshResult| Scores::mean(&ks.iter().map(|&k| r.scores[k]).collect::<Vec<_>>());
        let segs: Vec<(&str, f64)> = results
            .iter()
            .map(|r| {
                let m = ks.iter().map(|&k| r.segments[k] as f64).sum::<f64>() / ks.len() as f64;
                (r.class.as_str(), m)
            })
            .collect();
        let times: Vec<f64> = results
            .iter()
            .flat_map(|r| ks.iter().map(|&k| r.seconds[k]))
            .collect();
        spread.push((name.clone(), ks.iter().map(|&k| rows[k].agg.all).collect()));
        rows.push(MethodRow {
            method: name,
            agg: rule.aggregate(&per(&|r| Some(mean_of(r)))),
            segments: Some(rule.aggregate(&segs).all),
            median_ms: Some(1000.0 * median(&times)),
        });
    }
    let faces: Vec<(&str, f64)> = results
        .iter()
        .map(|r| (r.class.as_str(), r.faces as f64))
        .collect();
    rows.push(MethodRow {
        method: "None".into(),
        agg: rule.aggregate(&per(&|r| Some(r.none))),
        segments: Some(1.0),
        median_ms: None,
    });
    rows.push(MethodRow {
        method: "Every".into(),
        agg: rule.aggregate(&per(&|r| Some(r.every))),
        segments: Some(rule.aggregate(&faces).all),
        median_ms: None,
    });
    let human = per(&|r| r.human);
    if !human.is_empty() {
        rows.push(MethodRow {
            method: "Human".into(),
            agg: rule.aggregate(&human),
            segments: None,
            median_ms: None,
        });
    }
    let best = rows
        .iter()
        .filter(|r| r.method.starts_with("auto-"))
        .min_by(|a, b| a.agg.all.ri.total_cmp(&b.agg.all.ri))
        .map(|r| r.method.clone())
        .unwrap_or_default();
    MethodTable { rows, spread, best }
}

/// The metrics charted, with their titles.
const METRICS: [(&str, &str); 7] = [
    ("CD", "Cut Discrepancy"),
    ("HD", "Hamming distance"),
    ("Rm", "Hamming distance, missing rate Rm"),
    ("Rf", "Hamming distance, false-alarm rate Rf"),
    ("RI", "1 − Rand Index"),
    ("GCE", "Global Consistency Error"),
    ("LCE", "Local Consistency Error"),
];

fn metric(s: &Scores, m: &str) -> Option<f64> {
    match m {
        "CD" => s.cd,
        "HD" => Some(s.hd),
        "Rm" => Some(s.rm),
        "Rf" => Some(s.rf),
        "RI" => Some(s.ri),
        "GCE" => Some(s.gce),
        _ => Some(s.lce),
    }
}

/// Writes `dir/<metric>.svg` for the seven metrics: bars for each class of
/// `classes` and `ALL`, one series per charted method present in `table`
/// (the best AutoBFG variant, `auto-fan`, `topo-fan`, None, Every, Human).
///
/// A class missing from a method's rows leaves a gap in its series. Cost
/// O(metrics · methods · classes²), negligible.
///
/// # Errors
/// A chart that cannot be written (the folder must exist).
pub fn write_charts(dir: &Path, table: &MethodTable, classes: &[String]) -> Result<(), BenchError> {
    let mut chosen: Vec<&str> = vec![table.best.as_str()];
    for m in ["auto-fan", "topo-fan", "None", "Every", "Human"] {
        if !chosen.contains(&m) {
            chosen.push(m);
        }
    }
    let chart_rows: Vec<&MethodRow> = chosen
        .iter()
        .filter_map(|m| table.rows.iter().find(|r| r.method == *m))
        .collect();
    let mut categories: Vec<String> = classes.to_vec();
    categories.push("ALL".into());
    for (m, title) in METRICS {
        let series: Vec<Series> = chart_rows
            .iter()
            .map(|r| Series {
                name: r.method.clone(),
                values: categories
                    .iter()
                    .map(|c| {
                        if c == "ALL" {
                            metric(&r.agg.all, m)
                        } else {
                            r.agg
                                .classes
                                .iter()
                                .find(|x| &x.class == c)
                                .and_then(|x| metric(&x.mean, m))
                        }
                    })
                    .collect(),
            })
            .collect();
        let y = if m == "RI" { "1 − RI" } else { m };
        write_file(
            &dir.join(format!("{m}.svg")),
            &bar_chart(
                &format!("{title} per class (lower is better)"),
                y,
                &categories,
                &series,
            ),
        )?;
    }
    Ok(())
}
