//! Unit tests of `refine.rs`.
use super::*;
use crate::graph::Csr;
use crate::segment::literal::literal;
use crate::segment::refine_options::WindowScale;

#[test]
fn tip_cut_finds_the_first_jump() {
    let o = RefineOptions {
        tip_min_fronts: 2,
        behind: 3,
        ahead: 3,
        ..RefineOptions::default()
    };
    let mut sc = Vec::new();
    // Limb of size 4, then the body from index 5. At i = 4 the median
    // ahead, of (4, 9, 9), is already 9 > 1.5 · 4: the cut comes one
    // front before the step (measured better on the benchmark: people
    // cut limbs a little before the body widens).
    assert_eq!(tip_cut(&[4, 4, 4, 4, 4, 9, 9, 9], &o, &mut sc), Some(4));
    // A single large front (noise) is not a jump: at i = 3 the median
    // of (9, 4, 4) is 4.
    assert_eq!(tip_cut(&[4, 4, 4, 9, 4, 4, 4], &o, &mut sc), None);
    // Constant size: no cut.
    assert_eq!(tip_cut(&[4; 8], &o, &mut sc), None);
    // A jump before tip_min_fronts is ignored: 1 → 2 at i = 1.
    assert_eq!(tip_cut(&[1, 2, 2, 2], &o, &mut sc), None);
}

#[test]
fn chain_splits_pick_the_strongest_first() {
    let mut sc = Vec::new();
    // 2,2,2,2 | 8,8,8,8 | 3,3,3,3 with w = 2, m = 2. Upper medians of
    // the windows: i = 3: (2,2) | (2,8) → 2 | 8, ratio 4; i = 4: (2,2) |
    // (8,8), ratio 4; i = 8: (8,8) | (3,3), 8/3; i = 9: (8,3) | (3,3)
    // → 8 | 3, 8/3. Means break the ties: i = 3 has 2 | 5 (2.5), i = 4
    // has 2 | 8 (4), so 4 wins; i = 8 has 8 | 3, i = 9 has 5.5 | 3,
    // so 8 wins. Both are at least m = 2 apart.
    let s = [2, 2, 2, 2, 8, 8, 8, 8, 3, 3, 3, 3];
    assert_eq!(chain_splits(&s, 2, 1.5, 2, &mut sc), vec![4, 8]);
    // With m = 5 only the stronger step (ratio 4) fits: pieces of at
    // least 5 fronts allow boundaries 5..=7 only, where the medians
    // are 8 | 8 at 5 and 6 and 8 | 8 (upper of (8,3)) at 7: none.
    assert!(chain_splits(&s, 2, 1.5, 5, &mut sc).is_empty());
    // Ratio below the threshold: nothing.
    assert!(chain_splits(&s, 2, 5.0, 2, &mut sc).is_empty());
    // Too short for two pieces.
    assert!(chain_splits(&[1, 9], 1, 1.5, 2, &mut sc).is_empty());
}

#[test]
fn window_scales_convert_counts_by_hand() {
    let o = RefineOptions {
        scale: WindowScale::FrontSize(10.0),
        ..RefineOptions::counted()
    };
    // A chain whose fronts have median size 25: every count × 2.5,
    // rounded (12 → 30, 6 → 15, 3 → 7.5 → 8, 4 → 10).
    let c = o.for_chain(25.0);
    assert_eq!(
        (
            c.tip_min_fronts,
            c.behind,
            c.ahead,
            c.split_window,
            c.split_min_fronts
        ),
        (30, 15, 8, 10, 10)
    );
    assert_eq!(c.scale, WindowScale::Fronts);
    // Ratios and the fraction do not change.
    assert_eq!(
        (c.tip_jump, c.split_ratio, c.min_fraction),
        (1.5, 1.4, 0.015)
    );
    // Tiny fronts: never below one front.
    assert_eq!(o.for_chain(1.0).ahead, 1);
    // The limb rest's length (D101) is converted too, unrounded: 6 × 2.5.
    let rest = RefineOptions {
        limb_rest: 6.0,
        ..o
    };
    assert_eq!(rest.for_chain(25.0).limb_rest, 15.0);
    // FrontSize is per chain: the depth conversion leaves it alone.
    assert_eq!(o.in_fronts(1000), o);
    // Fronts is unchanged by either; a bad reference is Fronts.
    let f = RefineOptions::counted();
    assert_eq!(f.for_chain(99.0), f);
    assert_eq!(f.in_fronts(99), f);
    let bad = RefineOptions {
        scale: WindowScale::Depth(f64::NAN),
        ..f
    };
    assert_eq!(bad.in_fronts(99), f);
    let bad = RefineOptions {
        scale: WindowScale::FrontSize(-1.0),
        ..f
    };
    assert_eq!(bad.for_chain(50.0), f);
}

/// The broom of `junction_free_chain_splits_where_the_size_jumps` at
/// two resolutions: a handle `w` vertices wide and `12 w` fronts long
/// ending in a head of `5 w` rows of `5 w` vertices (`w = 2` is the
/// same shape meshed twice as finely). With `FrontSize` windows (here
/// 1 front per unit of median front size: 4 windows of `4 w`... fronts,
/// converted per chain) the junction-free chain is cut exactly where
/// the handle meets the head at both resolutions.
#[test]
fn front_size_scale_cuts_the_broom_at_both_resolutions() {
    for w in [1usize, 2] {
        let len = 12 * w;
        let mut e: Vec<(usize, usize)> = Vec::new();
        let h = |i: usize, j: usize| i * w + j; // handle vertex (level i, column j)
        lattice_edges(&mut e, len, w, h);
        let side = 5 * w;
        let head = |r: usize, c: usize| len * w + side * r + c;
        lattice_edges(&mut e, side, side, head);
        for c in 0..side {
            e.push((h(len - 1, c % w), head(0, c)));
        }
        let n = len * w + side * side;
        let g = Csr::from_edges(n, e).unwrap();
        let seeds: Vec<usize> = (0..w).collect();
        let b = Bfg::new(&g, &seeds).unwrap().distill().bfg;
        let s = literal(&b);
        let o = RefineOptions {
            scale: WindowScale::FrontSize(1.0),
            min_fraction: 0.0,
            ..RefineOptions::counted()
        };
        let r = refine(&g, &b, &s, None, &o);
        assert_eq!(r.segment_count(), 2, "w = {w}");
        // The handle is one segment, the head the other.
        assert!(r.labels[..len * w].iter().all(|&l| l == 0), "w = {w}");
        assert!(r.labels[len * w..].iter().all(|&l| l == 1), "w = {w}");
    }
}

#[test]
fn merge_small_goes_to_the_most_shared_neighbour() {
    // Path 0..6 labelled 0 0 0 1 2 2: segment 1 (one vertex) touches 0
    // and 2 once each → the smaller id, 0.
    let g = Csr::from_edges(6, (0..5).map(|i| (i, i + 1))).unwrap();
    let root = merge_small(&g, &[0, 0, 0, 1, 2, 2], 3, 2);
    assert_eq!(root, vec![0, 0, 2]);
    // Nothing below the minimum: unchanged.
    assert_eq!(merge_small(&g, &[0, 0, 0, 1, 2, 2], 3, 1), vec![0, 1, 2]);
}

#[test]
fn thin_arms_stay_tips_and_thick_ones_join_the_body() {
    // Star: centre 0, arms 0-1-2, 0-3-4, 0-5-6, seeded at the centre.
    // Fronts: {0} (junction), {1}, {3}, {5}, then caps {2}, {4}, {6};
    // every front has one core vertex.
    let g = Csr::from_edges(7, [(0, 1), (1, 2), (0, 3), (3, 4), (0, 5), (5, 6)]).unwrap();
    let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
    let s = literal(&b);
    // Thick-tip rule off (as in the default): arms of 2 fronts are
    // shorter than tip_min_fronts, so nothing is cut; the junction is
    // the body.
    let o = RefineOptions {
        thick_tip: f64::INFINITY,
        ..RefineOptions::counted()
    };
    assert_eq!(
        refine(&g, &b, &s, None, &RefineOptions::default()),
        refine(&g, &b, &s, None, &o)
    );
    let r = refine(&g, &b, &s, None, &o);
    assert_eq!(r.labels, vec![0, 1, 1, 2, 2, 3, 3]);
    assert_eq!(
        r.kinds,
        vec![PartKind::Body, PartKind::Tip, PartKind::Tip, PartKind::Tip]
    );
    assert_eq!(r.front_segment, vec![0, 1, 2, 3, 1, 2, 3]);
    // Default (0.5): each arm's median size 1 is ≥ 0.5 × the centre's
    // core size 1, so every arm is as thick as the body: one segment.
    let r = refine(&g, &b, &s, None, &RefineOptions::counted());
    assert_eq!(r.labels, vec![0; 7]);
    assert_eq!(r.kinds, vec![PartKind::Body]);
}

/// A "broom": a handle (path) of 12 single-vertex fronts ending in a
/// wide head. Seeded at the handle's end, the fronts have size 1 along
/// the handle and 5 in the head, so the chain splits there.
#[test]
fn junction_free_chain_splits_where_the_size_jumps() {
    let mut e: Vec<(usize, usize)> = (0..11).map(|i| (i, i + 1)).collect();
    // Head: 5 rows of 5 vertices, each row a path, rows joined
    // vertex-to-vertex; row 0 joined to vertex 11 at every vertex.
    let row = |r: usize, c: usize| 12 + 5 * r + c;
    lattice_edges(&mut e, 5, 5, row);
    for c in 0..5 {
        e.push((11, row(0, c)));
    }
    let g = Csr::from_edges(37, e).unwrap();
    let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
    // Fronts: 12 single vertices (levels 0..11), then 5 rows of 5.
    assert_eq!(b.front_count(), 17);
    assert_eq!(b.kind_counts()[3], 0);
    let s = literal(&b);
    assert_eq!(s.segment_count(), 1);
    let o = RefineOptions {
        min_fraction: 0.0,
        ..RefineOptions::counted()
    };
    let r = refine(&g, &b, &s, None, &o);
    // Sizes 1 ×12, 5 ×5; with w = 4, m = 4, boundaries 10..=13 all have
    // upper medians 1 | 5, and the window means pick i = 12 (1 | 5).
    assert_eq!(r.segment_count(), 2);
    assert!(r.labels[..12].iter().all(|&l| l == 0));
    assert!(r.labels[12..].iter().all(|&l| l == 1));
    // The first piece keeps the part it was (the path was a tip part).
    assert_eq!(r.kinds, vec![PartKind::Tip, PartKind::Body]);
    // With a large minimum the head (25 of 37) swallows the handle.
    let o = RefineOptions {
        min_fraction: 0.5,
        ..RefineOptions::counted()
    };
    let r = refine(&g, &b, &s, None, &o);
    assert_eq!(r.segment_count(), 1);
}

#[test]
fn free_chain_fallback_cuts_once_at_the_strongest_change() {
    let mut sc = Vec::new();
    // 4,4,4,4 | 5,5,5,5 | 6,6,6,6 with w = 2, m = 2: ratios 5/4 = 1.25 at
    // i = 4 (upper medians of (4,4) | (5,5)) and 6/5 = 1.2 at i = 8; at
    // i = 3 and i = 5 the upper medians are 4 | 5 and 5 | 5 (means 4 | 4.5
    // at 3): the means' tie-break picks i = 4. Below split_ratio 1.3 there
    // is no split, the fallback at 1.1 takes i = 4 only.
    let s = [4, 4, 4, 4, 5, 5, 5, 5, 6, 6, 6, 6];
    let o = RefineOptions {
        split_window: 2,
        split_min_fronts: 2,
        free_split_ratio: 1.1,
        ..RefineOptions::default()
    };
    assert!(chain_splits(&s, 2, o.split_ratio, 2, &mut sc).is_empty());
    assert_eq!(
        super::super::refine_free::fallback_cut(&s, &o, &mut sc),
        vec![4]
    );
    // Off (∞, ≤ 1, NaN), or a ratio no boundary reaches: nothing.
    for r in [f64::INFINITY, 1.0, f64::NAN, 1.3] {
        let o = RefineOptions {
            free_split_ratio: r,
            ..o
        };
        assert!(super::super::refine_free::fallback_cut(&s, &o, &mut sc).is_empty());
    }
}

#[test]
fn free_chain_fallback_splits_a_junction_free_path() {
    // A path of 40 vertices seeded at one end: one junction-free chain whose
    // fronts all have size 1, so not even the fallback finds a change.
    let g = Csr::from_edges(40, (0..39).map(|i| (i, i + 1))).unwrap();
    let b = crate::Bfg::new(&g, &[0]).unwrap().distill().bfg;
    let s = literal(&b);
    let o = RefineOptions {
        free_split_ratio: 1.01,
        ..RefineOptions::default()
    };
    assert_eq!(refine(&g, &b, &s, None, &o).segment_count(), 1);
    // A ladder of 20 rungs seeded at the first rung, the rungs (the fronts)
    // 2 vertices wide, then 3 from rung 10: sizes 2 ×10, 3 ×10, one
    // junction-free chain with one step of ratio 1.5 (min_fraction 0 keeps
    // both pieces).
    let mut edges = Vec::new();
    let width = |r: usize| if r < 10 { 2 } else { 3 };
    let mut first = Vec::new();
    let mut n = 0;
    for r in 0..20 {
        first.push(n);
        for k in 0..width(r) {
            if k > 0 {
                edges.push((n + k - 1, n + k));
            }
        }
        n += width(r);
    }
    for r in 0..19 {
        for k in 0..width(r).min(width(r + 1)) {
            edges.push((first[r] + k, first[r + 1] + k));
        }
        if width(r + 1) > width(r) {
            edges.push((first[r] + width(r) - 1, first[r + 1] + width(r + 1) - 1));
        }
    }
    let g = Csr::from_edges(n, edges).unwrap();
    let b = crate::Bfg::new(&g, &[0, 1]).unwrap().distill().bfg;
    let s = literal(&b);
    let keep = RefineOptions {
        min_fraction: 0.0,
        scale: WindowScale::Fronts,
        ..RefineOptions::default()
    };
    // Ratio 1.5 ≥ 1.3: the ordinary split cuts it.
    assert_eq!(refine(&g, &b, &s, None, &keep).segment_count(), 2);
    // With split_ratio 2 there is no split, and the fallback at 1.2 cuts once.
    let strict = RefineOptions {
        split_ratio: 2.0,
        ..keep
    };
    assert_eq!(refine(&g, &b, &s, None, &strict).segment_count(), 1);
    let fallback = RefineOptions {
        free_split_ratio: 1.2,
        ..strict
    };
    assert_eq!(refine(&g, &b, &s, None, &fallback).segment_count(), 2);
}

/// Pushes the edges of a `rows × cols` lattice (each vertex to its right
/// and lower neighbour) onto `e`, vertex `(r, c)` numbered by `at`.
fn lattice_edges(
    e: &mut Vec<(usize, usize)>,
    rows: usize,
    cols: usize,
    at: impl Fn(usize, usize) -> usize,
) {
    for r in 0..rows {
        for c in 0..cols {
            if c + 1 < cols {
                e.push((at(r, c), at(r, c + 1)));
            }
            if r + 1 < rows {
                e.push((at(r, c), at(r + 1, c)));
            }
        }
    }
}

/// A wide strip (6 columns × 12 rows, every vertex of row 0 next to the
/// seed 0) with a thin path of 12 vertices from row 1 to row 9 of column 0:
/// a handle. Vertex `1 + 6r + c` is row `r`, column `c`; the handle is
/// `73..85`.
fn strip_with_handle() -> Csr {
    let (w, l, p) = (6usize, 12usize, 12usize);
    let at = |r: usize, c: usize| 1 + r * w + c;
    let mut e: Vec<(usize, usize)> = (0..w).map(|c| (0, at(0, c))).collect();
    lattice_edges(&mut e, l, w, at);
    let first = 1 + w * l;
    e.push((at(1, 0), first));
    e.extend((first..first + p - 1).map(|v| (v, v + 1)));
    e.push((first + p - 1, at(9, 0)));
    Csr::from_edges(first + p, e).unwrap()
}

#[test]
fn a_thin_chain_between_junctions_is_a_bridge() {
    let g = strip_with_handle();
    let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
    // The handle leaves the strip's row-1 front and rejoins at row 9's:
    // two junctions and one loop.
    let junctions = (0..b.front_count())
        .filter(|&x| b.kind(x) == FrontKind::Junction)
        .count();
    assert_eq!(junctions, 2);
    let chains = chains(&b);
    let between: Vec<&Chain> = chains
        .iter()
        .filter(|c| c.ends[0] != NONE && c.ends[1] != NONE)
        .collect();
    // Two chains join the junctions: the strip's rows 2..=8 (6 core
    // vertices a front, as many as a junction's strip row) and the
    // handle (fronts of 1 or 2 vertices: 1/6 and 2/6 of the 6 + 1 of a
    // junction front, median 1).
    assert_eq!(between.len(), 2);
    let mut sc = Vec::new();
    let thin: Vec<bool> = between
        .iter()
        .map(|c| is_bridge(&b, c, core_median(&b, &c.fronts, &mut sc), 0.3))
        .collect();
    assert_eq!(thin.iter().filter(|&&t| t).count(), 1);
    for c in &between {
        let core_m = core_median(&b, &c.fronts, &mut sc);
        assert!(!is_bridge(&b, c, core_m, 0.0));
        assert!(!is_bridge(&b, c, core_m, f64::NAN));
    }

    let s = literal(&b);
    let run = |bridge_ratio: f64| {
        let o = RefineOptions {
            bridge_ratio,
            min_fraction: 0.0,
            ..RefineOptions::default()
        };
        refine(&g, &b, &s, None, &o).labels
    };
    let (off, on) = (run(0.0), run(0.3));
    // The handle's chain, walked from the row-1 junction, has fronts of
    // sizes 1 (×9: vertices 73..=81), 2 ({82, 83}), 1 ({84}): its windows
    // are one front (median size 1 of a reference of 14), so the chain
    // split cuts at both sides of the 2, with or without the bridge rule.
    let first = 73..82;
    let strip_row5 = 1 + 5 * 6;
    // Off: the first piece is in the body with the strip between the
    // junctions.
    assert!(first.clone().all(|v| off[v] == off[strip_row5]));
    // On: it is a segment of its own that no strip vertex has…
    assert!(first.clone().all(|v| on[v] == on[73]));
    assert!((0..73).chain(82..85).all(|v| on[v] != on[73]));
    // …and everything else is cut exactly as before (the same partition).
    let rest: Vec<usize> = (0..73).chain(82..85).collect();
    for &u in &rest {
        for &v in &rest {
            assert_eq!(off[u] == off[v], on[u] == on[v], "{u} {v}");
        }
    }
}

/// A path 0..=20 seeded at 0 with a 3-vertex branch 21–23 off vertex 10:
/// cap segments of 10, 3 and 10 fronts, σ = 3.30 (population), so round 1
/// trims the branch and front {10} absorbs 21, 22, 23.
fn path_with_branch() -> (Csr, Bfg) {
    distilled_path_with(24, [(10, 21), (21, 22), (22, 23)])
}

/// The path 0..=20 plus `extra` edges on `n` vertices, seeded at 0 and
/// distilled (SPEC §3).
fn distilled_path_with(n: usize, extra: impl IntoIterator<Item = (usize, usize)>) -> (Csr, Bfg) {
    let mut e: Vec<(usize, usize)> = (0..20).map(|i| (i, i + 1)).collect();
    e.extend(extra);
    let g = Csr::from_edges(n, e).unwrap();
    let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
    (g, b)
}

#[test]
fn trimmed_branches_are_the_absorbed_pieces() {
    let (g, b) = path_with_branch();
    let f = b.front_of(10).unwrap();
    assert_eq!(b.absorbed(f), &[21, 22, 23]);
    use crate::segment::refine_trimmed::pieces;
    // Span 3 levels (11..=13), 3 vertices: elongation π · 9 / 3 = 9.42.
    assert_eq!(pieces(&g, &b, 0.0, None), vec![vec![21, 22, 23]]);
    assert_eq!(pieces(&g, &b, 9.4, None), vec![vec![21, 22, 23]]);
    assert!(pieces(&g, &b, 9.5, None).is_empty());
}

#[test]
fn a_large_trimmed_branch_is_its_own_tip() {
    let (g, b) = path_with_branch();
    let s = literal(&b);
    let run = |trimmed_elongation: f64, min_fraction: f64| {
        let o = RefineOptions {
            trimmed_elongation,
            min_fraction,
            ..RefineOptions::default()
        };
        refine(&g, &b, &s, None, &o)
    };
    let off = run(f64::INFINITY, 0.0);
    assert_eq!(off.labels[21], off.labels[10]);
    // Elongation 9.42 (π · 3² / 3): a segment at 9, not at 10.
    let on = run(9.0, 0.0);
    assert_ne!(on.labels[21], on.labels[10]);
    assert_eq!(on.labels[21], on.labels[23]);
    assert_eq!(on.kinds[on.labels[21] as usize], PartKind::Tip);
    // Everything else is labelled as without the rule.
    let same = (0..21).all(|v| (on.labels[v] == on.labels[0]) == (off.labels[v] == off.labels[0]));
    assert!(same);
    assert_eq!(run(10.0, 0.0).labels, off.labels);
    assert_eq!(run(f64::NAN, 0.0).labels, off.labels);
    // 3 of 24 vertices (0.125) is below a min_fraction of 0.2: merged back.
    assert_eq!(run(9.0, 0.2).labels, run(f64::INFINITY, 0.2).labels);
}

/// A path 0..=20 seeded at 0 with a forked branch off vertex 10: a stem
/// 21–22, then three prongs 23–25, 26–28, 29–31 off 22. Cap segments of
/// 10, 3, 3 and 3 fronts: σ = 3.03 (population) trims the prongs into
/// front {22}; round 2 (10 and 2 fronts, σ = 4) trims the stem, so front
/// {10} absorbs 21..=31, one piece of 11 vertices over levels 11..=15.
fn path_with_fork() -> (Csr, Bfg) {
    let prongs = [23, 26, 29].map(|p| [(22, p), (p, p + 1), (p + 1, p + 2)]);
    distilled_path_with(
        32,
        [(10, 21), (21, 22)]
            .into_iter()
            .chain(prongs.into_iter().flatten()),
    )
}

#[test]
fn a_forked_trimmed_piece_is_cut_at_its_branching() {
    let (g, b) = path_with_fork();
    let f = b.front_of(10).unwrap();
    let mut absorbed = b.absorbed(f).to_vec();
    absorbed.sort_unstable();
    assert_eq!(absorbed, (21..32).collect::<Vec<u32>>());
    use crate::segment::refine_trimmed::pieces;
    // The piece: span 5, 11 vertices, elongation π · 25 / 11 = 7.14; each
    // prong (distance 3..=5 from the front's level 10, beyond the first
    // branching at distance 3): span 3, 3 vertices, π · 9 / 3 = 9.42.
    assert!(pieces(&g, &b, 8.0, None).is_empty());
    let prongs = vec![vec![23, 24, 25], vec![26, 27, 28], vec![29, 30, 31]];
    let mut got = pieces(&g, &b, 8.0, Some(1));
    got.iter_mut().for_each(|p| p.sort_unstable());
    assert_eq!(got, prongs);
    let mut got = pieces(&g, &b, 8.0, Some(3));
    got.iter_mut().for_each(|p| p.sort_unstable());
    assert_eq!(got, prongs);
    // Prongs below the minimum size: no branching.
    assert!(pieces(&g, &b, 8.0, Some(4)).is_empty());
    // Prongs not elongated enough, cut again: a prong never branches.
    assert!(pieces(&g, &b, 9.5, Some(1)).is_empty());
    // Elongated as a whole: one piece, split or not.
    assert_eq!(pieces(&g, &b, 7.0, Some(1)).len(), 1);

    // In the refinement: each prong is a tip of its own; the stem stays.
    let s = literal(&b);
    let run = |trimmed_split: bool| {
        let o = RefineOptions {
            trimmed_elongation: 8.0,
            trimmed_split,
            trimmed_body: f64::INFINITY,
            min_fraction: 0.0,
            ..RefineOptions::default()
        };
        refine(&g, &b, &s, None, &o)
    };
    let (off, on) = (run(false), run(true));
    assert!((21..32).all(|v| off.labels[v] == off.labels[10]));
    for p in &prongs {
        let l = on.labels[p[0] as usize];
        assert!(p.iter().all(|&v| on.labels[v as usize] == l));
        assert_ne!(l, on.labels[10]);
        assert_eq!(on.kinds[l as usize], PartKind::Tip);
    }
    assert_eq!(on.labels[21], on.labels[10]);
    assert_eq!(on.labels[22], on.labels[10]);
    let distinct = |l: &[u32]| {
        let mut v = l.to_vec();
        v.sort_unstable();
        v.dedup();
        v.len()
    };
    assert_eq!(distinct(&on.labels), distinct(&off.labels) + 3);
}

/// The path 0..=20 seeded at 0 with a bushy branch off vertex 10: vertex
/// 21, then a ring 22..=37 of 16 vertices all joined to 21. Cap segments of
/// 10, 10 and 2 fronts: σ = 3.77 trims the branch into front {10}, and the
/// BFG is a path. The piece (17 vertices over 2 levels) has elongation
/// π · 2² / 17 = 0.74 and no branching. With `ring_far`, a branch of 10
/// more vertices 38..=47 off vertex 5 keeps a junction at {5}: σ of
/// 5, 10, 10 and 2 trims only the ring, then 5, 10 and 15 (σ = 4.08)
/// nothing.
fn path_with_ring(with_junction: bool) -> (Csr, Bfg) {
    let ring = (22..38).flat_map(|v| [(21, v), (v, if v == 37 { 22 } else { v + 1 })]);
    let far = (38..48).map(|v| (if v == 38 { 5 } else { v - 1 }, v));
    let n = if with_junction { 48 } else { 38 };
    let extra: Vec<(usize, usize)> = std::iter::once((10, 21))
        .chain(ring)
        .chain(far.filter(|_| with_junction))
        .collect();
    distilled_path_with(n, extra)
}

#[test]
fn a_large_trimmed_remainder_on_a_path_is_the_body() {
    let (g, b) = path_with_ring(false);
    assert!((0..b.front_count()).all(|f| b.degree(f) <= 2));
    let f = b.front_of(10).unwrap();
    assert_eq!(b.absorbed(f).len(), 17);
    use crate::segment::refine_trimmed::pieces;
    assert!(pieces(&g, &b, 0.9, Some(1)).is_empty());
    let run = |g: &Csr, b: &Bfg, trimmed_body: f64| {
        let o = RefineOptions {
            trimmed_body,
            min_fraction: 0.0,
            ..RefineOptions::default()
        };
        refine(g, b, &literal(b), None, &o)
    };
    // 17 of 38 reached vertices = 0.447: a body at 0.4, not at 0.45.
    let off = run(&g, &b, f64::INFINITY);
    assert!(off.labels.iter().all(|&l| l == off.labels[0]));
    assert_eq!(run(&g, &b, 0.45).labels, off.labels);
    assert_eq!(run(&g, &b, f64::NAN).labels, off.labels);
    let on = run(&g, &b, 0.4);
    assert_eq!(on.segment_count(), 3);
    let body = on.labels[10];
    assert!((21..38).all(|v| on.labels[v] == body));
    assert_eq!(on.kinds[body as usize], PartKind::Body);
    // The path is cut on both sides of front {10}.
    assert!((0..10).all(|v| on.labels[v] == on.labels[0]));
    assert!((11..21).all(|v| on.labels[v] == on.labels[11]));
    assert_ne!(on.labels[0], body);
    assert_ne!(on.labels[11], body);
    assert_ne!(on.labels[0], on.labels[11]);
    assert_eq!(on.front_segment[f], body);
    // With a junction left in the component the rule does not apply.
    let (g2, b2) = path_with_ring(true);
    assert!((0..b2.front_count()).any(|f| b2.degree(f) >= 3));
    let f2 = b2.front_of(10).unwrap();
    assert_eq!(b2.absorbed(f2).len(), 17);
    assert_eq!(
        run(&g2, &b2, 0.0).labels,
        run(&g2, &b2, f64::INFINITY).labels
    );
}

/// Three limbs on a centre (decision D101's shape): each limb is rows of
/// a lattice strip, a finger 2 wide and 6 rows long, a hand 8 wide and 3
/// rows, an arm 4 wide and 12 rows; every vertex of a row is tied to one
/// of the next, and each arm's last row to a centre of 4 vertices. Seeded
/// at every fingertip row, so a front is a row: sizes 2 ×6, 8 ×3, 4 ×12
/// along each limb, then the centre is one junction front of 4. Returns
/// the graph and the first vertex of each limb.
fn three_limbs() -> (Csr, Vec<usize>, Vec<usize>) {
    let rows: Vec<usize> = [[2; 6].as_slice(), &[8; 3], &[4; 12]].concat();
    let per: usize = rows.iter().sum();
    let mut e: Vec<(usize, usize)> = Vec::new();
    let centre = 3 * per;
    let mut seeds = Vec::new();
    let mut firsts = Vec::new();
    for k in 0..3 {
        let mut start = k * per;
        firsts.push(start);
        seeds.extend(start..start + rows[0]);
        for (i, &w) in rows.iter().enumerate() {
            e.extend((start..start + w - 1).map(|v| (v, v + 1)));
            let next = start + w;
            match rows.get(i + 1) {
                // Each vertex of the wider row meets one of the narrower.
                Some(&u) => e.extend(
                    (0..w.max(u)).map(|j| (start + j * w / w.max(u), next + j * u / w.max(u))),
                ),
                None => e.extend((0..w).map(|j| (start + j, centre + j))),
            }
            start = next;
        }
    }
    e.extend((centre..centre + 3).map(|v| (v, v + 1)));
    (Csr::from_edges(centre + 4, e).unwrap(), seeds, firsts)
}

#[test]
fn a_long_rest_after_the_tip_cut_is_a_limb() {
    let (g, seeds, firsts) = three_limbs();
    let b = Bfg::new(&g, &seeds).unwrap();
    let sizes: Vec<usize> = (0..22)
        .map(|l| {
            (0..b.front_count())
                .filter(|&f| b.front_level(f) == l)
                .map(|f| b.core(f).len())
                .max()
                .unwrap()
        })
        .collect();
    // Rows are fronts; the centre (level 21) is one junction front.
    assert_eq!(
        sizes[..21],
        [[2; 6].as_slice(), &[8; 3], &[4; 12]].concat()[..]
    );
    assert_eq!(b.kind(b.front_of(3 * 84).unwrap()), FrontKind::Junction);
    let s = literal(&b);
    let run = |limb_rest: f64| {
        let o = RefineOptions {
            scale: WindowScale::Fronts,
            tip_min_fronts: 2,
            behind: 2,
            ahead: 2,
            tip_jump: 1.5,
            min_fraction: 0.0,
            limb_rest,
            ..RefineOptions::default()
        };
        refine(&g, &b, &s, None, &o)
    };
    // The tip cut: at i = 5 the upper median of the 2 fronts ahead, (2,
    // 8), is 8 > 1.5 · 2. The rest, fronts 5..21 — a finger row, the hand
    // and the arm — is 16 fronts long.
    let finger = |r: &Segmentation, k: usize| r.labels[firsts[k]];
    let hand = |r: &Segmentation, k: usize| r.labels[firsts[k] + 12]; // row 6
    let arm = |r: &Segmentation, k: usize| r.labels[firsts[k] + 80]; // last row
    let centre = |r: &Segmentation| r.labels[3 * 84];
    for off in [run(f64::INFINITY), run(17.0), run(f64::NAN)] {
        assert_eq!(off.segment_count(), 4);
        for k in 0..3 {
            assert_ne!(finger(&off, k), centre(&off));
            assert_eq!((hand(&off, k), arm(&off, k)), (centre(&off), centre(&off)));
        }
    }
    // 16 fronts are enough at 16, not at 17.
    let on = run(16.0);
    assert_eq!(on.segment_count(), 7);
    for k in 0..3 {
        assert_eq!(hand(&on, k), arm(&on, k));
        assert_ne!(arm(&on, k), centre(&on));
        assert_ne!(arm(&on, k), finger(&on, k));
        assert_eq!(on.kinds[arm(&on, k) as usize], PartKind::Tip);
        // The cut itself is where it was: row 5 is the rest's first.
        assert_eq!(on.labels[firsts[k] + 10], arm(&on, k));
        assert_eq!(on.labels[firsts[k] + 8], finger(&on, k));
    }
}

/// The naive reference of [`pieces`](crate::segment::refine_trimmed::pieces)
/// with branching (D102), from the definition: each connected piece of a
/// front's absorbed vertices; an elongated piece is kept; any other is
/// replaced by the parts, of at least `min` vertices, of
/// `{v : |level(v) − level(f)| ≥ d}` at the smallest `d` where there are
/// two such parts (each found by a fresh search), judged the same way.
fn reference_pieces(g: &Csr, b: &Bfg, elongation: f64, min: usize) -> Vec<Vec<u32>> {
    let long = |p: &[u32]| {
        let l: Vec<u32> = p.iter().map(|&v| b.level(v as usize).unwrap()).collect();
        let span = (l.iter().max().unwrap() - l.iter().min().unwrap() + 1) as f64;
        std::f64::consts::PI * span * span >= elongation * p.len() as f64
    };
    // The connected parts of `set` (graph edges inside it), each sorted.
    let parts = |set: &[u32]| -> Vec<Vec<u32>> {
        let mut left: Vec<u32> = set.to_vec();
        let mut out = Vec::new();
        while let Some(s) = left.pop() {
            let mut part = vec![s];
            let mut i = 0;
            while i < part.len() {
                let v = part[i] as usize;
                i += 1;
                for u in g.neighbors(v) {
                    if let Some(k) = left.iter().position(|&x| x as usize == u) {
                        part.push(left.swap_remove(k));
                    }
                }
            }
            part.sort_unstable();
            out.push(part);
        }
        out
    };
    let mut out = Vec::new();
    for f in 0..b.front_count() {
        let base = b.front_level(f);
        let dist = |v: u32| b.level(v as usize).unwrap().abs_diff(base);
        let mut todo = parts(b.absorbed(f));
        while let Some(p) = todo.pop() {
            if long(&p) {
                out.push(p);
                continue;
            }
            let top = p.iter().map(|&v| dist(v)).max().unwrap();
            for d in 0..=top {
                let beyond: Vec<u32> = p.iter().copied().filter(|&v| dist(v) >= d).collect();
                let big: Vec<Vec<u32>> = parts(&beyond)
                    .into_iter()
                    .filter(|q| q.len() >= min)
                    .collect();
                if big.len() >= 2 {
                    todo.extend(big);
                    break;
                }
            }
        }
    }
    out.sort();
    out
}

proptest::proptest! {
    /// Branching pieces (D102) against the reference, on random trees with
    /// a few extra edges, distilled (so fronts absorb trimmed branches).
    #[test]
    fn branching_pieces_match_the_reference(
        parents in proptest::collection::vec(proptest::prelude::any::<proptest::sample::Index>(), 1..80),
        extra in proptest::collection::vec((0usize..80, 0usize..80), 0..3),
        elongation in proptest::prop_oneof![proptest::strategy::Just(0.0), 0.5f64..12.0, proptest::strategy::Just(f64::INFINITY)],
        min in 0usize..6,
    ) {
        use crate::segment::refine_trimmed::pieces;
        let n = parents.len() + 1;
        let mut e: Vec<(usize, usize)> =
            parents.iter().enumerate().map(|(i, p)| (i + 1, p.index(i + 1))).collect();
        e.extend(extra.into_iter().map(|(a, c)| (a % n, c % n)));
        let g = Csr::from_edges(n, e).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
        let mut got = pieces(&g, &b, elongation, Some(min));
        // Trimmed bodies (D103) count a front's rest as its absorbed
        // vertices less its tips: every tip lies in one front's absorbed
        // vertices, and no vertex is in two tips.
        let mut taken = vec![false; n];
        for p in &got {
            let f = b.owners()[p[0] as usize] as usize;
            for &v in p {
                proptest::prop_assert!(b.absorbed(f).contains(&v) && !taken[v as usize]);
                taken[v as usize] = true;
            }
        }
        got.iter_mut().for_each(|p| p.sort_unstable());
        got.sort();
        proptest::prop_assert_eq!(got, reference_pieces(&g, &b, elongation, min.max(1)));
    }
}
