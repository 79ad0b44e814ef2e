//! The organic shapes — [`figure`], [`star`], [`double_torus`] — as coarse
//! closed quad meshes (a union of unit cubes, or a thickened planar star),
//! rounded where needed, then smoothed and refined to the vertex budget by
//! [`subdivision_surface`].

use super::quad::{thicken, voxel_surface, QuadMesh};
use super::subdivision::subdivision_surface;
use crate::TriMesh;

/// An articulated figure standing along +z: a torso with a head on a neck,
/// two arms stretched out along ±x and two legs along −z, all with rounded
/// ends. Genus 0, one component, centred on the torso: the origin is the
/// middle of the torso, which is an ellipsoid about 2 × 1.2 × 2.8 units;
/// the arms reach x ≈ ±4.6, the top of the head z ≈ 3.8, the feet z ≈ −5.4.
/// The neck is long enough that, from the torso, the head is an appendage
/// about as long as the limbs: AutoBFG finds five caps at every size.
/// Arms and legs are thin tubes (diameter about 0.4 and 0.55).
///
/// `size` is the vertex budget: the vertex count is about `size` (within 3 %
/// for `size >= 10_000`), and never below 1 434 (the smoothed base shape).
/// `figure(10_000)`, `figure(100_000)` and `figure(1_000_000)` have 10 042,
/// 99 842 and 997 026 vertices. Cost O(size) time and memory; the 1M
/// figure builds in 0.1–0.2 s in release mode (on a busy 2-core machine).
///
/// # Panics
/// When `size` is so large that vertex or face ids overflow `u32` (the
/// faces, about twice the vertices, do so first: about 2·10⁹ vertices).
///
/// ```
/// use bfg_mesh::{report::report, shapes::figure};
/// let m = figure(10_000);
/// assert!((9_800..=10_200).contains(&m.vertex_count()));
/// let r = report(&m);
/// assert!(r.is_closed_manifold());
/// assert_eq!(r.genus, vec![Some(0)]);
/// ```
pub fn figure(size: usize) -> TriMesh {
    let mut cells = Vec::new();
    let mut block = |lo: [i32; 3], hi: [i32; 3]| push_block(&mut cells, lo, hi);
    block([0, 0, 0], [5, 3, 7]); // torso
    block([2, 1, 7], [3, 2, 10]); // neck (long, so the head is an appendage as long as the limbs)
    block([1, 0, 10], [4, 3, 13]); // head
    block([-9, 1, 5], [0, 2, 6]); // right arm (−x)
    block([5, 1, 5], [14, 2, 6]); // left arm (+x)
    block([1, 1, -10], [2, 2, 0]); // right leg
    block([3, 1, -10], [4, 2, 0]); // left leg
    let mut coarse = voxel_surface(&cells);
    coarse.transform(|p| {
        // Round the torso and the head: the vertices on their boxes go to
        // the inscribed ellipsoid (including the rings where limbs attach).
        if let Some(q) = onto_ellipsoids(
            p,
            &[
                ([0.0, 0.0, 0.0], [5.0, 3.0, 7.0]),
                ([1.0, 0.0, 10.0], [4.0, 3.0, 13.0]),
            ],
        ) {
            return q;
        }
        // Narrow the very ends of the limbs so their tips come out round.
        let tip = |end: bool| if end { 0.5 } else { 1.0 };
        if p[2] <= -1.0 {
            // Legs, a bit thicker than the arms.
            let axis = if p[0] < 2.5 { 1.5 } else { 3.5 };
            let f = 1.4 * tip(p[2] == -10.0);
            return [axis + f * (p[0] - axis), 1.5 + f * (p[1] - 1.5), p[2]];
        }
        if p[0] <= -1.0 || p[0] >= 6.0 {
            // Arms.
            let f = tip(p[0] == -9.0 || p[0] == 14.0);
            return [p[0], 1.5 + f * (p[1] - 1.5), 5.5 + f * (p[2] - 5.5)];
        }
        p
    });
    // Centre the torso (cells 0..5 × 0..3 × 0..7) on the origin; scale so
    // the torso is about 2 units wide.
    coarse.transform(|p| [0.4 * (p[0] - 2.5), 0.4 * (p[1] - 1.5), 0.4 * (p[2] - 3.5)]);
    subdivision_surface(coarse, size)
}

/// A flat star in the xy plane: a round hub with `arms` straight arms of
/// equal length (2.5 hub radii) with rounded tips; arm 0 points along
/// `(cos θ, sin θ)` with `θ = π / arms`, the others every `2π / arms`. The
/// thickness (along z) equals the arm width. Genus 0, centred on the origin.
///
/// `arms` is raised to at least 1. `size` is the vertex budget as in
/// [`figure`]: about `size` vertices (within 6 % once `size` is twice the
/// minimum), never below a minimum that grows with `arms` (1 122 for 5
/// arms, 5 858 for 12).
///
/// # Panics
/// As [`figure`], when the vertex or face ids overflow `u32`.
///
/// ```
/// use bfg_mesh::{report::report, shapes::star};
/// let m = star(5, 20_000);
/// assert!((19_000..=21_000).contains(&m.vertex_count()));
/// assert_eq!(report(&m).genus, vec![Some(0)]);
/// ```
pub fn star(arms: usize, size: usize) -> TriMesh {
    let k = arms.max(1);
    let per = if k == 1 { 8 } else { 4 };
    let ring = k * per; // ring points at radius 1
    let tau = std::f64::consts::TAU;
    let mut pos: Vec<[f64; 3]> = vec![[0.0; 3]];
    for j in 0..ring {
        let (s, c) = (tau * j as f64 / ring as f64).sin_cos();
        pos.push([c, s, 0.0]);
    }
    let r = |j: usize| (1 + j % ring) as u32;
    let mut quads = Vec::new();
    for j in (0..ring).step_by(2) {
        quads.push([0, r(j), r(j + 1), r(j + 2)]);
    }
    // Arm i is centred on ring point `per·i + per/2`, two ring edges wide.
    let half = (tau / ring as f64).sin();
    let step = half;
    let rows = (2.5 / step).round().max(1.0) as usize;
    for i in 0..k {
        let mid = per * i + per / 2;
        let (s, c) = (tau * mid as f64 / ring as f64).sin_cos();
        let (d, e) = ([c, s], [-s, c]);
        let mut prev = [r(mid - 1), r(mid), r(mid + 1)];
        for row in 1..=rows {
            let axial = 1.0 + row as f64 * step;
            let next = [-half, 0.0, half].map(|lat| {
                pos.push([axial * d[0] + lat * e[0], axial * d[1] + lat * e[1], 0.0]);
                (pos.len() - 1) as u32
            });
            for m in 0..2 {
                quads.push([prev[m + 1], prev[m], next[m], next[m + 1]]);
            }
            prev = next;
        }
    }
    let coarse = thicken(&QuadMesh { pos, quads }, half);
    subdivision_surface(coarse, size)
}

/// A double torus (genus 2): a flat slab with two holes side by side, like a
/// figure eight, along the x axis, centred on the origin (about 2.8 × 1.2 ×
/// 0.4 units). `size` is the vertex budget as in [`figure`]: about `size`
/// vertices (within 2 % for `size >= 10_000`), never below 262.
///
/// # Panics
/// As [`figure`], when the vertex or face ids overflow `u32`.
///
/// ```
/// use bfg_mesh::{report::report, shapes::double_torus};
/// let r = report(&double_torus(5_000));
/// assert!(r.is_closed_manifold());
/// assert_eq!(r.genus, vec![Some(2)]);
/// ```
pub fn double_torus(size: usize) -> TriMesh {
    let mut cells = Vec::new();
    for x in 0..7 {
        for y in 0..3 {
            if y == 1 && matches!(x, 1 | 2 | 4 | 5) {
                continue;
            }
            cells.push([x, y, 0]);
        }
    }
    let mut coarse = voxel_surface(&cells);
    coarse.transform(|p| [0.4 * (p[0] - 3.5), 0.4 * (p[1] - 1.5), 0.4 * (p[2] - 0.5)]);
    subdivision_surface(coarse, size)
}

/// Appends the unit cells of the box `lo..hi` (half-open in each axis).
pub(super) fn push_block(cells: &mut Vec<[i32; 3]>, lo: [i32; 3], hi: [i32; 3]) {
    for x in lo[0]..hi[0] {
        for y in lo[1]..hi[1] {
            for z in lo[2]..hi[2] {
                cells.push([x, y, z]);
            }
        }
    }
}

/// `p` moved onto the ellipsoid inscribed in the first box `(lo, hi)` that
/// holds it (by [`cube_to_sphere`] in the box's own coordinates), or `None`
/// when no box holds it. Rounds a torso or head built of voxels.
pub(super) fn onto_ellipsoids(p: [f64; 3], boxes: &[([f64; 3], [f64; 3])]) -> Option<[f64; 3]> {
    let &(lo, hi) = boxes
        .iter()
        .find(|(lo, hi)| (0..3).all(|k| lo[k] <= p[k] && p[k] <= hi[k]))?;
    let c: [f64; 3] = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
    let h: [f64; 3] = std::array::from_fn(|k| 0.5 * (hi[k] - lo[k]));
    let q = cube_to_sphere(std::array::from_fn(|k| (p[k] - c[k]) / h[k]));
    Some(std::array::from_fn(|k| c[k] + h[k] * q[k]))
}

/// Maps a point on the surface of the cube `[-1, 1]³` to the unit sphere,
/// spreading the points more evenly than a central projection.
pub(super) fn cube_to_sphere([x, y, z]: [f64; 3]) -> [f64; 3] {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    [
        x * (1.0 - y2 / 2.0 - z2 / 2.0 + y2 * z2 / 3.0).sqrt(),
        y * (1.0 - z2 / 2.0 - x2 / 2.0 + z2 * x2 / 3.0).sqrt(),
        z * (1.0 - x2 / 2.0 - y2 / 2.0 + x2 * y2 / 3.0).sqrt(),
    ]
}

#[cfg(test)]
mod tests {
    use bfg::vec3::dot;

    use super::super::checks::{check, worst_aspect};
    use super::*;

    #[test]
    fn double_torus_is_genus_two() {
        for size in [0, 2_000, 30_000] {
            check(&double_torus(size), 2);
        }
        assert_eq!(double_torus(0).vertex_count(), 262);
    }

    #[test]
    fn star_is_a_sphere() {
        for (arms, size) in [
            (0, 0),
            (1, 3_000),
            (2, 3_000),
            (3, 5_000),
            (5, 10_000),
            (8, 20_000),
        ] {
            let m = star(arms, size);
            check(&m, 0);
            if size >= 5_000 {
                let v = m.vertex_count() as f64;
                assert!((v / size as f64 - 1.0).abs() < 0.06, "{arms} arms: {v}");
            }
        }
        // The tips lie 3.5 hub radii out along the documented directions.
        let m = star(5, 5_000);
        let tau = std::f64::consts::TAU;
        for i in 0..5 {
            let a = tau / 10.0 + tau * i as f64 / 5.0;
            let reach = m
                .positions()
                .iter()
                .map(|p| p[0] * a.cos() + p[1] * a.sin())
                .fold(f64::MIN, f64::max);
            assert!((3.2..3.6).contains(&reach), "arm {i} reaches {reach}");
        }
    }

    #[test]
    fn figure_is_a_sphere_with_good_triangles() {
        let small = figure(0);
        assert_eq!(small.vertex_count(), 1434);
        check(&small, 0);
        let m = figure(10_000);
        check(&m, 0);
        assert!(worst_aspect(&m) < 4.0, "{}", worst_aspect(&m));
        let (lo, hi) = m.bounding_box().unwrap();
        assert!((lo[0] + 4.6).abs() < 0.1 && (hi[0] - 4.6).abs() < 0.1);
        assert!((lo[2] + 5.4).abs() < 0.1 && (hi[2] - 3.76).abs() < 0.1);
    }

    #[test]
    fn figure_vertex_counts_at_documented_sizes() {
        assert_eq!(figure(10_000).vertex_count(), 10_042);
        let m = figure(100_000);
        assert_eq!(m.vertex_count(), 99_842);
        check(&m, 0);
        assert!(worst_aspect(&m) < 4.0, "{}", worst_aspect(&m));
        assert_eq!(figure(1_000_000).vertex_count(), 997_026);
    }

    #[test]
    fn figure_size_is_a_vertex_budget() {
        for size in [10_000, 25_000, 60_000] {
            let v = figure(size).vertex_count() as f64;
            assert!((v / size as f64 - 1.0).abs() < 0.03, "{size}: {v}");
        }
    }

    #[test]
    fn shapes_are_deterministic() {
        assert_eq!(figure(7_000), figure(7_000));
        assert_eq!(star(5, 4_000), star(5, 4_000));
        assert_eq!(double_torus(4_000), double_torus(4_000));
    }

    /// Breadth-first distances in the mesh graph from `seed`.
    fn bfs(m: &TriMesh, seed: usize) -> Vec<u32> {
        let g = m.graph();
        let mut dist = vec![u32::MAX; m.vertex_count()];
        let mut queue = std::collections::VecDeque::from([seed]);
        dist[seed] = 0;
        while let Some(v) = queue.pop_front() {
            for &w in g.neighbors_slice(v) {
                if dist[w as usize] == u32::MAX {
                    dist[w as usize] = dist[v] + 1;
                    queue.push_back(w as usize);
                }
            }
        }
        dist
    }

    #[test]
    fn figure_tips_are_the_far_ends_of_a_bfs_from_the_torso() {
        let m = figure(10_000);
        let g = m.graph();
        // Seed: the vertex nearest the middle of the torso.
        let seed = (0..m.vertex_count())
            .min_by(|&a, &b| {
                dot(m.positions()[a], m.positions()[a])
                    .total_cmp(&dot(m.positions()[b], m.positions()[b]))
            })
            .unwrap();
        let dist = bfs(&m, seed);
        let extreme = |key: &dyn Fn([f64; 3]) -> f64| {
            (0..m.vertex_count())
                .max_by(|&a, &b| key(m.positions()[a]).total_cmp(&key(m.positions()[b])))
                .unwrap()
        };
        let tips = [
            extreme(&|p| -p[0]),                      // right hand
            extreme(&|p| p[0]),                       // left hand
            extreme(&|p| p[2]),                       // top of the head
            extreme(&|p| -p[2] - (p[0] + 0.4).abs()), // right foot
            extreme(&|p| -p[2] - (p[0] - 0.4).abs()), // left foot
        ];
        for &t in &tips {
            // A local maximum of the distance, and far from the seed.
            assert!(g
                .neighbors_slice(t)
                .iter()
                .all(|&w| dist[w as usize] <= dist[t]));
            assert!(dist[t] > 40, "tip {t} at distance {}", dist[t]);
        }
    }
}
