//! A minimum s–t cut by the Boykov–Kolmogorov augmenting-path algorithm
//! (Y. Boykov, V. Kolmogorov, *An Experimental Comparison of
//! Min-Cut/Max-Flow Algorithms for Energy Minimization in Vision*, IEEE
//! PAMI 26(9), 2004), the standard max-flow of image and mesh graph cuts,
//! on the same [`Network`] as the Dinic of `maxflow.rs` (decision D73).
//!
//! Two search trees grow from the source and from the sink over residual
//! arcs; when they touch, the path between them is augmented, the arcs it
//! saturates orphan the nodes below them, and the orphans look for a new
//! parent in their own tree (or are freed). The trees are kept from one
//! augmentation to the next instead of being rebuilt each phase as in
//! Dinic's algorithm, which is what makes it fast on the short, wide
//! graphs of a band of faces: every path is found next to the last one.
//!
//! Flat arrays only (arcs in CSR by tail, per-node parent arc, tree flag,
//! time stamp and distance, FIFO queues of active nodes and of orphans);
//! no allocation per node. Residuals at most `1e-12` of the total capacity
//! count as saturated (as in the Dinic), so float round-off cannot make it
//! loop. Deterministic: arcs are visited in insertion order, the queues are
//! FIFO.

use std::collections::VecDeque;

use super::maxflow::Network;

/// `parent` of a node in neither tree.
const FREE: u32 = u32::MAX;
/// `parent` of a node tied to its terminal.
const TERMINAL: u32 = u32::MAX - 1;
/// `parent` of a node whose parent arc was saturated, not yet adopted.
const ORPHAN: u32 = u32::MAX - 2;
/// A distance no tree path has.
const FAR: u32 = u32::MAX;

/// The minimum cut of `net`: `true` for the nodes on the source side, the
/// nodes the source tree holds when no augmenting path is left — exactly
/// the nodes reachable from the source in the final residual graph, so the
/// same smallest source side as [`Network::min_cut`] (Dinic's). Worst case
/// O(n² m · |C|) like any augmenting-path method; on a band of faces close
/// to linear (a few augmentations per boundary edge, each a short path).
pub(crate) fn min_cut(net: &Network) -> Vec<bool> {
    let n = net.nodes();
    // Arcs in pairs (2k, 2k + 1), each the other's reverse.
    let edges = net.edges();
    let mut head: Vec<u32> = Vec::with_capacity(2 * edges.len());
    let mut cap: Vec<f64> = Vec::with_capacity(2 * edges.len());
    let mut total = 0.0;
    let mut start = vec![0u32; n + 1];
    for &(u, v, c) in edges {
        head.push(v);
        head.push(u);
        cap.push(c);
        cap.push(c);
        start[u as usize + 1] += 1;
        start[v as usize + 1] += 1;
        total += c;
    }
    // Terminal residuals: positive towards the source, negative towards
    // the sink; min(source, sink) is flow that any cut pays.
    let mut tr: Vec<f64> = (0..n)
        .map(|u| {
            total += net.source(u) + net.sink(u);
            net.source(u) - net.sink(u)
        })
        .collect();
    let tol = if total.is_finite() {
        total * 1e-12
    } else {
        0.0
    };
    for i in 0..n {
        start[i + 1] += start[i];
    }
    let mut out = vec![0u32; head.len()];
    let mut fill = start.clone();
    for (k, &(u, v, _)) in edges.iter().enumerate() {
        out[fill[u as usize] as usize] = 2 * k as u32;
        fill[u as usize] += 1;
        out[fill[v as usize] as usize] = 2 * k as u32 + 1;
        fill[v as usize] += 1;
    }
    drop(fill);
    let arcs = |i: usize| &out[start[i] as usize..start[i + 1] as usize];

    let mut parent = vec![FREE; n];
    let mut sink_tree = vec![false; n];
    let mut stamp = vec![0u32; n];
    let mut dist = vec![0u32; n];
    let mut queued = vec![false; n];
    let mut active: VecDeque<u32> = VecDeque::new();
    let mut orphans: VecDeque<u32> = VecDeque::new();
    for i in 0..n {
        if tr[i] > tol || tr[i] < -tol {
            parent[i] = TERMINAL;
            sink_tree[i] = tr[i] < 0.0;
            dist[i] = 1;
            queued[i] = true;
            active.push_back(i as u32);
        }
    }
    let mut time = 0u32;
    let mut current = FREE;
    loop {
        // The node to grow from: the last one again after an augmentation,
        // else the next active node still in a tree.
        let i = if current != FREE && parent[current as usize] != FREE {
            current as usize
        } else {
            let mut next = None;
            while let Some(x) = active.pop_front() {
                queued[x as usize] = false;
                if parent[x as usize] != FREE {
                    next = Some(x as usize);
                    break;
                }
            }
            match next {
                Some(x) => x,
                None => break,
            }
        };
        // Grow: the first arc into the other tree is the middle of a path
        // (oriented source side → sink side).
        let mut middle = FREE;
        let sink_side = sink_tree[i];
        for &a in arcs(i) {
            let a = a as usize;
            // Residual in the direction of the flow: away from the source
            // tree, towards the sink tree.
            let open = if sink_side { cap[a ^ 1] } else { cap[a] };
            if open <= tol {
                continue;
            }
            let j = head[a] as usize;
            if parent[j] == FREE {
                sink_tree[j] = sink_side;
                parent[j] = (a ^ 1) as u32;
                stamp[j] = stamp[i];
                dist[j] = dist[i] + 1;
                if !queued[j] {
                    queued[j] = true;
                    active.push_back(j as u32);
                }
            } else if sink_tree[j] != sink_side {
                middle = if sink_side { a ^ 1 } else { a } as u32;
                break;
            } else if stamp[j] <= stamp[i] && dist[j] > dist[i] {
                // A shorter way to the terminal (Kolmogorov's heuristic).
                parent[j] = (a ^ 1) as u32;
                stamp[j] = stamp[i];
                dist[j] = dist[i] + 1;
            }
        }
        time += 1;
        if middle == FREE {
            current = FREE;
            continue;
        }
        current = i as u32;
        // Augment along source root … tail → head … sink root.
        let m = middle as usize;
        let mut push = cap[m];
        let mut x = head[m ^ 1] as usize;
        while parent[x] != TERMINAL {
            let a = parent[x] as usize;
            push = push.min(cap[a ^ 1]);
            x = head[a] as usize;
        }
        push = push.min(tr[x]);
        let mut x = head[m] as usize;
        while parent[x] != TERMINAL {
            let a = parent[x] as usize;
            push = push.min(cap[a]);
            x = head[a] as usize;
        }
        push = push.min(-tr[x]);
        cap[m ^ 1] += push;
        cap[m] -= push;
        let mut x = head[m ^ 1] as usize;
        loop {
            let a = parent[x];
            if a == TERMINAL {
                tr[x] -= push;
                if tr[x] <= tol {
                    parent[x] = ORPHAN;
                    orphans.push_front(x as u32);
                }
                break;
            }
            let a = a as usize;
            cap[a] += push;
            cap[a ^ 1] -= push;
            if cap[a ^ 1] <= tol {
                parent[x] = ORPHAN;
                orphans.push_front(x as u32);
            }
            x = head[a] as usize;
        }
        let mut x = head[m] as usize;
        loop {
            let a = parent[x];
            if a == TERMINAL {
                tr[x] += push;
                if tr[x] >= -tol {
                    parent[x] = ORPHAN;
                    orphans.push_front(x as u32);
                }
                break;
            }
            let a = a as usize;
            cap[a ^ 1] += push;
            cap[a] -= push;
            if cap[a] <= tol {
                parent[x] = ORPHAN;
                orphans.push_front(x as u32);
            }
            x = head[a] as usize;
        }
        // Adopt: each orphan takes the neighbour in its tree with an open
        // arc whose path to the terminal is shortest, or is freed.
        while let Some(o) = orphans.pop_front() {
            let o = o as usize;
            let side = sink_tree[o];
            let mut best = FREE;
            let mut best_d = FAR;
            for &a in arcs(o) {
                let a = a as usize;
                // The arc that would carry flow between o and its parent.
                let open = if side { cap[a] } else { cap[a ^ 1] };
                let j = head[a] as usize;
                if open <= tol || sink_tree[j] != side || parent[j] == FREE {
                    continue;
                }
                // Follow j to its root; a stamp of this round gives the
                // distance at once.
                let mut d = 0u32;
                let mut k = j;
                loop {
                    if stamp[k] == time {
                        d = d.saturating_add(dist[k]);
                        break;
                    }
                    let p = parent[k];
                    d += 1;
                    if p == TERMINAL {
                        stamp[k] = time;
                        dist[k] = 1;
                        break;
                    }
                    if p == ORPHAN {
                        d = FAR;
                        break;
                    }
                    k = head[p as usize] as usize;
                }
                if d == FAR {
                    continue;
                }
                if d < best_d {
                    best = a as u32;
                    best_d = d;
                }
                let mut k = j;
                while stamp[k] != time {
                    stamp[k] = time;
                    dist[k] = d;
                    d -= 1;
                    k = head[parent[k] as usize] as usize;
                }
            }
            if best != FREE {
                parent[o] = best;
                stamp[o] = time;
                dist[o] = best_d + 1;
                continue;
            }
            parent[o] = FREE;
            for &a in arcs(o) {
                let a = a as usize;
                let j = head[a] as usize;
                let p = parent[j];
                if sink_tree[j] != side || p == FREE {
                    continue;
                }
                // j could grow into o again: make it active.
                let open = if side { cap[a] } else { cap[a ^ 1] };
                if open > tol && !queued[j] {
                    queued[j] = true;
                    active.push_back(j as u32);
                }
                if p != TERMINAL && p != ORPHAN && head[p as usize] as usize == o {
                    parent[j] = ORPHAN;
                    orphans.push_back(j as u32);
                }
            }
        }
    }
    (0..n).map(|i| parent[i] != FREE && !sink_tree[i]).collect()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::super::maxflow::tests::{brute, cut_value};
    use super::*;
    use proptest::prelude::*;

    /// The path s – 0 – 1 – 2 – 3 – t of the Dinic's test: cut at 1–2.
    #[test]
    fn path_is_cut_at_its_cheapest_edge() {
        let mut net = Network::new(4);
        net.link_source(0, 10.0);
        net.edge(0, 1, 5.0);
        net.edge(1, 2, 1.0);
        net.edge(2, 3, 5.0);
        net.link_sink(3, 10.0);
        assert_eq!(min_cut(&net), vec![true, true, false, false]);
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
        assert_eq!(min_cut(&net), vec![true, true]);
        assert!((cut_value(&net, &min_cut(&net)) - 2.5).abs() < 1e-12);
    }

    /// Nothing tied to a terminal, or no edges at all.
    #[test]
    fn empty_and_isolated() {
        assert!(min_cut(&Network::new(0)).is_empty());
        let mut net = Network::new(3);
        net.edge(0, 1, 1.0);
        net.link_source(2, 1.0);
        assert_eq!(min_cut(&net), vec![false, false, true]);
    }

    /// A random network of up to 8 nodes: capacities in halves (exact in
    /// floats) so that the minimum cuts of the two algorithms can be
    /// compared exactly, and some real-valued ones.
    pub(crate) fn network(n: usize, bits: &[u64], real: bool) -> Network {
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

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]
        /// The Boykov–Kolmogorov cut has the brute-force minimum value and,
        /// with exact capacities, is the same smallest source side as the
        /// Dinic's.
        #[test]
        fn matches_dinic_and_brute_force(
            n in 1usize..9,
            bits in proptest::collection::vec(any::<u64>(), 1..40),
            real in any::<bool>(),
        ) {
            let net = network(n, &bits, real);
            let side = min_cut(&net);
            let best = brute(&net);
            prop_assert!((cut_value(&net, &side) - best).abs() <= 1e-9 * (1.0 + best));
            let dinic = net.min_cut();
            prop_assert!((cut_value(&net, &dinic) - best).abs() <= 1e-9 * (1.0 + best));
            if !real {
                prop_assert_eq!(side, dinic);
            }
        }
    }

    /// A `w` × `w` grid with random capacities (too large for brute
    /// force), the left column tied to the source, the right to the sink,
    /// weak random ties everywhere.
    pub(crate) fn grid(w: usize) -> Network {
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

    /// The 60 × 60 grid: the same cut as the Dinic's.
    #[test]
    fn grid_matches_dinic() {
        let net = grid(60);
        let (b, d) = (min_cut(&net), net.min_cut());
        let (vb, vd) = (cut_value(&net, &b), cut_value(&net, &d));
        assert!((vb - vd).abs() <= 1e-9 * vd, "{vb} vs {vd}");
        assert_eq!(b, d);
    }
}
