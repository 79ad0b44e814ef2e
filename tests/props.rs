//! Property tests of the BFG invariants I1–I5 and distillation (docs/algorithms.md#invariants) against the naive reference.

use std::collections::BTreeSet;

use bfg::{auto_bfg, topo_bfg, Bfg, Csr, LevelRule, SeedOptions, TipRule};
use proptest::prelude::*;

use crate::reference::{
    adjacency, as_reference, reference_bfg, reference_distill, reference_fronts,
    reference_geodesic_levels,
};

/// A random multigraph with self-loops and repeated edges, and a seed set.
fn graph_and_seeds() -> impl Strategy<Value = (usize, Vec<(usize, usize)>, Vec<usize>)> {
    (1usize..40).prop_flat_map(|n| {
        (
            Just(n),
            prop::collection::vec((0..n, 0..n), 0..(3 * n)),
            prop::collection::vec(0..n, 1..4),
        )
    })
}

/// A random tree with extra edges: sparse, so many junctions and caps.
fn tree_like() -> impl Strategy<Value = (usize, Vec<(usize, usize)>, Vec<usize>)> {
    (2usize..60).prop_flat_map(|n| {
        (
            Just(n),
            prop::collection::vec(any::<prop::sample::Index>(), n - 1),
            prop::collection::vec((0..n, 0..n), 0..3),
            prop::collection::vec(0..n, 1..3),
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

/// SPEC §2 I1–I3, I5 and §3 against the reference ([`crate::invariants::check_bfg`],
/// shared with the fuzz targets); a violation panics, which proptest shrinks.
fn check_invariants(
    n: usize,
    edges: &[(usize, usize)],
    seeds: &[usize],
) -> Result<(), TestCaseError> {
    crate::invariants::check_bfg(n, edges, seeds);
    Ok(())
}

/// I4: relabelling the vertices gives an isomorphic BFG: the permuted
/// front vertex sets and the edges between them are the same.
fn check_isomorphism(
    n: usize,
    edges: &[(usize, usize)],
    seeds: &[usize],
    perm: &[usize],
) -> Result<(), TestCaseError> {
    let g = Csr::from_edges(n, edges.iter().copied()).unwrap();
    let pg = Csr::from_edges(n, edges.iter().map(|&(u, v)| (perm[u], perm[v]))).unwrap();
    let pseeds: Vec<usize> = seeds.iter().map(|&s| perm[s]).collect();
    for distil in [false, true] {
        let (a, b) = if distil {
            (
                Bfg::new(&g, seeds).unwrap().distill().bfg,
                Bfg::new(&pg, &pseeds).unwrap().distill().bfg,
            )
        } else {
            (
                Bfg::new(&g, seeds).unwrap(),
                Bfg::new(&pg, &pseeds).unwrap(),
            )
        };
        prop_assert_eq!(a.front_count(), b.front_count());
        let key = |x: &Bfg, f: usize, map: &dyn Fn(u32) -> u32| {
            let mut vs: Vec<u32> = x.vert(f).map(map).collect();
            vs.sort_unstable();
            vs
        };
        let a_sets: Vec<Vec<u32>> = (0..a.front_count())
            .map(|f| key(&a, f, &|v| perm[v as usize] as u32))
            .collect();
        let b_sets: Vec<Vec<u32>> = (0..b.front_count()).map(|f| key(&b, f, &|v| v)).collect();
        let mut index = std::collections::BTreeMap::new();
        for (f, s) in b_sets.iter().enumerate() {
            index.insert(s.clone(), f as u32);
        }
        let map: Vec<u32> = a_sets.iter().map(|s| index[s]).collect();
        let mapped: BTreeSet<(u32, u32)> = a
            .edges()
            .iter()
            .map(|&[x, y]| {
                (
                    map[x as usize].min(map[y as usize]),
                    map[x as usize].max(map[y as usize]),
                )
            })
            .collect();
        let bedges: BTreeSet<(u32, u32)> = b.edges().iter().map(|&[x, y]| (x, y)).collect();
        prop_assert_eq!(mapped, bedges);
        for f in 0..a.front_count() {
            prop_assert_eq!(a.kind(f), b.kind(map[f] as usize));
            prop_assert_eq!(a.front_level(f), b.front_level(map[f] as usize));
        }
    }
    Ok(())
}

/// A `Graph` that is not a `Csr` (so `Csr::from_graph` converts it), with
/// arcs in one direction only, a self-loop per vertex and an id out of range.
struct OneWay(usize, Vec<Vec<usize>>);

impl bfg::Graph for OneWay {
    fn vertex_count(&self) -> usize {
        self.0
    }
    fn neighbors(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
        self.1[v].iter().copied().chain([v, self.0 + 3])
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// `Csr::from_edges` and `Csr::from_graph` give every vertex its
    /// distinct neighbours, sorted, as the naive `BTreeSet` adjacency does.
    #[test]
    fn csr_matches_the_naive_adjacency((n, e, _s) in graph_and_seeds()) {
        let adj = adjacency(n, &e);
        let g = Csr::from_edges(n, e.iter().copied()).unwrap();
        let mut arcs = vec![Vec::new(); n];
        for &(u, v) in &e {
            arcs[u].push(v);
        }
        let h = Csr::from_graph(&OneWay(n, arcs));
        for (v, set) in adj.iter().enumerate() {
            let expected: Vec<u32> = set.iter().map(|&w| w as u32).collect();
            prop_assert_eq!(g.neighbors_slice(v), &expected[..]);
            prop_assert_eq!(h.neighbors_slice(v), &expected[..]);
        }
        prop_assert_eq!(g.edge_count(), adj.iter().map(BTreeSet::len).sum::<usize>() / 2);
    }

    #[test]
    fn bfg_matches_reference_on_random_graphs((n, e, s) in graph_and_seeds()) {
        check_invariants(n, &e, &s)?;
    }

    #[test]
    fn bfg_matches_reference_on_trees((n, e, s) in tree_like()) {
        check_invariants(n, &e, &s)?;
    }

    #[test]
    fn relabelling_gives_an_isomorphic_bfg(
        (n, e, s, perm) in tree_like().prop_flat_map(|(n, e, s)| {
            (Just(n), Just(e), Just(s), Just((0..n).collect::<Vec<_>>()).prop_shuffle())
        })
    ) {
        check_isomorphism(n, &e, &s, &perm)?;
    }

    /// The per-component drivers: every vertex covered, one BFG component per
    /// graph component, σ per component as the reference computes it, and
    /// deterministic.
    #[test]
    fn drivers_cover_every_component((n, e, _s) in graph_and_seeds(), seed in any::<u64>()) {
        let g = Csr::from_edges(n, e.iter().copied()).unwrap();
        let comps = bfg::Components::new(&g);
        for rule in [TipRule::Core, TipRule::Vert, TipRule::Deepest] {
            let opts = SeedOptions { tips: rule, ..Default::default() };
            let a = topo_bfg(&g, seed, &opts);
            prop_assert!(a.bfg.unreached().is_empty());
            prop_assert_eq!(a.bfg.component_count(), comps.count());
            prop_assert_eq!(a.components.len(), comps.count());
            prop_assert_eq!(&a, &topo_bfg(&g, seed, &opts));
            // The final BFG equals the reference distillation (σ per
            // component) of the reference BFG of the same seeds, renumbered
            // component by component.
            let naive = reference_bfg(&adjacency(n, &e), &a.final_seeds.iter().map(|&x| x as usize).collect::<Vec<_>>());
            let group: Vec<u32> = naive.fronts.iter().map(|f| comps.of[f.core[0] as usize]).collect();
            let (rd, rounds) = reference_distill(&naive, &group);
            prop_assert_eq!(a.distill_rounds, rounds);
            let mut ours: Vec<_> = as_reference(&a.bfg).fronts.into_iter().map(|f| f.vert).collect();
            let mut theirs: Vec<_> = rd.fronts.into_iter().map(|f| f.vert).collect();
            ours.sort();
            theirs.sort();
            prop_assert_eq!(ours, theirs);
            // Fronts come component by component.
            let groups: Vec<u32> = (0..a.bfg.front_count()).map(|f| a.bfg.front_group(f)).collect();
            prop_assert!(groups.windows(2).all(|w| w[0] <= w[1]));
        }
    }

    /// The drivers, every segmentation method and the skeleton keep the
    /// SPEC §4–§5 invariants ([`crate::invariants`], shared with the `core`
    /// fuzz target).
    #[test]
    fn drivers_segmentations_and_skeletons_keep_the_invariants((n, e, _s) in graph_and_seeds(), seed in any::<u64>()) {
        let g = Csr::from_edges(n, e.iter().copied()).unwrap();
        let pos: Vec<[f64; 3]> = (0..n).map(|i| [(i as f64 * 0.37).sin(), (i as f64).cos(), i as f64 * 0.01]).collect();
        for a in [auto_bfg(&g, &pos, &SeedOptions::default()), topo_bfg(&g, seed, &SeedOptions::default())] {
            crate::invariants::check_analysis(&g, &a);
            for m in [bfg::SegmentMethod::Literal, bfg::SegmentMethod::AbsorbJunctions, bfg::SegmentMethod::refined()] {
                crate::invariants::check_segmentation(&a.bfg, &bfg::segment(&g, &a.bfg, &m));
            }
            let sk = bfg::Skeleton::new(&a.bfg, &pos, &bfg::SkeletonOptions::default());
            crate::invariants::check_skeleton(&a.bfg, &sk, pos.iter().flatten().all(|c| c.abs() < crate::invariants::FINITE_RANGE));
        }
    }

    /// Limb units (D69), trimmed branches (D100), limb rests (D101),
    /// branching pieces (D102) and trimmed bodies (D103) keep the refined
    /// segmentation a partition of the reached vertices (§5.1 invariants),
    /// with every core vertex labelled as its front's segment (every
    /// vertex, without trimmed branches), and are deterministic; on sparse tree-like
    /// graphs, with many junctions and inter-junction chains, distilled or
    /// not.
    #[test]
    fn limb_units_keep_a_deterministic_partition(
        (n, e, s) in tree_like(),
        share in prop_oneof![Just(0.0), 0.0f64..1.2, Just(f64::INFINITY), Just(f64::NAN)],
        whole in any::<bool>(),
        min_fraction in prop_oneof![Just(0.0), Just(0.015), Just(0.1)],
        distil in any::<bool>(),
        trimmed in prop_oneof![Just(f64::INFINITY), Just(0.0), Just(0.9), Just(f64::NAN)],
        rest in prop_oneof![Just(f64::INFINITY), Just(0.0), Just(6.0), 0.0f64..20.0, Just(f64::NAN)],
        split in any::<bool>(),
        body in prop_oneof![Just(f64::INFINITY), Just(0.0), 0.0f64..0.5, Just(f64::NAN)],
    ) {
        let g = Csr::from_edges(n, e.iter().copied()).unwrap();
        let raw = Bfg::new(&g, &s).unwrap();
        let b = if distil { raw.distill().bfg } else { raw };
        let m = bfg::SegmentMethod::Refined(bfg::RefineOptions {
            limb_share: share,
            limb_whole: whole,
            min_fraction,
            trimmed_elongation: trimmed,
            limb_rest: rest,
            trimmed_split: split,
            trimmed_body: body,
            ..bfg::RefineOptions::default()
        });
        let r = bfg::segment(&g, &b, &m);
        crate::invariants::check_segmentation(&b, &r);
        // Core vertices always take their front's segment; absorbed ones
        // too unless trimmed branches (D100) are on.
        let on = trimmed.is_finite();
        for f in 0..b.front_count() {
            for &v in b.core(f) {
                prop_assert_eq!(r.labels[v as usize], r.front_segment[f]);
            }
            if !on {
                for &v in b.absorbed(f) {
                    prop_assert_eq!(r.labels[v as usize], r.front_segment[f]);
                }
            }
        }
        prop_assert_eq!(&r, &bfg::segment(&g, &b, &m));
    }

    /// Geodesic levels (D89): on a connected graph, AutoBFG's final BFG on
    /// `LevelRule::Geodesic(k)` has the fronts, numbering, levels and edges
    /// of the reference built on the levels' definition (Bellman–Ford
    /// bands, least band plus hops) and σ-distilled by the reference (so
    /// I1 and I2 hold on the levels, which the reference's fronts and
    /// edges are by definition); every graph edge joins equal or
    /// consecutive levels, the BFG is connected (I3), its loops are the
    /// undistilled BFG's cycle rank (I5), and a band width is positive.
    #[test]
    fn geodesic_levels_match_the_reference(
        (n, e, _s) in graph_and_seeds(),
        k in prop_oneof![Just(1.0), Just(1e9), 0.3f64..30.0],
    ) {
        let mut e = e;
        e.extend((1..n).map(|i| (i - 1, i)));
        let g = Csr::from_edges(n, e.iter().copied()).unwrap();
        let pos: Vec<[f64; 3]> = (0..n)
            .map(|i| [((i * 7) % 5) as f64, ((i * 3) % 4) as f64 * 0.7, i as f64 * 0.25])
            .collect();
        let opts = SeedOptions {
            levels: LevelRule::Geodesic(k),
            ..SeedOptions::refined()
        };
        let a = auto_bfg(&g, &pos, &opts);
        let adj = adjacency(n, &e);
        let levels = reference_geodesic_levels(&adj, &pos, &a.final_seeds, k);
        let raw = reference_fronts(&adj, &levels);
        let (r, _) = reference_distill(&raw, &vec![0; raw.fronts.len()]);
        prop_assert_eq!(&as_reference(&a.bfg), &r);
        for (u, w) in g.edges() {
            let (lu, lw) = (a.bfg.level(u).unwrap(), a.bfg.level(w).unwrap());
            prop_assert!(lu.abs_diff(lw) <= 1);
        }
        prop_assert_eq!(a.bfg.component_count(), 1);
        let rank = |b: &crate::reference::RefBfg| crate::invariants::cycle_rank(b.fronts.len(), &b.edges);
        prop_assert_eq!(a.bfg.loops(), rank(&raw));
        prop_assert_eq!(rank(&r), rank(&raw));
        prop_assert!(a.bfg.band_width().is_none_or(|h| h > 0.0));
    }

    /// Distillation never reads positions: AutoBFG with two geometries that
    /// pick the same primer seeds gives the same BFG, even though one of them
    /// moves every vertex.
    #[test]
    fn auto_bfg_depends_on_positions_only_through_the_primer_seed((n, e, _s) in graph_and_seeds(), shift in -5.0f64..5.0) {
        let g = Csr::from_edges(n, e.iter().copied()).unwrap();
        let pos: Vec<[f64; 3]> = (0..n).map(|i| [(i as f64 * 0.37).sin(), (i as f64).cos(), i as f64 * 0.01]).collect();
        let moved: Vec<[f64; 3]> = pos.iter().map(|p| [p[0] + shift, p[1] - shift, p[2] + 2.0 * shift]).collect();
        let a = auto_bfg(&g, &pos, &SeedOptions::default());
        let b = auto_bfg(&g, &moved, &SeedOptions::default());
        if a.components.iter().zip(&b.components).all(|(x, y)| x.primer_seed == y.primer_seed) {
            prop_assert_eq!(a.bfg, b.bfg);
        }
    }
}

#[test]
fn long_chain_does_not_overflow_the_stack() {
    let n = 300_000;
    let g = Csr::from_edges(n, (0..n - 1).map(|i| (i, i + 1))).unwrap();
    let b = Bfg::new(&g, &[0]).unwrap();
    assert_eq!(b.front_count(), n);
    assert_eq!(b.kind_counts(), [0, 2, n - 2, 0]);
    let d = b.distill();
    assert_eq!(d.bfg.front_count(), n);
    let a = topo_bfg(&g, 7, &SeedOptions::default());
    assert_eq!(a.bfg.kind_counts()[1], 2);
    assert_eq!(g.vertex_count(), n);
}
