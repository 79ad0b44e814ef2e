//! Running every method on every mesh, in parallel over meshes (rayon).
//!
//! Per mesh: read the mesh and its human segmentations once, build one
//! [`MeshEvaluator::with_humans`], score None, Every and Human, then run each
//! [`Variant`] (timing the analysis only, reading excluded), score it and
//! write `OUT/seg/<method>/<N>.seg`. The AutoBFG and TopoBFG (seed 0) runs on
//! the primal mesh graph with default options also feed the skeleton
//! measures ([`skeleton_measures`](crate::psb::skeleton_measures)). The CPU
//! seconds of each phase are kept in a [`PhaseTimes`], read off a
//! [`CpuClock`]. An error (or panic) on one mesh is reported through the
//! progress callback ([`Progress`]) and does not stop the others.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::time::Instant;

use crate::inside::InsideTester;
use crate::metrics::{MeshEvaluator, Scores};
use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain, Method};
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::write::{create, write_seg};
use bfg_mesh::TriMesh;
use rayon::prelude::*;

use crate::psb::clock::{CpuClock, PhaseTimes};
use crate::psb::dataset::{Dataset, MeshEntry};
use crate::psb::error::BenchError;
use crate::psb::methods::Variant;
use crate::psb::resolution::{measure, ResolutionRecord};
use crate::psb::skeleton_measures::{inside_count, BfgCounts, SkeletonRecord};
use bfg_mesh::resample::Simplifier;

/// What the run reports while it works, through its callback:
/// [`Progress::Started`] once from [`run()`](crate::psb::run()), then
/// [`Progress::Finished`] per mesh from [`run_meshes`]. Re-exported as
/// `bfg_eval::psb::Progress`.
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

/// Everything measured on one mesh.
#[derive(Clone, Debug)]
pub struct MeshResult {
    /// Mesh id.
    pub id: u32,
    /// Class name.
    pub class: String,
    /// Face count.
    pub faces: usize,
    /// Number of human segmentations.
    pub humans: usize,
    /// Scores of each variant (mean over the humans), in variant order.
    pub scores: Vec<Scores>,
    /// Distinct face segments of each variant.
    pub segments: Vec<usize>,
    /// Analysis seconds of each variant (graph building included, reading
    /// and scoring excluded).
    pub seconds: Vec<f64>,
    /// One segment.
    pub none: Scores,
    /// A segment per face.
    pub every: Scores,
    /// Each human against the other humans, averaged; `None` with fewer
    /// than two humans.
    pub human: Option<Scores>,
    /// The skeleton measures.
    pub skeleton: SkeletonRecord,
    /// CPU seconds per phase.
    pub cpu: PhaseTimes,
    /// The resolution test (`--resolution`), when asked for.
    pub resolution: Option<ResolutionRecord>,
}

/// Runs `variants` on every mesh of `data`, writing face labels under
/// `out/seg/<method>/` (the folders must exist). Returns the results of the
/// meshes that succeeded, sorted by id, and `(id, message)` of the others.
/// `progress` is called once per mesh as it finishes, from worker threads.
///
/// A mesh fails — and the others go on — when its files cannot be read,
/// its human segmentations do not fit it, a `.seg` file cannot be written,
/// or its run panics (the panic message is kept).
///
/// Cost: per mesh, the analyses (O(V + F) each plus their traversals), one
/// Dijkstra per human and per scored segmentation, and the inside test
/// (O(1) per skeleton sample on a closed mesh, O(F) when a ray is not
/// certain or the mesh is open); meshes run in parallel on the current
/// rayon pool, one mesh per task.
pub fn run_meshes(
    data: &Dataset,
    variants: &[Variant],
    out: &Path,
    resolution: Option<Simplifier>,
    progress: &(dyn Fn(Progress<'_>) + Sync),
) -> (Vec<MeshResult>, Vec<(u32, String)>) {
    let outcomes: Vec<(u32, Result<MeshResult, String>)> = data
        .meshes
        .par_iter()
        .with_max_len(1)
        .map(|entry| {
            let r = catch_unwind(AssertUnwindSafe(|| {
                run_mesh(data, entry, variants, out, resolution)
            }));
            let r = match r {
                Ok(Ok(m)) => Ok(m),
                Ok(Err(e)) => Err(e.to_string()),
                Err(p) => Err(format!(
                    "mesh {}: panicked: {}",
                    entry.id,
                    p.downcast_ref::<&str>()
                        .map(|s| s.to_string())
                        .or_else(|| p.downcast_ref::<String>().cloned())
                        .unwrap_or_else(|| "(no message)".into())
                )),
            };
            progress(Progress::Finished {
                id: entry.id,
                error: r.as_ref().err().map(String::as_str),
            });
            (entry.id, r)
        })
        .collect();
    let mut ok = Vec::new();
    let mut failed = Vec::new();
    for (id, r) in outcomes {
        match r {
            Ok(m) => ok.push(m),
            Err(e) => failed.push((id, e)),
        }
    }
    (ok, failed)
}

/// Face pairs sharing an edge, consecutive within each edge's fan (enough to
/// tell whether a labelling has a cut). O(F log F).
fn face_adjacency(mesh: &TriMesh) -> Vec<[u32; 2]> {
    let mut e: Vec<(u32, u32, u32)> = Vec::with_capacity(3 * mesh.triangles().len());
    for (f, t) in mesh.triangles().iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            e.push((a.min(b), a.max(b), f as u32));
        }
    }
    e.sort_unstable();
    e.windows(2)
        .filter(|w| (w[0].0, w[0].1) == (w[1].0, w[1].1))
        .map(|w| [w[0].2, w[1].2])
        .collect()
}

/// Whether `labels` cut some edge (the Cut Discrepancy is defined).
fn has_cut(adjacency: &[[u32; 2]], labels: &[u32]) -> bool {
    adjacency
        .iter()
        .any(|&[a, b]| labels[a as usize] != labels[b as usize])
}

/// The benchmark's human baseline on one mesh: each human against the
/// other humans, the mean over pairs, then over humans. `None` with fewer
/// than two humans.
///
/// Computed with one [`MeshEvaluator::evaluate`] per human against *all*
/// humans (which reuses their prepared cut fields) and the self-pair taken
/// out: a segmentation scores exactly 0 against itself on every metric, so
/// the mean over the `n − 1` others is the mean over all `n` times
/// `n / (n − 1)`; for the Cut Discrepancy, averaged over defined pairs only,
/// the self-pair counts when the human has a cut (`d + 1` defined pairs for
/// `d` other humans with a cut), and the figure is undefined when `d = 0`.
/// `cuts[k]` says whether human `k` cuts some edge.
///
/// Cost: `n` evaluations against `n` prepared humans, one Dijkstra and
/// O(n (F + E)) each.
///
/// # Panics
/// If `cuts` is shorter than `humans` or a human does not have one label
/// per face.
///
/// ```
/// use bfg_eval::metrics::MeshEvaluator;
/// use bfg_eval::psb::run::human_baseline;
/// let mesh = bfg_mesh::shapes::tetrahedron();
/// let humans = vec![vec![0, 0, 1, 1], vec![0, 0, 1, 1]];
/// let ev = MeshEvaluator::with_humans(&mesh, &humans);
/// // Two humans that agree: every figure 0.
/// let s = human_baseline(&ev, &humans, &[true, true]).unwrap();
/// assert_eq!((s.cd, s.hd, s.ri), (Some(0.0), 0.0, 0.0));
/// assert!(human_baseline(&ev, &humans[..1], &[true]).is_none());
/// ```
pub fn human_baseline(ev: &MeshEvaluator, humans: &[Vec<u32>], cuts: &[bool]) -> Option<Scores> {
    let n = humans.len();
    if n < 2 {
        return None;
    }
    let with_cut = cuts.iter().filter(|&&c| c).count();
    let scale = n as f64 / (n - 1) as f64;
    let per: Vec<Scores> = humans
        .iter()
        .enumerate()
        .map(|(k, h)| {
            let s = ev.evaluate(h, humans);
            let cd = if cuts[k] {
                let others = with_cut - 1;
                s.cd.filter(|_| others > 0)
                    .map(|c| c * (others + 1) as f64 / others as f64)
            } else {
                None
            };
            Scores {
                cd,
                hd: s.hd * scale,
                rm: s.rm * scale,
                rf: s.rf * scale,
                ri: s.ri * scale,
                gce: s.gce * scale,
                lce: s.lce * scale,
            }
        })
        .collect();
    Some(Scores::mean(&per))
}

fn distinct(labels: &[u32]) -> usize {
    let mut v = labels.to_vec();
    v.sort_unstable();
    v.dedup();
    v.len()
}

/// Whether a variant's BFG and skeleton are the ones the skeleton tables
/// measure: `method` on the mesh graph with the default seeding and skeleton
/// options. The segmentation method is not compared — it changes neither the
/// BFG nor the skeleton — so the literal `topo-primal-s0` run serves Table
/// 6.3 (comparing whole options once matched no TopoBFG run, and the table
/// came out empty).
fn is_skeleton_run(o: &AnalyseOptions, method: Method) -> bool {
    let d = AnalyseOptions::default();
    // Table 6.2 reports the default pipeline's AutoBFG seeding (D62/D64);
    // the TopoBFG variants keep SPEC §4's, and Table 6.3 reports that.
    let seeding = match method {
        Method::Auto => d.seeding,
        Method::Topo(_) => bfg::SeedOptions::default(),
    };
    o.method == method
        && o.domain == Domain::Vertices
        && o.seeding == seeding
        && o.skeleton == d.skeleton
        && o.loop_bridges == d.loop_bridges
}

fn run_mesh(
    data: &Dataset,
    entry: &MeshEntry,
    variants: &[Variant],
    out: &Path,
    resolution: Option<Simplifier>,
) -> Result<MeshResult, BenchError> {
    let mut cpu = PhaseTimes::default();
    let mut clock = CpuClock::start();
    let path = data.mesh_path(entry.id);
    let mesh = read_mesh(&path, &ReadOptions::default())?;
    let faces = mesh.face_count();
    let humans = data.read_humans(entry.id, faces)?;
    cpu.read = clock.lap();
    let ev = MeshEvaluator::with_humans(&mesh, &humans);
    let adjacency = face_adjacency(&mesh);
    let cuts: Vec<bool> = humans.iter().map(|h| has_cut(&adjacency, h)).collect();
    let none = ev.evaluate(&vec![0; faces], &humans);
    let every = ev.evaluate(&(0..faces as u32).collect::<Vec<_>>(), &humans);
    let human = human_baseline(&ev, &humans, &cuts);
    cpu.prepare = clock.lap();

    let mut scores = Vec::with_capacity(variants.len());
    let mut segments = Vec::with_capacity(variants.len());
    let mut seconds = Vec::with_capacity(variants.len());
    let mut auto = None;
    let mut topo = None;
    let (mut samples, mut inside, mut inside_seconds) = (0, 0, 0.0);
    let mut all_labels = Vec::new();
    for v in variants {
        let mut clock = CpuClock::start();
        let a = analyse(&mesh, &v.options);
        seconds.push(a.seconds);
        cpu.analyse += clock.lap();
        let labels = a.face_labels(&mesh, v.options.domain);
        scores.push(ev.evaluate(&labels, &humans));
        segments.push(distinct(&labels));
        cpu.score += clock.lap();
        let seg_path = out
            .join("seg")
            .join(&v.name)
            .join(format!("{}.seg", entry.id));
        let w = create(&seg_path)?;
        write_seg(w, &labels)
            .map_err(|e| BenchError::new(format!("{}: write error: {e}", seg_path.display())))?;
        cpu.write += clock.lap();
        if resolution.is_some() {
            all_labels.push(labels);
        }
        if auto.is_none() && is_skeleton_run(&v.options, Method::Auto) {
            auto = Some(BfgCounts::of(&a));
            let t = Instant::now();
            let tester = InsideTester::new(&mesh);
            cpu.skeleton += clock.lap();
            let counted = inside_count(
                &tester,
                a.skeleton.positions(),
                a.skeleton.edges(),
                mesh.bounding_box_diagonal(),
            );
            (samples, inside) = (counted.0, counted.1);
            // The queries' own CPU time; while waiting for them this thread
            // may have run other meshes' work, which the clock must not see.
            cpu.skeleton += counted.2;
            clock = CpuClock::start();
            inside_seconds = t.elapsed().as_secs_f64();
        }
        if topo.is_none() && is_skeleton_run(&v.options, Method::Topo(0)) {
            topo = Some(BfgCounts::of(&a));
        }
    }
    let auto = match auto {
        Some(a) => a,
        // The variant list lacks the default primal AutoBFG: run it here.
        None => BfgCounts::of(&analyse(&mesh, &AnalyseOptions::default())),
    };
    let mut clock = CpuClock::start();
    let resolution = match resolution {
        Some(coarse) => Some(measure(&mesh, &ev, &humans, variants, &all_labels, coarse)?),
        None => None,
    };
    cpu.analyse += clock.lap();
    let genus = bfg_mesh::report::report(&mesh).genus_total();
    cpu.skeleton += clock.lap();
    Ok(MeshResult {
        id: entry.id,
        class: entry.class.clone(),
        faces,
        humans: humans.len(),
        scores,
        segments,
        seconds,
        none,
        every,
        human,
        skeleton: SkeletonRecord {
            genus,
            auto,
            topo,
            samples,
            inside,
            inside_seconds,
        },
        cpu,
        resolution,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn human_baseline_equals_the_direct_pairwise_mean() {
        let mesh = bfg_mesh::shapes::torus(8, 6, 2.0, 0.5);
        let f = mesh.face_count();
        let humans: Vec<Vec<u32>> = vec![
            (0..f as u32).map(|i| i / 12).collect(),
            (0..f as u32).map(|i| i % 3).collect(),
            vec![0; f],
            (0..f as u32).map(|i| u32::from(i < 20)).collect(),
        ];
        let ev = MeshEvaluator::with_humans(&mesh, &humans);
        let adj = face_adjacency(&mesh);
        let cuts: Vec<bool> = humans.iter().map(|h| has_cut(&adj, h)).collect();
        assert_eq!(cuts, vec![true, true, false, true]);
        let got = human_baseline(&ev, &humans, &cuts).unwrap();
        // Direct: every ordered pair k != j.
        let per: Vec<Scores> = (0..humans.len())
            .map(|k| {
                let pairs: Vec<Scores> = (0..humans.len())
                    .filter(|&j| j != k)
                    .map(|j| ev.score(&humans[k], &humans[j]))
                    .collect();
                Scores::mean(&pairs)
            })
            .collect();
        let want = Scores::mean(&per);
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        assert!(close(got.cd.unwrap(), want.cd.unwrap()), "{got:?} {want:?}");
        for (a, b) in [
            (got.hd, want.hd),
            (got.rm, want.rm),
            (got.rf, want.rf),
            (got.ri, want.ri),
            (got.gce, want.gce),
            (got.lce, want.lce),
        ] {
            assert!(close(a, b), "{got:?} {want:?}");
        }
        assert!(human_baseline(&ev, &humans[..1], &cuts[..1]).is_none());
    }

    #[test]
    fn adjacency_of_a_tetrahedron() {
        let mesh = bfg_mesh::shapes::tetrahedron();
        let adj = face_adjacency(&mesh);
        assert_eq!(adj.len(), 6);
        assert!(!has_cut(&adj, &[4; 4]));
        assert!(has_cut(&adj, &[0, 0, 0, 1]));
        assert_eq!(distinct(&[3, 1, 3, 9]), 3);
    }
}
