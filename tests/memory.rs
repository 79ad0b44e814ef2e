//! Peak extra memory of AutoBFG, counted by a global allocator (a test binary
//! of its own with one test, so no other test allocates meanwhile). Bytes are
//! deterministic, unlike time, so this is a real assertion.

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

#[test]
fn auto_bfg_peak_extra_memory_is_at_most_64_bytes_per_vertex() {
    let mesh = bfg_mesh::shapes::figure(200_000);
    let g = mesh.graph();
    let n = mesh.vertex_count();
    let base = CURRENT.load(Ordering::SeqCst);
    PEAK.store(base, Ordering::SeqCst);
    let a = bfg::auto_bfg(&g, mesh.positions(), &bfg::SeedOptions::default());
    let peak = PEAK.load(Ordering::SeqCst) - base;
    let kept = a.bfg.heap_bytes();
    let per_vertex = peak as f64 / n as f64;
    println!(
        "auto_bfg on {n} vertices: peak extra {peak} bytes = {per_vertex:.1} B/vertex; result keeps {:.1} B/vertex",
        kept as f64 / n as f64
    );
    assert!(per_vertex <= 64.0, "{per_vertex:.1} bytes per vertex");
    assert!(a.bfg.kind_counts()[1] >= 5);
}
