//! Unit tests of `refine_limb.rs`, on hand-built graphs whose BFGs are
//! known: every front is one vertex, so sizes never jump and no tip cut or
//! split fires; what changes is which fronts form one part. The BFGs are
//! not distilled (distillation would trim the short fingers, which on a
//! real scan are long enough to stay).
use super::super::refine::{chains, refine};
use super::super::refine_options::RefineOptions;
use super::super::types::PartKind;
use super::*;
use crate::graph::Csr;
use crate::segment::literal::literal;

/// Edges of a path `from, next, next + 1, …` of `len` new vertices starting
/// at `*next`, the first joined to `from`; returns the last vertex.
/// The seeds: a star's centre, the triangle on the first 3 vertices.
const SEEDS: [usize; 3] = [0, 1, 2];

fn path(e: &mut Vec<(usize, usize)>, from: usize, len: usize, next: &mut usize) -> usize {
    let mut prev = from;
    for _ in 0..len {
        e.push((prev, *next));
        prev = *next;
        *next += 1;
    }
    prev
}

/// The edges of a clique on `0..k` (the centre of a star, seeded whole so
/// that its front has `k` vertices and outlasts the small-segment merge).
fn centre(k: usize) -> Vec<(usize, usize)> {
    (0..k)
        .flat_map(|a| (a + 1..k).map(move |b| (a, b)))
        .collect()
}

/// A star seeded at its centre, a triangle: four plain arms of 10 vertices and one
/// arm of 9 vertices ending in a "hand" vertex with three "fingers" of 2.
/// Returns the graph, the arm's first vertex and the hand.
fn star_with_hand() -> (Csr, usize, usize) {
    let mut e = centre(3);
    let mut next = 3;
    for _ in 0..4 {
        path(&mut e, 0, 10, &mut next);
    }
    let arm = next;
    let hand = path(&mut e, 0, 10, &mut next);
    for _ in 0..3 {
        path(&mut e, hand, 2, &mut next);
    }
    (Csr::from_edges(next, e).unwrap(), arm, hand)
}

#[test]
fn the_hand_is_a_junction_and_its_arm_a_unit() {
    let (g, _, hand) = star_with_hand();
    assert_eq!(g.vertex_count(), 59);
    let b = Bfg::new(&g, &SEEDS).unwrap();
    let s = literal(&b);
    let tip = |x: usize| s.kinds[s.front_segment[x] as usize] == PartKind::Tip;
    let c = chains(&b);
    let hand_front = b.owners()[hand] as usize;
    assert_eq!(b.kind(hand_front), FrontKind::Junction);
    // Far side: 9 arm + 1 hand + 6 finger vertices = 16 of 59 (0.27).
    let off = limbs(&b, &c, 0.0, false, &tip);
    assert_eq!(off.units, 0);
    let l = limbs(&b, &c, 0.3, false, &tip);
    assert_eq!(l.units, 1);
    assert_eq!(l.front_unit[hand_front], 0);
    assert_eq!(l.front_unit[b.owners()[0] as usize], NONE);
    let unit_chains: Vec<usize> = (0..c.len()).filter(|&i| l.chain_side[i] < 2).collect();
    assert_eq!(unit_chains.len(), 1);
    let ch = &c[unit_chains[0]];
    assert_eq!(ch.fronts.len(), 9);
    // The side is the hand's end.
    assert_eq!(
        ch.ends[l.chain_side[unit_chains[0]] as usize] as usize,
        hand_front
    );
    // Below the share: no unit.
    assert_eq!(limbs(&b, &c, 0.25, false, &tip).units, 0);
}

#[test]
fn a_hand_with_small_fingers_is_one_tip_part() {
    let (g, arm, hand) = star_with_hand();
    let b = Bfg::new(&g, &SEEDS).unwrap();
    let s = literal(&b);
    // min_fraction 0.05 of 59: segments below 3 vertices (the fingers)
    // merge into the neighbour they share most edges with.
    let off = RefineOptions {
        min_fraction: 0.05,
        ..RefineOptions::default()
    };
    let on = RefineOptions {
        limb_share: 0.3,
        ..off
    };
    let arm_and_hand: Vec<usize> = (arm..g.vertex_count()).collect();
    // Off (today's default): the arm is a chain between two junctions,
    // so it joins the centre's body, and the fingers merge into it.
    let r = refine(&g, &b, &s, None, &off);
    assert!(arm_and_hand.iter().all(|&v| r.labels[v] == r.labels[0]));
    assert_eq!(r.segment_count(), 5);
    // On: arm, hand and fingers are one tip part of 16 vertices.
    let r = refine(&g, &b, &s, None, &on);
    assert_eq!(r.segment_count(), 6);
    let u = r.labels[hand];
    assert_ne!(u, r.labels[0]);
    assert!(arm_and_hand.iter().all(|&v| r.labels[v] == u));
    assert_eq!(r.labels.iter().filter(|&&l| l == u).count(), 16);
    assert_eq!(r.kinds[u as usize], PartKind::Tip);
    // The centre alone is the body.
    assert_eq!(r.labels.iter().filter(|&&l| l == r.labels[0]).count(), 3);
    // With min_fraction 0 the fingers stay their own tip parts.
    let keep = RefineOptions {
        min_fraction: 0.0,
        ..on
    };
    let r = refine(&g, &b, &s, None, &keep);
    assert_eq!(r.segment_count(), 9);
    assert_eq!(
        r.labels.iter().filter(|&&l| l == r.labels[hand]).count(),
        10
    );
}

/// Claws on fingers on a hand: each finger of the star's hand is a path of
/// 3 ending in a junction with two one-vertex claws, so the finger chains
/// are inter-junction chains too. One pass from the leaves finds the
/// fingers first, then the hand.
#[test]
fn nested_units_from_the_leaves_to_the_trunk() {
    // The centre: a clique of 6, seeded whole.
    let mut e = centre(6);
    let mut next = 6;
    for _ in 0..4 {
        path(&mut e, 0, 12, &mut next);
    }
    let arm = next;
    let hand = path(&mut e, 0, 10, &mut next);
    let mut tips = Vec::new();
    for _ in 0..2 {
        let knuckle = path(&mut e, hand, 3, &mut next);
        tips.push(knuckle);
        for _ in 0..2 {
            path(&mut e, knuckle, 1, &mut next);
        }
    }
    let g = Csr::from_edges(next, e).unwrap();
    let n = g.vertex_count();
    assert_eq!(n, 6 + 48 + 10 + 2 * 5);
    let b = Bfg::new(&g, &[0, 1, 2, 3, 4, 5]).unwrap();
    let s = literal(&b);
    let tip = |x: usize| s.kinds[s.front_segment[x] as usize] == PartKind::Tip;
    let c = chains(&b);
    // Fingers: 2 chain + 1 knuckle + 2 claws = 5 of 74 each; the hand's
    // far side: 9 arm + 1 hand + 10 = 20 of 74 (0.27).
    let l = limbs(&b, &c, 0.3, false, &tip);
    assert_eq!(l.units, 3);
    let unit = |v: usize| l.front_unit[b.owners()[v] as usize];
    // Fingers first (units 0 and 1), then the hand (2).
    assert!(unit(tips[0]) < 2 && unit(tips[1]) < 2);
    assert_eq!(unit(hand), 2);
    let keep = RefineOptions {
        min_fraction: 0.0,
        limb_share: 0.3,
        ..RefineOptions::default()
    };
    let r = refine(&g, &b, &s, None, &keep);
    // Centre, 4 arms, hand unit (arm + hand), 2 finger units, 4 claws.
    assert_eq!(r.segment_count(), 12);
    assert!((arm..=hand).all(|v| r.labels[v] == r.labels[hand]));
    assert_ne!(r.labels[tips[0]], r.labels[hand]);
    // With min_fraction 0.08 (6 of 74) the claws merge into their finger
    // units and those into the hand: the whole arm is one part, the centre
    // (6) stays the body.
    let merged = RefineOptions {
        min_fraction: 0.08,
        ..keep
    };
    let r = refine(&g, &b, &s, None, &merged);
    assert!((arm..n).all(|v| r.labels[v] == r.labels[hand]));
    assert_ne!(r.labels[0], r.labels[hand]);
    // So with limb_whole and no merging: the nested units report the
    // outermost one, and the claws join too.
    let w = limbs(&b, &c, 0.3, true, &tip);
    let outer = |v: usize| w.front_unit[b.owners()[v] as usize];
    assert_eq!((outer(tips[0]), outer(tips[1]), outer(hand)), (2, 2, 2));
    let whole = RefineOptions {
        limb_whole: true,
        ..keep
    };
    let r = refine(&g, &b, &s, None, &whole);
    assert_eq!(r.segment_count(), 6);
    assert!((arm..n).all(|v| r.labels[v] == r.labels[hand]));
}

/// Two centres (a triangle and a vertex), each with three arms of 8, joined
/// by a chain of 10: about as much lies beyond either end of the chain (27
/// and 25 of 62 vertices), so neither end is a limb at any share below one
/// half.
#[test]
fn a_chain_between_two_equal_halves_is_no_limb() {
    let mut e = centre(3);
    let mut next = 3;
    for _ in 0..3 {
        path(&mut e, 0, 8, &mut next);
    }
    let other = path(&mut e, 0, 11, &mut next);
    for _ in 0..3 {
        path(&mut e, other, 8, &mut next);
    }
    let g = Csr::from_edges(next, e).unwrap();
    let b = Bfg::new(&g, &SEEDS).unwrap();
    let s = literal(&b);
    let tip = |x: usize| s.kinds[s.front_segment[x] as usize] == PartKind::Tip;
    let c = chains(&b);
    for share in [0.1, 0.3, 0.45] {
        assert_eq!(limbs(&b, &c, share, false, &tip).units, 0, "share {share}");
    }
    // A share of one takes the smaller side (by the vertices beyond the
    // chain's ends), never both.
    assert!(limbs(&b, &c, 1.0, false, &tip).units <= 1);
    let o = RefineOptions {
        limb_share: 0.45,
        ..RefineOptions::default()
    };
    assert_eq!(
        refine(&g, &b, &s, None, &o),
        refine(&g, &b, &s, None, &RefineOptions::default())
    );
}

#[test]
fn nan_or_negative_share_is_off() {
    let (g, _, _) = star_with_hand();
    let b = Bfg::new(&g, &SEEDS).unwrap();
    let s = literal(&b);
    let tip = |x: usize| s.kinds[s.front_segment[x] as usize] == PartKind::Tip;
    let c = chains(&b);
    for share in [f64::NAN, -1.0, 0.0] {
        assert_eq!(limbs(&b, &c, share, false, &tip).units, 0);
    }
    // An infinite share is on (everything small enough is a limb).
    assert_eq!(limbs(&b, &c, f64::INFINITY, false, &tip).units, 1);
}
