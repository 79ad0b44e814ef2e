//! Certified orientation predicates: Shewchuk's fast floating-point
//! determinants with their proven error bounds (widened for underflow),
//! giving a sign only when it is certain and 0 otherwise.

/// Shewchuk's ε: half an ulp of 1, the relative rounding error bound.
pub(super) const EPS: f64 = f64::EPSILON / 2.0;

/// Bound on the extra absolute error of [`orient2`] from products that
/// underflow (each at most half the smallest subnormal, `2⁻¹⁰⁷⁵`): `2⁻¹⁰⁷²`.
pub(super) const UNDERFLOW_2D: f64 = 2e-323;

/// Per unit of the largest coordinate difference, the extra absolute error
/// of [`orient3`] from underflowing products: `2⁻¹⁰⁷⁰`.
pub(super) const UNDERFLOW_3D: f64 = 8e-323;

/// Certain sign of `det` given the error bound: ±1, or 0 when `|det|` does
/// not exceed the bound (also for NaN, or an infinite bound after overflow).
fn certain_sign(det: f64, bound: f64) -> i8 {
    if det > bound {
        1
    } else if det < -bound {
        -1
    } else {
        0
    }
}

/// Sign of the 2D orientation of `(a, b, p)` in the `(y, z)` plane,
/// `(a − p) × (b − p)`: +1 when `p` is to the left of `a → b`, −1 to the
/// right, 0 when not certain (on the line or within rounding of it).
/// Shewchuk's `orient2dfast` with the bound of `orient2d`'s first stage,
/// `(3 + 16ε)ε · permanent`, rounded up to `4ε`, plus underflow.
pub(super) fn orient2(ay: f64, az: f64, by: f64, bz: f64, py: f64, pz: f64) -> i8 {
    let l = (ay - py) * (bz - pz);
    let r = (az - pz) * (by - py);
    certain_sign(l - r, 4.0 * EPS * (l.abs() + r.abs()) + UNDERFLOW_2D)
}

/// Sign of `det(a − p, b − p, c − p)` for the triangle `c = [a, b, c]`
/// (flattened): positive when `p` is on the side opposite the right-hand
/// normal, 0 when not certain. Shewchuk's `orient3dfast` with the bound
/// `(7 + 56ε)ε · permanent` rounded up to `8ε`, plus `under3` for
/// underflow.
pub(super) fn orient3(c: &[f64; 9], p: [f64; 3], under3: f64) -> i8 {
    let (adx, ady, adz) = (c[0] - p[0], c[1] - p[1], c[2] - p[2]);
    let (bdx, bdy, bdz) = (c[3] - p[0], c[4] - p[1], c[5] - p[2]);
    let (cdx, cdy, cdz) = (c[6] - p[0], c[7] - p[1], c[8] - p[2]);
    let (bdxcdy, cdxbdy) = (bdx * cdy, cdx * bdy);
    let (cdxady, adxcdy) = (cdx * ady, adx * cdy);
    let (adxbdy, bdxady) = (adx * bdy, bdx * ady);
    let det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
    let permanent = (bdxcdy.abs() + cdxbdy.abs()) * adz.abs()
        + (cdxady.abs() + adxcdy.abs()) * bdz.abs()
        + (adxbdy.abs() + bdxady.abs()) * cdz.abs();
    certain_sign(det, 8.0 * EPS * permanent + under3)
}
