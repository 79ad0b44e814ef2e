//! Scores the benchmark's trivial segmentations, None (one segment) and Every
//! (a segment per face), on the Princeton segmentation benchmark and compares
//! the `ALL` figures with the benchmark's own (docs/benchmark.md#reference-figures).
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
use bfg_eval::psb::clock::CpuClock;
use bfg_eval::psb::dataset::Dataset;
use rayon::prelude::*;
use std::time::Instant;

struct MeshResult {
    class: String,
    none: Scores,
    every: Scores,
    humans: usize,
    /// CPU seconds of each phase.
    t_read: f64,
    t_prepare: f64,
    t_none: f64,
    t_every: f64,
}

fn main() {
    let Some(root) = bfg_eval::data::psb_or_skip("psb_trivial") else {
        return;
    };
    let data = Dataset::open(&root).unwrap_or_else(|e| panic!("{e}"));
    println!("{} meshes in {}", data.meshes.len(), root.display());
    let wall = Instant::now();
    let results: Vec<MeshResult> = data
        .meshes
        .par_iter()
        .map(|entry| {
            let mut clock = CpuClock::start();
            let mesh = bfg_mesh::read_mesh(&data.mesh_path(entry.id), &Default::default())
                .unwrap_or_else(|e| panic!("{e}"));
            let n = mesh.face_count();
            let humans = data
                .read_humans(entry.id, n)
                .unwrap_or_else(|e| panic!("{e}"));
            let t_read = clock.lap();
            let ev = MeshEvaluator::with_humans(&mesh, &humans);
            let t_prepare = clock.lap();
            let none = ev.evaluate(&vec![0; n], &humans);
            let t_none = clock.lap();
            let every = ev.evaluate(&(0..n as u32).collect::<Vec<_>>(), &humans);
            let t_every = clock.lap();
            MeshResult {
                class: entry.class.clone(),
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
    let sum = |f: fn(&MeshResult) -> f64| results.iter().map(f).sum::<f64>();
    println!(
        "{} human segmentations; thread CPU seconds summed over meshes: read {:.2}, prepare {:.2}, \
         evaluate None {:.2}, evaluate Every {:.2}; wall {:.2?} on {} threads",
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
