//! Turning each completed BFS level into fronts and front edges, for
//! the traversal in `build.rs`: the union–find sets of a level become fronts
//! numbered by their smallest vertex, and the edges from the level below
//! are deduplicated.

/// Turns each completed level's union–find sets into fronts (numbered by
/// smallest vertex id within the level) and emits the front edges from the
/// level below, deduplicated with a small bitmap when the two levels hold
/// few fronts (the usual case) and by a final sort otherwise.
use crate::graph::NONE;
use crate::union_find::find;

pub(super) struct Finaliser {
    pub(super) front_level: Vec<u32>,
    /// Smallest vertex of each front.
    pub(super) front_root: Vec<u32>,
    pub(super) edges: Vec<[u32; 2]>,
    pub(super) needs_sort: bool,
    /// First front id of the previous level and of the current one.
    prev_first: u32,
    roots: Vec<u32>,
    /// Front id of each root vertex (vertex-indexed scratch).
    fid: Vec<u32>,
    bitmap: Vec<u64>,
}

const BITMAP_BITS: usize = 1 << 16;

impl Finaliser {
    // Inlined into `build` as before the split into files (see
    // `counting_sort_by`).
    #[inline]
    pub(super) fn new(n: usize) -> Self {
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

    pub(super) fn level(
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
                // On preset levels (`Bfg::build_on_levels`) a vertex may
                // have no neighbour a level lower; BFS levels always do.
                .filter(|&(a, _)| a != NONE)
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
