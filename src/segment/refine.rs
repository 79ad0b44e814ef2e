//! Refinement of a BFG segmentation, [`SegmentMethod::Refined`](crate::SegmentMethod::Refined)
//! (beyond the dissertation; see docs/segmentation.md#refined-segmentation): the
//! literal parts are re-cut where the *size* of the fronts changes.
//!
//! The literal algorithm has two main losses on the Princeton benchmark:
//! tip parts grow from the tips into the trunk until their fronts meet, and
//! a BFG without a junction is a single segment. Along a limb the fronts
//! keep about the same size; where the limb meets the body they grow. So:
//!
//! 1. **Body.** Every connected set of non-tip fronts (junctions, body
//!    chains between them) becomes one *body* segment.
//! 2. **Tip cut.** Along each tip chain, from its cap towards its anchor
//!    junction, the chain is cut at the first front `i ≥ tip_min_fronts`
//!    where the median size of the `ahead` fronts from `i` exceeds
//!    `tip_jump` times the median size of the `behind` fronts before `i`;
//!    fronts `i..` join the anchor's body. A tip part as thick as its
//!    anchor (median of its last `behind` fronts ≥ `thick_tip` × the
//!    anchor's core size) joins the body whole.
//! 3. **Chain split.** Every chain of non-junction fronts that is not a tip
//!    chain (a chain between junctions, a junction-free path or cycle) is cut
//!    at the boundaries where the median size of the `split_window` fronts
//!    on one side differs by at least a factor `split_ratio` from the other
//!    side, strongest first, no two cuts (nor a cut and a chain end) closer
//!    than `split_min_fronts`.
//! 4. **Small segments** with fewer than `min_fraction · n` vertices merge
//!    into the neighbouring segment they share most graph edges with,
//!    smallest first.
//!
//! The size of a front is its number of *core* vertices. Only the graph and
//! the BFG are read — no positions.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use super::types::{PartKind, Segmentation};
use crate::bfg::{Bfg, FrontKind};
use crate::graph::{Graph, NONE};
use crate::union_find::UnionFind;

/// Parameters of [`SegmentMethod::Refined`](crate::SegmentMethod::Refined)
/// (the four steps are in the module documentation of `segment/refine.rs`,
/// summarised at [`crate::segment`]). The defaults (decision D25) count
/// the windows in units of each chain's median front size
/// ([`WindowScale::FrontSize`]`(14)`), so that the same surface meshed
/// finer or coarser is cut in (nearly) the same places, with `tip_jump`
/// 1.7 and the thick-tip rule off; these were chosen on half the Princeton
/// benchmark's classes and reported on the other half, both halves choosing
/// the same setting (docs/segmentation.md#window-scale).
/// [`RefineOptions::counted`] is the refinement of decision D13 as it was
/// tuned before (windows counted in fronts, on the whole benchmark). A NaN
/// ratio or fraction turns its step off (no tip cut, no thick-tip join, no
/// split, no merging); a negative `min_fraction` is 0.
///
/// ```
/// use bfg::{segment, Bfg, Csr, RefineOptions, SegmentMethod};
/// // A path of 12 vertices seeded at vertex 0: one tip part with fronts of
/// // constant size, so refinement finds nothing to cut.
/// let g = Csr::from_edges(12, (0..11).map(|i| (i, i + 1))).unwrap();
/// let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
/// let keep_all = RefineOptions { min_fraction: 0.0, ..RefineOptions::default() };
/// let s = segment(&g, &b, &SegmentMethod::Refined(keep_all));
/// assert_eq!(s.segment_count(), 1);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefineOptions {
    /// Growth factor that ends a tip part (default 1.7). `f64::INFINITY`
    /// turns the tip cut off.
    pub tip_jump: f64,
    /// Fronts a tip part keeps at least, counted from its cap (default 12,
    /// in the unit of `scale`).
    pub tip_min_fronts: usize,
    /// Fronts before a candidate cut whose median is the limb's size
    /// (default 6).
    pub behind: usize,
    /// Fronts from a candidate cut whose median is compared (default 3).
    pub ahead: usize,
    /// A tip part whose last `behind` fronts (before its cut) have a median
    /// size of at least this share of its anchor junction's core size is as
    /// thick as the body it meets (the nose of a fuselage, not a limb) and
    /// joins that body whole (default `f64::INFINITY`: off; 0.5 in
    /// [`RefineOptions::counted`]).
    pub thick_tip: f64,
    /// Size ratio that splits a non-tip chain (default 1.4).
    /// `f64::INFINITY` turns chain splitting off.
    pub split_ratio: f64,
    /// Window on each side of a candidate split (default 4).
    pub split_window: usize,
    /// Shortest piece a split leaves, in fronts (default 4).
    pub split_min_fronts: usize,
    /// Segments below this share of the reached vertices are merged into a
    /// neighbour (default 0.015; 0 keeps every segment).
    pub min_fraction: f64,
    /// The unit of the five front counts above (`tip_min_fronts`, `behind`,
    /// `ahead`, `split_window`, `split_min_fronts`): fronts, or a share of
    /// the BFG's depth ([`WindowScale`]).
    pub scale: WindowScale,
}

/// The unit in which [`RefineOptions`] counts fronts along a chain
/// (docs/segmentation.md#window-scale).
///
/// A mesh meshed twice as finely has BFS levels about half as thick, so a
/// limb crosses about twice as many fronts: a rule that counts fronts
/// (`Fronts`) cuts a finer mesh differently. `Depth` counts in shares of
/// the BFG's *depth* `D` (its deepest front level + 1, the number of BFS
/// levels) instead, so the cut moves with the mesh. Both read only the BFG.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WindowScale {
    /// Every count is a number of fronts, as given (the rule of decision
    /// D13; `RefineOptions::counted`).
    Fronts,
    /// Every count `w` is read as `w` fronts *of a BFG with this depth*:
    /// on a BFG of depth `D` it becomes `max(1, round(w · D / reference))`
    /// fronts. A non-finite or non-positive reference is `Fronts`.
    Depth(f64),
    /// Every count `w` is read as `w` fronts *of a chain whose fronts have
    /// this median core size*: on a chain whose median front size is `m` it
    /// becomes `max(1, round(w · m / reference))` fronts. A limb's length
    /// in fronts and its fronts' size both grow in proportion as the mesh
    /// gets finer, so their ratio is a property of the shape (how many
    /// "girths" long it is). Per chain; the tip cut and the chain split use
    /// their chain's own median. A non-finite or non-positive reference is
    /// `Fronts`.
    FrontSize(f64),
}

impl Default for RefineOptions {
    fn default() -> Self {
        RefineOptions {
            tip_jump: 1.7,
            tip_min_fronts: 12,
            thick_tip: f64::INFINITY,
            behind: 6,
            ahead: 3,
            split_ratio: 1.4,
            split_window: 4,
            split_min_fronts: 4,
            min_fraction: 0.015,
            scale: WindowScale::FrontSize(14.0),
        }
    }
}

impl RefineOptions {
    /// The refinement of decision D13 as it was tuned (on the whole
    /// benchmark): every window counted in fronts
    /// ([`WindowScale::Fronts`]). Kept so that comparisons with it stay
    /// reproducible; its segmentation changes with the mesh resolution.
    pub fn counted() -> RefineOptions {
        RefineOptions {
            tip_jump: 1.5,
            tip_min_fronts: 12,
            thick_tip: 0.5,
            behind: 6,
            ahead: 3,
            split_ratio: 1.4,
            split_window: 4,
            split_min_fronts: 4,
            min_fraction: 0.015,
            scale: WindowScale::Fronts,
        }
    }

    /// These options with every front count converted to fronts of a BFG
    /// of depth `depth` (see [`WindowScale`]); `scale` becomes `Fronts`.
    /// O(1).
    ///
    /// ```
    /// use bfg::{RefineOptions, WindowScale};
    /// let o = RefineOptions { scale: WindowScale::Depth(50.0), ..RefineOptions::counted() };
    /// let at100 = o.in_fronts(100);
    /// assert_eq!((at100.tip_min_fronts, at100.behind, at100.ahead), (24, 12, 6));
    /// assert_eq!(o.in_fronts(5).ahead, 1); // never below 1
    /// ```
    pub fn in_fronts(&self, depth: usize) -> RefineOptions {
        match self.scale {
            WindowScale::Depth(r) if r.is_finite() && r > 0.0 => self.times(depth as f64 / r),
            WindowScale::FrontSize(_) => *self,
            _ => RefineOptions {
                scale: WindowScale::Fronts,
                ..*self
            },
        }
    }

    /// For a chain whose median front size is `m`: the counts in fronts
    /// under [`WindowScale::FrontSize`] (otherwise unchanged). O(1).
    fn for_chain(&self, m: f64) -> RefineOptions {
        match self.scale {
            WindowScale::FrontSize(r) if r.is_finite() && r > 0.0 => self.times(m / r),
            WindowScale::FrontSize(_) => RefineOptions {
                scale: WindowScale::Fronts,
                ..*self
            },
            _ => *self,
        }
    }

    /// Every front count times `k` (rounded, at least 1), in fronts.
    fn times(&self, k: f64) -> RefineOptions {
        let w = |n: usize| ((n as f64 * k).round() as usize).max(1);
        RefineOptions {
            tip_min_fronts: w(self.tip_min_fronts),
            behind: w(self.behind),
            ahead: w(self.ahead),
            split_window: w(self.split_window),
            split_min_fronts: w(self.split_min_fronts),
            scale: WindowScale::Fronts,
            ..*self
        }
    }
}

/// A maximal path (or cycle) of non-junction fronts, in walking order, and
/// the junction at each end ([`NONE`] where there is none).
struct Chain {
    fronts: Vec<u32>,
    ends: [u32; 2],
    /// Starts at a cap (degree ≤ 1).
    from_cap: bool,
}

/// Chains of non-junction fronts: first walked from caps and lone fronts,
/// then from fronts next to a junction, then (cycles) from any front, each
/// time in front-id order, each step to the smallest unvisited non-junction
/// neighbour. O(F + E_bfg).
fn chains(b: &Bfg) -> Vec<Chain> {
    let f = b.front_count();
    let junc = |x: usize| b.kind(x) == FrontKind::Junction;
    let first_junction = |x: usize, not: u32| {
        b.front_neighbors(x)
            .iter()
            .copied()
            .find(|&y| junc(y as usize) && y != not)
            .unwrap_or(NONE)
    };
    let mut seen = vec![false; f];
    let mut out = Vec::new();
    for pass in 0..3 {
        for s in 0..f {
            if seen[s] || junc(s) {
                continue;
            }
            let start = match pass {
                0 => b.degree(s) <= 1,
                1 => first_junction(s, NONE) != NONE,
                _ => true,
            };
            if !start {
                continue;
            }
            let mut fronts = Vec::new();
            let mut cur = s as u32;
            loop {
                seen[cur as usize] = true;
                fronts.push(cur);
                let next = b
                    .front_neighbors(cur as usize)
                    .iter()
                    .copied()
                    .find(|&y| !junc(y as usize) && !seen[y as usize]);
                match next {
                    Some(n) => cur = n,
                    None => break,
                }
            }
            let e0 = if pass == 0 {
                NONE
            } else {
                first_junction(s, NONE)
            };
            let last = *fronts.last().expect("a chain has a front") as usize;
            let e1 = first_junction(last, if fronts.len() == 1 { e0 } else { NONE });
            out.push(Chain {
                fronts,
                ends: [e0, e1],
                from_cap: pass == 0,
            });
        }
    }
    out
}

/// Upper median of `v` (at least 1), sorting a copy in `scratch`.
fn median(v: &[usize], scratch: &mut Vec<usize>) -> f64 {
    scratch.clear();
    scratch.extend_from_slice(v);
    scratch.sort_unstable();
    scratch[scratch.len() / 2].max(1) as f64
}

/// The first tip-cut position of a size profile (cap first), if any.
fn tip_cut(s: &[usize], o: &RefineOptions, scratch: &mut Vec<usize>) -> Option<usize> {
    let n = s.len();
    (o.tip_min_fronts.max(1)..n).find(|&i| {
        let behind = o.tip_jump * median(&s[i.saturating_sub(o.behind.max(1))..i], scratch);
        median(&s[i..(i + o.ahead.max(1)).min(n)], scratch) > behind
    })
}

/// Split positions of a size profile, ascending: boundaries `i` (between
/// fronts `i − 1` and `i`) with `m ≤ i ≤ n − m` whose log ratio of the
/// window medians is at least `ln r`, taken strongest first while no
/// accepted cut is closer than `m`. Ties (a window median does not move for
/// a shift of one front) go to the larger log ratio of the window *means*,
/// which peaks at the step itself, then to the smaller `i`.
/// O(n (w + m) + n log n).
fn chain_splits(s: &[usize], w: usize, r: f64, m: usize, scratch: &mut Vec<usize>) -> Vec<usize> {
    let n = s.len();
    let m = m.max(1);
    let w = w.max(1);
    if n < 2 * m || r.is_nan() || r <= 1.0 {
        return Vec::new();
    }
    let threshold = r.ln();
    let mean = |v: &[usize]| v.iter().sum::<usize>().max(1) as f64 / v.len() as f64;
    let mut cand: Vec<(f64, f64, usize)> = Vec::new();
    for i in m..=n - m {
        let (l, r) = (&s[i.saturating_sub(w)..i], &s[i..(i + w).min(n)]);
        let score = (median(r, scratch) / median(l, scratch)).ln().abs();
        if score >= threshold {
            cand.push((score, (mean(r) / mean(l)).ln().abs(), i));
        }
    }
    cand.sort_by(|a, b| {
        b.0.total_cmp(&a.0)
            .then(b.1.total_cmp(&a.1))
            .then(a.2.cmp(&b.2))
    });
    let mut blocked = vec![false; n + 1];
    let mut cuts = Vec::new();
    for (_, _, i) in cand {
        if blocked[i] {
            continue;
        }
        cuts.push(i);
        for b in blocked
            .iter_mut()
            .take((i + m).min(n + 1))
            .skip(i.saturating_sub(m - 1))
        {
            *b = true;
        }
    }
    cuts.sort_unstable();
    cuts
}

/// Refines the literal segmentation `initial` of `bfg` by front sizes (see
/// the module documentation for the four steps and [`RefineOptions`] for
/// the parameters).
///
/// `initial` must be the literal segmentation of `bfg` (what
/// `literal::literal` returns): only its part kinds and front → part map are
/// read. Junctions end up inside body segments. The result numbers segments
/// `0..k` in order of their smallest vertex; kinds are [`PartKind::Tip`] for
/// the part of a tip chain before its cut (and pieces merged into it) and
/// [`PartKind::Body`] for everything else; `front_segment` maps each front to
/// the segment that holds its vertices. Unreached vertices keep [`NONE`].
///
/// Deterministic; cost O(V + E log E + F log F), plus the small-segment
/// merging (a heap over segments with small-to-large neighbour lists).
///
/// # Panics
/// When `graph`, `bfg` and `initial` disagree on the vertex or front count.
pub(super) fn refine<G: Graph + ?Sized>(
    graph: &G,
    bfg: &Bfg,
    initial: &Segmentation,
    opts: &RefineOptions,
) -> Segmentation {
    let n = graph.vertex_count();
    assert_eq!(n, bfg.vertex_count(), "refine: graph and BFG differ");
    assert_eq!(
        initial.front_segment.len(),
        bfg.front_count(),
        "refine: the segmentation is not of this BFG"
    );
    let f = bfg.front_count();
    let depth = (0..f)
        .map(|x| bfg.front_level(x) as usize + 1)
        .max()
        .unwrap_or(0);
    let opts = &opts.in_fronts(depth);
    let is_tip = |x: usize| {
        let p = initial.front_segment[x];
        p != NONE && initial.kinds[p as usize] == PartKind::Tip
    };

    // 1. Body segments: components of non-tip fronts; tip parts keep theirs.
    let mut seg = vec![NONE; f];
    let mut kind: Vec<PartKind> = Vec::new();
    let mut stack: Vec<u32> = Vec::new();
    for s in 0..f {
        if seg[s] != NONE || is_tip(s) {
            continue;
        }
        let id = kind.len() as u32;
        kind.push(PartKind::Body);
        seg[s] = id;
        stack.push(s as u32);
        while let Some(x) = stack.pop() {
            for &y in bfg.front_neighbors(x as usize) {
                if seg[y as usize] == NONE && !is_tip(y as usize) {
                    seg[y as usize] = id;
                    stack.push(y);
                }
            }
        }
    }
    let mut part_seg = vec![NONE; initial.kinds.len()];
    for s in 0..f {
        if seg[s] == NONE {
            let p = initial.front_segment[s] as usize;
            if part_seg[p] == NONE {
                part_seg[p] = kind.len() as u32;
                kind.push(PartKind::Tip);
            }
            seg[s] = part_seg[p];
        }
    }

    // 2 and 3. Tip cuts and chain splits, by core sizes.
    let mut scratch = Vec::new();
    let base = *opts;
    for c in chains(bfg) {
        let sizes: Vec<usize> = c
            .fronts
            .iter()
            .map(|&x| bfg.core(x as usize).len())
            .collect();
        let opts = &base.for_chain(median(&sizes, &mut scratch));
        let tip_chain = c.from_cap && c.ends[1] != NONE && is_tip(c.fronts[0] as usize);
        if tip_chain {
            let cut = tip_cut(&sizes, opts, &mut scratch).unwrap_or(sizes.len());
            let anchor = c.ends[1] as usize;
            let limb = median(
                &sizes[cut.saturating_sub(opts.behind.max(1))..cut],
                &mut scratch,
            );
            let thick = limb >= opts.thick_tip * bfg.core(anchor).len() as f64;
            let from = if thick { 0 } else { cut };
            let body = seg[anchor];
            for &x in &c.fronts[from..] {
                seg[x as usize] = body;
            }
        } else {
            let cuts = chain_splits(
                &sizes,
                opts.split_window,
                opts.split_ratio,
                opts.split_min_fronts,
                &mut scratch,
            );
            let mut bounds = cuts;
            bounds.push(c.fronts.len());
            for p in 0..bounds.len() - 1 {
                let id = kind.len() as u32;
                kind.push(PartKind::Body);
                for &x in &c.fronts[bounds[p]..bounds[p + 1]] {
                    seg[x as usize] = id;
                }
            }
        }
    }

    // Vertex labels, then 4. merge small segments.
    let mut labels: Vec<u32> = bfg
        .owners()
        .iter()
        .map(|&o| if o == NONE { NONE } else { seg[o as usize] })
        .collect();
    let reached = labels.iter().filter(|&&l| l != NONE).count();
    let min = (opts.min_fraction.max(0.0) * reached as f64).ceil() as usize;
    let k = kind.len();
    let root = merge_small(graph, &labels, k, min);
    for l in labels.iter_mut() {
        if *l != NONE {
            *l = root[*l as usize];
        }
    }
    for s in seg.iter_mut() {
        *s = root[*s as usize];
    }
    // A segment is a tip when its root was a tip part.
    // Renumber by smallest vertex.
    let mut map = vec![NONE; k];
    let mut kinds = Vec::new();
    for l in labels.iter_mut() {
        if *l == NONE {
            continue;
        }
        let old = *l as usize;
        if map[old] == NONE {
            map[old] = kinds.len() as u32;
            kinds.push(kind[old]);
        }
        *l = map[old];
    }
    let front_segment = seg
        .iter()
        .map(|&s| if s == NONE { NONE } else { map[s as usize] })
        .collect();
    Segmentation {
        labels,
        kinds,
        front_segment,
    }
}

/// Merges segments (labels `0..k`) with fewer than `min` vertices into the
/// neighbour they share most edges with (ties: smallest id), smallest
/// segment first (ties: smallest id); returns each label's final segment.
/// A segment without neighbours stays.
fn merge_small<G: Graph + ?Sized>(graph: &G, labels: &[u32], k: usize, min: usize) -> Vec<u32> {
    if min == 0 || k < 2 {
        return (0..k as u32).collect();
    }
    let mut size = vec![0usize; k];
    for &l in labels {
        if l != NONE {
            size[l as usize] += 1;
        }
    }
    if size.iter().all(|&s| s == 0 || s >= min) {
        return (0..k as u32).collect();
    }
    // Shared-edge counts between segments, by sorting label pairs.
    let mut pairs: Vec<(u32, u32)> = Vec::new();
    for v in 0..graph.vertex_count() {
        let a = labels[v];
        if a == NONE {
            continue;
        }
        for w in graph.neighbors(v) {
            let b = labels[w];
            if b != NONE && b != a {
                pairs.push((a, b));
            }
        }
    }
    pairs.sort_unstable();
    let mut nbrs: Vec<Vec<(u32, usize)>> = vec![Vec::new(); k];
    let mut i = 0;
    while i < pairs.len() {
        let mut j = i;
        while j < pairs.len() && pairs[j] == pairs[i] {
            j += 1;
        }
        nbrs[pairs[i].0 as usize].push((pairs[i].1, j - i));
        i = j;
    }
    // Merged segments: each set's root is the segment it was merged into.
    let mut uf = UnionFind::new(k);
    let mut heap: BinaryHeap<Reverse<(usize, u32)>> = (0..k as u32)
        .filter(|&s| size[s as usize] > 0 && size[s as usize] < min)
        .map(|s| Reverse((size[s as usize], s)))
        .collect();
    let mut count: Vec<usize> = vec![0; k];
    let mut touched: Vec<u32> = Vec::new();
    while let Some(Reverse((sz, s))) = heap.pop() {
        if uf.find(s as usize) != s as usize || size[s as usize] != sz {
            continue; // stale
        }
        // Shared edges with each current neighbour.
        let list = std::mem::take(&mut nbrs[s as usize]);
        touched.clear();
        for &(t, c) in &list {
            let t = uf.find(t as usize) as u32;
            if t == s {
                continue;
            }
            if count[t as usize] == 0 {
                touched.push(t);
            }
            count[t as usize] += c;
        }
        let best = touched
            .iter()
            .copied()
            .max_by_key(|&t| (count[t as usize], Reverse(t)));
        for &t in &touched {
            count[t as usize] = 0;
        }
        let Some(best) = best else {
            nbrs[s as usize] = list;
            continue;
        };
        uf.union_into(s as usize, best as usize);
        size[best as usize] += sz;
        let mut other = std::mem::take(&mut nbrs[best as usize]);
        let mut list = list;
        if other.len() < list.len() {
            std::mem::swap(&mut other, &mut list);
        }
        other.extend(list);
        nbrs[best as usize] = other;
        if size[best as usize] < min {
            heap.push(Reverse((size[best as usize], best)));
        }
    }
    (0..k).map(|s| uf.find(s) as u32).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::Csr;
    use crate::segment::literal::literal;

    #[test]
    fn tip_cut_finds_the_first_jump() {
        let o = RefineOptions {
            tip_min_fronts: 2,
            behind: 3,
            ahead: 3,
            ..RefineOptions::default()
        };
        let mut sc = Vec::new();
        // Limb of size 4, then the body from index 5. At i = 4 the median
        // ahead, of (4, 9, 9), is already 9 > 1.5 · 4: the cut comes one
        // front before the step (measured better on the benchmark: people
        // cut limbs a little before the body widens).
        assert_eq!(tip_cut(&[4, 4, 4, 4, 4, 9, 9, 9], &o, &mut sc), Some(4));
        // A single large front (noise) is not a jump: at i = 3 the median
        // of (9, 4, 4) is 4.
        assert_eq!(tip_cut(&[4, 4, 4, 9, 4, 4, 4], &o, &mut sc), None);
        // Constant size: no cut.
        assert_eq!(tip_cut(&[4; 8], &o, &mut sc), None);
        // A jump before tip_min_fronts is ignored: 1 → 2 at i = 1.
        assert_eq!(tip_cut(&[1, 2, 2, 2], &o, &mut sc), None);
    }

    #[test]
    fn chain_splits_pick_the_strongest_first() {
        let mut sc = Vec::new();
        // 2,2,2,2 | 8,8,8,8 | 3,3,3,3 with w = 2, m = 2. Upper medians of
        // the windows: i = 3: (2,2) | (2,8) → 2 | 8, ratio 4; i = 4: (2,2) |
        // (8,8), ratio 4; i = 8: (8,8) | (3,3), 8/3; i = 9: (8,3) | (3,3)
        // → 8 | 3, 8/3. Means break the ties: i = 3 has 2 | 5 (2.5), i = 4
        // has 2 | 8 (4), so 4 wins; i = 8 has 8 | 3, i = 9 has 5.5 | 3,
        // so 8 wins. Both are at least m = 2 apart.
        let s = [2, 2, 2, 2, 8, 8, 8, 8, 3, 3, 3, 3];
        assert_eq!(chain_splits(&s, 2, 1.5, 2, &mut sc), vec![4, 8]);
        // With m = 5 only the stronger step (ratio 4) fits: pieces of at
        // least 5 fronts allow boundaries 5..=7 only, where the medians
        // are 8 | 8 at 5 and 6 and 8 | 8 (upper of (8,3)) at 7: none.
        assert!(chain_splits(&s, 2, 1.5, 5, &mut sc).is_empty());
        // Ratio below the threshold: nothing.
        assert!(chain_splits(&s, 2, 5.0, 2, &mut sc).is_empty());
        // Too short for two pieces.
        assert!(chain_splits(&[1, 9], 1, 1.5, 2, &mut sc).is_empty());
    }

    #[test]
    fn window_scales_convert_counts_by_hand() {
        let o = RefineOptions {
            scale: WindowScale::FrontSize(10.0),
            ..RefineOptions::counted()
        };
        // A chain whose fronts have median size 25: every count × 2.5,
        // rounded (12 → 30, 6 → 15, 3 → 7.5 → 8, 4 → 10).
        let c = o.for_chain(25.0);
        assert_eq!(
            (
                c.tip_min_fronts,
                c.behind,
                c.ahead,
                c.split_window,
                c.split_min_fronts
            ),
            (30, 15, 8, 10, 10)
        );
        assert_eq!(c.scale, WindowScale::Fronts);
        // Ratios and the fraction do not change.
        assert_eq!(
            (c.tip_jump, c.split_ratio, c.min_fraction),
            (1.5, 1.4, 0.015)
        );
        // Tiny fronts: never below one front.
        assert_eq!(o.for_chain(1.0).ahead, 1);
        // FrontSize is per chain: the depth conversion leaves it alone.
        assert_eq!(o.in_fronts(1000), o);
        // Fronts is unchanged by either; a bad reference is Fronts.
        let f = RefineOptions::counted();
        assert_eq!(f.for_chain(99.0), f);
        assert_eq!(f.in_fronts(99), f);
        let bad = RefineOptions {
            scale: WindowScale::Depth(f64::NAN),
            ..f
        };
        assert_eq!(bad.in_fronts(99), f);
        let bad = RefineOptions {
            scale: WindowScale::FrontSize(-1.0),
            ..f
        };
        assert_eq!(bad.for_chain(50.0), f);
    }

    /// The broom of `junction_free_chain_splits_where_the_size_jumps` at
    /// two resolutions: a handle `w` vertices wide and `12 w` fronts long
    /// ending in a head of `5 w` rows of `5 w` vertices (`w = 2` is the
    /// same shape meshed twice as finely). With `FrontSize` windows (here
    /// 1 front per unit of median front size: 4 windows of `4 w`... fronts,
    /// converted per chain) the junction-free chain is cut exactly where
    /// the handle meets the head at both resolutions.
    #[test]
    fn front_size_scale_cuts_the_broom_at_both_resolutions() {
        for w in [1usize, 2] {
            let len = 12 * w;
            let mut e: Vec<(usize, usize)> = Vec::new();
            let h = |i: usize, j: usize| i * w + j; // handle vertex (level i, column j)
            for i in 0..len {
                for j in 0..w {
                    if j + 1 < w {
                        e.push((h(i, j), h(i, j + 1)));
                    }
                    if i + 1 < len {
                        e.push((h(i, j), h(i + 1, j)));
                    }
                }
            }
            let side = 5 * w;
            let head = |r: usize, c: usize| len * w + side * r + c;
            for r in 0..side {
                for c in 0..side {
                    if c + 1 < side {
                        e.push((head(r, c), head(r, c + 1)));
                    }
                    if r + 1 < side {
                        e.push((head(r, c), head(r + 1, c)));
                    }
                }
            }
            for c in 0..side {
                e.push((h(len - 1, c % w), head(0, c)));
            }
            let n = len * w + side * side;
            let g = Csr::from_edges(n, e).unwrap();
            let seeds: Vec<usize> = (0..w).collect();
            let b = Bfg::new(&g, &seeds).unwrap().distill().bfg;
            let s = literal(&b);
            let o = RefineOptions {
                scale: WindowScale::FrontSize(1.0),
                min_fraction: 0.0,
                ..RefineOptions::counted()
            };
            let r = refine(&g, &b, &s, &o);
            assert_eq!(r.segment_count(), 2, "w = {w}");
            // The handle is one segment, the head the other.
            assert!(r.labels[..len * w].iter().all(|&l| l == 0), "w = {w}");
            assert!(r.labels[len * w..].iter().all(|&l| l == 1), "w = {w}");
        }
    }

    #[test]
    fn merge_small_goes_to_the_most_shared_neighbour() {
        // Path 0..6 labelled 0 0 0 1 2 2: segment 1 (one vertex) touches 0
        // and 2 once each → the smaller id, 0.
        let g = Csr::from_edges(6, (0..5).map(|i| (i, i + 1))).unwrap();
        let root = merge_small(&g, &[0, 0, 0, 1, 2, 2], 3, 2);
        assert_eq!(root, vec![0, 0, 2]);
        // Nothing below the minimum: unchanged.
        assert_eq!(merge_small(&g, &[0, 0, 0, 1, 2, 2], 3, 1), vec![0, 1, 2]);
    }

    #[test]
    fn thin_arms_stay_tips_and_thick_ones_join_the_body() {
        // Star: centre 0, arms 0-1-2, 0-3-4, 0-5-6, seeded at the centre.
        // Fronts: {0} (junction), {1}, {3}, {5}, then caps {2}, {4}, {6};
        // every front has one core vertex.
        let g = Csr::from_edges(7, [(0, 1), (1, 2), (0, 3), (3, 4), (0, 5), (5, 6)]).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
        let s = literal(&b);
        // Thick-tip rule off (as in the default): arms of 2 fronts are
        // shorter than tip_min_fronts, so nothing is cut; the junction is
        // the body.
        let o = RefineOptions {
            thick_tip: f64::INFINITY,
            ..RefineOptions::counted()
        };
        assert_eq!(
            refine(&g, &b, &s, &RefineOptions::default()),
            refine(&g, &b, &s, &o)
        );
        let r = refine(&g, &b, &s, &o);
        assert_eq!(r.labels, vec![0, 1, 1, 2, 2, 3, 3]);
        assert_eq!(
            r.kinds,
            vec![PartKind::Body, PartKind::Tip, PartKind::Tip, PartKind::Tip]
        );
        assert_eq!(r.front_segment, vec![0, 1, 2, 3, 1, 2, 3]);
        // Default (0.5): each arm's median size 1 is ≥ 0.5 × the centre's
        // core size 1, so every arm is as thick as the body: one segment.
        let r = refine(&g, &b, &s, &RefineOptions::counted());
        assert_eq!(r.labels, vec![0; 7]);
        assert_eq!(r.kinds, vec![PartKind::Body]);
    }

    /// A "broom": a handle (path) of 12 single-vertex fronts ending in a
    /// wide head. Seeded at the handle's end, the fronts have size 1 along
    /// the handle and 5 in the head, so the chain splits there.
    #[test]
    fn junction_free_chain_splits_where_the_size_jumps() {
        let mut e: Vec<(usize, usize)> = (0..11).map(|i| (i, i + 1)).collect();
        // Head: 5 rows of 5 vertices, each row a path, rows joined
        // vertex-to-vertex; row 0 joined to vertex 11 at every vertex.
        let row = |r: usize, c: usize| 12 + 5 * r + c;
        for r in 0..5 {
            for c in 0..5 {
                if c + 1 < 5 {
                    e.push((row(r, c), row(r, c + 1)));
                }
                if r + 1 < 5 {
                    e.push((row(r, c), row(r + 1, c)));
                }
            }
        }
        for c in 0..5 {
            e.push((11, row(0, c)));
        }
        let g = Csr::from_edges(37, e).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
        // Fronts: 12 single vertices (levels 0..11), then 5 rows of 5.
        assert_eq!(b.front_count(), 17);
        assert_eq!(b.kind_counts()[3], 0);
        let s = literal(&b);
        assert_eq!(s.segment_count(), 1);
        let o = RefineOptions {
            min_fraction: 0.0,
            ..RefineOptions::counted()
        };
        let r = refine(&g, &b, &s, &o);
        // Sizes 1 ×12, 5 ×5; with w = 4, m = 4, boundaries 10..=13 all have
        // upper medians 1 | 5, and the window means pick i = 12 (1 | 5).
        assert_eq!(r.segment_count(), 2);
        assert!(r.labels[..12].iter().all(|&l| l == 0));
        assert!(r.labels[12..].iter().all(|&l| l == 1));
        // The first piece keeps the part it was (the path was a tip part).
        assert_eq!(r.kinds, vec![PartKind::Tip, PartKind::Body]);
        // With a large minimum the head (25 of 37) swallows the handle.
        let o = RefineOptions {
            min_fraction: 0.5,
            ..RefineOptions::counted()
        };
        let r = refine(&g, &b, &s, &o);
        assert_eq!(r.segment_count(), 1);
    }
}
