//! `Skeleton::junction_regions` against a naive reference on random graphs
//! (docs/skeleton.md#junction-regions).

use bfg::{Bfg, Csr, FrontKind, Skeleton, SkeletonOptions, UnionFind};
use proptest::prelude::*;

/// Regions with an unbounded factor, naively: union every junction and
/// every non-junction node of degree 2 along their edges; a region is a
/// component holding a junction.
fn unbounded_reference(s: &Skeleton) -> usize {
    let n = s.node_count();
    let inner = |i: usize| s.kinds()[i] == FrontKind::Junction || s.neighbors(i).len() == 2;
    let mut uf = UnionFind::new(n);
    for &[a, b] in s.edges() {
        if inner(a as usize) && inner(b as usize) {
            uf.union(a as usize, b as usize);
        }
    }
    let mut roots: Vec<usize> = (0..n)
        .filter(|&i| s.kinds()[i] == FrontKind::Junction)
        .map(|i| uf.find(i))
        .collect();
    roots.sort_unstable();
    roots.dedup();
    roots.len()
}

fn skeleton(n: usize, edges: &[(usize, usize)], pos: &[[f64; 3]]) -> Skeleton {
    let g = Csr::from_edges(n, edges.iter().copied()).unwrap();
    let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
    let p: Vec<[f64; 3]> = (0..b.vertex_count()).map(|v| pos[v % pos.len()]).collect();
    Skeleton::new(&b, &p, &SkeletonOptions::default())
}

proptest! {
    #[test]
    fn regions_match_the_reference_and_shrink_with_the_factor(
        n in 2usize..60,
        raw in prop::collection::vec((0usize..60, 0usize..60), 1..150),
        pos in prop::collection::vec(prop::array::uniform3(-10.0f64..10.0), 60),
    ) {
        let edges: Vec<(usize, usize)> = raw
            .into_iter()
            .map(|(a, b)| (a % n, b % n))
            .filter(|(a, b)| a != b)
            .collect();
        let s = skeleton(n, &edges, &pos);
        let junctions = s.kinds().iter().filter(|k| **k == FrontKind::Junction).count();
        let mut last = usize::MAX;
        for f in [0.0, 0.5, 1.0, 2.0, 8.0, f64::INFINITY] {
            let (count, label) = s.junction_regions(f);
            prop_assert!(count <= junctions);
            prop_assert!(count <= last, "regions grow with the factor");
            last = count;
            // Labels: exactly the junctions, numbered 0..count in order of
            // first appearance.
            let mut next = 0u32;
            for (i, &l) in label.iter().enumerate() {
                if s.kinds()[i] == FrontKind::Junction {
                    prop_assert!(l < count as u32 && l <= next);
                    if l == next { next += 1; }
                } else {
                    prop_assert_eq!(l, bfg::NONE);
                }
            }
        }
        prop_assert_eq!(s.junction_regions(f64::INFINITY).0, unbounded_reference(&s));
    }
}
