//! Algorithm 1: the traversal that builds a [`Bfg`].

use super::finalise::Finaliser;
use super::{Bfg, BfgError, BfgParts};
use crate::graph::{Csr, Graph, NONE};
use crate::grouping::group_by_owner;
use crate::union_find::union;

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
    /// Cost: O(V + E) time apart from the union–find of same-level edges
    /// (O(E log V) in the worst case, near-linear in practice: see
    /// `docs/algorithms.md#cost-of-the-bfg`). Each adjacency list is read
    /// once; front edges are
    /// deduplicated with a bitmap per pair of levels, falling back to a sort
    /// when two adjacent levels hold more than 65,536 front pairs. Memory:
    /// the result keeps about `12 V` bytes (levels, owners, core lists);
    /// AutoBFG's measured peak, two of these plus distillation, is about 28
    /// bytes a vertex beyond the CSR (`tests/memory.rs`).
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

    /// [`Bfg::build`] on the given levels instead of BFS levels
    /// (`crate::levels::banded_levels`, D89): `levels[v]` is [`NONE`] for
    /// unreached vertices, and every edge must join equal or consecutive
    /// levels with every vertex above level 0 connected within its level to
    /// one with a lower neighbour (what `banded_levels` guarantees);
    /// `order` is the reached vertices grouped by increasing level (the
    /// traversal's queue). The fronts are numbered as [`Bfg::build`]
    /// numbers them; `band_width` is recorded ([`Bfg::band_width`]).
    pub(crate) fn build_on_levels(
        g: &Csr,
        seeds: &[usize],
        (levels, order): (&[u32], Vec<u32>),
        band_width: f64,
        group: Option<(&[u32], u32)>,
    ) -> Result<Bfg, BfgError> {
        debug_assert_eq!(levels.len(), g.vertex_count());
        debug_assert!(order
            .windows(2)
            .all(|w| levels[w[0] as usize] <= levels[w[1] as usize]));
        let mut b = Self::traverse(g, seeds, Some((levels, order)), group)?;
        b.set_band_width(band_width);
        Ok(b)
    }

    /// Builds the BFG with fronts numbered per group first: `group[v]` must
    /// be constant on each connected component, and groups are numbered in
    /// the order the fronts should come.
    pub(crate) fn build(
        g: &Csr,
        seeds: &[usize],
        group: Option<(&[u32], u32)>,
    ) -> Result<Bfg, BfgError> {
        Self::traverse(g, seeds, None, group)
    }

    /// The traversal of [`Bfg::build`]; with `preset` levels and their
    /// order the queue is that order and no level is assigned on the way.
    fn traverse(
        g: &Csr,
        seeds: &[usize],
        preset: Option<(&[u32], Vec<u32>)>,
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
        let mut seed_list: Vec<u32> = Vec::with_capacity(seeds.len().min(n));
        let mut queue: Vec<u32> = match preset {
            Some((levels, order)) => {
                for (s, &l) in st.iter_mut().zip(levels) {
                    s[0] = l;
                }
                seed_list.extend(seeds.iter().map(|&s| s as u32));
                order
            }
            None => {
                let mut queue = Vec::with_capacity(n);
                for &s in seeds {
                    if st[s][0] == NONE {
                        st[s][0] = 0;
                        queue.push(s as u32);
                        seed_list.push(s as u32);
                    }
                }
                queue
            }
        };
        seed_list.sort_unstable();
        // Duplicate seeds: BFS levels skip them above, preset levels here.
        seed_list.dedup();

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
        let (core_offsets, core) = group_by_owner(&owner, front_count);
        let group_count = group.map_or(1, |(_, c)| c);
        Ok(Bfg::from_parts(BfgParts {
            seeds: seed_list,
            level,
            owner,
            front_level,
            front_group,
            group_count,
            core_offsets,
            core,
            absorbed_offsets: vec![0; front_count + 1],
            absorbed: Vec::new(),
            edges,
            unreached,
            band_width: 0,
        }))
    }
}

// Inlined as it was when this lived in one module with `build` (callgrind:
// out of line, `build` ran ~2% more instructions).
#[inline]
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bfg::FrontKind;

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
