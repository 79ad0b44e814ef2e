//! The Princeton segmentation benchmark run of the dissertation's Chapter 6
//! (docs/benchmark.md): every BFG segmentation variant scored against the human
//! segmentations, the trivial baselines, and the curve-skeleton measures
//! (Tables 6.1–6.3, 4.1, loops vs genus), written as CSV, Markdown and SVG.
//!
//! [`run()`] does it all; the `bfg psb-bench` command is a thin wrapper. It
//! reads the benchmark's files through [`dataset`], runs the [`methods`] on
//! every mesh in parallel ([`run`](mod@run), timing each phase with
//! [`clock`] and taking the per-mesh [`skeleton_measures`]), aggregates the
//! segmentation scores into one row per method by the benchmark's rule and
//! charts them ([`segmentation`]), forms the skeleton tables per class
//! ([`skeleton_tables`]), writes everything as text beside the
//! [`dissertation`]'s figures ([`tables`]) and renders the [`gallery`].
//!
//! The files import one another one way only; each uses only files before
//! it in this order: `error`; [`dataset`], [`methods`], [`clock`];
//! [`each_mesh`] (the examples' loading loop over the dataset);
//! [`skeleton_measures`]; [`run`](mod@run) (per mesh); [`skeleton_tables`]
//! (per class), [`dissertation`]; [`tables`] (formatting); [`segmentation`]
//! (per class, and the charts), [`gallery`]; this file (writes the files).
//!
//! Outputs under `OUT/`:
//!
//! | file | what |
//! |---|---|
//! | `segmentation.csv` | `method,class,CD,HD,Rm,Rf,RI,GCE,LCE`, a row per method and class plus `ALL` (RI = 1 − RI, CD empty when undefined) |
//! | `gallery.png` | the first mesh of every class segmented by the best AutoBFG variant, with its skeleton |
//! | `segmentation.md` | the `ALL` table sorted by 1 − RI, peers, per-class table of the best AutoBFG variant |
//! | `topo_spread.csv` | std over TopoBFG seeds of each `ALL` figure |
//! | `timing.csv` | per mesh: faces, analysis seconds per variant |
//! | `seg/<method>/<N>.seg` | the face labels of every variant on every mesh |
//! | `charts/<metric>.svg` | bars per class + ALL for a few methods (Figures 6.4–6.7) |
//! | `resolution.{csv,md}` | with `--resolution`: every variant also on a 4× subdivided and a ¼-faces simplified copy ([`resolution`]) |
//! | `skeleton.md`, `table6_1.csv`, `table6_2.csv`, `table6_3.csv`, `table4_1.csv`, `loops.csv` | skeleton measures beside the dissertation's |
#![deny(missing_docs)]

pub mod clock;
pub mod dataset;
pub mod dissertation;
pub mod each_mesh;
mod error;
pub mod gallery;
pub mod methods;
pub mod resolution;
pub mod run;
pub mod segmentation;
pub mod skeleton_measures;
pub mod skeleton_tables;
pub mod tables;

pub use error::BenchError;
pub use run::Progress;

use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::aggregation::Aggregation;
use crate::psb::clock::PhaseTimes;
use crate::psb::dataset::Dataset;
use crate::psb::dissertation::dissertation_mean;
use crate::psb::error::{create_dir, write_file};
use crate::psb::methods::variants;
use crate::psb::run::run_meshes;
use crate::psb::segmentation::{method_table, write_charts};
use crate::psb::skeleton_tables::SkeletonTables;
use crate::psb::tables::MethodRow;
use bfg_mesh::resample::Simplifier;

/// Options of [`run()`].
#[derive(Clone, Debug, PartialEq)]
pub struct BenchOptions {
    /// The benchmark folder (see [`dataset::find_data`]).
    pub data: PathBuf,
    /// The output folder (created if missing).
    pub out: PathBuf,
    /// Only the first `n` meshes (by id) of each class.
    pub limit: Option<usize>,
    /// Only these classes.
    pub classes: Option<Vec<String>>,
    /// Worker threads; `None` = all cores.
    pub jobs: Option<usize>,
    /// TopoBFG seeds `0..topo_seeds` (6 in the benchmark).
    pub topo_seeds: u64,
    /// Also run every variant on a 4× subdivided and a ¼-faces simplified
    /// copy of each mesh ([`resolution`]; `resolution.{csv,md}`).
    pub resolution: bool,
    /// The simplifier of the ¼-faces copy (default
    /// [`Simplifier::Uniform`]; `--coarse`).
    pub coarse: Simplifier,
}

impl BenchOptions {
    /// The full benchmark on `data`, writing to `out`, all cores, 6 seeds;
    /// change fields for a partial run.
    ///
    /// ```
    /// use bfg_eval::psb::BenchOptions;
    /// let quick = BenchOptions { limit: Some(2), ..BenchOptions::new("psb".into(), "out".into()) };
    /// assert_eq!((quick.limit, quick.topo_seeds, quick.jobs), (Some(2), 6, None));
    /// ```
    pub fn new(data: PathBuf, out: PathBuf) -> BenchOptions {
        BenchOptions {
            data,
            out,
            limit: None,
            classes: None,
            jobs: None,
            topo_seeds: 6,
            resolution: false,
            coarse: Simplifier::Uniform,
        }
    }
}

/// What [`run()`] produced.
#[derive(Clone, Debug)]
pub struct Summary {
    /// The output folder.
    pub out: PathBuf,
    /// Meshes scored.
    pub meshes: usize,
    /// `(id, message)` of the meshes that failed.
    pub failed: Vec<(u32, String)>,
    /// Every method's aggregated scores, in table order.
    pub rows: Vec<MethodRow>,
    /// The best AutoBFG variant by `ALL` 1 − RI (empty if none ran).
    pub best: String,
    /// Wall seconds of the whole run.
    pub wall_seconds: f64,
    /// The text printed at the end: `ALL` table, skeleton headline numbers
    /// and where the files are.
    pub text: String,
}

/// How the run aggregates per-mesh figures: the benchmark's rule
/// (docs/benchmark.md#aggregation), so that its `ALL` figures compare with the published ones.
const RULE: Aggregation = Aggregation::BENCHMARK;

/// One line of CPU seconds per phase, summed over meshes.
fn cpu_line(c: &PhaseTimes) -> String {
    format!(
        "CPU seconds summed over meshes: {:.1} total = read {:.1}, evaluator + None/Every/Human {:.1}, \
         analyses {:.1}, scoring {:.1}, writing .seg {:.1}, skeleton inside test + genus {:.1}",
        c.total(),
        c.read,
        c.prepare,
        c.analyse,
        c.score,
        c.write,
        c.skeleton
    )
}

/// Runs the benchmark and writes every output (see the crate docs).
///
/// `progress` gets [`Progress::Started`] once, then [`Progress::Finished`]
/// per mesh from worker threads (a mesh that fails is reported there and
/// left out of the tables; the others go on). Cost: about 36 BFG analyses
/// and 40 scorings per mesh plus the skeleton inside test; on the 380
/// meshes, minutes on two cores.
///
/// # Errors
/// A data folder without a readable `classes.csv`, an unknown class, no
/// mesh left to run, every mesh failing, or an output that cannot be
/// written.
///
/// ```no_run
/// let opts = bfg_eval::psb::BenchOptions::new("/data/psb".into(), "/tmp/psb-out".into());
/// let summary = bfg_eval::psb::run(&opts, &|_| {}).unwrap();
/// println!("{}", summary.text);
/// ```
pub fn run(
    opts: &BenchOptions,
    progress: &(dyn Fn(Progress<'_>) + Sync),
) -> Result<Summary, BenchError> {
    let start = Instant::now();
    let mut data = Dataset::open(&opts.data)?;
    if let Some(c) = &opts.classes {
        data.retain_classes(c)?;
    }
    if let Some(n) = opts.limit {
        data.limit_per_class(n);
    }
    if data.meshes.is_empty() {
        return Err(BenchError::new(format!(
            "no mesh to run in {}",
            opts.data.display()
        )));
    }
    let variants = variants(opts.topo_seeds);
    create_dir(&opts.out)?;
    create_dir(&opts.out.join("charts"))?;
    for v in &variants {
        create_dir(&opts.out.join("seg").join(&v.name))?;
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.jobs.unwrap_or(0))
        .build()
        .map_err(|e| BenchError::new(format!("cannot start the worker threads: {e}")))?;
    progress(Progress::Started {
        meshes: data.meshes.len(),
    });
    let (results, failed) = pool.install(|| {
        run_meshes(
            &data,
            &variants,
            &opts.out,
            opts.resolution.then_some(opts.coarse),
            progress,
        )
    });
    if results.is_empty() {
        return Err(BenchError::new(format!(
            "every mesh failed; the first: {}",
            failed.first().map_or("?", |f| f.1.as_str())
        )));
    }

    let table = method_table(&results, &variants, RULE);
    let out = &opts.out;

    // Segmentation tables and charts.
    write_file(
        &out.join("segmentation.csv"),
        &tables::segmentation_csv(&table.rows),
    )?;
    let cpu = PhaseTimes::sum(results.iter().map(|r| r.cpu));
    let mut md = tables::segmentation_md(&table.rows, &table.best, results.len(), failed.len());
    md.push_str(&format!("\n{}.\n", cpu_line(&cpu)));
    write_file(&out.join("segmentation.md"), &md)?;
    write_file(
        &out.join("topo_spread.csv"),
        &tables::spread_csv(&table.spread),
    )?;
    let names: Vec<String> = variants.iter().map(|v| v.name.clone()).collect();
    write_file(
        &out.join("timing.csv"),
        &tables::timing_csv(&names, &results),
    )?;
    let classes: Vec<String> = data
        .classes()
        .into_iter()
        .filter(|c| results.iter().any(|r| &r.class == c))
        .collect();
    write_charts(&out.join("charts"), &table, &classes)?;

    // The gallery shows what users get: the variant with the library's
    // default options (when it was run), else the best AutoBFG variant.
    let shown = variants
        .iter()
        .find(|v| v.options == bfg_mesh::analyse::AnalyseOptions::default())
        .or_else(|| variants.iter().find(|v| v.name == table.best));
    if let Some(v) = shown {
        let path = out.join("gallery.png");
        gallery::write_gallery(&data, &v.options, &v.name, 320, &path)?;
    }

    // Skeleton tables.
    let sk = SkeletonTables::of(&results);
    write_file(&out.join("table6_1.csv"), &tables::table6_1_csv(&sk.inside))?;
    write_file(
        &out.join("table6_2.csv"),
        &tables::parts_csv(&sk.auto, false),
    )?;
    write_file(
        &out.join("table6_3.csv"),
        &tables::parts_csv(&sk.topo, true),
    )?;
    write_file(&out.join("table4_1.csv"), &tables::table4_1_csv(&sk.auto))?;
    write_file(&out.join("loops.csv"), &tables::loops_csv(&results))?;
    write_file(
        &out.join("skeleton.md"),
        &tables::skeleton_md(&sk.inside, &sk.auto, &sk.topo, sk.loops),
    )?;

    let resolution_text = if opts.resolution {
        let rows = resolution::resolution_rows(&results, &variants, RULE);
        write_file(
            &out.join("resolution.csv"),
            &resolution::resolution_csv(&rows),
        )?;
        let md = resolution::resolution_md(&rows, results.len(), opts.coarse);
        write_file(&out.join("resolution.md"), &md)?;
        md
    } else {
        String::new()
    };

    let wall_seconds = start.elapsed().as_secs_f64();
    let mut text = String::new();
    text.push_str(&format!(
        "Princeton benchmark: {} meshes ({} failed), {} methods; ALL, sorted by 1 − RI:\n\n",
        results.len(),
        failed.len(),
        table.rows.len()
    ));
    text.push_str(&tables::all_table(&table.rows));
    text.push_str(&headline(&table.best, &sk, wall_seconds, out));
    text.push_str(&cpu_line(&cpu));
    text.push('\n');
    if !resolution_text.is_empty() {
        text.push('\n');
        text.push_str(&resolution_text);
    }
    Ok(Summary {
        out: out.clone(),
        meshes: results.len(),
        failed,
        rows: table.rows,
        best: table.best,
        wall_seconds,
        text,
    })
}

/// The end of the printed summary: the best variant, the skeleton figures
/// beside the dissertation's, the wall time and where the outputs are.
fn headline(best: &str, sk: &SkeletonTables, wall_seconds: f64, out: &Path) -> String {
    let inside_all = sk.inside.last().expect("inside_table has an ALL row");
    let auto_all = sk.auto.last().expect("part_table has an ALL row");
    let l = sk.loops;
    format!(
        "\nbest AutoBFG variant: {best}\n\
         skeletons (AutoBFG, primal): {:.2}% of samples inside (dissertation {:.2}%), \
         {:.0} samples a mesh;\n  \
         J±1 {:.0}% (diss. {:.0}%), C±1 {:.0}% (diss. {:.0}%), junction regions R±1 {:.0}%, \
         distill rounds {:.2} (diss. {:.2});\n  \
         loops = genus on {} of {} meshes ({} of genus > 0; the BFG without loop bridges {})\n\
         wall time {:.1} s; outputs in {}: segmentation.{{csv,md}}, topo_spread.csv, timing.csv, \
         charts/*.svg, seg/<method>/<N>.seg, skeleton.md, table6_1..3.csv, table4_1.csv, loops.csv\n",
        inside_all.pct_inside,
        dissertation_mean(|d| d.inside),
        inside_all.mean_samples,
        auto_all.j_pm1,
        dissertation_mean(|d| d.auto_j),
        auto_all.c_pm1,
        dissertation_mean(|d| d.auto_c),
        auto_all.r_pm1,
        auto_all.rounds,
        dissertation_mean(|d| d.rounds),
        l.agree_auto,
        l.known,
        l.positive,
        l.agree_bfg,
        wall_seconds,
        out.display()
    )
}
