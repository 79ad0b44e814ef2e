//! Peak memory of `bfg segment`'s steps on one mesh, step by step
//! (docs/robustness.md#memory): reading, the mesh report, the mesh graph,
//! AutoBFG, the refined segmentation, the skeleton and writing the outputs
//! (to a sink), in the order the command runs them. For each step it
//! prints, in bytes per vertex, the peak of live heap bytes (a counting
//! global allocator) beyond the mesh, and the peak resident set of the
//! process (Linux `VmHWM`, reset before each step through
//! `/proc/self/clear_refs`) beyond the mesh. Usage:
//! `cargo run --release -p bfg-mesh --example peak_memory -- MESH`

#[path = "../../../tests/counting_alloc.rs"]
mod counting_alloc;
use bfg_mesh::write::{self, Labels, PlyOptions};
use counting_alloc::{peak_extra, CURRENT};
use std::sync::atomic::Ordering;

/// A `kB` field of `/proc/self/status`, in bytes (0 where there is none).
fn status_bytes(field: &str) -> usize {
    let s = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    s.lines()
        .find_map(|l| l.strip_prefix(field))
        .and_then(|rest| {
            rest.trim()
                .trim_end_matches("kB")
                .trim()
                .parse::<usize>()
                .ok()
        })
        .map_or(0, |kb| kb * 1024)
}

/// Resets the peak resident set (`VmHWM`) to the current one.
fn reset_hwm() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

struct Step {
    n: f64,
    mesh_bytes: usize,
    /// Largest peak resident set of the steps so far, bytes.
    max_rss: std::cell::Cell<usize>,
}

impl Step {
    /// Runs `f`, printing its peak heap beyond the mesh (`live` includes
    /// the mesh and what earlier steps keep) and its peak resident set.
    fn run<T>(&self, name: &str, f: impl FnOnce() -> T) -> T {
        reset_hwm();
        let before = CURRENT.load(Ordering::SeqCst);
        let (r, extra) = peak_extra(f);
        let heap = (before + extra).saturating_sub(self.mesh_bytes);
        let hwm = status_bytes("VmHWM:");
        self.max_rss.set(self.max_rss.get().max(hwm));
        let rss = hwm.saturating_sub(self.mesh_bytes);
        let kept = CURRENT
            .load(Ordering::SeqCst)
            .saturating_sub(self.mesh_bytes);
        println!(
            "| {name} | {:.1} | {:.1} | {:.1} |",
            heap as f64 / self.n,
            rss as f64 / self.n,
            kept as f64 / self.n
        );
        r
    }
}

fn main() {
    let path = std::env::args().nth(1).expect("usage: peak_memory MESH");
    let path = std::path::Path::new(&path);
    reset_hwm();
    let (mesh, read_peak) = peak_extra(|| bfg_mesh::read_mesh(path, &Default::default()).unwrap());
    let read_rss = status_bytes("VmHWM:");
    let n = mesh.vertex_count();
    let mesh_bytes = 24 * n + 12 * mesh.face_count();
    let per = |b: usize| b as f64 / n as f64;
    println!(
        "{n} vertices, {} faces; the mesh is {mesh_bytes} bytes ({:.1} B/vertex)\n",
        mesh.face_count(),
        per(mesh_bytes)
    );
    println!("Bytes per vertex beyond the mesh (48 B/vertex) itself:\n");
    println!("| step | peak heap | peak resident | heap kept after |");
    println!("|---|---|---|---|");
    let beyond = |b: usize| per(b.saturating_sub(mesh_bytes));
    println!(
        "| read | {:.1} | {:.1} | {:.1} |",
        beyond(read_peak),
        beyond(read_rss),
        beyond(CURRENT.load(Ordering::SeqCst))
    );
    let step = Step {
        n: n as f64,
        mesh_bytes,
        max_rss: std::cell::Cell::new(read_rss),
    };
    // The order of `bfg segment` (cli/src/main.rs, segment_one) and of
    // `analyse` (adapters/mesh/src/analyse.rs).
    let report = step.run("mesh report", || bfg_mesh::report(&mesh));
    let opts = bfg_mesh::analyse::AnalyseOptions::default();
    let graph = step.run("mesh graph (CSR)", || mesh.graph());
    let analysis = step.run("AutoBFG", || {
        bfg::auto_bfg(&graph, mesh.positions(), &opts.seeding)
    });
    let seg = step.run("refined segmentation", || {
        bfg::segment(&graph, &analysis.bfg, &opts.segment)
    });
    let skeleton = step.run("skeleton", || {
        bfg::Skeleton::new(&analysis.bfg, mesh.positions(), &opts.skeleton)
    });
    drop(graph);
    step.run("writing (PLY, labels)", || {
        let labels = Labels::PerVertex(&seg.labels);
        write::write_ply_with(std::io::sink(), &mesh, labels, PlyOptions::default()).unwrap();
        write::write_seg(std::io::sink(), &seg.labels).unwrap();
    });
    let max_rss = step.max_rss.get();
    println!(
        "\nwhole run: peak resident {:.1} B/vertex beyond the mesh ({} kB)",
        beyond(max_rss),
        max_rss / 1024
    );
    std::hint::black_box((report, analysis, seg, skeleton));
}
