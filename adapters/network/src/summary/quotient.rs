//! The quotient graph of a partition: one node per cluster, one weighted
//! edge per pair of clusters joined by original edges.

use bfg::{Csr, NONE};

/// A graph whose nodes are clusters of a network's vertices (fronts,
/// segments or sites) and whose edge weights count the original edges
/// between them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Quotient {
    /// Vertices in each node.
    pub sizes: Vec<u64>,
    /// Smallest BFS level of the vertices of each node.
    pub levels: Vec<u32>,
    /// What each node is (`cap`, `pipe`, `junction`, `lone` for fronts;
    /// `tip`, `junction`, `body` for segments; `site` or `component` for
    /// sites).
    pub kinds: Vec<&'static str>,
    /// Original edges with both ends inside each node.
    pub internal: Vec<u64>,
    /// Edges `(a, b, weight)` with `a < b`, sorted; weight = number of
    /// original edges between the two nodes.
    pub edges: Vec<(u32, u32, u64)>,
}

impl Quotient {
    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.sizes.len()
    }

    /// Builds the quotient of `g` by `labels` (`k` clusters, every label
    /// below `k`; `NONE` vertices are left out), with node levels from
    /// `levels` and the given kinds.
    ///
    /// Cost: O(V + E log E) (one sort of the cut edges).
    pub(crate) fn new(
        g: &Csr,
        labels: &[u32],
        k: usize,
        levels: &[u32],
        kinds: Vec<&'static str>,
    ) -> Quotient {
        let mut sizes = vec![0u64; k];
        let mut lv = vec![u32::MAX; k];
        let mut internal = vec![0u64; k];
        let mut cut: Vec<u64> = Vec::new();
        for (u, &a) in labels.iter().enumerate() {
            if a == NONE {
                continue;
            }
            sizes[a as usize] += 1;
            lv[a as usize] = lv[a as usize].min(levels[u]);
            for &w in g.neighbors_slice(u) {
                if (w as usize) <= u {
                    continue;
                }
                let b = labels[w as usize];
                if b == NONE {
                    continue;
                }
                if a == b {
                    internal[a as usize] += 1;
                } else {
                    let (x, y) = (a.min(b), a.max(b));
                    cut.push(((x as u64) << 32) | y as u64);
                }
            }
        }
        cut.sort_unstable();
        let mut edges: Vec<(u32, u32, u64)> = Vec::new();
        for key in cut {
            let (x, y) = ((key >> 32) as u32, key as u32);
            match edges.last_mut() {
                Some(e) if e.0 == x && e.1 == y => e.2 += 1,
                _ => edges.push((x, y, 1)),
            }
        }
        Quotient {
            sizes,
            levels: lv,
            kinds,
            internal,
            edges,
        }
    }

    /// The quotient's adjacency as CSR offsets and `(neighbour, weight)`
    /// lists, each list ascending. O(k + edges).
    pub fn adjacency(&self) -> (Vec<usize>, Vec<(u32, u64)>) {
        let k = self.node_count();
        let mut off = vec![0usize; k + 1];
        for &(a, b, _) in &self.edges {
            off[a as usize + 1] += 1;
            off[b as usize + 1] += 1;
        }
        for i in 0..k {
            off[i + 1] += off[i];
        }
        let mut cur = off.clone();
        let mut adj = vec![(0u32, 0u64); off[k]];
        for &(a, b, w) in &self.edges {
            adj[cur[b as usize]] = (a, w);
            cur[b as usize] += 1;
        }
        for &(a, b, w) in &self.edges {
            adj[cur[a as usize]] = (b, w);
            cur[a as usize] += 1;
        }
        (off, adj)
    }
}
