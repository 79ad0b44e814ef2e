//! Boundary snapping: a post-process on face labels that re-cuts the band
//! of faces around every boundary between two segments by a minimum cut
//! whose edge costs are cheap on concave creases and expensive on flat or
//! convex surface (docs/segmentation.md#boundary-snapping, decisions
//! D65–D68).
//!
//! The BFG's segment boundaries are level-set fronts: they follow hop
//! distance from the seeds, so they are jagged and cross a limb wherever the
//! BFS happened to reach, not where the shape narrows or folds. People cut
//! along concave creases (necks, armpits), as graph-cut segmentations do
//! (Katz and Tal 2003; Shapira et al. 2008 and CGAL's
//! `segmentation_via_sdf_values`). This module keeps the BFG's decision
//! *which* segments exist and which pairs touch, and moves each boundary
//! within a band whose width is a fraction of the boundary's own length
//! (the local girth), so it is the same on any mesh of the same surface.
//!
//! This reads positions (edge lengths, face normals, centroids, areas); the
//! literal BFG and its distillation never do.

mod maxflow;
mod push_relabel;
mod share;

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use bfg::vec3::{cross, dist, dot, norm, scale, sub};
use bfg::{UnionFind, NONE};

use crate::TriMesh;
use maxflow::Network;
use share::SegmentAreas;

/// Options of [`snap_boundaries`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SnapOptions {
    /// Half-width of the band around a boundary, in units of the boundary's
    /// radius `L / 2π` (`L` its length): faces of the two segments within
    /// this distance of the boundary (along the dual graph, centroid to
    /// centroid) may change sides. A property of the shape: a finer mesh of
    /// the same surface gives the same band. Default 0.75 (decision D94;
    /// 0.5 before, D66).
    pub width: f64,
    /// The factor on a convex edge's turning angle before its cost is taken
    /// (CGAL's SDF segmentation and Shapira et al. use 0.08): convex edges
    /// cost more than concave ones of the same angle. Default 0.08.
    pub convex_factor: f64,
    /// Weight of keeping the current labels: a face that changes sides pays
    /// `stay · area / h` (`h` the band's half-width), so among equally cheap
    /// cuts the current one wins and a cut moves only for a clear crease.
    /// Default 1.0 (decision D99; 0.5 before, D66).
    pub stay: f64,
    /// Read an edge's turning angle per unit of the boundary's radius
    /// instead of as it is (decision D65): `x = θ · r / d` with `d` the
    /// distance of the two face centroids and `r = L / 2π`, so a smooth
    /// surface meshed twice as finely (half the angle across half the
    /// distance) gives the same costs, where the raw angle would make
    /// every edge of a finer mesh look flatter. Default `false` (D66).
    pub curvature: bool,
    /// The largest share of each segment's area a band may hold (decision
    /// D94): the band grows from the boundary in order of distance, and a
    /// side stops growing before its faces in the band would exceed this
    /// share of its segment's area, so a cut moves a boundary at most that
    /// far into a segment and can never shrink one to the few faces a
    /// wide band leaves outside. A share of area, the same on any mesh of
    /// the same surface. `f64::INFINITY` (or NaN) turns the limit off (the
    /// band is then `width` alone). Default 0.6 (decision D99; 0.5 before).
    pub max_share: f64,
    /// The max-flow that finds each band's minimum cut. Both give the same
    /// cut (the smallest source side of the minimum cuts, up to float
    /// round-off); push–relabel is the default because it is the faster
    /// on bands of thousands of faces (decision D73).
    pub solver: MaxFlow,
}

/// The max-flow algorithm of [`SnapOptions::solver`]. (A third,
/// Boykov–Kolmogorov, was measured and removed: it was never faster than
/// push–relabel; decision D73.)
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum MaxFlow {
    /// Dinic's blocking flows (`snap/maxflow.rs`, decision D68): the
    /// reference the benchmark and tests compare with.
    Dinic,
    /// Push–relabel, highest label first with global relabels and gaps
    /// (`snap/push_relabel.rs`, decision D73): the default.
    #[default]
    PushRelabel,
}

impl SnapOptions {
    /// The defaults (decisions D65, D66, D73, D94, D99): width 0.75, convex
    /// factor 0.08, stay 1.0, raw angles, bands of at most 0.6 of each
    /// segment, push–relabel.
    pub const DEFAULT: SnapOptions = SnapOptions {
        width: 0.75,
        convex_factor: 0.08,
        stay: 1.0,
        curvature: false,
        max_share: 0.6,
        solver: MaxFlow::PushRelabel,
    };
}

impl Default for SnapOptions {
    fn default() -> Self {
        SnapOptions::DEFAULT
    }
}

/// The smallest share of π a turning angle is taken as (CGAL's epsilon):
/// a flat edge costs `−ln(5·10⁻⁶) ≈ 12.2` per unit length.
const EPSILON: f64 = 5e-6;

/// The cost per unit length of an edge whose faces turn by `turn` radians
/// (0 flat, π folded back), concave or convex (decision D65): `−ln(max(x,
/// ε))` with `x = turn/π` on a concave edge and `convex_factor · turn/π` on
/// a convex one — Shapira et al.'s and CGAL's weight. In `[0, 12.2]`; NaN
/// turns count as flat.
pub fn crease_cost(turn: f64, concave: bool, convex_factor: f64) -> f64 {
    let x = if turn.is_nan() {
        0.0
    } else {
        turn.clamp(0.0, std::f64::consts::PI) / std::f64::consts::PI
    };
    let x = if concave { x } else { x * convex_factor };
    -(x.max(EPSILON)).ln()
}

/// Faces joined across the manifold edges (exactly two faces on an edge).
/// Only the topology is stored; an edge's cut cost, length and centroid
/// distance, and a face's area, are computed from the positions when a
/// band asks for them (the same arithmetic, so the same bits, as computing
/// them all up front): the bands cover a small share of the faces, and
/// the turning angle's `acos` and the cost's `ln` of every edge were a
/// quarter of the snap. (A per-mesh cache of edge costs,
/// steps and face normals was measured and left out: bands overlap
/// little, and its unpredictable "known yet?" branches and extra memory
/// cost more than the few recomputations.) The share limit's and the stay
/// term's face areas come from [`SegmentAreas`] when it holds them (the
/// same bits).
struct Dual<'m> {
    p: &'m [[f64; 3]],
    tris: &'m [[u32; 3]],
    convex_factor: f64,
    /// `(f, g)`, `f < g`.
    ends: Vec<[u32; 2]>,
    /// The mesh edge's corners.
    corners: Vec<[u32; 2]>,
    /// The edge's side in `f` and in `g` (side `k` runs from corner `k` to
    /// `k + 1`).
    sides: Vec<[u8; 2]>,
    /// CSR over faces: dual edge ids.
    start: Vec<u32>,
    adj: Vec<u32>,
}

fn unit_normal(p: &[[f64; 3]], t: [u32; 3]) -> Option<[f64; 3]> {
    let [a, b, c] = t.map(|i| p[i as usize]);
    let n = cross(sub(b, a), sub(c, a));
    let l = norm(n);
    (l > 0.0 && l.is_finite()).then(|| scale(n, 1.0 / l))
}

/// Every side `(min corner, max corner, face, k)` of the triangles (side
/// `k` runs from corner `k` to `k + 1`; a side with equal corners is left
/// out), in lexicographic order — the order of a full sort, got by a
/// counting sort on the smaller corner and a stable sort of each vertex's
/// few sides by the larger. O(V + F) on a mesh of bounded degree (O(F log d) with `d` the
/// largest degree), no hashing.
fn sorted_sides(vertices: usize, tris: &[[u32; 3]]) -> Vec<(u32, u32, u32, u8)> {
    let side = |t: &[u32; 3], k: usize| (t[k], t[(k + 1) % 3]);
    let mut start = vec![0u32; vertices + 1];
    for t in tris {
        for k in 0..3 {
            let (u, v) = side(t, k);
            if u != v {
                start[u.min(v) as usize + 1] += 1;
            }
        }
    }
    for i in 0..vertices {
        start[i + 1] += start[i];
    }
    let mut sides = vec![(0, 0, 0, 0); start[vertices] as usize];
    let mut fill = start.clone();
    for (f, t) in tris.iter().enumerate() {
        for k in 0..3 {
            let (u, v) = side(t, k);
            if u != v {
                let slot = &mut fill[u.min(v) as usize];
                sides[*slot as usize] = (u.min(v), u.max(v), f as u32, k as u8);
                *slot += 1;
            }
        }
    }
    // Each vertex's sides were filled in order of (face, k): a stable sort
    // by the larger corner alone gives the full order.
    for w in start.windows(2) {
        sides[w[0] as usize..w[1] as usize].sort_by_key(|s| s.1);
    }
    sides
}

impl<'m> Dual<'m> {
    /// O(V + F): sides sorted by their corners; an edge in one face
    /// (open boundary) or in three or more (non-manifold) joins nothing.
    fn new(mesh: &'m TriMesh, convex_factor: f64) -> Dual<'m> {
        let p = mesh.positions();
        let tris = mesh.triangles();
        let sides = sorted_sides(p.len(), tris);
        let mut d = Dual {
            p,
            tris,
            convex_factor,
            ends: Vec::with_capacity(sides.len() / 2),
            corners: Vec::with_capacity(sides.len() / 2),
            sides: Vec::with_capacity(sides.len() / 2),
            start: vec![0; tris.len() + 1],
            adj: Vec::new(),
        };
        let mut i = 0;
        while i < sides.len() {
            let mut j = i + 1;
            while j < sides.len() && sides[j].0 == sides[i].0 && sides[j].1 == sides[i].1 {
                j += 1;
            }
            if j - i == 2 && sides[i].2 != sides[i + 1].2 {
                let (u, v, f, kf) = sides[i];
                let (_, _, g, kg) = sides[i + 1];
                d.ends.push([f, g]);
                d.corners.push([u, v]);
                d.sides.push([kf, kg]);
            }
            i = j;
        }
        for e in &d.ends {
            d.start[e[0] as usize + 1] += 1;
            d.start[e[1] as usize + 1] += 1;
        }
        for f in 0..tris.len() {
            d.start[f + 1] += d.start[f];
        }
        d.adj = vec![0; *d.start.last().unwrap() as usize];
        let mut fill = d.start.clone();
        for (k, e) in d.ends.iter().enumerate() {
            for &f in e {
                d.adj[fill[f as usize] as usize] = k as u32;
                fill[f as usize] += 1;
            }
        }
        d
    }

    /// Edge `e`'s turning angle (0 for a degenerate or misoriented edge)
    /// and whether it is concave. O(1).
    /// Edge `e`'s turning angle (0 for a degenerate or misoriented edge)
    /// and whether it is concave, from the unit normals of its two faces
    /// (`None`: degenerate). O(1).
    fn crease_of(&self, e: usize, nf: Option<[f64; 3]>, ng: Option<[f64; 3]>) -> (f64, bool) {
        let p = self.p;
        let [f, g] = self.ends[e];
        let [kf, kg] = self.sides[e];
        let u = self.corners[e][0];
        let (tf, tg) = (self.tris[f as usize], self.tris[g as usize]);
        // Consistent orientation: f runs the edge one way, g the other.
        let oriented = tf[kf as usize] != tg[kg as usize];
        let opposite = |t: [u32; 3], k: u8| t[(k as usize + 2) % 3];
        match (nf, ng, oriented) {
            (Some(nf), Some(ng), true) => {
                let w = p[opposite(tg, kg) as usize];
                (
                    dot(nf, ng).clamp(-1.0, 1.0).acos(),
                    dot(nf, sub(w, p[u as usize])) > 0.0,
                )
            }
            // Degenerate or misoriented: no crease can be read, flat.
            _ => (0.0, false),
        }
    }

    /// Edge `e`'s turning angle and whether it is concave
    /// ([`Dual::crease_of`] its faces' normals). O(1).
    fn crease(&self, e: usize) -> (f64, bool) {
        let [f, g] = self.ends[e];
        let normal = |f: u32| unit_normal(self.p, self.tris[f as usize]);
        self.crease_of(e, normal(f), normal(g))
    }

    /// Edge `e`'s length × crease cost of its raw angle. O(1).
    fn cap(&self, e: usize) -> f64 {
        let (turn, concave) = self.crease(e);
        self.len(e) * crease_cost(turn, concave, self.convex_factor)
    }

    /// Edge `e`'s length. O(1).
    fn len(&self, e: usize) -> f64 {
        let [u, v] = self.corners[e];
        dist(self.p[u as usize], self.p[v as usize])
    }

    /// The distance of edge `e`'s face centroids (as
    /// [`TriMesh::face_centroids`] computes them). O(1).
    fn step(&self, e: usize) -> f64 {
        let centroid = |f: u32| {
            let [a, b, c] = self.tris[f as usize].map(|i| self.p[i as usize]);
            [0, 1, 2].map(|k| (a[k] + b[k] + c[k]) / 3.0)
        };
        let [f, g] = self.ends[e];
        dist(centroid(f), centroid(g))
    }

    /// Face `f`'s area (as [`TriMesh::face_areas`] computes it). O(1).
    fn area(&self, f: usize) -> f64 {
        let [a, b, c] = self.tris[f].map(|i| self.p[i as usize]);
        0.5 * norm(cross(sub(b, a), sub(c, a)))
    }

    fn edges(&self, f: usize) -> &[u32] {
        &self.adj[self.start[f] as usize..self.start[f + 1] as usize]
    }

    /// The face across edge `e` from `f` (one of its two faces; a dual
    /// edge never joins a face to itself). Branch-free.
    fn other(&self, e: usize, f: usize) -> usize {
        let [a, b] = self.ends[e];
        (a ^ b) as usize ^ f
    }
}

/// One connected piece of the boundary between segments `a < b`: the dual
/// edges between an `a` face and a `b` face, joined when they share a
/// corner.
struct Piece {
    a: u32,
    b: u32,
    edges: Vec<u32>,
}

/// The boundary pieces of `labels`, in order of (pair, smallest edge id).
fn pieces(d: &Dual<'_>, labels: &[u32]) -> Vec<Piece> {
    let mut bound: Vec<(u32, u32, u32)> = Vec::new();
    for (k, &[f, g]) in d.ends.iter().enumerate() {
        let (x, y) = (labels[f as usize], labels[g as usize]);
        if x != y && x != NONE && y != NONE {
            bound.push((x.min(y), x.max(y), k as u32));
        }
    }
    bound.sort_unstable();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bound.len() {
        let mut j = i + 1;
        while j < bound.len() && bound[j].0 == bound[i].0 && bound[j].1 == bound[i].1 {
            j += 1;
        }
        let run = &bound[i..j];
        // Join the pair's edges that share a corner.
        let mut by_corner: Vec<(u32, u32)> = Vec::with_capacity(2 * run.len());
        for (x, &(_, _, e)) in run.iter().enumerate() {
            for c in d.corners[e as usize] {
                by_corner.push((c, x as u32));
            }
        }
        by_corner.sort_unstable();
        let mut uf = UnionFind::new(run.len());
        for w in by_corner.windows(2) {
            if w[0].0 == w[1].0 {
                uf.union(w[0].1 as usize, w[1].1 as usize);
            }
        }
        // Roots are the smallest member (union under the smaller root), so
        // pieces come out in order of their smallest edge id.
        let mut slot = vec![u32::MAX; run.len()];
        let first = out.len();
        for x in 0..run.len() {
            let r = uf.find(x);
            if slot[r] == u32::MAX {
                slot[r] = out.len() as u32;
                out.push(Piece {
                    a: run[0].0,
                    b: run[0].1,
                    edges: Vec::new(),
                });
            }
            out[slot[r] as usize].edges.push(run[x].2);
        }
        debug_assert!(out[first..].iter().all(|p| !p.edges.is_empty()));
        i = j;
    }
    out
}

/// Moves the boundaries between segments onto nearby concave creases.
///
/// For every pair of adjacent segments `a < b` (in increasing order) and
/// every connected piece of their common boundary (in order of its smallest
/// edge), with the labels as the previous pieces left them:
///
/// 1. `L` is the piece's length and `h = width · L / 2π`; the **band** is the
///    faces labelled `a` or `b` within `h` of the boundary, measured along
///    the dual graph (Dijkstra, centroid to centroid, from the faces on the
///    boundary), each side stopping before its faces in the band would
///    exceed [`SnapOptions::max_share`] of its segment's area (D94).
/// 2. The band is re-cut by a **minimum s–t cut** ([`SnapOptions::solver`],
///    push–relabel by default): each dual edge costs its mesh edge's length times
///    [`crease_cost`] of its dihedral angle; band faces next to an `a` face
///    outside the band are tied to the source by that edge's cost, next to a
///    `b` face to the sink; and each band face pays `stay · area / h` for
///    leaving its current label. The source side becomes `a`, the rest `b`.
/// 3. When either segment has no face outside the band (it lies entirely
///    inside), the piece is left as it is.
///
/// Only band faces change, and only between `a` and `b`, so every segment
/// keeps its faces outside every band, and labels stay a partition; `NONE`
/// faces are never touched and never join a band. Faces across an edge
/// with one face (an open boundary) or three or more (non-manifold) are not
/// neighbours here, so such an edge is never part of a cut; a face whose
/// normal cannot be computed (zero area) or an edge whose two faces
/// disagree in orientation counts as flat. Deterministic: a fixed order,
/// Dijkstra ties by face id, arcs in insertion order.
///
/// Cost: O(F) when the labels hold a single segment (nothing to move);
/// otherwise O(V + F) for the dual graph's topology and the segments' areas
/// (a counting sort of the
/// face sides; O(F log d) with `d` the largest vertex degree), then per
/// piece O(B log B) for the band of `B` faces plus the cut (push–relabel,
/// O(B² √B) worst case, a few pushes per face in practice; on the 380 PSB
/// meshes the snap is about 4.6× faster with it than with the Dinic in
/// total, up to 16× on the largest bands). Positions are read only for the bands' faces and edges
/// (crease angles, centroid steps, areas), and the network and solver
/// arrays are reused from piece to piece.
///
/// # Panics
/// If `labels.len()` differs from `mesh.face_count()`.
///
/// ```
/// use bfg_mesh::snap::{snap_boundaries, SnapOptions};
/// // A flat strip of 8 squares cut after the 3rd: nothing to snap to, the
/// // cut stays.
/// let mut p = Vec::new();
/// for i in 0..=8 {
///     p.push([i as f64, 0.0, 0.0]);
///     p.push([i as f64, 1.0, 0.0]);
/// }
/// let t: Vec<[u32; 3]> = (0..8u32)
///     .flat_map(|i| [[2 * i, 2 * i + 2, 2 * i + 1], [2 * i + 1, 2 * i + 2, 2 * i + 3]])
///     .collect();
/// let mesh = bfg_mesh::TriMesh::new(p, t).unwrap();
/// let labels: Vec<u32> = (0..16).map(|f| u32::from(f >= 6)).collect();
/// assert_eq!(snap_boundaries(&mesh, &labels, &SnapOptions::default()), labels);
/// ```
pub fn snap_boundaries(mesh: &TriMesh, labels: &[u32], opts: &SnapOptions) -> Vec<u32> {
    assert_eq!(
        labels.len(),
        mesh.face_count(),
        "snap_boundaries: one label per face expected"
    );
    let mut out = labels.to_vec();
    if opts.width.is_nan() || opts.width <= 0.0 || mesh.face_count() == 0 {
        return out;
    }
    // One segment (besides unlabelled faces): no boundary, no dual needed.
    let first = labels.iter().copied().find(|&l| l != NONE);
    if first.is_none_or(|l| labels.iter().all(|&x| x == l || x == NONE)) {
        return out;
    }
    let d = Dual::new(mesh, opts.convex_factor);
    let nf = mesh.face_count();
    let mut areas = SegmentAreas::new(mesh, labels, opts.max_share);
    let mut live: Vec<u32> = Vec::new();
    let mut distance = vec![f64::INFINITY; nf];
    let mut local = vec![u32::MAX; nf];
    let mut touched: Vec<u32> = Vec::new();
    let mut band: Vec<u32> = Vec::new();
    let mut heap: BinaryHeap<Reverse<(u64, u32)>> = BinaryHeap::new();
    let mut net = Network::new(0);
    let mut solver = push_relabel::PushRelabel::default();
    for piece in pieces(&d, labels) {
        let (a, b) = (piece.a, piece.b);
        // The piece as the labels are now.
        live.clear();
        live.extend(piece.edges.iter().copied().filter(|&e| {
            let [f, g] = d.ends[e as usize];
            let (x, y) = (out[f as usize], out[g as usize]);
            (x == a && y == b) || (x == b && y == a)
        }));
        let length: f64 = live.iter().map(|&e| d.len(e as usize)).sum();
        let h = opts.width * length / std::f64::consts::TAU;
        if !(h > 0.0 && h.is_finite()) {
            continue;
        }
        // 1. The band: Dijkstra from the boundary's faces over a and b.
        for &f in &touched {
            distance[f as usize] = f64::INFINITY;
            local[f as usize] = u32::MAX;
        }
        touched.clear();
        band.clear();
        heap.clear();
        let (limit_a, limit_b) = (areas.limit(a), areas.limit(b));
        let (mut held_a, mut held_b) = (0.0, 0.0);
        let (mut closed_a, mut closed_b) = (false, false);
        for &e in &live {
            for f in d.ends[e as usize] {
                if distance[f as usize] != 0.0 {
                    if distance[f as usize].is_infinite() {
                        touched.push(f);
                    }
                    distance[f as usize] = 0.0;
                    heap.push(Reverse((0, f)));
                }
            }
        }
        while let Some(Reverse((bits, f))) = heap.pop() {
            let df = f64::from_bits(bits);
            let fu = f as usize;
            if df > distance[fu] || local[fu] != u32::MAX {
                continue;
            }
            // The share limit: a side that is full takes no more faces.
            let (held, closed, limit) = if out[fu] == a {
                (&mut held_a, &mut closed_a, limit_a)
            } else {
                (&mut held_b, &mut closed_b, limit_b)
            };
            if *closed {
                continue;
            }
            if limit.is_finite() {
                let area = areas.face(fu).unwrap_or_else(|| d.area(fu));
                if *held + area > limit {
                    *closed = true;
                    continue;
                }
                *held += area;
            }
            local[fu] = band.len() as u32;
            band.push(f);
            for &e in d.edges(fu) {
                let g = d.other(e as usize, fu);
                // A settled face is no nearer through f (steps are not
                // negative): its step need not be computed.
                if (out[g] != a && out[g] != b) || local[g] != u32::MAX {
                    continue;
                }
                let step = d.step(e as usize);
                let dg = df + if step.is_finite() { step } else { 0.0 };
                if dg <= h && dg < distance[g] {
                    if distance[g].is_infinite() {
                        touched.push(g as u32);
                    }
                    distance[g] = dg;
                    heap.push(Reverse((dg.to_bits(), g as u32)));
                }
            }
        }
        // 2. A segment inside the band stays as it is.
        let (mut outside_a, mut outside_b) = (false, false);
        for &f in &band {
            for &e in d.edges(f as usize) {
                let g = d.other(e as usize, f as usize);
                if local[g] == u32::MAX {
                    outside_a |= out[g] == a;
                    outside_b |= out[g] == b;
                }
            }
            if outside_a && outside_b {
                break;
            }
        }
        if !(outside_a && outside_b) {
            continue;
        }
        // 3. The network: band faces, tied to a's and b's faces outside.
        let radius = length / std::f64::consts::TAU;
        let cap = |e: usize| {
            if opts.curvature {
                let step = d.step(e);
                let (turn, concave) = d.crease(e);
                let x = if step > 0.0 {
                    turn * radius / step
                } else {
                    std::f64::consts::PI
                };
                d.len(e) * crease_cost(x, concave, opts.convex_factor)
            } else {
                d.cap(e)
            }
        };
        net.reset(band.len());
        for (x, &f) in band.iter().enumerate() {
            let fu = f as usize;
            for &e in d.edges(fu) {
                let g = d.other(e as usize, fu);
                let y = local[g];
                if y != u32::MAX {
                    if (y as usize) > x {
                        net.edge(x, y as usize, cap(e as usize));
                    }
                } else if out[g] == a {
                    net.link_source(x, cap(e as usize));
                } else if out[g] == b {
                    net.link_sink(x, cap(e as usize));
                }
            }
            let keep = opts.stay * areas.face(fu).unwrap_or_else(|| d.area(fu)) / h;
            if out[fu] == a {
                net.link_source(x, keep);
            } else {
                net.link_sink(x, keep);
            }
        }
        let dinic;
        let side = match opts.solver {
            MaxFlow::Dinic => {
                dinic = net.min_cut();
                &dinic[..]
            }
            MaxFlow::PushRelabel => solver.min_cut(&net),
        };
        for (x, &f) in band.iter().enumerate() {
            let to = if side[x] { a } else { b };
            areas.moved(f as usize, out[f as usize], to);
            out[f as usize] = to;
        }
    }
    out
}

#[cfg(test)]
mod solver_tests;
#[cfg(test)]
mod tests;
