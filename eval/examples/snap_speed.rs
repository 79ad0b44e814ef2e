//! Time of the boundary snap (`bfg_mesh::snap`) next to the analysis, on
//! every PSB mesh at its original resolution (one thread, the default
//! options): median and total of each, and the largest snap times, with
//! the Boykov–Kolmogorov max-flow (the default, D73) and with the Dinic
//! (D68); the two must give the same labels (counted when they do not).
//!
//! ```sh
//! cargo run --release -p bfg-eval --example snap_speed
//! ```
use bfg_eval::psb::dataset::Dataset;
use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::snap::{snap_boundaries, MaxFlow, SnapOptions};

fn main() {
    let root = bfg_eval::data::locate_psb(None).expect("PSB data");
    let data = Dataset::open(&root).expect("dataset");
    let opts = AnalyseOptions {
        snap: None,
        ..AnalyseOptions::default()
    };
    let mut rows: Vec<(f64, f64, u32, usize, f64)> = Vec::new();
    let mut differ = 0;
    for e in &data.meshes {
        let mesh = read_mesh(&data.mesh_path(e.id), &ReadOptions::default()).unwrap();
        let a = analyse(&mesh, &opts);
        let labels = a.face_labels(&mesh, Domain::Vertices);
        let t = std::time::Instant::now();
        let s = snap_boundaries(&mesh, &labels, &SnapOptions::default());
        let snap = t.elapsed().as_secs_f64();
        let dinic = SnapOptions {
            solver: MaxFlow::Dinic,
            ..SnapOptions::default()
        };
        let t = std::time::Instant::now();
        let d = snap_boundaries(&mesh, &labels, &dinic);
        let slow = t.elapsed().as_secs_f64();
        differ += usize::from(d != s);
        rows.push((a.seconds, snap, e.id, mesh.face_count(), slow));
    }
    let med = |k: usize| {
        let mut v: Vec<f64> = rows.iter().map(|r| [r.0, r.1, r.4][k]).collect();
        v.sort_by(f64::total_cmp);
        (v[v.len() / 2], v.iter().sum::<f64>())
    };
    let ((ma, sa), (ms, ss), (md, sd)) = (med(0), med(1), med(2));
    println!(
        "{} meshes: analysis median {:.1} ms (sum {sa:.1} s), snap median {:.1} ms (sum {ss:.1} s), with Dinic {:.1} ms (sum {sd:.1} s); labels differ on {differ}",
        rows.len(),
        ma * 1e3,
        ms * 1e3,
        md * 1e3
    );
    rows.sort_by(|x, y| y.4.total_cmp(&x.4));
    for r in rows.iter().take(5) {
        println!(
            "  mesh {} ({} faces): snap {:.0} ms, with Dinic {:.0} ms",
            r.2,
            r.3,
            r.1 * 1e3,
            r.4 * 1e3
        );
    }
}
