//! The distillation rules beyond SPEC §3 (`bfg::DistillRule`,
//! docs/skeleton.md#part-consistency): hand-computed cases and properties
//! against the σ rule (SPEC §3), which stays the default.

use bfg::{Bfg, Csr, DistillRule};
use proptest::prelude::*;

/// A star seeded at its centre (vertex 0) with arms of the given vertex
/// counts: every arm is a cap segment as long as the arm, the depth is the
/// longest arm.
fn star(arms: &[usize]) -> Bfg {
    let mut e = vec![];
    let mut next = 1;
    for &len in arms {
        let mut prev = 0;
        for _ in 0..len {
            e.push((prev, next));
            prev = next;
            next += 1;
        }
    }
    let g = Csr::from_edges(next, e).unwrap();
    Bfg::new(&g, &[0]).unwrap()
}

/// Arms 12, 12, 3, 3 and a hair. Round 0 trims the hair. σ of
/// [12, 12, 3, 3] is 4.5 (mean 7.5, every deviation 4.5), so σ trims both
/// arms of 3 and the centre becomes a pipe. Depth 12: at τ = 0.2 the
/// threshold is min(4.5, 2.4) = 2.4, nothing more is trimmed, the centre
/// stays a junction of degree 4.
#[test]
fn sigma_depth_keeps_arms_longer_than_the_depth_share() {
    let b = star(&[12, 12, 3, 3, 1]);
    assert_eq!(b.front_count(), 32);
    let s = b.clone().into_distilled_with(DistillRule::Sigma);
    assert_eq!(s.rounds, 2);
    assert_eq!(s.trimmed_fronts, 1 + 6);
    assert_eq!(s.bfg.kind_counts(), [0, 2, 23, 0]);
    assert_eq!(s.trace[1].sigma, 4.5);
    // Segments come in order of their cap's front id: the short arms'
    // caps are at lower levels.
    assert_eq!(s.trace[1].lengths, vec![3, 3, 12, 12]);
    assert_eq!(s.trace[1].trimmed, vec![true, true, false, false]);

    let d = b.into_distilled_with(DistillRule::SigmaDepth(0.2));
    assert_eq!(d.rounds, 1);
    assert_eq!(d.trimmed_fronts, 1);
    assert_eq!(d.bfg.kind_counts(), [0, 4, 26, 1]);
    assert!((d.trace[1].sigma - 2.4).abs() < 1e-12);
    assert_eq!(d.trace[1].trimmed, vec![false; 4]);
}

/// Where σ is below the depth share, the rule is σ: arms 10, 10, 10, 2
/// have σ = 3.46 < 0.5 × 10, so both trim the arm of 2 and nothing else.
#[test]
fn sigma_depth_is_sigma_when_sigma_is_smaller() {
    let b = star(&[10, 10, 10, 2]);
    let s = b.clone().into_distilled_with(DistillRule::Sigma);
    let d = b.into_distilled_with(DistillRule::SigmaDepth(0.5));
    assert_eq!(s, d);
    assert_eq!(d.trimmed_fronts, 2);
    assert_eq!(d.bfg.kind_counts(), [0, 3, 27, 1]);
}

#[test]
fn rule_names_round_trip_and_bad_ones_are_refused() {
    for r in [
        DistillRule::Sigma,
        DistillRule::Relative(0.1),
        DistillRule::SigmaDepth(0.15),
    ] {
        assert_eq!(r.name().parse::<DistillRule>(), Ok(r));
    }
    for bad in [
        "sigma-depth",
        "sigma-depth:-1",
        "sigma-depth:inf",
        "depth:0.1",
    ] {
        let e = bad.parse::<DistillRule>().unwrap_err();
        assert!(e.contains("sigma-depth:T"), "{e}");
    }
}

/// A random tree with a few extra edges (many junctions, caps and some
/// loops) and one to three seeds.
fn tree_like() -> impl Strategy<Value = (usize, Vec<(usize, usize)>, Vec<usize>)> {
    (2usize..80).prop_flat_map(|n| {
        (
            Just(n),
            prop::collection::vec(any::<prop::sample::Index>(), n - 1),
            prop::collection::vec((0..n, 0..n), 0..4),
            prop::collection::vec(0..n, 1..4),
        )
            .prop_map(|(n, parents, extra, seeds)| {
                let mut e: Vec<(usize, usize)> = parents
                    .iter()
                    .enumerate()
                    .map(|(i, p)| (i + 1, p.index(i + 1)))
                    .collect();
                e.extend(extra);
                (n, e, seeds)
            })
    })
}

fn population_sd(x: &[u32]) -> f64 {
    let n = x.len() as f64;
    let m = x.iter().map(|&v| v as f64).sum::<f64>() / n;
    (x.iter().map(|&v| (v as f64 - m).powi(2)).sum::<f64>() / n).sqrt()
}

proptest! {
    /// SPEC §3's guarantees hold for `SigmaDepth`: loops are kept (I5),
    /// the fronts still partition the reached vertices (I1), every σ
    /// round's threshold is min(σ of its lengths, τ × depth), and no round
    /// after round 0 trims the longest cap segment of its group.
    #[test]
    fn sigma_depth_keeps_the_spec_guarantees((n, e, seeds) in tree_like(), tau in 0.0f64..1.0) {
        let g = Csr::from_edges(n, e).unwrap();
        let b = Bfg::new(&g, &seeds).unwrap();
        let depth = (0..b.front_count()).map(|f| b.front_level(f)).max().unwrap_or(0) as f64;
        let d = b.clone().into_distilled_with(DistillRule::SigmaDepth(tau));
        prop_assert_eq!(d.bfg.loops(), b.loops());
        let reached = b.vertex_count() - b.unreached().len();
        let held: usize = (0..d.bfg.front_count()).map(|f| d.bfg.vert_len(f)).sum();
        prop_assert_eq!(held, reached);
        let mut seen = vec![false; b.vertex_count()];
        for f in 0..d.bfg.front_count() {
            for v in d.bfg.vert(f) {
                prop_assert!(!seen[v as usize], "vertex {} in two fronts", v);
                seen[v as usize] = true;
            }
        }
        for t in d.trace.iter().filter(|t| t.round > 0) {
            let want = population_sd(&t.lengths).min(tau * depth);
            prop_assert!((t.sigma - want).abs() < 1e-9, "threshold {} want {}", t.sigma, want);
            let longest = *t.lengths.iter().max().unwrap();
            for (l, cut) in t.lengths.iter().zip(&t.trimmed) {
                prop_assert!(!(*cut && *l == longest), "trimmed the longest segment {}", l);
                prop_assert_eq!(*cut, (*l as f64) < t.sigma);
            }
        }
    }

    /// τ = ∞ is σ exactly (SPEC §3), and τ = 0 trims the hairs only.
    #[test]
    fn sigma_depth_limits((n, e, seeds) in tree_like()) {
        let g = Csr::from_edges(n, e).unwrap();
        let b = Bfg::new(&g, &seeds).unwrap();
        let s = b.clone().into_distilled_with(DistillRule::Sigma);
        let inf = b.clone().into_distilled_with(DistillRule::SigmaDepth(f64::INFINITY));
        prop_assert_eq!(&s, &inf);
        prop_assert_eq!(&s, &b.distill());
        let zero = b.clone().into_distilled_with(DistillRule::SigmaDepth(0.0));
        let hairs: usize = zero
            .trace
            .iter()
            .filter(|t| t.round == 0)
            .map(|t| t.trimmed.iter().filter(|c| **c).count())
            .sum();
        prop_assert_eq!(zero.trimmed_fronts, hairs);
        prop_assert_eq!(zero.rounds, 1);
    }
}
