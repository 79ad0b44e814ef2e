//! Property tests of the BFG invariants I1–I5 and distillation (docs/algorithms.md#invariants) against the naive reference.

use std::collections::BTreeSet;

use bfg::{auto_bfg, topo_bfg, Bfg, Csr, FrontKind, SeedOptions, TipRule};
use proptest::prelude::*;

use crate::reference::{adjacency, as_reference, reference_bfg, reference_distill};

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

fn cycle_rank(n_fronts: usize, edges: &BTreeSet<(u32, u32)>) -> usize {
    // Components by union–find, independently of the crate.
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

fn check_invariants(
    n: usize,
    edges: &[(usize, usize)],
    seeds: &[usize],
) -> Result<(), TestCaseError> {
    let g = Csr::from_edges(n, edges.iter().copied()).unwrap();
    let adj = adjacency(n, edges);
    let fast = Bfg::new(&g, seeds).unwrap();
    let naive = reference_bfg(&adj, seeds);
    // Same fronts, numbering, levels and edges as the reference (I1, I2).
    prop_assert_eq!(as_reference(&fast), naive.clone());

    // I1 directly: partition of the reached vertices, no edge inside a level
    // between two fronts.
    let mut seen = vec![false; n];
    for f in 0..fast.front_count() {
        for &v in fast.core(f) {
            prop_assert!(!seen[v as usize]);
            seen[v as usize] = true;
            prop_assert_eq!(fast.front_of(v as usize), Some(f));
        }
    }
    for v in 0..n {
        prop_assert_eq!(seen[v], fast.level(v).is_some());
        prop_assert_eq!(!seen[v], fast.unreached().contains(&(v as u32)));
    }
    for (u, w) in g.edges() {
        if let (Some(lu), Some(lw)) = (fast.level(u), fast.level(w)) {
            prop_assert!(lu.abs_diff(lw) <= 1);
            if lu == lw {
                prop_assert_eq!(fast.front_of(u), fast.front_of(w));
            } else {
                // I2: the edge is a front edge.
                let (a, b) = if lu < lw { (u, w) } else { (w, u) };
                let e = [
                    fast.front_of(a).unwrap() as u32,
                    fast.front_of(b).unwrap() as u32,
                ];
                prop_assert!(fast.edges().binary_search(&e).is_ok());
            }
        }
    }
    // Kinds by degree.
    for f in 0..fast.front_count() {
        prop_assert_eq!(
            fast.kind(f),
            FrontKind::from_degree(fast.front_neighbors(f).len())
        );
    }
    // I3: BFG components = seeded graph components.
    let comps = bfg::Components::new(&g);
    let seeded: BTreeSet<u32> = seeds.iter().map(|&s| comps.of[s]).collect();
    prop_assert_eq!(fast.component_count(), seeded.len());
    // I5: loops are the cycle rank.
    prop_assert_eq!(fast.loops(), cycle_rank(fast.front_count(), &naive.edges));

    // Distillation against the reference; loops preserved; σ rounds never
    // trim the longest cap segment; vert(f) partitions the reached vertices.
    let d = fast.distill();
    let (rd, rounds) = reference_distill(&naive, &vec![0; naive.fronts.len()]);
    prop_assert_eq!(as_reference(&d.bfg), rd);
    prop_assert_eq!(d.rounds, rounds);
    prop_assert!(d.rounds >= 1);
    prop_assert_eq!(d.bfg.loops(), fast.loops());
    for t in d.trace.iter().filter(|t| t.round > 0) {
        let max = *t.lengths.iter().max().unwrap();
        for (l, cut) in t.lengths.iter().zip(&t.trimmed) {
            if *l == max {
                prop_assert!(!cut, "a σ round trimmed a longest cap segment");
            }
        }
    }
    let mut seen = vec![false; n];
    for f in 0..d.bfg.front_count() {
        for v in d.bfg.vert(f) {
            prop_assert!(!seen[v as usize]);
            seen[v as usize] = true;
            prop_assert_eq!(d.bfg.front_of(v as usize), Some(f));
        }
    }
    for v in 0..n {
        prop_assert_eq!(seen[v], fast.level(v).is_some());
    }
    // A BFG without junctions is never trimmed.
    if fast.kind_counts()[3] == 0 {
        prop_assert_eq!(&d.bfg, &fast);
    }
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

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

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
            let opts = SeedOptions { tips: rule };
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
