//! From a coarse closed quad mesh to a triangle mesh of about the requested
//! vertex count: a few levels of Catmull–Clark, then a grid refinement of
//! every quad whose resolution follows the length of its edges.

use bfg::vec3::{dist2, lerp};
use bfg::UnionFind;

use super::quad::{catmull_clark, QuadEdges, QuadMesh};
use crate::TriMesh;

/// Smooths `coarse` by up to three levels of Catmull–Clark (at least one,
/// more while the result stays within `size` vertices), then refines it to
/// about `size` vertices and triangulates.
pub(super) fn subdivision_surface(coarse: QuadMesh, size: usize) -> TriMesh {
    let mut m = coarse;
    for level in 0..3 {
        // V + E + F vertices after one more level (E = 2F on a closed quad mesh).
        let next = m.pos.len() + 3 * m.quads.len();
        if level > 0 && next > size {
            break;
        }
        m = catmull_clark(&m);
    }
    refine_to(&m, size)
}

/// Cuts every quad of `m` into a grid and triangulates it, choosing the
/// grid so the result has about `target` vertices (never fewer than `m`).
///
/// Edges are grouped into chords (classes of opposite quad sides, which
/// must be cut alike); a chord of mean edge length `l` is cut into
/// `max(1, round(ρ · l))` segments, with the density `ρ` found by bisection.
fn refine_to(m: &QuadMesh, target: usize) -> TriMesh {
    let edges = QuadEdges::new(m, true);
    let ne = edges.ends.len();
    // Chords: each one named by its smallest edge id (the union-find root).
    let mut chords = UnionFind::new(ne);
    for sides in &edges.of_quad {
        for (a, b) in [(sides[0], sides[2]), (sides[1], sides[3])] {
            chords.union(a as usize, b as usize);
        }
    }
    let mut total = vec![0.0f64; ne];
    let mut count = vec![0u32; ne];
    let chord: Vec<u32> = (0..ne).map(|e| chords.find(e) as u32).collect();
    for (e, &(a, b)) in edges.ends.iter().enumerate() {
        total[chord[e] as usize] += dist2(m.pos[a as usize], m.pos[b as usize]).sqrt();
        count[chord[e] as usize] += 1;
    }
    let length: Vec<f64> = (0..ne)
        .map(|e| {
            let c = chord[e] as usize;
            total[c] / f64::from(count[c])
        })
        .collect();
    let cuts = |rho: f64| -> Vec<u32> {
        length
            .iter()
            .map(|&l| (rho * l).round().clamp(1.0, 1e9) as u32)
            .collect()
    };
    let vertices = |cuts: &[u32]| -> u64 {
        let mut v = m.pos.len() as u64;
        v += cuts.iter().map(|&c| u64::from(c) - 1).sum::<u64>();
        for s in &edges.of_quad {
            let (a, b) = (cuts[s[0] as usize], cuts[s[1] as usize]);
            v += u64::from(a - 1) * u64::from(b - 1);
        }
        v
    };
    // Bisection on ρ: V(lo) < target <= V(hi), then the closer of the two.
    let target = target as u64;
    let min_len = length.iter().copied().fold(f64::INFINITY, f64::min);
    let mut lo = 0.0;
    let mut hi = 1.0 / min_len.max(1e-300);
    let mut best = cuts(lo);
    if vertices(&best) < target {
        let mut guard = 0;
        while vertices(&cuts(hi)) < target && guard < 64 {
            lo = hi;
            hi *= 2.0;
            guard += 1;
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if vertices(&cuts(mid)) < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (a, b) = (cuts(lo), cuts(hi));
        let (va, vb) = (vertices(&a), vertices(&b));
        best = if target - va <= vb - target { a } else { b };
    }
    refine(m, &edges, &best)
}

/// The grid refinement itself, for given per-edge cut counts (equal on the
/// opposite sides of every quad).
fn refine(m: &QuadMesh, edges: &QuadEdges, cuts: &[u32]) -> TriMesh {
    let nv = m.pos.len();
    // First interior vertex of each edge, then of each quad.
    let mut next = nv as u64;
    let edge_base: Vec<u64> = cuts
        .iter()
        .map(|&c| {
            let b = next;
            next += u64::from(c - 1);
            b
        })
        .collect();
    let quad_base: Vec<u64> = edges
        .of_quad
        .iter()
        .map(|s| {
            let b = next;
            next += u64::from(cuts[s[0] as usize] - 1) * u64::from(cuts[s[1] as usize] - 1);
            b
        })
        .collect();
    assert!(
        next < u64::from(u32::MAX),
        "shape: {next} vertices do not fit in u32 ids"
    );
    let n_faces: u64 = edges
        .of_quad
        .iter()
        .map(|s| 2 * u64::from(cuts[s[0] as usize]) * u64::from(cuts[s[1] as usize]))
        .sum();
    assert!(
        n_faces <= TriMesh::MAX_FACES as u64,
        "shape: {n_faces} faces do not fit in u32 ids"
    );
    let mut positions = Vec::with_capacity(next as usize);
    positions.extend_from_slice(&m.pos);
    for (e, &(a, b)) in edges.ends.iter().enumerate() {
        let (pa, pb) = (m.pos[a as usize], m.pos[b as usize]);
        let c = f64::from(cuts[e]);
        for k in 1..cuts[e] {
            positions.push(lerp(pa, pb, f64::from(k) / c));
        }
    }
    let mut triangles = Vec::with_capacity(n_faces as usize);
    let mut grid: Vec<u32> = Vec::new();
    for (q, quad) in m.quads.iter().enumerate() {
        let s = edges.of_quad[q];
        let (na, nb) = (cuts[s[0] as usize], cuts[s[1] as usize]);
        let p = quad.map(|v| m.pos[v as usize]);
        // The k-th vertex (0..=n) along edge `e` starting from corner `from`.
        let along = |e: u32, from: u32, k: u32| -> u32 {
            let (lo, hi) = edges.ends[e as usize];
            let n = cuts[e as usize];
            let other = if from == lo { hi } else { lo };
            if k == 0 {
                from
            } else if k == n {
                other
            } else if from == lo {
                (edge_base[e as usize] + u64::from(k - 1)) as u32
            } else {
                (edge_base[e as usize] + u64::from(n - k - 1)) as u32
            }
        };
        grid.clear();
        let w = (na + 1) as usize;
        for j in 0..=nb {
            for i in 0..=na {
                let id = if j == 0 {
                    along(s[0], quad[0], i)
                } else if j == nb {
                    along(s[2], quad[3], i)
                } else if i == 0 {
                    along(s[3], quad[0], j)
                } else if i == na {
                    along(s[1], quad[1], j)
                } else {
                    let id = quad_base[q] + u64::from(j - 1) * u64::from(na - 1) + u64::from(i - 1);
                    debug_assert_eq!(id as usize, positions.len());
                    let (u, v) = (f64::from(i) / f64::from(na), f64::from(j) / f64::from(nb));
                    positions.push(lerp(lerp(p[0], p[1], u), lerp(p[3], p[2], u), v));
                    id as u32
                };
                grid.push(id);
            }
        }
        for j in 0..nb as usize {
            for i in 0..na as usize {
                let a = grid[j * w + i];
                let b = grid[j * w + i + 1];
                let c = grid[(j + 1) * w + i + 1];
                let d = grid[(j + 1) * w + i];
                let pos = |x: u32| positions[x as usize];
                if dist2(pos(a), pos(c)) <= dist2(pos(b), pos(d)) {
                    triangles.push([a, b, c]);
                    triangles.push([a, c, d]);
                } else {
                    triangles.push([a, b, d]);
                    triangles.push([b, c, d]);
                }
            }
        }
    }
    debug_assert_eq!(positions.len() as u64, next);
    TriMesh::from_parts_unchecked(positions, triangles)
}
