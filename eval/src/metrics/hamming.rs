//! Hamming distance between two face segmentations, weighted by face area.

use super::contingency::Contingency;
use super::dense::Dense;

/// The Hamming distance (docs/benchmark.md#hamming-distance) and its two directional parts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hamming {
    /// Missing rate `Rm = D12 / A`: the share of area the first segmentation
    /// would have to split further to refine the second.
    pub rm: f64,
    /// False-alarm rate `Rf = D21 / A`: the share of area lost by the best
    /// one-to-many match of the first segmentation's segments.
    pub rf: f64,
    /// `HD = (Rm + Rf) / 2`.
    pub hd: f64,
}

/// Hamming distance between face segmentations `s1` (computed) and `s2`
/// (reference), with `areas[f]` the weight of face `f` (normally
/// [`bfg_mesh::TriMesh::face_areas`]).
///
/// With `I_ij` = total area of the faces in segment `i` of `s1` and `j` of
/// `s2`, and `A` the total area:
/// `D12 = A − Σ_j max_i I_ij`, `D21 = A − Σ_i max_j I_ij`,
/// `Rm = D12 / A`, `Rf = D21 / A`, `HD = (Rm + Rf) / 2`.
/// So `Rm(s1, s2) = Rf(s2, s1)`; a single segment `s1` has `Rm = 0`, a
/// segment per face has `Rf = 0`. Tiny negative values from rounding are
/// clamped to 0.
///
/// When `A` is 0 (no faces, or only zero weights) there is no area to
/// disagree on and all three are 0. Labels are arbitrary (see
/// [`super::relabel`]). Cost O(n log n) for the relabelling, then O(n + k1 + k2).
///
/// # Panics
/// If the three slices differ in length.
///
/// ```
/// // Two faces of equal area; s1 merges them, s2 keeps them apart.
/// let h = bfg_eval::metrics::hamming(&[1.0, 1.0], &[0, 0], &[0, 1]);
/// assert_eq!((h.rm, h.rf, h.hd), (0.0, 0.5, 0.25));
/// ```
pub fn hamming(areas: &[f64], s1: &[u32], s2: &[u32]) -> Hamming {
    assert_eq!(areas.len(), s1.len(), "one area per label of s1");
    let table = Contingency::new(&Dense::new(s1), &Dense::new(s2), Some(areas));
    from_table(&table)
}

/// [`hamming`] from a contingency table built with areas.
pub(crate) fn from_table(t: &Contingency) -> Hamming {
    let mut max_over_i = vec![0f64; t.size2.len()];
    let mut max_over_j = vec![0f64; t.size1.len()];
    let mut total = 0.0;
    for e in &t.entries {
        total += e.area;
        let (i, j) = (e.i as usize, e.j as usize);
        max_over_i[j] = max_over_i[j].max(e.area);
        max_over_j[i] = max_over_j[i].max(e.area);
    }
    if total <= 0.0 {
        return Hamming {
            rm: 0.0,
            rf: 0.0,
            hd: 0.0,
        };
    }
    let d12 = (total - max_over_i.iter().sum::<f64>()).max(0.0);
    let d21 = (total - max_over_j.iter().sum::<f64>()).max(0.0);
    let (rm, rf) = (d12 / total, d21 / total);
    Hamming {
        rm,
        rf,
        hd: (rm + rf) / 2.0,
    }
}
