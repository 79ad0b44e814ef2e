//! Checkers of the SPEC invariants, shared by the property tests
//! (`tests/props.rs`) and the fuzz targets (`fuzz/fuzz_targets/core.rs`
//! includes this file and `reference.rs` with `#[path]`). They panic on a
//! violation, so proptest shrinks the case and libFuzzer saves it.
//!
//! - [`check_bfg`]: SPEC §2 I1, I2, I3, I5 and the kinds, against the naive
//!   reference, and §3 distillation against the reference distillation.
//! - [`check_analysis`]: the per-component drivers (§4): every vertex covered,
//!   one BFG component per graph component, `vert(f)` a partition.
//! - [`check_segmentation`] (§5.1) and [`check_skeleton`] (§5.2).

use std::collections::BTreeSet;

use bfg::{Analysis, Bfg, Csr, FrontKind, Segmentation, Skeleton, NONE};

use crate::reference::{adjacency, as_reference, reference_bfg, reference_distill};

/// Cycle rank `E − V + C` of a graph on `n_fronts` vertices, by a union–find
/// of its own (not the crate's).
pub fn cycle_rank(n_fronts: usize, edges: &BTreeSet<(u32, u32)>) -> usize {
    let mut p: Vec<usize> = (0..n_fronts).collect();
    fn find(p: &mut [usize], x: usize) -> usize {
        let mut x = x;
        while p[x] != x {
            x = p[x];
        }
        x
    }
    let mut c = n_fronts;
    for &(a, b) in edges {
        let (ra, rb) = (find(&mut p, a as usize), find(&mut p, b as usize));
        if ra != rb {
            p[ra] = rb;
            c -= 1;
        }
    }
    edges.len() + c - n_fronts
}

/// `vert(f)` over the fronts of `b` partitions exactly the vertices `b`
/// reached, and `front_of` agrees.
pub fn check_vert_partition(b: &Bfg) {
    let n = b.vertex_count();
    let mut seen = vec![false; n];
    for f in 0..b.front_count() {
        for v in b.vert(f) {
            assert!(!seen[v as usize], "vertex {v} in two fronts");
            seen[v as usize] = true;
            assert_eq!(b.front_of(v as usize), Some(f));
        }
    }
    let unreached: BTreeSet<u32> = b.unreached().iter().copied().collect();
    for v in 0..n {
        assert_eq!(seen[v], !unreached.contains(&(v as u32)), "vertex {v}");
    }
}

/// Builds the BFG of `edges` on `n` vertices from `seeds` and checks I1–I3,
/// I5, the kinds and the distillation (§3) against the naive reference.
pub fn check_bfg(n: usize, edges: &[(usize, usize)], seeds: &[usize]) {
    let g = Csr::from_edges(n, edges.iter().copied()).unwrap();
    let adj = adjacency(n, edges);
    let fast = Bfg::new(&g, seeds).unwrap();
    let naive = reference_bfg(&adj, seeds);
    // Same fronts, numbering, levels and edges as the reference (I1, I2).
    assert_eq!(as_reference(&fast), naive);

    // I1 directly: partition of the reached vertices, no edge inside a level
    // between two fronts.
    let mut seen = vec![false; n];
    for f in 0..fast.front_count() {
        for &v in fast.core(f) {
            assert!(!seen[v as usize]);
            seen[v as usize] = true;
            assert_eq!(fast.front_of(v as usize), Some(f));
        }
    }
    for v in 0..n {
        assert_eq!(seen[v], fast.level(v).is_some());
        assert_eq!(!seen[v], fast.unreached().contains(&(v as u32)));
    }
    for (u, w) in g.edges() {
        if let (Some(lu), Some(lw)) = (fast.level(u), fast.level(w)) {
            assert!(lu.abs_diff(lw) <= 1);
            if lu == lw {
                assert_eq!(fast.front_of(u), fast.front_of(w));
            } else {
                // I2: the edge is a front edge.
                let (a, b) = if lu < lw { (u, w) } else { (w, u) };
                let e = [
                    fast.front_of(a).unwrap() as u32,
                    fast.front_of(b).unwrap() as u32,
                ];
                assert!(fast.edges().binary_search(&e).is_ok());
            }
        }
    }
    // Kinds by degree.
    for f in 0..fast.front_count() {
        assert_eq!(
            fast.kind(f),
            FrontKind::from_degree(fast.front_neighbors(f).len())
        );
    }
    // I3: BFG components = seeded graph components.
    let comps = bfg::Components::new(&g);
    let seeded: BTreeSet<u32> = seeds.iter().map(|&s| comps.of[s]).collect();
    assert_eq!(fast.component_count(), seeded.len());
    // I5: loops are the cycle rank.
    assert_eq!(fast.loops(), cycle_rank(fast.front_count(), &naive.edges));

    // Distillation against the reference; loops preserved; σ rounds never
    // trim the longest cap segment; vert(f) partitions the reached vertices.
    let d = fast.distill();
    let (rd, rounds) = reference_distill(&naive, &vec![0; naive.fronts.len()]);
    assert_eq!(as_reference(&d.bfg), rd);
    assert_eq!(d.rounds, rounds);
    assert!(d.rounds >= 1);
    assert_eq!(d.bfg.loops(), fast.loops());
    for t in d.trace.iter().filter(|t| t.round > 0) {
        let max = *t.lengths.iter().max().unwrap();
        for (l, cut) in t.lengths.iter().zip(&t.trimmed) {
            if *l == max {
                assert!(!cut, "a σ round trimmed a longest cap segment");
            }
        }
    }
    check_vert_partition(&d.bfg);
    // A BFG without junctions is never trimmed.
    if fast.kind_counts()[3] == 0 {
        assert_eq!(&d.bfg, &fast);
    }
}

/// The per-component drivers (§4) on `g`: every vertex covered, one BFG
/// component and one run per graph component, fronts component by
/// component, kinds by degree, `vert(f)` a partition, `distill_rounds` the
/// maximum over the components.
pub fn check_analysis(g: &Csr, a: &Analysis) {
    let comps = bfg::Components::new(g);
    assert!(a.bfg.unreached().is_empty());
    assert_eq!(a.bfg.vertex_count(), g.vertex_count());
    assert_eq!(a.bfg.component_count(), comps.count());
    assert_eq!(a.components.len(), comps.count());
    let groups: Vec<u32> = (0..a.bfg.front_count())
        .map(|f| a.bfg.front_group(f))
        .collect();
    assert!(groups.windows(2).all(|w| w[0] <= w[1]));
    for f in 0..a.bfg.front_count() {
        assert_eq!(
            a.bfg.kind(f),
            FrontKind::from_degree(a.bfg.front_neighbors(f).len())
        );
    }
    check_vert_partition(&a.bfg);
    let max = a.components.iter().map(|c| c.distill_rounds).max();
    assert_eq!(a.distill_rounds, max.unwrap_or(a.distill_rounds));
    assert!(a.components.iter().all(|c| c.distill_rounds >= 1));
}

/// A segmentation of `b` (§5.1): labels in range, `NONE` exactly on the
/// unreached vertices, every vertex labelled as its front's segment unless
/// that front's vertices were re-labelled (absorption, refinement), segments
/// numbered compactly with at least one vertex each.
pub fn check_segmentation(b: &Bfg, s: &Segmentation) {
    let k = s.segment_count();
    assert_eq!(s.labels.len(), b.vertex_count());
    assert_eq!(s.front_segment.len(), b.front_count());
    assert_eq!(s.kinds.len(), k);
    let mut used = vec![false; k];
    for (v, &l) in s.labels.iter().enumerate() {
        match b.front_of(v) {
            None => assert_eq!(l, NONE, "unreached vertex {v} labelled"),
            Some(_) => {
                assert!((l as usize) < k, "label {l} of vertex {v} >= {k}");
                used[l as usize] = true;
            }
        }
    }
    assert!(used.iter().all(|&u| u), "a segment without vertices");
    for &fs in &s.front_segment {
        assert!(fs == NONE || (fs as usize) < k);
    }
    assert_eq!(s.kind_counts().iter().sum::<usize>(), k);
}

/// Coordinates below this magnitude keep every square and sum of squares of
/// differences finite (`(2·1e150)² · 3 < f64::MAX`), so skeleton radii and
/// lengths are finite; beyond it they may overflow to infinity, as IEEE 754
/// says (docs/robustness.md#numerical-range).
pub const FINITE_RANGE: f64 = 1e150;

/// A skeleton of `b` (§5.2): one node per front, one edge per front edge,
/// the front kinds, the BFG's loops and components; with `finite` (all
/// positions below [`FINITE_RANGE`] in magnitude) finite positions, radii
/// and length.
pub fn check_skeleton(b: &Bfg, sk: &Skeleton, finite: bool) {
    assert_eq!(sk.node_count(), b.front_count());
    assert_eq!(sk.edges(), b.edges());
    assert_eq!(sk.kinds(), b.kinds());
    assert_eq!(sk.loops(), b.loops());
    assert_eq!(sk.component_count(), b.component_count());
    assert!(sk.radii().iter().all(|r| r.is_nan() || *r >= 0.0));
    if finite {
        assert!(sk.positions().iter().flatten().all(|c| c.is_finite()));
        assert!(sk.radii().iter().all(|r| r.is_finite()));
        assert!(sk.total_length().is_finite());
    }
}
