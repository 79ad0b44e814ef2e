//! Survey of ¼-faces simplifiers on the 380 PSB meshes (issue 13,
//! docs/segmentation.md#resampling): for each simplifier named on the
//! command line, how many copies stay closed manifolds of the original's
//! genus, faces reached against the target, the coefficient of variation of
//! the edge lengths (before → after), the mean distance from each original
//! face centroid to the nearest copy face centroid relative to the bounding
//! box diagonal, and the wall time.
//!
//! ```sh
//! cargo run --release -p bfg-eval --example coarse_survey -- uniform meshopt meshopt:regularize
//! ```
//! Names: `uniform` ([`simplify_uniform`] with its defaults; `uniform:turn=45,quadric`
//! sets the normal-turn limit and the quadric placement), `meshopt`
//! (the plain [`simplify`]), `meshopt:FLAG+FLAG` with flags `lockborder`,
//! `regularize`, `regularizelight`, `prune`, `permissive`, `none`, and an
//! optional relative error bound after `@` (`meshopt:lockborder@0.01`).

use bfg_eval::psb::dataset::Dataset;
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::report::report;
use bfg_mesh::resample::{nearest_faces, simplify, simplify_uniform, Placement, UniformOptions};
use bfg_mesh::TriMesh;
use meshopt::SimplifyOptions as O;
use rayon::prelude::*;

fn meshopt_with(mesh: &TriMesh, target: usize, flags: O, error: f32) -> TriMesh {
    let points: Vec<[f32; 3]> = mesh
        .positions()
        .iter()
        .map(|p| p.map(|c| c as f32))
        .collect();
    let indices: Vec<u32> = mesh.triangles().iter().flatten().copied().collect();
    let out = meshopt::simplify_decoder(&indices, &points, 3 * target, error, flags, None);
    let mut map = vec![u32::MAX; mesh.vertex_count()];
    let mut positions = Vec::new();
    for &v in &out {
        if map[v as usize] == u32::MAX {
            map[v as usize] = positions.len() as u32;
            positions.push(mesh.positions()[v as usize]);
        }
    }
    let tris = out
        .chunks_exact(3)
        .map(|t| [map[t[0] as usize], map[t[1] as usize], map[t[2] as usize]])
        .collect();
    TriMesh::new(positions, tris).unwrap()
}

fn parse_flags(s: &str) -> O {
    let mut o = O::None;
    for f in s.split('+') {
        o |= match f {
            "lockborder" => O::LockBorder,
            "regularize" => O::Regularize,
            "regularizelight" => O::RegularizeLight,
            "prune" => O::Prune,
            "permissive" => O::Permissive,
            "none" => O::None,
            _ => panic!("unknown flag {f}"),
        };
    }
    o
}

/// `uniform` options from `:turn=DEG,quadric` (either part optional).
fn uniform_opts(spec: &str) -> UniformOptions {
    let mut o = UniformOptions::default();
    for part in spec
        .trim_start_matches(':')
        .split(',')
        .filter(|p| !p.is_empty())
    {
        if part == "quadric" {
            o.placement = Placement::Quadric;
        } else if let Some(d) = part.strip_prefix("turn=") {
            o.max_normal_turn_degrees = d.parse().expect("degrees");
        } else {
            panic!("unknown uniform option {part}");
        }
    }
    o
}

/// Coefficient of variation (σ / mean) of the mesh's distinct edge lengths.
fn edge_cv(m: &TriMesh) -> f64 {
    let mut e: Vec<(u32, u32)> = m
        .triangles()
        .iter()
        .flat_map(|t| (0..3).map(move |k| (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]))))
        .filter(|(a, b)| a != b)
        .collect();
    e.sort_unstable();
    e.dedup();
    let p = m.positions();
    let l: Vec<f64> = e
        .iter()
        .map(|&(a, b)| {
            let (x, y) = (p[a as usize], p[b as usize]);
            ((x[0] - y[0]).powi(2) + (x[1] - y[1]).powi(2) + (x[2] - y[2]).powi(2)).sqrt()
        })
        .collect();
    let n = l.len().max(1) as f64;
    let mean = l.iter().sum::<f64>() / n;
    let var = l.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
    var.sqrt() / mean
}

fn centroid_distance(orig: &TriMesh, copy: &TriMesh) -> f64 {
    let near = nearest_faces(copy, orig);
    let (a, b) = (orig.face_centroids(), copy.face_centroids());
    let d: f64 = near
        .iter()
        .enumerate()
        .map(|(f, &g)| {
            let (x, y) = (a[f], b[g as usize]);
            ((x[0] - y[0]).powi(2) + (x[1] - y[1]).powi(2) + (x[2] - y[2]).powi(2)).sqrt()
        })
        .sum();
    d / near.len() as f64 / orig.bounding_box_diagonal()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let root = bfg_eval::data::locate_psb(None).expect("PSB data");
    let data = Dataset::open(&root).expect("dataset");
    let meshes: Vec<(TriMesh, bool, Vec<Option<u32>>, f64)> = data
        .meshes
        .par_iter()
        .map(|e| {
            let m = read_mesh(&data.mesh_path(e.id), &ReadOptions::default()).unwrap();
            let r = report(&m);
            let cv = edge_cv(&m);
            (m, r.is_closed_manifold(), r.genus, cv)
        })
        .collect();
    let closed = meshes.iter().filter(|m| m.1).count();
    println!(
        "{} meshes, {closed} closed manifolds; edge-length CV of the originals: mean {:.3}",
        meshes.len(),
        meshes.iter().map(|m| m.3).sum::<f64>() / meshes.len() as f64
    );
    println!("simplifier | kept (closed manifold, same genus) | of the closed originals | faces/target median [min, max] | edge CV mean | centroid dist / diag mean | max | simplifier seconds: sum, median ms per mesh | wall seconds");
    for name in std::env::args().skip(1) {
        let t = std::time::Instant::now();
        let rows: Vec<(bool, bool, f64, f64, f64, f64)> = meshes
            .par_iter()
            .map(|(m, closed, genus, _)| {
                let target = m.face_count() / 4;
                let clock = std::time::Instant::now();
                let s = if let Some(spec) = name.strip_prefix("uniform") {
                    simplify_uniform(m, target, &uniform_opts(spec)).mesh
                } else if name == "meshopt" {
                    simplify(m, target)
                } else if let Some(f) = name.strip_prefix("meshopt:") {
                    let (f, err) = match f.split_once('@') {
                        Some((f, e)) => (f, e.parse().expect("error bound")),
                        None => (f, f32::MAX),
                    };
                    meshopt_with(m, target, parse_flags(f), err)
                } else {
                    panic!("unknown simplifier {name}")
                };
                let secs = clock.elapsed().as_secs_f64();
                let r = report(&s);
                let kept = r.is_closed_manifold() && &r.genus == genus;
                (
                    kept,
                    kept && *closed,
                    s.face_count() as f64 / target as f64,
                    edge_cv(&s),
                    centroid_distance(m, &s),
                    secs,
                )
            })
            .collect();
        let secs = t.elapsed().as_secs_f64();
        let n = rows.len() as f64;
        let ratio: Vec<f64> = rows.iter().map(|r| r.2).collect();
        println!(
            "{name} | {} | {} of {closed} | {:.3} [{:.3}, {:.3}] | {:.3} | {:.5} | {:.5} | {:.2}, {:.1} | {secs:.1}",
            rows.iter().filter(|r| r.0).count(),
            rows.iter().filter(|r| r.1).count(),
            median(ratio.clone()),
            ratio.iter().copied().fold(f64::INFINITY, f64::min),
            ratio.iter().copied().fold(0.0, f64::max),
            rows.iter().map(|r| r.3).sum::<f64>() / n,
            rows.iter().map(|r| r.4).sum::<f64>() / n,
            rows.iter().map(|r| r.4).fold(0.0, f64::max),
            rows.iter().map(|r| r.5).sum::<f64>(),
            1e3 * median(rows.iter().map(|r| r.5).collect()),
        );
    }
}
