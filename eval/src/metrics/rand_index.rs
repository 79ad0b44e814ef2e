//! The Rand index between two face segmentations, reported as `1 − RI`.

use super::contingency::Contingency;
use super::dense::Dense;

/// `C(x) = x (x − 1) / 2`, the number of pairs among `x` things.
fn pairs(x: u64) -> u128 {
    let x = u128::from(x);
    x * x.saturating_sub(1) / 2
}

/// `1 − RI`, the Rand index (docs/benchmark.md#rand-index) as a distance: the share of face
/// pairs on which `s1` and `s2` disagree (one puts them in one segment, the
/// other does not).
///
/// With segment sizes `s_i` of `s1`, `t_j` of `s2` and joint counts `n_ij`
/// (faces in segment `i` of `s1` and `j` of `s2`):
/// `1 − RI = (Σ_i C(s_i) + Σ_j C(t_j) − 2 Σ_ij C(n_ij)) / C(n)` with
/// `C(x) = x(x−1)/2`. Counts are exact integers (`u128`) until the final
/// division. Face counts, not areas. Symmetric in its arguments.
///
/// With fewer than two faces there is no pair to disagree on and the result
/// is 0. Labels are arbitrary (see [`super::relabel`]); the joint counts come
/// from a sparse contingency table, never a `k1 × k2` matrix. Cost O(n log n).
///
/// # Panics
/// If `s1` and `s2` differ in length.
///
/// ```
/// // Pairs {0,1}: agree (same, same); {0,2}, {1,2}: disagree (different, same).
/// let d = bfg_eval::metrics::one_minus_rand_index(&[0, 0, 1], &[4, 4, 4]);
/// assert!((d - 2.0 / 3.0).abs() < 1e-12);
/// ```
pub fn one_minus_rand_index(s1: &[u32], s2: &[u32]) -> f64 {
    from_table(&Contingency::new(&Dense::new(s1), &Dense::new(s2), None))
}

/// [`one_minus_rand_index`] from a contingency table.
pub(crate) fn from_table(t: &Contingency) -> f64 {
    let all = pairs(t.n as u64);
    if all == 0 {
        return 0.0;
    }
    let same1: u128 = t.size1.iter().map(|&s| pairs(s)).sum();
    let same2: u128 = t.size2.iter().map(|&s| pairs(s)).sum();
    let both: u128 = t.entries.iter().map(|e| pairs(e.count)).sum();
    // same1 ≥ both and same2 ≥ both: pairs together in both are together in each.
    let disagree = (same1 - both) + (same2 - both);
    disagree as f64 / all as f64
}
