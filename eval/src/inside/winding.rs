//! The generalised winding number as the plain O(F) sum of signed solid
//! angles: the reference every faster answer is checked against.

use bfg::vec3::{cross, dot, norm, sub};
use bfg_mesh::TriMesh;

/// Signed solid angle of triangle `(a, b, c)` seen from the origin, by the
/// Van Oosterom–Strackee formula
/// `tan(Ω/2) = a·(b×c) / (|a||b||c| + (a·b)|c| + (a·c)|b| + (b·c)|a|)`.
/// Positive when the triangle winds counter-clockwise seen from the origin…
/// i.e. when the origin is on the side opposite its right-hand normal.
/// A triangle whose plane contains the origin contributes 0 (its principal
/// value), which also covers the origin lying on it.
pub(super) fn solid_angle(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    let det = dot(a, cross(b, c));
    if det == 0.0 {
        return 0.0;
    }
    let (la, lb, lc) = (norm(a), norm(b), norm(c));
    let den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
    2.0 * det.atan2(den)
}

/// The generalised winding number of `mesh` at `p`: the sum of the signed
/// solid angles of its triangles seen from `p`, divided by 4π (Jacobson et
/// al. 2013), computed exactly (no far-field approximation) by the Van
/// Oosterom–Strackee formula. Cost O(F).
///
/// For a closed, consistently oriented mesh with outward normals
/// (counter-clockwise triangles seen from outside) it is 1 inside, 0 outside
/// (−1 inside if the mesh is oriented inward, k inside k nested shells); for
/// an open or damaged mesh it varies smoothly between, which is the point of
/// the generalisation. The benchmark (docs/benchmark.md#inside-test) counts `p` as inside when it is `≥ 0.5`.
///
/// On the surface itself the triangles whose plane contains `p` contribute
/// 0, which gives the average of the two sides: 1/2 on a flat face of a
/// closed mesh, the interior angle over 2π on an edge, the solid angle over
/// 4π at a vertex (1/8 at a cube corner). Degenerate triangles contribute 0.
/// A mesh without triangles gives 0.
///
/// ```
/// let m = bfg_mesh::shapes::tetrahedron();
/// let w = bfg_eval::inside::winding_number(&m, [0.0, 0.0, 0.0]);
/// assert!((w - 1.0).abs() < 1e-12);
/// assert!(bfg_eval::inside::winding_number(&m, [5.0, 0.0, 0.0]).abs() < 1e-12);
/// ```
pub fn winding_number(mesh: &TriMesh, p: [f64; 3]) -> f64 {
    let sum: f64 = mesh
        .triangles()
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| sub(mesh.positions()[i as usize], p));
            solid_angle(a, b, c)
        })
        .sum();
    sum / (4.0 * std::f64::consts::PI)
}
