//! Near-uniform edge-collapse simplification that keeps the topology
//! ([`simplify_uniform`]; docs/segmentation.md#resampling, decision D48).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use bfg::vec3::{cross, dist2, dot, lerp, sub};

use super::classify::{classify, BORDER, LOCKED};
use crate::TriMesh;

const NIL: u32 = u32::MAX;
const DEAD: u8 = 3;

/// Where the vertex that replaces a collapsed interior edge goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Placement {
    /// The edge's midpoint: the most uniform edge lengths.
    Midpoint,
    /// The point of the edge (segment) with the least quadric error
    /// (Garland–Heckbert, planes of the original faces weighted by area):
    /// closer to the surface on curved parts, still on the segment.
    Quadric,
}

/// Settings of [`simplify_uniform`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UniformOptions {
    /// The largest angle, in degrees, by which one collapse may turn the
    /// normal of any face that survives it (default 60). Smaller keeps the
    /// shape more faithfully but may stop above the target.
    pub max_normal_turn_degrees: f64,
    /// Where the new vertex goes (default [`Placement::Midpoint`]).
    pub placement: Placement,
}

impl Default for UniformOptions {
    fn default() -> Self {
        UniformOptions {
            max_normal_turn_degrees: 60.0,
            placement: Placement::Midpoint,
        }
    }
}

/// Why [`simplify_uniform`] stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// The mesh had no more faces than the target: returned as it was.
    Unchanged,
    /// The face count reached the target (it may be one below it: an
    /// interior collapse removes two faces).
    Target,
    /// No legal collapse remained above the target.
    NoLegalCollapse,
}

/// The result of [`simplify_uniform`].
#[derive(Clone, Debug, PartialEq)]
pub struct Simplified {
    /// The simplified mesh (unused vertices dropped, the kept ones and the
    /// faces in their old order).
    pub mesh: TriMesh,
    /// Why it stopped.
    pub stop: Stop,
    /// Edge collapses made.
    pub collapses: usize,
    /// Passes over the edge heap: the first, then one per retry of the
    /// refused edges.
    pub rounds: usize,
}

/// Simplifies `mesh` towards `target_faces` triangles by collapsing the
/// shortest edge first, so the triangles become larger evenly (near
/// uniform edge lengths) rather than where the surface is flat, and the
/// topology never changes. A collapse of edge `uv` is refused when
///
/// - it breaks the link condition (a vertex other than the two opposite
///   ones is a neighbour of both `u` and `v`) or would leave a vertex with
///   fewer than three neighbours: the result stays a 2-manifold with the
///   same genus and components;
/// - it turns the normal of a surviving face by more than
///   [`UniformOptions::max_normal_turn_degrees`] or makes a face
///   degenerate (area ≤ 10⁻¹⁰ of its longest side squared);
/// - both ends are on a boundary: boundary vertices never move and boundary
///   edges are never collapsed, so an open mesh keeps its outline exactly
///   (an interior vertex next to the boundary may collapse onto it);
/// - an end is locked: a vertex of a face with a repeated corner, of an
///   edge with more than two faces or with two faces of opposite
///   orientation, or with more than one fan of faces. Non-manifold or
///   inconsistently oriented parts are thus kept as they are (no panic);
///   the rest is simplified.
///
/// The new vertex is at the midpoint or the segment's quadric optimum
/// ([`UniformOptions::placement`]); next to a boundary, at the boundary
/// vertex. Refused edges are retried, in rounds, after later collapses
/// changed their surroundings, until the target is reached or a round
/// makes no collapse ([`Stop::NoLegalCollapse`]). Ties in length are
/// broken by vertex ids, so the output is the same on every run (the
/// function is sequential; run meshes in parallel for throughput).
///
/// Cost: O(F log F) per round (a binary heap with lazily invalidated
/// entries; flat arrays, no hashing); one round on all 380 PSB meshes.
/// About 3× meshoptimizer's time (docs/segmentation.md#resampling).
/// A `target_faces` at or above the face count returns the mesh unchanged
/// ([`Stop::Unchanged`]); an empty mesh too.
///
/// ```
/// use bfg_mesh::resample::{simplify_uniform, Stop, UniformOptions};
/// let m = bfg_mesh::shapes::torus(40, 20, 2.0, 0.5);
/// let s = simplify_uniform(&m, 400, &UniformOptions::default());
/// assert_eq!(s.stop, Stop::Target);
/// assert!((399..=400).contains(&s.mesh.face_count()));
/// let r = bfg_mesh::report(&s.mesh);
/// assert!(r.is_closed_manifold() && r.genus == vec![Some(1)]);
/// ```
pub fn simplify_uniform(mesh: &TriMesh, target_faces: usize, opts: &UniformOptions) -> Simplified {
    if mesh.face_count() <= target_faces {
        return Simplified {
            mesh: mesh.clone(),
            stop: Stop::Unchanged,
            collapses: 0,
            rounds: 0,
        };
    }
    let mut s = State::new(mesh, opts);
    let stop = s.run(target_faces);
    Simplified {
        mesh: s.output(),
        stop,
        collapses: s.collapses,
        rounds: s.rounds,
    }
}

/// A heap entry: squared length (bits of a non-negative `f64`, which order
/// as the numbers do) and the ends (min, max). An entry is current while
/// both ends are alive and the edge still has that length: a collapse
/// moves the surviving vertex, which changes the lengths of its edges (and
/// re-pushes them), so stale entries are skipped without version stamps.
type Entry = Reverse<(u64, u32, u32)>;

struct State {
    pos: Vec<[f64; 3]>,
    tris: Vec<[u32; 3]>,
    alive: Vec<bool>,
    /// First corner (`3 f + k`) of each vertex, then `next` around it.
    head: Vec<u32>,
    next: Vec<u32>,
    kind: Vec<u8>,
    /// Quadrics (only with [`Placement::Quadric`]).
    quadric: Vec<[f64; 10]>,
    mark: Vec<u32>,
    stamp: u32,
    /// Scratch list of corners (reused, so no allocation per collapse).
    buf: Vec<usize>,
    faces: usize,
    collapses: usize,
    rounds: usize,
    heap: BinaryHeap<Entry>,
    min_cos: f64,
    placement: Placement,
}

impl State {
    fn new(mesh: &TriMesh, opts: &UniformOptions) -> State {
        let n = mesh.vertex_count();
        let tris = mesh.triangles().to_vec();
        let (kind, edges) = classify(n, &tris);
        let mut head = vec![NIL; n];
        let mut next = vec![NIL; 3 * tris.len()];
        for (c, slot) in next.iter_mut().enumerate().rev() {
            let v = tris[c / 3][c % 3] as usize;
            *slot = head[v];
            head[v] = c as u32;
        }
        let quadric = if opts.placement == Placement::Quadric {
            quadrics(mesh)
        } else {
            Vec::new()
        };
        let mut s = State {
            pos: mesh.positions().to_vec(),
            alive: vec![true; tris.len()],
            faces: tris.len(),
            tris,
            head,
            next,
            kind,
            quadric,
            mark: vec![0; n],
            stamp: 0,
            buf: Vec::new(),
            collapses: 0,
            rounds: 0,
            heap: BinaryHeap::new(),
            min_cos: opts.max_normal_turn_degrees.to_radians().cos(),
            placement: opts.placement,
        };
        // Heapify the first entries at once (O(E)), not one push each.
        let first: Vec<Entry> = edges
            .into_iter()
            .filter_map(|(a, b)| s.entry(a, b))
            .collect();
        s.heap = BinaryHeap::from(first);
        s
    }

    /// The heap entry of edge `{a, b}`, unless no collapse of it can be legal.
    fn entry(&self, a: u32, b: u32) -> Option<Entry> {
        let (a, b) = (a.min(b), a.max(b));
        let (ka, kb) = (self.kind[a as usize], self.kind[b as usize]);
        if ka == LOCKED || kb == LOCKED || (ka == BORDER && kb == BORDER) {
            return None;
        }
        let l = dist2(self.pos[a as usize], self.pos[b as usize]);
        Some(Reverse((l.to_bits(), a, b)))
    }

    fn push(&mut self, a: u32, b: u32) {
        if let Some(e) = self.entry(a, b) {
            self.heap.push(e);
        }
    }

    fn run(&mut self, target: usize) -> Stop {
        let mut refused: Vec<(u32, u32)> = Vec::new();
        loop {
            self.rounds += 1;
            let mut progress = false;
            while let Some(Reverse((l, a, b))) = self.heap.pop() {
                if self.faces <= target {
                    return Stop::Target;
                }
                let (ai, bi) = (a as usize, b as usize);
                if self.kind[ai] == DEAD
                    || self.kind[bi] == DEAD
                    || dist2(self.pos[ai], self.pos[bi]).to_bits() != l
                {
                    continue;
                }
                match self.try_collapse(a, b) {
                    Some(true) => progress = true,
                    Some(false) => refused.push((a, b)),
                    None => {}
                }
            }
            if self.faces <= target {
                return Stop::Target;
            }
            if !progress {
                return Stop::NoLegalCollapse;
            }
            for (a, b) in std::mem::take(&mut refused) {
                if self.kind[a as usize] != DEAD && self.kind[b as usize] != DEAD {
                    self.push(a, b);
                }
            }
        }
    }

    /// Drops the dead faces from `v`'s corner list.
    fn compact(&mut self, v: u32) {
        let (mut prev, mut c) = (NIL, self.head[v as usize]);
        while c != NIL {
            let nx = self.next[c as usize];
            if self.alive[c as usize / 3] {
                prev = c;
            } else if prev == NIL {
                self.head[v as usize] = nx;
            } else {
                self.next[prev as usize] = nx;
            }
            c = nx;
        }
    }

    /// The corners of `v` in a reused buffer; hand it back with `self.buf = ..`.
    fn fan(&mut self, v: u32) -> Vec<usize> {
        let mut b = std::mem::take(&mut self.buf);
        b.clear();
        let mut c = self.head[v as usize];
        while c != NIL {
            b.push(c as usize);
            c = self.next[c as usize];
        }
        b
    }

    fn corners(&self, v: u32) -> impl Iterator<Item = usize> + '_ {
        let mut c = self.head[v as usize];
        std::iter::from_fn(move || {
            (c != NIL).then(|| {
                let here = c as usize;
                c = self.next[here];
                here
            })
        })
    }

    /// Two fresh marks `(s, s + 1)`, above every mark in use.
    fn stamps(&mut self) -> (u32, u32) {
        if self.stamp >= u32::MAX - 4 {
            self.mark.fill(0);
            self.stamp = 0;
        }
        self.stamp += 2;
        (self.stamp - 1, self.stamp)
    }

    /// Collapses edge `{a, b}` if that is legal: `Some(true)` done,
    /// `Some(false)` refused (may become legal later), `None` not an edge.
    fn try_collapse(&mut self, a: u32, b: u32) -> Option<bool> {
        // The boundary vertex (if any) survives, in place.
        let (u, v) = if self.kind[b as usize] == BORDER {
            (b, a)
        } else {
            (a, b)
        };
        self.compact(u);
        self.compact(v);
        // Neighbours of u, then those of v: distinct counts and common ones.
        let (su, sv) = self.stamps();
        let mut deg_u = 0usize;
        let fan = self.fan(u);
        for &c in &fan {
            let t = self.tris[c / 3];
            for x in [t[(c + 1) % 3], t[(c + 2) % 3]] {
                if x != v && self.mark[x as usize] != su {
                    self.mark[x as usize] = su;
                    deg_u += 1;
                }
            }
        }
        self.buf = fan;
        let (mut deg_v, mut common) = (0usize, 0usize);
        let mut edge_faces = 0;
        let mut opposite = [NIL; 2];
        let fan = self.fan(v);
        for &c in &fan {
            let t = self.tris[c / 3];
            let (x, y) = (t[(c + 1) % 3], t[(c + 2) % 3]);
            if x == u || y == u {
                if edge_faces < 2 {
                    opposite[edge_faces] = if x == u { y } else { x };
                }
                edge_faces += 1;
            }
            for w in [x, y] {
                if w == u || self.mark[w as usize] == sv {
                    continue;
                }
                if self.mark[w as usize] == su {
                    common += 1;
                }
                self.mark[w as usize] = sv;
                deg_v += 1;
            }
        }
        self.buf = fan;
        if edge_faces == 0 {
            return None;
        }
        // Link condition: the common neighbours are exactly the two
        // opposite vertices; the new vertex keeps ≥ 3 neighbours.
        let border = usize::from(self.kind[u as usize] == BORDER);
        if edge_faces != 2
            || opposite[0] == opposite[1]
            || common != 2
            || deg_u + deg_v - common + border < 3
        {
            return Some(false);
        }
        let p = self.place(u, v);
        if !self.geometry_ok(u, v, p) || !self.geometry_ok(v, u, p) {
            return Some(false);
        }
        // Apply: kill the two faces on the edge, move v's corners to u.
        let fan = self.fan(v);
        for &c in &fan {
            let t = self.tris[c / 3];
            if t.contains(&u) {
                self.alive[c / 3] = false;
                self.faces -= 1;
            }
        }
        self.buf = fan;
        self.compact(v);
        let mut tail = NIL;
        let fan = self.fan(v);
        for &c in &fan {
            self.tris[c / 3][c % 3] = u;
            tail = c as u32;
        }
        self.buf = fan;
        if tail != NIL {
            self.next[tail as usize] = self.head[u as usize];
            self.head[u as usize] = self.head[v as usize];
        }
        self.head[v as usize] = NIL;
        self.kind[v as usize] = DEAD;
        self.pos[u as usize] = p;
        if !self.quadric.is_empty() {
            let qv = self.quadric[v as usize];
            for (q, x) in self.quadric[u as usize].iter_mut().zip(qv) {
                *q += x;
            }
        }
        self.collapses += 1;
        self.compact(u);
        let (s, _) = self.stamps();
        let fan = self.fan(u);
        for &c in &fan {
            let t = self.tris[c / 3];
            for x in [t[(c + 1) % 3], t[(c + 2) % 3]] {
                if self.mark[x as usize] != s {
                    self.mark[x as usize] = s;
                    self.push(u, x);
                }
            }
        }
        self.buf = fan;
        Some(true)
    }

    /// The new position of `u` when `v` collapses into it.
    fn place(&self, u: u32, v: u32) -> [f64; 3] {
        let (pu, pv) = (self.pos[u as usize], self.pos[v as usize]);
        if self.kind[u as usize] == BORDER {
            return pu;
        }
        match self.placement {
            Placement::Midpoint => lerp(pu, pv, 0.5),
            Placement::Quadric => {
                let mut q = self.quadric[u as usize];
                for (x, y) in q.iter_mut().zip(self.quadric[v as usize]) {
                    *x += y;
                }
                let d = sub(pv, pu);
                let ad = apply(&q, d);
                let au = apply(&q, pu);
                let (den, num) = (dot(d, ad), dot(d, au) + dot(d, [q[3], q[6], q[8]]));
                let t = if den > 1e-300 {
                    (-num / den).clamp(0.0, 1.0)
                } else {
                    0.5
                };
                lerp(pu, pv, t)
            }
        }
    }

    /// Whether every face of `x` that is not on edge `{x, y}` keeps a
    /// proper shape when `x` moves to `p`.
    fn geometry_ok(&self, x: u32, y: u32, p: [f64; 3]) -> bool {
        for c in self.corners(x) {
            let t = self.tris[c / 3];
            if t.contains(&y) {
                continue;
            }
            let (q1, q2) = (
                self.pos[t[(c + 1) % 3] as usize],
                self.pos[t[(c + 2) % 3] as usize],
            );
            let old = cross(sub(q1, self.pos[x as usize]), sub(q2, self.pos[x as usize]));
            let new = cross(sub(q1, p), sub(q2, p));
            let longest = dist2(q1, p).max(dist2(q2, p)).max(dist2(q1, q2));
            let n2 = dot(new, new);
            if n2.sqrt() <= 1e-10 * longest {
                return false;
            }
            let o2 = dot(old, old);
            if o2 > 0.0 && dot(old, new) < self.min_cos * (o2 * n2).sqrt() {
                return false;
            }
        }
        true
    }

    fn output(&self) -> TriMesh {
        let mut map = vec![NIL; self.pos.len()];
        let mut positions = Vec::new();
        let mut triangles = Vec::with_capacity(self.faces);
        for (f, t) in self.tris.iter().enumerate() {
            if self.alive[f] {
                triangles.push(*t);
                for &v in t {
                    map[v as usize] = 0;
                }
            }
        }
        for (v, m) in map.iter_mut().enumerate() {
            if *m != NIL {
                *m = positions.len() as u32;
                positions.push(self.pos[v]);
            }
        }
        for t in &mut triangles {
            *t = t.map(|v| map[v as usize]);
        }
        TriMesh::from_parts_unchecked(positions, triangles)
    }
}

/// `A x` for the symmetric 3×3 part of quadric `q`.
fn apply(q: &[f64; 10], x: [f64; 3]) -> [f64; 3] {
    [
        q[0] * x[0] + q[1] * x[1] + q[2] * x[2],
        q[1] * x[0] + q[4] * x[1] + q[5] * x[2],
        q[2] * x[0] + q[5] * x[1] + q[7] * x[2],
    ]
}

/// Per vertex, the sum over its faces of the area-weighted plane quadric
/// `(a², ab, ac, ad, b², bc, bd, c², cd, d²)`.
fn quadrics(mesh: &TriMesh) -> Vec<[f64; 10]> {
    let pos = mesh.positions();
    let mut q = vec![[0.0; 10]; pos.len()];
    for t in mesh.triangles() {
        let [p0, p1, p2] = t.map(|v| pos[v as usize]);
        let n = cross(sub(p1, p0), sub(p2, p0));
        let len = dot(n, n).sqrt();
        if len == 0.0 {
            continue;
        }
        let area = 0.5 * len;
        let [a, b, c] = n.map(|x| x / len);
        let d = -(a * p0[0] + b * p0[1] + c * p0[2]);
        let plane = [
            a * a,
            a * b,
            a * c,
            a * d,
            b * b,
            b * c,
            b * d,
            c * c,
            c * d,
            d * d,
        ];
        for &v in t {
            for (x, y) in q[v as usize].iter_mut().zip(plane) {
                *x += area * y;
            }
        }
    }
    q
}
