//! Junction absorption, an option beyond the literal algorithm (which keeps
//! every junction as a segment): each junction's vertices go to the
//! neighbouring non-junction segments, by a BFS inside the junction.

use std::borrow::Cow;

use super::types::{PartKind, Segmentation};
use crate::graph::{Csr, Graph, NONE};

/// The literal parts `parts` of a BFG of `graph` with every junction
/// absorbed, all junctions at once: the seeds are the junction vertices with
/// a graph neighbour in a non-junction segment, each taking the smallest
/// such label; a BFS confined to each junction's vertices then gives each
/// vertex, at step `d + 1`, the smallest label among its step-`d`
/// neighbours. Junction vertices the BFS does not reach keep their
/// junction's label. Segments still holding vertices are renumbered
/// compactly in their old order; a junction front whose vertices all went
/// elsewhere gets [`NONE`] in `front_segment`.
///
/// Without junctions `parts` comes back unchanged (and `graph` is not read).
/// O(V + E), plus a CSR copy of `graph` when it is not one.
pub(super) fn absorb_junctions<G: Graph + ?Sized>(graph: &G, parts: Segmentation) -> Segmentation {
    if !parts.kinds.contains(&PartKind::Junction) {
        return parts;
    }
    let csr: Cow<'_, Csr> = match graph.as_csr() {
        Some(c) => Cow::Borrowed(c),
        None => Cow::Owned(Csr::from_graph(graph)),
    };
    absorb(&csr, parts)
}

fn absorb(g: &Csr, s: Segmentation) -> Segmentation {
    let n = g.vertex_count();
    let is_junction = |l: u32| l != NONE && s.kinds[l as usize] == PartKind::Junction;
    let old = &s.labels;
    let mut new = old.clone();
    // Step 0: junction vertices next to a non-junction segment.
    let mut frontier: Vec<u32> = Vec::new();
    let mut done = vec![false; n];
    for v in 0..n {
        if !is_junction(old[v]) {
            continue;
        }
        let mut best = NONE;
        for &w in g.neighbors_slice(v) {
            let l = old[w as usize];
            if l != NONE && !is_junction(l) && l < best {
                best = l;
            }
        }
        if best != NONE {
            new[v] = best;
            done[v] = true;
            frontier.push(v as u32);
        }
    }
    // Steps d + 1: smallest label among step-d neighbours, inside the same
    // junction.
    let mut next: Vec<u32> = Vec::new();
    let mut candidate = vec![NONE; n];
    while !frontier.is_empty() {
        next.clear();
        for &v in &frontier {
            let v = v as usize;
            for &u in g.neighbors_slice(v) {
                let u = u as usize;
                if done[u] || old[u] != old[v] {
                    continue;
                }
                if candidate[u] == NONE {
                    next.push(u as u32);
                }
                candidate[u] = candidate[u].min(new[v]);
            }
        }
        for &u in &next {
            let u = u as usize;
            new[u] = candidate[u];
            done[u] = true;
        }
        std::mem::swap(&mut frontier, &mut next);
    }
    // Renumber the segments that still hold vertices, in order.
    let k = s.kinds.len();
    let mut used = vec![false; k];
    for &l in &new {
        if l != NONE {
            used[l as usize] = true;
        }
    }
    let mut map = vec![NONE; k];
    let mut kinds = Vec::new();
    for i in 0..k {
        if used[i] {
            map[i] = kinds.len() as u32;
            kinds.push(s.kinds[i]);
        }
    }
    let labels = new
        .iter()
        .map(|&l| if l == NONE { NONE } else { map[l as usize] })
        .collect();
    let front_segment = s
        .front_segment
        .iter()
        .map(|&l| if l == NONE { NONE } else { map[l as usize] })
        .collect();
    Segmentation {
        labels,
        kinds,
        front_segment,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bfg::{Bfg, FrontKind};
    use crate::segment::literal::literal;

    #[test]
    fn absorption_spreads_inside_a_junction_by_steps() {
        // Two triangles' worth of junction: build a graph whose level-1 front
        // is a path 1-2-3 (a junction with three branches 4, 5, 6 above it
        // and the seed 0 below).
        //   0 joined to 1, 2, 3; 1-2, 2-3; 1-4, 3-5, 2-6 (arms).
        let g = Csr::from_edges(
            7,
            [
                (0, 1),
                (0, 2),
                (0, 3),
                (1, 2),
                (2, 3),
                (1, 4),
                (3, 5),
                (2, 6),
            ],
        )
        .unwrap();
        let b = Bfg::new(&g, &[0]).unwrap();
        // Fronts: {0} L0, {1,2,3} L1, {4} {5} {6} L2 → junction {1,2,3}.
        assert_eq!(b.kind(1), FrontKind::Junction);
        let s = literal(&b);
        assert_eq!(s.labels, vec![0, 1, 1, 1, 2, 3, 4]);
        let s = absorb_junctions(&g, s);
        // Vertex 1 touches {0} (seg 0) and {4} (seg 2) → 0; 2 touches 0 and 6
        // → 0; 3 → 0. The junction disappears; segments renumbered 0, 1, 2, 3.
        assert_eq!(s.labels, vec![0, 0, 0, 0, 1, 2, 3]);
        assert_eq!(s.segment_count(), 4);
        assert_eq!(s.front_segment, vec![0, NONE, 1, 2, 3]);
    }

    #[test]
    fn without_junctions_nothing_changes() {
        let g = Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap();
        let s = literal(&b);
        assert_eq!(absorb_junctions(&g, s.clone()), s);
    }
}
