//! The alignment benchmark of the dissertation's Chapter 7
//! (docs/benchmark.md#alignment-benchmark): conditions (i) identical, (ii)
//! identical with noise and (iii) same class, on every class of the
//! Princeton benchmark that has landmarks, scored by the normalised
//! landmark error; BFG alignment (AutoBFG and TopoBFG, our defaults and the
//! dissertation's literal method, with and without surface refinement)
//! beside the landmark Kabsch oracle and two classical comparators.
//!
//! [`run()`] does it all; `bfg align-bench` is a thin wrapper. The files
//! import one another one way only; each uses only files before it in this
//! order: [`protocol`], [`dataset`], [`cases`]; [`results`]; [`reference`](mod@reference);
//! [`methods`]; [`run`](mod@run); [`peers`]; [`stats`]; [`tables`];
//! [`curves`]; this file (writes the files).
//!
//! Outputs under `OUT/`:
//!
//! | file | what |
//! |---|---|
//! | `errors.csv` | `condition,method,kind,group,n,mean,median,area,mean_cross,n_odd,mean_odd,failures`: per condition and method a row per class, `HEADLINE` (the nine headline classes pooled) and `ALL` |
//! | `errors.md` | per condition: the overall table, mean (and for (iii) area) per class, the area winners, the (i) target; the methods; the issue's reference figures |
//! | `cases.csv` | every case of every method: value, both directions' errors and paths, failures (the layout `benches/peers/open3d_align.py` writes too) |
//! | `timing.csv`, `timing.md` | CPU ms of the analysis per mesh instance and of the alignment per direction (Figure 7.10's split) |
//! | `curves/<condition>-<group>.svg` | performance curves: each method's sorted values (Figures 7.5–7.9) |
#![deny(missing_docs)]

pub mod cases;
pub mod curves;
pub mod dataset;
pub mod methods;
pub mod peers;
pub mod protocol;
pub mod reference;
pub mod results;
pub mod run;
pub mod stats;
pub mod tables;

pub use run::Progress;

use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::align_bench::dataset::AlignDataset;
use crate::align_bench::methods::Plan;
use crate::align_bench::results::Results;
use crate::align_bench::run::run_cases;
use crate::align_bench::stats::{stat_rows, StatRow};
use crate::psb::BenchError;

/// Options of [`run()`].
#[derive(Clone, Debug, PartialEq)]
pub struct AlignBenchOptions {
    /// The benchmark folder (see [`crate::data::locate_psb`]).
    pub data: PathBuf,
    /// The output folder (created if missing).
    pub out: PathBuf,
    /// Only these classes.
    pub classes: Option<Vec<String>>,
    /// Only the first `n` meshes (by id) of each class.
    pub limit: Option<usize>,
    /// Worker threads; `None` = all cores.
    pub jobs: Option<usize>,
    /// A peer's `cases.csv` (from `benches/peers/open3d_align.py`) whose
    /// methods join the tables and curves.
    pub peers: Option<PathBuf>,
}

impl AlignBenchOptions {
    /// The full benchmark on `data`, writing to `out`, all cores, no peers.
    ///
    /// ```
    /// use bfg_eval::align_bench::AlignBenchOptions;
    /// let o = AlignBenchOptions { limit: Some(3), ..AlignBenchOptions::new("psb".into(), "out".into()) };
    /// assert_eq!((o.limit, o.jobs, o.peers), (Some(3), None, None));
    /// ```
    pub fn new(data: PathBuf, out: PathBuf) -> AlignBenchOptions {
        AlignBenchOptions {
            data,
            out,
            classes: None,
            limit: None,
            jobs: None,
            peers: None,
        }
    }
}

/// What [`run()`] produced.
#[derive(Clone, Debug)]
pub struct AlignSummary {
    /// The output folder.
    pub out: PathBuf,
    /// Everything measured.
    pub results: Results,
    /// The rows of `errors.csv`.
    pub rows: Vec<StatRow>,
    /// Wall seconds of the whole run.
    pub wall_seconds: f64,
    /// The text printed at the end.
    pub text: String,
}

fn write_file(path: &Path, text: &str) -> Result<(), BenchError> {
    std::fs::write(path, text)
        .map_err(|e| BenchError::new(format!("{}: cannot write: {e}", path.display())))
}

fn create_dir(path: &Path) -> Result<(), BenchError> {
    std::fs::create_dir_all(path)
        .map_err(|e| BenchError::new(format!("{}: cannot create folder: {e}", path.display())))
}

/// Runs the benchmark and writes every output (see the module docs).
///
/// `progress` gets [`Progress::Started`] once, then [`Progress::Advanced`]
/// from worker threads as instances are prepared and directions aligned, and
/// [`Progress::MeshFailed`] for a mesh that cannot be read or prepared (the
/// others go on). Cost: on the 360 meshes with landmarks, about 4,300
/// analyses and 87,000 alignments; minutes on two cores.
///
/// # Errors
/// A data folder without a readable `classes.csv`, an unknown class or one
/// without landmarks, no mesh left to run, an unreadable peers file, or an
/// output that cannot be written.
///
/// ```no_run
/// let opts = bfg_eval::align_bench::AlignBenchOptions::new("/data/psb".into(), "/tmp/align-out".into());
/// let summary = bfg_eval::align_bench::run(&opts, &|_| {}).unwrap();
/// println!("{}", summary.text);
/// ```
pub fn run(
    opts: &AlignBenchOptions,
    progress: &(dyn Fn(Progress<'_>) + Sync),
) -> Result<AlignSummary, BenchError> {
    let start = Instant::now();
    let data = AlignDataset::open(&opts.data, opts.classes.as_deref(), opts.limit)?;
    if data.meshes.is_empty() {
        return Err(BenchError::new(format!(
            "no mesh with landmarks to run in {}",
            opts.data.display()
        )));
    }
    let peers_text = match &opts.peers {
        Some(p) => Some(
            std::fs::read_to_string(p)
                .map_err(|e| BenchError::new(format!("{}: cannot read: {e}", p.display())))?,
        ),
        None => None,
    };
    let out = &opts.out;
    create_dir(out)?;
    create_dir(&out.join("curves"))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.jobs.unwrap_or(0))
        .build()
        .map_err(|e| BenchError::new(format!("cannot start the worker threads: {e}")))?;
    let plan = Plan::benchmark();
    let mut results = pool.install(|| run_cases(&data, &plan, progress));
    let mut peer_note = String::new();
    if let (Some(early), Some(path)) = (&peers_text, &opts.peers) {
        // Read again now: a peers run still writing its outputs (the Open3D
        // script rewrites them after every chunk) has added to them since.
        // Should the new text not parse, the one read at the start is used.
        let skipped = match std::fs::read_to_string(path) {
            Ok(late) => {
                let mut trial = results.clone();
                match peers::add_peer_cases(&mut trial, &late, path) {
                    Ok(k) => {
                        results = trial;
                        Ok(k)
                    }
                    Err(_) => peers::add_peer_cases(&mut results, early, path),
                }
            }
            Err(_) => peers::add_peer_cases(&mut results, early, path),
        }?;
        peer_note = format!(
            "peers from {} ({skipped} rows skipped: cases not in this run, or our own methods)\n",
            path.display()
        );
    }
    let rows = stat_rows(&results);
    write_file(&out.join("cases.csv"), &tables::cases_csv(&results))?;
    write_file(
        &out.join("errors.csv"),
        &tables::errors_csv(&results, &rows),
    )?;
    write_file(&out.join("errors.md"), &tables::errors_md(&results, &rows))?;
    write_file(&out.join("timing.csv"), &tables::timing_csv(&results))?;
    write_file(&out.join("timing.md"), &tables::timing_md(&results))?;
    for c in curves::curves(&results) {
        write_file(&out.join("curves").join(&c.file), &c.svg)?;
    }
    let wall_seconds = start.elapsed().as_secs_f64();
    let mut text = tables::summary_text(&results, &rows, wall_seconds, &out.display().to_string());
    if !data.without_landmarks.is_empty() {
        text.push_str(&format!(
            "classes without landmarks, not run: {}\n",
            data.without_landmarks.join(", ")
        ));
    }
    text.push_str(&peer_note);
    Ok(AlignSummary {
        out: out.clone(),
        results,
        rows,
        wall_seconds,
        text,
    })
}
