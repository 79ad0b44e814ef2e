//! The Princeton segmentation benchmark run of the dissertation's Chapter 6
//! (SPEC §7): every BFG segmentation variant scored against the human
//! segmentations, the trivial baselines, and the curve-skeleton measures
//! (Tables 6.1–6.3, 4.1, loops vs genus), written as CSV, Markdown and SVG.
//!
//! [`run()`] does it all; the `bfg psb-bench` command is a thin wrapper.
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
//! | `skeleton.md`, `table6_1.csv`, `table6_2.csv`, `table6_3.csv`, `table4_1.csv`, `loops.csv` | skeleton measures beside the dissertation's |
#![deny(missing_docs)]

pub mod dataset;
pub mod gallery;
pub mod methods;
pub mod run;
pub mod skeleton_measures;
pub mod tables;

use std::fmt;
use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::aggregation::Aggregation;
use crate::metrics::Scores;
use bfg_mesh::MeshError;

use crate::charts::{bar_chart, Series};
use crate::psb::dataset::Dataset;
use crate::psb::methods::{topo_groups, variants};
use crate::psb::run::{run_meshes, MeshResult};
use crate::psb::skeleton_measures::{inside_table, loops_agreement, part_table};
use crate::psb::tables::{median, MethodRow};

/// An error of the benchmark run: a message naming the file or setting at
/// fault.
#[derive(Debug)]
pub struct BenchError {
    message: String,
    source: Option<MeshError>,
}

impl BenchError {
    /// An error with this message.
    pub fn new(message: String) -> BenchError {
        BenchError {
            message,
            source: None,
        }
    }
}

impl fmt::Display for BenchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for BenchError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.source
            .as_ref()
            .map(|e| e as &(dyn std::error::Error + 'static))
    }
}

impl From<MeshError> for BenchError {
    fn from(e: MeshError) -> BenchError {
        BenchError {
            message: e.to_string(),
            source: Some(e),
        }
    }
}

/// What [`run()`] reports while it works, through its callback.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Progress<'a> {
    /// The run starts on this many meshes.
    Started {
        /// Number of meshes.
        meshes: usize,
    },
    /// One mesh is done (from a worker thread), with its error if it failed.
    Finished {
        /// Mesh id.
        id: u32,
        /// The error message, if the mesh failed.
        error: Option<&'a str>,
    },
}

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
}

impl BenchOptions {
    /// The full benchmark on `data`, writing to `out`, all cores, 6 seeds.
    pub fn new(data: PathBuf, out: PathBuf) -> BenchOptions {
        BenchOptions {
            data,
            out,
            limit: None,
            classes: None,
            jobs: None,
            topo_seeds: 6,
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
    /// The best AutoBFG variant by `ALL` 1 − RI.
    pub best: String,
    /// Wall seconds of the whole run.
    pub wall_seconds: f64,
    /// The text printed at the end: `ALL` table, skeleton headline numbers
    /// and where the files are.
    pub text: String,
}

/// How the run aggregates per-mesh figures: the benchmark's rule (SPEC
/// §7.2), so that its `ALL` figures compare with the published ones.
const RULE: Aggregation = Aggregation::BENCHMARK;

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

/// One line of CPU seconds per phase, summed over meshes.
fn cpu_line(c: &run::PhaseTimes) -> String {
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

fn write_file(path: &Path, text: &str) -> Result<(), BenchError> {
    std::fs::write(path, text)
        .map_err(|e| BenchError::new(format!("{}: cannot write: {e}", path.display())))
}

fn create_dir(path: &Path) -> Result<(), BenchError> {
    std::fs::create_dir_all(path)
        .map_err(|e| BenchError::new(format!("{}: cannot create folder: {e}", path.display())))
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
    let (results, failed) = pool.install(|| run_meshes(&data, &variants, &opts.out, progress));
    if results.is_empty() {
        return Err(BenchError::new(format!(
            "every mesh failed; the first: {}",
            failed.first().map_or("?", |f| f.1.as_str())
        )));
    }

    // Segmentation tables.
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
            agg: RULE.aggregate(&per(&|r| Some(r.scores[k]))),
            segments: Some(RULE.aggregate(&segs).all),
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
            agg: RULE.aggregate(&per(&|r| Some(mean_of(r)))),
            segments: Some(RULE.aggregate(&segs).all),
            median_ms: Some(1000.0 * median(&times)),
        });
    }
    let faces: Vec<(&str, f64)> = results
        .iter()
        .map(|r| (r.class.as_str(), r.faces as f64))
        .collect();
    rows.push(MethodRow {
        method: "None".into(),
        agg: RULE.aggregate(&per(&|r| Some(r.none))),
        segments: Some(1.0),
        median_ms: None,
    });
    rows.push(MethodRow {
        method: "Every".into(),
        agg: RULE.aggregate(&per(&|r| Some(r.every))),
        segments: Some(RULE.aggregate(&faces).all),
        median_ms: None,
    });
    let human = per(&|r| r.human);
    if !human.is_empty() {
        rows.push(MethodRow {
            method: "Human".into(),
            agg: RULE.aggregate(&human),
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

    let out = &opts.out;
    write_file(
        &out.join("segmentation.csv"),
        &tables::segmentation_csv(&rows),
    )?;
    let cpu = run::PhaseTimes::sum(results.iter().map(|r| r.cpu));
    let mut md = tables::segmentation_md(&rows, &best, results.len(), failed.len());
    md.push_str(&format!("\n{}.\n", cpu_line(&cpu)));
    write_file(&out.join("segmentation.md"), &md)?;
    write_file(&out.join("topo_spread.csv"), &tables::spread_csv(&spread))?;
    let names: Vec<String> = variants.iter().map(|v| v.name.clone()).collect();
    write_file(
        &out.join("timing.csv"),
        &tables::timing_csv(&names, &results),
    )?;

    // The gallery, with the best AutoBFG variant.
    if let Some(v) = variants.iter().find(|v| v.name == best) {
        gallery::write_gallery(&data, &v.options, &best, 320, &out.join("gallery.png"))?;
    }

    // Charts.
    let mut chosen: Vec<&str> = vec![best.as_str()];
    for m in ["auto-fan", "topo-fan", "None", "Every", "Human"] {
        if !chosen.contains(&m) {
            chosen.push(m);
        }
    }
    let chart_rows: Vec<&MethodRow> = chosen
        .iter()
        .filter_map(|m| rows.iter().find(|r| r.method == *m))
        .collect();
    let mut categories: Vec<String> = data
        .classes()
        .into_iter()
        .filter(|c| results.iter().any(|r| &r.class == c))
        .collect();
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
            &out.join("charts").join(format!("{m}.svg")),
            &bar_chart(
                &format!("{title} per class (lower is better)"),
                y,
                &categories,
                &series,
            ),
        )?;
    }

    // Skeleton tables.
    let inside = inside_table(
        &results
            .iter()
            .map(|r| (r.class.as_str(), (r.skeleton.samples, r.skeleton.inside)))
            .collect::<Vec<_>>(),
    );
    let auto = part_table(
        &results
            .iter()
            .map(|r| (r.class.as_str(), r.skeleton.auto))
            .collect::<Vec<_>>(),
    );
    let topo_counts: Vec<(&str, skeleton_measures::BfgCounts)> = results
        .iter()
        .filter_map(|r| r.skeleton.topo.map(|t| (r.class.as_str(), t)))
        .collect();
    let topo = if topo_counts.is_empty() {
        Vec::new()
    } else {
        part_table(&topo_counts)
    };
    let (known, positive, agree_auto) = loops_agreement(
        &results
            .iter()
            .map(|r| (r.skeleton.genus, r.skeleton.auto.loops))
            .collect::<Vec<_>>(),
    );
    let (topo_n, _, agree_topo) = loops_agreement(
        &results
            .iter()
            .filter_map(|r| r.skeleton.topo.map(|t| (r.skeleton.genus, t.loops)))
            .collect::<Vec<_>>(),
    );
    let loops = (known, positive, agree_auto, agree_topo, topo_n);
    write_file(&out.join("table6_1.csv"), &tables::table6_1_csv(&inside))?;
    write_file(&out.join("table6_2.csv"), &tables::parts_csv(&auto, false))?;
    write_file(&out.join("table6_3.csv"), &tables::parts_csv(&topo, true))?;
    write_file(&out.join("table4_1.csv"), &tables::table4_1_csv(&auto))?;
    write_file(&out.join("loops.csv"), &tables::loops_csv(&results))?;
    write_file(
        &out.join("skeleton.md"),
        &tables::skeleton_md(&inside, &auto, &topo, loops),
    )?;

    let wall_seconds = start.elapsed().as_secs_f64();
    let inside_all = inside.last().expect("inside_table has an ALL row");
    let auto_all = auto.last().expect("part_table has an ALL row");
    let mut text = String::new();
    text.push_str(&format!(
        "Princeton benchmark: {} meshes ({} failed), {} methods; ALL, sorted by 1 − RI:\n\n",
        results.len(),
        failed.len(),
        rows.len()
    ));
    text.push_str(&tables::all_table(&rows));
    text.push_str(&format!(
        "\nbest AutoBFG variant: {best}\n\
         skeletons (AutoBFG, primal): {:.2}% of samples inside (dissertation {:.2}%), \
         {:.0} samples a mesh;\n  \
         J±1 {:.0}% (diss. {:.0}%), C±1 {:.0}% (diss. {:.0}%), distill rounds {:.2} (diss. {:.2});\n  \
         loops = genus on {agree_auto} of {known} meshes ({positive} of genus > 0)\n\
         wall time {:.1} s; outputs in {}: segmentation.{{csv,md}}, topo_spread.csv, timing.csv, \
         charts/*.svg, seg/<method>/<N>.seg, skeleton.md, table6_1..3.csv, table4_1.csv, loops.csv\n",
        inside_all.pct_inside,
        skeleton_measures::DISSERTATION.iter().map(|d| d.inside).sum::<f64>() / 19.0,
        inside_all.mean_samples,
        auto_all.j_pm1,
        skeleton_measures::DISSERTATION.iter().map(|d| d.auto_j).sum::<f64>() / 19.0,
        auto_all.c_pm1,
        skeleton_measures::DISSERTATION.iter().map(|d| d.auto_c).sum::<f64>() / 19.0,
        auto_all.rounds,
        skeleton_measures::DISSERTATION.iter().map(|d| d.rounds).sum::<f64>() / 19.0,
        wall_seconds,
        out.display()
    ));
    text.push_str(&cpu_line(&cpu));
    text.push('\n');
    Ok(Summary {
        out: out.clone(),
        meshes: results.len(),
        failed,
        rows,
        best,
        wall_seconds,
        text,
    })
}
