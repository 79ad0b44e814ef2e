//! `bfg align-bench`: the alignment benchmark of the dissertation's Chapter
//! 7 (`bfg_eval::align_bench`), with a progress bar. Only parses flags,
//! calls the library and prints.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};

#[derive(Args)]
pub struct AlignBenchArgs {
    /// Benchmark folder (classes.csv, off/, landmarks/). Default: $BFG_PSB,
    /// else ../shared/data/psb, else target/psb.
    #[arg(long)]
    data: Option<PathBuf>,
    /// Output folder (created if missing).
    #[arg(short, long)]
    output: PathBuf,
    /// Only these classes (comma-separated, e.g. Ant,Human); default every
    /// class with landmarks.
    #[arg(long, value_delimiter = ',')]
    classes: Option<Vec<String>>,
    /// Only the first N meshes of each class (quick runs).
    #[arg(long)]
    limit: Option<usize>,
    /// Worker threads (default: all cores).
    #[arg(short, long)]
    jobs: Option<usize>,
    /// A peer's cases.csv (benches/peers/open3d_align.py) to put beside ours.
    #[arg(long)]
    peers: Option<PathBuf>,
}

pub fn align_bench(a: AlignBenchArgs) -> Result<ExitCode> {
    let data = bfg_eval::data::locate_psb(a.data.as_deref()).map_err(anyhow::Error::msg)?;
    let opts = bfg_eval::align_bench::AlignBenchOptions {
        classes: a.classes,
        limit: a.limit,
        jobs: a.jobs,
        peers: a.peers,
        ..bfg_eval::align_bench::AlignBenchOptions::new(data, a.output)
    };
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {percent}%, {elapsed} elapsed, ETA {eta} {msg}")
            .expect("valid template"),
    );
    use bfg_eval::align_bench::Progress;
    let summary = bfg_eval::align_bench::run(&opts, &|p| match p {
        Progress::Started { units } => bar.set_length(units as u64),
        Progress::Advanced { units } => bar.inc(units as u64),
        Progress::MeshFailed { id, error } => {
            bar.suspend(|| eprintln!("error: mesh {id}: {error}"))
        }
    });
    bar.finish_and_clear();
    let summary = summary?;
    print!("{}", summary.text);
    let failed = summary.results.failed_meshes.len();
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
