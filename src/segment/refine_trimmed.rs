//! Trimmed branches of the refined segmentation (decision D100,
//! docs/segmentation.md#trimmed-branches, `RefineOptions::trimmed_elongation`).
//!
//! Distillation (SPEC §3) gives the vertices of every cap segment it trims
//! to the anchor junction, so a short limb the σ rule trimmed — a teddy's
//! leg on a BFG that distilled to a path — is labelled with the body. Those
//! vertices are still told apart: they are the front's *absorbed* vertices,
//! and each trimmed branch is a connected piece of them. This step finds the
//! elongated pieces; the refinement makes each a segment of its own. It
//! reads the graph and the BFG only, never positions.
//!
//! With branching (decision D102, docs/segmentation.md#branching-pieces) a
//! piece that is not elongated is cut at its first branching and each
//! branch judged again: several limbs trimmed off one front are one piece,
//! joined where they leave the front.
//!
//! What no elongated piece or branch takes stays its front's: the
//! refinement's trimmed bodies (decision D103,
//! docs/segmentation.md#trimmed-bodies) count those vertices per front.

use crate::bfg::Bfg;
use crate::graph::Graph;

/// The connected pieces of every front's absorbed vertices (connected
/// through graph edges between absorbed vertices of the same front) with an
/// elongation `π · span² / size` of at least `elongation` (`span`: the BFS
/// levels it covers, `size`: its vertex count), each as its vertex list in
/// the order found; pieces in front order, deterministic.
///
/// With `split` (at least `min` vertices a branch, at least 1), a piece
/// that is not elongated is replaced by its elongated branches
/// ([`Branches::split`]), depth first, in the order found.
///
/// Cost O(V + E) without `split`; one `u8` a vertex and the pieces
/// themselves. With `split`, O(s · (d + α)) more for a piece of `s`
/// vertices cut `d` times deep (each nested branch is at least `min`
/// vertices smaller than the piece it came from), with one `u32` a graph
/// vertex of scratch (allocated at the first cut) and a few words a piece
/// vertex.
pub(super) fn pieces<G: Graph + ?Sized>(
    graph: &G,
    bfg: &Bfg,
    elongation: f64,
    split: Option<usize>,
) -> Vec<Vec<u32>> {
    const UNSEEN: u8 = 0;
    const CORE: u8 = 1;
    const SEEN: u8 = 2;
    let owners = bfg.owners();
    let mut state = vec![UNSEEN; bfg.vertex_count()];
    for f in 0..bfg.front_count() {
        for &v in bfg.core(f) {
            state[v as usize] = CORE;
        }
    }
    let mut out = Vec::new();
    let mut piece: Vec<u32> = Vec::new();
    let mut branches = Branches::default();
    for f in 0..bfg.front_count() {
        for &s in bfg.absorbed(f) {
            if state[s as usize] != UNSEEN {
                continue;
            }
            state[s as usize] = SEEN;
            piece.clear();
            piece.push(s);
            let mut i = 0;
            while i < piece.len() {
                let v = piece[i] as usize;
                i += 1;
                for u in graph.neighbors(v) {
                    if state[u] == UNSEEN && owners[u] as usize == f {
                        state[u] = SEEN;
                        piece.push(u as u32);
                    }
                }
            }
            // Depth first: a piece or branch is kept when elongated, else
            // (with `split`) cut at its first branching.
            let mut todo = vec![piece.clone()];
            while let Some(b) = todo.pop() {
                if is_long(bfg, &b, elongation) {
                    out.push(b);
                } else if let Some(min) = split {
                    let mut next = branches.split(graph, bfg, f, &b, min);
                    next.reverse();
                    todo.append(&mut next);
                }
            }
        }
    }
    out
}

/// Whether `piece`'s elongation `π · span² / size` reaches `elongation`
/// (`span`: the BFS levels it covers). False for NaN. O(size).
fn is_long(bfg: &Bfg, piece: &[u32], elongation: f64) -> bool {
    let (lo, hi) = piece.iter().fold((u32::MAX, 0), |(lo, hi), &v| {
        let l = bfg.level(v as usize).unwrap_or(0);
        (lo.min(l), hi.max(l))
    });
    let span = (hi.saturating_sub(lo) + 1) as f64;
    std::f64::consts::PI * span * span >= elongation * piece.len() as f64
}

/// Scratch of [`Branches::split`], reused across pieces: a local index per
/// graph vertex (`u32::MAX` outside the piece being split; allocated at the
/// first split) and union–find arrays over the piece.
#[derive(Default)]
struct Branches {
    slot: Vec<u32>,
    parent: Vec<u32>,
    size: Vec<u32>,
    active: Vec<bool>,
    /// Piece indices by distance, farthest first.
    order: Vec<u32>,
    /// The end of each distance's run in `order`.
    ends: Vec<usize>,
    comp: Vec<u32>,
}

impl Branches {
    /// The branches of `piece` (connected absorbed vertices of front `f`)
    /// at its first branching: with `d(v) = |level(v) − level(f)|`, the
    /// smallest `d*` at which `{v ∈ piece : d(v) ≥ d*}` has two connected
    /// parts of at least `min` vertices; returns those parts (every part of
    /// at least `min`), each in piece order, ordered by first vertex.
    /// Empty when there is no branching (one part at every distance).
    /// O(size · α + span).
    fn split<G: Graph + ?Sized>(
        &mut self,
        graph: &G,
        bfg: &Bfg,
        f: usize,
        piece: &[u32],
        min: usize,
    ) -> Vec<Vec<u32>> {
        let base = bfg.front_level(f);
        let dist = |v: u32| bfg.level(v as usize).unwrap_or(base).abs_diff(base) as usize;
        let span = piece.iter().map(|&v| dist(v)).max().unwrap_or(0);
        if self.slot.len() < bfg.vertex_count() {
            self.slot.resize(bfg.vertex_count(), u32::MAX);
        }
        // Counting sort by distance, farthest first (bucket k: span − k).
        self.ends.clear();
        self.ends.resize(span + 2, 0);
        for &v in piece {
            self.ends[span - dist(v) + 1] += 1;
        }
        for k in 1..self.ends.len() {
            self.ends[k] += self.ends[k - 1];
        }
        self.order.clear();
        self.order.resize(piece.len(), 0);
        for (i, &v) in piece.iter().enumerate() {
            self.slot[v as usize] = i as u32;
            let at = &mut self.ends[span - dist(v)];
            self.order[*at] = i as u32;
            *at += 1;
        }
        let min = min.max(1) as u32;
        let mut parts = Vec::new();
        if let Some(d) = self.grow(graph, piece, span, 0, min) {
            // Again down to the branching only: its parts are the branches.
            self.grow(graph, piece, span, d, min);
            self.comp.clear();
            self.comp.resize(piece.len(), u32::MAX);
            for (i, &v) in piece.iter().enumerate() {
                if dist(v) < d {
                    continue;
                }
                let r = crate::union_find::find(&mut self.parent[..], i as u32) as usize;
                if self.size[r] < min {
                    continue;
                }
                if self.comp[r] == u32::MAX {
                    self.comp[r] = parts.len() as u32;
                    parts.push(Vec::new());
                }
                parts[self.comp[r] as usize].push(v);
            }
        }
        for &v in piece {
            self.slot[v as usize] = u32::MAX;
        }
        parts
    }

    /// Adds the piece's vertices farthest first, down to distance `until`,
    /// joining each to its neighbours added before; returns the smallest
    /// distance after which at least two parts had `min` vertices or more.
    fn grow<G: Graph + ?Sized>(
        &mut self,
        graph: &G,
        piece: &[u32],
        span: usize,
        until: usize,
        min: u32,
    ) -> Option<usize> {
        let n = piece.len();
        self.parent.clear();
        self.parent.extend(0..n as u32);
        self.size.clear();
        self.size.resize(n, 1);
        self.active.clear();
        self.active.resize(n, false);
        let (mut big, mut first, mut at) = (0usize, None, 0usize);
        for k in 0..=span - until {
            while at < self.ends[k] {
                let i = self.order[at];
                at += 1;
                self.active[i as usize] = true;
                big += usize::from(min <= 1);
                for u in graph.neighbors(piece[i as usize] as usize) {
                    let j = self.slot[u];
                    if j == u32::MAX || !self.active[j as usize] {
                        continue;
                    }
                    let ri = crate::union_find::find(&mut self.parent[..], i);
                    let rj = crate::union_find::find(&mut self.parent[..], j);
                    if !crate::union_find::union(&mut self.parent[..], ri, rj) {
                        continue;
                    }
                    // `union` keeps the smaller root.
                    let (a, b) = (self.size[ri as usize], self.size[rj as usize]);
                    self.size[ri.min(rj) as usize] = a + b;
                    big -= usize::from(a >= min) + usize::from(b >= min);
                    big += usize::from(a + b >= min);
                }
            }
            if big >= 2 {
                first = Some(span - k);
            }
        }
        first
    }
}
