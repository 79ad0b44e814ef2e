//! Peak extra memory of the steps of `bfg segment` after reading — the mesh
//! report, the mesh graph, AutoBFG, the refined segmentation and the
//! skeleton — counted by a global allocator (a test binary of its own with
//! one test, so no other test allocates meanwhile). Bytes are
//! deterministic, unlike time, so these are real assertions; the figures at
//! 10M vertices are in docs/robustness.md#memory.

#[path = "counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::{peak_extra, CURRENT};
use std::sync::atomic::Ordering;

#[test]
fn every_step_after_reading_stays_within_its_bytes_per_vertex() {
    let mesh = bfg_mesh::shapes::figure(200_000);
    let n = mesh.vertex_count();
    let per = |b: usize| b as f64 / n as f64;
    // The mesh is all that is live now; every figure is beyond it: the
    // step's own peak plus what the steps before it keep.
    let base = CURRENT.load(Ordering::SeqCst);
    let step = |name: &str, bound: f64, peak: usize, live_before: usize| {
        let b = per(live_before - base + peak);
        println!("{name} on {n} vertices: peak {b:.1} B/vertex beyond the mesh");
        assert!(
            b <= bound,
            "{name}: {b:.1} bytes per vertex, more than {bound}"
        );
    };
    let live = || CURRENT.load(Ordering::SeqCst);

    let before = live();
    let (report, peak) = peak_extra(|| bfg_mesh::report(&mesh));
    step("mesh report", 88.0, peak, before);
    assert!(report.is_closed_manifold());
    drop(report);

    let before = live();
    let (g, peak) = peak_extra(|| mesh.graph());
    step("mesh graph", 64.0, peak, before);
    let before = live();
    let (a, peak) =
        peak_extra(|| bfg::auto_bfg(&g, mesh.positions(), &bfg::SeedOptions::default()));
    step("AutoBFG (the graph kept)", 64.0, peak, before);
    step("AutoBFG alone", 32.0, peak, base);
    assert!(a.bfg.kind_counts()[1] >= 5);
    let before = live();
    let (seg, peak) = peak_extra(|| bfg::segment(&g, &a.bfg, &bfg::SegmentMethod::refined()));
    step("segmentation (graph and BFG kept)", 64.0, peak, before);
    let before = live();
    let (sk, peak) = peak_extra(|| {
        bfg::Skeleton::new(&a.bfg, mesh.positions(), &bfg::SkeletonOptions::default())
    });
    step("skeleton (graph, BFG and labels kept)", 64.0, peak, before);
    std::hint::black_box((seg, sk));
}
