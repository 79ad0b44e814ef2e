//! The breadth-first graph (the dissertation's Algorithm 1; docs/algorithms.md#the-breadth-first-graph).
//!
//! One multi-source breadth-first traversal assigns levels; while it runs, a
//! union–find joins every edge inside a level (so each level's fronts are
//! known when the traversal ends) and every vertex remembers the front of its
//! parents one level down (so the front edges are known too). The whole
//! construction reads each adjacency list once.

mod build;
mod finalise;

use crate::graph::{Graph, NONE};

/// What a front is, by its degree in the BFG.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum FrontKind {
    /// Degree 0: an isolated vertex, or a component that is a single front.
    Lone,
    /// Degree 1: the end of an appendage.
    Cap,
    /// Degree 2.
    Pipe,
    /// Degree greater than 2: where appendages meet.
    Junction,
}

impl FrontKind {
    /// The kind of a front with BFG degree `d`: 0 lone, 1 cap, 2 pipe,
    /// anything larger junction. O(1).
    ///
    /// ```
    /// use bfg::FrontKind;
    /// assert_eq!(FrontKind::from_degree(1), FrontKind::Cap);
    /// assert_eq!(FrontKind::from_degree(7), FrontKind::Junction);
    /// ```
    #[inline]
    pub fn from_degree(d: usize) -> FrontKind {
        match d {
            0 => FrontKind::Lone,
            1 => FrontKind::Cap,
            2 => FrontKind::Pipe,
            _ => FrontKind::Junction,
        }
    }

    /// Lower-case name: `lone`, `cap`, `pipe` or `junction`. O(1).
    ///
    /// ```
    /// assert_eq!(bfg::FrontKind::Pipe.name(), "pipe");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            FrontKind::Lone => "lone",
            FrontKind::Cap => "cap",
            FrontKind::Pipe => "pipe",
            FrontKind::Junction => "junction",
        }
    }
}

/// Why a BFG could not be built ([`Bfg::new`]); `Display` names the seed.
///
/// ```
/// let g = bfg::Csr::from_edges(2, [(0, 1)]).unwrap();
/// let e = bfg::Bfg::new(&g, &[5]).unwrap_err();
/// assert_eq!(e.to_string(), "seed 5 is not a vertex (the graph has 2 vertices)");
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BfgError {
    /// The seed set is empty.
    NoSeeds,
    /// A seed is not a vertex of the graph.
    SeedOutOfRange {
        /// The seed.
        seed: usize,
        /// The graph's vertex count.
        vertex_count: usize,
    },
}

impl std::fmt::Display for BfgError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BfgError::NoSeeds => write!(f, "the seed set is empty"),
            BfgError::SeedOutOfRange { seed, vertex_count } => write!(
                f,
                "seed {seed} is not a vertex (the graph has {vertex_count} vertices)"
            ),
        }
    }
}

impl std::error::Error for BfgError {}

/// A breadth-first graph: fronts (connected components of BFS level sets),
/// their levels, kinds and edges, and which front holds each graph vertex.
///
/// A freshly built BFG has only *core* vertices (each front's own level-set
/// component). After [`Bfg::distill`], fronts that were trimmed are gone and
/// their vertices are *absorbed* by the junction that anchored them;
/// [`Bfg::vert`] gives both.
///
/// Fronts are numbered in BFS order — by level, and within a level by the
/// smallest vertex id they contain (per component first, for the
/// per-component drivers of [`crate::auto_bfg`] and [`crate::topo_bfg`]) —
/// so the same graph and seeds give the same BFG on every run and thread
/// count.
///
/// The accessors are O(1) and borrow (no copies) unless their docs say
/// otherwise. Those taking a graph vertex `v` panic when
/// `v >= vertex_count()`, those taking a front `f` when `f >= front_count()`.
/// As a [`Graph`] whose vertices are the fronts, use [`Bfg::front_graph`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Bfg {
    seeds: Vec<u32>,
    level: Vec<u32>,
    owner: Vec<u32>,
    front_level: Vec<u32>,
    front_group: Vec<u32>,
    group_count: u32,
    kinds: Vec<FrontKind>,
    core_offsets: Vec<usize>,
    core: Vec<u32>,
    absorbed_offsets: Vec<usize>,
    absorbed: Vec<u32>,
    edges: Vec<[u32; 2]>,
    adj_offsets: Vec<usize>,
    adj: Vec<u32>,
    unreached: Vec<u32>,
    /// `f64` bits of the band width of geodesic levels; 0 for BFS levels.
    band_width: u64,
}

impl Bfg {
    /// The BFG of a graph without vertices: no fronts, no seeds. O(1).
    ///
    /// ```
    /// let b = bfg::Bfg::empty();
    /// assert_eq!((b.vertex_count(), b.front_count(), b.loops()), (0, 0, 0));
    /// ```
    pub fn empty() -> Bfg {
        Bfg::from_parts(BfgParts {
            seeds: Vec::new(),
            level: Vec::new(),
            owner: Vec::new(),
            front_level: Vec::new(),
            front_group: Vec::new(),
            group_count: 1,
            core_offsets: vec![0],
            core: Vec::new(),
            absorbed_offsets: vec![0],
            absorbed: Vec::new(),
            edges: Vec::new(),
            unreached: Vec::new(),
            band_width: 0,
        })
    }

    /// Assembles a BFG from its parts (the traversal's and distillation's
    /// output); recomputes the front adjacency and kinds from `edges`, which
    /// must be sorted, deduplicated `[a, b]` pairs with `a < b`.
    /// O(F + E_bfg).
    pub(crate) fn from_parts(p: BfgParts) -> Bfg {
        let mut bfg = Bfg {
            seeds: p.seeds,
            level: p.level,
            owner: p.owner,
            front_level: p.front_level,
            front_group: p.front_group,
            group_count: p.group_count,
            kinds: Vec::new(),
            core_offsets: p.core_offsets,
            core: p.core,
            absorbed_offsets: p.absorbed_offsets,
            absorbed: p.absorbed,
            edges: p.edges,
            adj_offsets: Vec::new(),
            adj: Vec::new(),
            unreached: p.unreached,
            band_width: p.band_width,
        };
        bfg.rebuild_adjacency();
        bfg
    }

    fn rebuild_adjacency(&mut self) {
        let f = self.front_level.len();
        let mut deg = vec![0usize; f + 1];
        for &[a, b] in &self.edges {
            deg[a as usize] += 1;
            deg[b as usize] += 1;
        }
        let mut sum = 0;
        for d in deg.iter_mut() {
            let x = *d;
            *d = sum;
            sum += x;
        }
        let mut cursor = deg.clone();
        let mut adj = vec![0u32; sum];
        // Edges are sorted by (a, b), so each list comes out sorted: a's
        // upper neighbours ascending after its lower ones ascending.
        for &[a, b] in &self.edges {
            adj[cursor[b as usize]] = a;
            cursor[b as usize] += 1;
        }
        for &[a, b] in &self.edges {
            adj[cursor[a as usize]] = b;
            cursor[a as usize] += 1;
        }
        self.kinds = (0..f)
            .map(|i| FrontKind::from_degree(deg[i + 1] - deg[i]))
            .collect();
        self.adj_offsets = deg;
        self.adj = adj;
    }

    /// Number of vertices of the underlying graph (reached or not); the
    /// number of fronts is [`Bfg::front_count`].
    pub fn vertex_count(&self) -> usize {
        self.level.len()
    }

    /// Number of fronts (BFG vertices).
    pub fn front_count(&self) -> usize {
        self.front_level.len()
    }

    /// The seeds, deduplicated and sorted.
    pub fn seeds(&self) -> &[u32] {
        &self.seeds
    }

    /// BFS level (hop distance to the nearest seed) of graph vertex `v`;
    /// `None` when unreached.
    pub fn level(&self, v: usize) -> Option<u32> {
        let l = self.level[v];
        (l != NONE).then_some(l)
    }

    /// Levels of all graph vertices, [`NONE`] for unreached ones.
    pub fn levels(&self) -> &[u32] {
        &self.level
    }

    /// The front holding graph vertex `v` (as core or absorbed vertex);
    /// `None` when unreached.
    pub fn front_of(&self, v: usize) -> Option<usize> {
        let f = self.owner[v];
        (f != NONE).then_some(f as usize)
    }

    /// The front of every graph vertex, [`NONE`] for unreached ones.
    pub fn owners(&self) -> &[u32] {
        &self.owner
    }

    /// Level of front `f`.
    pub fn front_level(&self, f: usize) -> u32 {
        self.front_level[f]
    }

    /// Kind of front `f` (from its degree).
    pub fn kind(&self, f: usize) -> FrontKind {
        self.kinds[f]
    }

    /// Kinds of all fronts.
    pub fn kinds(&self) -> &[FrontKind] {
        &self.kinds
    }

    /// Number of fronts of each kind, as `[lone, cap, pipe, junction]`. O(F).
    pub fn kind_counts(&self) -> [usize; 4] {
        let mut c = [0; 4];
        for k in &self.kinds {
            c[*k as usize] += 1;
        }
        c
    }

    /// The core vertices of front `f` (its own level-set component), sorted.
    pub fn core(&self, f: usize) -> &[u32] {
        &self.core[self.core_offsets[f]..self.core_offsets[f + 1]]
    }

    /// The vertices front `f` absorbed from trimmed cap segments (empty
    /// before distillation).
    pub fn absorbed(&self, f: usize) -> &[u32] {
        &self.absorbed[self.absorbed_offsets[f]..self.absorbed_offsets[f + 1]]
    }

    /// `vert(f)`: core then absorbed vertices of front `f`. Lazy, O(1) to
    /// start.
    pub fn vert(&self, f: usize) -> impl Iterator<Item = u32> + '_ {
        self.core(f).iter().chain(self.absorbed(f)).copied()
    }

    /// Number of vertices in `vert(f)`.
    pub fn vert_len(&self, f: usize) -> usize {
        self.core(f).len() + self.absorbed(f).len()
    }

    /// Fronts adjacent to `f`, ascending.
    pub fn front_neighbors(&self, f: usize) -> &[u32] {
        &self.adj[self.adj_offsets[f]..self.adj_offsets[f + 1]]
    }

    /// BFG degree of front `f`.
    pub fn degree(&self, f: usize) -> usize {
        self.adj_offsets[f + 1] - self.adj_offsets[f]
    }

    /// The front edges, each once as `[a, b]` with `a < b` (`a` one level
    /// below `b`), sorted.
    pub fn edges(&self) -> &[[u32; 2]] {
        &self.edges
    }

    /// Graph vertices in no front (their components hold no seed), sorted.
    pub fn unreached(&self) -> &[u32] {
        &self.unreached
    }

    /// Component group of front `f` (0 unless built by a per-component
    /// driver, where it is the index of the graph component).
    pub fn front_group(&self, f: usize) -> u32 {
        self.front_group[f]
    }

    /// Number of connected components of the BFG (0 without fronts).
    ///
    /// Cost: O(F + E_bfg) time, O(F) scratch.
    pub fn component_count(&self) -> usize {
        let f = self.front_count();
        let mut seen = vec![false; f];
        let mut stack = Vec::new();
        let mut count = 0;
        for s in 0..f {
            if seen[s] {
                continue;
            }
            count += 1;
            seen[s] = true;
            stack.push(s as u32);
            while let Some(x) = stack.pop() {
                for &y in self.front_neighbors(x as usize) {
                    if !seen[y as usize] {
                        seen[y as usize] = true;
                        stack.push(y);
                    }
                }
            }
        }
        count
    }

    /// Number of independent loops (cycle rank) `E − V + C` of the BFG
    /// (0 without fronts). O(F + E_bfg), as [`Bfg::component_count`].
    ///
    /// ```
    /// // A 4-cycle seeded at 0: fronts {0}, {1}, {3}, {2} form a loop.
    /// let g = bfg::Csr::from_edges(4, [(0, 1), (1, 2), (2, 3), (3, 0)]).unwrap();
    /// assert_eq!(bfg::Bfg::new(&g, &[0]).unwrap().loops(), 1);
    /// ```
    pub fn loops(&self) -> usize {
        self.edges.len() + self.component_count() - self.front_count()
    }

    /// The front graph as a [`Graph`] (vertices are fronts, edges are
    /// [`Bfg::edges`]): a borrowed view, O(1) to make.
    ///
    /// ```
    /// use bfg::{Bfg, Csr, Graph};
    /// // The path 0 – 1 – 2 – 3 – 4 seeded at 2: fronts {2}, {1}, {3}, {0}, {4}.
    /// let g = Csr::from_edges(5, [(0, 1), (1, 2), (2, 3), (3, 4)]).unwrap();
    /// let b = Bfg::new(&g, &[2]).unwrap();
    /// let fg = b.front_graph();
    /// assert_eq!(fg.vertex_count(), 5); // fronts, while b.vertex_count() is 5 vertices
    /// assert_eq!(fg.neighbors(0).collect::<Vec<_>>(), vec![1, 2]);
    /// // A BFG of the BFG, seeded at front 3 (the cap {0}): a path of 5 fronts.
    /// let bb = Bfg::new(&fg, &[3]).unwrap();
    /// assert_eq!(bb.front_count(), 5);
    /// ```
    pub fn front_graph(&self) -> FrontGraph<'_> {
        FrontGraph { bfg: self }
    }

    pub(crate) fn group_count(&self) -> u32 {
        self.group_count
    }

    pub(crate) fn front_groups(&self) -> &[u32] {
        &self.front_group
    }

    pub(crate) fn into_parts(self) -> BfgParts {
        BfgParts {
            seeds: self.seeds,
            level: self.level,
            owner: self.owner,
            front_level: self.front_level,
            front_group: self.front_group,
            group_count: self.group_count,
            core_offsets: self.core_offsets,
            core: self.core,
            absorbed_offsets: self.absorbed_offsets,
            absorbed: self.absorbed,
            edges: self.edges,
            unreached: self.unreached,
            band_width: self.band_width,
        }
    }

    /// The width of one level when the levels are bands of edge-length
    /// distance ([`crate::LevelRule::Geodesic`], decision D89,
    /// docs/segmentation.md#geodesic-levels); `None` for BFS levels, one
    /// hop each. Distillation keeps it. O(1).
    ///
    /// ```
    /// let g = bfg::Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
    /// assert_eq!(bfg::Bfg::new(&g, &[0]).unwrap().band_width(), None);
    /// ```
    pub fn band_width(&self) -> Option<f64> {
        (self.band_width != 0).then(|| f64::from_bits(self.band_width))
    }

    /// Records a positive, finite band width (anything else: BFS levels).
    pub(crate) fn set_band_width(&mut self, w: f64) {
        self.band_width = if w > 0.0 && w.is_finite() {
            w.to_bits()
        } else {
            0
        };
    }

    /// Heap memory held, in bytes (capacities, not lengths). O(1).
    pub fn heap_bytes(&self) -> usize {
        4 * (self.seeds.capacity()
            + self.level.capacity()
            + self.owner.capacity()
            + self.front_level.capacity()
            + self.front_group.capacity()
            + self.core.capacity()
            + self.absorbed.capacity()
            + 2 * self.edges.capacity()
            + self.adj.capacity()
            + self.unreached.capacity())
            + self.kinds.capacity()
            + 8 * (self.core_offsets.capacity()
                + self.absorbed_offsets.capacity()
                + self.adj_offsets.capacity())
    }
}

/// The stored fields of a [`Bfg`] without the derived ones (front adjacency
/// and kinds): what the traversal and distillation produce, and what
/// [`Bfg::into_parts`] moves out. [`Bfg::from_parts`] assembles them.
pub(crate) struct BfgParts {
    /// Seeds, deduplicated and sorted.
    pub seeds: Vec<u32>,
    /// Level of every graph vertex, [`NONE`] when unreached.
    pub level: Vec<u32>,
    /// Front of every graph vertex (core or absorbed), [`NONE`] when unreached.
    pub owner: Vec<u32>,
    /// Level of every front.
    pub front_level: Vec<u32>,
    /// Component group of every front.
    pub front_group: Vec<u32>,
    /// Number of groups (1 unless built per component).
    pub group_count: u32,
    /// CSR offsets (`front_count + 1`) into `core`.
    pub core_offsets: Vec<usize>,
    /// Core vertices of every front, ascending within a front.
    pub core: Vec<u32>,
    /// CSR offsets (`front_count + 1`) into `absorbed`.
    pub absorbed_offsets: Vec<usize>,
    /// Absorbed vertices of every front.
    pub absorbed: Vec<u32>,
    /// Front edges `[a, b]`, `a < b`, sorted, deduplicated.
    pub edges: Vec<[u32; 2]>,
    /// Unreached graph vertices, ascending.
    pub unreached: Vec<u32>,
    /// See [`Bfg::band_width`] (`f64` bits, 0 for BFS levels).
    pub band_width: u64,
}

/// The fronts of a [`Bfg`] as a [`Graph`]: vertex `f` is front `f`, its
/// neighbours are [`Bfg::front_neighbors`]. Made by [`Bfg::front_graph`], so
/// every algorithm of this crate (a BFG of the BFG, [`crate::Components`],
/// [`crate::bfs_levels`]) runs on the front graph without copying it.
///
/// A view rather than `impl Graph for Bfg`, because a [`Bfg`]'s own
/// [`Bfg::vertex_count`] counts the *graph's* vertices, not its fronts.
#[derive(Clone, Copy, Debug)]
pub struct FrontGraph<'a> {
    bfg: &'a Bfg,
}

impl<'a> FrontGraph<'a> {
    /// The BFG this view reads.
    pub fn bfg(&self) -> &'a Bfg {
        self.bfg
    }
}

impl Graph for FrontGraph<'_> {
    /// [`Bfg::front_count`].
    fn vertex_count(&self) -> usize {
        self.bfg.front_count()
    }
    /// [`Bfg::front_neighbors`] as `usize`, ascending. O(1) to start.
    ///
    /// # Panics
    /// When `v >= vertex_count()`.
    fn neighbors(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
        self.bfg.front_neighbors(v).iter().map(|&w| w as usize)
    }
}
