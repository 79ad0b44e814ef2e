//! Reading a peer's `cases.csv` (the layout of [`CASES_HEADER`], as
//! `benches/peers/open3d_align.py` writes it) into [`Results`], so that the
//! peers' rows join the tables and the performance curves. Methods already
//! in the results are not overwritten; a row whose case this run does not
//! have (another class, `--limit`) is skipped and counted.

use std::path::Path;

use crate::align_bench::cases::Condition;
use crate::align_bench::results::{
    CaseOutcome, Direction, MethodInfo, MethodKind, Results, CASES_HEADER,
};
use crate::psb::BenchError;

fn number(field: &str) -> Result<f64, String> {
    if field.is_empty() {
        return Ok(f64::NAN);
    }
    field
        .parse()
        .map_err(|_| format!("expected a number, found `{field}`"))
}

/// Adds the methods of `text` (a peer's `cases.csv`, named `path` in
/// errors) to `results` as [`MethodKind::Peer`] rows. Returns how many rows
/// were skipped (their case is not in this run, or the method is one of
/// ours). O(rows · log cases).
///
/// # Errors
/// Another header, or a malformed line (naming its 1-based line).
///
/// ```
/// use bfg_eval::align_bench::cases::{Case, Condition};
/// use bfg_eval::align_bench::results::{Results, CASES_HEADER};
/// let mut r = Results::default();
/// r.cases = vec![Case { condition: Condition::SameClass, class: "Ant".into(), p: 81, q: 82 }];
/// let text = format!("{CASES_HEADER}\niii,o3d,Ant,81,82,0.2,0.1,0.3,open3d,open3d,0\niii,o3d,Cup,21,21,0.5,0.5,,open3d,,0\n");
/// let skipped = bfg_eval::align_bench::peers::add_peer_cases(&mut r, &text, std::path::Path::new("c.csv")).unwrap();
/// assert_eq!((skipped, r.methods[0].name.as_str(), r.outcomes[0][0].value), (1, "o3d", 0.2));
/// ```
pub fn add_peer_cases(results: &mut Results, text: &str, path: &Path) -> Result<usize, BenchError> {
    let mut lines = text.lines().enumerate();
    match lines.next() {
        Some((_, h)) if h.trim() == CASES_HEADER => {}
        _ => {
            return Err(BenchError::new(format!(
                "{}:line 1: expected the header `{CASES_HEADER}`",
                path.display()
            )))
        }
    }
    let ours: Vec<String> = results
        .methods
        .iter()
        .filter(|m| m.kind != MethodKind::Peer)
        .map(|m| m.name.clone())
        .collect();
    let mut index: Vec<((Condition, String, u32, u32), usize)> = results
        .cases
        .iter()
        .enumerate()
        .map(|(i, c)| ((c.condition, c.class.clone(), c.p, c.q), i))
        .collect();
    index.sort();
    let mut skipped = 0;
    for (i, line) in lines {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let bad = |what: String| {
            BenchError::new(format!(
                "{}:line {}: {what}, found `{line}`",
                path.display(),
                i + 1
            ))
        };
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 11 {
            return Err(bad(format!("expected 11 fields, got {}", f.len())));
        }
        let condition = Condition::from_name(f[0])
            .ok_or_else(|| bad("expected the condition i, ii or iii".into()))?;
        let id = |s: &str| {
            s.parse::<u32>()
                .map_err(|_| bad("expected a mesh id".into()))
        };
        let (p, q) = (id(f[3])?, id(f[4])?);
        let nums: Vec<f64> = [f[5], f[6], f[7]]
            .iter()
            .map(|s| number(s))
            .collect::<Result<_, _>>()
            .map_err(bad)?;
        let failures: usize = f[10]
            .parse()
            .map_err(|_| bad("expected a failure count".into()))?;
        let method = f[1];
        if ours.iter().any(|m| m == method) {
            skipped += 1;
            continue;
        }
        let Ok(k) = index.binary_search_by(|(key, _)| {
            (key.0, key.1.as_str(), key.2, key.3).cmp(&(condition, f[2], p, q))
        }) else {
            skipped += 1;
            continue;
        };
        let case = index[k].1;
        let m = match results.method(method) {
            Some(m) => m,
            None => {
                results.methods.push(MethodInfo {
                    name: method.to_string(),
                    kind: MethodKind::Peer,
                    about: format!("peer, read from {}", path.display()),
                });
                results
                    .outcomes
                    .push(vec![CaseOutcome::missing(); results.cases.len()]);
                results.methods.len() - 1
            }
        };
        let mut directions = Vec::new();
        for (k, (e, path)) in [(nums[1], f[8]), (nums[2], f[9])].into_iter().enumerate() {
            if k == 1 && p == q {
                break;
            }
            directions.push(Direction {
                error: e,
                path: path.to_string(),
                reflection: false,
                failure: (directions.len() < failures).then(|| "failed (peer)".to_string()),
            });
        }
        results.outcomes[m][case] = CaseOutcome {
            value: nums[0],
            directions,
        };
    }
    Ok(skipped)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::align_bench::cases::Case;

    #[test]
    fn bad_lines_name_the_line() {
        let mut r = Results {
            cases: vec![Case {
                condition: Condition::Noisy,
                class: "Ant".into(),
                p: 81,
                q: 81,
            }],
            ..Results::default()
        };
        let p = Path::new("peer.csv");
        let e = add_peer_cases(&mut r, "x\n", p).unwrap_err();
        assert!(e
            .to_string()
            .starts_with("peer.csv:line 1: expected the header"));
        let t = format!("{CASES_HEADER}\nii,o,Ant,81,81,zero,0,,x,,0\n");
        let e = add_peer_cases(&mut r, &t, p).unwrap_err();
        assert_eq!(
            e.to_string(),
            "peer.csv:line 2: expected a number, found `zero`, found `ii,o,Ant,81,81,zero,0,,x,,0`"
        );
        let t = format!("{CASES_HEADER}\nii,o,Ant,81,81,0.5,0.5,,x,,1\n");
        assert_eq!(add_peer_cases(&mut r, &t, p).unwrap(), 0);
        assert_eq!(r.outcomes[0][0].failures(), 1);
        assert_eq!(r.outcomes[0][0].directions.len(), 1);
    }
}
