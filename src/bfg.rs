//! The breadth-first graph (SPEC §2, the dissertation's Algorithm 1).
//!
//! One multi-source breadth-first traversal assigns levels; while it runs, a
//! union–find joins every edge inside a level (so each level's fronts are
//! known when the traversal ends) and every vertex remembers the front of its
//! parents one level down (so the front edges are known too). The whole
//! construction reads each adjacency list once.

use crate::graph::{Csr, Graph, NONE};
use crate::union_find::{find, union};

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
    /// The kind of a front with BFG degree `d`.
    #[inline]
    pub fn from_degree(d: usize) -> FrontKind {
        match d {
            0 => FrontKind::Lone,
            1 => FrontKind::Cap,
            2 => FrontKind::Pipe,
            _ => FrontKind::Junction,
        }
    }

    /// Lower-case name: `lone`, `cap`, `pipe` or `junction`.
    pub fn name(self) -> &'static str {
        match self {
            FrontKind::Lone => "lone",
            FrontKind::Cap => "cap",
            FrontKind::Pipe => "pipe",
            FrontKind::Junction => "junction",
        }
    }
}

/// Why a BFG could not be built.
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
/// per-component drivers of [`crate::auto_bfg`] and [`crate::topo_bfg`]) — so the same graph and seeds
/// give the same BFG on every run and thread count.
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
}

impl Bfg {
    /// Builds the BFG of `graph` seeded at `seeds` (Algorithm 1).
    /// Duplicate seeds are removed.
    ///
    /// Vertices of components without a seed are in no front and are listed
    /// by [`Bfg::unreached`].
    ///
    /// # Errors
    /// [`BfgError::NoSeeds`] for an empty seed set and
    /// [`BfgError::SeedOutOfRange`] for a seed `>= vertex_count()`.
    ///
    /// Cost: O(V + E) time (each adjacency list is read once; front edges are
    /// deduplicated with a bitmap per pair of levels, falling back to a sort
    /// when two adjacent levels hold more than 65,536 front pairs). Memory:
    /// the result keeps about `12 V` bytes (levels, owners, core lists);
    /// AutoBFG's measured peak, two of these plus distillation, is 24 bytes a
    /// vertex beyond the CSR (`tests/memory.rs`).
    ///
    /// ```
    /// // A path 0 – 1 – 2 – 3 – 4 seeded at its middle. Level 1 is {1, 3}, but
    /// // 1 and 3 are not adjacent, so it splits into two fronts:
    /// //   {0} — {1} — {2} — {3} — {4}    fronts 3 — 1 — 0 — 2 — 4
    /// let g = bfg::Csr::from_edges(5, [(0, 1), (1, 2), (2, 3), (3, 4)]).unwrap();
    /// let b = bfg::Bfg::new(&g, &[2]).unwrap();
    /// assert_eq!(b.front_count(), 5); // {2}, {1}, {3}, {0}, {4}
    /// assert_eq!(b.core(1), &[1]);
    /// assert_eq!(b.kind(0), bfg::FrontKind::Pipe);
    /// assert_eq!(b.kind(3), bfg::FrontKind::Cap);
    /// assert_eq!(b.edges(), &[[0, 1], [0, 2], [1, 3], [2, 4]]);
    /// ```
    pub fn new<G: Graph + ?Sized>(graph: &G, seeds: &[usize]) -> Result<Bfg, BfgError> {
        match graph.as_csr() {
            Some(csr) => Self::build(csr, seeds, None),
            None => Self::build(&Csr::from_graph(graph), seeds, None),
        }
    }

    /// The BFG of a graph without vertices: no fronts.
    pub fn empty() -> Bfg {
        Bfg::from_parts(
            Vec::new(),
            Vec::new(),
            Vec::new(),
            Vec::new(),
            Vec::new(),
            1,
            (vec![0], Vec::new()),
            (vec![0], Vec::new()),
            Vec::new(),
            Vec::new(),
        )
    }

    /// Builds the BFG with fronts numbered per group first: `group[v]` must
    /// be constant on each connected component, and groups are numbered in
    /// the order the fronts should come.
    pub(crate) fn build(
        g: &Csr,
        seeds: &[usize],
        group: Option<(&[u32], u32)>,
    ) -> Result<Bfg, BfgError> {
        let n = g.vertex_count();
        if seeds.is_empty() {
            return Err(BfgError::NoSeeds);
        }
        if let Some(&s) = seeds.iter().find(|&&s| s >= n) {
            return Err(BfgError::SeedOutOfRange {
                seed: s,
                vertex_count: n,
            });
        }
        let (offsets, targets) = g.raw_parts();
        // Per-vertex state packed as [level, union–find parent] so the
        // traversal's random accesses fetch both with one cache line.
        // Once a level is complete it is finalised, and the second entry
        // becomes the front id of the vertex.
        let mut st: Vec<[u32; 2]> = (0..n as u32).map(|v| [NONE, v]).collect();
        let mut queue: Vec<u32> = Vec::with_capacity(n);
        let mut seed_list: Vec<u32> = Vec::with_capacity(seeds.len().min(n));
        for &s in seeds {
            if st[s][0] == NONE {
                st[s][0] = 0;
                queue.push(s as u32);
                seed_list.push(s as u32);
            }
        }
        seed_list.sort_unstable();

        // The front of the first lower-level neighbour of each vertex, and the
        // further distinct ones (rare) as (front, vertex).
        let mut parent_front = vec![NONE; n];
        let mut extra: Vec<(u32, u32)> = Vec::new();
        let mut fin = Finaliser::new(n);

        let mut head = 0;
        let mut level_start = 0;
        let mut extra_start = 0;
        let mut current = 0;
        while head < queue.len() {
            let u = queue[head] as usize;
            let lu = st[u][0];
            if lu != current {
                // Level `current` is complete: its unions are all done.
                fin.level(
                    &queue[level_start..head],
                    current,
                    &mut st,
                    &parent_front,
                    &extra[extra_start..],
                );
                level_start = head;
                extra_start = extra.len();
                current = lu;
            }
            head += 1;
            let mut pr = NONE;
            for &w in &targets[offsets[u]..offsets[u + 1]] {
                let wi = w as usize;
                let [lw, fw] = st[wi];
                if lw == NONE {
                    st[wi][0] = lu + 1;
                    queue.push(w);
                } else if lw == lu {
                    // Most same-level edges join vertices already in one set.
                    if w < u as u32 && fw != st[u][1] {
                        union(&mut st[..], u as u32, w);
                    }
                } else if lw.wrapping_add(1) == lu {
                    // Level lu - 1 is finalised: fw is its front.
                    if pr == NONE {
                        pr = fw;
                    } else if pr != fw {
                        extra.push((fw, u as u32));
                    }
                }
            }
            parent_front[u] = pr;
        }
        fin.level(
            &queue[level_start..],
            current,
            &mut st,
            &parent_front,
            &extra[extra_start..],
        );
        drop(queue);
        drop(parent_front);
        drop(extra);
        let mut level = Vec::with_capacity(n);
        let mut uf = Vec::with_capacity(n);
        for &[l, f] in &st {
            level.push(l);
            uf.push(f);
        }
        drop(st);
        let Finaliser {
            front_level,
            front_root,
            mut edges,
            needs_sort,
            ..
        } = fin;
        let front_count = front_level.len();
        let mut owner = uf;
        let mut unreached: Vec<u32> = Vec::new();
        for v in 0..n {
            if level[v] == NONE {
                owner[v] = NONE;
                unreached.push(v as u32);
            }
        }

        // Per-component numbering: a stable sort of the fronts by group.
        let (front_level, front_group) = match group {
            None => (front_level, vec![0; front_count]),
            Some((gr, _)) => {
                let fronts: Vec<u32> = (0..front_count as u32).collect();
                let order = counting_sort_by(&fronts, |f| gr[front_root[f as usize] as usize]);
                let mut new_id = vec![0u32; front_count];
                for (i, &f) in order.iter().enumerate() {
                    new_id[f as usize] = i as u32;
                }
                for o in owner.iter_mut() {
                    if *o != NONE {
                        *o = new_id[*o as usize];
                    }
                }
                for e in edges.iter_mut() {
                    let (a, b) = (new_id[e[0] as usize], new_id[e[1] as usize]);
                    *e = [a.min(b), a.max(b)];
                }
                let levels = order.iter().map(|&f| front_level[f as usize]).collect();
                let groups = order
                    .iter()
                    .map(|&f| gr[front_root[f as usize] as usize])
                    .collect();
                (levels, groups)
            }
        };
        if needs_sort || group.is_some() {
            edges.sort_unstable();
            edges.dedup();
        }

        // Core vertex lists by counting sort on the owner (ids ascending).
        let (core_offsets, core) = group_by_front(&owner, front_count);
        let group_count = group.map_or(1, |(_, c)| c);
        Ok(Bfg::from_parts(
            seed_list,
            level,
            owner,
            front_level,
            front_group,
            group_count,
            (core_offsets, core),
            (vec![0; front_count + 1], Vec::new()),
            edges,
            unreached,
        ))
    }

    /// Assembles a BFG from parts (used by distillation); recomputes the
    /// front adjacency and kinds from `edges`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn from_parts(
        seeds: Vec<u32>,
        level: Vec<u32>,
        owner: Vec<u32>,
        front_level: Vec<u32>,
        front_group: Vec<u32>,
        group_count: u32,
        core: (Vec<usize>, Vec<u32>),
        absorbed: (Vec<usize>, Vec<u32>),
        edges: Vec<[u32; 2]>,
        unreached: Vec<u32>,
    ) -> Bfg {
        let mut bfg = Bfg {
            seeds,
            level,
            owner,
            front_level,
            front_group,
            group_count,
            kinds: Vec::new(),
            core_offsets: core.0,
            core: core.1,
            absorbed_offsets: absorbed.0,
            absorbed: absorbed.1,
            edges,
            adj_offsets: Vec::new(),
            adj: Vec::new(),
            unreached,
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

    /// Number of vertices of the underlying graph.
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

    /// Number of fronts of each kind, as `[lone, cap, pipe, junction]`.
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

    /// `vert(f)`: core then absorbed vertices of front `f`.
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

    /// Number of connected components of the BFG.
    ///
    /// Cost: O(F + E_bfg).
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

    /// Number of independent loops (cycle rank) `E − V + C` of the BFG.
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
        }
    }

    /// Heap memory held, in bytes.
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

/// The fields of a [`Bfg`], moved out for distillation.
pub(crate) struct BfgParts {
    pub seeds: Vec<u32>,
    pub level: Vec<u32>,
    pub owner: Vec<u32>,
    pub front_level: Vec<u32>,
    pub front_group: Vec<u32>,
    pub group_count: u32,
    pub core_offsets: Vec<usize>,
    pub core: Vec<u32>,
    pub absorbed_offsets: Vec<usize>,
    pub absorbed: Vec<u32>,
    pub edges: Vec<[u32; 2]>,
    pub unreached: Vec<u32>,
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

/// Vertices grouped by `owner` (ascending ids within a group); entries equal
/// to [`NONE`] are skipped. Returns CSR offsets and the flat list.
pub(crate) fn group_by_front(owner: &[u32], groups: usize) -> (Vec<usize>, Vec<u32>) {
    let mut offsets = vec![0usize; groups + 1];
    for &o in owner {
        if o != NONE {
            offsets[o as usize + 1] += 1;
        }
    }
    for i in 0..groups {
        offsets[i + 1] += offsets[i];
    }
    let mut cursor = offsets.clone();
    let mut list = vec![0u32; offsets[groups]];
    for (v, &o) in owner.iter().enumerate() {
        if o != NONE {
            list[cursor[o as usize]] = v as u32;
            cursor[o as usize] += 1;
        }
    }
    (offsets, list)
}

fn counting_sort_by(items: &[u32], key: impl Fn(u32) -> u32) -> Vec<u32> {
    let max = items.iter().map(|&x| key(x)).max().unwrap_or(0) as usize;
    let mut count = vec![0usize; max + 2];
    for &x in items {
        count[key(x) as usize + 1] += 1;
    }
    for i in 0..=max {
        count[i + 1] += count[i];
    }
    let mut out = vec![0u32; items.len()];
    for &x in items {
        let k = key(x) as usize;
        out[count[k]] = x;
        count[k] += 1;
    }
    out
}

/// Turns each completed level's union–find sets into fronts (numbered by
/// smallest vertex id within the level) and emits the front edges from the
/// level below, deduplicated with a small bitmap when the two levels hold
/// few fronts (the usual case) and by a final sort otherwise.
struct Finaliser {
    front_level: Vec<u32>,
    /// Smallest vertex of each front.
    front_root: Vec<u32>,
    edges: Vec<[u32; 2]>,
    needs_sort: bool,
    /// First front id of the previous level and of the current one.
    prev_first: u32,
    roots: Vec<u32>,
    /// Front id of each root vertex (vertex-indexed scratch).
    fid: Vec<u32>,
    bitmap: Vec<u64>,
}

const BITMAP_BITS: usize = 1 << 16;

impl Finaliser {
    fn new(n: usize) -> Self {
        Finaliser {
            front_level: Vec::new(),
            front_root: Vec::new(),
            edges: Vec::new(),
            needs_sort: false,
            prev_first: 0,
            roots: Vec::new(),
            fid: vec![NONE; n],
            bitmap: vec![0; BITMAP_BITS / 64],
        }
    }

    fn level(
        &mut self,
        verts: &[u32],
        level: u32,
        uf: &mut [[u32; 2]],
        parent_front: &[u32],
        extra: &[(u32, u32)],
    ) {
        self.roots.clear();
        for &v in verts {
            let r = find(uf, v);
            uf[v as usize][1] = r;
            if r == v {
                self.roots.push(r);
            }
        }
        self.roots.sort_unstable();
        let first = self.front_level.len() as u32;
        for (i, &r) in self.roots.iter().enumerate() {
            self.fid[r as usize] = first + i as u32;
            self.front_level.push(level);
            self.front_root.push(r);
        }
        for &v in verts {
            uf[v as usize][1] = self.fid[uf[v as usize][1] as usize];
        }
        // Front edges from the previous level's fronts [prev_first, first)
        // to this level's [first, end).
        if level > 0 {
            let na = (first - self.prev_first) as usize;
            let nb = self.roots.len();
            let from = self.edges.len();
            let pairs = verts
                .iter()
                .map(|&u| (parent_front[u as usize], uf[u as usize][1]))
                .chain(extra.iter().map(|&(a, u)| (a, uf[u as usize][1])));
            if na * nb <= BITMAP_BITS {
                for (a, b) in pairs {
                    let bit = (a - self.prev_first) as usize * nb + (b - first) as usize;
                    let (w, m) = (bit / 64, 1u64 << (bit % 64));
                    if self.bitmap[w] & m == 0 {
                        self.bitmap[w] |= m;
                        self.edges.push([a, b]);
                    }
                }
                for &[a, b] in &self.edges[from..] {
                    let bit = (a - self.prev_first) as usize * nb + (b - first) as usize;
                    self.bitmap[bit / 64] = 0;
                }
                self.edges[from..].sort_unstable();
            } else {
                let mut last = [NONE; 2];
                for (a, b) in pairs {
                    if [a, b] != last {
                        last = [a, b];
                        self.edges.push(last);
                    }
                }
                self.needs_sort = true;
            }
        }
        self.prev_first = first;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(w: usize, h: usize) -> Csr {
        let mut e = Vec::new();
        for y in 0..h {
            for x in 0..w {
                let v = y * w + x;
                if x + 1 < w {
                    e.push((v, v + 1));
                }
                if y + 1 < h {
                    e.push((v, v + w));
                }
            }
        }
        Csr::from_edges(w * h, e).unwrap()
    }

    #[test]
    fn errors() {
        let g = grid(2, 2);
        assert_eq!(Bfg::new(&g, &[]), Err(BfgError::NoSeeds));
        assert_eq!(
            Bfg::new(&g, &[4]),
            Err(BfgError::SeedOutOfRange {
                seed: 4,
                vertex_count: 4
            })
        );
    }

    #[test]
    fn cycle_of_six_from_one_seed() {
        // 0-1-2-3-4-5-0 seeded at 0: levels 0,1,2,3,2,1.
        // Fronts: {0} L0; {1},{5} L1; {2},{4} L2; {3} L3 → a loop.
        let g = Csr::from_edges(6, (0..6).map(|i| (i, (i + 1) % 6))).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap();
        assert_eq!(b.front_count(), 6);
        assert_eq!(b.core(1), &[1]);
        assert_eq!(b.core(2), &[5]);
        assert_eq!(b.core(3), &[2]);
        assert_eq!(b.core(4), &[4]);
        assert_eq!(b.core(5), &[3]);
        assert_eq!(b.edges(), &[[0, 1], [0, 2], [1, 3], [2, 4], [3, 5], [4, 5]]);
        assert_eq!(b.loops(), 1);
        assert!(b.kinds().iter().all(|&k| k == FrontKind::Pipe));
    }

    #[test]
    fn grid_levels_are_diagonals() {
        // A 3×3 grid from corner 0: level sets are anti-diagonals whose
        // vertices are pairwise non-adjacent, so every vertex is a front.
        let g = grid(3, 3);
        let b = Bfg::new(&g, &[0]).unwrap();
        assert_eq!(b.front_count(), 9);
        assert_eq!(b.level(8), Some(4));
        // Level 1: {1} and {3}; level 2: {2},{4},{6}.
        assert_eq!(b.core(1), &[1]);
        assert_eq!(b.core(2), &[3]);
        assert_eq!(b.core(3), &[2]);
        assert_eq!(b.core(4), &[4]);
        assert_eq!(b.core(5), &[6]);
        // {4} touches {1} and {3} below and {5},{7} above: a junction.
        assert_eq!(b.kind(4), FrontKind::Junction);
    }

    #[test]
    fn fronts_merge_within_a_level() {
        // Triangle fan: seed 0 joined to 1,2,3 which form a path: one front.
        let g = Csr::from_edges(4, [(0, 1), (0, 2), (0, 3), (1, 2), (2, 3)]).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap();
        assert_eq!(b.front_count(), 2);
        assert_eq!(b.core(1), &[1, 2, 3]);
        assert_eq!(b.kind(0), FrontKind::Cap);
        assert_eq!(b.kind(1), FrontKind::Cap);
    }

    #[test]
    fn unreached_and_lone() {
        // 0-1, 2 isolated, 3-4 unseeded.
        let g = Csr::from_edges(5, [(0, 1), (3, 4)]).unwrap();
        let b = Bfg::new(&g, &[0, 2, 0]).unwrap();
        assert_eq!(b.seeds(), &[0, 2]);
        assert_eq!(b.unreached(), &[3, 4]);
        assert_eq!(b.front_of(3), None);
        // Level 0: {0}, {2}; level 1: {1}.
        assert_eq!(b.front_count(), 3);
        assert_eq!(b.kind(1), FrontKind::Lone);
        assert_eq!(b.component_count(), 2);
        assert_eq!(b.loops(), 0);
    }

    #[test]
    fn extra_parent_fronts_give_all_edges() {
        // Vertex 3 at level 2 has parents 1 and 2 in different level-1 fronts.
        let g = Csr::from_edges(4, [(0, 1), (0, 2), (1, 3), (2, 3)]).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap();
        assert_eq!(b.edges(), &[[0, 1], [0, 2], [1, 3], [2, 3]]);
        assert_eq!(b.loops(), 1);
    }
}
