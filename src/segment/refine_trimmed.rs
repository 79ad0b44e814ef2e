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

use crate::bfg::Bfg;
use crate::graph::Graph;

/// The connected pieces of every front's absorbed vertices (connected
/// through graph edges between absorbed vertices of the same front) with an
/// elongation `π · span² / size` of at least `elongation` (`span`: the BFS
/// levels it covers, `size`: its vertex count), each as its vertex list in
/// the order found; pieces in front order, deterministic.
///
/// Cost O(V + E); one `u8` a vertex and the pieces themselves.
pub(super) fn pieces<G: Graph + ?Sized>(graph: &G, bfg: &Bfg, elongation: f64) -> Vec<Vec<u32>> {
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
            let (lo, hi) = piece.iter().fold((u32::MAX, 0), |(lo, hi), &v| {
                let l = bfg.level(v as usize).unwrap_or(0);
                (lo.min(l), hi.max(l))
            });
            let span = (hi - lo + 1) as f64;
            let long = std::f64::consts::PI * span * span >= elongation * piece.len() as f64;
            if long {
                out.push(piece.clone());
            }
        }
    }
    out
}
