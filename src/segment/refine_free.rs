//! The fallback cut of a junction-free chain (decision D43,
//! docs/segmentation.md#free-chain-fallback): a BFG without junctions is a
//! single chain, and when no boundary of it reaches `split_ratio` it would
//! stay one segment. At another resolution the same surface often distils
//! to a junction with tips, several segments — the largest difference
//! between resolutions measured on the benchmark. So such a chain is cut
//! once, at its strongest size change, when that reaches
//! `free_split_ratio`.

use super::refine::split_candidates;
use super::refine_options::RefineOptions;

/// The single strongest boundary of a junction-free chain's size profile
/// `s` whose window-median ratio is at least `o.free_split_ratio` (the
/// chain split's windows, minimum piece and tie-breaks), as a one-element
/// cut list; empty when `free_split_ratio` is off (NaN, infinite or ≤ 1) or
/// no boundary qualifies. `o` is in fronts (after the window scale).
/// O(n (w + m) + n log n).
pub(super) fn fallback_cut(s: &[usize], o: &RefineOptions, scratch: &mut Vec<usize>) -> Vec<usize> {
    let r = o.free_split_ratio;
    if !(r > 1.0 && r.is_finite()) {
        return Vec::new();
    }
    split_candidates(s, o.split_window, r, o.split_min_fronts, scratch)
        .first()
        .map(|c| vec![c.2])
        .unwrap_or_default()
}
