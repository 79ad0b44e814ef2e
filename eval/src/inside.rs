//! Inside tests by the generalised winding number, and the sampling of
//! skeleton edges used to score curve-skeletons (SPEC §7.3, Table 6.1).

use bfg_mesh::TriMesh;

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// Signed solid angle of triangle `(a, b, c)` seen from the origin, by the
/// Van Oosterom–Strackee formula
/// `tan(Ω/2) = a·(b×c) / (|a||b||c| + (a·b)|c| + (a·c)|b| + (b·c)|a|)`.
/// Positive when the triangle winds counter-clockwise seen from the origin…
/// i.e. when the origin is on the side opposite its right-hand normal.
/// A triangle whose plane contains the origin contributes 0 (its principal
/// value), which also covers the origin lying on it.
fn solid_angle(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    let cross = [
        b[1] * c[2] - b[2] * c[1],
        b[2] * c[0] - b[0] * c[2],
        b[0] * c[1] - b[1] * c[0],
    ];
    let det = dot(a, cross);
    if det == 0.0 {
        return 0.0;
    }
    let (la, lb, lc) = (norm(a), norm(b), norm(c));
    let den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
    2.0 * det.atan2(den)
}

/// The generalised winding number of `mesh` at `p`: the sum of the signed
/// solid angles of its triangles seen from `p`, divided by 4π (Jacobson et
/// al. 2013), computed exactly (no far-field approximation) by the Van
/// Oosterom–Strackee formula. Cost O(F).
///
/// For a closed, consistently oriented mesh with outward normals
/// (counter-clockwise triangles seen from outside) it is 1 inside, 0 outside
/// (−1 inside if the mesh is oriented inward, k inside k nested shells); for
/// an open or damaged mesh it varies smoothly between, which is the point of
/// the generalisation. SPEC §7.3 counts `p` as inside when it is `≥ 0.5`.
///
/// On the surface itself the triangles whose plane contains `p` contribute
/// 0, which gives the average of the two sides: 1/2 on a flat face of a
/// closed mesh, the interior angle over 2π on an edge, the solid angle over
/// 4π at a vertex (1/8 at a cube corner). Degenerate triangles contribute 0.
/// A mesh without triangles gives 0.
///
/// ```
/// let m = bfg_mesh::shapes::tetrahedron();
/// let w = bfg_eval::inside::winding_number(&m, [0.0, 0.0, 0.0]);
/// assert!((w - 1.0).abs() < 1e-12);
/// assert!(bfg_eval::inside::winding_number(&m, [5.0, 0.0, 0.0]).abs() < 1e-12);
/// ```
pub fn winding_number(mesh: &TriMesh, p: [f64; 3]) -> f64 {
    let sum: f64 = mesh
        .triangles()
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| sub(mesh.positions()[i as usize], p));
            solid_angle(a, b, c)
        })
        .sum();
    sum / (4.0 * std::f64::consts::PI)
}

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
/// angles, the same as [`winding_number`]. On the surface it therefore gives
/// the principal value (½ on a flat face…), exactly as [`winding_number`]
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
    corners: Vec<[f64; 9]>,
    closed: bool,
    bbox: Option<([f64; 3], [f64; 3])>,
    /// The ray-casting grid; `None` for an open mesh, an empty one or one
    /// with a non-finite coordinate.
    grid: Option<RayGrid>,
}

impl InsideTester {
    /// Precomputes the flat triangle array, the closedness check and, for a
    /// closed mesh, the ray-casting grid. Cost O(F + V) time and memory.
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
    /// both directions; a mesh without triangles counts as closed).
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// The generalised winding number at `p` (see [`winding_number`]).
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

    /// Whether `p` is inside by SPEC §7.3: winding number `≥ 0.5`. A point on
    /// a flat face of a closed outward-oriented mesh (winding number ½) is
    /// inside. A NaN coordinate gives `false`.
    pub fn is_inside(&self, p: [f64; 3]) -> bool {
        self.winding_number(p) >= 0.5
    }

    /// The O(F) sum of solid angles over 4π at `p`.
    fn solid_angle_sum(&self, p: [f64; 3]) -> f64 {
        let sum: f64 = self
            .corners
            .iter()
            .map(|t| {
                let a = [t[0] - p[0], t[1] - p[1], t[2] - p[2]];
                let b = [t[3] - p[0], t[4] - p[1], t[5] - p[2]];
                let c = [t[6] - p[0], t[7] - p[1], t[8] - p[2]];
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
    fn crossing_number(&self, p: [f64; 3]) -> Option<i64> {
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

/// Triangles binned by their `(y, z)` bounding boxes into a uniform grid
/// over the mesh's `(y, z)` box, in CSR form.
#[derive(Clone, Debug)]
struct RayGrid {
    /// Lower corner of the grid, `(y, z)`.
    lo: [f64; 2],
    /// Cells per unit length in `y` and `z` (0 for a flat extent).
    scale: [f64; 2],
    /// Cells in `y` and `z`.
    n: [usize; 2],
    /// Cell `iy + n_y · iz` holds `tris[start[cell]..start[cell + 1]]`.
    start: Vec<u32>,
    /// Triangle ids, ascending within each cell.
    tris: Vec<u32>,
    /// Largest absolute corner coordinate, for the underflow allowance of
    /// [`orient3`].
    max_abs: f64,
}

/// At most this many (cell, triangle) entries per triangle on average; a
/// finer grid that would need more is coarsened.
const ENTRIES_PER_TRIANGLE: u64 = 16;

impl RayGrid {
    /// The grid for the triangle `corners` with bounding box `lo..hi`, or
    /// `None` when a coordinate is not finite or there are too many
    /// triangles for `u32` offsets. About one cell per triangle, shaped like
    /// the box; halved in both directions until the entries fit in
    /// [`ENTRIES_PER_TRIANGLE`]` · F`. Cost O(F) per attempt (at most ~30).
    fn new(corners: &[[f64; 9]], lo: [f64; 3], hi: [f64; 3]) -> Option<RayGrid> {
        let f = corners.len();
        if f == 0
            || f as u64 > u64::from(u32::MAX) / ENTRIES_PER_TRIANGLE
            || !corners.iter().flatten().all(|c| c.is_finite())
        {
            return None;
        }
        let ext = [hi[1] - lo[1], hi[2] - lo[2]];
        if !ext.iter().all(|e| e.is_finite()) {
            return None;
        }
        let ff = f as f64;
        let dims = match (ext[0] > 0.0, ext[1] > 0.0) {
            (true, true) => {
                let r = ext[0] / ext[1];
                [(ff * r).sqrt(), (ff / r).sqrt()]
            }
            (true, false) => [ff, 1.0],
            (false, true) => [1.0, ff],
            (false, false) => [1.0, 1.0],
        };
        // `as` saturates (and maps NaN to 0); cells ≈ F, each side in 1..=F.
        let mut n = dims.map(|d| (d.round() as usize).clamp(1, f));
        let max_abs = corners.iter().flatten().fold(0.0f64, |m, c| m.max(c.abs()));
        // The (y, z) box `[y0, y1, z0, z1]` of each triangle.
        let boxes: Vec<[f64; 4]> = corners
            .iter()
            .map(|c| {
                [
                    c[1].min(c[4]).min(c[7]),
                    c[1].max(c[4]).max(c[7]),
                    c[2].min(c[5]).min(c[8]),
                    c[2].max(c[5]).max(c[8]),
                ]
            })
            .collect();
        loop {
            let mut grid = RayGrid {
                lo: [lo[1], lo[2]],
                scale: [0, 1].map(|d| {
                    if ext[d] > 0.0 {
                        n[d] as f64 / ext[d]
                    } else {
                        0.0
                    }
                }),
                n,
                start: Vec::new(),
                tris: Vec::new(),
                max_abs,
            };
            // Cell ranges `[i0, i1, j0, j1]` of each triangle's box.
            let ranges: Vec<[usize; 4]> = boxes
                .iter()
                .map(|b| {
                    [
                        grid.index(0, b[0]),
                        grid.index(0, b[1]),
                        grid.index(1, b[2]),
                        grid.index(1, b[3]),
                    ]
                })
                .collect();
            let entries: u64 = ranges
                .iter()
                .map(|r| ((r[1] - r[0] + 1) * (r[3] - r[2] + 1)) as u64)
                .sum();
            if entries > ENTRIES_PER_TRIANGLE * f as u64 && n != [1, 1] {
                n = n.map(|k| k.div_ceil(2));
                continue;
            }
            // Counting sort of the (cell, triangle) entries.
            let cells = n[0] * n[1];
            let mut start = vec![0u32; cells + 1];
            for r in &ranges {
                for j in r[2]..=r[3] {
                    for i in r[0]..=r[1] {
                        start[i + n[0] * j + 1] += 1;
                    }
                }
            }
            for k in 0..cells {
                start[k + 1] += start[k];
            }
            let mut next = start.clone();
            let mut tris = vec![0u32; entries as usize];
            for (t, r) in ranges.iter().enumerate() {
                for j in r[2]..=r[3] {
                    for i in r[0]..=r[1] {
                        let slot = &mut next[i + n[0] * j];
                        tris[*slot as usize] = t as u32;
                        *slot += 1;
                    }
                }
            }
            grid.start = start;
            grid.tris = tris;
            return Some(grid);
        }
    }

    /// The cell coordinate of `v` along grid axis `d` (0: y, 1: z),
    /// clamped to the grid. Monotone in `v`, so a triangle whose box
    /// contains a point is binned in the point's cell.
    fn index(&self, d: usize, v: f64) -> usize {
        // `as` maps negatives (and NaN) to 0.
        (((v - self.lo[d]) * self.scale[d]) as usize).min(self.n[d] - 1)
    }

    /// The cell of the ray through `(y, z)`.
    fn cell(&self, y: f64, z: f64) -> usize {
        self.index(0, y) + self.n[0] * self.index(1, z)
    }
}

/// Shewchuk's ε: half an ulp of 1, the relative rounding error bound.
const EPS: f64 = f64::EPSILON / 2.0;

/// Bound on the extra absolute error of [`orient2`] from products that
/// underflow (each at most half the smallest subnormal, `2⁻¹⁰⁷⁵`): `2⁻¹⁰⁷²`.
const UNDERFLOW_2D: f64 = 2e-323;

/// Per unit of the largest coordinate difference, the extra absolute error
/// of [`orient3`] from underflowing products: `2⁻¹⁰⁷⁰`.
const UNDERFLOW_3D: f64 = 8e-323;

/// Certain sign of `det` given the error bound: ±1, or 0 when `|det|` does
/// not exceed the bound (also for NaN, or an infinite bound after overflow).
fn certain_sign(det: f64, bound: f64) -> i8 {
    if det > bound {
        1
    } else if det < -bound {
        -1
    } else {
        0
    }
}

/// Sign of the 2D orientation of `(a, b, p)` in the `(y, z)` plane,
/// `(a − p) × (b − p)`: +1 when `p` is to the left of `a → b`, −1 to the
/// right, 0 when not certain (on the line or within rounding of it).
/// Shewchuk's `orient2dfast` with the bound of `orient2d`'s first stage,
/// `(3 + 16ε)ε · permanent`, rounded up to `4ε`, plus underflow.
fn orient2(ay: f64, az: f64, by: f64, bz: f64, py: f64, pz: f64) -> i8 {
    let l = (ay - py) * (bz - pz);
    let r = (az - pz) * (by - py);
    certain_sign(l - r, 4.0 * EPS * (l.abs() + r.abs()) + UNDERFLOW_2D)
}

/// Sign of `det(a − p, b − p, c − p)` for the triangle `c = [a, b, c]`
/// (flattened): positive when `p` is on the side opposite the right-hand
/// normal, 0 when not certain. Shewchuk's `orient3dfast` with the bound
/// `(7 + 56ε)ε · permanent` rounded up to `8ε`, plus `under3` for
/// underflow.
fn orient3(c: &[f64; 9], p: [f64; 3], under3: f64) -> i8 {
    let (adx, ady, adz) = (c[0] - p[0], c[1] - p[1], c[2] - p[2]);
    let (bdx, bdy, bdz) = (c[3] - p[0], c[4] - p[1], c[5] - p[2]);
    let (cdx, cdy, cdz) = (c[6] - p[0], c[7] - p[1], c[8] - p[2]);
    let (bdxcdy, cdxbdy) = (bdx * cdy, cdx * bdy);
    let (cdxady, adxcdy) = (cdx * ady, adx * cdy);
    let (adxbdy, bdxady) = (adx * bdy, bdx * ady);
    let det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
    let permanent = (bdxcdy.abs() + cdxbdy.abs()) * adz.abs()
        + (cdxady.abs() + adxcdy.abs()) * bdz.abs()
        + (adxbdy.abs() + bdxady.abs()) * cdz.abs();
    certain_sign(det, 8.0 * EPS * permanent + under3)
}

/// Evenly spaced samples of the segment from `a` to `b`, both ends included,
/// at most `step` apart: with `L = |b − a|` and `m = ⌈L / step⌉`, the
/// `m + 1` points `a + (i/m)(b − a)` for `i = 0, …, m` (the last is `b`
/// exactly). When `L` is an exact multiple of `step` they are exactly `step`
/// apart; otherwise slightly closer, and there are as many as sampling "every
/// `step` from `a`, plus `b`" would give. A zero-length segment (or one with
/// a non-finite coordinate) yields only `a`.
///
/// SPEC §7.3 samples every skeleton edge with `step` = 1/128 of the mesh's
/// bounding-box diagonal; the nodes are included, so a node shared by several
/// edges is produced once per edge.
///
/// Lazy: O(1) memory whatever the count.
///
/// # Panics
/// If `step` is not a positive finite number.
///
/// ```
/// let pts: Vec<_> = bfg_eval::inside::sample_segment([0.0; 3], [1.0, 0.0, 0.0], 0.4).collect();
/// assert_eq!(pts, vec![[0.0, 0.0, 0.0], [1.0 / 3.0, 0.0, 0.0], [2.0 / 3.0, 0.0, 0.0], [1.0, 0.0, 0.0]]);
/// ```
pub fn sample_segment(
    a: [f64; 3],
    b: [f64; 3],
    step: f64,
) -> impl ExactSizeIterator<Item = [f64; 3]> {
    assert!(
        step.is_finite() && step > 0.0,
        "sample_segment: step must be positive and finite, got {step}"
    );
    let d = sub(b, a);
    let len = norm(d);
    let m = if len.is_finite() && len > 0.0 {
        // `as` saturates; keep room for the `+ 1`.
        ((len / step).ceil() as usize).clamp(1, usize::MAX - 1)
    } else {
        0
    };
    (0..m + 1).map(move |i| {
        if i == m {
            if m == 0 {
                a
            } else {
                b
            }
        } else {
            let t = i as f64 / m as f64;
            [a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]]
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use bfg_mesh::shapes;
    use proptest::prelude::*;

    /// SplitMix64: a small deterministic generator of uniform `[0, 1)`.
    struct Rng(u64);

    impl Rng {
        fn next_u64(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
        fn unit(&mut self) -> f64 {
            (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
        }
        fn below(&mut self, n: usize) -> usize {
            (self.next_u64() % n as u64) as usize
        }
    }

    fn scaled(mesh: &TriMesh, s: f64) -> TriMesh {
        TriMesh::new(
            mesh.positions().iter().map(|p| p.map(|c| c * s)).collect(),
            mesh.triangles().to_vec(),
        )
        .unwrap()
    }

    fn reversed(mesh: &TriMesh) -> TriMesh {
        let (p, mut t) = mesh.clone().into_parts();
        for t in &mut t {
            t.swap(1, 2);
        }
        TriMesh::new(p, t).unwrap()
    }

    /// The disjoint union of two meshes.
    fn union(a: &TriMesh, b: &TriMesh) -> TriMesh {
        let n = a.vertex_count() as u32;
        let (mut p, mut t) = a.clone().into_parts();
        p.extend_from_slice(b.positions());
        t.extend(b.triangles().iter().map(|t| t.map(|i| i + n)));
        TriMesh::new(p, t).unwrap()
    }

    /// Query points of every kind on and around `mesh`: uniform in its box
    /// grown by 10 %, at grid-aligned and round coordinates, on the lines
    /// through vertices and edge midpoints along x (the ray then passes
    /// through a vertex or an edge), exactly on vertices, edge midpoints and
    /// centroids, and 10⁻⁷ of the box diagonal off the centroids along the
    /// normal. With each point, whether it is on the surface to rounding
    /// (vertex, edge midpoint, centroid).
    fn probe_points(
        mesh: &TriMesh,
        t: &InsideTester,
        n: usize,
        seed: u64,
    ) -> Vec<([f64; 3], bool)> {
        let mut rng = Rng(seed);
        let (lo, hi) = t.bbox.unwrap();
        let grow = |d: usize| 0.1 * (hi[d] - lo[d]);
        let uniform = |rng: &mut Rng, d: usize| {
            lo[d] - grow(d) + (hi[d] - lo[d] + 2.0 * grow(d)) * rng.unit()
        };
        let mut pts = Vec::with_capacity(n);
        while pts.len() < n {
            let tri = mesh.triangles()[rng.below(mesh.triangles().len())];
            let [a, b, c] = tri.map(|i| mesh.positions()[i as usize]);
            let k = rng.below(3);
            let (u, v) = ([a, b, c][k], [a, b, c][(k + 1) % 3]);
            let mid = [0, 1, 2].map(|d| 0.5 * (u[d] + v[d]));
            let x = uniform(&mut rng, 0);
            let kind = rng.below(9);
            let mut surface = kind == 7;
            let p = match kind {
                0 | 1 => [0, 1, 2].map(|d| uniform(&mut rng, d)),
                2 => {
                    // On the cell boundaries of the grid.
                    let g = t.grid.as_ref().unwrap();
                    let yz = [0, 1].map(|d| {
                        let k = rng.below(g.n[d] + 1) as f64;
                        if g.scale[d] > 0.0 {
                            g.lo[d] + k / g.scale[d]
                        } else {
                            g.lo[d]
                        }
                    });
                    [x, yz[0], yz[1]]
                }
                // Round coordinates (multiples of 1/8 and 0.1).
                3 => [0, 1, 2].map(|d| (uniform(&mut rng, d) * 8.0).round() / 8.0),
                4 => [0, 1, 2].map(|d| (uniform(&mut rng, d) * 10.0).round() / 10.0),
                5 => [x, u[1], u[2]],
                6 => [x, mid[1], mid[2]],
                7 => [u, mid][rng.below(2)],
                _ => {
                    let g = [0, 1, 2].map(|d| (a[d] + b[d] + c[d]) / 3.0);
                    let nrm = [
                        (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
                        (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
                        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]),
                    ];
                    let len = norm(nrm);
                    let diag = norm(sub(hi, lo));
                    let off = [0.0, 1e-7, -1e-7][rng.below(3)] * diag / len.max(1e-300);
                    surface = off == 0.0;
                    [0, 1, 2].map(|d| g[d] + off * nrm[d])
                }
            };
            pts.push((p, surface));
        }
        pts
    }

    /// Checks the tester against the plain solid-angle sum at every probe
    /// point, and its crossing count against the count along another ray
    /// (the y axis: the same mesh with its coordinates rotated). Off the
    /// surface the sum must give the same `is_inside` and, where the ray
    /// answered, the same integer to 10⁻⁶. On the surface (to rounding) the
    /// sum is only trusted where the tester fell back to it: there a
    /// triangle's determinant is rounding noise and the sum may be anything,
    /// while a certain ray count is exact. Returns how many queries the ray
    /// answered.
    fn check_against_the_sum(mesh: &TriMesh, n: usize, seed: u64) -> usize {
        let t = InsideTester::new(mesh);
        assert!(t.is_closed() && t.grid.is_some());
        let rotated = TriMesh::new(
            mesh.positions()
                .iter()
                .map(|p| [p[1], p[2], p[0]])
                .collect(),
            mesh.triangles().to_vec(),
        )
        .unwrap();
        let t_y = InsideTester::new(&rotated);
        let mut by_ray = 0;
        for (p, surface) in probe_points(mesh, &t, n, seed) {
            let want = winding_number(mesh, p);
            let got = t.winding_number(p);
            let ray = t.crossing_number(p);
            if let (Some(w), Some(v)) = (ray, t_y.crossing_number([p[1], p[2], p[0]])) {
                assert_eq!(w, v, "x and y rays at {p:?}");
            }
            match ray {
                Some(w) => {
                    by_ray += 1;
                    assert_eq!(got, w as f64);
                    if !surface {
                        assert!((got - want).abs() < 1e-6, "at {p:?}: {got} vs {want}");
                        assert_eq!(t.is_inside(p), want >= 0.5, "at {p:?}");
                    }
                }
                None => {
                    let inside = t
                        .bbox
                        .is_some_and(|(lo, hi)| (0..3).all(|d| lo[d] <= p[d] && p[d] <= hi[d]));
                    if inside {
                        // The same sum in the same order: bit for bit.
                        assert_eq!(got.to_bits(), want.to_bits(), "at {p:?}");
                    } else {
                        assert_eq!(got, 0.0);
                        assert!(want.abs() < 1e-9, "at {p:?}: {want}");
                    }
                }
            }
        }
        by_ray
    }

    #[test]
    fn underflow_allowances_are_the_intended_subnormals() {
        assert_eq!(UNDERFLOW_2D.to_bits(), 4); // 2⁻¹⁰⁷²
        assert_eq!(UNDERFLOW_3D.to_bits(), 16); // 2⁻¹⁰⁷⁰
        assert_eq!(EPS, 2f64.powi(-53));
    }

    #[test]
    fn crossings_of_the_tetrahedron() {
        // Vertices (±1, ±1, ±1) with an even number of minus signs: the
        // (y, z) projection is the square [−1, 1]², the edges project to its
        // sides and its diagonals y = ±z.
        let m = shapes::tetrahedron();
        let t = InsideTester::new(&m);
        // Inside: the ray leaves through one face facing +x.
        assert_eq!(t.crossing_number([0.1, 0.2, 0.3]), Some(1));
        // Outside the solid (x + y + z < −1) but in the box: in and out.
        assert_eq!(t.crossing_number([-0.9, -0.8, -0.7]), Some(0));
        assert_eq!(t.winding_number([-0.9, -0.8, -0.7]), 0.0);
        // Right of the solid: no crossing.
        assert_eq!(t.crossing_number([0.99, 0.2, -0.3]), Some(0));
        // On the diagonal y = z the ray meets edges: the sum decides.
        assert_eq!(t.crossing_number([-0.9, -0.9, -0.9]), None);
        assert!(t.winding_number([-0.9, -0.9, -0.9]).abs() < 1e-12);
        assert_eq!(t.crossing_number([0.0, 0.0, 0.0]), None);
        assert!((t.winding_number([0.0, 0.0, 0.0]) - 1.0).abs() < 1e-12);
        // A vertex: the principal value, the solid angle of the corner
        // (arccos(23/27) of the sphere, 1/4π·(3 arccos(1/3) − π)).
        assert_eq!(t.crossing_number([1.0, 1.0, 1.0]), None);
        let corner =
            (3.0 * (1.0f64 / 3.0).acos() - std::f64::consts::PI) / (4.0 * std::f64::consts::PI);
        assert!((t.winding_number([1.0, 1.0, 1.0]) - corner).abs() < 1e-12);
        // NaN: no ray, and the sum is NaN.
        assert_eq!(t.crossing_number([f64::NAN, 0.1, 0.2]), None);
        assert!(t.winding_number([0.1, f64::NAN, 0.2]).is_nan());
        assert!(!t.is_inside([0.1, 0.2, f64::NAN]));
    }

    #[test]
    fn nested_inverted_and_overlapping_shells() {
        let outer = shapes::icosphere(2);
        let inner = scaled(&outer, 0.5);
        let p_core = [0.011, 0.023, 0.037];
        let p_shell = [0.013, 0.71, 0.029];
        let two = InsideTester::new(&union(&outer, &inner));
        assert_eq!(two.winding_number(p_core), 2.0);
        assert_eq!(two.winding_number(p_shell), 1.0);
        let hollow = InsideTester::new(&union(&outer, &reversed(&inner)));
        assert_eq!(hollow.winding_number(p_core), 0.0);
        assert!(!hollow.is_inside(p_core));
        assert_eq!(hollow.winding_number(p_shell), 1.0);
        let inverted = InsideTester::new(&reversed(&outer));
        assert_eq!(inverted.winding_number(p_core), -1.0);
        // A self-intersecting torus (tube radius 1 > centre radius ½):
        // near the axis the tube and its part turned inside out past the
        // axis cancel (+1 − 1); within the tube elsewhere, 1.
        let m = shapes::torus(32, 16, 0.5, 1.0);
        let t = InsideTester::new(&m);
        for (p, w) in [
            ([0.001, 0.002, 0.003], 0),
            ([0.201, 0.002, 0.003], 0),
            ([0.701, 0.002, 0.003], 1),
        ] {
            assert_eq!(t.crossing_number(p), Some(w));
            assert!((winding_number(&m, p) - w as f64).abs() < 1e-9);
        }
    }

    #[test]
    fn on_the_surface_the_sum_gives_the_principal_value() {
        let m = shapes::icosphere(1);
        let t = InsideTester::new(&m);
        for (i, &v) in m.positions().iter().enumerate() {
            assert_eq!(t.crossing_number(v), None, "vertex {i}");
            // The same sum in the same order: bit for bit.
            assert_eq!(t.winding_number(v), winding_number(&m, v));
        }
        // A point exactly on a face: ½.
        let sq = shapes::tetrahedron();
        let t = InsideTester::new(&sq);
        // On the face x + y + z = −1 through (1, −1, −1), (−1, 1, −1),
        // (−1, −1, 1), strictly inside it.
        let p = [-0.5, -0.25, -0.25];
        assert_eq!(t.crossing_number(p), None);
        assert!((t.winding_number(p) - 0.5).abs() < 1e-12);
        assert!(t.is_inside(p));
    }

    #[test]
    fn many_large_triangles_coarsen_the_grid() {
        // The tetrahedron 100 times over: a closed chain, winding number 100
        // inside; each face's box is half or all of the (y, z) square, so
        // the 20 × 20 grid would need 1 000 (cell, triangle) entries per
        // triangle and is halved to 3 × 3.
        let tet = shapes::tetrahedron();
        let mut m = tet.clone();
        for _ in 1..100 {
            m = union(&m, &tet);
        }
        let t = InsideTester::new(&m);
        let g = t.grid.as_ref().unwrap();
        assert_eq!(g.n, [3, 3]);
        assert!(g.tris.len() <= 16 * m.face_count());
        assert_eq!(t.winding_number([0.1, 0.2, 0.3]), 100.0);
        assert!((winding_number(&m, [0.1, 0.2, 0.3]) - 100.0).abs() < 1e-9);
    }

    #[test]
    fn the_grid_bins_every_triangle_under_its_box() {
        let m = shapes::torus(40, 12, 2.0, 0.5);
        let t = InsideTester::new(&m);
        let g = t.grid.as_ref().unwrap();
        // About F = 960 cells, shaped like the 5 × 1 (y, z) box:
        // √(960 · 5) ≈ 69 by √(960 / 5) ≈ 14.
        assert_eq!(g.n, [69, 14]);
        assert_eq!(g.start.len(), 69 * 14 + 1);
        assert_eq!(*g.start.last().unwrap() as usize, g.tris.len());
        for (k, c) in t.corners.iter().enumerate() {
            for v in 0..3 {
                let cell = g.cell(c[3 * v + 1], c[3 * v + 2]);
                let list = &g.tris[g.start[cell] as usize..g.start[cell + 1] as usize];
                assert!(list.binary_search(&(k as u32)).is_ok());
            }
        }
    }

    #[test]
    fn open_and_non_finite_meshes_have_no_grid() {
        let (p, mut t) = shapes::icosphere(1).into_parts();
        t.pop();
        let open = TriMesh::new(p, t).unwrap();
        let t = InsideTester::new(&open);
        assert!(!t.is_closed() && t.grid.is_none());
        assert_eq!(t.crossing_number([0.0; 3]), None);
        let w = winding_number(&open, [0.01, 0.02, 0.03]);
        assert_eq!(t.winding_number([0.01, 0.02, 0.03]), w);
        assert!(w > 0.9 && w < 1.0);
        // A non-finite coordinate cannot reach the tester: TriMesh refuses it.
        let (mut p, t) = shapes::tetrahedron().into_parts();
        p[0][1] = f64::INFINITY;
        assert!(TriMesh::new(p, t).is_err());
        assert!(InsideTester::new(&TriMesh::default()).grid.is_none());
    }

    #[test]
    fn exact_power_of_two_scaling_keeps_the_crossings() {
        // Scaling by 2^k is exact, so every certain answer must agree with
        // the unscaled mesh; where products underflow (2^-500) the tester
        // may only give up.
        let m = shapes::figure(1500);
        let t = InsideTester::new(&m);
        let pts = probe_points(&m, &t, 500, 7);
        for k in [-300, -500, 300] {
            let s = 2f64.powi(k);
            let ts = InsideTester::new(&scaled(&m, s));
            let mut certain = 0;
            for (p, _) in &pts {
                let w = ts.crossing_number(p.map(|c| c * s));
                if let Some(w) = w {
                    certain += 1;
                    assert_eq!(Some(w), t.crossing_number(*p), "2^{k} at {p:?}");
                }
            }
            assert!(k == -500 || certain > 300, "2^{k}: {certain}");
        }
    }

    #[test]
    fn built_in_shapes_agree_with_the_sum() {
        for (name, m, n) in [
            ("tetrahedron", shapes::tetrahedron(), 300),
            ("icosphere", shapes::icosphere(2), 600),
            ("torus", shapes::torus(32, 12, 2.0, 0.5), 600),
            (
                "self-intersecting torus",
                shapes::torus(24, 12, 0.5, 1.0),
                600,
            ),
            ("figure", shapes::figure(1500), 600),
            ("double torus", shapes::double_torus(1500), 600),
        ] {
            let by_ray = check_against_the_sum(&m, n, 1);
            // The uniform points (2/9 of them) nearly all go by the ray.
            assert!(by_ray > n / 5, "{name}: {by_ray} of {n} by the ray");
        }
    }

    /// Ten Princeton benchmark meshes (evenly spaced in id order), 2 000
    /// probe points each. Needs the data ([`crate::data`]) and a release
    /// build: `cargo test --release -p bfg-eval -- --ignored psb`.
    #[test]
    #[ignore = "needs the benchmark data and a release build"]
    fn psb_meshes_agree_with_the_sum() {
        let Some(dir) = crate::data::psb_or_skip("psb_meshes_agree_with_the_sum") else {
            return;
        };
        let off = dir.join("off");
        let mut ids: Vec<u64> = std::fs::read_dir(&off)
            .unwrap()
            .filter_map(|e| {
                e.ok()?
                    .file_name()
                    .to_str()?
                    .strip_suffix(".off")?
                    .parse()
                    .ok()
            })
            .collect();
        ids.sort_unstable();
        assert!(ids.len() >= 10, "fewer than 10 meshes in {off:?}");
        let (mut total, mut by_ray) = (0, 0);
        for &id in ids.iter().step_by(ids.len() / 10).take(10) {
            let path = off.join(format!("{id}.off"));
            let m = bfg_mesh::read::read_mesh(&path, &Default::default()).unwrap();
            by_ray += check_against_the_sum(&m, 2000, id);
            total += 2000;
        }
        eprintln!("{by_ray} of {total} queries answered by the ray");
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        #[test]
        fn is_inside_matches_the_sum_on_the_figure(
            x in -5.0f64..5.0, y in -1.5f64..1.5, z in -6.0f64..4.5, snap in 0u32..4
        ) {
            static FIGURE: std::sync::OnceLock<(TriMesh, InsideTester)> =
                std::sync::OnceLock::new();
            let (m, t) = FIGURE.get_or_init(|| {
                let m = shapes::figure(1500);
                let t = InsideTester::new(&m);
                (m, t)
            });
            // Snap some coordinates to the figure's vertex coordinates.
            let v = m.positions()[((x.to_bits() >> 12) % m.vertex_count() as u64) as usize];
            let p = match snap {
                0 => [x, y, z],
                1 => [x, v[1], z],
                2 => [x, v[1], v[2]],
                _ => [v[0], y, v[2]],
            };
            let want = winding_number(m, p);
            prop_assert_eq!(t.is_inside(p), want >= 0.5);
            if let Some(w) = t.crossing_number(p) {
                prop_assert!((w as f64 - want).abs() < 1e-6);
            }
        }
    }
}
