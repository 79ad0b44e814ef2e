//! The alignment of `bfg_mesh::align` on the built-in figure (10k vertices)
//! under a fixed random rigid motion: `Prepared::new` (the per-mesh
//! analysis), `align` on the feature path alone (no surface refinement, no
//! principal-axes candidate), the dissertation's method, and the default
//! (feature hypotheses and a principal-axes pose, surface refinement).
//!
//! `cargo bench --bench align` (about a minute).

use std::hint::black_box;
use std::time::Duration;

use bfg::SplitMix64;
use bfg_mesh::align::{align, transform_mesh, AlignOptions, Prepared, Refinement, Transform};
use criterion::Criterion;

/// A rotation from a random unit quaternion and a random translation.
fn random_rigid(seed: u64) -> Transform {
    let mut r = SplitMix64::new(seed);
    let mut u = || (r.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
    let q = [u(), u(), u(), u()];
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let [w, x, y, z] = q.map(|v| v / n);
    let rot = [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ];
    Transform::from_parts(rot, [u(), u(), u()])
}

fn bench(c: &mut Criterion) {
    let mesh = bfg_mesh::shapes::figure(10_000);
    let moved = transform_mesh(&mesh, &random_rigid(7));
    let default = AlignOptions::default();
    let features = AlignOptions {
        refine: Refinement::None,
        pca_candidates: 0,
        ..AlignOptions::default()
    };
    let literal = AlignOptions::literal();
    let p = Prepared::new(&mesh, &default).expect("prepare");
    let q = Prepared::new(&moved, &default).expect("prepare");
    let mut group = c.benchmark_group("align");
    group
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(4));
    group.bench_function("prepared_new/figure10k", |b| {
        b.iter(|| black_box(Prepared::new(&moved, &default).expect("prepare")))
    });
    group.bench_function("align_features/figure10k", |b| {
        b.iter(|| black_box(align(&p, &q, &features).expect("align")))
    });
    group.bench_function("align_literal/figure10k", |b| {
        b.iter(|| black_box(align(&p, &q, &literal).expect("align")))
    });
    group.bench_function("align_default/figure10k", |b| {
        b.iter(|| black_box(align(&p, &q, &default).expect("align")))
    });
    group.finish();
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    bench(&mut c);
    c.final_summary();
}
