//! GraphML reading speed (target ≥ 50 MB/s) and the summary time of the
//! large networks (target ≤ 0.3 s on one core, read excluded).
//!
//! GraphML: a synthetic Gephi-style file written here (a 200 × 200 grid
//! with a label, a double and an int on every node and a weight on every
//! edge), and polblogs.graphml when ../shared/data/networks is present.
//! Summaries: lfr_n100000_mu0.1.edges and email-Enron.txt when present.
//!
//! `cargo bench -p bfg-network --bench graphml`

use std::path::PathBuf;

use bfg_network::{
    labelled_network, read_graphml_bytes, read_network, summarise, write_graphml, SummaryOptions,
};
use criterion::{criterion_group, criterion_main, Criterion, Throughput};

fn synthetic() -> Vec<u8> {
    let k = 200;
    let mut e = Vec::new();
    for i in 0..k {
        for j in 0..k {
            let v = i * k + j;
            if j + 1 < k {
                e.push((v, v + 1));
            }
            if i + 1 < k {
                e.push((v, v + k));
            }
        }
    }
    // The grid as an edge list with weights, read back, labelled by its
    // summary: a GraphML file with string ids, a double on every edge and
    // three ints on every node.
    let text: String = e.iter().map(|(u, v)| format!("{u} {v} 1.5\n")).collect();
    let grid = bfg_network::read_edge_list_str(&text, &Default::default()).unwrap();
    let s = summarise(grid.graph(), &SummaryOptions::default());
    let net = labelled_network(&grid, &s);
    write_graphml(&net).into_bytes()
}

fn data(name: &str) -> Option<PathBuf> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/data/networks")
        .join(name);
    p.is_file().then_some(p)
}

fn bench(c: &mut Criterion) {
    let mut grp = c.benchmark_group("graphml_read");
    let syn = synthetic();
    grp.throughput(Throughput::Bytes(syn.len() as u64));
    grp.bench_function("grid200_attrs", |b| {
        b.iter(|| read_graphml_bytes(&syn).unwrap())
    });
    if let Some(p) = data("polblogs.graphml") {
        let bytes = std::fs::read(p).unwrap();
        grp.throughput(Throughput::Bytes(bytes.len() as u64));
        grp.bench_function("polblogs", |b| {
            b.iter(|| read_graphml_bytes(&bytes).unwrap())
        });
    } else {
        eprintln!("skipped (polblogs): no ../shared/data/networks");
    }
    grp.finish();
    let mut grp = c.benchmark_group("summary");
    grp.sample_size(10);
    for name in [
        "lfr_n100000_mu0.1.edges",
        "email-Enron.txt",
        "luxembourg_osm.mtx",
    ] {
        let Some(p) = data(name) else {
            eprintln!("skipped ({name}): no ../shared/data/networks");
            continue;
        };
        let net = read_network(&p, &Default::default()).unwrap();
        grp.bench_function(name, |b| {
            b.iter(|| summarise(net.graph(), &SummaryOptions::default()))
        });
    }
    grp.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
