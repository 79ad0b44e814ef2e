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
//! the same side [`Network::min_cut`] returns. Flat arrays, kept by a
//! [`PushRelabel`] from one band to the next (no allocation per band once
//! they have grown); every node sits in a list of the nodes of its height,
//! so a gap relabels exactly the nodes above it (a scan of all nodes per
//! gap was a third of the solve). Residuals at most `1e-12` of the total
//! capacity count as saturated; deterministic (arcs in insertion order,
//! buckets as stacks).

use super::maxflow::Network;

/// No node / empty list.
const NIL: u32 = u32::MAX;

/// The minimum cut of `net`, `true` for the source side: the same side as
/// [`Network::min_cut`] up to float round-off, by a fresh [`PushRelabel`].
/// O(n² √m) worst case; on a band of faces a few pushes per arc.
#[cfg(test)]
pub(crate) fn min_cut(net: &Network) -> Vec<bool> {
    PushRelabel::default().min_cut(net).to_vec()
}

/// The push–relabel solver's arrays, reused from one network to the next:
/// the same cuts as fresh arrays, without allocating them per band.
#[derive(Default)]
pub(crate) struct PushRelabel {
    /// Arcs grouped by tail (CSR over nodes, in insertion order): head
    /// node, residual capacity and the reverse arc.
    start: Vec<u32>,
    head: Vec<u32>,
    cap: Vec<f64>,
    rev: Vec<u32>,
    fill: Vec<u32>,
    /// Per node: the residual towards the drain (the original source) and
    /// the excess.
    up: Vec<f64>,
    excess: Vec<f64>,
    height: Vec<u32>,
    current: Vec<u32>,
    /// Stacks of active nodes by height, threaded through `next`.
    bucket: Vec<u32>,
    next: Vec<u32>,
    /// Doubly linked lists of all live nodes (height below `dead`) by
    /// height, for the gap heuristic.
    level: Vec<u32>,
    level_next: Vec<u32>,
    level_prev: Vec<u32>,
    queue: Vec<u32>,
    side: Vec<bool>,
}

impl PushRelabel {
    /// The minimum cut of `net`, `true` for the source side: the same side
    /// as [`Network::min_cut`] up to float round-off. O(n² √m) worst case; on a band of faces a few pushes
    /// per arc; O(n + m) memory, kept for the next call.
    pub(crate) fn min_cut(&mut self, net: &Network) -> &[bool] {
        let n = net.nodes();
        let edges = net.edges();
        self.start.clear();
        self.start.resize(n + 1, 0);
        let mut total = 0.0;
        for &(u, v, c) in edges {
            self.start[u as usize + 1] += 1;
            self.start[v as usize + 1] += 1;
            total += c;
        }
        for i in 0..n {
            self.start[i + 1] += self.start[i];
        }
        let arcs = 2 * edges.len();
        self.head.clear();
        self.head.resize(arcs, 0);
        self.cap.clear();
        self.cap.resize(arcs, 0.0);
        self.rev.clear();
        self.rev.resize(arcs, 0);
        self.fill.clear();
        self.fill.extend_from_slice(&self.start);
        for &(u, v, c) in edges {
            let (u, v) = (u as usize, v as usize);
            let (a, b) = (self.fill[u] as usize, self.fill[v] as usize);
            self.fill[u] += 1;
            self.fill[v] += 1;
            self.head[a] = v as u32;
            self.head[b] = u as u32;
            self.cap[a] = c;
            self.cap[b] = c;
            self.rev[a] = b as u32;
            self.rev[b] = a as u32;
        }
        self.up.clear();
        self.excess.clear();
        for u in 0..n {
            let (s, t) = (net.source(u), net.sink(u));
            total += s + t;
            // What a node sends straight to its own terminal needs no search.
            let direct = s.min(t);
            self.up.push(s - direct);
            self.excess.push(t - direct);
        }
        let tol = if total.is_finite() {
            total * 1e-12
        } else {
            0.0
        };
        let dead = n as u32 + 1;
        for v in [&mut self.height, &mut self.current, &mut self.next] {
            v.clear();
            v.resize(n, 0);
        }
        for v in [&mut self.level_next, &mut self.level_prev] {
            v.clear();
            v.resize(n, NIL);
        }
        for v in [&mut self.bucket, &mut self.level] {
            v.clear();
            v.resize(n + 2, NIL);
        }
        self.solve(n, tol);
        // The smallest source side: the nodes that can still reach the
        // drain, which is what a last global relabel finds.
        self.global(n, tol);
        self.side.clear();
        self.side.extend(self.height.iter().map(|&x| x < dead));
        &self.side
    }

    /// Puts live node `u` (height below `dead`) into its height's list.
    fn enlist(&mut self, u: usize) {
        let h = self.height[u] as usize;
        let first = self.level[h];
        self.level_next[u] = first;
        self.level_prev[u] = NIL;
        if first != NIL {
            self.level_prev[first as usize] = u as u32;
        }
        self.level[h] = u as u32;
    }

    /// Takes node `u` out of its height's list.
    fn delist(&mut self, u: usize) {
        let (p, x) = (self.level_prev[u], self.level_next[u]);
        if p == NIL {
            self.level[self.height[u] as usize] = x;
        } else {
            self.level_next[p as usize] = x;
        }
        if x != NIL {
            self.level_prev[x as usize] = p;
        }
    }

    /// Global relabel: exact distances to the drain by BFS over arcs with
    /// residual towards it (heights 0 for the drain, `n + 1` for nodes that
    /// cannot reach it, 1 for nodes with an open `up`); rebuilds the
    /// buckets and the height lists. Returns the highest active height and
    /// the highest live height.
    fn global(&mut self, n: usize, tol: f64) -> (u32, u32) {
        let dead = n as u32 + 1;
        self.height.fill(dead);
        self.bucket.fill(NIL);
        self.level.fill(NIL);
        self.queue.clear();
        for u in 0..n {
            if self.up[u] > tol {
                self.height[u] = 1;
                self.queue.push(u as u32);
            }
        }
        let mut h = 0;
        while h < self.queue.len() {
            let w = self.queue[h] as usize;
            h += 1;
            for a in self.start[w] as usize..self.start[w + 1] as usize {
                let v = self.head[a] as usize;
                // v → w open?
                if self.height[v] == dead && self.cap[self.rev[a] as usize] > tol {
                    self.height[v] = self.height[w] + 1;
                    self.queue.push(v as u32);
                }
            }
        }
        let (mut top, mut high) = (0, 0);
        for u in 0..n {
            self.current[u] = self.start[u];
            let hu = self.height[u];
            if hu < dead {
                self.enlist(u);
                high = high.max(hu);
                if self.excess[u] > tol {
                    self.next[u] = self.bucket[hu as usize];
                    self.bucket[hu as usize] = u as u32;
                    top = top.max(hu);
                }
            }
        }
        (top, high)
    }

    /// The first phase: a maximum preflow, highest active node first.
    fn solve(&mut self, n: usize, tol: f64) {
        let dead = n as u32 + 1;
        let mut work = 0usize;
        let relabel_every = 6 * n + self.head.len() / 2;
        // `high` bounds the heights of the live nodes from above.
        let (mut top, mut high) = self.global(n, tol);
        loop {
            while top > 0 && self.bucket[top as usize] == NIL {
                top -= 1;
            }
            if top == 0 {
                break;
            }
            let u = self.bucket[top as usize] as usize;
            self.bucket[top as usize] = self.next[u];
            // A node the gap heuristic took out since it was queued.
            if self.height[u] != top || self.excess[u] <= tol {
                continue;
            }
            // Discharge u.
            if self.up[u] > tol {
                // Height 1: drain straight to the original source.
                let d = self.excess[u].min(self.up[u]);
                self.up[u] -= d;
                self.excess[u] -= d;
            }
            while self.excess[u] > tol {
                let end = self.start[u + 1];
                let mut pushed_all = false;
                while self.current[u] < end {
                    let a = self.current[u] as usize;
                    let v = self.head[a] as usize;
                    if self.cap[a] > tol && self.height[v] + 1 == self.height[u] {
                        let d = self.excess[u].min(self.cap[a]);
                        self.cap[a] -= d;
                        self.cap[self.rev[a] as usize] += d;
                        self.excess[u] -= d;
                        let was = self.excess[v];
                        self.excess[v] += d;
                        if was <= tol && self.excess[v] > tol {
                            let hv = self.height[v] as usize;
                            self.next[v] = self.bucket[hv];
                            self.bucket[hv] = v as u32;
                            // After a relabel u pushes above the old top.
                            top = top.max(hv as u32);
                        }
                        if self.excess[u] <= tol {
                            pushed_all = true;
                            break;
                        }
                    }
                    self.current[u] += 1;
                }
                if pushed_all {
                    break;
                }
                // Relabel: one above the lowest open neighbour (or the drain).
                work += 12 + (end - self.start[u]) as usize;
                let mut h = if self.up[u] > tol { 1 } else { dead };
                for a in self.start[u] as usize..end as usize {
                    if self.cap[a] > tol {
                        h = h.min(self.height[self.head[a] as usize].saturating_add(1));
                    }
                }
                let old = self.height[u];
                self.delist(u);
                if self.level[old as usize] == NIL {
                    // Gap: nothing between `old` and the top can reach the
                    // drain.
                    for k in old + 1..=high {
                        let mut v = self.level[k as usize];
                        while v != NIL {
                            self.height[v as usize] = dead;
                            v = self.level_next[v as usize];
                        }
                        self.level[k as usize] = NIL;
                    }
                    high = old - 1;
                    self.height[u] = dead;
                    break;
                }
                if h >= dead {
                    self.height[u] = dead;
                    break;
                }
                self.height[u] = h;
                self.enlist(u);
                high = high.max(h);
                self.current[u] = self.start[u];
                if self.up[u] > tol {
                    let d = self.excess[u].min(self.up[u]);
                    self.up[u] -= d;
                    self.excess[u] -= d;
                }
            }
            let hu = self.height[u];
            if hu < dead && self.excess[u] > tol {
                self.next[u] = self.bucket[hu as usize];
                self.bucket[hu as usize] = u as u32;
            }
            if hu < dead {
                top = top.max(hu);
            }
            if work > relabel_every {
                work = 0;
                (top, high) = self.global(n, tol);
            }
        }
    }
}
