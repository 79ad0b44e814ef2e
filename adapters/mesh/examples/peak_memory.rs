//! Peak heap memory of reading a mesh, analysing it (AutoBFG, refined
//! segmentation, skeleton) and reporting on it, by a counting global
//! allocator, in bytes per vertex beyond the mesh itself
//! (docs/robustness.md#memory). Usage:
//! `cargo run --release -p bfg-mesh --example peak_memory -- MESH`

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static CURRENT: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = CURRENT.fetch_add(layout.size(), Ordering::SeqCst) + layout.size();
            PEAK.fetch_max(now, Ordering::SeqCst);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        CURRENT.fetch_sub(layout.size(), Ordering::SeqCst);
    }
}

#[global_allocator]
static A: Counting = Counting;

/// Runs `f`, returning its result and the peak bytes above those live
/// before it.
fn peak<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let base = CURRENT.load(Ordering::SeqCst);
    PEAK.store(base, Ordering::SeqCst);
    let r = f();
    (r, PEAK.load(Ordering::SeqCst) - base)
}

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
