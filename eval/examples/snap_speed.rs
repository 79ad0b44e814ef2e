//! Time of the boundary snap (`bfg_mesh::snap`) next to the analysis, on
//! every PSB mesh at its original resolution (one thread, the default
//! options) with each max-flow ([`MaxFlow`]: push–relabel, Dinic;
//! decisions D68, D73): median and total of each, the meshes where
//! push–relabel's labels differ from the Dinic's, and the largest snap
//! times.
//!
//! ```sh
//! cargo run --release -p bfg-eval --example snap_speed
//! ```
use bfg_eval::psb::dataset::Dataset;
use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::snap::{snap_boundaries, MaxFlow, SnapOptions};

/// The solvers timed; the last is the Dinic, the reference.
const SOLVERS: [(MaxFlow, &str); 2] = [
    (MaxFlow::PushRelabel, "push–relabel"),
    (MaxFlow::Dinic, "Dinic"),
];
const DINIC: usize = SOLVERS.len() - 1;

fn main() {
    let root = bfg_eval::data::locate_psb(None).expect("PSB data");
    let data = Dataset::open(&root).expect("dataset");
    let opts = AnalyseOptions {
        snap: None,
        ..AnalyseOptions::default()
    };
    // Per mesh: analysis seconds, each solver's seconds, id, faces.
    let mut rows: Vec<(f64, [f64; SOLVERS.len()], u32, usize)> = Vec::new();
    let mut differ = [0usize; SOLVERS.len()];
    for e in &data.meshes {
        let mesh = read_mesh(&data.mesh_path(e.id), &ReadOptions::default()).unwrap();
        let a = analyse(&mesh, &opts);
        let labels = a.face_labels(&mesh, Domain::Vertices);
        let mut secs = [0.0; SOLVERS.len()];
        let mut out = Vec::new();
        for (k, &(solver, _)) in SOLVERS.iter().enumerate() {
            let o = SnapOptions {
                solver,
                ..SnapOptions::default()
            };
            let t = std::time::Instant::now();
            out.push(snap_boundaries(&mesh, &labels, &o));
            secs[k] = t.elapsed().as_secs_f64();
        }
        for (d, o) in differ.iter_mut().zip(&out) {
            *d += usize::from(*o != out[DINIC]);
        }
        rows.push((a.seconds, secs, e.id, mesh.face_count()));
    }
    let med = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        (v[v.len() / 2] * 1e3, v.iter().sum::<f64>())
    };
    let (ma, sa) = med(&mut rows.iter().map(|r| r.0).collect());
    println!(
        "{} meshes: analysis median {ma:.1} ms (sum {sa:.1} s)",
        rows.len()
    );
    for (k, (_, name)) in SOLVERS.iter().enumerate() {
        let (m, s) = med(&mut rows.iter().map(|r| r.1[k]).collect());
        if k == DINIC {
            println!("  snap with {name}: median {m:.1} ms (sum {s:.1} s)");
        } else {
            println!(
                "  snap with {name}: median {m:.1} ms (sum {s:.1} s); labels differ from the Dinic's on {} meshes",
                differ[k]
            );
        }
    }
    // The meshes the Dinic took longest on, each solver's time.
    rows.sort_by(|x, y| y.1[DINIC].total_cmp(&x.1[DINIC]));
    for r in rows.iter().take(5) {
        let ms: Vec<String> = r.1.iter().map(|s| format!("{:.0}", s * 1e3)).collect();
        println!("  mesh {} ({} faces): {} ms", r.2, r.3, ms.join(" / "));
    }
}
