//! Naive reference implementations of the BFG and its distillation (docs/algorithms.md), written for clarity
//! with sets and maps, never for speed: the fast ones are checked against
//! these.

use std::collections::{BTreeMap, BTreeSet};

/// A front of the reference BFG.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RefFront {
    pub level: u32,
    /// Core vertices, sorted.
    pub core: Vec<u32>,
    /// vert(f) = core ∪ absorbed, sorted.
    pub vert: Vec<u32>,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RefBfg {
    pub fronts: Vec<RefFront>,
    pub edges: BTreeSet<(u32, u32)>,
}

pub fn adjacency(n: usize, edges: &[(usize, usize)]) -> Vec<BTreeSet<usize>> {
    let mut adj = vec![BTreeSet::new(); n];
    for &(u, v) in edges {
        if u != v {
            adj[u].insert(v);
            adj[v].insert(u);
        }
    }
    adj
}

/// Algorithm 1 by per-level set operations and per-level component search.
pub fn reference_bfg(adj: &[BTreeSet<usize>], seeds: &[usize]) -> RefBfg {
    let mut visited: BTreeSet<usize> = seeds.iter().copied().collect();
    let mut level: BTreeSet<usize> = visited.clone();
    let mut levels = Vec::new();
    while !level.is_empty() {
        levels.push(level.clone());
        let mut next = BTreeSet::new();
        for &u in &level {
            for &w in &adj[u] {
                if !visited.contains(&w) {
                    next.insert(w);
                }
            }
        }
        visited.extend(next.iter().copied());
        level = next;
    }
    reference_fronts(adj, &levels)
}

/// The fronts and front edges of given level sets (`levels[i]` = the
/// vertices at level `i`): components of each level's induced subgraph,
/// numbered by level and then by smallest vertex; an edge between fronts
/// of consecutive levels wherever a graph edge joins them.
pub fn reference_fronts(adj: &[BTreeSet<usize>], levels: &[BTreeSet<usize>]) -> RefBfg {
    let mut fronts = Vec::new();
    let mut front_of: BTreeMap<usize, u32> = BTreeMap::new();
    for (i, l) in levels.iter().enumerate() {
        let mut left = l.clone();
        // Components of the induced subgraph, by smallest vertex first.
        while let Some(&s) = left.iter().next() {
            let mut comp = BTreeSet::new();
            let mut todo = vec![s];
            left.remove(&s);
            while let Some(x) = todo.pop() {
                comp.insert(x);
                for &y in &adj[x] {
                    if left.remove(&y) {
                        todo.push(y);
                    }
                }
            }
            let id = fronts.len() as u32;
            for &v in &comp {
                front_of.insert(v, id);
            }
            let core: Vec<u32> = comp.iter().map(|&v| v as u32).collect();
            fronts.push(RefFront {
                level: i as u32,
                vert: core.clone(),
                core,
            });
        }
    }
    let mut edges = BTreeSet::new();
    for (u, nb) in adj.iter().enumerate() {
        for &w in nb {
            if let (Some(&a), Some(&b)) = (front_of.get(&u), front_of.get(&w)) {
                if fronts[a as usize].level + 1 == fronts[b as usize].level {
                    edges.insert((a, b));
                }
            }
        }
    }
    RefBfg { fronts, edges }
}

/// Geodesic levels (D89) by their definition: Bellman–Ford distances `d`
/// from `seeds` over Euclidean edge lengths and two-hop chords, bands `⌊d / h⌋` (at most `n`)
/// of width `h = max d / k`, and the level of `v` the least
/// `band(u) + hops(u, v)` over all vertices `u` (a BFS from each) — as
/// level sets for [`reference_fronts`].
pub fn reference_geodesic_levels(
    adj: &[BTreeSet<usize>],
    pos: &[[f64; 3]],
    seeds: &[u32],
    k: f64,
) -> Vec<BTreeSet<usize>> {
    let n = adj.len();
    let len = |a: [f64; 3], b: [f64; 3]| {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    };
    let mut d = vec![f64::INFINITY; n];
    for &s in seeds {
        d[s as usize] = 0.0;
    }
    // Edges and the chords to every neighbour of a neighbour (D89).
    for _ in 0..n {
        for u in 0..n {
            for &w in &adj[u] {
                let two: Vec<usize> = adj[w].iter().copied().filter(|&x| x != u).collect();
                for x in std::iter::once(w).chain(two) {
                    let y = d[u] + len(pos[u], pos[x]);
                    if y < d[x] {
                        d[x] = y;
                    }
                }
            }
        }
    }
    let far = d
        .iter()
        .filter(|x| x.is_finite())
        .fold(0.0f64, |a, &x| a.max(x));
    let h = far / k;
    let band = |x: f64| -> Option<usize> {
        x.is_finite().then(|| {
            if h > 0.0 && h.is_finite() {
                ((x / h).floor() as usize).min(n)
            } else {
                0
            }
        })
    };
    let mut level: Vec<Option<usize>> = vec![None; n];
    for u in 0..n {
        let Some(b) = band(d[u]) else { continue };
        // BFS from u.
        let mut hops = vec![usize::MAX; n];
        hops[u] = 0;
        let mut queue = std::collections::VecDeque::from([u]);
        while let Some(x) = queue.pop_front() {
            for &y in &adj[x] {
                if hops[y] == usize::MAX {
                    hops[y] = hops[x] + 1;
                    queue.push_back(y);
                }
            }
        }
        for v in 0..n {
            if hops[v] != usize::MAX {
                let l = b + hops[v];
                level[v] = Some(level[v].map_or(l, |m| m.min(l)));
            }
        }
    }
    let top = level.iter().flatten().max().copied().map_or(0, |m| m + 1);
    let mut sets = vec![BTreeSet::new(); top];
    for (v, l) in level.iter().enumerate() {
        if let Some(l) = l {
            sets[*l].insert(v);
        }
    }
    sets
}

/// Algorithm 2 on the reference BFG, literally: recompute everything from
/// the current adjacency each round. Groups (σ per group) are given per front.
/// Returns the distilled BFG (fronts renumbered in old order) and the rounds.
pub fn reference_distill(b: &RefBfg, group: &[u32]) -> (RefBfg, u32) {
    let mut adj: BTreeMap<u32, BTreeSet<u32>> = BTreeMap::new();
    for f in 0..b.fronts.len() as u32 {
        adj.insert(f, BTreeSet::new());
    }
    for &(a, c) in &b.edges {
        adj.get_mut(&a).unwrap().insert(c);
        adj.get_mut(&c).unwrap().insert(a);
    }
    let mut vert: BTreeMap<u32, BTreeSet<u32>> = (0..b.fronts.len() as u32)
        .map(|f| (f, b.fronts[f as usize].vert.iter().copied().collect()))
        .collect();

    // Cap segments: (fronts, anchor).
    let cap_segments = |adj: &BTreeMap<u32, BTreeSet<u32>>| {
        let mut out = Vec::new();
        for (&c, nb) in adj {
            if nb.len() != 1 {
                continue;
            }
            let mut path = vec![c];
            let mut prev = None;
            let mut cur = c;
            loop {
                let next = *adj[&cur].iter().find(|&&x| Some(x) != prev).unwrap();
                let d = adj[&next].len();
                if d > 2 {
                    out.push((path, next));
                    break;
                }
                if d == 1 {
                    break;
                }
                path.push(next);
                prev = Some(cur);
                cur = next;
            }
        }
        out
    };
    let trim = |adj: &mut BTreeMap<u32, BTreeSet<u32>>,
                vert: &mut BTreeMap<u32, BTreeSet<u32>>,
                path: &[u32],
                anchor: u32| {
        for &f in path {
            let nb = adj.remove(&f).unwrap();
            for x in nb {
                if let Some(s) = adj.get_mut(&x) {
                    s.remove(&f);
                }
            }
            let vs = vert.remove(&f).unwrap();
            vert.get_mut(&anchor).unwrap().extend(vs);
        }
    };

    for (path, anchor) in cap_segments(&adj) {
        if path.len() == 1 {
            trim(&mut adj, &mut vert, &path, anchor);
        }
    }
    let groups = group.iter().copied().max().map_or(1, |g| g + 1) as usize;
    let mut done = vec![false; groups];
    let mut rounds = vec![0u32; groups];
    while done.iter().any(|d| !d) {
        let segs = cap_segments(&adj);
        let mut lens: Vec<Vec<f64>> = vec![Vec::new(); groups];
        for (p, _) in &segs {
            lens[group[p[0] as usize] as usize].push(p.len() as f64);
        }
        let sigma: Vec<f64> = lens
            .iter()
            .map(|x| {
                if x.is_empty() {
                    0.0
                } else {
                    let m = x.iter().sum::<f64>() / x.len() as f64;
                    (x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / x.len() as f64).sqrt()
                }
            })
            .collect();
        let mut any = vec![false; groups];
        for (p, a) in segs {
            let g = group[p[0] as usize] as usize;
            if !done[g] && (p.len() as f64) < sigma[g] {
                trim(&mut adj, &mut vert, &p, a);
                any[g] = true;
            }
        }
        for g in 0..groups {
            if !done[g] {
                rounds[g] += 1;
                if !any[g] {
                    done[g] = true;
                }
            }
        }
    }
    let alive: Vec<u32> = adj.keys().copied().collect();
    let new_id: BTreeMap<u32, u32> = alive
        .iter()
        .enumerate()
        .map(|(i, &f)| (f, i as u32))
        .collect();
    let fronts = alive
        .iter()
        .map(|f| RefFront {
            level: b.fronts[*f as usize].level,
            core: b.fronts[*f as usize].core.clone(),
            vert: vert[f].iter().copied().collect(),
        })
        .collect();
    let mut edges = BTreeSet::new();
    for (&a, nb) in &adj {
        for &c in nb {
            if a < c {
                edges.insert((new_id[&a], new_id[&c]));
            }
        }
    }
    (
        RefBfg { fronts, edges },
        rounds.into_iter().max().unwrap_or(1),
    )
}

/// The fast BFG in the reference's shape.
pub fn as_reference(b: &bfg::Bfg) -> RefBfg {
    let fronts = (0..b.front_count())
        .map(|f| {
            let mut vert: Vec<u32> = b.vert(f).collect();
            vert.sort_unstable();
            RefFront {
                level: b.front_level(f),
                core: b.core(f).to_vec(),
                vert,
            }
        })
        .collect();
    let edges = b.edges().iter().map(|&[a, c]| (a, c)).collect();
    RefBfg { fronts, edges }
}
