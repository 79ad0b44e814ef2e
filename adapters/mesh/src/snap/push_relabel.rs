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
//! they have grown); every live node sits in a list of the nodes of its height,
//! so a gap relabels exactly the nodes above it (instead of a scan of all
//! nodes per gap). Residuals at most `1e-12` of the total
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
        let mut side = std::mem::take(&mut self.side);
        let mut parts = self.parts();
        parts.solve(n, tol);
        parts.source_side(n, tol, &mut side);
        self.side = side;
        &self.side
    }

    /// The solver's arrays as one set of slices, borrowed once for a
    /// whole solve (the compiler keeps them in registers).
    fn parts(&mut self) -> Parts<'_> {
        Parts {
            start: &self.start,
            head: &self.head,
            rev: &self.rev,
            cap: &mut self.cap,
            up: &mut self.up,
            excess: &mut self.excess,
            height: &mut self.height,
            current: &mut self.current,
            bucket: &mut self.bucket,
            next: &mut self.next,
            lists: Lists {
                level: &mut self.level,
                next: &mut self.level_next,
                prev: &mut self.level_prev,
            },
            queue: &mut self.queue,
        }
    }
}

/// [`PushRelabel`]'s arrays, borrowed once by [`PushRelabel::parts`].
struct Parts<'a> {
    start: &'a [u32],
    head: &'a [u32],
    rev: &'a [u32],
    cap: &'a mut [f64],
    up: &'a mut [f64],
    excess: &'a mut [f64],
    height: &'a mut [u32],
    current: &'a mut [u32],
    bucket: &'a mut [u32],
    next: &'a mut [u32],
    lists: Lists<'a>,
    queue: &'a mut Vec<u32>,
}

impl Parts<'_> {
    /// The first phase: a maximum preflow, highest active node first.
    fn solve(&mut self, n: usize, tol: f64) {
        let dead = n as u32 + 1;
        let mut work = 0usize;
        let relabel_every = 6 * n + self.head.len() / 2;
        // `high` bounds the heights of the live nodes from above.
        let (mut top, mut high) = self.global(n, tol, true);
        loop {
            let Parts {
                start,
                head,
                rev,
                cap,
                up,
                excess,
                height,
                current,
                bucket,
                next,
                lists,
                ..
            } = self;
            // Plain local slices: the compiler keeps them in registers.
            let (start, head, rev) = (*start, *head, *rev);
            let (cap, up, excess) = (&mut **cap, &mut **up, &mut **excess);
            let (height, current) = (&mut **height, &mut **current);
            let (bucket, next) = (&mut **bucket, &mut **next);
            while work <= relabel_every {
                while top > 0 && bucket[top as usize] == NIL {
                    top -= 1;
                }
                if top == 0 {
                    return;
                }
                let u = bucket[top as usize] as usize;
                bucket[top as usize] = next[u];
                // A node the gap heuristic took out since it was queued.
                if height[u] != top || excess[u] <= tol {
                    continue;
                }
                // Discharge u. Its excess, height and current arc live in
                // locals until it is done (no arc leads from u to u: a push
                // needs a height one below u's, so `v != u`).
                let mut ex = excess[u];
                let mut hu = top;
                let mut cur = current[u] as usize;
                if up[u] > tol {
                    // Height 1: drain straight to the original source.
                    let d = ex.min(up[u]);
                    up[u] -= d;
                    ex -= d;
                }
                let end = start[u + 1] as usize;
                while ex > tol {
                    let mut pushed_all = false;
                    // An active node is above the drain: `hu ≥ 1`.
                    let below = hu - 1;
                    while cur < end {
                        let a = cur;
                        let v = head[a] as usize;
                        if cap[a] > tol && height[v] == below {
                            let d = ex.min(cap[a]);
                            cap[a] -= d;
                            cap[rev[a] as usize] += d;
                            ex -= d;
                            let was = excess[v];
                            excess[v] += d;
                            if was <= tol && excess[v] > tol {
                                let hv = height[v] as usize;
                                next[v] = bucket[hv];
                                bucket[hv] = v as u32;
                                // After a relabel u pushes above the old top.
                                top = top.max(hv as u32);
                            }
                            if ex <= tol {
                                pushed_all = true;
                                break;
                            }
                        }
                        cur += 1;
                    }
                    if pushed_all {
                        break;
                    }
                    // Relabel: one above the lowest open neighbour (or the
                    // drain).
                    let s = start[u] as usize;
                    work += 12 + (end - s);
                    let mut h = if up[u] > tol { 1 } else { dead };
                    for (&c, &v) in cap[s..end].iter().zip(&head[s..end]) {
                        if c > tol {
                            h = h.min(height[v as usize].saturating_add(1));
                        }
                    }
                    let old = hu;
                    lists.delist(old, u);
                    if lists.level[old as usize] == NIL {
                        // Gap: nothing between `old` and the top can reach
                        // the drain.
                        for k in old + 1..=high {
                            let mut v = lists.level[k as usize];
                            while v != NIL {
                                height[v as usize] = dead;
                                v = lists.next[v as usize];
                            }
                            lists.level[k as usize] = NIL;
                        }
                        high = old - 1;
                        hu = dead;
                        break;
                    }
                    if h >= dead {
                        hu = dead;
                        break;
                    }
                    hu = h;
                    height[u] = h;
                    lists.enlist(h, u);
                    high = high.max(h);
                    cur = s;
                    if up[u] > tol {
                        let d = ex.min(up[u]);
                        up[u] -= d;
                        ex -= d;
                    }
                }
                height[u] = hu;
                excess[u] = ex;
                current[u] = cur as u32;
                if hu < dead && ex > tol {
                    next[u] = bucket[hu as usize];
                    bucket[hu as usize] = u as u32;
                }
                if hu < dead {
                    top = top.max(hu);
                }
            }
            work = 0;
            (top, high) = self.global(n, tol, false);
        }
    }

    /// The smallest source side, into `side`: the nodes that can still
    /// reach the drain (what a last global relabel would find below
    /// `dead`). O(n + m).
    fn source_side(&mut self, n: usize, tol: f64, side: &mut Vec<bool>) {
        let (start, head, rev, cap) = (self.start, self.head, self.rev, &*self.cap);
        // A local queue: its length is known not to alias the slices.
        let mut queue = std::mem::take(&mut *self.queue);
        side.clear();
        side.resize(n, false);
        queue.clear();
        for u in 0..n {
            if self.up[u] > tol {
                side[u] = true;
                queue.push(u as u32);
            }
        }
        let mut h = 0;
        while h < queue.len() {
            let w = queue[h] as usize;
            h += 1;
            let (s, e) = (start[w] as usize, start[w + 1] as usize);
            for (&v, &r) in head[s..e].iter().zip(&rev[s..e]) {
                // v → w open?
                if !side[v as usize] && cap[r as usize] > tol {
                    side[v as usize] = true;
                    queue.push(v);
                }
            }
        }
        *self.queue = queue;
    }

    /// Global relabel: exact distances to the drain by BFS over arcs with
    /// residual towards it (heights 0 for the drain, `n + 1` for nodes that
    /// cannot reach it, 1 for nodes with an open `up`); rebuilds the
    /// buckets and the height lists. Returns the highest active height and
    /// the highest live height. `fresh`: no flow has moved yet.
    fn global(&mut self, n: usize, tol: f64, fresh: bool) -> (u32, u32) {
        let dead = n as u32 + 1;
        // Plain local slices: the compiler keeps them in registers.
        let (start, head, rev, cap) = (self.start, self.head, self.rev, &*self.cap);
        let (up, excess) = (&*self.up, &*self.excess);
        let (height, current) = (&mut *self.height, &mut *self.current);
        let (bucket, next) = (&mut *self.bucket, &mut *self.next);
        let (lists, slot) = (&mut self.lists, &mut *self.queue);
        // A local queue: its length is known not to alias the slices.
        let mut queue = std::mem::take(slot);
        height.fill(dead);
        bucket.fill(NIL);
        lists.level.fill(NIL);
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
            let hw = height[w] + 1;
            let (s, e) = (start[w] as usize, start[w + 1] as usize);
            if fresh {
                // No flow yet: every arc's residual is its reverse's (both
                // the edge's capacity), read in order.
                for (&v, &c) in head[s..e].iter().zip(&cap[s..e]) {
                    let v = v as usize;
                    if height[v] == dead && c > tol {
                        height[v] = hw;
                        queue.push(v as u32);
                    }
                }
            } else {
                for (&v, &r) in head[s..e].iter().zip(&rev[s..e]) {
                    let v = v as usize;
                    // v → w open?
                    if height[v] == dead && cap[r as usize] > tol {
                        height[v] = hw;
                        queue.push(v as u32);
                    }
                }
            }
        }
        let (mut top, mut high) = (0, 0);
        for u in 0..n {
            current[u] = start[u];
            let hu = height[u];
            if hu < dead {
                lists.enlist(hu, u);
                high = high.max(hu);
                if excess[u] > tol {
                    next[u] = bucket[hu as usize];
                    bucket[hu as usize] = u as u32;
                    top = top.max(hu);
                }
            }
        }
        *slot = queue;
        (top, high)
    }
}

/// The doubly linked lists of the live nodes by height.
struct Lists<'a> {
    /// The first node of each height's list.
    level: &'a mut [u32],
    next: &'a mut [u32],
    prev: &'a mut [u32],
}

impl Lists<'_> {
    /// Puts node `u` into the list of height `h`.
    fn enlist(&mut self, h: u32, u: usize) {
        let first = self.level[h as usize];
        self.next[u] = first;
        self.prev[u] = NIL;
        if first != NIL {
            self.prev[first as usize] = u as u32;
        }
        self.level[h as usize] = u as u32;
    }

    /// Takes node `u` out of the list of height `h`.
    fn delist(&mut self, h: u32, u: usize) {
        let (p, x) = (self.prev[u], self.next[u]);
        if p == NIL {
            self.level[h as usize] = x;
        } else {
            self.next[p as usize] = x;
        }
        if x != NIL {
            self.prev[x as usize] = p;
        }
    }
}
