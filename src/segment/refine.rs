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
//!    fronts `i..` join the anchor's body — unless they are a *limb rest*
//!    (decision D101, `limb_rest`): at least `limb_rest` fronts long in
//!    units of their own girth, an arm whose hand the cut ended, which is
//!    a tip segment of its own. A tip part as thick as its
//!    anchor (median of its last `behind` fronts ≥ `thick_tip` × the
//!    anchor's core size) joins the body whole.
//! 3. **Chain split.** Every chain of non-junction fronts that is not a tip
//!    chain (a chain between junctions, a junction-free path or cycle) is cut
//!    at the boundaries where the median size of the `split_window` fronts
//!    on one side differs by at least a factor `split_ratio` from the other
//!    side, strongest first, no two cuts (nor a cut and a chain end) closer
//!    than `split_min_fronts`. A chain between junctions whose median
//!    front is at most `bridge_ratio` of its smaller junction's core (a
//!    thin bridge: a handle, a rung; decision D96) leaves the body whole:
//!    its first piece is a new segment too.
//!
//! Between steps 1 and 2, **limb units** (`refine_limb.rs`, decision D69,
//! `limb_share`): a chain between two junctions whose far side (the
//! junction cluster at its end, everything beyond it and the chain) is a
//! small share of the component becomes, with that far side, one tip part,
//! its chain read from the far end as a tip chain (step 2) and not split
//! (step 3), so a hand with fingers and its arm is a limb, not body.
//!
//! Before step 4, **trimmed branches** (`refine_trimmed.rs`, decision
//! D100, `trimmed_elongation`): each connected piece of a front's absorbed
//! vertices — a cap segment distillation trimmed — whose elongation
//! `π · span² / size` reaches the threshold becomes a tip segment, so a
//! short limb on a BFG that distilled to a path is not body; with
//! `trimmed_split` (decision D102) a piece below it is cut at its first
//! branching and each branch judged again (several limbs trimmed off one
//! front). **Trimmed bodies** (decision D103, `trimmed_body`), read before
//! step 3: on a junction-free component, a front whose absorbed vertices
//! that no tip took hold at least `trimmed_body` of the reached vertices
//! is a body segment of its own, and step 3 cuts its chain on both sides
//! of it.
//!
//! 4. **Small segments** with fewer than `min_fraction · n` vertices merge
//!    into the neighbouring segment they share most graph edges with,
//!    smallest first.
//!
//! The size of a front is its number of *core* vertices, or with
//! [`FrontMeasure::Perimeter`](super::FrontMeasure) its core edges' length
//! (`front_measure.rs`), the only rule that reads positions. A junction-free
//! chain that no split reached may be cut once (`refine_free.rs`).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use super::types::{PartKind, Segmentation};
use crate::bfg::{Bfg, FrontKind};
use crate::graph::{Geometry, Graph, NONE};
use crate::union_find::UnionFind;

use super::refine_options::RefineOptions;

/// A maximal path (or cycle) of non-junction fronts, in walking order, and
/// the junction at each end ([`NONE`] where there is none).
pub(super) struct Chain {
    pub(super) fronts: Vec<u32>,
    /// The junction next to `fronts[0]` and the one next to the last front.
    pub(super) ends: [u32; 2],
    /// Starts at a cap (degree ≤ 1).
    pub(super) from_cap: bool,
}

/// Chains of non-junction fronts: first walked from caps and lone fronts,
/// then from fronts next to a junction, then (cycles) from any front, each
/// time in front-id order, each step to the smallest unvisited non-junction
/// neighbour. O(F + E_bfg).
pub(super) fn chains(b: &Bfg) -> Vec<Chain> {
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
pub(super) fn median(v: &[usize], scratch: &mut Vec<usize>) -> f64 {
    scratch.clear();
    scratch.extend_from_slice(v);
    scratch.sort_unstable();
    scratch[scratch.len() / 2].max(1) as f64
}

/// The median of non-empty `v` (the upper one of an even count), at least
/// a tenth of a level (a chain of vanishing girth keeps windows of one).
fn median_f64(v: impl Iterator<Item = f64>) -> f64 {
    let mut s: Vec<f64> = v.collect();
    s.sort_unstable_by(f64::total_cmp);
    s.get(s.len() / 2).copied().unwrap_or(1.0).max(0.1)
}

/// The (upper) median core size of `fronts`. O(len log len).
fn core_median(bfg: &Bfg, fronts: &[u32], scratch: &mut Vec<usize>) -> f64 {
    let core: Vec<usize> = fronts.iter().map(|&x| bfg.core(x as usize).len()).collect();
    median(&core, scratch)
}

/// The median front size the windows of `fronts` are converted with
/// ([`WindowScale`](crate::WindowScale)): the measure's girth where it has
/// one, else `core_m`, the fronts' [`core_median`]. O(len log len).
fn window_median(fronts: &[u32], girth: Option<&[f64]>, core_m: f64) -> f64 {
    match girth {
        Some(g) => median_f64(fronts.iter().map(|&x| g[x as usize])),
        None => core_m,
    }
}

/// Whether chain `c`, whose fronts' median core size is `core_m`
/// ([`core_median`]), is a thin bridge (decision D96): it has a junction at
/// both ends and `core_m` is at most `ratio` times the smaller junction's
/// core size. False when `ratio` is NaN or ≤ 0. O(1).
fn is_bridge(bfg: &Bfg, c: &Chain, core_m: f64, ratio: f64) -> bool {
    let [e0, e1] = c.ends;
    if e0 == NONE || e1 == NONE || ratio.is_nan() || ratio <= 0.0 {
        return false;
    }
    let ends = bfg.core(e0 as usize).len().min(bfg.core(e1 as usize).len());
    core_m <= ratio * ends as f64
}

/// Whether the fronts `rest` of a tip chain after its cut (cut first,
/// anchor last) are a limb's rest (decision D101,
/// docs/segmentation.md#limb-rests): at least `limb_rest` fronts long in
/// the unit of `scale`, converted with the rest's *own* [`window_median`],
/// i.e. long for its own girth. False when `limb_rest` is NaN or infinite.
/// O(len log len).
fn is_limb_rest(
    bfg: &Bfg,
    rest: &[u32],
    girth: Option<&[f64]>,
    base: &RefineOptions,
    scratch: &mut Vec<usize>,
) -> bool {
    if !base.limb_rest.is_finite() {
        return false;
    }
    let m = window_median(rest, girth, core_median(bfg, rest, scratch));
    rest.len() as f64 >= base.for_chain(m).limb_rest.max(1.0)
}

/// The first tip-cut position of a size profile (cap first), if any.
fn tip_cut(s: &[usize], o: &RefineOptions, scratch: &mut Vec<usize>) -> Option<usize> {
    let n = s.len();
    (o.tip_min_fronts.max(1)..n).find(|&i| {
        let behind = o.tip_jump * median(&s[i.saturating_sub(o.behind.max(1))..i], scratch);
        median(&s[i..(i + o.ahead.max(1)).min(n)], scratch) > behind
    })
}

/// The qualifying split boundaries of `chain_splits`, strongest first (by
/// score, then the means' log ratio, then the smaller index). Empty when the
/// chain is shorter than `2m` or `r` is NaN or at most 1.
pub(super) fn split_candidates(
    s: &[usize],
    w: usize,
    r: f64,
    m: usize,
    scratch: &mut Vec<usize>,
) -> Vec<(f64, f64, usize)> {
    let n = s.len();
    let m = m.max(1);
    let w = w.max(1);
    let mut cand: Vec<(f64, f64, usize)> = Vec::new();
    if n < 2 * m || r.is_nan() || r <= 1.0 {
        return cand;
    }
    let threshold = r.ln();
    let mean = |v: &[usize]| v.iter().sum::<usize>().max(1) as f64 / v.len() as f64;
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
    cand
}

/// Split positions of a size profile, ascending: boundaries `i` (between
/// fronts `i − 1` and `i`) with `m ≤ i ≤ n − m` whose log ratio of the
/// window medians is at least `ln r`, taken strongest first while no
/// accepted cut is closer than `m`. Ties (a window median does not move for
/// a shift of one front) go to the larger log ratio of the window *means*,
/// which peaks at the step itself, then to the smaller `i`.
/// O(n (w + m) + n log n).
pub(super) fn chain_splits(
    s: &[usize],
    w: usize,
    r: f64,
    m: usize,
    scratch: &mut Vec<usize>,
) -> Vec<usize> {
    let n = s.len();
    let m = m.max(1);
    let cand = split_candidates(s, w, r, m, scratch);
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
/// read. Junctions end up inside body segments, or in limb units. The result
/// numbers segments `0..k` in order of their smallest vertex; kinds are
/// [`PartKind::Tip`] for the part of a tip chain before its cut and for limb
/// units (and pieces merged into either) and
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
    geometry: Option<&dyn Geometry>,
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
    // Limb units (refine_limb.rs): each unit's cluster is a tip part.
    let chains = chains(bfg);
    let limbs = super::refine_limb::limbs(bfg, &chains, opts.limb_share, opts.limb_whole, &is_tip);
    let first_unit = kind.len() as u32;
    kind.extend(std::iter::repeat_n(PartKind::Tip, limbs.units));
    for (s, &u) in seg.iter_mut().zip(&limbs.front_unit) {
        if u != NONE {
            *s = first_unit + u;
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

    // Trimmed branches (refine_trimmed.rs) and bodies, found before the
    // chain splits: a trimmed body cuts its chain. Tips down to the `min`
    // that step 4 keeps.
    let reached = bfg.owners().iter().filter(|&&o| o != NONE).count();
    let min = (opts.min_fraction.max(0.0) * reached as f64).ceil() as usize;
    let tips = if opts.trimmed_elongation.is_finite() {
        let split = opts.trimmed_split.then_some(min);
        super::refine_trimmed::pieces(graph, bfg, opts.trimmed_elongation, split)
    } else {
        Vec::new()
    };
    // Per front: the absorbed vertices no tip took (a tip lies in one
    // front's absorbed vertices).
    let body_min = if opts.trimmed_body.is_nan() || opts.trimmed_body == f64::INFINITY {
        None
    } else {
        Some(((opts.trimmed_body.max(0.0) * reached as f64).ceil() as usize).max(1))
    };
    let mut rest: Vec<usize> = Vec::new();
    if body_min.is_some() {
        rest = (0..f).map(|x| bfg.absorbed(x).len()).collect();
        for t in &tips {
            rest[bfg.owners()[t[0] as usize] as usize] -= t.len();
        }
    }

    // 2 and 3. Tip cuts and chain splits, by core sizes.
    let mut scratch = Vec::new();
    let base = *opts;
    let (measured, girth) =
        super::front_measure::sizes_and_windows(graph, bfg, geometry, opts.measure);
    for (ci, c) in chains.iter().enumerate() {
        let core_m = core_median(bfg, &c.fronts, &mut scratch);
        let m = window_median(&c.fronts, girth.as_deref(), core_m);
        let opts = &base.for_chain(m);
        let mut sizes: Vec<usize> = c.fronts.iter().map(|&x| measured[x as usize]).collect();
        let mut fronts: &[u32] = &c.fronts;
        let mut anchor = c.ends[1] as usize;
        let reversed: Vec<u32>;
        let side = limbs.chain_side[ci];
        let unit_chain = side < 2;
        if side == 1 {
            // A unit's chain, walked from the unit towards the trunk.
            sizes.reverse();
            reversed = c.fronts.iter().rev().copied().collect();
            fronts = &reversed;
            anchor = c.ends[0] as usize;
        }
        let tip_chain =
            unit_chain || (c.from_cap && c.ends[1] != NONE && is_tip(c.fronts[0] as usize));
        if tip_chain {
            let cut = tip_cut(&sizes, opts, &mut scratch).unwrap_or(sizes.len());
            let limb = median(
                &sizes[cut.saturating_sub(opts.behind.max(1))..cut],
                &mut scratch,
            );
            let thick = limb >= opts.thick_tip * bfg.core(anchor).len() as f64;
            // With `limb_whole`, a tip chain of a unit (a finger) joins it.
            let whole = opts.limb_whole && !unit_chain && limbs.front_unit[anchor] != NONE;
            let from = if thick || whole { 0 } else { cut };
            // The rest joins the anchor's body, unless it is a limb rest
            // (D101): long for its girth, a segment of its own.
            let rest = &fronts[from..];
            let to = if from > 0
                && !rest.is_empty()
                && is_limb_rest(bfg, rest, girth.as_deref(), &base, &mut scratch)
            {
                kind.push(PartKind::Tip);
                kind.len() as u32 - 1
            } else {
                seg[anchor]
            };
            for &x in rest {
                seg[x as usize] = to;
            }
            if unit_chain {
                // The fronts before the cut belong to the unit.
                let own = seg[c.ends[side as usize] as usize];
                for &x in &fronts[..from] {
                    seg[x as usize] = own;
                }
            }
        } else {
            let mut cuts = chain_splits(
                &sizes,
                opts.split_window,
                opts.split_ratio,
                opts.split_min_fronts,
                &mut scratch,
            );
            if cuts.is_empty() && c.ends == [NONE, NONE] {
                cuts = super::refine_free::fallback_cut(&sizes, opts, &mut scratch);
            }
            let mut bounds = cuts;
            if is_bridge(bfg, c, core_m, opts.bridge_ratio) {
                // Its first piece leaves the body too.
                bounds.insert(0, 0);
            }
            if let (Some(at_least), [NONE, NONE]) = (body_min, c.ends) {
                // Trimmed bodies (D103): a front of its own, cut both sides.
                for (i, &x) in c.fronts.iter().enumerate() {
                    if rest[x as usize] >= at_least {
                        bounds.extend([i, i + 1]);
                    }
                }
                bounds.sort_unstable();
                bounds.dedup();
                bounds.retain(|&b| b < c.fronts.len());
            }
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
    // Trimmed branches: each elongated piece (with D102, branch) a tip.
    for piece in &tips {
        let id = kind.len() as u32;
        kind.push(PartKind::Tip);
        for &v in piece {
            labels[v as usize] = id;
        }
    }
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
#[path = "refine_tests.rs"]
mod tests;
