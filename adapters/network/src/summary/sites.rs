//! Cluster sites (docs/networks.md#sites): junction segments of high BFG
//! degree become sites; every other segment joins one.

use super::quotient::Quotient;

/// Which junctions become cluster sites.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SiteRule {
    /// The dissertation's rule: every junction whose BFG degree exceeds β.
    Beta(usize),
    /// The `k` junctions of highest BFG degree (ties to the smaller front
    /// id): the rule at the β that reaches `k` sites, ties cut.
    Target(usize),
}

impl Default for SiteRule {
    /// `Beta(2)`: every junction is a site.
    fn default() -> SiteRule {
        SiteRule::Beta(2)
    }
}

/// How segments join sites.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SiteMethod {
    /// Each segment joins the site nearest to it in the segment graph (hop
    /// distance; ties to the site reached first by a multi-source BFS that
    /// starts from the sites in order): the literal reading of SPEC §8.
    Nearest,
    /// [`SiteMethod::Nearest`], then segments (never a site's own junction)
    /// move to the neighbouring site that raises modularity most, in order
    /// of segment id, sweep after sweep until none moves (at most 32
    /// sweeps). The number of sites does not change. The default: it
    /// measured better on every network (docs/networks.md#measured).
    #[default]
    Refined,
}

/// Site of every segment, the number of sites, the site segments and how
/// many sites are whole components without a chosen junction.
pub(crate) struct SiteAssignment {
    pub of_segment: Vec<u32>,
    pub count: usize,
    /// Site segment of each site (`u32::MAX` for a component site).
    pub centre: Vec<u32>,
}

/// Chooses the site segments: those that are junction fronts with BFG
/// degree above β, or the top `k` by degree. `degree[s]` is the BFG degree
/// of segment `s`'s front when it is a junction segment, else 0.
pub(crate) fn choose(degree: &[u32], rule: SiteRule) -> Vec<u32> {
    match rule {
        SiteRule::Beta(b) => (0..degree.len() as u32)
            .filter(|&s| degree[s as usize] > 2 && degree[s as usize] as usize > b)
            .collect(),
        SiteRule::Target(k) => {
            let mut j: Vec<u32> = (0..degree.len() as u32)
                .filter(|&s| degree[s as usize] > 2)
                .collect();
            j.sort_by_key(|&s| (std::cmp::Reverse(degree[s as usize]), s));
            j.truncate(k);
            j.sort_unstable();
            j
        }
    }
}

/// Assigns every segment of the segment quotient `q` to a site.
pub(crate) fn assign(q: &Quotient, sites: &[u32], method: SiteMethod) -> SiteAssignment {
    let k = q.node_count();
    let (off, adj) = q.adjacency();
    const NONE: u32 = u32::MAX;
    let mut of = vec![NONE; k];
    let mut centre: Vec<u32> = Vec::with_capacity(sites.len());
    let mut queue: Vec<u32> = Vec::with_capacity(k);
    for &s in sites {
        of[s as usize] = centre.len() as u32;
        centre.push(s);
        queue.push(s);
    }
    let bfs = |of: &mut Vec<u32>, queue: &mut Vec<u32>, mut head: usize| {
        while head < queue.len() {
            let x = queue[head] as usize;
            head += 1;
            for &(y, _) in &adj[off[x]..off[x + 1]] {
                if of[y as usize] == NONE {
                    of[y as usize] = of[x];
                    queue.push(y);
                }
            }
        }
    };
    bfs(&mut of, &mut queue, 0);
    // Components without a site: one site each.
    for s in 0..k {
        if of[s] == NONE {
            of[s] = centre.len() as u32;
            centre.push(NONE);
            let h = queue.len();
            queue.push(s as u32);
            bfs(&mut of, &mut queue, h);
        }
    }
    let count = centre.len();
    if method == SiteMethod::Refined && count > 1 {
        refine(q, &off, &adj, &mut of, &centre);
    }
    SiteAssignment {
        of_segment: of,
        count,
        centre,
    }
}

/// Local moves of segments between neighbouring sites by modularity gain.
fn refine(q: &Quotient, off: &[usize], adj: &[(u32, u64)], of: &mut [u32], centre: &[u32]) {
    let k = q.node_count();
    let m: f64 =
        q.internal.iter().sum::<u64>() as f64 + q.edges.iter().map(|e| e.2).sum::<u64>() as f64;
    if m == 0.0 {
        return;
    }
    let mut deg = vec![0f64; k];
    for s in 0..k {
        deg[s] = 2.0 * q.internal[s] as f64
            + adj[off[s]..off[s + 1]]
                .iter()
                .map(|a| a.1 as f64)
                .sum::<f64>();
    }
    let mut total = vec![0f64; centre.len()];
    for s in 0..k {
        total[of[s] as usize] += deg[s];
    }
    let mut pinned = vec![false; k];
    for &c in centre {
        if c != u32::MAX {
            pinned[c as usize] = true;
        }
    }
    let mut links = vec![0f64; centre.len()];
    let mut touched: Vec<u32> = Vec::new();
    for _sweep in 0..32 {
        let mut moved = 0usize;
        for s in 0..k {
            if pinned[s] {
                continue;
            }
            let a = of[s];
            touched.clear();
            for &(t, w) in &adj[off[s]..off[s + 1]] {
                let c = of[t as usize];
                if links[c as usize] == 0.0 {
                    touched.push(c);
                }
                links[c as usize] += w as f64;
            }
            let d = deg[s];
            let stay_total = total[a as usize] - d;
            let gain = |c: u32, links: &[f64]| {
                let t = if c == a {
                    stay_total
                } else {
                    total[c as usize]
                };
                links[c as usize] / m - d * t / (2.0 * m * m)
            };
            let mut best = a;
            let mut best_gain = gain(a, &links);
            for &c in &touched {
                let g = gain(c, &links);
                if g > best_gain + 1e-12 {
                    best = c;
                    best_gain = g;
                }
            }
            for &c in &touched {
                links[c as usize] = 0.0;
            }
            if best != a {
                total[a as usize] -= d;
                total[best as usize] += d;
                of[s] = best;
                moved += 1;
            }
        }
        if moved == 0 {
            break;
        }
    }
}
