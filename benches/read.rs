//! Reading benchmark: a ~1M-vertex closed mesh (a grid torus) as ASCII OFF,
//! as OBJ and as binary little-endian PLY, read with `bfg_mesh::read`; and the two
//! float parsers side by side (`str::parse::<f64>`, the reader's before,
//! and `fast_float2::parse`, its now) on the OFF's 3M coordinate tokens, so
//! one run shows both (docs/robustness.md#reading-speed).
//!
//! `cargo bench --bench read`; throughput is reported in elements
//! (vertices + faces) per second. Sample size 10 and short measurement times
//! keep the whole run under a minute.

use std::fmt::Write as _;
use std::fs::File;
use std::hint::black_box;
use std::io::BufReader;
use std::path::{Path, PathBuf};
use std::time::Duration;

use bfg_mesh::read::{read_obj, read_off, read_ply};
use bfg_mesh::TriMesh;
use criterion::{criterion_group, criterion_main, Criterion, Throughput};

/// The built-in torus (genus 1) with `n × m` vertices, positions rounded to
/// `f32` so the OFF text and the float PLY hold the same values.
fn torus(n: u32, m: u32) -> TriMesh {
    let (mut positions, triangles) =
        bfg_mesh::shapes::torus(n as usize, m as usize, 3.0, 1.0).into_parts();
    for p in &mut positions {
        *p = p.map(|c| f64::from(c as f32));
    }
    TriMesh::new(positions, triangles).unwrap()
}

fn off_text(mesh: &TriMesh) -> String {
    let mut s = format!(
        "OFF\n{} {} 0\n",
        mesh.positions().len(),
        mesh.triangles().len()
    );
    for p in mesh.positions() {
        writeln!(s, "{} {} {}", p[0], p[1], p[2]).unwrap();
    }
    for t in mesh.triangles() {
        writeln!(s, "3 {} {} {}", t[0], t[1], t[2]).unwrap();
    }
    s
}

fn obj_text(mesh: &TriMesh) -> String {
    let mut s = String::from("# torus\n");
    for p in mesh.positions() {
        writeln!(s, "v {} {} {}", p[0], p[1], p[2]).unwrap();
    }
    for t in mesh.triangles() {
        writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1).unwrap();
    }
    s
}

fn ply_bytes(mesh: &TriMesh) -> Vec<u8> {
    let mut out = format!(
        "ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
        mesh.positions().len(),
        mesh.triangles().len()
    )
    .into_bytes();
    for p in mesh.positions() {
        for c in p {
            out.extend((*c as f32).to_le_bytes());
        }
    }
    for t in mesh.triangles() {
        out.push(3);
        for &i in t {
            out.extend((i as i32).to_le_bytes());
        }
    }
    out
}

fn temp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("bfg-bench-read-{}-{name}", std::process::id()))
}

fn open(path: &Path) -> BufReader<File> {
    BufReader::with_capacity(1 << 16, File::open(path).unwrap())
}

fn bench_read(c: &mut Criterion) {
    let mesh = torus(1000, 1000);
    let elements = (mesh.positions().len() + mesh.triangles().len()) as u64;
    let off = temp("torus.off");
    let ply = temp("torus.ply");
    let obj = temp("torus.obj");
    std::fs::write(&off, off_text(&mesh)).unwrap();
    std::fs::write(&obj, obj_text(&mesh)).unwrap();
    std::fs::write(&ply, ply_bytes(&mesh)).unwrap();
    // The files must read back to the generated mesh.
    assert!(read_off(open(&off)).unwrap() == mesh, "OFF round trip");
    assert!(read_ply(open(&ply)).unwrap() == mesh, "PLY round trip");
    assert!(read_obj(open(&obj)).unwrap() == mesh, "OBJ round trip");

    let mut g = c.benchmark_group("read_1M_vertex_torus");
    g.sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(6))
        .throughput(Throughput::Elements(elements));
    g.bench_function("off_ascii", |b| {
        b.iter(|| black_box(read_off(open(&off)).unwrap()))
    });
    g.bench_function("obj", |b| {
        b.iter(|| black_box(read_obj(open(&obj)).unwrap()))
    });
    g.bench_function("ply_binary_le", |b| {
        b.iter(|| black_box(read_ply(open(&ply)).unwrap()))
    });
    g.finish();
    // Criterion measures wall time, which on a loaded machine includes time
    // spent waiting for a core; also print the CPU time of this thread.
    for (name, read) in [
        (
            "off_ascii",
            &(|| read_off(open(&off)).unwrap()) as &dyn Fn() -> TriMesh,
        ),
        ("obj", &|| read_obj(open(&obj)).unwrap()),
        ("ply_binary_le", &|| read_ply(open(&ply)).unwrap()),
    ] {
        let runs = 5;
        if let Some(t0) = thread_cpu_ns() {
            for _ in 0..runs {
                black_box(read());
            }
            let ns = (thread_cpu_ns().unwrap_or(t0) - t0) as f64 / f64::from(runs);
            println!(
                "{name}: {:.1} ms CPU per read, {:.1} M elements/s of CPU time",
                ns / 1e6,
                elements as f64 / ns * 1e3
            );
        }
    }
    // The float parsers alone, on the coordinate tokens of the OFF text.
    let text = off_text(&mesh);
    let tokens: Vec<&str> = text
        .lines()
        .skip(2)
        .take(mesh.positions().len())
        .flat_map(str::split_ascii_whitespace)
        .collect();
    let mut g = c.benchmark_group("parse_3M_coordinates");
    g.sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(4))
        .throughput(Throughput::Elements(tokens.len() as u64));
    let std_parse = || {
        tokens
            .iter()
            .map(|t| t.parse::<f64>().unwrap())
            .sum::<f64>()
    };
    let fast_parse = || {
        tokens
            .iter()
            .map(|t| fast_float2::parse::<f64, _>(t).unwrap())
            .sum::<f64>()
    };
    assert_eq!(std_parse().to_bits(), fast_parse().to_bits());
    g.bench_function("std_str_parse", |b| b.iter(|| black_box(std_parse())));
    g.bench_function("fast_float2", |b| b.iter(|| black_box(fast_parse())));
    g.finish();
    for (name, parse) in [
        ("std_str_parse", &std_parse as &dyn Fn() -> f64),
        ("fast_float2", &fast_parse),
    ] {
        if let Some(t0) = thread_cpu_ns() {
            black_box(parse());
            let ns = (thread_cpu_ns().unwrap_or(t0) - t0) as f64;
            println!(
                "{name}: {:.1} M tokens/s of CPU time",
                tokens.len() as f64 / ns * 1e3
            );
        }
    }
    std::fs::remove_file(&off).ok();
    std::fs::remove_file(&ply).ok();
    std::fs::remove_file(&obj).ok();
}

/// CPU time of the current thread in nanoseconds (Linux schedstat).
fn thread_cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

criterion_group!(benches, bench_read);
criterion_main!(benches);
