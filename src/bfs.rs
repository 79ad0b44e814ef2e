//! Plain multi-source breadth-first search: hop distance to the nearest seed.

use crate::graph::{Csr, NONE};

/// Hop distance from every vertex to the nearest of `seeds` ([`NONE`] for
/// vertices not reached), by one breadth-first traversal.
///
/// This is the baseline the BFG is measured against: the BFG is this plus
/// the bookkeeping of fronts. Seeds out of range are ignored; duplicates are
/// harmless.
///
/// Cost: O(V + E) time; `8 V` bytes (levels and queue).
///
/// ```
/// let g = bfg::Csr::from_edges(4, [(0, 1), (1, 2)]).unwrap();
/// assert_eq!(bfg::bfs_levels(&g, &[0]), vec![0, 1, 2, bfg::NONE]);
/// ```
pub fn bfs_levels(g: &Csr, seeds: &[usize]) -> Vec<u32> {
    let n = g.vertex_count();
    let mut level = vec![NONE; n];
    let mut queue: Vec<u32> = Vec::with_capacity(n);
    for &s in seeds {
        if s < n && level[s] == NONE {
            level[s] = 0;
            queue.push(s as u32);
        }
    }
    let (offsets, targets) = g.raw_parts();
    let mut head = 0;
    while head < queue.len() {
        let u = queue[head] as usize;
        head += 1;
        let next = level[u] + 1;
        for &w in &targets[offsets[u]..offsets[u + 1]] {
            let w = w as usize;
            if level[w] == NONE {
                level[w] = next;
                queue.push(w as u32);
            }
        }
    }
    level
}
