//! The performance curves (the dissertation's Figures 7.5–7.9): per
//! condition and class (and the pooled `HEADLINE` and `ALL`), each method's
//! case values sorted ascending, one line per method, the oracle dashed.
//! The y axis stops at a normalised error of 1 (a whole bounding-box
//! diagonal away); larger values are drawn at the top edge.

use crate::align_bench::cases::Case;
use crate::align_bench::results::{MethodKind, Results};
use crate::align_bench::stats::{ALL_GROUP, HEADLINE, HEADLINE_GROUP};
use crate::charts::{line_chart, Line};

/// One chart: its file name (without folder) and the SVG text.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    /// `<condition>-<group>.svg`, e.g. `iii-Ant.svg`.
    pub file: String,
    /// The SVG document.
    pub svg: String,
}

/// Every chart of `results`: per condition, one per class, `HEADLINE` (when
/// a headline class ran) and `ALL`. Methods without a value in a group are
/// left out of its chart. Cost O(methods · cases · log).
pub fn curves(results: &Results) -> Vec<Curve> {
    let mut groups = results.classes();
    if groups.iter().any(|c| HEADLINE.contains(&c.as_str())) {
        groups.push(HEADLINE_GROUP.into());
    }
    groups.push(ALL_GROUP.into());
    let mut out = Vec::new();
    for condition in results.conditions() {
        for g in &groups {
            let keep = |c: &Case| {
                c.condition == condition
                    && match g.as_str() {
                        HEADLINE_GROUP => HEADLINE.contains(&c.class.as_str()),
                        ALL_GROUP => true,
                        class => c.class == class,
                    }
            };
            let lines: Vec<Line> = results
                .methods
                .iter()
                .enumerate()
                .filter_map(|(m, method)| {
                    let mut v: Vec<f64> = results
                        .values(m, keep)
                        .into_iter()
                        .filter(|x| !x.is_nan())
                        .collect();
                    if v.is_empty() {
                        return None;
                    }
                    v.sort_by(f64::total_cmp);
                    Some(Line {
                        name: method.name.clone(),
                        values: v,
                        dashed: method.kind == MethodKind::Oracle,
                    })
                })
                .collect();
            if lines.is_empty() {
                continue;
            }
            let max = lines
                .iter()
                .flat_map(|l| l.values.iter())
                .copied()
                .filter(|v| v.is_finite())
                .fold(0.0f64, f64::max);
            let title = format!("({}) {g}: performance curves", condition.name());
            let svg = line_chart(
                &title,
                "case, sorted by error",
                "normalised landmark error",
                &lines,
                Some(max.min(1.0)),
            );
            out.push(Curve {
                file: format!("{}-{g}.svg", condition.name()),
                svg,
            });
        }
    }
    out
}
