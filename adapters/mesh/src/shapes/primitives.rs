//! The shapes built directly: [`tetrahedron`], [`icosphere`] (subdivided
//! icosahedron) and [`torus`] (a parametric grid).

use bfg::vec3::{add, cross, dist2, dot, normalize, sub};

use crate::TriMesh;

/// A regular tetrahedron (4 vertices, 4 faces), the smallest closed mesh.
///
/// ```
/// let m = bfg_mesh::shapes::tetrahedron();
/// assert_eq!((m.vertex_count(), m.face_count()), (4, 4));
/// ```
pub fn tetrahedron() -> TriMesh {
    TriMesh::from_parts_unchecked(
        vec![
            [1.0, 1.0, 1.0],
            [1.0, -1.0, -1.0],
            [-1.0, 1.0, -1.0],
            [-1.0, -1.0, 1.0],
        ],
        vec![[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]],
    )
}

/// The unit icosphere: a regular icosahedron whose faces are split into four
/// `subdivisions` times, new vertices pushed onto the unit sphere.
///
/// `10 · 4^s + 2` vertices and `20 · 4^s` faces for `s = subdivisions`
/// (`s = 0` is the icosahedron; 5 gives 10 242 vertices, 8 gives 655 362).
/// Cost O(F log F) for the final face count F.
///
/// # Panics
/// When `subdivisions > 13` (with 14 the `20 · 4^14` face ids would overflow
/// `u32`, see [`TriMesh::MAX_FACES`]).
///
/// ```
/// let m = bfg_mesh::shapes::icosphere(2);
/// assert_eq!((m.vertex_count(), m.face_count()), (162, 320));
/// ```
pub fn icosphere(subdivisions: u32) -> TriMesh {
    assert!(
        subdivisions <= 13,
        "icosphere: at most 13 subdivisions (the face count must fit in u32)"
    );
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let mut positions = Vec::with_capacity(12);
    for a in [-1.0, 1.0] {
        for b in [-phi, phi] {
            positions.push([0.0, a, b]);
            positions.push([a, b, 0.0]);
            positions.push([b, 0.0, a]);
        }
    }
    // The faces are the triples of mutually adjacent vertices (edge length
    // 2), wound outward.
    let close = |i: usize, j: usize| dist2(positions[i], positions[j]) < 4.5;
    let mut triangles = Vec::with_capacity(20);
    for i in 0..12 {
        for j in i + 1..12 {
            for k in j + 1..12 {
                if close(i, j) && close(j, k) && close(i, k) {
                    let [a, b, c] = [positions[i], positions[j], positions[k]];
                    let n = cross(sub(b, a), sub(c, a));
                    let t = [i as u32, j as u32, k as u32];
                    triangles.push(if dot(n, a) > 0.0 {
                        t
                    } else {
                        [t[0], t[2], t[1]]
                    });
                }
            }
        }
    }
    for p in positions.iter_mut() {
        *p = normalize(*p);
    }
    let mut mesh = TriMesh::from_parts_unchecked(positions, triangles);
    for _ in 0..subdivisions {
        mesh = split_in_four(&mesh);
    }
    mesh
}

/// One 1-to-4 split of every face, midpoints projected to the unit sphere.
fn split_in_four(m: &TriMesh) -> TriMesh {
    let key = |a: u32, b: u32| (u64::from(a.min(b)) << 32) | u64::from(a.max(b));
    let mut keys: Vec<u64> = m
        .triangles()
        .iter()
        .flat_map(|t| [key(t[0], t[1]), key(t[1], t[2]), key(t[2], t[0])])
        .collect();
    keys.sort_unstable();
    keys.dedup();
    let nv = m.positions().len();
    let mut positions = Vec::with_capacity(nv + keys.len());
    positions.extend_from_slice(m.positions());
    positions.extend(keys.iter().map(|&k| {
        let (a, b) = ((k >> 32) as usize, (k & 0xffff_ffff) as usize);
        normalize(add(m.positions()[a], m.positions()[b]))
    }));
    let mid = |a: u32, b: u32| (nv + keys.binary_search(&key(a, b)).expect("edge")) as u32;
    let mut triangles = Vec::with_capacity(4 * m.triangles().len());
    for &[a, b, c] in m.triangles() {
        let (ab, bc, ca) = (mid(a, b), mid(b, c), mid(c, a));
        triangles.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
    }
    TriMesh::from_parts_unchecked(positions, triangles)
}

/// A torus around the z axis: `major` segments around the axis, `minor`
/// around the tube, radii `r_major` (axis to tube centre) and `r_minor`
/// (tube). `major · minor` vertices, twice as many faces, genus 1.
///
/// Segment counts below 3 are raised to 3 (fewer cannot make a simplicial
/// torus). With `r_minor >= r_major` the surface intersects itself in space
/// but is still a valid closed manifold combinatorially. Cost O(major ·
/// minor).
///
/// # Panics
/// When the `2 · major · minor` faces are more than [`TriMesh::MAX_FACES`].
///
/// ```
/// let m = bfg_mesh::shapes::torus(16, 8, 2.0, 0.5);
/// assert_eq!((m.vertex_count(), m.face_count()), (128, 256));
/// let r = bfg_mesh::report::report(&m);
/// assert_eq!(r.genus, vec![Some(1)]);
/// ```
pub fn torus(major: usize, minor: usize, r_major: f64, r_minor: f64) -> TriMesh {
    let (nu, nv) = (major.max(3), minor.max(3));
    assert!(
        nu.checked_mul(2 * nv)
            .is_some_and(|n| n <= TriMesh::MAX_FACES),
        "torus: too many faces for u32 ids"
    );
    let tau = std::f64::consts::TAU;
    let mut positions = Vec::with_capacity(nu * nv);
    for i in 0..nu {
        let (su, cu) = (tau * i as f64 / nu as f64).sin_cos();
        for j in 0..nv {
            let (sv, cv) = (tau * j as f64 / nv as f64).sin_cos();
            let r = r_major + r_minor * cv;
            positions.push([r * cu, r * su, r_minor * sv]);
        }
    }
    let id = |i: usize, j: usize| ((i % nu) * nv + j % nv) as u32;
    let mut triangles = Vec::with_capacity(2 * nu * nv);
    for i in 0..nu {
        for j in 0..nv {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        }
    }
    TriMesh::from_parts_unchecked(positions, triangles)
}

#[cfg(test)]
mod tests {
    use super::super::checks::check;
    use super::*;

    #[test]
    fn tetrahedron_is_closed() {
        check(&tetrahedron(), 0);
    }

    #[test]
    fn icosphere_counts_and_radius() {
        for s in 0..=4 {
            let m = icosphere(s);
            assert_eq!(m.vertex_count(), 10 * 4usize.pow(s) + 2);
            assert_eq!(m.face_count(), 20 * 4usize.pow(s));
            check(&m, 0);
            assert!(m
                .positions()
                .iter()
                .all(|&p| (dot(p, p).sqrt() - 1.0).abs() < 1e-12));
        }
    }

    #[test]
    fn torus_is_genus_one() {
        check(&torus(3, 3, 2.0, 0.5), 1);
        check(&torus(40, 12, 3.0, 1.0), 1);
        // Counts below 3 are raised to 3.
        assert_eq!(torus(1, 2, 2.0, 0.5), torus(3, 3, 2.0, 0.5));
    }
}
