//! Where benchmark data is found: the one locator every program, test and
//! example uses.
//!
//! The Princeton segmentation benchmark is looked for, in this order, in
//! an explicit folder (a `--data` flag), `$BFG_PSB`, `../shared/data/psb`
//! and `target/psb`. The two relative paths are tried against the working
//! directory first and then against the workspace root this crate was built
//! in, so tests and examples find the data whatever directory cargo runs
//! them from. A folder counts only if it holds `classes.csv`.

use std::path::{Path, PathBuf};

/// The environment variable naming the benchmark folder.
pub const PSB_ENV: &str = "BFG_PSB";

/// The default places, relative to the working directory or the workspace.
pub const PSB_DEFAULTS: [&str; 2] = ["../shared/data/psb", "target/psb"];

/// Finds the Princeton benchmark folder (see the [module docs](self)).
///
/// An explicit folder or `$BFG_PSB` that is not a benchmark folder is an
/// error naming it, never a silent fall-back to another place. Cost: a few
/// `stat` calls.
///
/// # Errors
/// A message saying which candidate was rejected, or where to put the data.
///
/// ```
/// let err = bfg_eval::data::locate_psb(Some(std::path::Path::new("/no/such/psb"))).unwrap_err();
/// assert!(err.contains("/no/such/psb"));
/// ```
pub fn locate_psb(explicit: Option<&Path>) -> Result<PathBuf, String> {
    let check = |p: PathBuf, why: &str| {
        if is_psb(&p) {
            Ok(p)
        } else {
            Err(format!(
                "{} ({why}) is not a benchmark folder: no classes.csv in it",
                p.display()
            ))
        }
    };
    if let Some(p) = explicit {
        return check(p.to_path_buf(), "--data");
    }
    if let Some(p) = std::env::var_os(PSB_ENV).filter(|p| !p.is_empty()) {
        return check(PathBuf::from(p), "$BFG_PSB");
    }
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    PSB_DEFAULTS
        .iter()
        .flat_map(|d| [PathBuf::from(d), workspace.join(d)])
        .find(|p| is_psb(p))
        .ok_or_else(|| {
            "no benchmark data: pass --data DIR, set BFG_PSB, or unpack it to \
             ../shared/data/psb or target/psb (a folder with classes.csv, off/, seg/; \
             ../shared/data/unpack-psb does it)"
                .to_string()
        })
}

/// The benchmark folder for data-gated tests and examples: `Some` when
/// [`locate_psb`]`(None)` finds one; otherwise prints `skipped (<who>): <why>`
/// to stderr and returns `None`, so the caller returns early and says so.
///
/// ```
/// // Without data this prints why and gives None; with data, the folder.
/// if let Some(dir) = bfg_eval::data::psb_or_skip("doctest") {
///     assert!(dir.join("classes.csv").is_file());
/// }
/// ```
pub fn psb_or_skip(who: &str) -> Option<PathBuf> {
    match locate_psb(None) {
        Ok(p) => Some(p),
        Err(why) => {
            eprintln!("skipped ({who}): {why}");
            None
        }
    }
}

fn is_psb(p: &Path) -> bool {
    p.join("classes.csv").is_file()
}
