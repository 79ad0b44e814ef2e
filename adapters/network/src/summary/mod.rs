//! The BFG summary of a network (SPEC §8; docs/networks.md#summary): the
//! distilled BFG of TopoBFG as quotient graphs at three granularities —
//! fronts, literal segments, cluster sites — with per-vertex labels and
//! diagnostics.

mod quotient;
mod sites;

pub use quotient::Quotient;
pub use sites::{SiteMethod, SiteRule};

use bfg::{segment, topo_bfg, Bfg, Csr, PartKind, SeedOptions, SegmentMethod, NONE};

use crate::quality::modularity;

/// The share of vertices in the largest front above which a summary warns
/// that the network is small-world and the summary degenerates.
pub const SMALL_WORLD_SHARE: f64 = 0.25;

/// Options of [`summarise`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SummaryOptions {
    /// TopoBFG's seed (the primer seed of each component is drawn with it).
    pub seed: u64,
    /// Which junctions become sites.
    pub sites: SiteRule,
    /// How segments join sites.
    pub method: SiteMethod,
}

/// Labels of every vertex at each granularity; `front[v]` determines
/// `segment[v]`, which determines `site[v]` (every front lies in one
/// segment, every segment in one site).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Labels {
    /// Front of the distilled BFG holding the vertex.
    pub front: Vec<u32>,
    /// Literal segment.
    pub segment: Vec<u32>,
    /// Cluster site.
    pub site: Vec<u32>,
}

/// Numbers that tell whether a summary means anything for its network.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostics {
    /// Vertices of the network.
    pub vertices: usize,
    /// Edges of the simple undirected graph.
    pub edges: usize,
    /// Connected components.
    pub components: usize,
    /// BFS depth: the number of levels of the final BFG (largest level + 1;
    /// 0 without vertices). Small-world graphs have few.
    pub bfs_depth: u32,
    /// Vertices of the largest front (core and absorbed).
    pub largest_front: usize,
    /// `largest_front / vertices`.
    pub largest_front_share: f64,
    /// Number of fronts, segments and sites.
    pub counts: [usize; 3],
    /// Compression ratio at each granularity: vertices per node.
    pub compression: [f64; 3],
    /// Modularity Q of the fronts, segments and sites as partitions.
    pub modularity: [f64; 3],
    /// The smallest BFG degree among the chosen site junctions (0 when no
    /// junction is a site).
    pub min_site_degree: usize,
    /// The warning when the largest front holds more than
    /// [`SMALL_WORLD_SHARE`] of the vertices, naming Leiden.
    pub warning: Option<String>,
}

/// A network's BFG summary: labels, the three quotient graphs and the
/// diagnostics. Built by [`summarise`].
#[derive(Clone, Debug)]
pub struct Summary {
    /// The distilled final BFG.
    pub bfg: Bfg,
    /// Per-vertex labels.
    pub labels: Labels,
    /// Quotient graph of the fronts.
    pub fronts: Quotient,
    /// Quotient graph of the literal segments.
    pub segments: Quotient,
    /// Quotient graph of the sites.
    pub sites: Quotient,
    /// The diagnostics.
    pub diagnostics: Diagnostics,
    /// BFG degree of each segment's front when it is a junction, else 0.
    segment_degree: Vec<u32>,
}

/// Summarises `graph` by its distilled BFG (TopoBFG with `opts.seed`, the
/// position-free driver: networks have no coordinates).
///
/// Fronts are the distilled BFG's fronts; segments the literal segments
/// (docs/segmentation.md#literal-segmentation); sites are chosen by
/// `opts.sites` among the junction segments, every other segment joining
/// one by `opts.method`, and each connected component without a chosen
/// junction is one site. Deterministic for a given graph and options.
///
/// Cost: two BFG traversals and distillation (O(V + E)), the three
/// quotients (O(V + E log E)), site assignment (O(S + E_s) per sweep) and
/// three modularities (O(V + E)).
///
/// ```
/// use bfg::Csr;
/// use bfg_network::{summarise, SummaryOptions};
/// // A star of three 4-vertex arms: one junction front, three tips.
/// let mut e = vec![];
/// for arm in 0..3 {
///     let mut prev = 0;
///     for i in 0..4 { let v = 1 + arm * 4 + i; e.push((prev, v)); prev = v; }
/// }
/// let g = Csr::from_edges(13, e).unwrap();
/// let s = summarise(&g, &SummaryOptions::default());
/// assert_eq!(s.diagnostics.vertices, 13);
/// assert!(s.diagnostics.warning.is_none());
/// assert!(s.labels.site.iter().all(|&x| (x as usize) < s.sites.node_count()));
/// ```
pub fn summarise(graph: &Csr, opts: &SummaryOptions) -> Summary {
    let mut s = base(graph, opts.seed);
    s.set_sites(graph, opts.sites, opts.method);
    s
}

/// Site count and modularity at one β of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRow {
    /// The threshold.
    pub beta: usize,
    /// Sites at this β.
    pub sites: usize,
    /// Modularity of the sites.
    pub modularity: f64,
}

/// The summary at every β that changes the sites: β = 2 (every junction)
/// and each distinct junction degree, ascending, until one site per
/// component remains. The BFG and segments are computed once.
///
/// Cost: one [`summarise`] plus, per β, a site assignment and a
/// modularity (O(V + E)).
///
/// ```
/// let g = bfg::Csr::from_edges(4, [(0, 1), (1, 2), (1, 3)]).unwrap();
/// let rows = bfg_network::sweep(&g, 0, bfg_network::SiteMethod::Refined);
/// assert!(!rows.is_empty());
/// assert!(rows.windows(2).all(|w| w[0].beta < w[1].beta && w[0].sites >= w[1].sites));
/// ```
pub fn sweep(graph: &Csr, seed: u64, method: SiteMethod) -> Vec<SweepRow> {
    let mut s = base(graph, seed);
    let mut betas: Vec<usize> = s
        .segment_degree
        .iter()
        .filter(|&&d| d > 2)
        .map(|&d| d as usize)
        .collect();
    betas.push(2);
    betas.sort_unstable();
    betas.dedup();
    betas
        .into_iter()
        .map(|beta| {
            s.set_sites(graph, SiteRule::Beta(beta), method);
            SweepRow {
                beta,
                sites: s.diagnostics.counts[2],
                modularity: s.diagnostics.modularity[2],
            }
        })
        .collect()
}

fn base(graph: &Csr, seed: u64) -> Summary {
    let n = graph.vertex_count();
    let a = topo_bfg(graph, seed, &SeedOptions::default());
    let bfg = a.bfg;
    let seg = segment(graph, &bfg, &SegmentMethod::Literal);
    let levels = bfg.levels().to_vec();
    let front: Vec<u32> = bfg.owners().to_vec();
    let fkinds = bfg.kinds().iter().map(|k| k.name()).collect();
    let fronts = Quotient::new(graph, &front, bfg.front_count(), &levels, fkinds);
    let skinds = seg
        .kinds
        .iter()
        .map(|k| match k {
            PartKind::Tip => "tip",
            PartKind::Junction => "junction",
            PartKind::Body => "body",
        })
        .collect();
    let segments = Quotient::new(graph, &seg.labels, seg.segment_count(), &levels, skinds);
    let mut segment_degree = vec![0u32; seg.segment_count()];
    for f in 0..bfg.front_count() {
        let sg = seg.front_segment[f];
        if sg != NONE && seg.kinds[sg as usize] == PartKind::Junction {
            segment_degree[sg as usize] = bfg.degree(f) as u32;
        }
    }
    let largest = fronts.sizes.iter().copied().max().unwrap_or(0) as usize;
    let share = if n == 0 {
        0.0
    } else {
        largest as f64 / n as f64
    };
    let depth = levels
        .iter()
        .filter(|&&l| l != NONE)
        .map(|&l| l + 1)
        .max()
        .unwrap_or(0);
    let warning = (share > SMALL_WORLD_SHARE).then(|| {
        format!(
            "the largest front holds {:.0}% of the vertices (BFS depth {depth}): this is a small-world network, \
             where breadth-first levels are few and wide and the BFG summary degenerates into a few huge nodes. \
             For communities use a modularity method such as Leiden (leidenalg, igraph) instead.",
            100.0 * share
        )
    });
    let q_front = modularity(graph, &front);
    let q_seg = modularity(graph, &seg.labels);
    let components = a.components.len();
    let counts = [fronts.node_count(), segments.node_count(), 0];
    Summary {
        labels: Labels {
            front,
            segment: seg.labels,
            site: Vec::new(),
        },
        sites: Quotient {
            sizes: vec![],
            levels: vec![],
            kinds: vec![],
            internal: vec![],
            edges: vec![],
        },
        diagnostics: Diagnostics {
            vertices: n,
            edges: graph.edge_count(),
            components,
            bfs_depth: depth,
            largest_front: largest,
            largest_front_share: share,
            counts,
            compression: [0.0; 3],
            modularity: [q_front, q_seg, 0.0],
            min_site_degree: 0,
            warning,
        },
        fronts,
        segments,
        bfg,
        segment_degree,
    }
}

impl Summary {
    /// Recomputes the sites (and their quotient and diagnostics) with
    /// another rule or method, keeping the BFG and segments. O(V + E).
    pub fn set_sites(&mut self, graph: &Csr, rule: SiteRule, method: SiteMethod) {
        let chosen = sites::choose(&self.segment_degree, rule);
        let asg = sites::assign(&self.segments, &chosen, method);
        let site: Vec<u32> = self
            .labels
            .segment
            .iter()
            .map(|&s| {
                if s == NONE {
                    NONE
                } else {
                    asg.of_segment[s as usize]
                }
            })
            .collect();
        let kinds = asg
            .centre
            .iter()
            .map(|&c| if c == u32::MAX { "component" } else { "site" })
            .collect();
        self.sites = Quotient::new(graph, &site, asg.count, self.bfg.levels(), kinds);
        let d = &mut self.diagnostics;
        d.counts[2] = asg.count;
        d.modularity[2] = modularity(graph, &site);
        d.min_site_degree = chosen
            .iter()
            .map(|&s| self.segment_degree[s as usize] as usize)
            .min()
            .unwrap_or(0);
        let n = d.vertices as f64;
        for i in 0..3 {
            d.compression[i] = if d.counts[i] == 0 {
                0.0
            } else {
                n / d.counts[i] as f64
            };
        }
        self.labels.site = site;
    }

    /// The quotient at a granularity: 0 fronts, 1 segments, 2 sites.
    pub fn quotient(&self, granularity: usize) -> &Quotient {
        match granularity {
            0 => &self.fronts,
            1 => &self.segments,
            _ => &self.sites,
        }
    }
}
