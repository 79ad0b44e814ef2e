//! Research harness for BFG face segmentation on the Princeton benchmark:
//! loads every mesh and its human segmentations once, runs a list of
//! candidate segmenters and prints the benchmark's `ALL` figures for each.
//!
//! ```text
//! BFG_PSB=/path/to/psb cargo run --release -p bfg-mesh --example seg_research -- \
//!     [--limit N] [--only a,b] [--classes] [--dump ID]
//! ```
//!
//! `--limit N` keeps the first N meshes of every class; `--only` runs the
//! named candidates; `--classes` prints the per-class table of each
//! candidate; `--dump ID` prints the front-size profile of each chain of the
//! final and primer BFGs of mesh ID and exits.

use bfg::{
    auto_bfg, segment, Analysis, Bfg, Csr, FrontKind, RefineOptions, SeedOptions, SegmentOptions,
    NONE,
};
use bfg_mesh::eval::{aggregate, MeshEvaluator, Scores};
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::write::read_seg;
use bfg_mesh::{dual_graph, DualKind, TriMesh};
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::time::Instant;

struct Item {
    id: u32,
    class: String,
    mesh: TriMesh,
    humans: Vec<Vec<u32>>,
    ev: MeshEvaluator,
    g: Csr,
    edge: Csr,
    pos: Vec<[f64; 3]>,
    a: Analysis,
    primer: Bfg,
}

fn load(root: &Path, id: u32, class: &str) -> Item {
    let mesh = read_mesh(
        &root.join("off").join(format!("{id}.off")),
        &ReadOptions::default(),
    )
    .unwrap();
    let dir = root.join("seg").join(id.to_string());
    let mut files: Vec<(u32, PathBuf)> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter_map(|p| {
            let stem = p.file_stem()?.to_str()?;
            let k = stem.strip_prefix(&format!("{id}_"))?.parse().ok()?;
            (p.extension()? == "seg").then_some((k, p))
        })
        .collect();
    files.sort();
    let humans: Vec<Vec<u32>> = files
        .iter()
        .map(|(_, p)| {
            let f = std::io::BufReader::new(std::fs::File::open(p).unwrap());
            read_seg(f, p, Some(mesh.face_count())).unwrap()
        })
        .collect();
    let ev = MeshEvaluator::with_humans(&mesh, &humans);
    let primal = std::env::var("BFG_DUAL").as_deref() == Ok("primal");
    let kind = match std::env::var("BFG_DUAL").as_deref() {
        Ok("vertex") => DualKind::Vertex,
        Ok("edge") => DualKind::Edge,
        _ => DualKind::Fan,
    };
    // BFG_DUAL=primal: segment the mesh vertices; labels become face labels
    // by majority before scoring.
    let g = if primal {
        mesh.graph()
    } else {
        dual_graph(&mesh, kind)
    };
    let edge = dual_graph(&mesh, DualKind::Edge);
    let pos = if primal {
        mesh.positions.clone()
    } else {
        mesh.face_centroids()
    };
    let a = auto_bfg(&g, &pos, &SeedOptions::default());
    let seed = a.components[0].primer_seed as usize;
    let primer = Bfg::new(&g, &[seed]).unwrap().distill().bfg;
    Item {
        id,
        class: class.to_string(),
        mesh,
        humans,
        ev,
        g,
        edge,
        pos,
        a,
        primer,
    }
}

// ---------------------------------------------------------------- helpers

/// Labels of vertices from a per-front segment map.
fn labels_from_fronts(b: &Bfg, seg: &[u32]) -> Vec<u32> {
    b.owners()
        .iter()
        .map(|&o| if o == NONE { 0 } else { seg[o as usize] })
        .collect()
}

/// Compact relabelling.
fn compact(l: &mut [u32]) -> usize {
    let k = l
        .iter()
        .copied()
        .filter(|&x| x != NONE)
        .max()
        .map_or(0, |m| m as usize + 1);
    let mut map = vec![NONE; k];
    let mut next = 0;
    for x in l.iter_mut() {
        if *x == NONE {
            continue;
        }
        if map[*x as usize] == NONE {
            map[*x as usize] = next;
            next += 1;
        }
        *x = map[*x as usize];
    }
    next as usize
}

/// Maximal chains of non-junction fronts: (fronts in path order, the
/// junctions at its two ends (NONE where it ends at a cap)).
struct Chain {
    fronts: Vec<u32>,
    ends: [u32; 2],
}

fn chains(b: &Bfg) -> Vec<Chain> {
    let f = b.front_count();
    let junc = |x: usize| b.kind(x) == FrontKind::Junction;
    let juncs_of = |x: usize| {
        b.front_neighbors(x)
            .iter()
            .copied()
            .filter(|&y| junc(y as usize))
    };
    let mut seen = vec![false; f];
    let mut out = Vec::new();
    for pass in 0..3 {
        for s in 0..f {
            if seen[s] || junc(s) {
                continue;
            }
            let ok = match pass {
                0 => b.degree(s) <= 1,
                1 => juncs_of(s).next().is_some(),
                _ => true,
            };
            if !ok {
                continue;
            }
            let mut fronts = Vec::new();
            let mut prev = NONE;
            let mut cur = s as u32;
            loop {
                seen[cur as usize] = true;
                fronts.push(cur);
                let next = b
                    .front_neighbors(cur as usize)
                    .iter()
                    .copied()
                    .find(|&y| y != prev && !junc(y as usize) && !seen[y as usize]);
                match next {
                    Some(n) => {
                        prev = cur;
                        cur = n;
                    }
                    None => break,
                }
            }
            let first = fronts[0] as usize;
            let last = *fronts.last().unwrap() as usize;
            let e0 = if pass == 0 {
                NONE
            } else {
                juncs_of(first).next().unwrap_or(NONE)
            };
            let e1 = juncs_of(last)
                .find(|&j| fronts.len() > 1 || j != e0)
                .unwrap_or(NONE);
            out.push(Chain {
                fronts,
                ends: [e0, e1],
            });
        }
    }
    out
}

fn sizes(b: &Bfg, fronts: &[u32]) -> Vec<usize> {
    fronts.iter().map(|&x| b.core(x as usize).len()).collect()
}

fn dump(it: &Item) {
    let l = lib(it, RefineOptions::default());
    let mut c = vec![0usize; l.iter().max().map_or(0, |&m| m as usize + 1)];
    for &x in &l {
        c[x as usize] += 1;
    }
    println!("refined segment sizes: {c:?}");
    for (name, b) in [("final", &it.a.bfg), ("primer", &it.primer)] {
        println!(
            "{name}: {} fronts, kinds {:?}, faces {}",
            b.front_count(),
            b.kind_counts(),
            it.mesh.face_count()
        );
        for c in chains(b) {
            let cap = c.fronts.first().map(|&x| b.kind(x as usize));
            println!(
                "  chain len {} ends {:?} first {:?}: {:?}",
                c.fronts.len(),
                c.ends,
                cap,
                sizes(b, &c.fronts)
            );
        }
        for x in 0..b.front_count() {
            if b.kind(x) == FrontKind::Junction {
                println!(
                    "  junction {x} core {} vert {} nbrs {:?}",
                    b.core(x).len(),
                    b.vert_len(x),
                    b.front_neighbors(x)
                );
            }
        }
    }
}

// ---------------------------------------------------------------- post passes

/// Merges segments with fewer than `min` vertices into the neighbouring
/// segment they share most edges with (smallest first, repeated).
fn merge_small(g: &Csr, labels: &mut [u32], min: usize) {
    loop {
        let k = compact(labels);
        let mut size = vec![0usize; k];
        for &l in labels.iter() {
            size[l as usize] += 1;
        }
        let Some(small) = (0..k).filter(|&s| size[s] < min).min_by_key(|&s| size[s]) else {
            return;
        };
        if k <= 1 {
            return;
        }
        let mut count = vec![0usize; k];
        for v in 0..labels.len() {
            if labels[v] as usize != small {
                continue;
            }
            for &w in g.neighbors(v) {
                let l = labels[w as usize] as usize;
                if l != small {
                    count[l] += 1;
                }
            }
        }
        let Some(best) = (0..k)
            .filter(|&s| count[s] > 0)
            .max_by_key(|&s| (count[s], std::cmp::Reverse(s)))
        else {
            return;
        };
        for l in labels.iter_mut() {
            if *l as usize == small {
                *l = best as u32;
            }
        }
    }
}

/// Rounds of majority smoothing on graph `g`: a vertex takes the label held
/// by a strict majority of its neighbours.
fn smooth(g: &Csr, labels: &mut [u32], rounds: usize) {
    for _ in 0..rounds {
        let old = labels.to_vec();
        let mut changed = false;
        for v in 0..old.len() {
            let nb = g.neighbors(v);
            let mut best = old[v];
            let mut best_c = nb.iter().filter(|&&w| old[w as usize] == old[v]).count();
            for &w in nb {
                let l = old[w as usize];
                if l == best {
                    continue;
                }
                let c = nb.iter().filter(|&&u| old[u as usize] == l).count();
                if c > best_c {
                    best = l;
                    best_c = c;
                }
            }
            if best != old[v] {
                labels[v] = best;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
}

// ---------------------------------------------------------------- segmenters

fn literal(it: &Item, absorb: bool) -> Vec<u32> {
    segment(
        &it.g,
        &it.a.bfg,
        &SegmentOptions {
            absorb_junctions: absorb,
            ..Default::default()
        },
    )
    .labels
}

fn primer_seg(it: &Item, absorb: bool) -> Vec<u32> {
    segment(
        &it.g,
        &it.primer,
        &SegmentOptions {
            absorb_junctions: absorb,
            ..Default::default()
        },
    )
    .labels
}

/// Non-tip parts of a BFG, merged per connected component of non-tip fronts;
/// tip chains stay their own.
fn body_merge(b: &Bfg) -> Vec<u32> {
    body_merge_opt(b, false)
}

fn body_merge_opt(b: &Bfg, seed_is_body: bool) -> Vec<u32> {
    let f = b.front_count();
    let s = segment(
        &Csr::from_edges(b.vertex_count(), std::iter::empty()).unwrap(),
        b,
        &SegmentOptions::default(),
    );
    let mut seeded = vec![false; s.kinds.len()];
    if seed_is_body {
        for &v in b.seeds() {
            seeded[s.front_segment[b.owners()[v as usize] as usize] as usize] = true;
        }
    }
    let tip = |x: usize| {
        let t = s.front_segment[x] as usize;
        s.kinds[t] == bfg::PartKind::Tip && !seeded[t]
    };
    let mut seg = vec![NONE; f];
    let mut next = 0u32;
    let mut stack = Vec::new();
    for x in 0..f {
        if seg[x] != NONE {
            continue;
        }
        if tip(x) {
            continue;
        }
        seg[x] = next;
        stack.push(x);
        while let Some(y) = stack.pop() {
            for &z in b.front_neighbors(y) {
                let z = z as usize;
                if seg[z] == NONE && !tip(z) {
                    seg[z] = next;
                    stack.push(z);
                }
            }
        }
        next += 1;
    }
    // Tip segments.
    let mut map = vec![NONE; s.kinds.len()];
    for x in 0..f {
        if seg[x] == NONE {
            let t = s.front_segment[x] as usize;
            if map[t] == NONE {
                map[t] = next;
                next += 1;
            }
            seg[x] = map[t];
        }
    }
    seg
}

/// Cuts each tip chain (cap first) at the first front whose size exceeds
/// `k` times the median of the previous `w` fronts, once at least `start`
/// fronts are behind; the rest goes to the anchor junction's segment.
fn tip_cut(b: &Bfg, seg: &mut [u32], k: f64, w: usize, start: usize) {
    for c in chains(b) {
        if c.ends[0] != NONE || c.ends[1] == NONE {
            continue;
        }
        let s = sizes(b, &c.fronts);
        let anchor = seg[c.ends[1] as usize];
        let mut cut = None;
        for i in start.max(1)..s.len() {
            let lo = i.saturating_sub(w);
            let mut win: Vec<usize> = s[lo..i].to_vec();
            win.sort_unstable();
            let med = win[win.len() / 2] as f64;
            if s[i] as f64 > k * med {
                cut = Some(i);
                break;
            }
        }
        if let Some(i) = cut {
            for &x in &c.fronts[i..] {
                seg[x as usize] = anchor;
            }
        }
    }
}

/// Splits every chain where the median front size of the `w` fronts after a
/// boundary differs from that of the `w` fronts before by more than a factor
/// `r`, strongest first, keeping every piece at least `m` fronts long. New
/// pieces get new segment ids; with `tail_to_anchor`, the piece of a tip
/// chain next to its anchor junction takes the junction's segment.
fn split_chains(b: &Bfg, seg: &mut [u32], w: usize, r: f64, m: usize, tail_to_anchor: bool) {
    let mut next = seg
        .iter()
        .copied()
        .filter(|&x| x != NONE)
        .max()
        .map_or(0, |x| x + 1);
    let med = |v: &[usize]| {
        let mut t = v.to_vec();
        t.sort_unstable();
        t[t.len() / 2].max(1) as f64
    };
    for c in chains(b) {
        let s = sizes(b, &c.fronts);
        let n = s.len();
        if n < 2 * m {
            continue;
        }
        let cuts = chain_cuts(&s, w, r, m);
        if cuts.is_empty() {
            continue;
        }
        let _ = med;
        let tip_chain = c.ends[0] == NONE && c.ends[1] != NONE;
        let mut bounds = vec![0];
        bounds.extend(&cuts);
        bounds.push(n);
        for p in 1..bounds.len() - 1 {
            let id = if tail_to_anchor && tip_chain && p == bounds.len() - 2 {
                seg[c.ends[1] as usize]
            } else {
                next += 1;
                next - 1
            };
            for &x in &c.fronts[bounds[p]..bounds[p + 1]] {
                seg[x as usize] = id;
            }
        }
    }
}

/// Per-vertex "in a tip part" of a BFG (the part holding a seed is not a tip
/// when `seed_is_body`).
fn tip_vertices(b: &Bfg, seed_is_body: bool) -> Vec<bool> {
    let s = segment(
        &Csr::from_edges(b.vertex_count(), std::iter::empty()).unwrap(),
        b,
        &SegmentOptions::default(),
    );
    let mut is_tip: Vec<bool> = s.kinds.iter().map(|&k| k == bfg::PartKind::Tip).collect();
    if seed_is_body {
        for &v in b.seeds() {
            is_tip[s.front_segment[b.owners()[v as usize] as usize] as usize] = false;
        }
    }
    s.labels
        .iter()
        .map(|&l| l != NONE && is_tip[l as usize])
        .collect()
}

/// Final BFG parts (body-merged), with final tip vertices outside the
/// primer's tip parts given to the body their tip chain is anchored at.
fn intersect(it: &Item, seed_is_body: bool, union: bool) -> Vec<u32> {
    let b = &it.a.bfg;
    let seg = body_merge(b);
    let mut anchor_seg = seg.clone();
    for c in chains(b) {
        if c.ends[0] == NONE && c.ends[1] != NONE {
            for &x in &c.fronts {
                anchor_seg[x as usize] = seg[c.ends[1] as usize];
            }
        }
    }
    let ftip = tip_vertices(b, false);
    let ptip = tip_vertices(&it.primer, seed_is_body);
    let own = b.owners();
    (0..b.vertex_count())
        .map(|v| {
            let o = own[v] as usize;
            if !ftip[v] || ptip[v] || union {
                seg[o]
            } else {
                anchor_seg[o]
            }
        })
        .collect()
}

/// Tip cut with look-ahead: the first boundary `i >= start` where the median
/// size of the `wf` fronts from `i` exceeds `k` times the median of the `wb`
/// fronts before `i`; fronts from `i` on go to the anchor's segment.
fn tip_cut2(b: &Bfg, seg: &mut [u32], k: f64, wb: usize, wf: usize, start: usize) {
    tip_cut3(b, seg, k, wb, wf, start, 0, None)
}

/// [`tip_cut2`], then the cut moved back to the smallest front among the
/// `neck` fronts before it; and with `limb_split = Some(r)`, the limb piece
/// split by [`split_chains`]' rule with ratio `r`.
#[allow(clippy::too_many_arguments)]
fn tip_cut3(
    b: &Bfg,
    seg: &mut [u32],
    k: f64,
    wb: usize,
    wf: usize,
    start: usize,
    neck: usize,
    limb_split: Option<f64>,
) {
    let mut next = seg
        .iter()
        .copied()
        .filter(|&x| x != NONE)
        .max()
        .map_or(0, |x| x + 1);
    let med = |v: &[usize]| {
        let mut t = v.to_vec();
        t.sort_unstable();
        t[t.len() / 2].max(1) as f64
    };
    for c in chains(b) {
        if c.ends[0] != NONE || c.ends[1] == NONE {
            continue;
        }
        let s = sizes(b, &c.fronts);
        let n = s.len();
        let anchor = seg[c.ends[1] as usize];
        for i in start.max(1)..n {
            let back = med(&s[i.saturating_sub(wb)..i]);
            let fwd = med(&s[i..(i + wf).min(n)]);
            if fwd > k * back {
                let mut cut = i;
                for j in i.saturating_sub(neck).max(1)..i {
                    if s[j] < s[cut] {
                        cut = j;
                    }
                }
                for &x in &c.fronts[cut..] {
                    seg[x as usize] = anchor;
                }
                if let Some(r) = limb_split {
                    let cuts = chain_cuts(&s[..cut], 4, r, 4);
                    let mut bounds = vec![0];
                    bounds.extend(&cuts);
                    bounds.push(cut);
                    for p in 1..bounds.len() - 1 {
                        for &x in &c.fronts[bounds[p]..bounds[p + 1]] {
                            seg[x as usize] = next;
                        }
                        next += 1;
                    }
                }
                break;
            }
        }
    }
}

/// Cut positions of a size profile (see [`split_chains`]), ascending.
fn chain_cuts(s: &[usize], w: usize, r: f64, m: usize) -> Vec<usize> {
    let n = s.len();
    let mut cuts: Vec<usize> = Vec::new();
    if n < 2 * m {
        return cuts;
    }
    let med = |v: &[usize]| {
        let mut t = v.to_vec();
        t.sort_unstable();
        t[t.len() / 2].max(1) as f64
    };
    let mut score = vec![0.0f64; n + 1];
    for i in m..=n - m {
        let l = med(&s[i.saturating_sub(w)..i]);
        let r_ = med(&s[i..(i + w).min(n)]);
        score[i] = (r_ / l).ln().abs();
    }
    loop {
        let mut best = None;
        for i in m..=n - m {
            if score[i] < r.ln() {
                continue;
            }
            if cuts.iter().any(|&c| c.abs_diff(i) < m) {
                continue;
            }
            if best.is_none() || best.is_some_and(|bi: usize| score[i] > score[bi]) {
                best = Some(i);
            }
        }
        match best {
            Some(i) => cuts.push(i),
            None => break,
        }
    }
    cuts.sort_unstable();
    cuts
}

/// After the library refinement: every tip segment whose tip chain part
/// (cap to cut) has at least `len` fronts is split at its middle front.
fn halve_limbs(it: &Item, o: RefineOptions, len: usize, pieces: usize) -> Vec<u32> {
    let b = &it.a.bfg;
    let r = segment(
        &it.g,
        b,
        &SegmentOptions {
            refine: Some(o),
            ..SegmentOptions::default()
        },
    );
    let mut seg = r.front_segment.clone();
    let mut next = r.segment_count() as u32;
    for c in chains(b) {
        if c.ends[0] != NONE || c.ends[1] == NONE {
            continue;
        }
        let t = seg[c.fronts[0] as usize];
        if r.kinds[t as usize] != bfg::PartKind::Tip {
            continue;
        }
        let n = c
            .fronts
            .iter()
            .take_while(|&&x| seg[x as usize] == t)
            .count();
        if n < len {
            continue;
        }
        for p in 1..pieces {
            for &x in &c.fronts[n * p / pieces..n * (p + 1) / pieces] {
                seg[x as usize] = next;
            }
            next += 1;
        }
    }
    labels_from_fronts(b, &seg)
}

/// [`split_chains`] restricted to chains without a cap.
fn split_nontip(b: &Bfg, seg: &mut [u32], w: usize, r: f64, m: usize) {
    let mut tmp = seg.to_vec();
    split_chains(b, &mut tmp, w, r, m, false);
    for c in chains(b) {
        if c.ends[0] == NONE && c.ends[1] != NONE {
            continue;
        }
        for &x in &c.fronts {
            seg[x as usize] = tmp[x as usize];
        }
    }
}

type Segmenter = Box<dyn Fn(&Item) -> Vec<u32> + Sync>;

fn lib(it: &Item, o: RefineOptions) -> Vec<u32> {
    segment(
        &it.g,
        &it.a.bfg,
        &SegmentOptions {
            refine: Some(o),
            ..SegmentOptions::default()
        },
    )
    .labels
}

fn candidates() -> Vec<(String, Segmenter)> {
    let d = RefineOptions::default();
    let mut v: Vec<(String, Segmenter)> = vec![
        ("lib_default".into(), Box::new(move |it| lib(it, d))),
        (
            "lib_s15_m2".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        split_ratio: 1.5,
                        min_fraction: 0.02,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_s16_m2".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        split_ratio: 1.6,
                        min_fraction: 0.02,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_s15".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        split_ratio: 1.5,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_m2_t06".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        min_fraction: 0.02,
                        thick_tip: 0.6,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_s16_m15".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        split_ratio: 1.6,
                        min_fraction: 0.015,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_m15".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        min_fraction: 0.015,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_split16".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        split_ratio: 1.6,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_split13".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        split_ratio: 1.3,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_min2".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        min_fraction: 0.02,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_jump14".into(),
            Box::new(move |it| lib(it, RefineOptions { tip_jump: 1.4, ..d })),
        ),
        (
            "lib_thick06".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        thick_tip: 0.6,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_thick_off".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        thick_tip: f64::INFINITY,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_thick07".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        thick_tip: 0.7,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_min5".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        min_fraction: 0.05,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_min2".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        min_fraction: 0.02,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_jump1.7".into(),
            Box::new(move |it| lib(it, RefineOptions { tip_jump: 1.7, ..d })),
        ),
        (
            "lib_jump1.3".into(),
            Box::new(move |it| lib(it, RefineOptions { tip_jump: 1.3, ..d })),
        ),
        (
            "lib_start8".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        tip_min_fronts: 8,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_start12".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        tip_min_fronts: 12,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_split2".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        split_ratio: 2.0,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_split1.3".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        split_ratio: 1.3,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_splitm6".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        split_min_fronts: 6,
                        split_window: 6,
                        ..d
                    },
                )
            }),
        ),
        (
            "lib_nosplit".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        split_ratio: f64::INFINITY,
                        ..d
                    },
                )
            }),
        ),
        (
            "halve16".into(),
            Box::new(move |it| halve_limbs(it, d, 16, 2)),
        ),
        (
            "halve20".into(),
            Box::new(move |it| halve_limbs(it, d, 20, 2)),
        ),
        (
            "halve26".into(),
            Box::new(move |it| halve_limbs(it, d, 26, 2)),
        ),
        (
            "halve20_split2".into(),
            Box::new(move |it| {
                halve_limbs(
                    it,
                    RefineOptions {
                        split_ratio: 2.0,
                        ..d
                    },
                    20,
                    2,
                )
            }),
        ),
        (
            "halve14_split2".into(),
            Box::new(move |it| {
                halve_limbs(
                    it,
                    RefineOptions {
                        split_ratio: 2.0,
                        ..d
                    },
                    14,
                    2,
                )
            }),
        ),
        (
            "lib_nocut".into(),
            Box::new(move |it| {
                lib(
                    it,
                    RefineOptions {
                        tip_jump: f64::INFINITY,
                        ..d
                    },
                )
            }),
        ),
        ("literal".into(), Box::new(|it| literal(it, false))),
        ("literal+absorb".into(), Box::new(|it| literal(it, true))),
        ("primer".into(), Box::new(|it| primer_seg(it, false))),
        ("primer+absorb".into(), Box::new(|it| primer_seg(it, true))),
        (
            "primer_body".into(),
            Box::new(|it| labels_from_fronts(&it.primer, &body_merge(&it.primer))),
        ),
        (
            "final_body".into(),
            Box::new(|it| labels_from_fronts(&it.a.bfg, &body_merge(&it.a.bfg))),
        ),
    ];
    for (k, w, st) in [(1.5, 5, 5), (2.0, 5, 5), (1.5, 10, 10)] {
        v.push((
            format!("final_body_cut{k}_{w}_{st}"),
            Box::new(move |it: &Item| {
                let b = &it.a.bfg;
                let mut seg = body_merge(b);
                tip_cut(b, &mut seg, k, w, st);
                labels_from_fronts(b, &seg)
            }),
        ));
    }
    for k in [1.5, 1.8, 2.2] {
        for start in [6, 10] {
            for split in [false, true] {
                v.push((
                    format!("cut2_{k}_{start}{}", if split { "_split" } else { "" }),
                    Box::new(move |it: &Item| {
                        let b = &it.a.bfg;
                        let mut seg = body_merge(b);
                        tip_cut2(b, &mut seg, k, 6, 3, start);
                        if split {
                            split_nontip(b, &mut seg, 4, 1.5, 4);
                        }
                        labels_from_fronts(b, &seg)
                    }),
                ));
            }
        }
    }
    for (k, start, r, post) in [
        (1.5, 10, 1.5, 0),
        (1.5, 10, 1.5, 1),
        (1.5, 10, 1.5, 2),
        (1.5, 10, 2.0, 1),
        (1.5, 12, 1.5, 1),
        (1.6, 8, 1.5, 1),
        (1.4, 12, 1.5, 1),
        (1.5, 10, 1.3, 1),
    ] {
        v.push((
            format!("best_{k}_{start}_{r}_p{post}"),
            Box::new(move |it: &Item| {
                let b = &it.a.bfg;
                let mut seg = body_merge(b);
                tip_cut2(b, &mut seg, k, 6, 3, start);
                split_nontip(b, &mut seg, 4, r, 4);
                let mut l = labels_from_fronts(b, &seg);
                if post >= 1 {
                    merge_small(&it.edge, &mut l, it.mesh.face_count() / 100);
                }
                if post >= 2 {
                    smooth(&it.edge, &mut l, 3);
                }
                l
            }),
        ));
    }
    for (neck, ls, mp) in [
        (0, None, 1),
        (0, None, 3),
        (0, None, 5),
        (4, None, 1),
        (8, None, 1),
        (0, Some(1.5), 1),
        (0, Some(2.0), 1),
        (4, Some(1.5), 3),
    ] {
        v.push((
            format!("v3_n{neck}_ls{ls:?}_m{mp}"),
            Box::new(move |it: &Item| {
                let b = &it.a.bfg;
                let mut seg = body_merge(b);
                tip_cut3(b, &mut seg, 1.5, 6, 3, 10, neck, ls);
                split_nontip(b, &mut seg, 4, 1.5, 4);
                let mut l = labels_from_fronts(b, &seg);
                merge_small(&it.edge, &mut l, it.mesh.face_count() * mp / 100);
                l
            }),
        ));
    }
    for (start, split, min, sm) in [
        (12, 1.4, 0.5, 2usize),
        (12, 1.4, 0.5, 6),
        (12, 1.4, 0.55, 0),
        (11, 1.4, 0.5, 0),
    ] {
        {
            {
                v.push((
                    format!("g_{start}_{split}_{min}_s{sm}"),
                    Box::new(move |it: &Item| {
                        let mut l = lib(
                            it,
                            RefineOptions {
                                tip_min_fronts: start,
                                split_ratio: split,
                                thick_tip: min,
                                ..d
                            },
                        );
                        smooth(&it.edge, &mut l, sm);
                        l
                    }),
                ));
            }
        }
    }
    v.push((
        "intersect".into(),
        Box::new(|it| intersect(it, false, false)),
    ));
    v.push((
        "intersect_seed".into(),
        Box::new(|it| intersect(it, true, false)),
    ));
    v.push((
        "primer_bodyseed".into(),
        Box::new(|it| labels_from_fronts(&it.primer, &body_merge_opt(&it.primer, true))),
    ));
    for (w, r, m) in [
        (4, 1.5, 4),
        (4, 2.0, 4),
        (6, 1.5, 6),
        (6, 2.0, 6),
        (3, 1.6, 3),
    ] {
        for (base, tail) in [("literal", false), ("body", false), ("body", true)] {
            v.push((
                format!(
                    "split_{base}{}_{w}_{r}_{m}",
                    if tail { "_tail" } else { "" }
                ),
                Box::new(move |it: &Item| {
                    let b = &it.a.bfg;
                    let mut seg = if base == "literal" {
                        segment(&it.g, b, &SegmentOptions::default()).front_segment
                    } else {
                        body_merge(b)
                    };
                    split_chains(b, &mut seg, w, r, m, tail);
                    labels_from_fronts(b, &seg)
                }),
            ));
        }
    }
    v.push((
        "primer_body+merge1%+smooth".into(),
        Box::new(|it| {
            let mut l = labels_from_fronts(&it.primer, &body_merge(&it.primer));
            merge_small(&it.edge, &mut l, it.mesh.face_count() / 100);
            smooth(&it.edge, &mut l, 3);
            l
        }),
    ));
    v
}

/// Median and mean wall time of `analyse` (graph, AutoBFG, refined
/// segmentation, skeleton; reading excluded) per mesh, one mesh at a time.
fn time_analysis(root: &Path, meshes: &[(u32, String)]) {
    use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
    for kind in [DualKind::Fan, DualKind::Vertex] {
        for refine in [None, Some(RefineOptions::default())] {
            let opts = AnalyseOptions {
                domain: Domain::Faces(kind),
                segment: SegmentOptions {
                    refine,
                    ..SegmentOptions::default()
                },
                ..AnalyseOptions::default()
            };
            let mut t: Vec<f64> = meshes
                .iter()
                .map(|(id, _)| {
                    let mesh = read_mesh(
                        &root.join("off").join(format!("{id}.off")),
                        &ReadOptions::default(),
                    )
                    .unwrap();
                    let mut best = f64::INFINITY;
                    for _ in 0..3 {
                        best = best.min(analyse(&mesh, &opts).seconds);
                    }
                    best
                })
                .collect();
            t.sort_by(f64::total_cmp);
            println!(
                "{} refine={}: median {:.2} ms, mean {:.2} ms, max {:.2} ms (best of 3 per mesh)",
                kind.name(),
                refine.is_some(),
                t[t.len() / 2] * 1e3,
                t.iter().sum::<f64>() / t.len() as f64 * 1e3,
                t[t.len() - 1] * 1e3
            );
        }
    }
}

fn row(s: &Scores) -> String {
    let cd = s.cd.map_or("  undef".to_string(), |c| format!("{c:7.3}"));
    format!(
        "{cd} {:7.3} {:7.3} {:7.3} {:7.3} {:7.3} {:7.3}",
        s.hd, s.rm, s.rf, s.ri, s.gce, s.lce
    )
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut limit = usize::MAX;
    let mut only: Option<Vec<String>> = None;
    let mut per_class = false;
    let mut dump_id = None;
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--limit" => {
                limit = args[i + 1].parse().unwrap();
                i += 1;
            }
            "--only" => {
                only = Some(args[i + 1].split(',').map(String::from).collect());
                i += 1;
            }
            "--classes" => per_class = true,
            "--time" => {}
            "--dump" => {
                dump_id = Some(args[i + 1].parse::<u32>().unwrap());
                i += 1;
            }
            a => panic!("unknown argument {a}"),
        }
        i += 1;
    }
    let root = PathBuf::from(
        std::env::var("BFG_PSB").unwrap_or_else(|_| "/work/shared/data/psb".to_string()),
    );
    let classes = std::fs::read_to_string(root.join("classes.csv")).expect("classes.csv");
    let mut meshes: Vec<(u32, String)> = classes
        .lines()
        .skip(1)
        .filter_map(|l| {
            let (id, class) = l.split_once(',')?;
            Some((id.trim().parse().ok()?, class.trim().to_string()))
        })
        .collect();
    if args.iter().any(|a| a == "--time") {
        time_analysis(&root, &meshes);
        return;
    }
    if let Some(id) = dump_id {
        let (_, class) = meshes.iter().find(|m| m.0 == id).unwrap().clone();
        dump(&load(&root, id, &class));
        return;
    }
    {
        let mut count: Vec<(String, usize)> = Vec::new();
        meshes.retain(|(_, c)| {
            let e = match count.iter_mut().find(|x| x.0 == *c) {
                Some(e) => e,
                None => {
                    count.push((c.clone(), 0));
                    count.last_mut().unwrap()
                }
            };
            e.1 += 1;
            e.1 <= limit
        });
    }
    let t = Instant::now();
    let items: Vec<Item> = meshes
        .par_iter()
        .map(|(id, class)| load(&root, *id, class))
        .collect();
    eprintln!("loaded {} meshes in {:.1?}", items.len(), t.elapsed());
    println!(
        "{:<34} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7} {:>6}",
        "candidate", "CD", "HD", "Rm", "Rf", "1-RI", "GCE", "LCE", "segs"
    );
    for (name, f) in candidates() {
        if let Some(o) = &only {
            if !o.iter().any(|x| name.contains(x.as_str())) {
                continue;
            }
        }
        let res: Vec<(String, Scores, usize)> = items
            .par_iter()
            .map(|it| {
                let mut l = f(it);
                if l.len() != it.mesh.face_count() {
                    l = bfg_mesh::write::face_labels_from_vertex_labels(&it.mesh, &l);
                }
                let k = compact(&mut l);
                (it.class.clone(), it.ev.evaluate(&l, &it.humans), k)
            })
            .collect();
        let per: Vec<(&str, Scores)> = res.iter().map(|r| (r.0.as_str(), r.1)).collect();
        let agg = aggregate(&per);
        let segs = res.iter().map(|r| r.2).sum::<usize>() as f64 / res.len() as f64;
        println!("{:<34} {} {:6.1}", name, row(&agg.all), segs);
        if per_class {
            for c in &agg.classes {
                println!("    {:<30} {}", c.class, row(&c.scores));
            }
        }
        let _ = (&items[0].id, &items[0].pos);
    }
}
