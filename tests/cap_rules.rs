//! Property tests of the cap rules (`bfg::CapRule`): deterministic, a seed
//! in every component, fewer seeds for a larger τ, and the geodesic rule
//! against a naive reference (Bellman–Ford distances, persistence by
//! re-checking connectivity at every threshold).

use bfg::{auto_bfg, CapRule, Components, Csr, SeedOptions};
use proptest::prelude::*;

/// A random forest with a few extra edges and random integer positions.
fn forest() -> impl Strategy<Value = (usize, Vec<(usize, usize)>, Vec<[f64; 3]>)> {
    (1usize..50).prop_flat_map(|n| {
        (
            Just(n),
            prop::collection::vec((any::<prop::sample::Index>(), any::<bool>()), n - 1),
            prop::collection::vec((0..n, 0..n), 0..3),
            prop::collection::vec((0i32..8, 0i32..8, 0i32..8), n),
        )
            .prop_map(|(n, parents, extra, p)| {
                // One edge in eight left out: several components.
                let mut e: Vec<(usize, usize)> = parents
                    .iter()
                    .enumerate()
                    .filter(|(i, (_, skip))| !(*skip && i % 8 == 0))
                    .map(|(i, (p, _))| (i + 1, p.index(i + 1)))
                    .collect();
                e.extend(extra);
                let pos = p
                    .into_iter()
                    .map(|(x, y, z)| [x as f64, y as f64, z as f64])
                    .collect();
                (n, e, pos)
            })
    })
}

fn opts(caps: CapRule) -> SeedOptions {
    SeedOptions {
        caps,
        ..Default::default()
    }
}

/// The geodesic rule's final seeds, computed naively.
fn naive_geodesic(g: &Csr, pos: &[[f64; 3]], primer: &[u32], tau: f64) -> Vec<u32> {
    let n = g.vertex_count();
    let len = |u: usize, v: usize| {
        (0..3)
            .map(|k| (pos[u][k] - pos[v][k]).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let mut d = vec![f64::INFINITY; n];
    for &s in primer {
        d[s as usize] = 0.0;
    }
    for _ in 0..n {
        for u in 0..n {
            for &v in g.neighbors_slice(u) {
                let c = d[u] + len(u, v as usize);
                if c < d[v as usize] {
                    d[v as usize] = c;
                }
            }
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| d[b].total_cmp(&d[a]).then(a.cmp(&b)));
    let mut rank = vec![0; n];
    for (r, &x) in order.iter().enumerate() {
        rank[x] = r;
    }
    let comps = Components::new(g);
    let mut far = vec![0.0f64; comps.count()];
    for v in 0..n {
        let c = comps.of[v] as usize;
        far[c] = far[c].max(d[v]);
    }
    let mut out = Vec::new();
    for m in 0..n {
        if g.neighbors_slice(m)
            .iter()
            .any(|&y| rank[y as usize] < rank[m])
        {
            continue; // not a maximum
        }
        // The first threshold at which m reaches an older vertex.
        let mut pers = f64::INFINITY;
        for t in rank[m]..n {
            let mut seen = vec![false; n];
            let mut stack = vec![m];
            seen[m] = true;
            let mut older = false;
            while let Some(x) = stack.pop() {
                older |= rank[x] < rank[m];
                for &y in g.neighbors_slice(x) {
                    let y = y as usize;
                    if !seen[y] && rank[y] <= t {
                        seen[y] = true;
                        stack.push(y);
                    }
                }
            }
            if older {
                pers = d[m] - d[order[t]];
                break;
            }
        }
        let c = comps.of[m] as usize;
        if (pers == f64::INFINITY || pers >= tau * far[c]) && m as u32 != primer[c] {
            out.push(m as u32);
        }
    }
    for c in 0..comps.count() {
        if !out.iter().any(|&v| comps.of[v as usize] as usize == c) {
            out.push(primer[c]);
        }
    }
    out.sort_unstable();
    out
}

proptest! {
    #[test]
    fn cap_rules_are_deterministic_and_cover_components(
        (n, e, pos) in forest(),
        tau in 0.0f64..1.2,
    ) {
        let g = Csr::from_edges(n, e.iter().copied()).unwrap();
        let comps = Components::new(&g);
        for rule in [CapRule::Persistence(tau), CapRule::SigmaPersistence(tau), CapRule::Geodesic(tau)] {
            let a = auto_bfg(&g, &pos, &opts(rule));
            prop_assert_eq!(&a, &auto_bfg(&g, &pos, &opts(rule)));
            prop_assert!(a.bfg.unreached().is_empty());
            prop_assert_eq!(a.components.len(), comps.count());
            for c in 0..comps.count() {
                prop_assert!(a.final_seeds.iter().any(|&v| comps.of[v as usize] as usize == c));
            }
            prop_assert!(a.final_seeds.windows(2).all(|w| w[0] < w[1]));
            // A larger τ keeps a subset of the seeds (or falls back to the
            // primer seed).
            let bigger = match rule {
                CapRule::Persistence(t) => CapRule::Persistence(t + 0.3),
                CapRule::SigmaPersistence(t) => CapRule::SigmaPersistence(t + 0.3),
                CapRule::Geodesic(t) => CapRule::Geodesic(t + 0.3),
                CapRule::Sigma => CapRule::Sigma,
            };
            let b = auto_bfg(&g, &pos, &opts(bigger));
            let primers: Vec<u32> = a.components.iter().map(|c| c.primer_seed).collect();
            for v in &b.final_seeds {
                prop_assert!(a.final_seeds.contains(v) || primers.contains(v));
            }
        }
        let a = auto_bfg(&g, &pos, &opts(CapRule::Geodesic(tau)));
        let primers: Vec<u32> = a.components.iter().map(|c| c.primer_seed).collect();
        prop_assert_eq!(&a.final_seeds, &naive_geodesic(&g, &pos, &primers, tau));
    }
}
