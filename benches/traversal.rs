//! AutoBFG against one plain BFS over the same CSR adjacency, in the same run,
//! on the built-in figure at about 10k, 100k and 1M vertices; then the ratios
//! the README quotes (AutoBFG / BFS per size, and 1M / 100k), computed from
//! criterion's own estimates of this run.
//!
//! `cargo bench --bench traversal` (about 2 minutes).

use std::hint::black_box;
use std::time::Duration;

use bfg::{auto_bfg, bfs_levels, topo_bfg, SeedOptions};
use criterion::{BenchmarkId, Criterion, Throughput};

const SIZES: [(usize, &str); 3] = [(10_000, "10k"), (100_000, "100k"), (1_000_000, "1M")];

fn traversal(c: &mut Criterion) {
    let mut group = c.benchmark_group("traversal");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(4));
    for (size, name) in SIZES {
        let mesh = bfg_mesh::shapes::figure(size);
        let g = mesh.graph();
        let seed = [mesh.vertex_count() / 2];
        group.throughput(Throughput::Elements(mesh.vertex_count() as u64));
        group.bench_with_input(BenchmarkId::new("bfs", name), &g, |b, g| {
            b.iter(|| black_box(bfs_levels(g, &seed)))
        });
        group.bench_with_input(BenchmarkId::new("auto_bfg", name), &g, |b, g| {
            b.iter(|| black_box(auto_bfg(g, mesh.positions(), &SeedOptions::default())))
        });
        group.bench_with_input(BenchmarkId::new("topo_bfg", name), &g, |b, g| {
            b.iter(|| black_box(topo_bfg(g, 0, &SeedOptions::default())))
        });
    }
    group.finish();
}

/// Mean time of one benchmark from criterion's estimates of this run.
fn mean_ns(id: &str) -> Option<f64> {
    let dir = std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".into());
    let path = format!("{dir}/criterion/traversal/{id}/new/estimates.json");
    let text = std::fs::read_to_string(path).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    v["mean"]["point_estimate"].as_f64()
}

fn print_ratios() {
    println!("\nratios from this run (mean times):");
    for (_, name) in SIZES {
        if let (Some(b), Some(a), Some(t)) = (
            mean_ns(&format!("bfs/{name}")),
            mean_ns(&format!("auto_bfg/{name}")),
            mean_ns(&format!("topo_bfg/{name}")),
        ) {
            println!(
                "  {name:>4}: bfs {:8.3} ms, auto_bfg {:8.3} ms = {:.2}x bfs, topo_bfg {:8.3} ms = {:.2}x bfs",
                b / 1e6,
                a / 1e6,
                a / b,
                t / 1e6,
                t / b
            );
        }
    }
    if let (Some(a1), Some(a2)) = (mean_ns("auto_bfg/100k"), mean_ns("auto_bfg/1M")) {
        println!("  auto_bfg 1M / 100k = {:.2}x (linear: 10x)", a2 / a1);
    }
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    traversal(&mut c);
    c.final_summary();
    print_ratios();
}
