//! The engine of `bfg align-batch`, generic over what a prepared mesh and an
//! alignment are (so it is tested without meshes): every distinct mesh is
//! prepared once, in parallel, then every pair is aligned, in parallel, from
//! the prepared meshes; results come back in the order of the pairs.

use std::path::{Path, PathBuf};

use rayon::prelude::*;

/// The distinct meshes of a list of pairs, in order of first appearance, and
/// per pair the indices of its source and target among them.
#[derive(Debug, PartialEq, Eq)]
pub struct Plan {
    /// The distinct meshes, as first written.
    pub meshes: Vec<PathBuf>,
    /// Per pair: `[source, target]` indices into `meshes`.
    pub pairs: Vec<[usize; 2]>,
}

impl Plan {
    /// The plan of `pairs` (source and target paths as written); two paths
    /// name one mesh when `key` maps them to the same value (e.g. the
    /// canonical path of the file).
    pub fn new<'a, K: Ord + Clone>(
        pairs: impl IntoIterator<Item = [&'a str; 2]>,
        key: impl Fn(&str) -> K,
    ) -> Plan {
        let mut index = std::collections::BTreeMap::new();
        let mut meshes = Vec::new();
        let mut ids = |path: &str| {
            *index.entry(key(path)).or_insert_with(|| {
                meshes.push(PathBuf::from(path));
                meshes.len() - 1
            })
        };
        let pairs = pairs.into_iter().map(|[s, t]| [ids(s), ids(t)]).collect();
        Plan { meshes, pairs }
    }
}

/// Progress of [`run`], reported from the worker threads.
pub enum Step<'a> {
    /// One mesh is prepared, or failed with this message (which names it).
    Mesh {
        /// Why it failed, if it did.
        error: Option<&'a str>,
    },
    /// One pair is aligned (or failed).
    Pair,
}

/// Prepares every mesh of `plan` once with `prepare`, then aligns every pair
/// with `align` from the prepared meshes, both in parallel on the current
/// rayon pool. Returns one result per pair, in the order of the pairs: a pair
/// whose source or target failed to prepare fails with that message (both,
/// one a line, when both failed), without calling `align`.
pub fn run<M, R>(
    plan: &Plan,
    prepare: impl Fn(&Path) -> Result<M, String> + Sync,
    align: impl Fn(&M, &M) -> Result<R, String> + Sync,
    progress: &(dyn Fn(Step<'_>) + Sync),
) -> Vec<Result<R, String>>
where
    M: Send + Sync,
    R: Send,
{
    let prepared: Vec<Result<M, String>> = plan
        .meshes
        .par_iter()
        .map(|path| {
            let r = prepare(path);
            progress(Step::Mesh {
                error: r.as_ref().err().map(String::as_str),
            });
            r
        })
        .collect();
    plan.pairs
        .par_iter()
        .map(|&[s, t]| {
            let r = match (&prepared[s], &prepared[t]) {
                (Ok(a), Ok(b)) => align(a, b),
                (Err(e), Ok(_)) | (Ok(_), Err(e)) => Err(e.clone()),
                (Err(e), Err(f)) if s == t || e == f => Err(e.clone()),
                (Err(e), Err(f)) => Err(format!("{e}\n{f}")),
            };
            progress(Step::Pair);
            r
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::Mutex;

    #[test]
    fn plan_shares_meshes() {
        let pairs = [["a", "b"], ["./a", "c"], ["b", "b"], ["c", "a"]];
        let plan = Plan::new(pairs, |p: &str| p.trim_start_matches("./").to_string());
        assert_eq!(
            plan.meshes,
            vec![PathBuf::from("a"), "b".into(), "c".into()]
        );
        assert_eq!(plan.pairs, vec![[0, 1], [0, 2], [1, 1], [2, 0]]);
        let empty = Plan::new([], |p: &str| p.to_string());
        assert!(empty.meshes.is_empty() && empty.pairs.is_empty());
    }

    #[test]
    fn each_mesh_is_prepared_once_and_failures_stay_with_their_pairs() {
        let names = ["a", "bad", "b", "a", "bad", "worse"];
        let pairs: Vec<[&str; 2]> = names.windows(2).map(|w| [w[0], w[1]]).collect();
        let plan = Plan::new(pairs.iter().copied().chain([["bad", "bad"]]), |p: &str| {
            p.to_string()
        });
        for threads in [1, 2, 4] {
            let calls = AtomicUsize::new(0);
            let seen = Mutex::new(Vec::new());
            let pairs_done = AtomicUsize::new(0);
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let out = pool.install(|| {
                run(
                    &plan,
                    |p| {
                        calls.fetch_add(1, Ordering::Relaxed);
                        let name = p.to_str().unwrap();
                        match name {
                            "bad" | "worse" => Err(format!("{name}: broken")),
                            _ => Ok(name.to_uppercase()),
                        }
                    },
                    |s, t| {
                        if s == t {
                            Err("same".to_string())
                        } else {
                            Ok(format!("{s}->{t}"))
                        }
                    },
                    &|step| match step {
                        Step::Mesh { error } => {
                            seen.lock().unwrap().push(error.map(str::to_string))
                        }
                        Step::Pair => {
                            pairs_done.fetch_add(1, Ordering::Relaxed);
                        }
                    },
                )
            });
            assert_eq!(calls.into_inner(), 4, "a, bad, b, worse once each");
            assert_eq!(pairs_done.into_inner(), 6);
            let mut seen = seen.into_inner().unwrap();
            seen.sort();
            assert_eq!(
                seen,
                vec![
                    None,
                    None,
                    Some("bad: broken".into()),
                    Some("worse: broken".into())
                ]
            );
            assert_eq!(
                out,
                vec![
                    Err("bad: broken".to_string()),
                    Err("bad: broken".to_string()),
                    Ok("B->A".to_string()),
                    Err("bad: broken".to_string()),
                    Err("bad: broken\nworse: broken".to_string()),
                    Err("bad: broken".to_string()),
                ]
            );
        }
    }
}
