//! Hand-computed cases of the cap rules ([`crate::CapRule`]).

use crate::{auto_bfg, topo_bfg, CapRule, Csr, SeedOptions};

fn opts(caps: CapRule) -> SeedOptions {
    SeedOptions {
        caps,
        ..Default::default()
    }
}

/// A path of 7 vertices on the x axis. Primer seed 3; its caps {0} and {6}
/// both at level 3 (depth 3); {0} is older (smaller id), {6} dies at the
/// seed's level 0: persistence 3 = 1.0 × depth.
#[test]
fn path_keeps_both_ends_up_to_tau_one() {
    let g = Csr::from_edges(7, (0..6).map(|i| (i, i + 1))).unwrap();
    let pos: Vec<[f64; 3]> = (0..7).map(|i| [i as f64, 0.0, 0.0]).collect();
    for rule in [
        CapRule::Persistence(1.0),
        CapRule::SigmaPersistence(1.0),
        CapRule::Geodesic(1.0),
    ] {
        let a = auto_bfg(&g, &pos, &opts(rule));
        assert_eq!(a.components[0].primer_seed, 3, "{rule:?}");
        assert_eq!(a.final_seeds, vec![0, 6], "{rule:?}");
        assert_eq!(a.bfg.kind_counts(), [0, 2, 5, 0], "{rule:?}");
    }
    for rule in [
        CapRule::Persistence(1.01),
        CapRule::SigmaPersistence(1.01),
        CapRule::Geodesic(1.01),
    ] {
        let a = auto_bfg(&g, &pos, &opts(rule));
        assert_eq!(a.final_seeds, vec![0], "{rule:?}");
        // From one end: the far end is the only other cap.
        assert_eq!(a.bfg.kind_counts(), [0, 2, 5, 0], "{rule:?}");
    }
    // The undistilled primer is not distilled: no rounds reported.
    let a = auto_bfg(&g, &pos, &opts(CapRule::Persistence(0.5)));
    assert_eq!(a.components[0].primer_rounds, 0);
}

/// A star, centre 0, arms of 3 (+x: 1,2,3), 3 (−x: 4,5,6), 3 (+y: 7,8,9)
/// and 1 (−y: 10), unit spacing. The mean (0, 5/11) is nearest the centre.
/// Caps {3}, {6}, {9} at level 3 (depth 3) and {10} at level 1; {3} is the
/// oldest, {6} and {9} persist 3 and {10} persists 1 = 0.33 × depth. Sigma
/// trims {10} (a hair, round 0) and keeps the others (σ of [3, 3, 3] is 0).
#[test]
fn star_short_arm_survives_below_one_third() {
    let mut e = vec![];
    let mut pos = vec![[0.0; 3]];
    let mut next = 1;
    for (len, dir) in [
        (3, [1.0, 0.0]),
        (3, [-1.0, 0.0]),
        (3, [0.0, 1.0]),
        (1, [0.0, -1.0]),
    ] {
        let mut prev = 0;
        for k in 1..=len {
            e.push((prev, next));
            pos.push([dir[0] * k as f64, dir[1] * k as f64, 0.0]);
            prev = next;
            next += 1;
        }
    }
    let g = Csr::from_edges(next, e).unwrap();
    let sigma = auto_bfg(&g, &pos, &SeedOptions::default());
    assert_eq!(sigma.components[0].primer_seed, 0);
    assert_eq!(sigma.final_seeds, vec![3, 6, 9]);
    for t in [0.3, 0.33] {
        for rule in [CapRule::Persistence(t), CapRule::Geodesic(t)] {
            let a = auto_bfg(&g, &pos, &opts(rule));
            assert_eq!(a.final_seeds, vec![3, 6, 9, 10], "{rule:?}");
        }
    }
    for t in [0.34, 1.0] {
        for rule in [CapRule::Persistence(t), CapRule::Geodesic(t)] {
            let a = auto_bfg(&g, &pos, &opts(rule));
            assert_eq!(a.final_seeds, vec![3, 6, 9], "{rule:?}");
        }
    }
    // The σ-distilled primer has lost {10} already, whatever τ.
    let a = auto_bfg(&g, &pos, &opts(CapRule::SigmaPersistence(0.0)));
    assert_eq!(a.final_seeds, vec![3, 6, 9]);
}

/// A Y: junction 0 at the origin, a stem 1..=4 along −x, a long branch
/// 5..=8 along (0.6, 0.8) and a short one 9, 10 along (0.6, −0.8), unit
/// spacing. The mean (−0.2, 0.51) is nearest 0. Primer caps {4}, {8}
/// (level 4 = depth) and {10} (level 2); σ of the segment lengths
/// [4, 4, 2] is 0.94, so Sigma keeps all three; {10} persists 2 = 0.5 ×
/// depth, {8} 4.
#[test]
fn y_short_branch_pruned_by_persistence_not_by_sigma() {
    let mut e = vec![(0, 1), (0, 5), (0, 9)];
    e.extend([(1, 2), (2, 3), (3, 4), (5, 6), (6, 7), (7, 8), (9, 10)]);
    let mut pos = vec![[0.0; 3]];
    pos.extend((1..=4).map(|k| [-(k as f64), 0.0, 0.0]));
    pos.extend((1..=4).map(|k| [0.6 * k as f64, 0.8 * k as f64, 0.0]));
    pos.extend((1..=2).map(|k| [0.6 * k as f64, -0.8 * k as f64, 0.0]));
    let g = Csr::from_edges(11, e).unwrap();
    let sigma = auto_bfg(&g, &pos, &SeedOptions::default());
    assert_eq!(sigma.components[0].primer_seed, 0);
    assert_eq!(sigma.final_seeds, vec![4, 8, 10]);
    for rule in [CapRule::Persistence(0.5), CapRule::Geodesic(0.5)] {
        assert_eq!(auto_bfg(&g, &pos, &opts(rule)).final_seeds, vec![4, 8, 10]);
    }
    for rule in [
        CapRule::Persistence(0.6),
        CapRule::SigmaPersistence(0.6),
        CapRule::Geodesic(0.6),
    ] {
        let a = auto_bfg(&g, &pos, &opts(rule));
        assert_eq!(a.final_seeds, vec![4, 8], "{rule:?}");
        // From the two long ends: 0 at level 4 is the junction, the short
        // branch a segment of 2 that σ (0.94) keeps.
        assert_eq!(a.bfg.kind_counts(), [0, 3, 7, 1], "{rule:?}");
    }
}

/// Odd input: no vertices, a single vertex, and three components (a path,
/// an edge, an isolated vertex), each seeded on its own; topo_bfg's
/// geodesic rule counts hops.
#[test]
fn odd_input_and_components() {
    let empty = Csr::from_edges(0, []).unwrap();
    for rule in [CapRule::Persistence(0.1), CapRule::Geodesic(0.1)] {
        let a = auto_bfg(&empty, &Vec::<[f64; 3]>::new(), &opts(rule));
        assert_eq!(a.bfg.front_count(), 0);
        let one = Csr::from_edges(1, []).unwrap();
        let a = auto_bfg(&one, &vec![[0.0; 3]], &opts(rule));
        assert_eq!(a.final_seeds, vec![0]);
        assert!(a.components[0].final_is_primer);
    }
    let mut e: Vec<(usize, usize)> = (0..4).map(|i| (i, i + 1)).collect();
    e.push((5, 6));
    let g = Csr::from_edges(8, e).unwrap();
    let pos: Vec<[f64; 3]> = (0..8).map(|i| [i as f64, 0.0, 0.0]).collect();
    for rule in [CapRule::Persistence(0.1), CapRule::Geodesic(0.1)] {
        let a = auto_bfg(&g, &pos, &opts(rule));
        // Path 0..5: seed 2, ends 0 and 4; edge 5-6: seed 5 (tie, the
        // first), its cap 6; vertex 7 alone.
        assert_eq!(a.final_seeds, vec![0, 4, 6, 7], "{rule:?}");
        assert!(a.bfg.unreached().is_empty());
        let t = topo_bfg(&g, 7, &opts(rule));
        assert!(t.bfg.unreached().is_empty());
        assert_eq!(t.components.len(), 3);
    }
}

#[test]
fn names_round_trip() {
    for r in [
        CapRule::Sigma,
        CapRule::Persistence(0.15),
        CapRule::SigmaPersistence(0.2),
        CapRule::Geodesic(0.05),
    ] {
        assert_eq!(r.name().parse::<CapRule>(), Ok(r));
    }
    assert!("persist".parse::<CapRule>().is_err());
    assert!("persist:x".parse::<CapRule>().is_err());
    assert!("persist:inf".parse::<CapRule>().is_err());
    assert!("other:0.1".parse::<CapRule>().is_err());
}

/// Non-finite positions: NaN lengths count as 0, infinite ones leave the
/// edge unused; every rule still seeds every vertex's component and the
/// final BFG reaches everything.
#[test]
fn non_finite_positions_do_not_panic() {
    let g = Csr::from_edges(5, (0..4).map(|i| (i, i + 1))).unwrap();
    for bad in [f64::NAN, f64::INFINITY, 1e300] {
        let pos: Vec<[f64; 3]> = (0..5)
            .map(|i| [if i == 4 { bad } else { i as f64 }, 0.0, 0.0])
            .collect();
        for rule in [CapRule::Persistence(0.2), CapRule::Geodesic(0.2)] {
            let a = auto_bfg(&g, &pos, &opts(rule));
            assert!(a.bfg.unreached().is_empty(), "{bad} {rule:?}");
            assert!(!a.final_seeds.is_empty());
            assert_eq!(a, auto_bfg(&g, &pos, &opts(rule)));
        }
    }
}
