//! `bfg`: mesh info, BFG segmentation, curve-skeletons and alignment from
//! the command line. Only parses flags, calls the libraries and prints.

mod align;
mod align_bench;
mod network;
mod summary;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::{bail, Context, Result};
use bfg::{CapRule, LevelRule, NodePosition, SeedOptions, SegmentMethod, SkeletonOptions, TipRule};
use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain, Method};
use bfg_mesh::dual::DualKind;
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::write::{self, Labels, SkeletonData};
use bfg_mesh::TriMesh;
use clap::{Args, Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

/// Breadth-first graphs: topological segmentation, curve-skeletons and
/// alignment of triangle meshes (OFF, OBJ, PLY, STL).
#[derive(Parser)]
#[command(name = "bfg", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print what a mesh is: counts, components, boundary and non-manifold
    /// edges, degenerate faces, genus.
    Info(InfoArgs),
    /// Segment meshes and write, per input, a coloured PLY, labels (.seg for
    /// faces, .labels for vertices), a skeleton PLY and a JSON summary.
    Segment(SegmentArgs),
    /// Write the curve-skeleton of one mesh (PLY, OBJ or SWC by extension).
    Skeleton(SkeletonArgs),
    /// Run the Princeton segmentation benchmark (the dissertation's Chapter
    /// 6): every BFG variant scored against the human segmentations, plus the
    /// skeleton measures; writes CSV, Markdown and SVG tables to -o.
    PsbBench(PsbBenchArgs),
    /// Align one mesh onto another (rigidly, or with --scale as a similarity)
    /// from their BFG skeletons; print the 4×4 transform and the diagnostics.
    ///
    /// Both meshes are read and prepared (BFG, skeleton, feature points,
    /// surface samples), caps and junctions of the two skeletons are put in
    /// correspondence, and the best fit is refined on the surfaces. Prints the
    /// transform (row-major, source coordinates -> target coordinates) and the
    /// diagnostics: the path taken (features, degenerate-path or fallback),
    /// dRMS of the correspondence, the correspondences, whether a reflection
    /// was repaired, the RMSE and inlier fraction after refinement, timings.
    /// -o writes the source moved onto the target, to open next to it;
    /// --json writes the same numbers as JSON; --png draws both overlaid.
    ///
    /// Example: bfg align a.off b.off -o a_on_b.ply --json a_on_b.json --png a_on_b.png
    #[command(after_help = align::defaults_help())]
    Align(align::AlignArgs),
    /// Align many pairs of meshes (a shape database): every distinct mesh is
    /// read and prepared once, the pairs are aligned in parallel; one JSON
    /// object a line.
    ///
    /// Each output line, in the order of PAIRS, has `source` and `target` (the
    /// paths exactly as written in PAIRS), `transform` (16 numbers, row-major
    /// 4×4, source -> target) and the diagnostics of `bfg align --json`
    /// (`path`, `drms`, `correspondences`, `reflection_repaired`, `rmse`,
    /// `inlier_fraction`, `scale`, `features`, `diagonal`, `seconds`). A mesh
    /// that cannot be read fails its pairs: their lines hold `error` (the
    /// file and line or byte) instead, the other pairs still run, and the
    /// exit code is 1.
    ///
    /// Example: bfg align-batch --pairs pairs.txt --out transforms.jsonl -j 2
    #[command(after_help = align::defaults_help())]
    AlignBatch(align::AlignBatchArgs),
    /// Run the alignment benchmark (the dissertation's Chapter 7): BFG
    /// alignment, the landmark oracle and classical comparators on
    /// conditions (i)-(iii); writes CSV, Markdown and SVG curves to -o.
    AlignBench(align_bench::AlignBenchArgs),
    /// Summarise a network (GraphML, edge list, Matrix Market) by its BFG:
    /// fronts, segments and cluster sites as GraphML (Gephi, Cytoscape),
    /// labels.csv (vertex,front,segment,site), diagnostics.json and
    /// summary.svg in -o; --labels adds the input with the labels.
    ///
    /// Example: bfg network power.edges --beta 10 -o power-summary
    Network(network::NetworkArgs),
    /// Run the network benchmark: every network of a folder summarised,
    /// scored (Q, NMI/ARI against NAME.labels.csv) beside random Voronoi
    /// cells; writes network.csv, network.md and sweep.csv to -o.
    NetworkBench(network::NetworkBenchArgs),
}

#[derive(Args)]
struct PsbBenchArgs {
    /// Benchmark folder (classes.csv, off/, seg/). Default: $BFG_PSB, else
    /// ../shared/data/psb, else target/psb.
    #[arg(long)]
    data: Option<PathBuf>,
    /// Output folder (created if missing).
    #[arg(short, long)]
    output: PathBuf,
    /// Only the first N meshes of each class (quick runs).
    #[arg(long)]
    limit: Option<usize>,
    /// Only these classes (comma-separated, e.g. Ant,Cup,Human).
    #[arg(long, value_delimiter = ',')]
    classes: Option<Vec<String>>,
    /// Worker threads (default: all cores).
    #[arg(short, long)]
    jobs: Option<usize>,
    /// Number of TopoBFG seeds (0..N).
    #[arg(long, default_value_t = 6)]
    topo_seeds: u64,
    /// Also run every variant on each mesh's midpoint subdivision (4× the
    /// faces) and a ¼-faces simplification; writes resolution.{csv,md}
    /// (about 5× the analysis time).
    #[arg(long)]
    resolution: bool,
    /// How --resolution makes the ¼-faces copy: `uniform` (our shortest-edge
    /// collapses, near uniform triangles, topology kept) or `meshopt`
    /// (meshoptimizer's adaptive simplifier, as before).
    #[arg(long, value_enum, default_value = "uniform")]
    coarse: Coarse,
}

/// The simplifier of `psb-bench --resolution --coarse`.
#[derive(Clone, Copy, ValueEnum)]
enum Coarse {
    /// bfg_mesh::resample::simplify_uniform: near uniform, topology kept.
    Uniform,
    /// bfg_mesh::resample::simplify: meshoptimizer, adaptive.
    Meshopt,
}

#[derive(Args)]
struct InfoArgs {
    /// Mesh files.
    #[arg(required = true)]
    meshes: Vec<PathBuf>,
    /// Merge vertices with identical positions before reporting.
    #[arg(long)]
    weld: bool,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

#[derive(Clone, Copy, ValueEnum)]
enum MethodArg {
    /// AutoBFG: primer seed nearest the centroid (rigid-invariant).
    Auto,
    /// TopoBFG: random primer seed from --seed (no geometry).
    Topo,
}

#[derive(Clone, Copy, ValueEnum)]
enum DualArg {
    /// No dual: segment the mesh vertices, then give each face the majority
    /// label of its corners (measured best on the Princeton benchmark).
    Primal,
    /// Faces sharing an edge (a negative control: close to one segment per face).
    Edge,
    /// Edge-sharing faces plus a fan around each vertex (the dissertation's choice).
    Fan,
    /// Faces sharing a vertex.
    Vertex,
}

#[derive(Clone, Copy, ValueEnum)]
enum FrontMeasureArg {
    /// The number of core vertices (reads no positions).
    Core,
    /// The length of the front's core edges, in mean edge lengths.
    Perimeter,
    /// The area of the front's core (docs/segmentation.md#front-measure).
    Area,
}

#[derive(Clone, Copy, ValueEnum)]
enum TipsArg {
    /// The cap's own level-set vertices.
    Core,
    /// All vertices the cap holds, absorbed ones included.
    Vert,
    /// The deepest vertices the cap holds.
    Deepest,
}

#[derive(Clone, Copy, ValueEnum)]
enum CentroidArg {
    /// Centroid of the front's own vertices.
    Core,
    /// Centroid of all vertices the front holds.
    Vert,
}

#[derive(Args, Clone)]
struct AnalysisArgs {
    /// Label faces (writes <stem>.seg and a PLY coloured per face) instead
    /// of vertices.
    #[arg(long)]
    faces: bool,
    /// How --faces gets face labels: from the vertex segmentation by
    /// majority (primal, measured best), or by segmenting a dual graph.
    #[arg(long, value_enum, default_value = "primal")]
    dual: DualArg,
    /// Primer seeding.
    #[arg(long, value_enum, default_value = "auto")]
    method: MethodArg,
    /// Random seed of --method topo.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Which vertices of each primer cap seed the final BFG.
    #[arg(long, value_enum, default_value = "core")]
    tips: TipsArg,
    /// Which primer caps seed the final BFG: sigma (the dissertation's
    /// σ-distilled primer), persist:T (primer caps whose branch persists
    /// T × the primer's depth), sigma-persist:T, or geodesic:T (maxima of
    /// the geodesic distance persisting T × the largest one). Default: the
    /// refined pipeline's (docs/segmentation.md#resolution-stable-seeding),
    /// sigma with --literal or --absorb-junctions.
    #[arg(long, value_name = "RULE", value_parser = parse_cap_rule)]
    cap_rule: Option<CapRule>,
    /// How the final BFG's levels are measured: hops (BFS levels, the
    /// dissertation's and the default) or geodesic:K (K bands of the
    /// edge-length distance from the seeds; docs/segmentation.md#geodesic-levels).
    /// With geodesic levels the refinement measures fronts by area and
    /// reads its windows in levels of girth (RefineOptions::geodesic_levels)
    /// unless --front-measure says otherwise. An option: it measured
    /// steadier across resolutions but below the default on the benchmark.
    #[arg(long, value_name = "RULE", value_parser = parse_level_rule)]
    levels: Option<LevelRule>,
    /// The dissertation's segmentation, literally: no re-cutting of the
    /// parts by front sizes (the default re-cuts them; it measured better).
    #[arg(long)]
    literal: bool,
    /// Give junction vertices to their neighbouring segments (a variant of
    /// the literal segmentation, so it implies --literal).
    #[arg(long)]
    absorb_junctions: bool,
    /// The refinement as tuned before issue 13, its windows counted in
    /// fronts (RefineOptions::counted; its cuts move with the mesh
    /// resolution). Kept for comparisons.
    #[arg(long, conflicts_with_all = ["literal", "absorb_junctions"])]
    counted_refine: bool,
    /// Refinement: the size ratio that splits a chain without junctions or
    /// between two (default 1.3; docs/segmentation.md#chain-split).
    #[arg(long, value_name = "RATIO", conflicts_with_all = ["literal", "absorb_junctions"])]
    split_ratio: Option<f64>,
    /// Refinement: what a front's size is, its core vertex count, its
    /// perimeter or its area read from vertex positions
    /// (docs/segmentation.md#front-measure). Default: core; area with
    /// --levels geodesic:K.
    #[arg(long, value_enum, conflicts_with_all = ["literal", "absorb_junctions"])]
    front_measure: Option<FrontMeasureArg>,
    /// Refinement: cut a junction-free chain once at its strongest size
    /// change when no change reaches the split ratio but this one does
    /// (off by default; docs/segmentation.md#free-chain-fallback).
    #[arg(long, value_name = "RATIO", conflicts_with_all = ["literal", "absorb_junctions"])]
    free_split_ratio: Option<f64>,
    /// Snap the face labels' segment boundaries to nearby concave creases
    /// by a minimum cut in a band around each boundary
    /// (docs/segmentation.md#boundary-snapping). The default with --faces
    /// (not with --literal or --absorb-junctions, where this flag turns it
    /// on): it measured better boundaries (GCE, LCE, 1 − RI), and nearly as
    /// steady across resolutions as the unsnapped labels (1 − RI 0.050
    /// against 0.045 between a mesh and its 4× subdivision).
    #[arg(long, conflicts_with = "no_snap")]
    snap: bool,
    /// Keep the face labels' boundaries where the segmentation put them
    /// (no boundary snap).
    #[arg(long)]
    no_snap: bool,
    /// Half-width of the snapping band in units of the boundary's radius
    /// (its length / 2π); implies --snap (default 0.75).
    #[arg(long, value_name = "W", conflicts_with = "no_snap")]
    snap_width: Option<f64>,
    /// The largest share of each segment's area a snapping band may hold;
    /// implies --snap (default 0.6, 0.5 before decision D99;
    /// docs/segmentation.md#boundary-snapping).
    #[arg(long, value_name = "SHARE", conflicts_with = "no_snap")]
    snap_share: Option<f64>,
    /// Weight of keeping the current labels in the snap's cut; implies
    /// --snap (default 1.0, 0.5 before decision D99).
    #[arg(long, value_name = "STAY", conflicts_with = "no_snap")]
    snap_stay: Option<f64>,
    /// Refinement: limb units — a limb that ends in a small junction (a hand
    /// with fingers, a foot with toes) is cut like a tip when its far side
    /// holds at most this share of its component's vertices (default 0.25;
    /// 0 turns it off; docs/segmentation.md#limb-units).
    #[arg(long, value_name = "SHARE", conflicts_with_all = ["literal", "absorb_junctions"])]
    limb_share: Option<f64>,
    /// Refinement: thin bridges — a chain between two junctions whose
    /// fronts are at most this share of the junctions' size (a cup's
    /// handle, a chair's rung) is a segment of its own instead of part of
    /// the body (default 0.5; 0 turns it off;
    /// docs/segmentation.md#thin-bridges).
    #[arg(long, value_name = "RATIO", conflicts_with_all = ["literal", "absorb_junctions"])]
    bridge_ratio: Option<f64>,
    /// Refinement: trimmed branches — a short limb that distillation
    /// trimmed (its vertices given to the body) is a segment again when it
    /// is at least this elongated, length over diameter (default 0.9;
    /// `inf` turns it off; docs/segmentation.md#trimmed-branches).
    #[arg(long, value_name = "E", conflicts_with_all = ["literal", "absorb_junctions"])]
    trimmed_elongation: Option<f64>,
    /// Refinement: do not cut a trimmed piece that is not elongated (several
    /// short limbs trimmed off one front, joined where they leave it) at
    /// its branchings (docs/segmentation.md#branching-pieces).
    #[arg(long, conflicts_with_all = ["literal", "absorb_junctions"])]
    no_trimmed_split: bool,
    /// Refinement: trimmed bodies — on a shape whose BFG distilled to a
    /// path (no junction left), a front whose trimmed vertices that no
    /// branch took hold at least this share of the mesh's vertices is the
    /// body, a segment of its own that cuts the path on both sides
    /// (default 0.18; `inf` turns it off; docs/segmentation.md#trimmed-bodies).
    #[arg(long, value_name = "SHARE", conflicts_with_all = ["literal", "absorb_junctions"])]
    trimmed_body: Option<f64>,
    /// Refinement: limb rests — the part of a limb between its tip cut
    /// (the end of a hand or finger) and the body stays a segment of its
    /// own when it is at least this long, in fronts of a chain whose fronts
    /// have 14 vertices: units of its own girth (default 6; `inf` turns it
    /// off; docs/segmentation.md#limb-rests).
    #[arg(long, value_name = "FRONTS", conflicts_with_all = ["literal", "absorb_junctions"])]
    limb_rest: Option<f64>,
    /// Skeleton node placement.
    #[arg(long, value_enum, default_value = "core")]
    centroid: CentroidArg,
    /// Laplacian smoothing iterations of the skeleton.
    #[arg(long, default_value_t = 10)]
    smooth: u32,
    /// Leave out the skeleton nodes that carry the loops the BFG misses
    /// (handles spanned twice by the same pair of fronts; on the mesh
    /// vertices only): the skeleton is then exactly the BFG's graph, as in
    /// the dissertation. The segmentation is the same either way.
    #[arg(long)]
    no_loop_bridges: bool,
    /// Merge vertices with identical positions after reading (STL always is).
    #[arg(long)]
    weld: bool,
    /// Refuse mesh files larger than this many bytes, before reading them
    /// (reading takes up to ~6x the size of a text file in memory).
    #[arg(long, default_value_t = 16 << 30, value_name = "BYTES")]
    max_bytes: u64,
    /// Refuse meshes with more vertices than this, before analysing them
    /// (the analysis takes ~300 bytes per vertex; docs/robustness.md).
    #[arg(long, default_value_t = 100_000_000, value_name = "N")]
    max_vertices: usize,
}

#[derive(Args)]
struct SegmentArgs {
    /// Mesh files.
    #[arg(required = true)]
    meshes: Vec<PathBuf>,
    /// Output folder (created if missing).
    #[arg(short, long)]
    output: PathBuf,
    #[command(flatten)]
    analysis: AnalysisArgs,
    /// Write ASCII PLY instead of binary.
    #[arg(long)]
    ascii: bool,
    /// Worker threads (default: all cores).
    #[arg(short, long)]
    jobs: Option<usize>,
    /// Write the JSON timings as 0, so outputs are byte-identical across runs.
    #[arg(long)]
    no_timing: bool,
}

#[derive(Args)]
struct SkeletonArgs {
    /// Mesh file.
    mesh: PathBuf,
    /// Output file: .ply (nodes and edges), .obj (`l` lines) or .swc.
    #[arg(short, long)]
    output: PathBuf,
    #[command(flatten)]
    analysis: AnalysisArgs,
}

fn parse_cap_rule(s: &str) -> std::result::Result<CapRule, String> {
    s.parse()
}

fn parse_level_rule(s: &str) -> std::result::Result<LevelRule, String> {
    s.parse()
}

impl AnalysisArgs {
    /// SPEC §4 for the literal segmentations, else the refined pipeline's.
    fn base_seeding(&self) -> SeedOptions {
        if self.literal || self.absorb_junctions {
            SeedOptions::default()
        } else {
            SeedOptions::refined()
        }
    }

    fn options(&self) -> AnalyseOptions {
        AnalyseOptions {
            method: match self.method {
                MethodArg::Auto => Method::Auto,
                MethodArg::Topo => Method::Topo(self.seed),
            },
            domain: match (self.faces, self.dual) {
                (false, _) | (true, DualArg::Primal) => Domain::Vertices,
                (true, DualArg::Edge) => Domain::Faces(DualKind::Edge),
                (true, DualArg::Fan) => Domain::Faces(DualKind::Fan),
                (true, DualArg::Vertex) => Domain::Faces(DualKind::Vertex),
            },
            seeding: SeedOptions {
                tips: match self.tips {
                    TipsArg::Core => TipRule::Core,
                    TipsArg::Vert => TipRule::Vert,
                    TipsArg::Deepest => TipRule::Deepest,
                },
                caps: self.cap_rule.unwrap_or(self.base_seeding().caps),
                levels: self.levels.unwrap_or_default(),
                ..self.base_seeding()
            },
            segment: if self.absorb_junctions {
                SegmentMethod::AbsorbJunctions
            } else if self.literal {
                SegmentMethod::Literal
            } else {
                let base = if self.counted_refine {
                    bfg::RefineOptions::counted()
                } else if matches!(self.levels, Some(LevelRule::Geodesic(_))) {
                    bfg::RefineOptions::geodesic_levels()
                } else {
                    bfg::RefineOptions::default()
                };
                SegmentMethod::Refined(bfg::RefineOptions {
                    measure: match self.front_measure {
                        None => base.measure,
                        Some(FrontMeasureArg::Core) => bfg::FrontMeasure::Core,
                        Some(FrontMeasureArg::Perimeter) => bfg::FrontMeasure::Perimeter,
                        Some(FrontMeasureArg::Area) => bfg::FrontMeasure::Area,
                    },
                    free_split_ratio: self.free_split_ratio.unwrap_or(base.free_split_ratio),
                    split_ratio: self.split_ratio.unwrap_or(base.split_ratio),
                    limb_share: self.limb_share.unwrap_or(base.limb_share),
                    bridge_ratio: self.bridge_ratio.unwrap_or(base.bridge_ratio),
                    trimmed_elongation: self.trimmed_elongation.unwrap_or(base.trimmed_elongation),
                    limb_rest: self.limb_rest.unwrap_or(base.limb_rest),
                    trimmed_split: base.trimmed_split && !self.no_trimmed_split,
                    trimmed_body: self.trimmed_body.unwrap_or(base.trimmed_body),
                    ..base
                })
            },
            skeleton: SkeletonOptions {
                position: match self.centroid {
                    CentroidArg::Core => NodePosition::Core,
                    CentroidArg::Vert => NodePosition::Vert,
                },
                iterations: self.smooth,
                ..SkeletonOptions::default()
            },
            loop_bridges: !self.no_loop_bridges,
            snap: if self.no_snap {
                None
            } else if self.snap
                || self.snap_width.is_some()
                || self.snap_share.is_some()
                || self.snap_stay.is_some()
            {
                let d = bfg_mesh::snap::SnapOptions::default();
                Some(bfg_mesh::snap::SnapOptions {
                    width: self.snap_width.unwrap_or(d.width),
                    max_share: self.snap_share.unwrap_or(d.max_share),
                    stay: self.snap_stay.unwrap_or(d.stay),
                    ..d
                })
            } else if self.literal || self.absorb_junctions {
                None
            } else {
                bfg_mesh::analyse::DEFAULT_SNAP
            },
        }
    }

    /// Reads `path` within the --max-bytes / --max-vertices limits.
    fn read(&self, path: &Path) -> Result<TriMesh> {
        let size = std::fs::metadata(path)
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?
            .len();
        if size > self.max_bytes {
            anyhow::bail!(
                "{}: the file is {size} bytes, more than --max-bytes {}; raise the limit to read it",
                path.display(),
                self.max_bytes
            );
        }
        let mesh = read_mesh(path, &ReadOptions { weld: self.weld })?;
        if mesh.vertex_count() > self.max_vertices {
            anyhow::bail!(
                "{}: the mesh has {} vertices, more than --max-vertices {}; raise the limit to analyse it",
                path.display(),
                mesh.vertex_count(),
                self.max_vertices
            );
        }
        Ok(mesh)
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Info(a) => info(a),
        Command::Segment(a) => segment_all(a),
        Command::Skeleton(a) => skeleton(a),
        Command::PsbBench(a) => psb_bench(a),
        Command::Align(a) => align::align_one(a),
        Command::AlignBatch(a) => align::align_batch(a),
        Command::AlignBench(a) => align_bench::align_bench(a),
        Command::Network(a) => network::network(a),
        Command::NetworkBench(a) => network::network_bench(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            if is_broken_pipe(&e) {
                return ExitCode::SUCCESS;
            }
            eprintln!("bfg: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

fn info(a: InfoArgs) -> Result<ExitCode> {
    use std::io::Write;
    let mut failed = 0;
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    for path in &a.meshes {
        match read_mesh(path, &ReadOptions { weld: a.weld }) {
            Ok(mesh) => {
                let r = bfg_mesh::report::report(&mesh);
                if a.json {
                    let v = summary::report_json(path, &r);
                    writeln!(out, "{}", serde_json::to_string(&v)?)?;
                } else {
                    writeln!(out, "{}\n{r}", path.display())?;
                }
            }
            Err(e) => {
                failed += 1;
                eprintln!("error: {e}");
            }
        }
    }
    Ok(exit_for(failed))
}

fn exit_for(failed: usize) -> ExitCode {
    if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

fn segment_all(a: SegmentArgs) -> Result<ExitCode> {
    std::fs::create_dir_all(&a.output)
        .with_context(|| format!("cannot create output folder {}", a.output.display()))?;
    check_unique_stems(&a.meshes)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.jobs.unwrap_or(0))
        .build()?;
    let bar = ProgressBar::new(a.meshes.len() as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{bar:40} {pos}/{len} meshes, {elapsed} elapsed, ETA {eta} {msg}",
        )
        .expect("valid template"),
    );
    let failed = AtomicUsize::new(0);
    pool.install(|| {
        a.meshes.par_iter().for_each(|path| {
            if let Err(e) = segment_one(&a, path) {
                failed.fetch_add(1, Ordering::Relaxed);
                bar.suspend(|| eprintln!("error: {}: {e:#}", path.display()));
            }
            bar.inc(1);
        })
    });
    bar.finish_and_clear();
    let failed = failed.into_inner();
    if failed > 0 {
        eprintln!("bfg: {failed} of {} inputs failed", a.meshes.len());
    }
    Ok(exit_for(failed))
}

/// Two inputs with one stem would overwrite each other's outputs.
fn check_unique_stems(paths: &[PathBuf]) -> Result<()> {
    let mut stems: Vec<(String, &Path)> = paths.iter().map(|p| (stem(p), p.as_path())).collect();
    stems.sort();
    for w in stems.windows(2) {
        if w[0].0 == w[1].0 {
            bail!(
                "{} and {} would write the same outputs ({}.*); rename one",
                w[0].1.display(),
                w[1].1.display(),
                w[0].0
            );
        }
    }
    Ok(())
}

fn stem(p: &Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "mesh".into())
}

fn segment_one(a: &SegmentArgs, path: &Path) -> Result<()> {
    let read_start = std::time::Instant::now();
    let mesh = a.analysis.read(path)?;
    let read_seconds = read_start.elapsed().as_secs_f64();
    let opts = a.analysis.options();
    // The report first: its edge table is freed before the analysis, whose
    // result is kept, begins (the peak is the larger of the two, not their
    // sum; docs/robustness.md#memory).
    let report = bfg_mesh::report::report(&mesh);
    let result = analyse(&mesh, &opts);
    let dir = &a.output;
    let stem = stem(path);
    let ply_opts = write::PlyOptions { ascii: a.ascii };

    let mut w = write::create(&dir.join(format!("{stem}.ply")))?;
    let mut labels_seconds = 0.0;
    if a.analysis.faces {
        let labels_start = std::time::Instant::now();
        let labels = result.face_labels(&mesh, opts.domain);
        labels_seconds = labels_start.elapsed().as_secs_f64();
        write::write_ply_with(&mut w, &mesh, Labels::PerFace(&labels), ply_opts)?;
        let mut s = write::create(&dir.join(format!("{stem}.seg")))?;
        write::write_seg(&mut s, &labels)?;
        flush(s)?;
    } else {
        let labels = &result.segmentation.labels;
        write::write_ply_with(&mut w, &mesh, Labels::PerVertex(labels), ply_opts)?;
        let mut s = write::create(&dir.join(format!("{stem}.labels")))?;
        write::write_seg(&mut s, labels)?;
        flush(s)?;
    }
    flush(w)?;
    write_skeleton(
        &dir.join(format!("{stem}.skeleton.ply")),
        &result.skeleton,
        "ply",
    )?;
    let json = summary::analysis_json(
        path,
        &report,
        &opts,
        &result,
        (!a.no_timing).then_some((read_seconds, labels_seconds)),
    );
    let mut w = write::create(&dir.join(format!("{stem}.json")))?;
    write::write_json_summary(&mut w, &json)?;
    flush(w)?;
    Ok(())
}

fn flush(mut w: std::io::BufWriter<std::fs::File>) -> Result<()> {
    use std::io::Write;
    w.flush()?;
    Ok(())
}

/// Writes a skeleton as PLY, OBJ or SWC (`ext`), nodes coloured by kind
/// ([`write::kind_color`]).
fn write_skeleton(path: &Path, s: &bfg::Skeleton, ext: &str) -> Result<()> {
    let sk = SkeletonData {
        positions: s.positions(),
        edges: s.edges(),
        kinds: Some(s.kinds()),
        radii: Some(s.radii()),
    };
    let mut w = write::create(path)?;
    match ext {
        "ply" => write::write_skeleton_ply(&mut w, &sk)?,
        "obj" => write::write_skeleton_obj(&mut w, &sk)?,
        _ => write::write_swc(&mut w, &sk)?,
    }
    flush(w)
}

fn skeleton(a: SkeletonArgs) -> Result<ExitCode> {
    let ext = a
        .output
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    if !matches!(ext.as_str(), "ply" | "obj" | "swc") {
        bail!(
            "{}: unknown skeleton format {ext:?} (expected .ply, .obj or .swc)",
            a.output.display()
        );
    }
    let mesh = a.analysis.read(&a.mesh)?;
    let result = analyse(&mesh, &a.analysis.options());
    write_skeleton(&a.output, &result.skeleton, &ext)?;
    eprintln!(
        "{}: {} nodes, {} edges, {} loops -> {}",
        a.mesh.display(),
        result.skeleton.node_count(),
        result.skeleton.edges().len(),
        result.skeleton.loops(),
        a.output.display()
    );
    Ok(ExitCode::SUCCESS)
}

fn psb_bench(a: PsbBenchArgs) -> Result<ExitCode> {
    let data = bfg_eval::psb::dataset::find_data(a.data.as_deref())?;
    let opts = bfg_eval::psb::BenchOptions {
        limit: a.limit,
        classes: a.classes,
        jobs: a.jobs,
        topo_seeds: a.topo_seeds,
        resolution: a.resolution,
        coarse: match a.coarse {
            Coarse::Uniform => bfg_mesh::resample::Simplifier::Uniform,
            Coarse::Meshopt => bfg_mesh::resample::Simplifier::Meshopt,
        },
        ..bfg_eval::psb::BenchOptions::new(data, a.output)
    };
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template(
            "{bar:40} {pos}/{len} meshes, {elapsed} elapsed, ETA {eta} {msg}",
        )
        .expect("valid template"),
    );
    let summary = bfg_eval::psb::run(&opts, &|p| match p {
        bfg_eval::psb::Progress::Started { meshes } => bar.set_length(meshes as u64),
        bfg_eval::psb::Progress::Finished { id, error } => {
            if let Some(e) = error {
                bar.suspend(|| eprintln!("error: mesh {id}: {e}"));
            }
            bar.inc(1);
        }
    });
    bar.finish_and_clear();
    let summary = summary?;
    print!("{}", summary.text);
    Ok(exit_for(summary.failed.len()))
}
