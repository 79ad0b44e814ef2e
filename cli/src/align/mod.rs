//! `bfg align` and `bfg align-batch`: rigid alignment of meshes from their
//! BFG skeletons (`bfg_mesh::align`), one pair or a whole list of pairs.
//!
//! `pairs` parses the PAIRS file, `batch` runs the prepare-once,
//! align-in-parallel engine (generic, so it is tested without meshes),
//! `report` turns an alignment into text and JSON; this file holds the
//! flags, the reading, and the writing of meshes and pictures.

mod batch;
mod pairs;
mod report;

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::write;
use bfg_mesh::TriMesh;
use bfg_render::{render_overlay, Image, Up, View};
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::{json, Value};

use bfg_mesh::align::{
    align, try_transform_mesh, AlignOptions, Alignment, Method, Prepared, Refinement,
};
use report::{alignment_json, alignment_text, options_json, sorted, MeshFacts, Timings};

/// The colour of the target in `--png`.
const TARGET_COLOR: [u8; 3] = [60, 120, 215];
/// The colour of the aligned source in `--png`.
const SOURCE_COLOR: [u8; 3] = [235, 125, 30];

#[derive(Clone, Copy, ValueEnum)]
enum RefineArg {
    /// No surface refinement: the feature alignment as it is.
    None,
    /// Point-to-point ICP on surface samples.
    Point,
    /// Point-to-plane ICP on surface samples.
    Plane,
}

#[derive(Clone, Copy, ValueEnum)]
enum MethodArg {
    /// AutoBFG: primer seed nearest the centroid (rigid-invariant).
    Auto,
    /// TopoBFG: random primer seed from --seed (no geometry).
    Topo,
}

#[derive(Clone, Copy, ValueEnum)]
enum UpArg {
    X,
    Y,
    Z,
}

/// The options shared by `align` and `align-batch`.
#[derive(Args, Clone)]
pub struct AlignOptionArgs {
    /// Surface refinement after the feature alignment [default: the one that
    /// measured best, see below].
    #[arg(long, value_enum)]
    refine: Option<RefineArg>,
    /// Also fit a uniform scale (Umeyama), for shapes of different sizes.
    #[arg(long)]
    scale: bool,
    /// Primer seeding of the BFG analysis of both meshes [default: see below].
    #[arg(long, value_enum)]
    method: Option<MethodArg>,
    /// Random seed of --method topo.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The dissertation's pipeline, literally: one correspondence hypothesis,
    /// feature ICP only, no surface refinement (unless --refine asks for it).
    #[arg(long)]
    literal: bool,
    /// Correspondence hypotheses kept from Algorithm 5 and compared after
    /// refinement (1 = the dissertation's) [default: see below].
    #[arg(long)]
    hypotheses: Option<usize>,
    /// Surface samples per mesh for refinement and scoring [default: see
    /// below].
    #[arg(long)]
    samples: Option<usize>,
    /// Merge vertices with identical positions after reading (STL always is).
    #[arg(long)]
    weld: bool,
}

impl AlignOptionArgs {
    /// The library's options: its defaults (what measured best), or the
    /// dissertation's with --literal, then every flag given.
    fn options(&self) -> Result<AlignOptions> {
        let mut o = if self.literal {
            AlignOptions::literal()
        } else {
            AlignOptions::default()
        };
        if let Some(m) = self.method {
            o.method = match m {
                MethodArg::Auto => Method::Auto,
                MethodArg::Topo => Method::Topo(self.seed),
            };
        }
        if let Some(r) = self.refine {
            o.refine = match r {
                RefineArg::None => Refinement::None,
                RefineArg::Point => Refinement::PointToPoint,
                RefineArg::Plane => Refinement::PointToPlane,
            };
        }
        o.scale |= self.scale;
        if let Some(h) = self.hypotheses {
            o.hypotheses = h;
        }
        if let Some(s) = self.samples {
            o.samples = s;
        }
        o.validate()?;
        Ok(o)
    }
}

/// The defaults, as `--help` prints them under the options: the library's
/// `AlignOptions::default()`, read when the help is shown.
pub fn defaults_help() -> String {
    let o = AlignOptions::default();
    format!(
        "Defaults (bfg_mesh::align::AlignOptions::default(), the settings that measured best \
         on the Chapter 7 benchmark): --refine {}, --method {}, --hypotheses {}, --samples {}{}.",
        report::refine_name(o.refine),
        o.method.name(),
        o.hypotheses,
        o.samples,
        if o.scale { ", --scale" } else { "" }
    )
}

/// `bfg align`.
#[derive(Args)]
pub struct AlignArgs {
    /// The mesh to move (OFF, OBJ, PLY or STL).
    source: PathBuf,
    /// The mesh to move it onto.
    target: PathBuf,
    #[command(flatten)]
    options: AlignOptionArgs,
    /// Write the source moved onto the target: .ply (binary; --ascii for
    /// text) or .obj, by extension. Open it next to the target, e.g. in
    /// MeshLab.
    #[arg(short, long, value_name = "ALIGNED")]
    output: Option<PathBuf>,
    /// Write ASCII PLY instead of binary.
    #[arg(long)]
    ascii: bool,
    /// Write the transform and the diagnostics as JSON (sorted keys).
    #[arg(long, value_name = "OUT.json")]
    json: Option<PathBuf>,
    /// Render the target (blue) and the aligned source (orange) overlaid,
    /// from two sides, as PNG: where they agree the surface is hatched in
    /// both colours.
    #[arg(long, value_name = "OVERLAY.png")]
    png: Option<PathBuf>,
    /// The axis drawn upwards in --png.
    #[arg(long, value_enum, default_value = "z")]
    up: UpArg,
    /// Print and write the timings as 0, so outputs are byte-identical
    /// across runs.
    #[arg(long)]
    no_timing: bool,
}

/// `bfg align-batch`.
#[derive(Args)]
pub struct AlignBatchArgs {
    /// The pairs: one `SOURCE_PATH TARGET_PATH` a line, whitespace-separated
    /// (paths relative to the current folder; no spaces in paths); blank
    /// lines and `#` comments are skipped.
    #[arg(long, value_name = "PAIRS")]
    pairs: PathBuf,
    /// Output: one JSON object a line, in the order of PAIRS.
    #[arg(short, long, value_name = "TRANSFORMS.jsonl")]
    out: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(short, long)]
    jobs: Option<usize>,
    #[command(flatten)]
    options: AlignOptionArgs,
    /// Write the timings as 0, so the output is byte-identical across runs
    /// and thread counts.
    #[arg(long)]
    no_timing: bool,
}

/// One mesh read and prepared, with what it cost.
struct Loaded {
    prepared: Prepared,
    facts: MeshFacts,
    read: f64,
    prepare: f64,
}

/// Reads and prepares the mesh at `path`; returns the mesh too. Errors name
/// the file (and, for a read error, the line or byte).
fn load(
    path: &Path,
    args: &AlignOptionArgs,
    opts: &AlignOptions,
) -> Result<(TriMesh, Loaded), String> {
    let start = Instant::now();
    let mesh = read_mesh(path, &ReadOptions { weld: args.weld }).map_err(|e| e.to_string())?;
    let read = start.elapsed().as_secs_f64();
    let start = Instant::now();
    let prepared = catch(|| Prepared::new(&mesh, opts))
        .and_then(|r| r.map_err(|e| e.to_string()))
        .map_err(|e| {
            format!(
                "{}: cannot prepare the mesh for alignment: {e}",
                path.display()
            )
        })?;
    let prepare = start.elapsed().as_secs_f64();
    let facts = MeshFacts {
        features: prepared.features().len(),
        diagonal: prepared.diagonal(),
        skeleton: prepared.skeleton_shape().name(),
    };
    Ok((
        mesh,
        Loaded {
            prepared,
            facts,
            read,
            prepare,
        },
    ))
}

/// Runs `f`, turning a panic into an error message, so that one bad mesh
/// or pair cannot end a batch.
fn catch<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).map_err(|p| {
        let msg = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".into());
        format!("internal error: {msg}")
    })
}

/// Aligns two loaded meshes; the error is the library's (or a panic's)
/// message.
fn align_pair(s: &Loaded, t: &Loaded, opts: &AlignOptions) -> Result<(Alignment, f64), String> {
    let start = Instant::now();
    let a = catch(|| align(&s.prepared, &t.prepared, opts))
        .and_then(|r| r.map_err(|e| e.to_string()))?;
    Ok((a, start.elapsed().as_secs_f64()))
}

fn timings(s: &Loaded, t: &Loaded, align: f64, no_timing: bool) -> Timings {
    if no_timing {
        return Timings::default();
    }
    Timings {
        read: [s.read, t.read],
        prepare: [s.prepare, t.prepare],
        align,
    }
}

/// The mesh formats `-o` writes.
#[derive(Clone, Copy)]
enum MeshFormat {
    Ply,
    Obj,
}

fn mesh_format(path: &Path) -> Result<MeshFormat> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "ply" => Ok(MeshFormat::Ply),
        "obj" => Ok(MeshFormat::Obj),
        _ => bail!(
            "{}: unknown mesh format {ext:?} for the aligned mesh (expected .ply or .obj)",
            path.display()
        ),
    }
}

/// `bfg align SOURCE TARGET`: exit 0, 1 when a mesh cannot be read or
/// aligned or an output cannot be written; bad flags are errors (exit 2).
pub fn align_one(a: AlignArgs) -> Result<ExitCode> {
    let format = a.output.as_deref().map(mesh_format).transpose()?;
    let opts = a.options.options()?;
    let (s, t) = rayon::join(
        || load(&a.source, &a.options, &opts),
        || load(&a.target, &a.options, &opts),
    );
    let ((source_mesh, s), (target_mesh, t)) = match (s, t) {
        (Ok(s), Ok(t)) => (s, t),
        (s, t) => {
            for e in [s.err(), t.err()].into_iter().flatten() {
                eprintln!("error: {e}");
            }
            return Ok(ExitCode::from(1));
        }
    };
    let names = [
        a.source.display().to_string(),
        a.target.display().to_string(),
    ];
    let (alignment, seconds) = match align_pair(&s, &t, &opts) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: cannot align {} onto {}: {e}", names[0], names[1]);
            return Ok(ExitCode::from(1));
        }
    };
    let times = timings(&s, &t, seconds, a.no_timing);
    let facts = [s.facts, t.facts];
    {
        let stdout = std::io::stdout();
        let mut out = stdout.lock();
        writeln!(out, "{} -> {}", names[0], names[1])?;
        write!(out, "{}", alignment_text(&alignment, facts, &times))?;
        out.flush()?;
    }
    let mut failed = 0;
    let report = |failed: &mut usize, what: &str, path: &Path, r: Result<()>| match r {
        Ok(()) => eprintln!("wrote {what} {}", path.display()),
        Err(e) => {
            *failed += 1;
            eprintln!("error: {e:#}");
        }
    };
    let aligned = if a.output.is_some() || a.png.is_some() {
        match try_transform_mesh(&source_mesh, &alignment.transform) {
            Ok(m) => Some(m),
            Err(e) => {
                eprintln!("error: cannot move {} by the transform: {e}", names[0]);
                failed += 1;
                None
            }
        }
    } else {
        None
    };
    if let (Some(path), Some(format), Some(m)) = (&a.output, format, &aligned) {
        report(
            &mut failed,
            "the aligned source",
            path,
            write_mesh(path, m, format, a.ascii),
        );
    }
    if let Some(path) = &a.json {
        let mut v = alignment_json(&alignment, facts, &times);
        v.insert("source".into(), json!(names[0]));
        v.insert("target".into(), json!(names[1]));
        v.insert("options".into(), options_json(&opts));
        report(
            &mut failed,
            "the diagnostics",
            path,
            write_json(path, &Value::Object(v)),
        );
    }
    if let (Some(path), Some(m)) = (&a.png, &aligned) {
        let up = match a.up {
            UpArg::X => Up::X,
            UpArg::Y => Up::Y,
            UpArg::Z => Up::Z,
        };
        report(
            &mut failed,
            "the overlay",
            path,
            write_overlay(path, &target_mesh, m, up),
        );
    }
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn write_mesh(path: &Path, mesh: &TriMesh, format: MeshFormat, ascii: bool) -> Result<()> {
    let mut w = write::create(path)?;
    match format {
        MeshFormat::Ply => write::write_ply_with(
            &mut w,
            mesh,
            write::Labels::None,
            write::PlyOptions { ascii },
        ),
        MeshFormat::Obj => write::write_obj(&mut w, mesh),
    }
    .and_then(|()| w.flush())
    .with_context(|| format!("{}: cannot write", path.display()))
}

fn write_json(path: &Path, v: &Value) -> Result<()> {
    let mut w = write::create(path)?;
    w.write_all(report::pretty(&sorted(v.clone())).as_bytes())
        .and_then(|()| w.flush())
        .with_context(|| format!("{}: cannot write", path.display()))
}

/// The `--png` picture: the target and the aligned source overlaid
/// ([`render_overlay`]), seen from two sides (yaw 35° and 125°), under a
/// legend.
fn overlay_image(target: &TriMesh, aligned: &TriMesh, up: Up) -> Image {
    let tile = 480;
    let header = 30;
    let mut sheet = Image::new(2 * tile, tile + header, [255, 255, 255]);
    for (i, yaw) in [35f64, 125.0].into_iter().enumerate() {
        let view = View {
            yaw: yaw.to_radians(),
            up,
            width: tile,
            height: tile,
            ..View::default()
        };
        let img = render_overlay(&[(target, TARGET_COLOR), (aligned, SOURCE_COLOR)], &view);
        sheet.blit(&img, i64::from(i as u32 * tile), i64::from(header));
    }
    // 12 pixels a character at scale 2.
    let mut x = 8;
    for (text, color) in [
        ("target", TARGET_COLOR),
        ("source, aligned", SOURCE_COLOR),
        ("(hatched where they agree)", [90, 90, 90]),
    ] {
        sheet.draw_text(x, 8, text, color, 2);
        x += 12 * (text.len() as i64 + 2);
    }
    sheet
}

fn write_overlay(path: &Path, target: &TriMesh, aligned: &TriMesh, up: Up) -> Result<()> {
    let mut bytes = Vec::new();
    overlay_image(target, aligned, up).write_png(&mut bytes)?;
    std::fs::write(path, &bytes).with_context(|| format!("{}: cannot write", path.display()))
}

fn error_json(e: String) -> serde_json::Map<String, Value> {
    let mut m = serde_json::Map::new();
    m.insert("error".into(), Value::String(e));
    m
}

/// `bfg align-batch`: exit 0, or 1 when any pair failed; a malformed PAIRS
/// file or an output that cannot be created is an error (exit 2).
pub fn align_batch(a: AlignBatchArgs) -> Result<ExitCode> {
    let opts = a.options.options()?;
    let text = std::fs::read_to_string(&a.pairs)
        .with_context(|| format!("{}: cannot read the pairs", a.pairs.display()))?;
    let pairs =
        pairs::parse_pairs(&text, &a.pairs.display().to_string()).map_err(anyhow::Error::msg)?;
    let mut out = write::create(&a.out)?;
    let plan = batch::Plan::new(
        pairs.iter().map(|p| [p.source.as_str(), p.target.as_str()]),
        |p| std::fs::canonicalize(p).unwrap_or_else(|_| PathBuf::from(p)),
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.jobs.unwrap_or(0))
        .build()?;
    let bar = ProgressBar::new((plan.meshes.len() + plan.pairs.len()) as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} {msg}, {elapsed} elapsed, ETA {eta}")
            .expect("valid template"),
    );
    bar.set_message(format!("preparing {} meshes", plan.meshes.len()));
    let bad_meshes = AtomicUsize::new(0);
    let aligned = AtomicUsize::new(0);
    let pair_msg = format!("meshes prepared; aligning {} pairs", plan.pairs.len());
    let progress = |step: batch::Step<'_>| {
        match step {
            batch::Step::Mesh { error: Some(e) } => {
                bad_meshes.fetch_add(1, Ordering::Relaxed);
                bar.suspend(|| eprintln!("error: {e}"));
            }
            batch::Step::Mesh { error: None } => {}
            batch::Step::Pair => {
                if aligned.fetch_add(1, Ordering::Relaxed) == 0 {
                    bar.set_message(pair_msg.clone());
                }
            }
        }
        bar.inc(1);
    };
    // Outer error: a mesh of the pair failed (reported above, once per
    // mesh); inner: the alignment itself failed.
    type Done = (Alignment, [MeshFacts; 2], Timings);
    let results: Vec<Result<Result<Done, String>, String>> = pool.install(|| {
        batch::run(
            &plan,
            |path| load(path, &a.options, &opts).map(|(_, l)| l),
            |s, t| {
                Ok(align_pair(s, t, &opts)
                    .map(|(al, secs)| (al, [s.facts, t.facts], timings(s, t, secs, a.no_timing))))
            },
            &progress,
        )
    });
    bar.finish_and_clear();
    let mut failed = 0;
    let mut jsonl = String::new();
    for (p, r) in pairs.iter().zip(results) {
        let mut v = match r {
            Ok(Ok((al, facts, times))) => alignment_json(&al, facts, &times),
            Ok(Err(e)) => {
                let e = format!("cannot align {} onto {}: {e}", p.source, p.target);
                eprintln!("error: {}:{}: {e}", a.pairs.display(), p.line);
                failed += 1;
                error_json(e)
            }
            Err(e) => {
                failed += 1;
                error_json(e)
            }
        };
        v.insert("source".into(), json!(p.source));
        v.insert("target".into(), json!(p.target));
        jsonl += &serde_json::to_string(&sorted(Value::Object(v)))?;
        jsonl.push('\n');
    }
    out.write_all(jsonl.as_bytes())
        .and_then(|()| out.flush())
        .with_context(|| format!("{}: cannot write", a.out.display()))?;
    let bad = bad_meshes.into_inner();
    if failed > 0 {
        eprintln!(
            "bfg: {failed} of {} pairs failed ({bad} of {} meshes could not be read or prepared)",
            pairs.len(),
            plan.meshes.len()
        );
    }
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
