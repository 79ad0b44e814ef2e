//! A minimum s–t cut by push–relabel (A. V. Goldberg, R. E. Tarjan, *A New
//! Approach to the Maximum-Flow Problem*, JACM 35(4), 1988), highest label
//! first with the global-relabel and gap heuristics (B. V. Cherkassky,
//! A. V. Goldberg, *On Implementing the Push–Relabel Method for the Maximum
//! Flow Problem*, Algorithmica 19, 1997), on the same [`Network`] as the
//! Dinic of `maxflow.rs` (decision D73).
//!
//! Why not an augmenting-path method (the Dinic, or Boykov–Kolmogorov,
//! which was measured and removed, D73): on a band of faces every unit of
//! flow travels from the band's outer ring on one side to the outer ring on
//! the other, a path as long as the band is deep, and an augmenting-path
//! method walks that path once per saturated arc; push–relabel moves the
//! excess a layer at a time, merged, so its work grows with the band's
//! size, not size × depth. Tested with the Dinic in `solver_tests.rs`.
//!
//! Only the first phase runs (a maximum preflow), on the network with the
//! terminals swapped (excess starts at the sink's ties and drains to the
//! source): the nodes that can still reach the (original) source in the
//! residual graph are then the smallest source side of the minimum cuts,
//! the same side [`Network::min_cut`] returns. Flat arrays; residuals at
//! most `1e-12` of the total capacity count as saturated; deterministic
//! (arcs in insertion order, buckets as stacks).

use super::maxflow::Network;

/// The minimum cut of `net`, `true` for the source side: the same side as
/// [`Network::min_cut`] up to float round-off. O(n² √m) worst case; on a
/// band of faces a few pushes per arc.
pub(crate) fn min_cut(net: &Network) -> Vec<bool> {
    let n = net.nodes();
    let edges = net.edges();
    // Arcs in pairs (2k, 2k + 1), each the other's reverse; the terminals
    // are the per-node residuals `up` (node → the original source, where
    // the swapped flow drains) and the excess that starts at the sink's
    // ties.
    let mut head: Vec<u32> = Vec::with_capacity(2 * edges.len());
    let mut cap: Vec<f64> = Vec::with_capacity(2 * edges.len());
    let mut start = vec![0u32; n + 1];
    let mut total = 0.0;
    for &(u, v, c) in edges {
        head.push(v);
        head.push(u);
        cap.push(c);
        cap.push(c);
        start[u as usize + 1] += 1;
        start[v as usize + 1] += 1;
        total += c;
    }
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
    let mut up: Vec<f64> = Vec::with_capacity(n);
    let mut excess: Vec<f64> = Vec::with_capacity(n);
    for u in 0..n {
        let (s, t) = (net.source(u), net.sink(u));
        total += s + t;
        // What a node sends straight to its own terminal needs no search.
        let direct = s.min(t);
        up.push(s - direct);
        excess.push(t - direct);
    }
    let tol = if total.is_finite() {
        total * 1e-12
    } else {
        0.0
    };
    // Heights: 0 for the drain (the original source), `n + 1` for nodes
    // that cannot reach it. Nodes with an open `up` sit at height 1.
    let dead = n as u32 + 1;
    let mut height = vec![dead; n];
    let mut current = vec![0u32; n];
    // Buckets of active nodes by height (stacks threaded through `next`),
    // and the count of nodes at each height for the gap heuristic.
    let mut bucket = vec![u32::MAX; n + 2];
    let mut next = vec![u32::MAX; n];
    let mut count = vec![0u32; n + 2];
    let mut queue: Vec<u32> = Vec::with_capacity(n);
    let mut work = 0usize;
    let relabel_every = 6 * n + head.len() / 2;

    // Global relabel: exact distances to the drain by BFS over arcs with
    // residual towards it; rebuilds the buckets.
    let global = |height: &mut Vec<u32>,
                  count: &mut Vec<u32>,
                  bucket: &mut Vec<u32>,
                  next: &mut Vec<u32>,
                  current: &mut Vec<u32>,
                  queue: &mut Vec<u32>,
                  cap: &[f64],
                  up: &[f64],
                  excess: &[f64]|
     -> u32 {
        height.fill(dead);
        count.fill(0);
        bucket.fill(u32::MAX);
        queue.clear();
        for u in 0..n {
            if up[u] > tol {
                height[u] = 1;
                queue.push(u as u32);
            }
        }
        let mut h = 0;
        while h < queue.len() {
            let w = queue[h] as usize;
            h += 1;
            for &a in &out[start[w] as usize..start[w + 1] as usize] {
                let a = a as usize;
                let v = head[a] as usize;
                // v → w open?
                if height[v] == dead && cap[a ^ 1] > tol {
                    height[v] = height[w] + 1;
                    queue.push(v as u32);
                }
            }
        }
        let mut top = 0;
        for u in 0..n {
            current[u] = start[u];
            if height[u] < dead {
                count[height[u] as usize] += 1;
                if excess[u] > tol {
                    next[u] = bucket[height[u] as usize];
                    bucket[height[u] as usize] = u as u32;
                    top = top.max(height[u]);
                }
            }
        }
        top
    };
    // Every global relabel reads and rebuilds the same state.
    macro_rules! global_relabel {
        () => {
            global(
                &mut height,
                &mut count,
                &mut bucket,
                &mut next,
                &mut current,
                &mut queue,
                &cap,
                &up,
                &excess,
            )
        };
    }
    let mut top = global_relabel!();
    loop {
        while top > 0 && bucket[top as usize] == u32::MAX {
            top -= 1;
        }
        if top == 0 {
            break;
        }
        let u = bucket[top as usize] as usize;
        bucket[top as usize] = next[u];
        // A node the gap heuristic took out since it was queued.
        if height[u] != top || excess[u] <= tol {
            continue;
        }
        // Discharge u.
        if up[u] > tol {
            // Height 1: drain straight to the original source.
            let d = excess[u].min(up[u]);
            up[u] -= d;
            excess[u] -= d;
        }
        while excess[u] > tol {
            let end = start[u + 1];
            let mut pushed_all = false;
            while current[u] < end {
                let a = out[current[u] as usize] as usize;
                let v = head[a] as usize;
                if cap[a] > tol && height[v] + 1 == height[u] {
                    let d = excess[u].min(cap[a]);
                    cap[a] -= d;
                    cap[a ^ 1] += d;
                    excess[u] -= d;
                    let was = excess[v];
                    excess[v] += d;
                    if was <= tol && excess[v] > tol {
                        next[v] = bucket[height[v] as usize];
                        bucket[height[v] as usize] = v as u32;
                        // After a relabel u pushes above the old top.
                        top = top.max(height[v]);
                    }
                    if excess[u] <= tol {
                        pushed_all = true;
                        break;
                    }
                }
                current[u] += 1;
            }
            if pushed_all {
                break;
            }
            // Relabel: one above the lowest open neighbour (or the drain).
            work += 12 + (end - start[u]) as usize;
            let mut h = if up[u] > tol { 1 } else { dead };
            for &a in &out[start[u] as usize..end as usize] {
                let a = a as usize;
                if cap[a] > tol {
                    h = h.min(height[head[a] as usize].saturating_add(1));
                }
            }
            let old = height[u];
            count[old as usize] -= 1;
            if count[old as usize] == 0 {
                // Gap: nothing between `old` and the top can reach the drain.
                for v in 0..n {
                    if height[v] > old && height[v] < dead {
                        count[height[v] as usize] -= 1;
                        height[v] = dead;
                    }
                }
                height[u] = dead;
                break;
            }
            if h >= dead {
                height[u] = dead;
                break;
            }
            height[u] = h;
            count[h as usize] += 1;
            current[u] = start[u];
            if up[u] > tol {
                let d = excess[u].min(up[u]);
                up[u] -= d;
                excess[u] -= d;
            }
        }
        if height[u] < dead && excess[u] > tol {
            next[u] = bucket[height[u] as usize];
            bucket[height[u] as usize] = u as u32;
        }
        if height[u] < dead {
            top = top.max(height[u]);
        }
        if work > relabel_every {
            work = 0;
            top = global_relabel!();
        }
    }
    // The smallest source side: the nodes that can still reach the drain,
    // which is what a last global relabel finds (height below `dead`).
    global_relabel!();
    height.iter().map(|&x| x < dead).collect()
}
