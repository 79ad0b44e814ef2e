//! A minimum s–t cut by Dinic's algorithm on a small undirected graph with
//! `f64` capacities and per-node terminal capacities, for the boundary snap
//! ([`super`], docs/segmentation.md#boundary-snapping).
//!
//! Why our own and not petgraph's `dinics` (0.8): the mesh adapter does not
//! depend on petgraph, petgraph's version needs a `Graph` with edge weights
//! built per call and its capacities must be one numeric type with exact
//! arithmetic (a float flow there has no tolerance, so a residual of 1e-17
//! counts as open), and the cut we need is the set of nodes reachable from
//! the source in the residual graph, which it does not return. This one is
//! flat arrays (a CSR of arcs), an iterative depth-first search (no
//! recursion, so a band thousands of faces deep cannot overflow the stack)
//! and a residual tolerance relative to the total capacity.

/// An undirected flow network: nodes `0..n`, plus a source and a sink that
/// are reached through each node's terminal capacities.
pub(crate) struct Network {
    n: usize,
    /// Undirected edges `(u, v, capacity)`.
    edges: Vec<(u32, u32, f64)>,
    /// Capacity source → node.
    source: Vec<f64>,
    /// Capacity node → sink.
    sink: Vec<f64>,
}

impl Network {
    /// `n` nodes, no edges, zero terminal capacities.
    pub(crate) fn new(n: usize) -> Network {
        Network {
            n,
            edges: Vec::new(),
            source: vec![0.0; n],
            sink: vec![0.0; n],
        }
    }

    /// Makes this the network of `n` nodes, no edges and zero terminal
    /// capacities, keeping the arrays' memory. O(n).
    pub(crate) fn reset(&mut self, n: usize) {
        self.n = n;
        self.edges.clear();
        self.source.clear();
        self.source.resize(n, 0.0);
        self.sink.clear();
        self.sink.resize(n, 0.0);
    }

    /// An undirected edge of capacity `c` both ways (negative or NaN
    /// capacities count as 0).
    pub(crate) fn edge(&mut self, u: usize, v: usize, c: f64) {
        self.edges.push((u as u32, v as u32, clean(c)));
    }

    /// Adds `c` to the capacity source → `u`.
    pub(crate) fn link_source(&mut self, u: usize, c: f64) {
        self.source[u] += clean(c);
    }

    /// Adds `c` to the capacity `u` → sink.
    pub(crate) fn link_sink(&mut self, u: usize, c: f64) {
        self.sink[u] += clean(c);
    }

    /// The number of nodes (without the terminals).
    pub(crate) fn nodes(&self) -> usize {
        self.n
    }

    /// The undirected edges `(u, v, capacity)` in insertion order.
    pub(crate) fn edges(&self) -> &[(u32, u32, f64)] {
        &self.edges
    }

    /// The capacity source → `u`.
    pub(crate) fn source(&self, u: usize) -> f64 {
        self.source[u]
    }

    /// The capacity `u` → sink.
    pub(crate) fn sink(&self, u: usize) -> f64 {
        self.sink[u]
    }

    /// The minimum cut: `true` for the nodes on the source side (reachable
    /// from the source in the final residual graph, so the smallest source
    /// side among the minimum cuts). Dinic's algorithm: O(n² m) in the worst
    /// case, in practice a few BFS phases on a band of faces. Residuals
    /// below `1e-12` of the total capacity count as saturated, so float
    /// round-off cannot make it loop. Deterministic: arcs are visited in
    /// insertion order.
    pub(crate) fn min_cut(&self) -> Vec<bool> {
        let n = self.n;
        let (s, t) = (n, n + 1);
        let nodes = n + 2;
        // Arcs in pairs (2k, 2k + 1), each the other's reverse.
        let mut to: Vec<u32> = Vec::new();
        let mut cap: Vec<f64> = Vec::new();
        let mut from: Vec<u32> = Vec::new();
        let mut add = |u: usize, v: usize, cu: f64, cv: f64| {
            from.push(u as u32);
            to.push(v as u32);
            cap.push(cu);
            from.push(v as u32);
            to.push(u as u32);
            cap.push(cv);
        };
        let mut total = 0.0;
        for &(u, v, c) in &self.edges {
            add(u as usize, v as usize, c, c);
            total += c;
        }
        for u in 0..n {
            if self.source[u] > 0.0 {
                add(s, u, self.source[u], 0.0);
                total += self.source[u];
            }
            if self.sink[u] > 0.0 {
                add(u, t, self.sink[u], 0.0);
                total += self.sink[u];
            }
        }
        let tol = if total.is_finite() {
            total * 1e-12
        } else {
            0.0
        };
        // CSR of arcs by tail, in insertion order.
        let mut start = vec![0u32; nodes + 1];
        for &u in &from {
            start[u as usize + 1] += 1;
        }
        for i in 0..nodes {
            start[i + 1] += start[i];
        }
        let mut arcs = vec![0u32; from.len()];
        let mut fill = start.clone();
        for (a, &u) in from.iter().enumerate() {
            arcs[fill[u as usize] as usize] = a as u32;
            fill[u as usize] += 1;
        }
        let mut level = vec![u32::MAX; nodes];
        let mut queue: Vec<u32> = Vec::with_capacity(nodes);
        let mut it = vec![0u32; nodes];
        let mut path: Vec<u32> = Vec::new();
        loop {
            // BFS levels from the source over open arcs.
            level.fill(u32::MAX);
            queue.clear();
            level[s] = 0;
            queue.push(s as u32);
            let mut head = 0;
            while head < queue.len() {
                let u = queue[head] as usize;
                head += 1;
                // Nothing beyond the sink's level lies on a shortest path.
                if level[t] != u32::MAX && level[u] >= level[t] {
                    break;
                }
                for &a in &arcs[start[u] as usize..start[u + 1] as usize] {
                    let v = to[a as usize] as usize;
                    if cap[a as usize] > tol && level[v] == u32::MAX {
                        level[v] = level[u] + 1;
                        queue.push(v as u32);
                    }
                }
            }
            if level[t] == u32::MAX {
                break;
            }
            // Blocking flow by iterative DFS with current-arc pointers.
            it.copy_from_slice(&start[..nodes]);
            path.clear();
            let mut u = s;
            loop {
                if u == t {
                    let mut push = f64::INFINITY;
                    for &a in &path {
                        push = push.min(cap[a as usize]);
                    }
                    let mut back = path.len();
                    for (k, &a) in path.iter().enumerate() {
                        cap[a as usize] -= push;
                        cap[(a ^ 1) as usize] += push;
                        if cap[a as usize] <= tol && back == path.len() {
                            back = k;
                        }
                    }
                    // Retreat to the tail of the first saturated arc.
                    path.truncate(back);
                    u = path.last().map_or(s, |&a| to[a as usize] as usize);
                    continue;
                }
                let mut advanced = false;
                while it[u] < start[u + 1] {
                    let a = arcs[it[u] as usize] as usize;
                    let v = to[a] as usize;
                    if cap[a] > tol && level[v] != u32::MAX && level[v] == level[u] + 1 {
                        path.push(a as u32);
                        u = v;
                        advanced = true;
                        break;
                    }
                    it[u] += 1;
                }
                if advanced {
                    continue;
                }
                // Dead end: no augmenting path leaves u in this phase.
                level[u] = u32::MAX;
                match path.pop() {
                    None => break,
                    Some(a) => {
                        u = from[a as usize] as usize;
                        it[u] += 1;
                    }
                }
            }
        }
        // Source side: reachable from s over open arcs.
        let mut seen = vec![false; nodes];
        seen[s] = true;
        queue.clear();
        queue.push(s as u32);
        let mut head = 0;
        while head < queue.len() {
            let u = queue[head] as usize;
            head += 1;
            for &a in &arcs[start[u] as usize..start[u + 1] as usize] {
                let v = to[a as usize] as usize;
                if cap[a as usize] > tol && !seen[v] {
                    seen[v] = true;
                    queue.push(v as u32);
                }
            }
        }
        seen.truncate(n);
        seen
    }
}

/// A capacity as the network uses it: NaN and negative values become 0.
fn clean(c: f64) -> f64 {
    if c > 0.0 {
        c
    } else {
        0.0
    }
}
