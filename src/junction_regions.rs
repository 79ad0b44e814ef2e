//! Junction regions of a curve-skeleton (docs/skeleton.md#junction-regions):
//! junction nodes grouped when one lies within the other's tube radius along
//! the skeleton, so that a branching that the BFS resolved as several
//! junction fronts a step or two apart (an octopus's hub, a shoulder) counts
//! once.

use crate::bfg::FrontKind;
use crate::skeleton::Skeleton;
use crate::union_find::UnionFind;
use crate::vec3::dist;

impl Skeleton {
    /// Groups the junction nodes into *regions* and returns `(count, label)`:
    /// `label[i]` is node `i`'s region (numbered `0..count` by smallest
    /// junction node) for a junction node, [`crate::NONE`] for any other.
    ///
    /// Two junctions `a`, `b` joined by a chain of non-junction nodes of
    /// degree 2 (or by an edge) are in one region when the chain's length
    /// (Euclidean, along the smoothed positions) is at most
    /// `factor · max(radius(a), radius(b))`; regions are the transitive
    /// closure. With `factor = 1` this reads "`b`'s node lies inside `a`'s
    /// tube": the two are one branching of the shape, resolved by the BFS as
    /// several fronts because the branches leave at slightly different
    /// distances. Lengths and radii are both in the mesh's units, so the
    /// grouping does not depend on how finely the surface is meshed (unlike a
    /// rule counting fronts). `factor ≤ 0` groups only junctions at distance
    /// 0, NaN none, and `f64::INFINITY` every pair joined by such a chain. A chain that returns to the junction it left (a loop) is
    /// not a join.
    ///
    /// Cost: O(F + E): every chain is walked once from each end.
    ///
    /// ```
    /// use bfg::{Bfg, Csr, Skeleton, SkeletonOptions};
    /// // Two junctions (fronts of vertices 1 and 2) one unit apart, each with
    /// // two branches; the junctions' radius is 0 here, so a factor groups
    /// // them only when the chain has length 0.
    /// let g = Csr::from_edges(6, [(0, 1), (1, 2), (1, 3), (2, 4), (2, 5)]).unwrap();
    /// let pos: Vec<[f64; 3]> = (0..6).map(|i| [i as f64, 0.0, 0.0]).collect();
    /// let s = Skeleton::new(&Bfg::new(&g, &[3, 0]).unwrap(), &pos, &SkeletonOptions { iterations: 0, ..Default::default() });
    /// let (count, _) = s.junction_regions(1.0);
    /// assert_eq!(count, s.kinds().iter().filter(|k| **k == bfg::FrontKind::Junction).count());
    /// ```
    pub fn junction_regions(&self, factor: f64) -> (usize, Vec<u32>) {
        let n = self.node_count();
        let kinds = self.kinds();
        let pos = self.positions();
        let radii = self.radii();
        let is_j = |i: usize| kinds[i] == FrontKind::Junction;
        let mut uf = UnionFind::new(n);
        for j in (0..n).filter(|&j| is_j(j)) {
            for &s in self.neighbors(j) {
                let (mut prev, mut cur) = (j, s as usize);
                let mut len = dist(pos[j], pos[cur]);
                while !is_j(cur) && self.neighbors(cur).len() == 2 {
                    let nb = self.neighbors(cur);
                    let next = if nb[0] as usize == prev { nb[1] } else { nb[0] } as usize;
                    len += dist(pos[cur], pos[next]);
                    (prev, cur) = (cur, next);
                    if cur == j {
                        break;
                    }
                }
                let limit = if factor == f64::INFINITY {
                    f64::INFINITY
                } else {
                    factor * radii[j].max(radii[cur])
                };
                if cur != j && is_j(cur) && len <= limit {
                    uf.union(j, cur);
                }
            }
        }
        let mut label = vec![crate::NONE; n];
        let mut count = 0u32;
        for i in (0..n).filter(|&i| is_j(i)) {
            let r = uf.find(i);
            if r == i {
                label[i] = count;
                count += 1;
            } else {
                label[i] = label[r];
            }
        }
        (count as usize, label)
    }
}

#[cfg(test)]
mod tests {
    use crate::{Bfg, Csr, FrontKind, Skeleton, SkeletonOptions};

    /// Seed 0; junction front A = {1, 2} at x = 1, y = ±0.5 (radius 0.5),
    /// with a branch 5 – 8; junction front B = {3, 4} at x = `bx`,
    /// y = ±`bh` (radius `bh`), with branches 6 – 9 and 7 – 10.
    fn two_junctions(bx: f64, bh: f64) -> Skeleton {
        let e = [
            (0, 1),
            (0, 2),
            (1, 2),
            (1, 3),
            (2, 4),
            (3, 4),
            (1, 5),
            (5, 8),
            (3, 6),
            (6, 9),
            (4, 7),
            (7, 10),
        ];
        let g = Csr::from_edges(11, e).unwrap();
        let mut pos = vec![[0.0; 3]; 11];
        pos[1] = [1.0, 0.5, 0.0];
        pos[2] = [1.0, -0.5, 0.0];
        pos[3] = [bx, bh, 0.0];
        pos[4] = [bx, -bh, 0.0];
        pos[5] = [1.0, 2.0, 5.0];
        pos[8] = [1.0, 2.0, 6.0];
        pos[6] = [bx + 1.0, bh, 0.0];
        pos[9] = [bx + 2.0, bh, 0.0];
        pos[7] = [bx + 1.0, -bh, 0.0];
        pos[10] = [bx + 2.0, -bh, 0.0];
        let b = Bfg::new(&g, &[0]).unwrap();
        let s = Skeleton::new(
            &b,
            &pos,
            &SkeletonOptions {
                iterations: 0,
                ..Default::default()
            },
        );
        let j: Vec<usize> = (0..s.node_count())
            .filter(|&i| s.kinds()[i] == FrontKind::Junction)
            .collect();
        assert_eq!(j.len(), 2, "A and B are the junctions");
        s
    }

    #[test]
    fn adjacent_junctions_inside_each_others_tube_are_one_region() {
        // B's centroid (1.4, 0) is 0.4 from A's (1, 0); B's radius is 1.
        let s = two_junctions(1.4, 1.0);
        let (count, label) = s.junction_regions(1.0);
        assert_eq!(count, 1);
        let j: Vec<u32> = label
            .iter()
            .copied()
            .filter(|&l| l != crate::NONE)
            .collect();
        assert_eq!(j, vec![0, 0]);
        // 0.4 > 0.3 · 1: apart.
        assert_eq!(s.junction_regions(0.3).0, 2);
    }

    #[test]
    fn distant_junctions_stay_apart() {
        // 2 apart, radii 0.5: apart at factor 1, together from factor 4.
        let s = two_junctions(3.0, 0.5);
        assert_eq!(s.junction_regions(1.0).0, 2);
        assert_eq!(s.junction_regions(3.9).0, 2);
        assert_eq!(s.junction_regions(4.0).0, 1);
        assert_eq!(s.junction_regions(f64::NAN).0, 2);
    }

    #[test]
    fn no_junction_no_region() {
        let g = Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
        let pos = vec![[0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
        let s = Skeleton::new(
            &Bfg::new(&g, &[0]).unwrap(),
            &pos,
            &SkeletonOptions::default(),
        );
        assert_eq!(s.junction_regions(1.0), (0, vec![crate::NONE; 3]));
    }
}
