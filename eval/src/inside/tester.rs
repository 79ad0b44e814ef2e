//! [`InsideTester`]: exact winding numbers of a closed mesh by counting
//! certified ray crossings over a grid of triangles, falling back to the
//! solid-angle sum where a crossing is not certain.

use bfg::vec3::sub;
use bfg_mesh::TriMesh;

use super::grid::RayGrid;
use super::predicates::{orient2, orient3, UNDERFLOW_3D};
use super::winding::solid_angle;

/// Answers many winding-number queries on one mesh, exactly.
///
/// [`InsideTester::new`] copies the triangle corners into one flat array
/// (no indirection through the vertex list per query) and checks whether the
/// mesh is a closed surface: every edge `{a, b}` is used as many times in
/// the direction `a → b` as in `b → a`.
///
/// For such a mesh the winding number off the surface is an integer: the
/// signed number of times the ray `p + t·(1, 0, 0)`, `t > 0`, crosses the
/// surface (+1 where it leaves through a triangle facing `+x`, −1 where it
/// enters through one facing `−x`), whatever ray is chosen, as long as it
/// crosses triangles in their interiors. `new` also bins the triangles by
/// their `(y, z)` bounding boxes into a uniform 2D grid of about `F` cells
/// (CSR, no hash map), so a query tests only the few triangles of the ray's
/// cell: O(1) for a mesh of evenly sized triangles, O(F) at worst. The
/// orientation tests are Shewchuk's floating-point predicates with their
/// proven error bounds (widened for underflow): a sign is used only when it
/// is certain, so a counted crossing is a true crossing.
///
/// When a certain answer is not available — the ray passes through (or
/// within rounding of) an edge or vertex, or `p` lies on (or within rounding
/// of) a triangle — that one query falls back to the O(F) sum of solid
/// angles, the same as [`winding_number`](super::winding_number). On the surface it therefore gives
/// the principal value (½ on a flat face…), exactly as [`winding_number`](super::winding_number)
/// does. Off the surface it returns the exact integer. The solid-angle sum
/// equals that integer to rounding, except within rounding of the surface
/// (closer than about 10⁻¹⁵ of the mesh's size), where a triangle's
/// determinant is rounding noise and the sum can be anything; there the
/// tester either falls back to that same sum or, when its crossing count is
/// still certain, returns the exact integer. So [`is_inside`] agrees with
/// `winding_number(mesh, p) >= 0.5` everywhere but, possibly, within
/// rounding of the surface.
///
/// A query outside the bounding box of a closed mesh is exactly 0 in O(1).
/// A mesh that is not closed (or has a non-finite coordinate) is always
/// answered by the O(F) sum.
///
/// Queries take `&self`, so a caller may run them in parallel. Memory:
/// `72 F` bytes of corners plus the grid, `4 (C + 1) + 4 E` bytes for `C ≈ F`
/// cells and `E ≤ 16 F` (cell, triangle) entries.
///
/// [`is_inside`]: InsideTester::is_inside
///
/// ```
/// use bfg_eval::inside::InsideTester;
/// let t = InsideTester::new(&bfg_mesh::shapes::tetrahedron());
/// assert!(t.is_closed());
/// assert!(t.is_inside([0.1, 0.0, 0.0]));
/// assert!(!t.is_inside([0.0, 0.0, 3.0]));
/// assert_eq!(t.winding_number([9.0, 9.0, 9.0]), 0.0); // outside the box: no sum
/// assert_eq!(t.winding_number([0.1, 0.2, 0.3]), 1.0); // one ray crossing
/// ```
#[derive(Clone, Debug)]
pub struct InsideTester {
    pub(super) corners: Vec<[f64; 9]>,
    pub(super) closed: bool,
    pub(super) bbox: Option<([f64; 3], [f64; 3])>,
    /// The ray-casting grid; `None` for an open mesh, an empty one or one
    /// with a non-finite coordinate.
    pub(super) grid: Option<RayGrid>,
}

impl InsideTester {
    /// Precomputes the flat triangle array, the closedness check and, for a
    /// closed mesh with finite coordinates, the ray-casting grid. Cost
    /// O(F + V) time and memory (the grid may be rebuilt coarser a few times
    /// when triangles are large, still O(F) each). Unused vertices do not
    /// count towards the bounding box. A mesh without triangles answers 0
    /// everywhere.
    ///
    /// # Panics
    /// If a triangle names a vertex that does not exist (which
    /// [`TriMesh::new`] rules out).
    pub fn new(mesh: &TriMesh) -> InsideTester {
        let corners: Vec<[f64; 9]> = mesh
            .triangles()
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| mesh.positions()[i as usize]);
                [a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]]
            })
            .collect();
        let closed = is_closed_chain(mesh.triangles(), mesh.vertex_count());
        // The box of the triangle corners (unused vertices do not count).
        let bbox = mesh.triangles().first().map(|_| {
            let mut lo = [f64::INFINITY; 3];
            let mut hi = [f64::NEG_INFINITY; 3];
            for t in mesh.triangles() {
                for &i in t {
                    let p = mesh.positions()[i as usize];
                    for d in 0..3 {
                        lo[d] = lo[d].min(p[d]);
                        hi[d] = hi[d].max(p[d]);
                    }
                }
            }
            (lo, hi)
        });
        let grid = match bbox {
            Some((lo, hi)) if closed => RayGrid::new(&corners, lo, hi),
            _ => None,
        };
        InsideTester {
            corners,
            closed,
            bbox,
            grid,
        }
    }

    /// Whether the mesh is a closed surface (each edge used equally often in
    /// both directions; a mesh without triangles counts as closed). O(1):
    /// decided by [`InsideTester::new`].
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// The generalised winding number at `p` (see [`winding_number`](super::winding_number)).
    ///
    /// For a closed mesh: exactly 0 outside its bounding box; the exact
    /// integer ray-crossing count when the ray's crossings are certain
    /// (almost always; a few triangles tested); otherwise — `p` on or within
    /// rounding of the surface, or the ray through an edge or vertex — the
    /// O(F) sum of solid angles. For an open mesh always the O(F) sum. A NaN
    /// coordinate gives NaN.
    pub fn winding_number(&self, p: [f64; 3]) -> f64 {
        let Some((lo, hi)) = self.bbox else {
            return 0.0;
        };
        if self.closed && (0..3).any(|d| p[d] < lo[d] || p[d] > hi[d]) {
            return 0.0;
        }
        if let Some(w) = self.crossing_number(p) {
            return w as f64;
        }
        self.solid_angle_sum(p)
    }

    /// Whether `p` is inside by the benchmark's rule (docs/benchmark.md#inside-test): winding number `≥ 0.5`. A point on
    /// a flat face of a closed outward-oriented mesh (winding number ½) is
    /// inside. A NaN coordinate gives `false`. Cost as
    /// [`InsideTester::winding_number`].
    pub fn is_inside(&self, p: [f64; 3]) -> bool {
        self.winding_number(p) >= 0.5
    }

    /// The O(F) sum of solid angles over 4π at `p`.
    fn solid_angle_sum(&self, p: [f64; 3]) -> f64 {
        let sum: f64 = self
            .corners
            .iter()
            .map(|t| {
                let a = sub([t[0], t[1], t[2]], p);
                let b = sub([t[3], t[4], t[5]], p);
                let c = sub([t[6], t[7], t[8]], p);
                solid_angle(a, b, c)
            })
            .sum();
        sum / (4.0 * std::f64::consts::PI)
    }

    /// The signed number of crossings of the ray `p + t·(1, 0, 0)`, `t > 0`,
    /// with the triangles (+1 for a triangle whose normal has `x > 0`), when
    /// every test is certain: the ray meets no edge or vertex and `p` is on
    /// no triangle. `None` when not certain, when `p` has a non-finite
    /// coordinate, or when there is no grid (open or non-finite mesh).
    pub(super) fn crossing_number(&self, p: [f64; 3]) -> Option<i64> {
        let g = self.grid.as_ref()?;
        if !p.iter().all(|c| c.is_finite()) {
            return None;
        }
        let (py, pz) = (p[1], p[2]);
        // Coordinate differences are at most `2 · max(|corner|, |p|)`.
        let m = p.iter().fold(g.max_abs, |m, c| m.max(c.abs()));
        let under3 = (2.0 * m + 1.0) * UNDERFLOW_3D;
        let cell = g.cell(py, pz);
        let (s, e) = (g.start[cell] as usize, g.start[cell + 1] as usize);
        let mut w = 0i64;
        for &t in &g.tris[s..e] {
            let c = &self.corners[t as usize];
            // Exact rejection by the closed (y, z) box of the triangle.
            if py < c[1].min(c[4]).min(c[7])
                || py > c[1].max(c[4]).max(c[7])
                || pz < c[2].min(c[5]).min(c[8])
                || pz > c[2].max(c[5]).max(c[8])
            {
                continue;
            }
            // Sides of (py, pz) with respect to the three projected edges;
            // they sum to the projected area 2·n_x.
            let d1 = orient2(c[1], c[2], c[4], c[5], py, pz);
            let d2 = orient2(c[4], c[5], c[7], c[8], py, pz);
            if d1 * d2 < 0 {
                continue; // certainly outside the projected triangle
            }
            let d3 = orient2(c[7], c[8], c[1], c[2], py, pz);
            if d1 * d3 < 0 || d2 * d3 < 0 {
                continue;
            }
            if d1 == 0 || d2 == 0 || d3 == 0 {
                return None; // on (or within rounding of) an edge or vertex
            }
            // Strictly inside: the ray meets the triangle's plane at
            // t = D / n_x with D = det(a − p, b − p, c − p), and n_x has
            // the sign d1.
            let sd = orient3(c, p, under3);
            if sd == 0 {
                return None; // p on (or within rounding of) the triangle
            }
            if sd == d1 {
                w += i64::from(d1);
            }
        }
        Some(w)
    }
}

/// Whether every edge `{a, b}` of `triangles` is used as many times in the
/// direction `a → b` as in `b → a` (edges `a → a` are ignored). The directed
/// edges are bucketed by their smaller end with a counting sort, then each
/// (small) bucket is sorted: O(F + V) time and memory for F triangles on
/// `vertices` vertices (every index must be below `vertices`).
fn is_closed_chain(triangles: &[[u32; 3]], vertices: usize) -> bool {
    let mut start = vec![0usize; vertices + 1];
    let sides = || {
        triangles.iter().flat_map(|t| {
            (0..3)
                .map(move |k| (t[k], t[(k + 1) % 3]))
                .filter(|(a, b)| a != b)
        })
    };
    for (a, b) in sides() {
        start[a.min(b) as usize + 1] += 1;
    }
    for v in 0..vertices {
        start[v + 1] += start[v];
    }
    // The larger end, doubled, plus 1 for the direction small → large.
    let mut other = vec![0u64; start[vertices]];
    let mut next = start.clone();
    for (a, b) in sides() {
        let slot = &mut next[a.min(b) as usize];
        other[*slot] = (u64::from(a.max(b)) << 1) | u64::from(a < b);
        *slot += 1;
    }
    (0..vertices).all(|v| {
        let bucket = &mut other[start[v]..start[v + 1]];
        bucket.sort_unstable();
        bucket.chunk_by(|x, y| x >> 1 == y >> 1).all(|run| {
            let up = run.iter().filter(|&&x| x & 1 == 1).count();
            2 * up == run.len()
        })
    })
}
