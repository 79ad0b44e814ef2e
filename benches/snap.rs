//! Boundary snapping (`bfg_mesh::snap`, docs/segmentation.md#boundary-snapping):
//! the same snap with the push–relabel max-flow (the default, D73) and
//! with the Dinic it replaced (D68), in one run, on the default analysis's
//! face labels of the built-in detailed figure at about 20k vertices (a
//! large PSB mesh) and, when the PSB data is present, on PSB mesh 289 (an
//! Armadillo of 50,418 faces, the slowest snap of the benchmark).
//!
//! `cargo bench --bench snap` (about a minute).

use std::hint::black_box;
use std::time::Duration;

use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
use bfg_mesh::snap::{snap_boundaries, MaxFlow, SnapOptions};
use bfg_mesh::TriMesh;
use criterion::Criterion;

fn case(c: &mut Criterion, name: &str, mesh: &TriMesh) {
    let opts = AnalyseOptions {
        snap: None,
        ..AnalyseOptions::default()
    };
    let labels = analyse(mesh, &opts).face_labels(mesh, Domain::Vertices);
    let mut group = c.benchmark_group(format!("snap/{name}"));
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(3));
    for (solver, id) in [
        (MaxFlow::PushRelabel, "push_relabel"),
        (MaxFlow::Dinic, "dinic"),
    ] {
        let o = SnapOptions {
            solver,
            ..SnapOptions::default()
        };
        group.bench_function(id, |b| {
            b.iter(|| black_box(snap_boundaries(mesh, &labels, &o)))
        });
    }
    group.finish();
}

fn snap(c: &mut Criterion) {
    case(
        c,
        "detailed_figure_20k",
        &bfg_mesh::shapes::detailed_figure(20_000),
    );
    match bfg_eval::data::locate_psb(None) {
        Ok(root) => {
            let path = root.join("off").join("289.off");
            let mesh = bfg_mesh::read::read_mesh(&path, &Default::default()).expect("PSB mesh 289");
            case(c, "psb_289", &mesh);
        }
        Err(e) => eprintln!("snap bench: no PSB data ({e}); the figure only"),
    }
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    snap(&mut c);
    c.final_summary();
}
