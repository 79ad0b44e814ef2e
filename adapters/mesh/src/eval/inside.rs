//! Inside tests by the generalised winding number, and the sampling of
//! skeleton edges used to score curve-skeletons (SPEC §7.3, Table 6.1).

use crate::TriMesh;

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
/// let w = bfg_mesh::eval::winding_number(&m, [0.0, 0.0, 0.0]);
/// assert!((w - 1.0).abs() < 1e-12);
/// assert!(bfg_mesh::eval::winding_number(&m, [5.0, 0.0, 0.0]).abs() < 1e-12);
/// ```
pub fn winding_number(mesh: &TriMesh, p: [f64; 3]) -> f64 {
    let sum: f64 = mesh
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| sub(mesh.positions[i as usize], p));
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
/// the direction `a → b` as in `b → a`. For such a mesh the winding number
/// is an integer off the surface and exactly 0 outside its bounding box, so
/// those queries are answered in O(1); any other query costs O(F), the same
/// sum as [`winding_number`] (the same value, to rounding).
///
/// Queries take `&self`, so a caller may run them in parallel. Memory:
/// `72 F` bytes.
///
/// ```
/// use bfg_mesh::eval::InsideTester;
/// let t = InsideTester::new(&bfg_mesh::shapes::tetrahedron());
/// assert!(t.is_closed());
/// assert!(t.is_inside([0.1, 0.0, 0.0]));
/// assert!(!t.is_inside([0.0, 0.0, 3.0]));
/// assert_eq!(t.winding_number([9.0, 9.0, 9.0]), 0.0); // outside the box: no sum
/// ```
#[derive(Clone, Debug)]
pub struct InsideTester {
    corners: Vec<[f64; 9]>,
    closed: bool,
    bbox: Option<([f64; 3], [f64; 3])>,
}

impl InsideTester {
    /// Precomputes the flat triangle array and the closedness check.
    /// Cost O(F log F).
    pub fn new(mesh: &TriMesh) -> InsideTester {
        let corners = mesh
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
                [a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]]
            })
            .collect();
        // Closed chain: per undirected edge, the directed uses cancel.
        let mut sides: Vec<(u64, i8)> = Vec::with_capacity(3 * mesh.triangles.len());
        for t in &mesh.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                if a != b {
                    let key = (u64::from(a.min(b)) << 32) | u64::from(a.max(b));
                    sides.push((key, if a < b { 1 } else { -1 }));
                }
            }
        }
        sides.sort_unstable();
        let mut closed = true;
        let mut k = 0;
        while k < sides.len() {
            let mut sum = 0i64;
            let key = sides[k].0;
            while k < sides.len() && sides[k].0 == key {
                sum += i64::from(sides[k].1);
                k += 1;
            }
            closed &= sum == 0;
        }
        // The box of the triangle corners (unused vertices do not count).
        let bbox = mesh.triangles.first().map(|_| {
            let mut lo = [f64::INFINITY; 3];
            let mut hi = [f64::NEG_INFINITY; 3];
            for t in &mesh.triangles {
                for &i in t {
                    let p = mesh.positions[i as usize];
                    for d in 0..3 {
                        lo[d] = lo[d].min(p[d]);
                        hi[d] = hi[d].max(p[d]);
                    }
                }
            }
            (lo, hi)
        });
        InsideTester {
            corners,
            closed,
            bbox,
        }
    }

    /// Whether the mesh is a closed surface (each edge used equally often in
    /// both directions; a mesh without triangles counts as closed).
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// The generalised winding number at `p` (see [`winding_number`]):
    /// exactly 0 for a closed mesh and `p` outside its bounding box, else the
    /// O(F) sum of solid angles.
    pub fn winding_number(&self, p: [f64; 3]) -> f64 {
        let Some((lo, hi)) = self.bbox else {
            return 0.0;
        };
        if self.closed && (0..3).any(|d| p[d] < lo[d] || p[d] > hi[d]) {
            return 0.0;
        }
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

    /// Whether `p` is inside by SPEC §7.3: winding number `≥ 0.5`. A point on
    /// a flat face of a closed outward-oriented mesh (winding number ½) is
    /// inside. A NaN coordinate gives `false`.
    pub fn is_inside(&self, p: [f64; 3]) -> bool {
        self.winding_number(p) >= 0.5
    }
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
/// let pts: Vec<_> = bfg_mesh::eval::sample_segment([0.0; 3], [1.0, 0.0, 0.0], 0.4).collect();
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
