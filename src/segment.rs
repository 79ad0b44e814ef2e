//! BFG segmentation (SPEC §5.1, the dissertation's Section 4.2): adjacent
//! non-junction fronts merge into one segment, every junction is a segment of
//! its own; optionally junctions are absorbed by their neighbouring segments.

use std::borrow::Cow;

use crate::bfg::{Bfg, FrontKind};
use crate::graph::{Csr, Graph, NONE};
use crate::refine::{refine, RefineOptions};

/// What a segment (a *part*) is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PartKind {
    /// Holds a cap front: an appendage.
    Tip,
    /// A junction front.
    Junction,
    /// Any other non-junction segment (a trunk between junctions, a lone
    /// front, a junction-free cycle).
    Body,
}

impl PartKind {
    /// `tip`, `junction` or `body`.
    pub fn name(self) -> &'static str {
        match self {
            PartKind::Tip => "tip",
            PartKind::Junction => "junction",
            PartKind::Body => "body",
        }
    }
}

/// Options of [`segment`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SegmentOptions {
    /// Give each junction's vertices to the neighbouring non-junction
    /// segments, by a BFS inside the junction (SPEC §5.1 **\[decision\]**).
    pub absorb_junctions: bool,
    /// Re-cut the literal parts by front sizes ([`crate::refine`]); `None`
    /// (the default) is the literal algorithm. When set, junction absorption
    /// is not applied (refinement puts junctions inside body segments).
    pub refine: Option<RefineOptions>,
}

impl SegmentOptions {
    /// The literal algorithm of the dissertation (SPEC §5.1), no absorption:
    /// the same as `SegmentOptions::default()`.
    pub fn literal() -> SegmentOptions {
        SegmentOptions::default()
    }

    /// The literal parts re-cut by [`crate::refine`] with its defaults: the
    /// setting that measured best on the Princeton benchmark.
    pub fn refined() -> SegmentOptions {
        SegmentOptions {
            absorb_junctions: false,
            refine: Some(RefineOptions::default()),
        }
    }
}

/// A segmentation of a graph's vertices.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Segmentation {
    /// Segment of every graph vertex; [`NONE`] for vertices the BFG did not
    /// reach.
    pub labels: Vec<u32>,
    /// Kind of every segment.
    pub kinds: Vec<PartKind>,
    /// Segment of every front of the BFG; [`NONE`] for a junction front whose
    /// vertices were all absorbed.
    pub front_segment: Vec<u32>,
}

impl Segmentation {
    /// Number of segments.
    pub fn segment_count(&self) -> usize {
        self.kinds.len()
    }

    /// Number of segments of each kind, as `[tip, junction, body]`.
    pub fn kind_counts(&self) -> [usize; 3] {
        let mut c = [0; 3];
        for k in &self.kinds {
            c[match k {
                PartKind::Tip => 0,
                PartKind::Junction => 1,
                PartKind::Body => 2,
            }] += 1;
        }
        c
    }
}

/// Segments the vertices of `graph` by the (distilled) BFG `bfg` of it.
///
/// Segments are numbered `0..k` by their smallest front id (after
/// absorption, renumbered compactly in the same order); each graph vertex
/// gets the segment of the front holding it (core or absorbed). `graph` is
/// read only when absorbing junctions.
///
/// With [`SegmentOptions::absorb_junctions`], all junctions at once: the
/// seeds are the junction vertices with a graph neighbour in a non-junction
/// segment, each taking the smallest such label; a BFS confined to each
/// junction's vertices then gives each vertex, at step `d + 1`, the smallest
/// label among its step-`d` neighbours. Junction vertices the BFS does not
/// reach keep their junction's label.
///
/// Cost: O(F + E_bfg + V), plus O(V + E) when absorbing.
///
/// # Panics
/// When `graph` and `bfg` have different vertex counts.
///
/// ```
/// use bfg::{segment, Bfg, Csr, PartKind, SegmentOptions};
/// // A star of three 2-vertex arms around vertex 0, seeded at the centre.
/// let g = Csr::from_edges(7, [(0, 1), (1, 2), (0, 3), (3, 4), (0, 5), (5, 6)]).unwrap();
/// let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
/// let s = segment(&g, &b, &SegmentOptions::default());
/// assert_eq!(s.kinds, vec![PartKind::Junction, PartKind::Tip, PartKind::Tip, PartKind::Tip]);
/// assert_eq!(s.labels, vec![0, 1, 1, 2, 2, 3, 3]);
/// let s = segment(&g, &b, &SegmentOptions { absorb_junctions: true, ..Default::default() });
/// assert_eq!(s.labels, vec![0, 0, 0, 1, 1, 2, 2]); // the centre joins arm 0
/// ```
pub fn segment<G: Graph + ?Sized>(graph: &G, bfg: &Bfg, opts: &SegmentOptions) -> Segmentation {
    assert_eq!(
        graph.vertex_count(),
        bfg.vertex_count(),
        "segment: the graph and its BFG differ in vertex count"
    );
    let f = bfg.front_count();
    let mut seg = vec![NONE; f];
    let mut kinds = Vec::new();
    let mut stack: Vec<u32> = Vec::new();
    for s in 0..f {
        if seg[s] != NONE {
            continue;
        }
        let id = kinds.len() as u32;
        seg[s] = id;
        if bfg.kind(s) == FrontKind::Junction {
            kinds.push(PartKind::Junction);
            continue;
        }
        let mut has_cap = false;
        stack.push(s as u32);
        while let Some(x) = stack.pop() {
            has_cap |= bfg.kind(x as usize) == FrontKind::Cap;
            for &y in bfg.front_neighbors(x as usize) {
                let y = y as usize;
                if seg[y] == NONE && bfg.kind(y) != FrontKind::Junction {
                    seg[y] = id;
                    stack.push(y as u32);
                }
            }
        }
        kinds.push(if has_cap {
            PartKind::Tip
        } else {
            PartKind::Body
        });
    }
    let labels: Vec<u32> = bfg
        .owners()
        .iter()
        .map(|&o| if o == NONE { NONE } else { seg[o as usize] })
        .collect();
    let out = Segmentation {
        labels,
        kinds,
        front_segment: seg,
    };
    if let Some(r) = &opts.refine {
        return refine(graph, bfg, &out, r);
    }
    if opts.absorb_junctions && out.kinds.contains(&PartKind::Junction) {
        let csr: Cow<'_, Csr> = match graph.as_csr() {
            Some(c) => Cow::Borrowed(c),
            None => Cow::Owned(Csr::from_graph(graph)),
        };
        absorb(&csr, out)
    } else {
        out
    }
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

    #[test]
    fn junction_free_component_is_one_body_or_tip() {
        // A cycle seeded at 0: all pipes, one body segment.
        let g = Csr::from_edges(6, (0..6).map(|i| (i, (i + 1) % 6))).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap();
        let s = segment(&g, &b, &SegmentOptions::default());
        assert_eq!(s.kinds, vec![PartKind::Body]);
        assert!(s.labels.iter().all(|&l| l == 0));
        // A path: one tip segment.
        let g = Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap();
        let s = segment(&g, &b, &SegmentOptions::default());
        assert_eq!(s.kinds, vec![PartKind::Tip]);
    }

    #[test]
    fn unreached_vertices_have_no_label() {
        let g = Csr::from_edges(3, [(0, 1)]).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap();
        let s = segment(&g, &b, &SegmentOptions::default());
        assert_eq!(s.labels, vec![0, 0, NONE]);
    }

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
        let s = segment(&g, &b, &SegmentOptions::default());
        assert_eq!(s.labels, vec![0, 1, 1, 1, 2, 3, 4]);
        let s = segment(
            &g,
            &b,
            &SegmentOptions {
                absorb_junctions: true,
                ..SegmentOptions::default()
            },
        );
        // Vertex 1 touches {0} (seg 0) and {4} (seg 2) → 0; 2 touches 0 and 6
        // → 0; 3 → 0. The junction disappears; segments renumbered 0, 1, 2, 3.
        assert_eq!(s.labels, vec![0, 0, 0, 0, 1, 2, 3]);
        assert_eq!(s.segment_count(), 4);
        assert_eq!(s.front_segment, vec![0, NONE, 1, 2, 3]);
    }
}
