//! The figures of the tables: per condition, method and group (a class,
//! `HEADLINE` = the nine headline classes, `ALL`), the mean and median of
//! the case values, the area under the performance curve (the sum of the
//! sorted values), the mean over the pairs `P ≠ Q` only, and the mean over
//! the odd-id cases only (held out from the tuning of the defaults).
//!
//! `HEADLINE` and `ALL` pool the values of their classes (with classes of
//! equal size, as in the benchmark, the pooled mean is the mean of the
//! class means). Values that are NaN (a method that did not run on a case,
//! or a case without a comparable landmark set) are left out and not
//! counted in `n`.

use crate::align_bench::cases::{Case, Condition};
use crate::align_bench::results::Results;

/// The nine articulated classes of the dissertation that have landmarks
/// (SPEC §7.4), the headline set.
pub const HEADLINE: [&str; 9] = [
    "Human",
    "Ant",
    "Octopus",
    "Hand",
    "Armadillo",
    "Fourleg",
    "Airplane",
    "Chair",
    "Bird",
];

/// The name of the pooled headline group.
pub const HEADLINE_GROUP: &str = "HEADLINE";
/// The name of the pooled group of every class.
pub const ALL_GROUP: &str = "ALL";

/// The figures of one set of case values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stats {
    /// Values (NaN ones left out).
    pub n: usize,
    /// Their mean.
    pub mean: f64,
    /// Their median (mean of the two middle values for an even count).
    pub median: f64,
    /// The area under the performance curve: their sum (NaN without values).
    pub area: f64,
    /// The mean over the cases `P ≠ Q` (NaN if none).
    pub mean_cross: f64,
    /// How many values come from odd-id cases.
    pub n_odd: usize,
    /// The mean over the odd-id cases (NaN if none).
    pub mean_odd: f64,
    /// Failed alignment directions.
    pub failures: usize,
}

fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// The median of `v`; NaN when empty.
///
/// ```
/// assert_eq!(bfg_eval::align_bench::stats::median(&[0.3, 0.1, 0.2, 0.9]), 0.25);
/// ```
pub fn median(v: &[f64]) -> f64 {
    crate::psb::tables::median(v)
}

impl Stats {
    /// The figures of `(case, value, failures)` triples. O(n log n).
    ///
    /// ```
    /// use bfg_eval::align_bench::cases::{Case, Condition};
    /// use bfg_eval::align_bench::stats::Stats;
    /// let c = |p, q| Case { condition: Condition::SameClass, class: "Ant".into(), p, q };
    /// let (a, b, d) = (c(1, 1), c(1, 3), c(2, 3));
    /// let s = Stats::of([(&a, 0.1, 0), (&b, 0.3, 1), (&d, f64::NAN, 2)]);
    /// assert_eq!((s.n, s.n_odd, s.failures), (2, 2, 3));
    /// assert!((s.mean - 0.2).abs() < 1e-15 && (s.area - 0.4).abs() < 1e-15);
    /// assert_eq!(s.mean_cross, 0.3);
    /// assert!(Stats::of([(&d, f64::NAN, 0)]).area.is_nan());
    /// ```
    pub fn of<'a>(values: impl IntoIterator<Item = (&'a Case, f64, usize)>) -> Stats {
        let (mut all, mut cross, mut odd) = (Vec::new(), Vec::new(), Vec::new());
        let mut failures = 0;
        for (case, v, f) in values {
            failures += f;
            if v.is_nan() {
                continue;
            }
            all.push(v);
            if case.p != case.q {
                cross.push(v);
            }
            if case.odd() {
                odd.push(v);
            }
        }
        Stats {
            n: all.len(),
            mean: mean(&all),
            median: median(&all),
            // NaN, not Rust's −0.0 empty sum, when the method did not run.
            area: if all.is_empty() {
                f64::NAN
            } else {
                all.iter().sum()
            },
            mean_cross: mean(&cross),
            n_odd: odd.len(),
            mean_odd: mean(&odd),
            failures,
        }
    }
}

/// One row of `errors.csv`.
#[derive(Clone, Debug, PartialEq)]
pub struct StatRow {
    /// The condition.
    pub condition: Condition,
    /// The method's index in [`Results::methods`].
    pub method: usize,
    /// A class, [`HEADLINE_GROUP`] or [`ALL_GROUP`].
    pub group: String,
    /// The figures.
    pub stats: Stats,
}

/// Every row: per condition, per method, one per class (sorted), then
/// `HEADLINE` (when a headline class ran), then `ALL`. Cost O(methods ·
/// cases · log).
pub fn stat_rows(results: &Results) -> Vec<StatRow> {
    let classes = results.classes();
    let headline_present = classes.iter().any(|c| HEADLINE.contains(&c.as_str()));
    let mut groups: Vec<String> = classes.clone();
    if headline_present {
        groups.push(HEADLINE_GROUP.into());
    }
    groups.push(ALL_GROUP.into());
    let mut rows = Vec::new();
    for condition in results.conditions() {
        for m in 0..results.methods.len() {
            for g in &groups {
                let in_group = |c: &Case| {
                    c.condition == condition
                        && match g.as_str() {
                            HEADLINE_GROUP => HEADLINE.contains(&c.class.as_str()),
                            ALL_GROUP => true,
                            class => c.class == class,
                        }
                };
                let stats = Stats::of(
                    results
                        .cases
                        .iter()
                        .zip(&results.outcomes[m])
                        .filter(|(c, _)| in_group(c))
                        .map(|(c, o)| (c, o.value, o.failures())),
                );
                rows.push(StatRow {
                    condition,
                    method: m,
                    group: g.clone(),
                    stats,
                });
            }
        }
    }
    rows
}

/// The row of `condition`, method `m` and `group`, if any.
pub fn find<'a>(
    rows: &'a [StatRow],
    condition: Condition,
    m: usize,
    group: &str,
) -> Option<&'a StatRow> {
    rows.iter()
        .find(|r| r.condition == condition && r.method == m && r.group == group)
}
