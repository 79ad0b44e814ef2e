//! Each segment's area as faces change sides, for the share limit of the
//! boundary snap ([`super::SnapOptions::max_share`], decision D94).

use bfg::NONE;

use crate::TriMesh;

/// Each segment's area, kept up to date as faces change sides. Labels are
/// indexed densely: by the label itself when every label is below the
/// face count (every segmentation's are), otherwise by its rank among the
/// distinct labels (sorted once, O(F log F)), so sparse ids cost O(log K)
/// per look-up instead of a sum over all faces per piece, and give the
/// same areas, bit for bit, as the same labels renamed `0..K` in order.
pub(super) struct SegmentAreas {
    share: f64,
    /// The distinct labels in increasing order when they are sparse, else
    /// empty (a label is its own index).
    ids: Vec<u32>,
    /// Area by label index, when the limit is on.
    area: Vec<f64>,
    /// Face areas ([`TriMesh::face_areas`]), when the limit is on.
    face: Vec<f64>,
}

impl SegmentAreas {
    /// The areas of `labels`' segments; nothing is computed when `share`
    /// is not a finite non-negative number (the limit is off). O(F), or
    /// O(F log F) for sparse labels.
    pub(super) fn new(mesh: &TriMesh, labels: &[u32], share: f64) -> SegmentAreas {
        let mut areas = SegmentAreas {
            share,
            ids: Vec::new(),
            area: Vec::new(),
            face: Vec::new(),
        };
        if !(share >= 0.0 && share.is_finite()) {
            return areas;
        }
        areas.face = mesh.face_areas();
        let Some(max) = labels.iter().copied().filter(|&l| l != NONE).max() else {
            return areas;
        };
        let count = if (max as usize) < labels.len() {
            max as usize + 1
        } else {
            areas.ids = labels.iter().copied().filter(|&l| l != NONE).collect();
            areas.ids.sort_unstable();
            areas.ids.dedup();
            areas.ids.len()
        };
        areas.area = vec![0.0; count];
        for (f, &l) in labels.iter().enumerate() {
            if let Some(i) = areas.index(l) {
                areas.area[i] += areas.face[f];
            }
        }
        areas
    }

    /// Label `l`'s index into `area` (`None` for `NONE` or an unknown
    /// label).
    fn index(&self, l: u32) -> Option<usize> {
        if l == NONE {
            None
        } else if self.ids.is_empty() {
            Some(l as usize).filter(|&i| i < self.area.len())
        } else {
            self.ids.binary_search(&l).ok()
        }
    }

    /// The most area segment `l` may put into a band (`+∞` with the limit
    /// off).
    pub(super) fn limit(&self, l: u32) -> f64 {
        if self.face.is_empty() {
            return f64::INFINITY;
        }
        self.share * self.index(l).map_or(0.0, |i| self.area[i])
    }

    /// Face `f`'s area when the limit is on (the same bits as
    /// [`super::Dual`] computes), else `None`.
    pub(super) fn face(&self, f: usize) -> Option<f64> {
        self.face.get(f).copied()
    }

    /// Face `f` goes from segment `from` to `to`.
    pub(super) fn moved(&mut self, f: usize, from: u32, to: u32) {
        if from == to || self.face.is_empty() {
            return;
        }
        if let (Some(i), Some(j)) = (self.index(from), self.index(to)) {
            self.area[i] -= self.face[f];
            self.area[j] += self.face[f];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sparse ids are ranked once and then behave, bit for bit, as the
    /// same labels renamed `0..K` in order: the same limits before and
    /// after faces move.
    #[test]
    fn sparse_ids_have_the_areas_of_their_ranks() {
        let m = crate::shapes::tetrahedron();
        let total: f64 = m.face_areas().iter().sum();
        let dense = [0, 0, 1, NONE];
        let sparse = [7, 7, 1_000_000, NONE];
        let (mut d, mut s) = (
            SegmentAreas::new(&m, &dense, 0.5),
            SegmentAreas::new(&m, &sparse, 0.5),
        );
        assert!(d.ids.is_empty());
        assert_eq!(s.ids, [7, 1_000_000]);
        let a = m.face_areas();
        assert_eq!(d.limit(0), 0.5 * (a[0] + a[1]));
        assert_eq!(d.limit(1), 0.5 * a[2]);
        for (x, y) in [(0, 7), (1, 1_000_000)] {
            assert_eq!(d.limit(x).to_bits(), s.limit(y).to_bits());
        }
        d.moved(1, 0, 1);
        s.moved(1, 7, 1_000_000);
        for (x, y) in [(0, 7), (1, 1_000_000)] {
            assert_eq!(d.limit(x).to_bits(), s.limit(y).to_bits());
        }
        assert!((d.limit(0) + d.limit(1) - 0.5 * (total - a[3])).abs() < 1e-12);
        // An id no face has holds nothing; the limit off is +∞.
        assert_eq!(s.limit(8), 0.0);
        assert_eq!(
            SegmentAreas::new(&m, &sparse, f64::INFINITY).limit(7),
            f64::INFINITY
        );
    }
}
