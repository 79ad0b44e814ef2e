//! Disjoint sets (union–find): the one copy the core and the adapters use.
//!
//! With [`union`], roots are always the *smallest* element of their set, so
//! the partition's representatives do not depend on the order of unions — a
//! property the BFG's front numbering relies on (`docs/algorithms.md`,
//! "Fronts"). Finds halve paths; with union by minimum a sequence of `m`
//! operations on `n` elements costs O(m log n) in the worst case and close
//! to O(m) in practice (the sets here are mesh levels and patches).
//! [`UnionFind::union_into`] is the one exception: a directed union that
//! keeps a chosen root, for merges where the representative carries
//! meaning (refinement merging a small segment into a chosen neighbour).
//!
//! The functions work on any parent storage through [`Parents`], so the BFG
//! construction can keep each vertex's parent packed beside its level (one
//! cache line per visit) while everyone else uses the plain [`UnionFind`].

/// Storage of a parent pointer per element.
pub trait Parents {
    /// The parent of `x` (`x` itself for a root).
    fn parent(&self, x: u32) -> u32;
    /// Sets the parent of `x`.
    fn set_parent(&mut self, x: u32, p: u32);
}

impl Parents for [u32] {
    #[inline]
    fn parent(&self, x: u32) -> u32 {
        self[x as usize]
    }
    #[inline]
    fn set_parent(&mut self, x: u32, p: u32) {
        self[x as usize] = p;
    }
}

/// `[other, parent]` pairs: the parent is the second entry.
impl Parents for [[u32; 2]] {
    #[inline]
    fn parent(&self, x: u32) -> u32 {
        self[x as usize][1]
    }
    #[inline]
    fn set_parent(&mut self, x: u32, p: u32) {
        self[x as usize][1] = p;
    }
}

/// The root of `x`, halving the path on the way. O(log n) amortised.
///
/// # Panics
/// When `x` or a parent on its path is out of range.
#[inline]
pub fn find<P: Parents + ?Sized>(uf: &mut P, mut x: u32) -> u32 {
    loop {
        let p = uf.parent(x);
        if p == x {
            return x;
        }
        let gp = uf.parent(p);
        uf.set_parent(x, gp);
        x = gp;
    }
}

/// Joins the sets of `a` and `b` under the smaller of their roots; `true`
/// when they were apart. O(log n) amortised.
#[inline]
pub fn union<P: Parents + ?Sized>(uf: &mut P, a: u32, b: u32) -> bool {
    let (ra, rb) = (find(uf, a), find(uf, b));
    if ra < rb {
        uf.set_parent(rb, ra);
    } else if rb < ra {
        uf.set_parent(ra, rb);
    }
    ra != rb
}

/// Disjoint sets over `0..n`, each represented by its smallest element
/// (unless joined with [`UnionFind::union_into`], which keeps the root it is
/// given).
///
/// ```
/// let mut uf = bfg::UnionFind::new(5);
/// assert!(uf.union(3, 1));
/// assert!(uf.union(4, 3));
/// assert!(!uf.union(1, 4)); // already together
/// assert_eq!(uf.find(4), 1); // the smallest element is the root
/// assert_eq!(uf.set_count(), 3); // {0}, {1, 3, 4}, {2}
/// ```
#[derive(Clone, Debug)]
pub struct UnionFind {
    parent: Vec<u32>,
}

impl UnionFind {
    /// `n` singletons. O(n).
    ///
    /// # Panics
    /// When `n > u32::MAX`.
    pub fn new(n: usize) -> UnionFind {
        assert!(
            n <= u32::MAX as usize,
            "UnionFind: more than u32::MAX elements"
        );
        UnionFind {
            parent: (0..n as u32).collect(),
        }
    }

    /// Number of elements. O(1).
    pub fn len(&self) -> usize {
        self.parent.len()
    }

    /// `true` when there are no elements. O(1).
    pub fn is_empty(&self) -> bool {
        self.parent.is_empty()
    }

    /// The root of the set holding `x`: its smallest element unless the set
    /// was joined by [`UnionFind::union_into`]. O(log n) amortised.
    ///
    /// # Panics
    /// When `x >= len()`.
    #[inline]
    pub fn find(&mut self, x: usize) -> usize {
        find(&mut self.parent[..], x as u32) as usize
    }

    /// Joins the sets of `a` and `b` under the smaller of their roots;
    /// `true` when they were apart. O(log n) amortised.
    ///
    /// # Panics
    /// When `a` or `b` is `>= len()`.
    #[inline]
    pub fn union(&mut self, a: usize, b: usize) -> bool {
        union(&mut self.parent[..], a as u32, b as u32)
    }

    /// Joins the set of `a` *into* the set of `b`: the root of `b`'s set
    /// becomes the root of both, whichever is smaller (so, unlike
    /// [`UnionFind::union`], the smallest-element property no longer holds
    /// for that set). `true` when they were apart; nothing changes when
    /// they were together. O(log n) amortised.
    ///
    /// # Panics
    /// When `a` or `b` is `>= len()`.
    ///
    /// ```
    /// let mut uf = bfg::UnionFind::new(4);
    /// assert!(uf.union_into(0, 3));
    /// assert_eq!(uf.find(0), 3); // the root of 3's set, not the smallest
    /// assert!(uf.union_into(3, 2));
    /// assert_eq!((uf.find(0), uf.find(3)), (2, 2));
    /// assert!(!uf.union_into(2, 0)); // already together: roots unchanged
    /// assert_eq!(uf.find(0), 2);
    /// ```
    #[inline]
    pub fn union_into(&mut self, a: usize, b: usize) -> bool {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.parent[ra] = rb as u32;
        }
        ra != rb
    }

    /// Number of disjoint sets. O(n).
    pub fn set_count(&self) -> usize {
        (0..self.parent.len())
            .filter(|&x| self.parent[x] as usize == x)
            .count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packed_and_plain_agree() {
        let pairs = [(5, 2), (7, 5), (1, 0), (6, 7), (3, 3)];
        let mut plain = UnionFind::new(8);
        let mut packed: Vec<[u32; 2]> = (0..8).map(|v| [99, v]).collect();
        for (a, b) in pairs {
            plain.union(a, b);
            union(&mut packed[..], a as u32, b as u32);
        }
        for x in 0..8 {
            assert_eq!(plain.find(x) as u32, find(&mut packed[..], x as u32));
            assert_eq!(packed[x][0], 99, "the other entry is untouched");
        }
        assert_eq!(plain.find(6), 2);
        assert_eq!(plain.find(1), 0);
        assert_eq!(plain.set_count(), 4); // {0,1} {2,5,6,7} {3} {4}
        assert!(UnionFind::new(0).is_empty());
    }
}
