//! Relabelling of face segmentations to dense ids `0..k−1`: [`relabel`] for
//! any ordered id type and the crate-internal `Dense` for `u32` labels, the
//! input of the contingency table. Only the partition of the faces matters,
//! not the label values.

/// Relabels arbitrary segment ids to `0..k−1`, keeping their order: the
/// smallest id becomes 0, the next smallest 1, and so on. Returns the new
/// labels and `k`, the number of distinct ids.
///
/// Works for any ordered id type (`u32` labels of a computed segmentation,
/// `i64` ids read from a `.seg` file…). Cost: O(n log n) time, O(n) memory.
/// An empty slice gives `(vec![], 0)`.
///
/// # Panics
/// If there are more than `u32::MAX` distinct ids.
///
/// ```
/// let (labels, k) = bfg_eval::metrics::relabel(&[7i64, -1, 7, 40]);
/// assert_eq!(labels, vec![1, 0, 1, 2]);
/// assert_eq!(k, 3);
/// ```
pub fn relabel<L: Ord + Copy>(labels: &[L]) -> (Vec<u32>, usize) {
    let mut ids = labels.to_vec();
    ids.sort_unstable();
    ids.dedup();
    assert!(
        ids.len() <= u32::MAX as usize,
        "relabel: more than u32::MAX distinct segment ids"
    );
    let dense = labels
        .iter()
        .map(|l| ids.binary_search(l).expect("id is in the sorted list") as u32)
        .collect();
    (dense, ids.len())
}

/// A segmentation relabelled to `0..k−1` (see [`relabel`]).
#[derive(Clone, Debug)]
pub(crate) struct Dense {
    pub(crate) labels: Vec<u32>,
    pub(crate) k: usize,
}

impl Dense {
    /// The same result as [`relabel`]; in O(n + max) with a lookup table
    /// when the largest label is below `4n + 64`, else by sorting.
    pub(crate) fn new(labels: &[u32]) -> Dense {
        let max = labels.iter().copied().max().unwrap_or(0) as usize;
        if max >= 4 * labels.len() + 64 {
            let (labels, k) = relabel(labels);
            return Dense { labels, k };
        }
        let mut id = vec![u32::MAX; max + 1];
        for &l in labels {
            id[l as usize] = 0;
        }
        let mut k = 0u32;
        for slot in id.iter_mut().filter(|s| **s == 0) {
            *slot = k;
            k += 1;
        }
        Dense {
            labels: labels.iter().map(|&l| id[l as usize]).collect(),
            k: k as usize,
        }
    }
}
