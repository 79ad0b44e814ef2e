//! Global and Local Consistency Error (Martin et al. 2001) between two face
//! segmentations, with face counts.

use super::contingency::Contingency;
use super::dense::Dense;

/// The Global and Local Consistency Errors (docs/benchmark.md#consistency-errors).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConsistencyError {
    /// Global Consistency Error: `min(Σ_f E12(f), Σ_f E21(f)) / n`.
    pub gce: f64,
    /// Local Consistency Error: `Σ_f min(E12(f), E21(f)) / n`.
    pub lce: f64,
}

/// GCE and LCE between face segmentations `s1` and `s2` (face counts, not
/// areas).
///
/// For face `f` in segment `R1(f)` of `s1` and `R2(f)` of `s2`,
/// `E12(f) = |R1(f) \ R2(f)| / |R1(f)|` and `E21(f)` likewise; then
/// `GCE = min(Σ_f E12, Σ_f E21) / n` and `LCE = Σ_f min(E12, E21) / n`.
/// Both are symmetric, `LCE ≤ GCE`, and both are 0 — exactly, with no
/// special case — when either side has one segment (then `E21` or `E12` is
/// 0 everywhere) or one segment per face (then `E12` or `E21` is 0). This is
/// why the benchmark's trivial methods score 0 on them.
///
/// With no faces both are 0. Labels are arbitrary (see
/// [`super::relabel`]). Cost O(n log n).
///
/// # Panics
/// If `s1` and `s2` differ in length.
///
/// ```
/// use bfg_eval::metrics::consistency_error;
/// // A refinement is consistent: GCE = LCE = 0.
/// let e = consistency_error(&[0, 0, 1, 1], &[0, 1, 2, 2]);
/// assert_eq!((e.gce, e.lce), (0.0, 0.0));
/// // Crossing halves: every face has E12 = E21 = 1/2.
/// let e = consistency_error(&[0, 0, 1, 1], &[0, 1, 0, 1]);
/// assert_eq!((e.gce, e.lce), (0.5, 0.5));
/// ```
pub fn consistency_error(s1: &[u32], s2: &[u32]) -> ConsistencyError {
    from_table(&Contingency::new(&Dense::new(s1), &Dense::new(s2), None))
}

/// [`consistency_error`] from a contingency table: each cell `(i, j)` holds
/// `n_ij` faces that share `E12 = (s_i − n_ij) / s_i` and
/// `E21 = (t_j − n_ij) / t_j`.
pub(crate) fn from_table(t: &Contingency) -> ConsistencyError {
    if t.n == 0 {
        return ConsistencyError { gce: 0.0, lce: 0.0 };
    }
    let (mut sum12, mut sum21, mut local) = (0.0, 0.0, 0.0);
    for e in &t.entries {
        let (s, u, c) = (
            t.size1[e.i as usize] as f64,
            t.size2[e.j as usize] as f64,
            e.count as f64,
        );
        let e12 = (s - c) / s;
        let e21 = (u - c) / u;
        sum12 += c * e12;
        sum21 += c * e21;
        local += c * e12.min(e21);
    }
    let n = t.n as f64;
    ConsistencyError {
        gce: sum12.min(sum21) / n,
        lce: local / n,
    }
}
