//! The principal-axes initial pose: the 24 proper axis/sign choices
//! (docs/alignment.md#fallback).

use super::icp::mean_distance_below;
use super::prepared::Prepared;
use super::transform::{det3, Transform};

/// Source samples scored per choice: every `stride`-th, about this many.
pub(crate) const PCA_SCORE_SAMPLES: usize = 500;

/// The 24 signed permutation matrices with determinant +1: permutations in
/// lexicographic order, then signs in binary order (bit k set = axis k
/// negated).
pub(crate) fn proper_axis_choices() -> Vec<[[f64; 3]; 3]> {
    let perms = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let mut out = Vec::with_capacity(24);
    for p in perms {
        for signs in 0..8u32 {
            let mut m = [[0.0; 3]; 3];
            for i in 0..3 {
                m[i][p[i]] = if signs >> i & 1 == 1 { -1.0 } else { 1.0 };
            }
            if det3(&m) > 0.0 {
                out.push(m);
            }
        }
    }
    out
}

/// The principal-axes transforms of the 24 choices: source frame
/// `A_S (x − c_S)`, choice `M`, target frame back, `R = A_Tᵀ M A_S`,
/// `t = c_T − s R c_S`; with `scale`, `s = √(tr C_T / tr C_S)`.
pub(crate) fn axis_transforms(src: &Prepared, tgt: &Prepared, scale: bool) -> Vec<Transform> {
    let (a_s, a_t) = (src.surface.axes, tgt.surface.axes);
    let (c_s, c_t) = (src.surface.centroid, tgt.surface.centroid);
    let s = if scale {
        let vs: f64 = src.surface.variances.iter().sum();
        let vt: f64 = tgt.surface.variances.iter().sum();
        if vs > 0.0 && vt > 0.0 {
            (vt / vs).sqrt()
        } else {
            1.0
        }
    } else {
        1.0
    };
    proper_axis_choices()
        .into_iter()
        .map(|m| {
            // R = A_Tᵀ M A_S (A rows are the axes).
            let mut ma = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    ma[i][j] = (0..3).map(|k| m[i][k] * a_s[k][j]).sum();
                }
            }
            let mut r = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    r[i][j] = s * (0..3).map(|k| a_t[k][i] * ma[k][j]).sum::<f64>();
                }
            }
            let rc = [0, 1, 2].map(|i| r[i][0] * c_s[0] + r[i][1] * c_s[1] + r[i][2] * c_s[2]);
            Transform::from_parts(r, [0, 1, 2].map(|i| c_t[i] - rc[i]))
        })
        .collect()
}

/// The best of the 24 by mean closest-point distance (about
/// [`PCA_SCORE_SAMPLES`] source samples; ties: the first).
pub(crate) fn best_axis_transform(src: &Prepared, tgt: &Prepared, scale: bool) -> Transform {
    best_axis_transforms(src, tgt, scale, 1)
        .pop()
        .unwrap_or_default()
}

/// The `keep` best of the 24 by mean closest-point distance, best first
/// (ties: the first in [`proper_axis_choices`] order).
pub(crate) fn best_axis_transforms(
    src: &Prepared,
    tgt: &Prepared,
    scale: bool,
    keep: usize,
) -> Vec<Transform> {
    if keep == 0 {
        return Vec::new();
    }
    let stride = src.surface.points.len().div_ceil(PCA_SCORE_SAMPLES).max(1);
    // The `keep` best so far, best first; a pose stops being scored as soon
    // as it cannot enter them (exact: the same list as scoring all 24).
    let mut best: Vec<(f64, Transform)> = Vec::with_capacity(keep + 1);
    for t in axis_transforms(src, tgt, scale) {
        let bound = if best.len() == keep {
            best[keep - 1].0
        } else {
            f64::INFINITY
        };
        let Some(d) = mean_distance_below(src, tgt, &t, stride, bound) else {
            continue;
        };
        // After every equal one (ties: the first in order).
        let at = best
            .iter()
            .position(|b| d.total_cmp(&b.0).is_lt())
            .unwrap_or(best.len());
        best.insert(at, (d, t));
        best.truncate(keep);
    }
    best.into_iter().map(|x| x.1).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twenty_four_distinct_rotations() {
        let c = proper_axis_choices();
        assert_eq!(c.len(), 24);
        for (i, a) in c.iter().enumerate() {
            assert_eq!(det3(a), 1.0);
            for b in &c[..i] {
                assert_ne!(a, b);
            }
        }
        assert_eq!(c[0], [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    }
}
