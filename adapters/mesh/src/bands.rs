//! Where a BFG loses a surface loop (docs/algorithms.md#loops-and-genus):
//! the BFG's fronts and front edges judged through the mesh's **faces**
//! instead of its edges alone.
//!
//! Think of the BFS level as a function on the surface, linear on each
//! triangle. Cut the surface at every half level `i + ½`: the pieces are the
//! *bands* `level⁻¹[i − ½, i + ½]`, one per front (a band deformation-retracts
//! onto its front's full subcomplex: its vertices, the edges and the
//! triangles with every corner at level `i`), and the cuts are closed
//! *curves*, each crossing a ring of edges between one front of level `i` and
//! one of level `i + 1`. The graph with a node per band and an edge per
//! curve is the Reeb graph of the level function with each band shrunk to a
//! point, so on a closed orientable surface of genus `g` (per component)
//!
//! `g = (curves − fronts + components) + Σ_fronts genus(band)`.
//!
//! The BFG keeps a front edge once however many curves join the two fronts,
//! so it misses `curves − pairs` loops (**parallel curves**: a handle whose
//! two sides are spanned by the same pair of fronts), and a front cannot
//! show a handle that lies inside its own band (**band genus**: a handle
//! thinner than one BFS step). [`Bands`] counts both; with the BFG's
//! `loops()` they add up to the genus (a theorem, and what the tests check).

use bfg::{Bfg, Bridge, UnionFind, NONE};

use crate::TriMesh;

/// The band topology of a level function on a mesh ([`bands`]).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Bands {
    /// Fronts: connected components of the subgraph induced by each level.
    pub fronts: usize,
    /// Pairs of fronts (levels `i`, `i + 1`) joined by at least one curve:
    /// the BFG's front edges before distillation.
    pub pairs: usize,
    /// Half-level curves (components of the edges that cross a half level,
    /// joined through the triangles they share).
    pub curves: usize,
    /// `curves − pairs`: loops the BFG loses because it stores a front edge
    /// once.
    pub parallel: usize,
    /// Σ over fronts of the genus of the front's band, `(2 − χ − b) / 2`
    /// with `χ` its full subcomplex's Euler characteristic and `b` its
    /// curves: loops inside one band, which no front edge can show.
    pub band_genus: usize,
    /// The front holding most of the band genus and its genus, if any
    /// (fronts here are numbered by smallest vertex, not the BFG's order).
    pub worst_band: Option<(u32, usize)>,
}

impl Bands {
    /// `parallel + band_genus`: the loops a BFG with these levels has
    /// fewer than the surface (on a closed orientable mesh).
    pub fn lost_loops(&self) -> usize {
        self.parallel + self.band_genus
    }
}

/// The [`Bands`] of `levels` (one per mesh vertex, [`NONE`] for an
/// unreached vertex, as [`bfg::Bfg::levels`] gives them) on `mesh`.
///
/// Only edges and triangles with every corner reached are looked at. The
/// genus formula assumes a closed orientable manifold; on other meshes the
/// counts are still computed (a band whose `(2 − χ − b)` is odd or negative
/// counts `max(0, ⌊·/2⌋)`). Vertices of degenerate triangles (a repeated
/// corner) are handled like any other. Edges of neighbouring levels more than
/// one apart cannot occur in a BFS; if `levels` has them they are ignored.
///
/// Cost: O(V + F log F) (the edges are found by sorting, no hashing).
///
/// # Panics
/// When `levels.len()` differs from the vertex count.
///
/// ```
/// use bfg_mesh::{bands::bands, shapes};
/// let t = shapes::torus(24, 12, 2.0, 0.5);
/// let b = bfg::Bfg::new(&t.graph(), &[0]).unwrap();
/// let k = bands(&t, b.levels());
/// // The BFG's loops plus the lost ones are the genus.
/// assert_eq!(b.loops() + k.lost_loops(), 1);
/// ```
pub fn bands(mesh: &TriMesh, levels: &[u32]) -> Bands {
    scan(mesh, levels).bands
}

/// What [`scan`] finds: the counts, and each curve as `(first crossing
/// edge, low vertex, high vertex, crossing edges)` with the unique edges.
struct Scan {
    bands: Bands,
    /// Per curve: its root edge and the front pair (as front roots).
    curves: Vec<(u32, u32, u32)>,
    /// Unique edges `(a, b)`, `a < b`.
    edges: Vec<(u32, u32)>,
    /// Per unique edge: its curve's root edge, `u32::MAX` if not crossing.
    curve_of: Vec<u32>,
}

fn scan(mesh: &TriMesh, levels: &[u32]) -> Scan {
    let n = mesh.vertex_count();
    assert_eq!(levels.len(), n, "bands: one level per vertex");
    let tris = mesh.triangles();
    let reached = |t: &[u32; 3]| t.iter().all(|&v| levels[v as usize] != NONE);
    // Unique edges: (min, max, triangle) sorted; ids by run.
    let mut sides: Vec<(u32, u32, u32)> = Vec::with_capacity(3 * tris.len());
    for (f, t) in tris.iter().enumerate() {
        if !reached(t) {
            continue;
        }
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            if a != b {
                sides.push((a.min(b), a.max(b), f as u32));
            }
        }
    }
    sides.sort_unstable();
    // Fronts: union-find over flat edges; flat edge count for χ.
    let mut fronts = UnionFind::new(n);
    let mut edge_id = vec![0u32; sides.len()];
    let mut edges: Vec<(u32, u32)> = Vec::new();
    for (i, &(a, b, _)) in sides.iter().enumerate() {
        if i == 0 || (sides[i - 1].0, sides[i - 1].1) != (a, b) {
            edges.push((a, b));
        }
        edge_id[i] = edges.len() as u32 - 1;
    }
    let mut flat_edges = vec![0i64; n];
    for &(a, b) in &edges {
        if levels[a as usize] == levels[b as usize] {
            fronts.union(a as usize, b as usize);
        }
    }
    for &(a, b) in &edges {
        if levels[a as usize] == levels[b as usize] {
            flat_edges[fronts.find(a as usize)] += 1;
        }
    }
    let crossing = |e: usize| {
        let (a, b) = edges[e];
        let (la, lb) = (levels[a as usize], levels[b as usize]);
        la.abs_diff(lb) == 1
    };
    // Curves: crossing edges joined through the triangles that hold two.
    let mut curves = UnionFind::new(edges.len());
    let mut tri_edges: Vec<[u32; 3]> = vec![[u32::MAX; 3]; tris.len()];
    let mut tri_fill = vec![0u8; tris.len()];
    for (i, &(_, _, f)) in sides.iter().enumerate() {
        let k = &mut tri_fill[f as usize];
        tri_edges[f as usize][*k as usize] = edge_id[i];
        *k += 1;
    }
    let mut flat_tris = vec![0i64; n];
    for (f, t) in tris.iter().enumerate() {
        if !reached(t) || tri_fill[f] == 0 {
            continue;
        }
        let es = &tri_edges[f][..tri_fill[f] as usize];
        let cross: Vec<u32> = es
            .iter()
            .copied()
            .filter(|&e| crossing(e as usize))
            .collect();
        for w in cross.windows(2) {
            curves.union(w[0] as usize, w[1] as usize);
        }
        let l = levels[t[0] as usize];
        if tri_fill[f] == 3 && t.iter().all(|&v| levels[v as usize] == l) {
            flat_tris[fronts.find(t[0] as usize)] += 1;
        }
    }
    // One record per curve: (low front, high front), and curves per front.
    let mut curve_pairs: Vec<(u32, u32)> = Vec::new();
    let mut curve_count = vec![0i64; n];
    let mut curve_list: Vec<(u32, u32, u32)> = Vec::new();
    for e in 0..edges.len() {
        if crossing(e) && curves.find(e) == e {
            let (a, b) = edges[e];
            let (lo, hi) = if levels[a as usize] < levels[b as usize] {
                (a, b)
            } else {
                (b, a)
            };
            let (fl, fh) = (fronts.find(lo as usize), fronts.find(hi as usize));
            curve_count[fl] += 1;
            curve_count[fh] += 1;
            curve_pairs.push((fl as u32, fh as u32));
            curve_list.push((e as u32, fl as u32, fh as u32));
        }
    }
    let mut curve_of = vec![u32::MAX; edges.len()];
    for (e, c) in curve_of.iter_mut().enumerate() {
        if crossing(e) {
            *c = curves.find(e) as u32;
        }
    }
    let curve_total = curve_pairs.len();
    curve_pairs.sort_unstable();
    curve_pairs.dedup();
    let mut verts = vec![0i64; n];
    for v in 0..n {
        if levels[v] != NONE {
            verts[fronts.find(v)] += 1;
        }
    }
    let mut out = Bands {
        pairs: curve_pairs.len(),
        curves: curve_total,
        parallel: curve_total - curve_pairs.len(),
        ..Bands::default()
    };
    for r in 0..n {
        if levels[r] == NONE || fronts.find(r) != r {
            continue;
        }
        out.fronts += 1;
        let chi = verts[r] - flat_edges[r] + flat_tris[r];
        let g = ((2 - chi - curve_count[r]) / 2).max(0) as usize;
        out.band_genus += g;
        if g > 0 && out.worst_band.is_none_or(|(_, w)| g > w) {
            out.worst_band = Some((r as u32, g));
        }
    }
    Scan {
        bands: out,
        curves: curve_list,
        edges,
        curve_of,
    }
}

/// The [`Bridge`]s that give a skeleton of `bfg` (built on `mesh`'s vertex
/// graph, distilled or not) the loops its front edges miss as parallel
/// curves ([`Bands::parallel`]): for every pair of fronts joined by `k > 1`
/// half-level curves, one bridge for each curve after the first (by
/// smallest crossing edge), placed at the mean of the curve's crossing-edge
/// midpoints, with their mean distance from it as radius, and joined to the
/// fronts of the distilled `bfg` that hold the curve's two sides
/// ([`Bfg::front_of`]: a trimmed front's curve goes to its anchor). Loops
/// inside one band ([`Bands::band_genus`]) get no bridge. Deterministic;
/// cost as [`bands`].
///
/// # Panics
/// When `bfg` was not built on `mesh`'s vertices (vertex counts differ).
///
/// ```
/// use bfg_mesh::{bands::loop_bridges, shapes};
/// let t = shapes::torus(24, 12, 2.0, 0.5);
/// let b = bfg::Bfg::new(&t.graph(), &[0]).unwrap();
/// assert_eq!(b.loops() + loop_bridges(&t, &b).len(), 1);
/// ```
pub fn loop_bridges(mesh: &TriMesh, bfg: &Bfg) -> Vec<Bridge> {
    let sc = scan(mesh, bfg.levels());
    if sc.bands.parallel == 0 {
        return Vec::new();
    }
    // Curves sorted by front pair, then root edge: all but the first of
    // each pair become bridges.
    let mut cs = sc.curves.clone();
    cs.sort_unstable_by_key(|&(e, lo, hi)| (lo, hi, e));
    let mut extra: Vec<u32> = Vec::new();
    for w in cs.windows(2) {
        if (w[0].1, w[0].2) == (w[1].1, w[1].2) {
            extra.push(w[1].0);
        }
    }
    extra.sort_unstable();
    let pos = mesh.positions();
    let mid = |e: usize| {
        let (a, b) = sc.edges[e];
        let (p, q) = (pos[a as usize], pos[b as usize]);
        [0, 1, 2].map(|k| 0.5 * (p[k] + q[k]))
    };
    let mut sum = vec![[0.0f64; 3]; extra.len()];
    let mut cnt = vec![0usize; extra.len()];
    let slot = |root: u32| extra.binary_search(&root).ok();
    for e in 0..sc.edges.len() {
        if let Some(k) = (sc.curve_of[e] != u32::MAX)
            .then(|| slot(sc.curve_of[e]))
            .flatten()
        {
            let m = mid(e);
            for d in 0..3 {
                sum[k][d] += m[d];
            }
            cnt[k] += 1;
        }
    }
    let centre: Vec<[f64; 3]> = sum
        .iter()
        .zip(&cnt)
        .map(|(s, &c)| s.map(|x| x / c.max(1) as f64))
        .collect();
    let mut rad = vec![0.0f64; extra.len()];
    for e in 0..sc.edges.len() {
        if let Some(k) = (sc.curve_of[e] != u32::MAX)
            .then(|| slot(sc.curve_of[e]))
            .flatten()
        {
            rad[k] += bfg::vec3::dist(mid(e), centre[k]) / cnt[k] as f64;
        }
    }
    extra
        .iter()
        .enumerate()
        .map(|(k, &root)| {
            let (a, b) = sc.edges[root as usize];
            let fa = bfg
                .front_of(a as usize)
                .expect("crossing edges join reached vertices");
            let fb = bfg
                .front_of(b as usize)
                .expect("crossing edges join reached vertices");
            Bridge {
                a: fa.min(fb) as u32,
                b: fa.max(fb) as u32,
                position: centre[k],
                radius: rad[k],
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes;

    /// On every coarse torus (3–13 rings of 3–8 vertices), from two seeds,
    /// the BFG's loops plus the lost ones are the genus, 1: the theorem of
    /// the module doc, on meshes where the BFG loses the loop either way.
    #[test]
    fn lost_loops_complete_the_genus_on_coarse_tori() {
        let (mut parallel, mut band) = (0, 0);
        for major in 3..14 {
            for minor in 3..9 {
                let t = shapes::torus(major, minor, 2.0, 0.3);
                for seed in [0usize, 1] {
                    let b = bfg::Bfg::new(&t.graph(), &[seed]).unwrap();
                    let k = bands(&t, b.levels());
                    assert_eq!(b.loops() + k.lost_loops(), 1, "torus {major}×{minor}");
                    assert_eq!(k.pairs, b.edges().len());
                    assert_eq!(k.fronts, b.front_count());
                    parallel += k.parallel;
                    band += k.band_genus;
                }
            }
        }
        // Both kinds of loss occur among them.
        assert!(parallel > 0 && band > 0);
        let d = shapes::double_torus(3000);
        let b = bfg::Bfg::new(&d.graph(), &[0]).unwrap();
        assert_eq!(b.loops() + bands(&d, b.levels()).lost_loops(), 2);
    }

    /// A torus of 4 rings of 6 vertices: going round the ring takes 4 BFS
    /// steps, thinner than the waves from vertex 0 need to split and meet
    /// again, so one pair of fronts is joined by two curves, one on each
    /// side of the hole (4 fronts, 3 pairs, 4 curves). The BFG has no loop;
    /// one bridge gives it back.
    #[test]
    fn a_thin_torus_gets_its_loop_back_by_a_bridge() {
        let t = shapes::torus(4, 6, 2.0, 0.3);
        let b = bfg::Bfg::new(&t.graph(), &[0]).unwrap();
        let k = bands(&t, b.levels());
        assert_eq!((k.fronts, k.pairs, k.curves), (4, 3, 4));
        assert_eq!((k.parallel, k.band_genus, b.loops()), (1, 0, 0));
        let br = loop_bridges(&t, &b);
        assert_eq!(br.len(), 1);
        assert!(br[0].a != br[0].b && br[0].radius > 0.0);
        let s = bfg::Skeleton::new(&b, t.positions(), &Default::default());
        let s = s.with_bridges(&br);
        assert_eq!((s.node_count(), s.loops()), (5, 1));
        // The analysis adds it by default and not in the literal options.
        use crate::analyse::{analyse, AnalyseOptions};
        // (On SPEC §4's seeds for both: the default's geodesic seeding, D62,
        // gives another BFG.)
        let d = AnalyseOptions {
            seeding: bfg::SeedOptions::default(),
            ..AnalyseOptions::default()
        };
        let a = analyse(&t, &d);
        let l = analyse(&t, &AnalyseOptions::literal());
        assert_eq!(a.analysis.bfg, l.analysis.bfg);
        assert_eq!(
            a.skeleton.loops(),
            a.analysis.bfg.loops() + loop_bridges(&t, &a.analysis.bfg).len()
        );
        assert_eq!(l.skeleton.loops(), l.analysis.bfg.loops());
    }

    #[test]
    fn genus_zero_shapes_lose_nothing() {
        let s = shapes::icosphere(2);
        let b = bfg::Bfg::new(&s.graph(), &[0]).unwrap();
        let k = bands(&s, b.levels());
        assert_eq!(k.lost_loops(), 0);
        assert_eq!(k.pairs, b.edges().len());
        assert_eq!(k.fronts, b.front_count());
    }
}
