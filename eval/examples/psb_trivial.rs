//! Scores the benchmark's trivial segmentations, None (one segment) and Every
//! (a segment per face), on the Princeton segmentation benchmark and compares
//! the `ALL` figures with the benchmark's own (SPEC §7.2).
//!
//! ```text
//! BFG_PSB=/path/to/psb cargo run --release -p bfg-eval --example psb_trivial
//! ```
//!
//! The data folder is `$BFG_PSB`, else `../shared/data/psb`, else
//! `target/psb`; without one the example says so and exits. Meshes are
//! scored in parallel (rayon); the timings printed are the thread CPU time of
//! each phase summed over meshes, and the wall time of the whole run.

use bfg_eval::aggregation::Aggregation;
use bfg_eval::metrics::{MeshEvaluator, Scores};
use bfg_mesh::write::read_seg;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The human segmentations `seg/N/N_k.seg` of mesh `id`, in order of `k`.
fn read_humans(root: &Path, id: u32, faces: usize) -> Result<Vec<Vec<u32>>, String> {
    let dir = root.join("seg").join(id.to_string());
    let mut files: Vec<(u32, PathBuf)> = std::fs::read_dir(&dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter_map(|p| {
            let stem = p.file_stem()?.to_str()?;
            let k = stem.strip_prefix(&format!("{id}_"))?.parse().ok()?;
            (p.extension()? == "seg").then_some((k, p))
        })
        .collect();
    files.sort();
    files
        .iter()
        .map(|(_, p)| {
            let f = std::fs::File::open(p).map_err(|e| format!("{}: {e}", p.display()))?;
            read_seg(std::io::BufReader::new(f), p, Some(faces)).map_err(|e| e.to_string())
        })
        .collect()
}

/// A stopwatch of the calling thread's CPU time (Linux
/// `/proc/thread-self/schedstat`, nanoseconds on the CPU), so that other
/// processes on a shared machine do not inflate the figures; wall time where
/// that file is missing.
struct Clock {
    cpu: Option<u64>,
    wall: Instant,
}

fn thread_cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

impl Clock {
    fn start() -> Clock {
        Clock {
            cpu: thread_cpu_ns(),
            wall: Instant::now(),
        }
    }
    fn elapsed(&self) -> Duration {
        match (self.cpu, thread_cpu_ns()) {
            (Some(a), Some(b)) => Duration::from_nanos(b.saturating_sub(a)),
            _ => self.wall.elapsed(),
        }
    }
}

struct MeshResult {
    class: String,
    none: Scores,
    every: Scores,
    humans: usize,
    t_read: Duration,
    t_prepare: Duration,
    t_none: Duration,
    t_every: Duration,
}

fn main() {
    let Some(root) = bfg_eval::data::psb_or_skip("psb_trivial") else {
        return;
    };
    let classes = std::fs::read_to_string(root.join("classes.csv")).expect("classes.csv");
    let meshes: Vec<(u32, String)> = classes
        .lines()
        .skip(1)
        .filter_map(|l| {
            let (id, class) = l.split_once(',')?;
            Some((id.trim().parse().ok()?, class.trim().to_string()))
        })
        .collect();
    println!("{} meshes in {}", meshes.len(), root.display());
    let wall = Instant::now();
    let results: Vec<MeshResult> = meshes
        .par_iter()
        .map(|(id, class)| {
            let t = Clock::start();
            let path = root.join("off").join(format!("{id}.off"));
            let mesh = bfg_mesh::read_mesh(&path, &Default::default()).unwrap();
            let humans = read_humans(&root, *id, mesh.face_count()).unwrap();
            let t_read = t.elapsed();
            let t = Clock::start();
            let ev = MeshEvaluator::with_humans(&mesh, &humans);
            let t_prepare = t.elapsed();
            let n = mesh.face_count();
            let t = Clock::start();
            let none = ev.evaluate(&vec![0; n], &humans);
            let t_none = t.elapsed();
            let t = Clock::start();
            let every = ev.evaluate(&(0..n as u32).collect::<Vec<_>>(), &humans);
            let t_every = t.elapsed();
            MeshResult {
                class: class.clone(),
                none,
                every,
                humans: humans.len(),
                t_read,
                t_prepare,
                t_none,
                t_every,
            }
        })
        .collect();
    let wall = wall.elapsed();
    let sum = |f: fn(&MeshResult) -> Duration| results.iter().map(f).sum::<Duration>();
    println!(
        "{} human segmentations; thread CPU time summed over meshes: read {:.2?}, prepare {:.2?}, \
         evaluate None {:.2?}, evaluate Every {:.2?}; wall {:.2?} on {} threads",
        results.iter().map(|r| r.humans).sum::<usize>(),
        sum(|r| r.t_read),
        sum(|r| r.t_prepare),
        sum(|r| r.t_none),
        sum(|r| r.t_every),
        wall,
        rayon::current_num_threads(),
    );
    let reference = [
        ("None", [f64::NAN, 0.255, 0.000, 0.511, 0.655, 0.0, 0.0]),
        ("Every", [0.557, 0.499, 0.998, 0.000, 0.345, 0.0, 0.0]),
    ];
    let mut ok = true;
    println!(
        "{:<10} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7}",
        "", "CD", "HD", "Rm", "Rf", "1-RI", "GCE", "LCE"
    );
    for (name, refs) in reference {
        let per_mesh: Vec<(&str, Scores)> = results
            .iter()
            .map(|r| {
                let s = if name == "None" { r.none } else { r.every };
                (r.class.as_str(), s)
            })
            .collect();
        let agg = Aggregation::BENCHMARK.aggregate(&per_mesh);
        let row = |s: &Scores| {
            let cd = s.cd.map_or("undef".to_string(), |c| format!("{c:.4}"));
            format!(
                "{cd:>7} {:>7.4} {:>7.4} {:>7.4} {:>7.4} {:>7.4} {:>7.4}",
                s.hd, s.rm, s.rf, s.ri, s.gce, s.lce
            )
        };
        println!("{name}:");
        for c in &agg.classes {
            println!("  {:<10} {}", c.class, row(&c.mean));
        }
        println!("  {:<10} {}", "ALL", row(&agg.all));
        let a = agg.all;
        let got = [
            a.cd.unwrap_or(f64::NAN),
            a.hd,
            a.rm,
            a.rf,
            a.ri,
            a.gce,
            a.lce,
        ];
        let names = ["CD", "HD", "Rm", "Rf", "1-RI", "GCE", "LCE"];
        for k in 0..7 {
            let fine = if refs[k].is_nan() {
                got[k].is_nan()
            } else {
                (got[k] - refs[k]).abs() <= 0.002
            };
            if !fine {
                ok = false;
                println!(
                    "  MISMATCH {name} {}: got {:.4}, benchmark {:.3}",
                    names[k], got[k], refs[k]
                );
            }
        }
    }
    println!(
        "{}",
        if ok {
            "all ALL figures within 0.002 of the benchmark"
        } else {
            "MISMATCH"
        }
    );
    if !ok {
        std::process::exit(1);
    }
}
