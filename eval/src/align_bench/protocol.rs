//! The benchmark protocol's random numbers and geometry (docs/benchmark.md#alignment-benchmark):
//! uniforms and Box–Muller normals from [`SplitMix64`], the random rigid
//! transforms `X0`/`X1` of each condition, the vertex noise, and the
//! landmark error of Eq. 7.5 / 7.6.
//!
//! Everything here is pure arithmetic on arrays (no alignment library), so
//! that `benches/peers/open3d_align.py` can reimplement it line for line
//! and draw the very same transforms and noise. A transform is a row-major
//! 4×4 matrix `[[f64; 4]; 4]` acting on column vectors, `x ↦ R x + t`.

use bfg::SplitMix64;

/// A row-major 4×4 matrix, `x ↦ M[..3][..3] x + M[..3][3]`.
pub type Matrix = [[f64; 4]; 4];

/// The seed base of the random rigid transforms.
pub const TRANSFORM_SEED: u64 = 0x5EED_0000_0000_0000;
/// The seed base of the vertex noise.
pub const NOISE_SEED: u64 = 0x0A15_E000_0000_0000;

/// The role of a transform: `X0` is applied to the source, `X1` to the
/// target.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Role {
    /// `X0`, applied to the source (`r = 0` in the seed).
    Source,
    /// `X1`, applied to the target (`r = 1`).
    Target,
}

/// A uniform in `[0, 1)`: the top 53 bits of the next output times 2⁻⁵³.
///
/// ```
/// let mut r = bfg::SplitMix64::new(0);
/// // 0xE220A8397B1DCDAF >> 11, times 2^-53.
/// assert_eq!(bfg_eval::align_bench::protocol::uniform(&mut r), 0.8833108082136426);
/// ```
pub fn uniform(rng: &mut SplitMix64) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Standard normals drawn in Box–Muller pairs and handed out in order:
/// `u1 = 1 − uniform()`, `u2 = uniform()`, `r = √(−2 ln u1)`, then
/// `r cos 2πu2` and (on the next call) `r sin 2πu2`.
#[derive(Clone, Debug)]
pub struct Normals {
    rng: SplitMix64,
    spare: Option<f64>,
}

impl Normals {
    /// A stream seeded with `seed`. O(1).
    pub fn new(seed: u64) -> Normals {
        Normals {
            rng: SplitMix64::new(seed),
            spare: None,
        }
    }

    /// The next normal. O(1).
    pub fn next_normal(&mut self) -> f64 {
        if let Some(z1) = self.spare.take() {
            return z1;
        }
        let u1 = 1.0 - uniform(&mut self.rng);
        let u2 = uniform(&mut self.rng);
        let r = (-2.0 * u1.ln()).sqrt();
        let a = 2.0 * std::f64::consts::PI * u2;
        self.spare = Some(r * a.sin());
        r * a.cos()
    }

    /// The next uniform of the underlying generator (a pending `z1` stays
    /// pending). O(1).
    pub fn next_uniform(&mut self) -> f64 {
        uniform(&mut self.rng)
    }

    /// A unit vector from 3 normals, redrawn while their norm is below
    /// 1e-12. O(1) expected.
    pub fn unit_vector(&mut self) -> [f64; 3] {
        loop {
            let v = [self.next_normal(), self.next_normal(), self.next_normal()];
            let n = norm(v);
            if n >= 1e-12 {
                return [v[0] / n, v[1] / n, v[2] / n];
            }
        }
    }
}

/// The seed of the transform of mesh `mesh` for `condition` (1..=3) and
/// `role`: `0x5EED_0000_0000_0000 ^ (c << 40) ^ (r << 32) ^ m`.
///
/// ```
/// use bfg_eval::align_bench::protocol::{transform_seed, Role};
/// assert_eq!(transform_seed(3, Role::Target, 81), 0x5EED_0301_0000_0051);
/// ```
pub fn transform_seed(condition: u8, role: Role, mesh: u32) -> u64 {
    let r: u64 = match role {
        Role::Source => 0,
        Role::Target => 1,
    };
    TRANSFORM_SEED ^ (u64::from(condition) << 40) ^ (r << 32) ^ u64::from(mesh)
}

/// The seed of the noise on mesh `mesh`: `0x0A15_E000_0000_0000 ^ m`.
pub fn noise_seed(mesh: u32) -> u64 {
    NOISE_SEED ^ u64::from(mesh)
}

/// The rotation of the unit quaternion `q / |q|`, `q = (w, x, y, z)`.
/// `q` must not be zero.
///
/// ```
/// use bfg_eval::align_bench::protocol::rotation_of_quaternion;
/// // A quarter turn about z: x -> y.
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// let r = rotation_of_quaternion([h, 0.0, 0.0, h]);
/// assert!((r[1][0] - 1.0).abs() < 1e-15 && r[0][0].abs() < 1e-15);
/// ```
pub fn rotation_of_quaternion(q: [f64; 4]) -> [[f64; 3]; 3] {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let [w, x, y, z] = q.map(|c| c / n);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// The random rigid transform of mesh `mesh` (bounding-box diagonal
/// `diagonal` in its original coordinates) for `condition` and `role`:
/// 4 normals `(w, x, y, z)` → unit quaternion → `R`, then 3 uniforms →
/// `t = (2u − 1) · diagonal`. O(1).
///
/// ```
/// use bfg_eval::align_bench::protocol::{random_rigid, Role};
/// let m = random_rigid(1, Role::Source, 7, 2.0);
/// // A rotation: orthonormal rows; the translation within ±diagonal.
/// let dot = |a: usize, b: usize| (0..3).map(|k| m[a][k] * m[b][k]).sum::<f64>();
/// assert!((dot(0, 0) - 1.0).abs() < 1e-12 && dot(0, 1).abs() < 1e-12);
/// assert!((0..3).all(|i| m[i][3].abs() <= 2.0) && m[3] == [0.0, 0.0, 0.0, 1.0]);
/// ```
pub fn random_rigid(condition: u8, role: Role, mesh: u32, diagonal: f64) -> Matrix {
    let mut n = Normals::new(transform_seed(condition, role, mesh));
    let q = loop {
        let q = [
            n.next_normal(),
            n.next_normal(),
            n.next_normal(),
            n.next_normal(),
        ];
        // Never taken in practice; kept so that a zero draw cannot divide by 0.
        if q.iter().map(|c| c * c).sum::<f64>().sqrt() >= 1e-12 {
            break q;
        }
    };
    let r = rotation_of_quaternion(q);
    let mut m = [[0.0; 4]; 4];
    for i in 0..3 {
        m[i][..3].copy_from_slice(&r[i]);
    }
    for row in m.iter_mut().take(3) {
        row[3] = (2.0 * n.next_uniform() - 1.0) * diagonal;
    }
    m[3][3] = 1.0;
    m
}

/// The noisy vertex positions of mesh `mesh`: each vertex, in order, moved
/// by a random unit vector (3 normals, redrawn below norm 1e-12) times
/// `diagonal / 100`. O(V).
///
/// ```
/// use bfg_eval::align_bench::protocol::add_noise;
/// let p = vec![[0.0; 3]; 4];
/// let q = add_noise(&p, 5, 1.0);
/// assert!(q.iter().all(|v| ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() - 0.01).abs() < 1e-15));
/// ```
pub fn add_noise(positions: &[[f64; 3]], mesh: u32, diagonal: f64) -> Vec<[f64; 3]> {
    let mut n = Normals::new(noise_seed(mesh));
    let step = diagonal / 100.0;
    positions
        .iter()
        .map(|p| {
            let u = n.unit_vector();
            [p[0] + u[0] * step, p[1] + u[1] * step, p[2] + u[2] * step]
        })
        .collect()
}

/// `m` applied to the point `p`. O(1).
pub fn apply(m: &Matrix, p: [f64; 3]) -> [f64; 3] {
    let mut out = [0.0; 3];
    for (i, o) in out.iter_mut().enumerate() {
        *o = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
    }
    out
}

/// The product `a · b` (first `b`, then `a`). O(1).
pub fn mul(a: &Matrix, b: &Matrix) -> Matrix {
    let mut out = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            out[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

/// The Euclidean norm.
pub fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// Eq. 7.5: `mean_k |α(a_k) − b_k| / diagonal`, where `a_k = X0 p_k` are the
/// source landmarks as the aligner saw them, `b_k = X1 q_k` the target's, and
/// `diagonal` the target mesh's bounding-box diagonal in its original
/// coordinates. NaN for no landmarks or a length mismatch. O(k).
///
/// ```
/// use bfg_eval::align_bench::protocol::landmark_error;
/// let id = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
/// let e = landmark_error(&id, &[[0.0; 3], [1.0, 0.0, 0.0]], &[[3.0, 4.0, 0.0], [1.0, 0.0, 0.0]], 10.0);
/// assert_eq!(e, 0.25); // (5 + 0) / 2 / 10
/// ```
pub fn landmark_error(
    alpha: &Matrix,
    source: &[[f64; 3]],
    target: &[[f64; 3]],
    diagonal: f64,
) -> f64 {
    if source.is_empty() || source.len() != target.len() {
        return f64::NAN;
    }
    let sum: f64 = source
        .iter()
        .zip(target)
        .map(|(a, b)| {
            let m = apply(alpha, *a);
            norm([m[0] - b[0], m[1] - b[1], m[2] - b[2]])
        })
        .sum();
    sum / source.len() as f64 / diagonal
}

/// Eq. 7.6: the value of an unordered pair `P ≠ Q`, the mean of the two
/// directions `E(P, Q, α_PQ)` and `E(Q, P, α_QP)`.
pub fn pair_error(pq: f64, qp: f64) -> f64 {
    (pq + qp) / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniforms_and_normals_by_hand() {
        // SplitMix64(0): 0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4.
        let mut r = SplitMix64::new(0);
        let u1 = uniform(&mut r);
        let u2 = uniform(&mut r);
        assert_eq!(
            u1,
            (0xE220A8397B1DCDAFu64 >> 11) as f64 / 9007199254740992.0
        );
        assert_eq!(
            u2,
            (0x6E789E6AA1B965F4u64 >> 11) as f64 / 9007199254740992.0
        );
        assert_eq!(u1, 0.8833108082136426);
        assert_eq!(u2, 0.43152799704850997);
        // Box–Muller from the same two uniforms.
        let rad = (-2.0 * (1.0 - u1).ln()).sqrt();
        let mut n = Normals::new(0);
        let z0 = n.next_normal();
        let z1 = n.next_normal();
        assert_eq!(z0, rad * (2.0 * std::f64::consts::PI * u2).cos());
        assert_eq!(z1, rad * (2.0 * std::f64::consts::PI * u2).sin());
        // Hand values: r = sqrt(-2 ln 0.1166892) = 2.07280, angle 2π·0.431528 = 2.71138 rad.
        assert!((rad - 2.072_796).abs() < 1e-5, "{rad}");
        assert!((z0 - -1.883_908).abs() < 1e-5, "{z0}");
        assert!((z1 - 0.864_507).abs() < 1e-5, "{z1}");
        // The third normal starts a new pair: uniforms 3 and 4.
        let mut r = SplitMix64::new(0);
        for _ in 0..2 {
            r.next_u64();
        }
        let (a, b) = (1.0 - uniform(&mut r), uniform(&mut r));
        let z2 = (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos();
        assert_eq!(n.next_normal(), z2);
    }

    #[test]
    fn seed_formula() {
        assert_eq!(transform_seed(1, Role::Source, 0), 0x5EED_0100_0000_0000);
        assert_eq!(transform_seed(2, Role::Target, 1), 0x5EED_0201_0000_0001);
        assert_eq!(transform_seed(3, Role::Source, 400), 0x5EED_0300_0000_0190);
        assert_eq!(noise_seed(0x51), 0x0A15_E000_0000_0051);
    }

    #[test]
    fn quaternion_rotations_by_hand() {
        // Identity, and any scaling of the quaternion.
        let r = rotation_of_quaternion([2.0, 0.0, 0.0, 0.0]);
        assert_eq!(r, [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
        // Half turn about x: (0, 1, 0, 0) -> diag(1, -1, -1).
        let r = rotation_of_quaternion([0.0, 3.0, 0.0, 0.0]);
        assert_eq!(r, [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]);
        // (1, 1, 1, 1)/2: the 120° turn about (1,1,1) maps x -> y -> z -> x.
        let r = rotation_of_quaternion([1.0, 1.0, 1.0, 1.0]);
        let want = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        for i in 0..3 {
            for j in 0..3 {
                assert!((r[i][j] - want[i][j]).abs() < 1e-15, "{r:?}");
            }
        }
    }

    #[test]
    fn random_rigid_is_the_stated_draws() {
        let seed = transform_seed(2, Role::Target, 9);
        let mut n = Normals::new(seed);
        let q = [
            n.next_normal(),
            n.next_normal(),
            n.next_normal(),
            n.next_normal(),
        ];
        let t: Vec<f64> = (0..3)
            .map(|_| (2.0 * n.next_uniform() - 1.0) * 3.0)
            .collect();
        let m = random_rigid(2, Role::Target, 9, 3.0);
        let r = rotation_of_quaternion(q);
        for i in 0..3 {
            assert_eq!(&m[i][..3], &r[i][..]);
            assert_eq!(m[i][3], t[i]);
        }
        // The uniforms are the 5th to 7th outputs of the generator.
        let mut g = SplitMix64::new(seed);
        for _ in 0..4 {
            g.next_u64();
        }
        assert_eq!(m[0][3], (2.0 * uniform(&mut g) - 1.0) * 3.0);
        // Determinant +1.
        let det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
            - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
            + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
        assert!((det - 1.0).abs() < 1e-12);
        assert_ne!(random_rigid(1, Role::Target, 9, 3.0), m);
    }

    #[test]
    fn noise_uses_three_normals_a_vertex_in_one_stream() {
        let p = [[1.0, 2.0, 3.0], [0.0, 0.0, 0.0]];
        let q = add_noise(&p, 3, 200.0);
        let mut n = Normals::new(noise_seed(3));
        let v: Vec<f64> = (0..6).map(|_| n.next_normal()).collect();
        let a = norm([v[0], v[1], v[2]]);
        let b = norm([v[3], v[4], v[5]]);
        for k in 0..3 {
            assert!((q[0][k] - (p[0][k] + v[k] / a * 2.0)).abs() < 1e-14);
            assert!((q[1][k] - v[3 + k] / b * 2.0).abs() < 1e-14);
        }
    }

    #[test]
    fn agrees_with_the_python_peers_script() {
        // Printed by benches/peers/open3d_align.py's random_rigid(3, 1, 81, 2.0)
        // and add_noise([(0,0,0), (1,1,1)], 81, 100.0)[1].
        let m = random_rigid(3, Role::Target, 81, 2.0);
        let want0 = [
            0.926724511723511,
            0.21837697401009337,
            0.30576653936134846,
            -1.9843948899606918,
        ];
        let want2 = [
            -0.17875183686891455,
            0.9720130272234899,
            -0.1524416469466796,
            1.5836139430537126,
        ];
        for k in 0..4 {
            assert!((m[0][k] - want0[k]).abs() < 1e-14, "{m:?}");
            assert!((m[2][k] - want2[k]).abs() < 1e-14, "{m:?}");
        }
        let q = add_noise(&[[0.0; 3], [1.0; 3]], 81, 100.0);
        let want = [1.4778441770659587, 0.792887356825061, 1.8536798553797826];
        for k in 0..3 {
            assert!((q[1][k] - want[k]).abs() < 1e-14, "{q:?}");
        }
    }

    #[test]
    fn eq_7_5_and_7_6_on_a_toy_case() {
        // P: landmarks (0,0,0), (1,0,0); Q: the same shifted by (0,0,1).
        // X0 = identity, X1 = a translation by (2,0,0).
        let x1 = [
            [1.0, 0.0, 0.0, 2.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let p = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]];
        let q = [[0.0, 0.0, 1.0], [1.0, 0.0, 1.0]];
        let b: Vec<[f64; 3]> = q.iter().map(|x| apply(&x1, *x)).collect();
        // alpha_PQ: translation (2, 0.3, 1): every landmark off by 0.3.
        let a_pq = [
            [1.0, 0.0, 0.0, 2.0],
            [0.0, 1.0, 0.0, 0.3],
            [0.0, 0.0, 1.0, 1.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let e_pq = landmark_error(&a_pq, &p, &b, 2.0);
        assert!((e_pq - 0.15).abs() < 1e-15, "{e_pq}"); // 0.3 / 2
                                                        // alpha_QP (target P, X1 = identity here): translation (0.2, 0, -1),
                                                        // both landmarks 0.2 off; P's diagonal 4.
        let a_qp = [
            [1.0, 0.0, 0.0, 0.2],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, -1.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let e_qp = landmark_error(&a_qp, &q, &p, 4.0);
        assert!((e_qp - 0.05).abs() < 1e-15, "{e_qp}"); // 0.2 / 4
        assert!((pair_error(e_pq, e_qp) - 0.1).abs() < 1e-15);
        assert!(landmark_error(&a_qp, &q, &p[..1], 1.0).is_nan());
        assert!(landmark_error(&a_qp, &[], &[], 1.0).is_nan());
        // mul: first b then a.
        let both = mul(&a_pq, &x1);
        assert_eq!(apply(&both, [0.0; 3]), [4.0, 0.3, 1.0]);
    }
}
