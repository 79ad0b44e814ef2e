//! Surface samples, their normals and k-d tree, the surface centroid and
//! principal axes (docs/alignment.md#surface-samples).

use bfg::vec3::{cross, norm, sub};
use bfg::SplitMix64;
use kiddo::immutable::float::kdtree::ImmutableKdTree;
use kiddo::SquaredEuclidean;
use nalgebra::Matrix3;

use crate::TriMesh;

/// The k-d tree type: `f64` coordinates, `u32` sample ids, buckets of 32.
pub(crate) type Tree = ImmutableKdTree<f64, u32, 3, 32>;

/// Area-weighted samples of a surface with face normals and a k-d tree.
#[derive(Clone, Debug)]
pub(crate) struct Surface {
    pub points: Vec<[f64; 3]>,
    pub normals: Vec<[f64; 3]>,
    pub tree: Tree,
    /// Area-weighted centroid of the surface.
    pub centroid: [f64; 3],
    /// Principal axes as rows, unit, by decreasing variance, right-handed.
    pub axes: [[f64; 3]; 3],
    /// Variances along the axes (eigenvalues of the area-weighted covariance).
    pub variances: [f64; 3],
    pub area: f64,
}

/// Seed of the barycentric draws (any fixed value; documented).
const SAMPLE_SEED: u64 = 0xB46A_1167;

impl Surface {
    /// `n` samples: sample `k` lies on the face whose cumulative-area
    /// interval holds `(k + ½)/n` of the total area (stratified), at
    /// barycentric coordinates drawn from SplitMix64 with a fixed seed.
    /// `None` when the total area is zero.
    pub fn new(mesh: &TriMesh, n: usize) -> Option<Surface> {
        let pos = mesh.positions();
        let tris = mesh.triangles();
        let mut cum = Vec::with_capacity(tris.len());
        let mut normals_f = Vec::with_capacity(tris.len());
        let mut total = 0.0;
        let mut c1 = [0.0; 3];
        let mut c2 = [[0.0; 3]; 3];
        for t in tris {
            let [a, b, c] = t.map(|i| pos[i as usize]);
            let nrm = cross(sub(b, a), sub(c, a));
            let len = norm(nrm);
            let area = 0.5 * len;
            total += area;
            cum.push(total);
            normals_f.push(if len > 0.0 {
                nrm.map(|x| x / len)
            } else {
                [0.0; 3]
            });
            // ∫ x dA = A (a + b + c) / 3; ∫ x xᵀ dA = A/12 (s sᵀ + a aᵀ + b bᵀ + c cᵀ).
            let s = [0, 1, 2].map(|k| a[k] + b[k] + c[k]);
            for i in 0..3 {
                c1[i] += area * s[i] / 3.0;
                for j in 0..3 {
                    c2[i][j] +=
                        area / 12.0 * (s[i] * s[j] + a[i] * a[j] + b[i] * b[j] + c[i] * c[j]);
                }
            }
        }
        if !(total > 0.0 && total.is_finite()) {
            return None;
        }
        let centroid = c1.map(|x| x / total);
        let mut cov = Matrix3::<f64>::zeros();
        for i in 0..3 {
            for j in 0..3 {
                cov[(i, j)] = c2[i][j] / total - centroid[i] * centroid[j];
            }
        }
        let (axes, variances) = principal_axes(&cov);
        let mut rng = SplitMix64::new(SAMPLE_SEED);
        let mut points = Vec::with_capacity(n);
        let mut normals = Vec::with_capacity(n);
        let mut f = 0usize;
        for k in 0..n {
            let target = (k as f64 + 0.5) / n as f64 * total;
            while f + 1 < cum.len() && cum[f] < target {
                f += 1;
            }
            let [a, b, c] = tris[f].map(|i| pos[i as usize]);
            let u = uniform(&mut rng);
            let v = uniform(&mut rng);
            let (u, v) = if u + v > 1.0 {
                (1.0 - u, 1.0 - v)
            } else {
                (u, v)
            };
            points.push([0, 1, 2].map(|i| a[i] + u * (b[i] - a[i]) + v * (c[i] - a[i])));
            normals.push(normals_f[f]);
        }
        let tree = Tree::new_from_slice(&points);
        Some(Surface {
            points,
            normals,
            tree,
            centroid,
            axes,
            variances,
            area: total,
        })
    }

    /// The nearest sample to `q`: (squared distance, sample id); for a
    /// query with a NaN or infinite coordinate (a transformed sample of a
    /// mesh whose coordinates overflow), `(f64::INFINITY, 0)` — kiddo
    /// panics on NaN distances (found by the `align` fuzz target).
    #[inline]
    pub fn nearest(&self, q: &[f64; 3]) -> (f64, usize) {
        if !q.iter().all(|c| c.is_finite()) {
            return (f64::INFINITY, 0);
        }
        let nn = self.tree.nearest_one::<SquaredEuclidean>(q);
        (nn.distance, nn.item as usize)
    }
}

/// `[0, 1)` from 53 random bits.
fn uniform(rng: &mut SplitMix64) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Unit eigenvectors (rows) by decreasing eigenvalue (ties: nalgebra's
/// order, which is deterministic), the third flipped to make them
/// right-handed.
fn principal_axes(cov: &Matrix3<f64>) -> ([[f64; 3]; 3], [f64; 3]) {
    let e = cov.symmetric_eigen();
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| {
        e.eigenvalues[b]
            .total_cmp(&e.eigenvalues[a])
            .then(a.cmp(&b))
    });
    let mut axes = [[0.0; 3]; 3];
    let mut var = [0.0; 3];
    for (k, &o) in order.iter().enumerate() {
        let v = e.eigenvectors.column(o);
        let len = v.norm();
        axes[k] = if len > 0.0 {
            [v[0] / len, v[1] / len, v[2] / len]
        } else {
            [0.0; 3]
        };
        var[k] = e.eigenvalues[o].max(0.0);
    }
    let c = cross(axes[0], axes[1]);
    if c[0] * axes[2][0] + c[1] * axes[2][1] + c[2] * axes[2][2] < 0.0 {
        axes[2] = axes[2].map(|x| -x);
    }
    (axes, var)
}
