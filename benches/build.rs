//! Building the mesh graph (CSR) and the mesh report, the two steps of
//! `bfg segment` whose working memory is largest (docs/robustness.md#memory),
//! on the built-in figure at about 1M vertices.
//!
//! `cargo bench --bench build` (about 30 seconds). To compare two versions,
//! `-- --save-baseline before` on one and `-- --baseline before` on the other.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput};

fn build(c: &mut Criterion) {
    let mut group = c.benchmark_group("build");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(6));
    let mesh = bfg_mesh::shapes::figure(1_000_000);
    group.throughput(Throughput::Elements(mesh.vertex_count() as u64));
    group.bench_function("mesh_graph/1M", |b| b.iter(|| black_box(mesh.graph())));
    group.bench_function("csr_from_graph/1M", |b| {
        let g = mesh.graph();
        // A `Graph` that is not a `Csr`, so `from_graph` does the work.
        struct Plain<'a>(&'a bfg::Csr);
        impl bfg::Graph for Plain<'_> {
            fn vertex_count(&self) -> usize {
                self.0.vertex_count()
            }
            fn neighbors(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
                self.0.neighbors_slice(v).iter().map(|&w| w as usize)
            }
        }
        b.iter(|| black_box(bfg::Csr::from_graph(&Plain(&g))))
    });
    group.bench_function("mesh_report/1M", |b| {
        b.iter(|| black_box(bfg_mesh::report(&mesh)))
    });
    group.finish();
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    build(&mut c);
    c.final_summary();
}
