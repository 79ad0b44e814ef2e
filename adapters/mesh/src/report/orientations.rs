//! Consistent windings of faces, for the orientability test of the mesh
//! report.

use bfg::UnionFind;

/// Which faces must be wound alike and which oppositely, for the
/// orientability test: a union–find over two copies of every face, `2 f`
/// (face `f` as wound) and `2 f + 1` (face `f` flipped). "`f` and `g` differ"
/// joins `2 f` with `2 g + 1` and `2 f + 1` with `2 g`; "alike" joins `2 f`
/// with `2 g` and `2 f + 1` with `2 g + 1`. A component is non-orientable
/// exactly when some `2 f` ends up with `2 f + 1`, i.e. when a relation
/// contradicts what the earlier ones imply. This is the shared
/// [`UnionFind`] on `2 F` elements (8 bytes per face, about what a
/// union–find with a parity bit and a size per element takes), so no
/// second union–find implementation is needed.
pub(super) struct Orientations {
    copies: UnionFind,
}

impl Orientations {
    /// `faces` faces, nothing known. O(F).
    pub(super) fn new(faces: usize) -> Self {
        Orientations {
            copies: UnionFind::new(2 * faces),
        }
    }

    /// Records that faces `a` and `b` must be wound oppositely (`differ`) or
    /// alike; returns `false` when that contradicts what is already known
    /// (and then records nothing). O(log F) amortised.
    pub(super) fn relate(&mut self, a: usize, b: usize, differ: bool) -> bool {
        // The copy of `b` that must equal `a` as wound, and the other one.
        let same = 2 * b + usize::from(differ);
        let other = same ^ 1;
        if self.copies.find(2 * a) == self.copies.find(other) {
            return false;
        }
        self.copies.union(2 * a, same);
        self.copies.union(2 * a + 1, other);
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    proptest::proptest! {
        /// `Orientations` answers like a naive parity labelling that
        /// relabels a whole class on every join.
        #[test]
        fn orientations_match_a_naive_parity_labelling(
            n in 1usize..12,
            relations in proptest::collection::vec((0usize..12, 0usize..12, proptest::bool::ANY), 0..40),
        ) {
            let mut fast = Orientations::new(n);
            let mut class: Vec<usize> = (0..n).collect();
            let mut flip = vec![false; n];
            for (a, b, differ) in relations {
                let (a, b) = (a % n, b % n);
                let expected = if class[a] == class[b] {
                    (flip[a] ^ flip[b]) == differ
                } else {
                    let (from, to, adjust) = (class[b], class[a], flip[a] ^ flip[b] ^ differ);
                    for y in 0..n {
                        if class[y] == from {
                            class[y] = to;
                            flip[y] ^= adjust;
                        }
                    }
                    true
                };
                proptest::prop_assert_eq!(fast.relate(a, b, differ), expected);
            }
        }
    }
}
