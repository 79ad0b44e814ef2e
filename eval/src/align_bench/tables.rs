//! The text outputs: `cases.csv` (every case value and direction),
//! `errors.csv` (the [`stat_rows`](super::stats::stat_rows)), `timing.csv`,
//! and the Markdown `errors.md` / `timing.md` and the printed summary.
//! Deterministic apart from the timing files: fixed decimals, fixed order.
//! CSV numbers have 6 decimals (errors below 1e-3 in scientific notation,
//! so that condition (i)'s 1e-12 figures survive); Markdown 3, NaN is an
//! empty cell (CSV) or `–` (Markdown).

use std::fmt::Write;

use crate::align_bench::cases::Condition;
use crate::align_bench::reference::ISSUE_REFERENCES;
use crate::align_bench::results::{MethodKind, Results, Timing, CASES_HEADER};
use crate::align_bench::stats::{find, median, StatRow, ALL_GROUP, HEADLINE, HEADLINE_GROUP};
use crate::psb::tables::markdown_table;

/// The header of `errors.csv`.
pub const ERRORS_HEADER: &str =
    "condition,method,kind,group,n,mean,median,area,mean_cross,n_odd,mean_odd,failures";

/// A CSV number: 6 decimals, scientific below 1e-3 (but not 0), empty for NaN.
///
/// ```
/// use bfg_eval::align_bench::tables::csv_num;
/// assert_eq!((csv_num(0.25), csv_num(3.2e-12), csv_num(0.0), csv_num(f64::NAN)),
///            ("0.250000".into(), "3.200000e-12".into(), "0.000000".into(), String::new()));
/// ```
pub fn csv_num(x: f64) -> String {
    if x.is_nan() {
        String::new()
    } else if x != 0.0 && x.abs() < 1e-3 {
        format!("{x:.6e}")
    } else {
        format!("{x:.6}")
    }
}

/// A Markdown number: 3 decimals, `1.2e-9` style below 1e-3 (but not 0),
/// `–` for NaN.
///
/// ```
/// use bfg_eval::align_bench::tables::md_num;
/// assert_eq!((md_num(0.1234), md_num(2.5e-10), md_num(f64::NAN)), ("0.123".into(), "2.5e-10".into(), "–".into()));
/// ```
pub fn md_num(x: f64) -> String {
    if x.is_nan() {
        "–".into()
    } else if x != 0.0 && x.abs() < 1e-3 {
        format!("{x:.1e}")
    } else {
        format!("{x:.3}")
    }
}

/// `cases.csv`: [`CASES_HEADER`], then per method and case (method order,
/// then case order) the value, the two directions' errors and paths (the
/// second empty for a self-pair) and the failed directions; cases a method
/// did not run on are left out.
pub fn cases_csv(results: &Results) -> String {
    let mut s = String::from(CASES_HEADER);
    s.push('\n');
    for (m, method) in results.methods.iter().enumerate() {
        for (case, o) in results.cases.iter().zip(&results.outcomes[m]) {
            if o.directions.is_empty() && o.value.is_nan() {
                continue;
            }
            let d = |k: usize| o.directions.get(k);
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{},{},{},{}",
                case.condition.name(),
                method.name,
                case.class,
                case.p,
                case.q,
                csv_num(o.value),
                d(0).map_or(String::new(), |d| csv_num(d.error)),
                d(1).map_or(String::new(), |d| csv_num(d.error)),
                d(0).map_or("", |d| d.path.as_str()),
                d(1).map_or("", |d| d.path.as_str()),
                o.failures()
            );
        }
    }
    s
}

/// `errors.csv`: [`ERRORS_HEADER`], then one line per [`StatRow`].
pub fn errors_csv(results: &Results, rows: &[StatRow]) -> String {
    let mut s = String::from(ERRORS_HEADER);
    s.push('\n');
    for r in rows {
        let m = &results.methods[r.method];
        let st = &r.stats;
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{}",
            r.condition.name(),
            m.name,
            m.kind.name(),
            r.group,
            st.n,
            csv_num(st.mean),
            csv_num(st.median),
            csv_num(st.area),
            csv_num(st.mean_cross),
            st.n_odd,
            csv_num(st.mean_odd),
            st.failures
        );
    }
    s
}

/// Figures of one timing entry: `(items, mean ms, median ms, p90 ms, total s)`.
fn timing_figures(t: &Timing) -> (usize, f64, f64, f64, f64) {
    let n = t.seconds.len();
    if n == 0 {
        return (0, f64::NAN, f64::NAN, f64::NAN, 0.0);
    }
    let total: f64 = t.seconds.iter().sum();
    let mut v = t.seconds.clone();
    v.sort_by(f64::total_cmp);
    let p90 = v[((n as f64 * 0.9).ceil() as usize).clamp(1, n) - 1];
    (
        n,
        total / n as f64 * 1e3,
        median(&v) * 1e3,
        p90 * 1e3,
        total,
    )
}

/// `timing.csv`: `stage,name,items,mean_ms,median_ms,p90_ms,total_s`, the
/// analysis (`Prepared::new`, per mesh instance) per preparation kind, then
/// the alignment (correspondence + fit + refinement, per direction) per
/// method. Wall seconds of the job on its worker thread.
pub fn timing_csv(results: &Results) -> String {
    let mut s = String::from("stage,name,items,mean_ms,median_ms,p90_ms,total_s\n");
    for (stage, list) in [("analysis", &results.analysis), ("align", &results.align)] {
        for t in list.iter() {
            let (n, mean, med, p90, total) = timing_figures(t);
            let _ = writeln!(
                s,
                "{stage},{},{n},{:.4},{:.4},{:.4},{:.3}",
                t.name, mean, med, p90, total
            );
        }
    }
    s
}

/// `timing.md`: the timing table (Figure 7.10's split).
pub fn timing_md(results: &Results) -> String {
    let mut rows = Vec::new();
    for (stage, list) in [
        (
            "analysis (Prepared::new, per mesh instance)",
            &results.analysis,
        ),
        (
            "correspondence + fit + refinement (align, per direction)",
            &results.align,
        ),
    ] {
        for t in list.iter() {
            let (n, mean, med, p90, total) = timing_figures(t);
            rows.push(vec![
                format!("{stage}: {}", t.name),
                n.to_string(),
                format!("{mean:.2}"),
                format!("{med:.2}"),
                format!("{p90:.2}"),
                format!("{total:.1}"),
            ]);
        }
    }
    let mut s = String::from(
        "# Alignment benchmark: timing (wall seconds of each job on its worker thread)\n\n",
    );
    s.push_str(&markdown_table(
        &[
            "stage: name",
            "items",
            "mean ms",
            "median ms",
            "p90 ms",
            "total s",
        ],
        &rows,
    ));
    s
}

/// The non-oracle methods' indices, in table order.
fn competitors(results: &Results) -> Vec<usize> {
    (0..results.methods.len())
        .filter(|&m| results.methods[m].kind != MethodKind::Oracle)
        .collect()
}

/// Per class of `condition`: the method with the lowest area among the
/// non-oracle methods that ran on every case of the class (`None` when
/// none did). Ties go to the first in table order.
pub fn area_winners(
    results: &Results,
    rows: &[StatRow],
    condition: Condition,
) -> Vec<(String, Option<usize>)> {
    results
        .classes()
        .into_iter()
        .map(|class| {
            let cases = results
                .cases
                .iter()
                .filter(|c| c.condition == condition && c.class == class)
                .count();
            let mut best: Option<(usize, f64)> = None;
            for m in competitors(results) {
                let Some(r) = find(rows, condition, m, &class) else {
                    continue;
                };
                if r.stats.n != cases || cases == 0 {
                    continue;
                }
                if best.is_none_or(|(_, a)| r.stats.area < a) {
                    best = Some((m, r.stats.area));
                }
            }
            (class, best.map(|b| b.0))
        })
        .collect()
}

/// The overall table of one condition: per method, the `HEADLINE` figures
/// (when present) and the `ALL` ones.
fn overall_table(results: &Results, rows: &[StatRow], condition: Condition) -> String {
    let headline = rows
        .iter()
        .any(|r| r.condition == condition && r.group == HEADLINE_GROUP);
    let mut body = Vec::new();
    for (m, method) in results.methods.iter().enumerate() {
        let mut row = vec![method.name.clone()];
        let groups: &[&str] = if headline {
            &[HEADLINE_GROUP, ALL_GROUP]
        } else {
            &[ALL_GROUP]
        };
        let mut any = false;
        for g in groups {
            let Some(r) = find(rows, condition, m, g) else {
                row.extend(std::iter::repeat_n("–".to_string(), 5));
                continue;
            };
            let st = &r.stats;
            any |= st.n > 0;
            row.push(md_num(st.mean));
            row.push(md_num(st.median));
            if *g == HEADLINE_GROUP || !headline {
                row.push(md_num(st.area));
                if condition == Condition::SameClass {
                    row.push(md_num(st.mean_cross));
                }
            }
            row.push(md_num(st.mean_odd));
            if *g == ALL_GROUP {
                row.push(format!("{} / {}", st.n, st.failures));
            }
        }
        if any {
            body.push(row);
        }
    }
    let mut header: Vec<String> = vec!["method".into()];
    let groups: &[&str] = if headline {
        &[HEADLINE_GROUP, ALL_GROUP]
    } else {
        &[ALL_GROUP]
    };
    for g in groups {
        header.push(format!("{g} mean"));
        header.push(format!("{g} median"));
        if *g == HEADLINE_GROUP || !headline {
            header.push(format!("{g} area"));
            if condition == Condition::SameClass {
                header.push(format!("{g} mean P≠Q"));
            }
        }
        header.push(format!("{g} mean, odd ids"));
        if *g == ALL_GROUP {
            header.push("values / failed directions".into());
        }
    }
    let h: Vec<&str> = header.iter().map(String::as_str).collect();
    markdown_table(&h, &body)
}

/// The per-class table of one condition and figure (`mean` or `area`):
/// classes down, methods across, the lowest non-oracle value in bold.
fn class_table(results: &Results, rows: &[StatRow], condition: Condition, area: bool) -> String {
    let methods: Vec<usize> = (0..results.methods.len())
        .filter(|&m| find(rows, condition, m, ALL_GROUP).is_some_and(|r| r.stats.n > 0))
        .collect();
    let mut groups = results.classes();
    if rows
        .iter()
        .any(|r| r.condition == condition && r.group == HEADLINE_GROUP)
    {
        groups.push(HEADLINE_GROUP.into());
    }
    groups.push(ALL_GROUP.into());
    let mut body = Vec::new();
    for g in &groups {
        let vals: Vec<f64> = methods
            .iter()
            .map(|&m| {
                find(rows, condition, m, g).map_or(f64::NAN, |r| {
                    if area {
                        r.stats.area
                    } else {
                        r.stats.mean
                    }
                })
            })
            .collect();
        let best = methods
            .iter()
            .zip(&vals)
            .filter(|(m, v)| results.methods[**m].kind != MethodKind::Oracle && !v.is_nan())
            .min_by(|a, b| a.1.total_cmp(b.1))
            .map(|(m, _)| *m);
        let mut row = vec![if HEADLINE.contains(&g.as_str()) {
            format!("{g}*")
        } else {
            g.clone()
        }];
        for (&m, v) in methods.iter().zip(&vals) {
            let cell = md_num(*v);
            row.push(if Some(m) == best {
                format!("**{cell}**")
            } else {
                cell
            });
        }
        body.push(row);
    }
    let mut header = vec!["class"];
    header.extend(methods.iter().map(|&m| results.methods[m].name.as_str()));
    markdown_table(&header, &body)
}

/// `errors.md`: per condition the overall table, the per-class means and
/// (for (iii)) areas with the area winners, the methods, and the issue's
/// reference figures.
pub fn errors_md(results: &Results, rows: &[StatRow]) -> String {
    let mut s = String::from(
        "# Alignment benchmark (the dissertation's Chapter 7)\n\n\
         Normalised landmark error (Eq. 7.5; pairs P ≠ Q: Eq. 7.6, the mean of both directions); \
         lower is better. Area = the sum of the sorted values (the area under the performance curve). \
         HEADLINE pools the nine headline classes (marked *), ALL every class with landmarks. \
         Odd ids: the cases whose meshes all have odd ids (the defaults were tuned on even ids). \
         Bold: the lowest non-oracle figure of the row.\n\n",
    );
    for condition in results.conditions() {
        let title = match condition {
            Condition::Identical => "(i) identical: X0(M) onto X1(M)",
            Condition::Noisy => "(ii) identical with noise: X0(M) onto X1(noisy M)",
            Condition::SameClass => {
                "(iii) same class: X0(M_P) onto X1(noisy M_Q), 20 self-pairs + 190 pairs a class"
            }
        };
        let _ = writeln!(s, "## Condition {title}\n");
        s.push_str(&overall_table(results, rows, condition));
        let _ = writeln!(s, "\nMean per class:\n");
        s.push_str(&class_table(results, rows, condition, false));
        if condition == Condition::SameClass {
            let _ = writeln!(s, "\nArea per class:\n");
            s.push_str(&class_table(results, rows, condition, true));
            let winners = area_winners(results, rows, condition);
            let mut counts: Vec<(String, usize, usize)> = Vec::new();
            for (class, w) in &winners {
                let Some(w) = w else { continue };
                let name = results.methods[*w].name.clone();
                let headline = usize::from(HEADLINE.contains(&class.as_str()));
                match counts.iter_mut().find(|c| c.0 == name) {
                    Some(c) => {
                        c.1 += 1;
                        c.2 += headline;
                    }
                    None => counts.push((name, 1, headline)),
                }
            }
            let _ = writeln!(
                s,
                "\nLowest area among the non-oracle methods that ran on every case: {}.",
                counts
                    .iter()
                    .map(|(n, all, h)| format!("{n} in {all} classes ({h} headline)"))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        if condition == Condition::Identical {
            s.push_str(&identical_target(results));
        }
        if condition == Condition::Noisy {
            s.push_str(&oracle_ratio(results, rows));
        }
        s.push('\n');
    }
    let _ = writeln!(s, "## Methods\n");
    let body: Vec<Vec<String>> = results
        .methods
        .iter()
        .map(|m| vec![m.name.clone(), m.kind.name().into(), m.about.clone()])
        .collect();
    s.push_str(&markdown_table(&["method", "kind", "what"], &body));
    let _ = writeln!(
        s,
        "\n## Reference: where the peers stood when issue 11 was filed (Open3D 0.20, HEADLINE, (iii) over the 190 pairs P ≠ Q)\n"
    );
    let body: Vec<Vec<String>> = ISSUE_REFERENCES
        .iter()
        .map(|r| vec![r.method.into(), r.condition.into(), md_num(r.mean)])
        .collect();
    s.push_str(&markdown_table(&["method", "condition", "mean"], &body));
    if !results.failed_meshes.is_empty() {
        let _ = writeln!(s, "\n## Meshes that failed\n");
        for (id, e) in &results.failed_meshes {
            let _ = writeln!(s, "- {id}: {e}");
        }
    }
    s
}

/// The (i) target per BFG method: of the meshes whose skeleton has a
/// junction (in that method's preparation), how many align to ≤ 1e-9, the
/// worst error among them, and the errors of the meshes without one.
fn identical_target(results: &Results) -> String {
    let mut s =
        String::from("\nTarget (i): error ≤ 1e-9 on every mesh whose skeleton has a junction.\n\n");
    let mut body = Vec::new();
    for (m, method) in results.methods.iter().enumerate() {
        if method.kind != MethodKind::Bfg {
            continue;
        }
        let prep = if method.name.starts_with("topo") {
            results
                .preparations
                .iter()
                .position(|p| p.starts_with("topo"))
        } else {
            results
                .preparations
                .iter()
                .position(|p| p.starts_with("auto"))
        };
        let Some(prep) = prep else { continue };
        let (mut ok, mut with, mut worst) = (0, 0, 0.0f64);
        let (mut ok_without, mut without, mut worst_without) = (0, 0, (0.0f64, 0u32));
        for (case, o) in results.cases.iter().zip(&results.outcomes[m]) {
            if case.condition != Condition::Identical || o.value.is_nan() {
                continue;
            }
            let Some(info) = results.meshes.iter().find(|x| x.id == case.p) else {
                continue;
            };
            if info.junctions.get(prep).copied().unwrap_or(0) > 0 {
                with += 1;
                ok += usize::from(o.value <= 1e-9);
                worst = worst.max(o.value);
            } else {
                without += 1;
                ok_without += usize::from(o.value <= 1e-9);
                if o.value >= worst_without.0 {
                    worst_without = (o.value, case.p);
                }
            }
        }
        body.push(vec![
            method.name.clone(),
            format!("{ok} of {with}"),
            md_num(worst),
            format!("{ok_without} of {without}"),
            if without == 0 {
                "–".into()
            } else {
                format!("{} (mesh {})", md_num(worst_without.0), worst_without.1)
            },
        ]);
    }
    s.push_str(&markdown_table(
        &[
            "method",
            "≤ 1e-9 (meshes with a junction)",
            "worst with a junction",
            "≤ 1e-9 (meshes without a junction)",
            "worst without a junction",
        ],
        &body,
    ));
    s
}

/// The (ii) target per BFG method: the classes whose mean is within 1.2×
/// the oracle's, and the ratio in the others.
fn oracle_ratio(results: &Results, rows: &[StatRow]) -> String {
    let Some(oracle) = results.method("oracle") else {
        return String::new();
    };
    let mut s =
        String::from("\nTarget (ii): within 1.2× of the landmark oracle in every class.\n\n");
    for (m, method) in results.methods.iter().enumerate() {
        if method.kind != MethodKind::Bfg {
            continue;
        }
        let (mut ok, mut all, mut misses) = (0, 0, Vec::new());
        for class in results.classes() {
            let get = |k: usize| {
                find(rows, Condition::Noisy, k, &class).map_or(f64::NAN, |r| r.stats.mean)
            };
            let (ours, best) = (get(m), get(oracle));
            if ours.is_nan() || best.is_nan() {
                continue;
            }
            all += 1;
            if ours <= 1.2 * best {
                ok += 1;
            } else {
                misses.push(format!("{class} {:.2}×", ours / best));
            }
        }
        let _ = writeln!(
            s,
            "- {}: {ok} of {all} classes{}",
            method.name,
            if misses.is_empty() {
                String::new()
            } else {
                format!("; misses: {}", misses.join(", "))
            }
        );
    }
    s
}

/// The printed summary: per condition the `HEADLINE` and `ALL` means of
/// every method, the area winners of (iii), timing and where the files are.
pub fn summary_text(results: &Results, rows: &[StatRow], wall_seconds: f64, out: &str) -> String {
    let mut s = String::new();
    let conditions = results.conditions();
    let mut header: Vec<String> = vec!["method".into()];
    for c in &conditions {
        header.push(format!("({}) HEADLINE", c.name()));
        header.push(format!("({}) ALL", c.name()));
        if *c == Condition::SameClass {
            header.push("(iii) ALL odd ids".into());
            header.push("(iii) HEADLINE P≠Q".into());
        }
    }
    let mut body = Vec::new();
    for (m, method) in results.methods.iter().enumerate() {
        let mut row = vec![method.name.clone()];
        for c in &conditions {
            let get = |g: &str| find(rows, *c, m, g).map(|r| r.stats);
            row.push(get(HEADLINE_GROUP).map_or("–".into(), |x| md_num(x.mean)));
            row.push(get(ALL_GROUP).map_or("–".into(), |x| md_num(x.mean)));
            if *c == Condition::SameClass {
                row.push(get(ALL_GROUP).map_or("–".into(), |x| md_num(x.mean_odd)));
                row.push(get(HEADLINE_GROUP).map_or("–".into(), |x| md_num(x.mean_cross)));
            }
        }
        body.push(row);
    }
    let _ = writeln!(
        s,
        "Alignment benchmark: {} meshes ({} failed), {} classes, {} cases, {} methods; mean normalised landmark error:\n",
        results.meshes.len(),
        results.failed_meshes.len(),
        results.classes().len(),
        results.cases.len(),
        results.methods.len()
    );
    let h: Vec<&str> = header.iter().map(String::as_str).collect();
    s.push_str(&markdown_table(&h, &body));
    if conditions.contains(&Condition::SameClass) {
        let winners = area_winners(results, rows, Condition::SameClass);
        let list: Vec<String> = winners
            .iter()
            .filter(|(c, _)| HEADLINE.contains(&c.as_str()))
            .map(|(c, w)| {
                format!(
                    "{c} {}",
                    w.map_or("–", |w| results.methods[w].name.as_str())
                )
            })
            .collect();
        if !list.is_empty() {
            let _ = writeln!(
                s,
                "\n(iii) lowest area, non-oracle, headline classes: {}",
                list.join(", ")
            );
        }
    }
    let _ = writeln!(
        s,
        "\ntiming (ms per job on its worker thread, median / mean):"
    );
    for t in &results.analysis {
        let (n, mean, med, _, total) = timing_figures(t);
        let _ = writeln!(
            s,
            "  analysis {}: {med:.1} / {mean:.1} ms per mesh instance ({n} instances, {total:.1} s)",
            t.name
        );
    }
    for t in &results.align {
        let (n, mean, med, _, total) = timing_figures(t);
        if n == 0 {
            continue;
        }
        let _ = writeln!(
            s,
            "  align {}: {med:.2} / {mean:.2} ms per direction ({n} directions, {total:.1} s)",
            t.name
        );
    }
    let _ = writeln!(
        s,
        "wall time {wall_seconds:.1} s; outputs in {out}: errors.{{csv,md}}, cases.csv, timing.{{csv,md}}, curves/*.svg"
    );
    s
}
