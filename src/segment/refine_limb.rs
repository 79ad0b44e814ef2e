//! Limb units of the refined segmentation (decision D69,
//! docs/segmentation.md#limb-units): a limb that ends in a small subtree
//! (a hand with fingers, a foot with toes, a head with ears) is cut like a
//! tip, not merged into the body.
//!
//! On a detailed mesh the fingers are caps, so the hand is a junction and
//! the arm is a chain *between two junctions* (hand and shoulder). Step 1 of
//! the refinement puts every such chain into the body, and only a chain
//! split may cut it again. Here the junctions are grouped into *clusters*
//! (junction fronts joined directly), the chains between two clusters are
//! the edges of a graph on the clusters, and that graph is pruned from its
//! leaves: a leaf cluster `N` whose one remaining chain `c` leads to `M` is a
//! *limb unit* when
//!
//! - the far side — `N`, everything attached to it (its tip chains, loops
//!   and the units already pruned into it) and `c` itself — holds at most
//!   `limb_share` of its component's vertices, and
//! - what lies beyond `N` is no larger than what lies beyond `M` (the rest
//!   of the component without `c`).
//!
//! Both tests are shares of vertex counts, so they do not change when the
//! same surface is meshed finer or coarser. A unit's cluster becomes one tip
//! part, and `c` is read from `N` towards `M` as a tip chain: the tip cut
//! (`tip_jump`, `tip_min_fronts`, …) ends the unit where the fronts grow,
//! the rest of `c` joins `M`'s segment. `M`'s share then includes the unit,
//! and `M` may become a leaf in turn (finger chains → hand → arm), so one
//! pass from the leaves towards the trunk handles nested limbs.

use std::collections::VecDeque;

use super::refine::Chain;
use crate::bfg::{Bfg, FrontKind};
use crate::graph::NONE;
use crate::union_find::UnionFind;

/// The limb units of a BFG: which fronts belong to each unit's cluster,
/// and which chains are read as a unit's tip chain (and from which end).
pub(super) struct Limbs {
    /// Per front: the unit whose cluster (junction fronts, and loop chains
    /// from the cluster back to itself) holds it, or [`NONE`].
    pub(super) front_unit: Vec<u32>,
    /// Per chain: the end (0 or 1 of [`Chain::ends`]) at the unit's side
    /// when the chain is a unit's chain, otherwise 2.
    pub(super) chain_side: Vec<u8>,
    /// Number of units.
    pub(super) units: usize,
}

/// Finds the limb units of `bfg` whose chains are `chains` (as
/// `refine::chains` returns them), for the share `share` (off, no units,
/// when NaN or ≤ 0). `is_tip` says whether a front is in a literal tip part.
/// Deterministic: leaves are taken in order of their cluster's smallest
/// junction front, then in the order they become leaves.
/// O(V + F + E_bfg) (α of union–find aside).
///
/// With `whole`, every unit nested in another (a finger unit in a hand
/// unit) is reported as the outermost one, so the caller can make the whole
/// far side one part.
pub(super) fn limbs(
    bfg: &Bfg,
    chains: &[Chain],
    share: f64,
    whole: bool,
    is_tip: &dyn Fn(usize) -> bool,
) -> Limbs {
    let f = bfg.front_count();
    let mut out = Limbs {
        front_unit: vec![NONE; f],
        chain_side: vec![2; chains.len()],
        units: 0,
    };
    if share.is_nan() || share <= 0.0 {
        return out;
    }
    let junc = |x: usize| bfg.kind(x) == FrontKind::Junction;
    // Vertices held by each front (core and absorbed).
    let mut held = vec![0usize; f];
    for &o in bfg.owners() {
        if o != NONE {
            held[o as usize] += 1;
        }
    }
    // Components of the front graph and their vertex totals; junction
    // clusters (junction fronts joined directly).
    let mut comp = UnionFind::new(f);
    let mut clus = UnionFind::new(f);
    for x in 0..f {
        for &y in bfg.front_neighbors(x) {
            comp.union(x, y as usize);
            if junc(x) && junc(y as usize) {
                clus.union(x, y as usize);
            }
        }
    }
    let mut total = vec![0usize; f];
    for (x, &h) in held.iter().enumerate() {
        total[comp.find(x)] += h;
    }
    // Cluster ids 0..k in order of their smallest front.
    let mut cid = vec![NONE; f];
    let mut members: Vec<u32> = Vec::new(); // junction fronts, by front id
    let mut k = 0u32;
    for x in (0..f).filter(|&x| junc(x)) {
        let r = clus.find(x);
        if cid[r] == NONE {
            cid[r] = k;
            k += 1;
        }
        cid[x] = cid[r];
        members.push(x as u32);
    }
    let k = k as usize;
    let cluster = |x: u32| cid[x as usize] as usize;
    // Weight of each cluster: its fronts, its tip chains and its loops.
    let mut acc = vec![0usize; k];
    let mut comp_total = vec![0usize; k];
    for &x in &members {
        acc[cluster(x)] += held[x as usize];
        comp_total[cluster(x)] = total[comp.find(x as usize)];
    }
    let size = |c: &Chain| c.fronts.iter().map(|&x| held[x as usize]).sum::<usize>();
    // Edges (chains between two clusters) in CSR form.
    let mut deg = vec![0usize; k];
    let mut edges: Vec<(u32, usize, usize)> = Vec::new(); // (chain, a, b)
    for (i, c) in chains.iter().enumerate() {
        let [e0, e1] = c.ends;
        if e1 == NONE {
            continue; // junction-free
        }
        if e0 == NONE {
            if c.from_cap && is_tip(c.fronts[0] as usize) {
                acc[cluster(e1)] += size(c);
            }
            continue;
        }
        let (a, b) = (cluster(e0), cluster(e1));
        if a == b {
            acc[a] += size(c);
            continue;
        }
        deg[a] += 1;
        deg[b] += 1;
        edges.push((i as u32, a, b));
    }
    let mut start = vec![0usize; k + 1];
    for a in 0..k {
        start[a + 1] = start[a] + deg[a];
    }
    let mut fill = start.clone();
    let mut adj = vec![0u32; start[k]];
    for (e, &(_, a, b)) in edges.iter().enumerate() {
        for n in [a, b] {
            adj[fill[n]] = e as u32;
            fill[n] += 1;
        }
    }
    // Prune from the leaves.
    let mut used = vec![false; edges.len()];
    let mut unit = vec![NONE; k];
    let mut towards: Vec<usize> = Vec::new(); // per unit: the cluster M
    let mut queue: VecDeque<usize> = (0..k).filter(|&a| deg[a] == 1).collect();
    while let Some(n) = queue.pop_front() {
        if deg[n] != 1 {
            continue;
        }
        let Some(&e) = adj[start[n]..start[n + 1]]
            .iter()
            .find(|&&e| !used[e as usize])
        else {
            continue;
        };
        let (ci, a, b) = edges[e as usize];
        let m = if a == n { b } else { a };
        let t = comp_total[n];
        let far = acc[n] + size(&chains[ci as usize]);
        let limb = far as f64 <= share * t as f64 && acc[n] + far <= t;
        if !limb {
            continue;
        }
        used[e as usize] = true;
        unit[n] = out.units as u32;
        out.units += 1;
        towards.push(m);
        let c = &chains[ci as usize];
        out.chain_side[ci as usize] = if cluster(c.ends[0]) == n { 0 } else { 1 };
        acc[m] += far;
        deg[n] = 0;
        deg[m] -= 1;
        if deg[m] == 1 {
            queue.push_back(m);
        }
    }
    if whole {
        // Units are numbered leaves first, so a unit's parent (the unit of
        // the cluster it was pruned into) comes later: map from the last.
        let mut root: Vec<u32> = (0..out.units as u32).collect();
        for u in (0..out.units).rev() {
            let p = unit[towards[u]];
            if p != NONE {
                root[u] = root[p as usize];
            }
        }
        for u in unit.iter_mut().filter(|u| **u != NONE) {
            *u = root[*u as usize];
        }
    }
    // The unit's fronts: its junctions and its loops.
    for &x in &members {
        out.front_unit[x as usize] = unit[cluster(x)];
    }
    for c in chains {
        let [e0, e1] = c.ends;
        if e0 != NONE && e1 != NONE && cluster(e0) == cluster(e1) {
            for &x in &c.fronts {
                out.front_unit[x as usize] = unit[cluster(e0)];
            }
        }
    }
    out
}

#[cfg(test)]
#[path = "refine_limb_tests.rs"]
mod tests;
