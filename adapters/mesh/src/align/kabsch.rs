//! Kabsch/Arun rigid fits (Umeyama with a uniform scale) and the spread of a
//! point set (singular values of its centred coordinates).

use nalgebra::{Matrix3, Vector3};

use super::error::AlignError;
#[cfg(test)]
use super::transform::det3;
use super::transform::Transform;

/// The transform minimising `Σ ‖T src[i] − dst[i]‖²` over rotations (and,
/// with `scale`, uniform scales): Kabsch/Arun, by the SVD of the 3×3
/// cross-covariance `H = Σ (src[i] − c_src)(dst[i] − c_dst)ᵀ = U Σ Vᵀ`,
/// `R = V diag(1, 1, d) Uᵀ`. When `det(V Uᵀ) = −1` the best orthogonal
/// map is a reflection; it is repaired as Umeyama does (`d = −1`: flip the
/// singular vector of the smallest singular value) and the returned `bool`
/// is `true`. With `scale` the scale is Umeyama's `s = tr(Σ D) / Σ ‖src[i] − c_src‖²`
/// (1 when the source points coincide).
///
/// Odd input: one pair gives the pure translation; two pairs, or collinear
/// points, leave the rotation about their line undetermined (the SVD picks
/// one, deterministically). Cost O(n).
///
/// # Errors
/// [`AlignError::TooFewPoints`] for no pairs, [`AlignError::LengthMismatch`]
/// for lists of different lengths, [`AlignError::NonFinite`] for a NaN or
/// infinite coordinate (or an overflow in the sums).
///
/// ```
/// use bfg_mesh::align::kabsch;
/// // A quarter turn about z, then a shift.
/// let src = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]];
/// let dst: Vec<[f64; 3]> = src.iter().map(|p| [-p[1] + 5.0, p[0], p[2] - 1.0]).collect();
/// let (t, repaired) = kabsch(&src, &dst, false).unwrap();
/// assert!(!repaired);
/// for (p, q) in src.iter().zip(&dst) {
///     let r = t.apply(*p);
///     assert!((0..3).all(|k| (r[k] - q[k]).abs() < 1e-12));
/// }
/// assert!(kabsch(&[], &[], false).is_err());
/// ```
pub fn kabsch(
    src: &[[f64; 3]],
    dst: &[[f64; 3]],
    scale: bool,
) -> Result<(Transform, bool), AlignError> {
    if src.len() != dst.len() {
        return Err(AlignError::LengthMismatch {
            source: src.len(),
            target: dst.len(),
        });
    }
    if src.is_empty() {
        return Err(AlignError::TooFewPoints);
    }
    if src.iter().chain(dst).flatten().any(|x| !x.is_finite()) {
        return Err(AlignError::NonFinite);
    }
    let cs = centroid(src);
    let cd = centroid(dst);
    let mut h = Matrix3::<f64>::zeros();
    let mut var = 0.0;
    for (p, q) in src.iter().zip(dst) {
        let a = Vector3::new(p[0] - cs[0], p[1] - cs[1], p[2] - cs[2]);
        let b = Vector3::new(q[0] - cd[0], q[1] - cd[1], q[2] - cd[2]);
        h += a * b.transpose();
        var += a.norm_squared();
    }
    if !h.iter().all(|x| x.is_finite()) || !var.is_finite() {
        return Err(AlignError::NonFinite);
    }
    let (r, singular, repaired) = rotation_from_covariance(&h);
    let s = if scale && var > 0.0 {
        let d2 = if repaired { -1.0 } else { 1.0 };
        (singular[0] + singular[1] + d2 * singular[2]) / var
    } else {
        1.0
    };
    let mut lin = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            lin[i][j] = s * r[(i, j)];
        }
    }
    let rc = [0, 1, 2].map(|i| lin[i][0] * cs[0] + lin[i][1] * cs[1] + lin[i][2] * cs[2]);
    let t = [0, 1, 2].map(|i| cd[i] - rc[i]);
    let out = Transform::from_parts(lin, t);
    if !out.is_finite() {
        return Err(AlignError::NonFinite);
    }
    Ok((out, repaired))
}

/// The proper rotation `R = V diag(1, 1, d) Uᵀ` from the cross-covariance
/// `H = U Σ Vᵀ`, its singular values (descending) and whether `d = −1`.
pub(crate) fn rotation_from_covariance(h: &Matrix3<f64>) -> (Matrix3<f64>, [f64; 3], bool) {
    let svd = h.svd(true, true);
    let (u, vt) = match (svd.u, svd.v_t) {
        (Some(u), Some(vt)) => (u, vt),
        _ => return (Matrix3::identity(), [0.0; 3], false),
    };
    // Sort the singular triplets descending (nalgebra does not promise an order).
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| {
        svd.singular_values[b]
            .total_cmp(&svd.singular_values[a])
            .then(a.cmp(&b))
    });
    let mut us = Matrix3::zeros();
    let mut vs = Matrix3::zeros();
    let mut sv = [0.0; 3];
    for (k, &o) in order.iter().enumerate() {
        us.set_column(k, &u.column(o));
        vs.set_column(k, &vt.row(o).transpose());
        sv[k] = svd.singular_values[o];
    }
    let d = (vs * us.transpose()).determinant();
    let repaired = d < 0.0;
    let mut dm = Matrix3::identity();
    if repaired {
        dm[(2, 2)] = -1.0;
    }
    (vs * dm * us.transpose(), sv, repaired)
}

/// Unweighted mean of `points` (zeros for none).
pub(crate) fn centroid(points: &[[f64; 3]]) -> [f64; 3] {
    let mut c = [0.0; 3];
    for p in points {
        for k in 0..3 {
            c[k] += p[k];
        }
    }
    let n = points.len().max(1) as f64;
    c.map(|x| x / n)
}

/// Whether `σ₂/σ₁` of a [`spread`] is below `ratio` (or undefined: every
/// point the same, or NaN): the points are (nearly) collinear.
pub(crate) fn collinear(s: [f64; 3], ratio: f64) -> bool {
    !matches!(
        s[1].partial_cmp(&(ratio * s[0])),
        Some(std::cmp::Ordering::Greater)
    )
}

/// Whether `σ₃/σ₁` of a [`spread`] is below `ratio` (or undefined): the
/// points are (nearly) coplanar.
pub(crate) fn coplanar(s: [f64; 3], ratio: f64) -> bool {
    !matches!(
        s[2].partial_cmp(&(ratio * s[0])),
        Some(std::cmp::Ordering::Greater)
    )
}

/// The singular values `σ₁ ≥ σ₂ ≥ σ₃` of the n×3 matrix of the centred
/// points (square roots of the eigenvalues of their scatter matrix): a
/// collinear set has `σ₂ ≈ 0`, a coplanar one `σ₃ ≈ 0`. Zeros for fewer
/// than two points. Cost O(n).
///
/// ```
/// use bfg_mesh::align::spread;
/// let line = [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 2.0, 0.0]];
/// let s = spread(&line);
/// assert!((s[0] - 2.0).abs() < 1e-12 && s[1] < 1e-12 && s[2] < 1e-12);
/// ```
pub fn spread(points: &[[f64; 3]]) -> [f64; 3] {
    if points.len() < 2 {
        return [0.0; 3];
    }
    let c = centroid(points);
    let mut m = Matrix3::<f64>::zeros();
    for p in points {
        let a = Vector3::new(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
        m += a * a.transpose();
    }
    let mut ev: Vec<f64> = m
        .symmetric_eigenvalues()
        .iter()
        .map(|&x| x.max(0.0).sqrt())
        .collect();
    ev.sort_by(|a, b| b.total_cmp(a));
    [ev[0], ev[1], ev[2]]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rot_z(a: f64) -> [[f64; 3]; 3] {
        let (s, c) = a.sin_cos();
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    }

    fn mul(r: &[[f64; 3]; 3], p: [f64; 3]) -> [f64; 3] {
        [0, 1, 2].map(|i| r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2])
    }

    const PTS: [[f64; 3]; 5] = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 2.0, 0.0],
        [0.0, 0.0, 3.0],
        [1.0, 1.0, 1.0],
    ];

    #[test]
    fn recovers_a_known_rotation_and_translation() {
        // 30° about z: cos = √3/2, sin = 1/2; then t = (1, −2, 0.5).
        let r = rot_z(std::f64::consts::PI / 6.0);
        let dst: Vec<[f64; 3]> = PTS
            .iter()
            .map(|&p| {
                let q = mul(&r, p);
                [q[0] + 1.0, q[1] - 2.0, q[2] + 0.5]
            })
            .collect();
        let (t, repaired) = kabsch(&PTS, &dst, false).unwrap();
        assert!(!repaired);
        let l = t.linear();
        let h = 3f64.sqrt() / 2.0;
        let want = [[h, -0.5, 0.0], [0.5, h, 0.0], [0.0, 0.0, 1.0]];
        for i in 0..3 {
            for j in 0..3 {
                assert!((l[i][j] - want[i][j]).abs() < 1e-14, "{l:?}");
            }
        }
        let tr = t.translation_part();
        assert!(
            (tr[0] - 1.0).abs() < 1e-14
                && (tr[1] + 2.0).abs() < 1e-14
                && (tr[2] - 0.5).abs() < 1e-14
        );
    }

    #[test]
    fn a_mirror_image_is_repaired_and_reported() {
        // dst = src mirrored in the plane z = 0: the best orthogonal map is
        // the reflection diag(1, 1, −1). H = diag(2, 8, −0.5) has singular
        // values 8, 2, 0.5; the repair flips the vector of 0.5 (z), which
        // gives the identity rotation.
        let src = [
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 2.0, 0.0],
            [0.0, -2.0, 0.0],
            [0.0, 0.0, 0.5],
            [0.0, 0.0, -0.5],
        ];
        let dst: Vec<[f64; 3]> = src.iter().map(|p| [p[0], p[1], -p[2]]).collect();
        let (t, repaired) = kabsch(&src, &dst, false).unwrap();
        assert!(repaired);
        // A proper rotation: determinant +1, and here the identity (the
        // z axis has the smallest singular value, 0.5, and is the one flipped).
        assert!((det3(&t.linear()) - 1.0).abs() < 1e-14);
        assert!(t.max_abs_difference(&Transform::identity()) < 1e-14);
    }

    #[test]
    fn umeyama_scale() {
        let dst: Vec<[f64; 3]> = PTS.iter().map(|p| p.map(|x| 2.5 * x)).collect();
        let (t, _) = kabsch(&PTS, &dst, true).unwrap();
        assert!((t.scale() - 2.5).abs() < 1e-13);
        let (t1, _) = kabsch(&PTS, &dst, false).unwrap();
        assert!((t1.scale() - 1.0).abs() < 1e-13);
    }

    #[test]
    fn one_pair_is_a_translation_and_bad_input_errs() {
        let (t, r) = kabsch(&[[1.0, 2.0, 3.0]], &[[0.0, 0.0, 0.0]], false).unwrap();
        assert!(!r);
        assert_eq!(t.apply([1.0, 2.0, 3.0]), [0.0, 0.0, 0.0]);
        assert_eq!(kabsch(&[], &[], false), Err(AlignError::TooFewPoints));
        assert_eq!(
            kabsch(&[[0.0; 3]], &[], false),
            Err(AlignError::LengthMismatch {
                source: 1,
                target: 0
            })
        );
        assert_eq!(
            kabsch(&[[f64::NAN, 0.0, 0.0]], &[[0.0; 3]], false),
            Err(AlignError::NonFinite)
        );
        assert_eq!(
            kabsch(&[[f64::INFINITY, 0.0, 0.0]], &[[0.0; 3]], true),
            Err(AlignError::NonFinite)
        );
    }

    #[test]
    fn spread_of_a_plane_and_a_point() {
        let s = spread(&[
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [2.0, 1.0, 0.0],
        ]);
        // Centred: (±1, ±½, 0): σ₁² = 4 · 1, σ₂² = 4 · ¼, σ₃ = 0.
        assert!((s[0] - 2.0).abs() < 1e-12 && (s[1] - 1.0).abs() < 1e-12 && s[2].abs() < 1e-7);
        assert_eq!(spread(&[[1.0, 2.0, 3.0]]), [0.0; 3]);
    }
}
