//! Time of the boundary snap alone (`bfg_mesh::snap::snap_boundaries`,
//! default options, one thread) on the 38 timing meshes (every tenth PSB
//! mesh in order of id, from the first: 1, 11, …, 391): each mesh's default face labels are computed
//! once, then the snap is run `R` times (first argument, default 5) and
//! the fastest run kept. Prints the median and the sum over the meshes, and
//! an FNV-1a hash of every mesh's snapped labels, so two builds can be
//! checked for identical output and timed alternately on a loaded machine.
//!
//! ```sh
//! cargo run --release -p bfg-eval --example snap_time -- 5
//! ```
use bfg_eval::psb::dataset::Dataset;
use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::snap::{snap_boundaries, SnapOptions};

fn main() {
    let reps: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().expect("repetitions: a positive integer"))
        .unwrap_or(5)
        .max(1);
    let root = bfg_eval::data::locate_psb(None).expect("PSB data");
    let opts = AnalyseOptions {
        snap: None,
        ..AnalyseOptions::default()
    };
    let snap = SnapOptions::default();
    let mut secs = Vec::new();
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    let data = Dataset::open(&root).expect("PSB dataset");
    for e in data.meshes.iter().step_by(10) {
        let mesh = read_mesh(&data.mesh_path(e.id), &ReadOptions::default()).expect("PSB mesh");
        let labels = analyse(&mesh, &opts).face_labels(&mesh, Domain::Vertices);
        let mut best = f64::INFINITY;
        let mut out = Vec::new();
        for _ in 0..reps {
            let t = std::time::Instant::now();
            out = snap_boundaries(&mesh, &labels, &snap);
            best = best.min(t.elapsed().as_secs_f64());
        }
        for l in out {
            for byte in l.to_le_bytes() {
                hash = (hash ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
            }
        }
        secs.push(best);
    }
    let sum: f64 = secs.iter().sum();
    secs.sort_by(f64::total_cmp);
    println!(
        "{} meshes, fastest of {reps}: snap median {:.2} ms, sum {:.1} ms; labels hash {hash:016x}",
        secs.len(),
        secs[secs.len() / 2] * 1e3,
        sum * 1e3
    );
}
