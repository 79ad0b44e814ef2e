//! Peak heap memory of reading a mesh, analysing it (AutoBFG, refined
//! segmentation, skeleton) and reporting on it, by a counting global
//! allocator, in bytes per vertex beyond the mesh itself
//! (docs/robustness.md#memory). Usage:
//! `cargo run --release -p bfg-mesh --example peak_memory -- MESH`

#[path = "../../../tests/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::{peak_extra as peak, CURRENT};
use std::sync::atomic::Ordering;

fn main() {
    let path = std::env::args().nth(1).expect("usage: peak_memory MESH");
    let path = std::path::Path::new(&path);
    let (mesh, read_peak) = peak(|| bfg_mesh::read_mesh(path, &Default::default()).unwrap());
    let n = mesh.vertex_count();
    let held = CURRENT.load(Ordering::SeqCst);
    let mesh_bytes = 24 * n + 12 * mesh.face_count();
    let per = |b: usize| b as f64 / n as f64;
    println!(
        "{n} vertices, {} faces; the mesh is {mesh_bytes} bytes ({:.1} B/vertex), {held} held after reading",
        mesh.face_count(),
        per(mesh_bytes)
    );
    println!(
        "read:    peak {:.1} B/vertex (the mesh included)",
        per(read_peak)
    );
    let opts = bfg_mesh::analyse::AnalyseOptions::default();
    let (a, analyse_peak) = peak(|| bfg_mesh::analyse::analyse(&mesh, &opts));
    println!(
        "analyse: peak {:.1} B/vertex beyond the mesh",
        per(analyse_peak)
    );
    let (r, report_peak) = peak(|| bfg_mesh::report(&mesh));
    println!(
        "report:  peak {:.1} B/vertex beyond the mesh and the analysis",
        per(report_peak)
    );
    std::hint::black_box((a, r));
}
