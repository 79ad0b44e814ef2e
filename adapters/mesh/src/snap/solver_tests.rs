//! Tests of the max-flow solvers (`maxflow.rs`'s Dinic, `push_relabel.rs`),
//! written once and run on each solver: hand-computed cuts, brute force on
//! random networks of up to 8 nodes, and the Dinic's cut value on networks
//! too large for brute force (decisions D68, D73).

use super::maxflow::Network;
use super::push_relabel;
use proptest::prelude::*;

/// A solver: the source side of a minimum cut.
type Solver = fn(&Network) -> Vec<bool>;

/// Every solver, by name: each test runs on all of them.
const SOLVERS: [(&str, Solver); 2] = [
    ("Dinic", Network::min_cut),
    ("push–relabel", push_relabel::min_cut),
];

/// The solvers checked against the Dinic (the reference) where brute force
/// cannot go.
fn against_dinic() -> impl Iterator<Item = (&'static str, Solver)> {
    SOLVERS.into_iter().filter(|&(name, _)| name != "Dinic")
}

/// Brute force over every source side: the minimum cut value.
fn brute(net: &Network) -> f64 {
    let n = net.nodes();
    let mut best = f64::INFINITY;
    for mask in 0u32..(1 << n) {
        let side = |u: usize| mask >> u & 1 == 1;
        best = best.min(cut_value(net, &(0..n).map(side).collect::<Vec<_>>()));
    }
    best
}

/// The capacity of the cut whose source side is `side`.
fn cut_value(net: &Network, side: &[bool]) -> f64 {
    let mut c = 0.0;
    for &(u, v, w) in net.edges() {
        if side[u as usize] != side[v as usize] {
            c += w;
        }
    }
    for (u, &s) in side.iter().enumerate() {
        c += if s { net.sink(u) } else { net.source(u) };
    }
    c
}

/// A random network of up to 8 nodes: capacities in halves (exact in
/// floats) so that the minimum cuts of the solvers can be compared exactly,
/// and some real-valued ones.
fn network(n: usize, bits: &[u64], real: bool) -> Network {
    let mut net = Network::new(n);
    let mut k = 0;
    let mut next = || {
        k += 1;
        bits[k % bits.len()].wrapping_mul(0x9E37_79B9_7F4A_7C15 ^ k as u64)
    };
    let c = |x: u64| {
        if real {
            (x % 1000) as f64 / 137.0
        } else {
            (x % 5) as f64 * 0.5
        }
    };
    for u in 0..n {
        for v in u + 1..n {
            if next() % 3 != 0 {
                net.edge(u, v, c(next()));
            }
        }
        net.link_source(u, c(next()));
        net.link_sink(u, c(next()));
    }
    net
}

/// `n` nodes, two random edges each, a strong tie to one terminal on a
/// fifth of them and weak ties on the rest, as in a band.
fn sparse(seed: u64, n: usize) -> Network {
    let mut net = Network::new(0);
    sparse_into(&mut net, seed, n);
    net
}

/// [`sparse`] written into `net` (reset first).
fn sparse_into(net: &mut Network, seed: u64, n: usize) {
    let mut rng = bfg::SplitMix64::new(seed);
    net.reset(n);
    for u in 0..n {
        for _ in 0..2 {
            let v = (rng.next_u64() % n as u64) as usize;
            if v != u {
                let c = (rng.next_u64() % 1000) as f64 / 77.0;
                net.edge(u, v, c);
            }
        }
        let c = (rng.next_u64() % 1000) as f64 / 300.0;
        match rng.next_u64() % 10 {
            0 => net.link_source(u, 10.0 * c),
            1 => net.link_sink(u, 10.0 * c),
            2..=5 => net.link_source(u, 0.1 * c),
            _ => net.link_sink(u, 0.1 * c),
        }
    }
}

/// A `w` × `w` grid with random capacities (too large for brute force),
/// the left column tied to the source, the right to the sink, weak random
/// ties everywhere.
fn grid(w: usize) -> Network {
    let mut rng = bfg::SplitMix64::new(11);
    let mut net = Network::new(w * w);
    for y in 0..w {
        for x in 0..w {
            let u = y * w + x;
            let mut r = || (rng.next_u64() % 1000) as f64 / 100.0;
            if x + 1 < w {
                let c = r();
                net.edge(u, u + 1, c);
            }
            if y + 1 < w {
                let c = r();
                net.edge(u, u + w, c);
            }
            if x == 0 {
                net.link_source(u, 50.0);
            }
            if x == w - 1 {
                net.link_sink(u, 50.0);
            }
            let c = r() * 0.1;
            if u.is_multiple_of(2) {
                net.link_source(u, c);
            } else {
                net.link_sink(u, c);
            }
        }
    }
    net
}

/// A path s – 0 – 1 – 2 – 3 – t whose cheapest edge is 1–2 (capacity 1
/// against 5): the cut falls there, nodes 0 and 1 on the source side.
#[test]
fn path_is_cut_at_its_cheapest_edge() {
    let mut net = Network::new(4);
    net.link_source(0, 10.0);
    net.edge(0, 1, 5.0);
    net.edge(1, 2, 1.0);
    net.edge(2, 3, 5.0);
    net.link_sink(3, 10.0);
    for (name, min_cut) in SOLVERS {
        assert_eq!(min_cut(&net), vec![true, true, false, false], "{name}");
    }
}

/// A node tied to both terminals (source 3, sink 2) keeps 1 towards the
/// source; its neighbour with sink 0.5 is cheaper to cut off (0.5 < its
/// edge 4), so it goes with the source: cut value 0.5 + 2.
#[test]
fn both_terminals_on_one_node() {
    let mut net = Network::new(2);
    net.link_source(0, 3.0);
    net.link_sink(0, 2.0);
    net.edge(0, 1, 4.0);
    net.link_sink(1, 0.5);
    for (name, min_cut) in SOLVERS {
        let side = min_cut(&net);
        assert_eq!(side, vec![true, true], "{name}");
        assert!((cut_value(&net, &side) - 2.5).abs() < 1e-12, "{name}");
    }
}

/// No nodes; nothing tied to a terminal (everything on the sink side); a
/// node tied to the source alone next to an untied edge.
#[test]
fn empty_and_isolated() {
    let mut untied = Network::new(2);
    untied.edge(0, 1, 1.0);
    let mut isolated = Network::new(3);
    isolated.edge(0, 1, 1.0);
    isolated.link_source(2, 1.0);
    for (name, min_cut) in SOLVERS {
        assert!(min_cut(&Network::new(0)).is_empty(), "{name}");
        assert_eq!(min_cut(&untied), vec![false, false], "{name}");
        assert_eq!(min_cut(&isolated), vec![false, false, true], "{name}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    /// Each solver's cut has the brute-force minimum value and, with exact
    /// capacities, is the Dinic's smallest source side.
    #[test]
    fn matches_dinic_and_brute_force(
        n in 1usize..9,
        bits in proptest::collection::vec(any::<u64>(), 1..40),
        real in any::<bool>(),
    ) {
        let net = network(n, &bits, real);
        let best = brute(&net);
        let dinic = net.min_cut();
        for (name, min_cut) in SOLVERS {
            let side = min_cut(&net);
            let v = cut_value(&net, &side);
            prop_assert!((v - best).abs() <= 1e-9 * (1.0 + best), "{}: {} vs {}", name, v, best);
            if !real {
                prop_assert_eq!(&side, &dinic, "{}", name);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    /// Sparse random networks of up to 80 nodes (too many for brute force)
    /// with strong and weak terminal ties: each solver's cut has the
    /// Dinic's value.
    #[test]
    fn sparse_networks_match_dinic(seed in any::<u64>(), n in 5usize..80) {
        let net = sparse(seed, n);
        let d = cut_value(&net, &net.min_cut());
        for (name, min_cut) in against_dinic() {
            let v = cut_value(&net, &min_cut(&net));
            prop_assert!((v - d).abs() <= 1e-9 * (1.0 + d), "{}: {} vs {}", name, v, d);
        }
    }
}

/// The 60 × 60 grid: each solver finds the Dinic's cut.
#[test]
fn grid_matches_dinic() {
    let net = grid(60);
    let d = net.min_cut();
    let vd = cut_value(&net, &d);
    for (name, min_cut) in against_dinic() {
        let side = min_cut(&net);
        let v = cut_value(&net, &side);
        assert!((v - vd).abs() <= 1e-9 * vd, "{name}: {v} vs {vd}");
        assert_eq!(side, d, "{name}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100))]
    /// One push–relabel solver and one network, reset between networks of
    /// growing and shrinking sizes (as the snap reuses them from band to
    /// band), give exactly the cuts of fresh ones.
    #[test]
    fn reused_solver_and_network_match_fresh(
        runs in proptest::collection::vec((any::<u64>(), 0usize..80), 1..8),
    ) {
        let mut solver = push_relabel::PushRelabel::default();
        let mut net = Network::new(0);
        for &(seed, n) in &runs {
            sparse_into(&mut net, seed, n);
            let fresh = sparse(seed, n);
            prop_assert_eq!(solver.min_cut(&net), &push_relabel::min_cut(&fresh)[..]);
            prop_assert_eq!(net.min_cut(), fresh.min_cut());
        }
    }
}
