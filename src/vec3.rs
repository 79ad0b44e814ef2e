//! Small 3-vector arithmetic on `[f64; 3]`, the position type of
//! [`crate::Geometry`]: the one copy the core, the mesh adapter, the
//! renderer and the benchmarks share.
//!
//! Plain functions on arrays rather than a vector type, so positions read
//! from any source are used as they are. Every function is O(1) and
//! evaluates its formula in the order written in its doc, so results are
//! bit-for-bit reproducible. NaN and infinities propagate as IEEE 754 says.
//!
//! ```
//! use bfg::vec3::{cross, dot, norm, sub};
//! let (a, b) = ([1.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
//! assert_eq!(cross(a, b), [0.0, 0.0, 2.0]);
//! assert_eq!(dot(a, b), 0.0);
//! assert_eq!(norm(sub(a, b)), 5f64.sqrt());
//! ```

/// `a + b`.
#[inline]
pub fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `a − b`.
#[inline]
pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `s · a`.
#[inline]
pub fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// `a + t (b − a)`, per coordinate: `a` at `t = 0`, `b` at `t = 1`.
#[inline]
pub fn lerp(a: [f64; 3], b: [f64; 3], t: f64) -> [f64; 3] {
    [
        a[0] + t * (b[0] - a[0]),
        a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]),
    ]
}

/// The linear combination `α u + β v`.
#[inline]
pub fn lin(alpha: f64, u: [f64; 3], beta: f64, v: [f64; 3]) -> [f64; 3] {
    [
        alpha * u[0] + beta * v[0],
        alpha * u[1] + beta * v[1],
        alpha * u[2] + beta * v[2],
    ]
}

/// `a · b = a₀b₀ + a₁b₁ + a₂b₂`.
#[inline]
pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a × b`.
#[inline]
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `|a| = √(a · a)`.
#[inline]
pub fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// `|a − b|²`.
#[inline]
pub fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = sub(a, b);
    dot(d, d)
}

/// `|a − b|`.
#[inline]
pub fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    dist2(a, b).sqrt()
}

/// `a / |a|`; NaN coordinates for the zero vector.
#[inline]
pub fn normalize(a: [f64; 3]) -> [f64; 3] {
    scale(a, 1.0 / norm(a))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed() {
        let (a, b) = ([1.0, 2.0, 3.0], [4.0, 6.0, 8.0]);
        assert_eq!(add(a, b), [5.0, 8.0, 11.0]);
        assert_eq!(sub(b, a), [3.0, 4.0, 5.0]);
        assert_eq!(scale(a, 2.0), [2.0, 4.0, 6.0]);
        assert_eq!(lerp(a, b, 0.5), [2.5, 4.0, 5.5]);
        assert_eq!(lin(2.0, a, -1.0, b), [-2.0, -2.0, -2.0]);
        assert_eq!(dot(a, b), 40.0);
        assert_eq!(cross(a, b), [-2.0, 4.0, -2.0]);
        assert_eq!(dist2(a, b), 50.0);
        assert_eq!(dist([0.0; 3], [3.0, 4.0, 0.0]), 5.0);
        assert_eq!(norm([0.0, 3.0, 4.0]), 5.0);
        assert_eq!(normalize([0.0, 0.0, 2.0]), [0.0, 0.0, 1.0]);
        assert!(normalize([0.0; 3])[0].is_nan());
    }
}
