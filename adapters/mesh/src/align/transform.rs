//! Similarity transforms `x ↦ s R x + t` as 4×4 row-major matrices, and
//! moving a mesh by one.

use crate::TriMesh;

use super::error::AlignError;

/// A similarity transform `x ↦ s R x + t`, kept as a 4×4 row-major
/// homogeneous matrix `[[sR, t], [0, 0, 0, 1]]`.
///
/// The alignment functions only build rotations (`s = 1`, `det R = +1`)
/// unless [`crate::align::AlignOptions::scale`] asks for a uniform scale.
/// The type itself does not check that the upper-left block is a scaled
/// rotation: [`Transform::apply`], [`Transform::compose`] and
/// [`Transform::inverse`] work for any affine matrix.
///
/// ```
/// use bfg_mesh::align::Transform;
/// let t = Transform::from_parts([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]], [1.0, 2.0, 3.0]);
/// assert_eq!(t.apply([1.0, 0.0, 0.0]), [1.0, 3.0, 3.0]);
/// let back = t.compose(&t.inverse());
/// assert!(back.max_abs_difference(&Transform::identity()) < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform(pub [[f64; 4]; 4]);

impl Default for Transform {
    fn default() -> Self {
        Transform::identity()
    }
}

impl Transform {
    /// The identity. O(1).
    pub fn identity() -> Transform {
        let mut m = [[0.0; 4]; 4];
        for (i, row) in m.iter_mut().enumerate() {
            row[i] = 1.0;
        }
        Transform(m)
    }

    /// `x ↦ L x + t` for a 3×3 row-major linear part `L` (a rotation, or a
    /// scaled rotation) and a translation `t`. O(1).
    pub fn from_parts(linear: [[f64; 3]; 3], translation: [f64; 3]) -> Transform {
        let mut m = Transform::identity().0;
        for i in 0..3 {
            m[i][..3].copy_from_slice(&linear[i]);
            m[i][3] = translation[i];
        }
        Transform(m)
    }

    /// A pure translation. O(1).
    pub fn translation(t: [f64; 3]) -> Transform {
        Transform::from_parts([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], t)
    }

    /// The transform of 16 numbers in row-major order (the inverse of
    /// [`Transform::row_major`]). O(1).
    pub fn from_row_major(v: [f64; 16]) -> Transform {
        let mut m = [[0.0; 4]; 4];
        for i in 0..4 {
            m[i].copy_from_slice(&v[4 * i..4 * i + 4]);
        }
        Transform(m)
    }

    /// The upper-left 3×3 block `s R`, row-major. O(1).
    pub fn linear(&self) -> [[f64; 3]; 3] {
        let m = &self.0;
        [0, 1, 2].map(|i| [m[i][0], m[i][1], m[i][2]])
    }

    /// The translation column `t`. O(1).
    pub fn translation_part(&self) -> [f64; 3] {
        [self.0[0][3], self.0[1][3], self.0[2][3]]
    }

    /// The uniform scale `s`, as the cube root of the determinant of the
    /// linear part (1 for a rotation; negative for a reflection). O(1).
    pub fn scale(&self) -> f64 {
        det3(&self.linear()).cbrt()
    }

    /// `s R p + t`. O(1).
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let m = &self.0;
        [0, 1, 2].map(|i| m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3])
    }

    /// `s R v`: the linear part only, for directions and normals of a
    /// rotation. O(1).
    pub fn apply_vector(&self, v: [f64; 3]) -> [f64; 3] {
        let m = &self.0;
        [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
    }

    /// First `self`, then `then`: the matrix product `then · self`, so that
    /// `a.compose(&b).apply(p) == b.apply(a.apply(p))` up to rounding. O(1).
    pub fn compose(&self, then: &Transform) -> Transform {
        let (a, b) = (&then.0, &self.0);
        let mut m = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                m[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        Transform(m)
    }

    /// The inverse transform, from the cofactors of the 3×3 block (so it is
    /// exact up to rounding for any invertible affine map). A singular
    /// linear part (scale 0) gives non-finite entries. O(1).
    pub fn inverse(&self) -> Transform {
        let l = self.linear();
        let d = det3(&l);
        let mut inv = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                // inv[i][j] = cofactor(j, i) / det.
                let (r0, r1) = ((j + 1) % 3, (j + 2) % 3);
                let (c0, c1) = ((i + 1) % 3, (i + 2) % 3);
                inv[i][j] = (l[r0][c0] * l[r1][c1] - l[r0][c1] * l[r1][c0]) / d;
            }
        }
        let t = self.translation_part();
        let ti = [0, 1, 2].map(|i| -(inv[i][0] * t[0] + inv[i][1] * t[1] + inv[i][2] * t[2]));
        Transform::from_parts(inv, ti)
    }

    /// The 16 entries row by row: `[m00, m01, m02, m03, m10, …, m33]`. O(1).
    pub fn row_major(&self) -> [f64; 16] {
        let mut v = [0.0; 16];
        for i in 0..4 {
            v[4 * i..4 * i + 4].copy_from_slice(&self.0[i]);
        }
        v
    }

    /// Largest absolute difference between corresponding entries (NaN if
    /// either has a NaN entry). O(1).
    pub fn max_abs_difference(&self, other: &Transform) -> f64 {
        let (a, b) = (self.row_major(), other.row_major());
        let mut m: f64 = 0.0;
        for k in 0..16 {
            let d = (a[k] - b[k]).abs();
            if d.is_nan() {
                return f64::NAN;
            }
            m = m.max(d);
        }
        m
    }

    /// Whether all 16 entries are finite. O(1).
    pub fn is_finite(&self) -> bool {
        self.row_major().iter().all(|x| x.is_finite())
    }
}

/// Determinant of a 3×3 matrix.
pub(crate) fn det3(l: &[[f64; 3]; 3]) -> f64 {
    l[0][0] * (l[1][1] * l[2][2] - l[1][2] * l[2][1])
        - l[0][1] * (l[1][0] * l[2][2] - l[1][2] * l[2][0])
        + l[0][2] * (l[1][0] * l[2][1] - l[1][1] * l[2][0])
}

/// `mesh` with every vertex moved by `t`, same triangles.
///
/// # Errors
/// [`AlignError::NonFinite`] when a moved coordinate is NaN or infinite (a
/// non-finite transform, or overflow), since a [`TriMesh`] holds finite
/// coordinates only. Cost O(V + F).
///
/// ```
/// use bfg_mesh::align::{try_transform_mesh, Transform};
/// let m = bfg_mesh::shapes::tetrahedron();
/// let moved = try_transform_mesh(&m, &Transform::translation([1.0, 0.0, 0.0])).unwrap();
/// assert_eq!(moved.positions()[0][0], m.positions()[0][0] + 1.0);
/// let nan = Transform::translation([f64::NAN, 0.0, 0.0]);
/// assert!(try_transform_mesh(&m, &nan).is_err());
/// ```
pub fn try_transform_mesh(mesh: &TriMesh, t: &Transform) -> Result<TriMesh, AlignError> {
    let positions: Vec<[f64; 3]> = mesh.positions().iter().map(|&p| t.apply(p)).collect();
    TriMesh::new(positions, mesh.triangles().to_vec()).map_err(|_| AlignError::NonFinite)
}

/// `mesh` with every vertex moved by `t` (source coordinates → target
/// coordinates for an [`crate::align::Alignment::transform`]), same
/// triangles in the same order. Cost O(V + F).
///
/// A transform that would produce a non-finite coordinate (a NaN entry, or
/// overflow) cannot give a valid [`TriMesh`]; then the mesh is returned
/// unchanged. Use [`try_transform_mesh`] to be told.
///
/// ```
/// use bfg_mesh::align::{transform_mesh, Transform};
/// let m = bfg_mesh::shapes::tetrahedron();
/// let r = Transform::from_parts([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]], [0.0; 3]);
/// let moved = transform_mesh(&m, &r);
/// let p = m.positions()[1];
/// assert_eq!(moved.positions()[1], [-p[1], p[0], p[2]]);
/// assert_eq!(moved.triangles(), m.triangles());
/// ```
pub fn transform_mesh(mesh: &TriMesh, t: &Transform) -> TriMesh {
    try_transform_mesh(mesh, t).unwrap_or_else(|_| mesh.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    const QUARTER_Z: [[f64; 3]; 3] = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    const QUARTER_X: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];

    #[test]
    fn compose_applies_self_first() {
        let a = Transform::from_parts(QUARTER_Z, [1.0, 0.0, 0.0]);
        let b = Transform::from_parts(QUARTER_X, [0.0, 0.0, 2.0]);
        let p = [1.0, 2.0, 3.0];
        // a: (1,2,3) → (−2,1,3) + (1,0,0) = (−1,1,3); b: (−1,−3,1) + (0,0,2) = (−1,−3,3).
        assert_eq!(a.apply(p), [-1.0, 1.0, 3.0]);
        assert_eq!(a.compose(&b).apply(p), [-1.0, -3.0, 3.0]);
        assert_eq!(b.apply(a.apply(p)), [-1.0, -3.0, 3.0]);
    }

    #[test]
    fn inverse_undoes_a_similarity() {
        let s = QUARTER_Z.map(|r| r.map(|x| 2.0 * x));
        let a = Transform::from_parts(s, [1.0, -2.0, 4.0]);
        let inv = a.inverse();
        // (2R)⁻¹ = Rᵀ/2, t' = −Rᵀ t / 2 = −(−2, −1, 4)/2 = (1, 0.5, −2).
        assert_eq!(
            inv.linear(),
            [[0.0, 0.5, 0.0], [-0.5, 0.0, 0.0], [0.0, 0.0, 0.5]]
        );
        assert_eq!(inv.translation_part(), [1.0, 0.5, -2.0]);
        assert_eq!(a.compose(&inv), Transform::identity());
        assert!((a.scale() - 2.0).abs() < 1e-15);
    }

    #[test]
    fn row_major_round_trip_and_identity() {
        let a = Transform::from_parts(QUARTER_X, [5.0, 6.0, 7.0]);
        let v = a.row_major();
        assert_eq!(v[3], 5.0);
        assert_eq!(v[12..], [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(Transform::from_row_major(v), a);
        assert_eq!(
            Transform::identity().apply([1.0, 2.0, 3.0]),
            [1.0, 2.0, 3.0]
        );
        assert!(!Transform::from_parts([[0.0; 3]; 3], [0.0; 3])
            .inverse()
            .is_finite());
    }
}
