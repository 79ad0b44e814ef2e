//! Peak extra memory of AutoBFG, counted by a global allocator (a test binary
//! of its own with one test, so no other test allocates meanwhile). Bytes are
//! deterministic, unlike time, so this is a real assertion.

#[path = "counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::peak_extra;

#[test]
fn auto_bfg_peak_extra_memory_is_at_most_64_bytes_per_vertex() {
    let mesh = bfg_mesh::shapes::figure(200_000);
    let g = mesh.graph();
    let n = mesh.vertex_count();
    let (a, peak) =
        peak_extra(|| bfg::auto_bfg(&g, mesh.positions(), &bfg::SeedOptions::default()));
    let kept = a.bfg.heap_bytes();
    let per_vertex = peak as f64 / n as f64;
    println!(
        "auto_bfg on {n} vertices: peak extra {peak} bytes = {per_vertex:.1} B/vertex; result keeps {:.1} B/vertex",
        kept as f64 / n as f64
    );
    assert!(per_vertex <= 64.0, "{per_vertex:.1} bytes per vertex");
    assert!(a.bfg.kind_counts()[1] >= 5);
}
