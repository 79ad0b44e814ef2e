//! The ¼-copy diagnosis's floor columns (D80): segmentations as coarse as
//! the geometry or the BFS metric itself — four slabs of the bounding box,
//! five bands of BFS level or of geodesic distance — and the edge-length
//! spread, which bound how much of the ¼ difference any BFG segmentation
//! could avoid.

use bfg::{Bfg, Csr};
use bfg_mesh::write::face_labels_from_vertex_labels;
use bfg_mesh::TriMesh;

use crate::prepare::{back, Res};

/// `FLOOR`: face labels by four equal slabs along the longest side of the
/// original's bounding box (`lo`, `hi` its corners), read at face centroids.
pub fn slabs(m: &TriMesh, lo: [f64; 3], hi: [f64; 3]) -> Vec<u32> {
    let k = (0..3)
        .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
        .unwrap();
    m.face_centroids()
        .iter()
        .map(|c| (((c[k] - lo[k]) / (hi[k] - lo[k]) * 4.0).floor() as i64).clamp(0, 3) as u32)
        .collect()
}

/// `band`: face labels by five equal bands of BFS level (of the BFS depth)
/// from the vertex nearest `centre`, and that vertex's position.
pub fn bands(r: &Res, centre: [f64; 3]) -> (Vec<u32>, [f64; 3]) {
    bands_by(r, centre, false)
}

/// [`bands`] by BFS level (`geodesic` false) or Dijkstra distance.
pub fn bands_by(r: &Res, centre: [f64; 3], geodesic: bool) -> (Vec<u32>, [f64; 3]) {
    let p = r.mesh.positions();
    let d = |v: usize| (0..3).map(|k| (p[v][k] - centre[k]).powi(2)).sum::<f64>();
    let s = (0..p.len())
        .min_by(|&a, &b| d(a).total_cmp(&d(b)).then(a.cmp(&b)))
        .unwrap();
    let dist: Vec<f64> = if geodesic {
        dijkstra(&r.graph, s, p)
    } else {
        let b = Bfg::new(&r.graph, &[s]).unwrap();
        b.levels()
            .iter()
            .map(|&l| {
                if l == u32::MAX {
                    f64::INFINITY
                } else {
                    l as f64 + 0.5
                }
            })
            .collect()
    };
    let far = dist
        .iter()
        .copied()
        .filter(|d| d.is_finite())
        .fold(0.0, f64::max);
    let far = if geodesic { far } else { far + 0.5 };
    let vl: Vec<u32> = dist
        .iter()
        .map(|&d| {
            if d.is_finite() {
                ((d * 5.0 / far) as u32).min(4)
            } else {
                5
            }
        })
        .collect();
    (back(r, face_labels_from_vertex_labels(&r.mesh, &vl)), p[s])
}

/// `cv`: standard deviation over mean of the graph's edge lengths.
pub fn edge_cv(r: &Res) -> f64 {
    let p = r.input.positions();
    let g = r.input.graph();
    let (mut n, mut s, mut s2) = (0.0, 0.0, 0.0);
    for u in 0..p.len() {
        for &v in g.neighbors_slice(u) {
            if (v as usize) > u {
                let l = (0..3)
                    .map(|k| (p[u][k] - p[v as usize][k]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                n += 1.0;
                s += l;
                s2 += l * l;
            }
        }
    }
    let m = s / n;
    (s2 / n - m * m).max(0.0).sqrt() / m
}

/// Dijkstra distance from `s` with Euclidean edge lengths (`gband`).
fn dijkstra(g: &Csr, s: usize, p: &[[f64; 3]]) -> Vec<f64> {
    use std::cmp::Reverse;
    let mut d = vec![f64::INFINITY; p.len()];
    let mut h = std::collections::BinaryHeap::new();
    d[s] = 0.0;
    h.push(Reverse((0u64, s as u32)));
    while let Some(Reverse((b, u))) = h.pop() {
        let u = u as usize;
        if f64::from_bits(b) > d[u] {
            continue;
        }
        for &v in g.neighbors_slice(u) {
            let v = v as usize;
            let l = (0..3)
                .map(|k| (p[u][k] - p[v][k]).powi(2))
                .sum::<f64>()
                .sqrt();
            if d[u] + l < d[v] {
                d[v] = d[u] + l;
                h.push(Reverse((d[v].to_bits(), v as u32)));
            }
        }
    }
    d
}

/// The axis-aligned bounding box of `m`: its lowest and highest corners.
pub fn bbox(m: &TriMesh) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in m.positions() {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}
