//! The sparse contingency table of two face segmentations, shared by the
//! count- and area-based metrics (Hamming, Rand index, GCE/LCE).

use super::dense::Dense;

/// The sparse contingency table of two dense segmentations of the same `n`
/// faces: one entry per non-empty intersection `(i, j)` of segment `i` of the
/// first and `j` of the second, with its face count and (optional) area.
///
/// Built in O(n + k1 + k2) with a counting sort on the first labels and a
/// dense scratch row over the second labels that is reset after each group.
pub(crate) struct Contingency {
    /// Number of faces.
    pub(crate) n: usize,
    /// Segment sizes of the first segmentation (`s_i`).
    pub(crate) size1: Vec<u64>,
    /// Segment sizes of the second segmentation (`t_j`).
    pub(crate) size2: Vec<u64>,
    /// Entries `(i, j, n_ij, I_ij)`, grouped by `i`.
    pub(crate) entries: Vec<Entry>,
}

/// One non-empty cell of a [`Contingency`] table.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Entry {
    /// Segment of the first segmentation.
    pub(crate) i: u32,
    /// Segment of the second segmentation.
    pub(crate) j: u32,
    /// `n_ij`, the number of faces in both.
    pub(crate) count: u64,
    /// `I_ij`, their total area (0 when built without areas).
    pub(crate) area: f64,
}

impl Contingency {
    /// The table of `a` against `b`; `areas` (one per face) fills
    /// [`Entry::area`], else it is 0. No faces give an empty table.
    ///
    /// # Panics
    /// If `a` and `b` differ in length, or `areas` has fewer than `n` entries.
    pub(crate) fn new(a: &Dense, b: &Dense, areas: Option<&[f64]>) -> Contingency {
        let n = a.labels.len();
        assert_eq!(n, b.labels.len(), "the two segmentations differ in length");
        // Counting sort of the faces by their first label.
        let mut size1 = vec![0u64; a.k];
        for &i in &a.labels {
            size1[i as usize] += 1;
        }
        let mut size2 = vec![0u64; b.k];
        for &j in &b.labels {
            size2[j as usize] += 1;
        }
        let mut start = Vec::with_capacity(a.k + 1);
        let mut acc = 0usize;
        start.push(0);
        for &s in &size1 {
            acc += s as usize;
            start.push(acc);
        }
        let mut fill = start.clone();
        let mut order = vec![0u32; n];
        for (f, &i) in a.labels.iter().enumerate() {
            order[fill[i as usize]] = f as u32;
            fill[i as usize] += 1;
        }
        // One scratch row over the second labels, reset after each group.
        let mut count = vec![0u64; b.k];
        let mut area = vec![0f64; b.k];
        let mut touched: Vec<u32> = Vec::new();
        let mut entries = Vec::new();
        for i in 0..a.k {
            for &f in &order[start[i]..start[i + 1]] {
                let j = b.labels[f as usize];
                if count[j as usize] == 0 {
                    touched.push(j);
                }
                count[j as usize] += 1;
                if let Some(w) = areas {
                    area[j as usize] += w[f as usize];
                }
            }
            touched.sort_unstable();
            for &j in &touched {
                entries.push(Entry {
                    i: i as u32,
                    j,
                    count: count[j as usize],
                    area: area[j as usize],
                });
                count[j as usize] = 0;
                area[j as usize] = 0.0;
            }
            touched.clear();
        }
        Contingency {
            n,
            size1,
            size2,
            entries,
        }
    }
}
