//! Distillation (the dissertation's Algorithm 2; docs/algorithms.md#distillation): trimming short cap
//! segments into the junctions that anchor them.
//!
//! Works on the front graph only (never on positions, never on the graph's
//! edges): O(F + E_bfg) per round plus one O(V) pass at the end that moves
//! trimmed fronts' vertices to their anchors.

use crate::bfg::{Bfg, BfgParts};
use crate::graph::NONE;

/// One round of distillation in one group (a graph component for the
/// per-component drivers, else the whole BFG).
#[derive(Clone, Debug, PartialEq)]
pub struct RoundTrace {
    /// 0 for the hair round, then 1, 2, …
    pub round: u32,
    /// The group (component) the round ran in.
    pub group: u32,
    /// Lengths (front counts) of the cap segments present at the round's
    /// start, in order of their cap's front id.
    pub lengths: Vec<u32>,
    /// Whether each of those was trimmed.
    pub trimmed: Vec<bool>,
    /// The threshold: the population standard deviation of `lengths`,
    /// `τ × depth` under [`DistillRule::Relative`], `min(σ, τ × depth)`
    /// under [`DistillRule::SigmaDepth`] (for round 0, 1.5, since round 0
    /// trims exactly the segments of length 1).
    pub sigma: f64,
}

/// The result of [`Bfg::distill`].
#[derive(Clone, Debug, PartialEq)]
pub struct Distilled {
    /// The distilled BFG, fronts renumbered compactly in their old order.
    pub bfg: Bfg,
    /// Rounds of step 2 of Algorithm 2, including the final one that trims
    /// nothing: the maximum over groups (≥ 1).
    pub rounds: u32,
    /// Rounds per group.
    pub group_rounds: Vec<u32>,
    /// Number of fronts trimmed.
    pub trimmed_fronts: usize,
    /// Every round, in order.
    pub trace: Vec<RoundTrace>,
}

impl Bfg {
    /// Distils the BFG (Algorithm 2): round 0 trims every cap segment of
    /// length 1 at once; then each round trims, at once, every cap segment
    /// shorter than the population standard deviation of the cap segment
    /// lengths, until a round trims nothing.
    ///
    /// A BFG built by the per-component drivers ([`crate::auto_bfg`],
    /// [`crate::topo_bfg`]) is distilled per graph component (each its own σ
    /// and round count); a BFG built by [`Bfg::new`] is one group, as in the
    /// dissertation. A BFG without junctions comes back unchanged.
    /// Distillation never reads positions and never removes a loop.
    ///
    /// Cost: O(rounds · (F + E_bfg) + V).
    ///
    /// ```
    /// // A star: centre 0 with arms of 3, 3, 3 and 1 vertices, seeded at the
    /// // centre. The centre is a junction; the one-vertex arm is a hair,
    /// // trimmed in round 0; the three equal arms then have σ = 0 and stay.
    /// let mut e = vec![];
    /// let mut next = 1;
    /// for len in [3, 3, 3, 1] {
    ///     let mut prev = 0;
    ///     for _ in 0..len { e.push((prev, next)); prev = next; next += 1; }
    /// }
    /// let g = bfg::Csr::from_edges(next, e).unwrap();
    /// let b = bfg::Bfg::new(&g, &[0]).unwrap();
    /// assert_eq!(b.kind_counts(), [0, 4, 6, 1]); // [lone, cap, pipe, junction]
    /// let d = b.distill();
    /// assert_eq!(d.rounds, 1);
    /// assert_eq!(d.bfg.front_count(), 10);
    /// assert_eq!(d.bfg.absorbed(0), &[10]); // the hair went to the centre
    /// ```
    pub fn distill(&self) -> Distilled {
        self.clone().into_distilled()
    }

    /// [`Bfg::distill`], consuming the BFG (no copy of its vertex arrays).
    pub fn into_distilled(self) -> Distilled {
        distill(self, DistillRule::Sigma)
    }

    /// Distillation with a chosen threshold ([`DistillRule`]);
    /// `DistillRule::Sigma` is [`Bfg::into_distilled`]. Round 0 (the hairs)
    /// is the same for every rule. Cost as [`Bfg::distill`].
    ///
    /// ```
    /// // The star of `distill`, arms 3, 3, 2 and 1: σ keeps the arm of 2
    /// // (σ of [3, 3, 2] is 0.47); the relative rule with τ = 0.7 trims
    /// // every segment shorter than 0.7 × depth 3 = 2.1 fronts.
    /// let mut e = vec![];
    /// let mut next = 1;
    /// for len in [3, 3, 2, 1] {
    ///     let mut prev = 0;
    ///     for _ in 0..len { e.push((prev, next)); prev = next; next += 1; }
    /// }
    /// let g = bfg::Csr::from_edges(next, e).unwrap();
    /// let b = bfg::Bfg::new(&g, &[0]).unwrap();
    /// assert_eq!(b.clone().into_distilled().bfg.kind_counts()[1], 3);
    /// let d = b.into_distilled_with(bfg::DistillRule::Relative(0.7));
    /// // The arm of 2 is gone: the centre is a pipe between two arms of 3.
    /// assert_eq!(d.bfg.kind_counts(), [0, 2, 5, 0]);
    /// ```
    pub fn into_distilled_with(self, rule: DistillRule) -> Distilled {
        distill(self, rule)
    }
}

/// The threshold of distillation's rounds after round 0
/// (docs/segmentation.md#resolution-stable-seeding).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum DistillRule {
    /// SPEC §3: a cap segment shorter than the population standard
    /// deviation of the group's cap segment lengths is trimmed.
    #[default]
    Sigma,
    /// Beyond the SPEC, scale-free: a cap segment shorter than `τ ×` the
    /// group's depth (its deepest front level) is trimmed. A finer mesh
    /// stretches every segment and the depth alike.
    Relative(f64),
    /// Beyond the SPEC (decision D87, docs/skeleton.md#part-consistency):
    /// σ as in SPEC §3, but never more than `τ ×` the group's depth — the
    /// threshold is `min(σ, τ · depth)`. A cap segment longer than that
    /// share of the shape's depth is a part however spread the other
    /// segments' lengths are: σ alone is a spread, and one or two long
    /// segments among short ones raise it above every limb (a teddy whose
    /// 48-front segments trim all four 9–13-front limbs). Scale-free like
    /// σ and the depth, and like σ it never reads positions. From the same
    /// state a round trims a subset of what a σ round would, so it never
    /// trims the longest cap segment either; `τ = ∞` is σ. Measured and
    /// not adopted: it raises J±1 on one half of the benchmark only and
    /// costs Table 6.1 and R±1.
    ///
    /// ```
    /// // A star seeded at its centre, arms of 12, 12, 3 and 3 vertices:
    /// // σ of the lengths is 4.5 and trims both short arms; capped at
    /// // 0.2 × depth 12 = 2.4 it keeps them, and the centre stays a junction.
    /// let mut e = vec![];
    /// let mut next = 1;
    /// for len in [12, 12, 3, 3] {
    ///     let mut prev = 0;
    ///     for _ in 0..len { e.push((prev, next)); prev = next; next += 1; }
    /// }
    /// let b = bfg::Bfg::new(&bfg::Csr::from_edges(next, e).unwrap(), &[0]).unwrap();
    /// let sigma = b.distill();
    /// assert_eq!(sigma.bfg.kind_counts()[3], 0);
    /// let capped = b.into_distilled_with(bfg::DistillRule::SigmaDepth(0.2));
    /// assert_eq!(capped.bfg.kind_counts(), [0, 4, 26, 1]);
    /// ```
    SigmaDepth(f64),
}

impl DistillRule {
    /// `sigma`, `relative:τ` or `sigma-depth:τ`.
    pub fn name(self) -> String {
        match self {
            DistillRule::Sigma => "sigma".into(),
            DistillRule::Relative(t) => format!("relative:{t}"),
            DistillRule::SigmaDepth(t) => format!("sigma-depth:{t}"),
        }
    }
}

impl std::str::FromStr for DistillRule {
    type Err = String;
    /// Parses [`DistillRule::name`]'s forms; `τ` a finite number ≥ 0.
    ///
    /// ```
    /// use bfg::DistillRule;
    /// assert_eq!("relative:0.1".parse(), Ok(DistillRule::Relative(0.1)));
    /// assert!("relative".parse::<DistillRule>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, String> {
        match parse_rule(s, &["relative", "sigma-depth"]) {
            Some((None, _)) => Ok(DistillRule::Sigma),
            Some((Some(0), t)) => Ok(DistillRule::Relative(t)),
            Some((Some(_), t)) => Ok(DistillRule::SigmaDepth(t)),
            None => Err(format!(
                "unknown distillation rule {s:?} (expected sigma, relative:T or sigma-depth:T with T a number >= 0)"
            )),
        }
    }
}

/// Reads the `sigma` | `name:τ` form shared by [`DistillRule`] and
/// `CapRule`: `Some((None, 0.0))` for `sigma`, `Some((Some(i), τ))` for
/// `names[i]:τ` with `τ` a finite number ≥ 0, `None` for anything else.
pub(crate) fn parse_rule(s: &str, names: &[&str]) -> Option<(Option<usize>, f64)> {
    if s == "sigma" {
        return Some((None, 0.0));
    }
    let (k, t) = s.split_once(':')?;
    let t: f64 = t.parse().ok()?;
    let i = names.iter().position(|n| *n == k)?;
    (t.is_finite() && t >= 0.0).then_some((Some(i), t))
}

struct State {
    alive: Vec<bool>,
    deg: Vec<u32>,
    /// Adjacency with edge ids: (neighbour, edge).
    adj_offsets: Vec<usize>,
    adj: Vec<(u32, u32)>,
    edge_alive: Vec<bool>,
    /// Anchor a trimmed front gave its vertices to.
    parent: Vec<u32>,
    group: Vec<u32>,
}

/// Cap segments found at a round's start: fronts listed flat.
struct Segments {
    offsets: Vec<usize>,
    fronts: Vec<u32>,
    anchor: Vec<u32>,
    group: Vec<u32>,
}

impl State {
    fn new(bfg: &Bfg) -> State {
        let f = bfg.front_count();
        let edges = bfg.edges();
        let mut offsets = vec![0usize; f + 1];
        for &[a, b] in edges {
            offsets[a as usize + 1] += 1;
            offsets[b as usize + 1] += 1;
        }
        for i in 0..f {
            offsets[i + 1] += offsets[i];
        }
        let mut cursor = offsets.clone();
        let mut adj = vec![(0u32, 0u32); offsets[f]];
        for (e, &[a, b]) in edges.iter().enumerate() {
            adj[cursor[a as usize]] = (b, e as u32);
            cursor[a as usize] += 1;
            adj[cursor[b as usize]] = (a, e as u32);
            cursor[b as usize] += 1;
        }
        State {
            alive: vec![true; f],
            deg: (0..f).map(|i| bfg.degree(i) as u32).collect(),
            adj_offsets: offsets,
            adj,
            edge_alive: vec![true; edges.len()],
            parent: vec![NONE; f],
            group: bfg.front_groups().to_vec(),
        }
    }

    /// The alive neighbour of `f` other than `not` (for fronts of degree ≤ 2).
    fn other_neighbor(&self, f: u32, not: u32) -> u32 {
        let r = self.adj_offsets[f as usize]..self.adj_offsets[f as usize + 1];
        for &(w, e) in &self.adj[r] {
            if self.edge_alive[e as usize] && w != not {
                return w;
            }
        }
        NONE
    }

    /// Every cap segment: from each cap, walk pipes until a junction.
    fn cap_segments(&self) -> Segments {
        let mut s = Segments {
            offsets: vec![0],
            fronts: Vec::new(),
            anchor: Vec::new(),
            group: Vec::new(),
        };
        for c in 0..self.alive.len() as u32 {
            if !self.alive[c as usize] || self.deg[c as usize] != 1 {
                continue;
            }
            let start = s.fronts.len();
            let mut prev = NONE;
            let mut cur = c;
            let anchor = loop {
                s.fronts.push(cur);
                let next = self.other_neighbor(cur, prev);
                let d = self.deg[next as usize];
                if d > 2 {
                    break Some(next);
                }
                if d == 1 {
                    break None; // a path between two caps: no junction
                }
                prev = cur;
                cur = next;
            };
            match anchor {
                Some(a) => {
                    s.offsets.push(s.fronts.len());
                    s.anchor.push(a);
                    s.group.push(self.group[c as usize]);
                }
                None => s.fronts.truncate(start),
            }
        }
        s
    }

    fn trim(&mut self, fronts: &[u32], anchor: u32) {
        for &f in fronts {
            self.alive[f as usize] = false;
            self.parent[f as usize] = anchor;
            let r = self.adj_offsets[f as usize]..self.adj_offsets[f as usize + 1];
            for i in r {
                let (w, e) = self.adj[i];
                if self.edge_alive[e as usize] {
                    self.edge_alive[e as usize] = false;
                    self.deg[w as usize] -= 1;
                    self.deg[f as usize] -= 1;
                }
            }
        }
    }
}

fn distill(bfg: Bfg, rule: DistillRule) -> Distilled {
    let groups = bfg.group_count().max(1) as usize;
    let mut depth = vec![0.0f64; groups];
    if let DistillRule::Relative(_) | DistillRule::SigmaDepth(_) = rule {
        for f in 0..bfg.front_count() {
            let g = bfg.front_group(f) as usize;
            depth[g] = depth[g].max(bfg.front_level(f) as f64);
        }
    }
    let mut st = State::new(&bfg);
    let mut trace = Vec::new();
    let mut trimmed_fronts = 0;

    // Round 0: every hair at once.
    let segs = st.cap_segments();
    let mut per_group: Vec<RoundTrace> = (0..groups as u32)
        .map(|g| RoundTrace {
            round: 0,
            group: g,
            lengths: Vec::new(),
            trimmed: Vec::new(),
            sigma: 1.5,
        })
        .collect();
    for i in 0..segs.anchor.len() {
        let fronts = &segs.fronts[segs.offsets[i]..segs.offsets[i + 1]];
        let t = &mut per_group[segs.group[i] as usize];
        t.lengths.push(fronts.len() as u32);
        let cut = fronts.len() == 1;
        t.trimmed.push(cut);
        if cut {
            st.trim(fronts, segs.anchor[i]);
            trimmed_fronts += 1;
        }
    }
    trace.extend(per_group.into_iter().filter(|t| !t.lengths.is_empty()));

    // σ rounds, per group, until a round trims nothing in each group.
    let mut done = vec![false; groups];
    let mut rounds = vec![0u32; groups];
    let mut round = 0;
    while done.iter().any(|d| !d) {
        round += 1;
        let segs = st.cap_segments();
        let mut lengths: Vec<Vec<u32>> = vec![Vec::new(); groups];
        for i in 0..segs.anchor.len() {
            lengths[segs.group[i] as usize].push((segs.offsets[i + 1] - segs.offsets[i]) as u32);
        }
        let sigma: Vec<f64> = match rule {
            DistillRule::Sigma => lengths.iter().map(|x| population_sd(x)).collect(),
            DistillRule::Relative(t) => depth.iter().map(|d| t * d).collect(),
            DistillRule::SigmaDepth(t) => lengths
                .iter()
                .zip(&depth)
                .map(|(x, d)| population_sd(x).min(t * d))
                .collect(),
        };
        let mut trimmed: Vec<Vec<bool>> = lengths.iter().map(|x| vec![false; x.len()]).collect();
        let mut idx = vec![0usize; groups];
        let mut any = vec![false; groups];
        for i in 0..segs.anchor.len() {
            let g = segs.group[i] as usize;
            let k = idx[g];
            idx[g] += 1;
            if done[g] {
                continue;
            }
            let fronts = &segs.fronts[segs.offsets[i]..segs.offsets[i + 1]];
            if (fronts.len() as f64) < sigma[g] {
                st.trim(fronts, segs.anchor[i]);
                trimmed_fronts += fronts.len();
                trimmed[g][k] = true;
                any[g] = true;
            }
        }
        for g in 0..groups {
            if done[g] {
                continue;
            }
            rounds[g] += 1;
            if !lengths[g].is_empty() {
                trace.push(RoundTrace {
                    round,
                    group: g as u32,
                    lengths: std::mem::take(&mut lengths[g]),
                    trimmed: std::mem::take(&mut trimmed[g]),
                    sigma: sigma[g],
                });
            }
            if !any[g] {
                done[g] = true;
            }
        }
    }

    let bfg = compact(bfg, &mut st);
    Distilled {
        bfg,
        rounds: rounds.iter().copied().max().unwrap_or(1),
        group_rounds: rounds,
        trimmed_fronts,
        trace,
    }
}

/// Population standard deviation (0 for an empty list).
fn population_sd(x: &[u32]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    let n = x.len() as f64;
    let mean = x.iter().map(|&v| v as f64).sum::<f64>() / n;
    let var = x
        .iter()
        .map(|&v| {
            let d = v as f64 - mean;
            d * d
        })
        .sum::<f64>()
        / n;
    var.sqrt()
}

/// Removes trimmed fronts, moving their vertices (core and absorbed) to the
/// alive front that finally holds them, and renumbers compactly.
fn compact(bfg: Bfg, st: &mut State) -> Bfg {
    let f = st.alive.len();
    // Resolve each dead front to its alive root (anchors may have been
    // trimmed in a later round), with path compression.
    let mut root = vec![NONE; f];
    for x in 0..f {
        let mut r = x;
        while !st.alive[r] {
            r = st.parent[r] as usize;
        }
        let mut y = x;
        while !st.alive[y] {
            let p = st.parent[y] as usize;
            st.parent[y] = r as u32;
            y = p;
        }
        root[x] = r as u32;
    }
    let mut new_id = vec![NONE; f];
    let mut next = 0u32;
    for x in 0..f {
        if st.alive[x] {
            new_id[x] = next;
            next += 1;
        }
    }
    let nf = next as usize;
    let p = bfg.into_parts();

    // New owner of every vertex.
    let mut owner = p.owner;
    for o in owner.iter_mut() {
        if *o != NONE {
            *o = new_id[root[*o as usize] as usize];
        }
    }
    // Absorbed lists (before the core lists are compacted): counting sort,
    // by alive root, of every front's own absorbed vertices and of the dead
    // fronts' core vertices, in old front order.
    let abs_len = |x: usize| p.absorbed_offsets[x + 1] - p.absorbed_offsets[x];
    let core_len = |x: usize| p.core_offsets[x + 1] - p.core_offsets[x];
    let mut abs_offsets = vec![0usize; nf + 1];
    for x in 0..f {
        let nid = new_id[root[x] as usize] as usize;
        abs_offsets[nid + 1] += abs_len(x) + if st.alive[x] { 0 } else { core_len(x) };
    }
    for i in 0..nf {
        abs_offsets[i + 1] += abs_offsets[i];
    }
    let mut cursor = abs_offsets.clone();
    let mut absorbed = vec![0u32; abs_offsets[nf]];
    for x in 0..f {
        let nid = new_id[root[x] as usize] as usize;
        let own = &p.absorbed[p.absorbed_offsets[x]..p.absorbed_offsets[x + 1]];
        absorbed[cursor[nid]..cursor[nid] + own.len()].copy_from_slice(own);
        cursor[nid] += own.len();
        if !st.alive[x] {
            let c = &p.core[p.core_offsets[x]..p.core_offsets[x + 1]];
            absorbed[cursor[nid]..cursor[nid] + c.len()].copy_from_slice(c);
            cursor[nid] += c.len();
        }
    }
    drop(cursor);
    // Core lists of the alive fronts, compacted in place.
    let mut core_offsets = Vec::with_capacity(nf + 1);
    core_offsets.push(0);
    let mut core = p.core;
    let mut w = 0;
    for x in 0..f {
        if st.alive[x] {
            let r = p.core_offsets[x]..p.core_offsets[x + 1];
            let len = r.len();
            core.copy_within(r, w);
            w += len;
            core_offsets.push(w);
        }
    }
    let edges: Vec<[u32; 2]> = p
        .edges
        .iter()
        .enumerate()
        .filter(|(e, _)| st.edge_alive[*e])
        .map(|(_, &[a, b])| [new_id[a as usize], new_id[b as usize]])
        .collect();
    core.truncate(w);
    let front_level = (0..f)
        .filter(|&x| st.alive[x])
        .map(|x| p.front_level[x])
        .collect();
    let front_group = (0..f)
        .filter(|&x| st.alive[x])
        .map(|x| p.front_group[x])
        .collect();
    Bfg::from_parts(BfgParts {
        seeds: p.seeds,
        level: p.level,
        owner,
        front_level,
        front_group,
        group_count: p.group_count,
        core_offsets,
        core,
        absorbed_offsets: abs_offsets,
        absorbed,
        edges,
        unreached: p.unreached,
        band_width: p.band_width,
    })
}
