//! Built-in example meshes: closed, manifold, consistently (outward) wound
//! triangle meshes, all deterministic.
//!
//! - [`tetrahedron`] and [`icosphere`]: spheres (genus 0).
//! - [`torus`] (genus 1) and [`double_torus`] (genus 2).
//! - [`figure`]: an articulated figure — torso, head, two arms, two legs —
//!   and [`star`]: a flat star with any number of arms; both genus 0, made
//!   for segmentation and skeleton tests and benchmarks.
//!
//! The organic shapes ([`figure`], [`star`], [`double_torus`]) are modelled
//! as a coarse closed quad mesh (a union of unit cubes, or a thickened planar
//! star), smoothed by Catmull–Clark subdivision (at most three levels), then
//! refined to the requested vertex budget `size` by cutting each quad into a
//! grid whose resolution follows the length of its edges, so triangles stay
//! close to isotropic. Their vertex count is close to `size` (see each
//! function) and grows linearly with it; cost is O(size) time and memory.

use crate::TriMesh;

/// A regular tetrahedron (4 vertices, 4 faces), the smallest closed mesh.
///
/// ```
/// let m = bfg_mesh::shapes::tetrahedron();
/// assert_eq!((m.vertex_count(), m.face_count()), (4, 4));
/// ```
pub fn tetrahedron() -> TriMesh {
    TriMesh {
        positions: vec![
            [1.0, 1.0, 1.0],
            [1.0, -1.0, -1.0],
            [-1.0, 1.0, -1.0],
            [-1.0, -1.0, 1.0],
        ],
        triangles: vec![[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]],
    }
}

/// The unit icosphere: a regular icosahedron whose faces are split into four
/// `subdivisions` times, new vertices pushed onto the unit sphere.
///
/// `10 · 4^s + 2` vertices and `20 · 4^s` faces for `s = subdivisions`
/// (`s = 0` is the icosahedron; 5 gives 10 242 vertices, 8 gives 655 362).
/// Cost O(F log F) for the final face count F.
///
/// # Panics
/// When `subdivisions > 14` (the vertex ids would overflow `u32`).
///
/// ```
/// let m = bfg_mesh::shapes::icosphere(2);
/// assert_eq!((m.vertex_count(), m.face_count()), (162, 320));
/// ```
pub fn icosphere(subdivisions: u32) -> TriMesh {
    assert!(
        subdivisions <= 14,
        "icosphere: at most 14 subdivisions (the vertex count must fit in u32)"
    );
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let mut positions = Vec::with_capacity(12);
    for a in [-1.0, 1.0] {
        for b in [-phi, phi] {
            positions.push([0.0, a, b]);
            positions.push([a, b, 0.0]);
            positions.push([b, 0.0, a]);
        }
    }
    // The faces are the triples of mutually adjacent vertices (edge length
    // 2), wound outward.
    let close = |i: usize, j: usize| dist2(positions[i], positions[j]) < 4.5;
    let mut triangles = Vec::with_capacity(20);
    for i in 0..12 {
        for j in i + 1..12 {
            for k in j + 1..12 {
                if close(i, j) && close(j, k) && close(i, k) {
                    let [a, b, c] = [positions[i], positions[j], positions[k]];
                    let n = cross(sub(b, a), sub(c, a));
                    let t = [i as u32, j as u32, k as u32];
                    triangles.push(if dot(n, a) > 0.0 {
                        t
                    } else {
                        [t[0], t[2], t[1]]
                    });
                }
            }
        }
    }
    for p in positions.iter_mut() {
        *p = normalize(*p);
    }
    let mut mesh = TriMesh {
        positions,
        triangles,
    };
    for _ in 0..subdivisions {
        mesh = split_in_four(&mesh);
    }
    mesh
}

/// One 1-to-4 split of every face, midpoints projected to the unit sphere.
fn split_in_four(m: &TriMesh) -> TriMesh {
    let key = |a: u32, b: u32| (u64::from(a.min(b)) << 32) | u64::from(a.max(b));
    let mut keys: Vec<u64> = m
        .triangles
        .iter()
        .flat_map(|t| [key(t[0], t[1]), key(t[1], t[2]), key(t[2], t[0])])
        .collect();
    keys.sort_unstable();
    keys.dedup();
    let nv = m.positions.len();
    let mut positions = Vec::with_capacity(nv + keys.len());
    positions.extend_from_slice(&m.positions);
    positions.extend(keys.iter().map(|&k| {
        let (a, b) = ((k >> 32) as usize, (k & 0xffff_ffff) as usize);
        normalize(add(m.positions[a], m.positions[b]))
    }));
    let mid = |a: u32, b: u32| (nv + keys.binary_search(&key(a, b)).expect("edge")) as u32;
    let mut triangles = Vec::with_capacity(4 * m.triangles.len());
    for &[a, b, c] in &m.triangles {
        let (ab, bc, ca) = (mid(a, b), mid(b, c), mid(c, a));
        triangles.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
    }
    TriMesh {
        positions,
        triangles,
    }
}

/// A torus around the z axis: `major` segments around the axis, `minor`
/// around the tube, radii `r_major` (axis to tube centre) and `r_minor`
/// (tube). `major · minor` vertices, twice as many faces, genus 1.
///
/// Segment counts below 3 are raised to 3 (fewer cannot make a simplicial
/// torus). With `r_minor >= r_major` the surface intersects itself in space
/// but is still a valid closed manifold combinatorially.
///
/// ```
/// let m = bfg_mesh::shapes::torus(16, 8, 2.0, 0.5);
/// assert_eq!((m.vertex_count(), m.face_count()), (128, 256));
/// let r = bfg_mesh::report::report(&m);
/// assert_eq!(r.genus, vec![Some(1)]);
/// ```
pub fn torus(major: usize, minor: usize, r_major: f64, r_minor: f64) -> TriMesh {
    let (nu, nv) = (major.max(3), minor.max(3));
    assert!(
        nu.checked_mul(nv).is_some_and(|n| n < u32::MAX as usize),
        "torus: too many vertices"
    );
    let tau = std::f64::consts::TAU;
    let mut positions = Vec::with_capacity(nu * nv);
    for i in 0..nu {
        let (su, cu) = (tau * i as f64 / nu as f64).sin_cos();
        for j in 0..nv {
            let (sv, cv) = (tau * j as f64 / nv as f64).sin_cos();
            let r = r_major + r_minor * cv;
            positions.push([r * cu, r * su, r_minor * sv]);
        }
    }
    let id = |i: usize, j: usize| ((i % nu) * nv + j % nv) as u32;
    let mut triangles = Vec::with_capacity(2 * nu * nv);
    for i in 0..nu {
        for j in 0..nv {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        }
    }
    TriMesh {
        positions,
        triangles,
    }
}

/// An articulated figure standing along +z: a torso with a head on a neck,
/// two arms stretched out along ±x and two legs along −z, all with rounded
/// ends. Genus 0, one component, centred on the torso: the origin is the
/// middle of the torso, which is an ellipsoid about 2 × 1.2 × 2.8 units;
/// the arms reach x ≈ ±4.6, the top of the head z ≈ 3.8, the feet z ≈ −5.4.
/// The neck is long enough that, from the torso, the head is an appendage
/// about as long as the limbs: AutoBFG finds five caps at every size.
/// Arms and legs are thin tubes (diameter about 0.4 and 0.55).
///
/// `size` is the vertex budget: the vertex count is about `size` (within 3 %
/// for `size >= 10_000`), and never below 1 434 (the smoothed base shape).
/// `figure(10_000)`, `figure(100_000)` and `figure(1_000_000)` have 10 042,
/// 99 842 and 997 026 vertices. Cost O(size) time and memory; the 1M
/// figure builds in 0.1–0.2 s in release mode (on a busy 2-core machine).
///
/// # Panics
/// When `size` is so large that vertex ids overflow `u32` (about 4·10⁹).
///
/// ```
/// use bfg_mesh::{report::report, shapes::figure};
/// let m = figure(10_000);
/// assert!((9_800..=10_200).contains(&m.vertex_count()));
/// let r = report(&m);
/// assert!(r.is_closed_manifold());
/// assert_eq!(r.genus, vec![Some(0)]);
/// ```
pub fn figure(size: usize) -> TriMesh {
    let mut cells = Vec::new();
    let mut block = |lo: [i32; 3], hi: [i32; 3]| {
        for x in lo[0]..hi[0] {
            for y in lo[1]..hi[1] {
                for z in lo[2]..hi[2] {
                    cells.push([x, y, z]);
                }
            }
        }
    };
    block([0, 0, 0], [5, 3, 7]); // torso
    block([2, 1, 7], [3, 2, 10]); // neck (long, so the head is an appendage as long as the limbs)
    block([1, 0, 10], [4, 3, 13]); // head
    block([-9, 1, 5], [0, 2, 6]); // right arm (−x)
    block([5, 1, 5], [14, 2, 6]); // left arm (+x)
    block([1, 1, -10], [2, 2, 0]); // right leg
    block([3, 1, -10], [4, 2, 0]); // left leg
    let mut coarse = voxel_surface(&cells);
    coarse.transform(|p| {
        // Round the torso and the head: the vertices on their boxes go to
        // the inscribed ellipsoid (including the rings where limbs attach).
        for (lo, hi) in [
            ([0.0, 0.0, 0.0], [5.0, 3.0, 7.0]),
            ([1.0, 0.0, 10.0], [4.0, 3.0, 13.0]),
        ] {
            if (0..3).all(|k| lo[k] <= p[k] && p[k] <= hi[k]) {
                let c: [f64; 3] = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
                let h: [f64; 3] = std::array::from_fn(|k| 0.5 * (hi[k] - lo[k]));
                let q = cube_to_sphere(std::array::from_fn(|k| (p[k] - c[k]) / h[k]));
                return std::array::from_fn(|k| c[k] + h[k] * q[k]);
            }
        }
        // Narrow the very ends of the limbs so their tips come out round.
        let tip = |end: bool| if end { 0.5 } else { 1.0 };
        if p[2] <= -1.0 {
            // Legs, a bit thicker than the arms.
            let axis = if p[0] < 2.5 { 1.5 } else { 3.5 };
            let f = 1.4 * tip(p[2] == -10.0);
            return [axis + f * (p[0] - axis), 1.5 + f * (p[1] - 1.5), p[2]];
        }
        if p[0] <= -1.0 || p[0] >= 6.0 {
            // Arms.
            let f = tip(p[0] == -9.0 || p[0] == 14.0);
            return [p[0], 1.5 + f * (p[1] - 1.5), 5.5 + f * (p[2] - 5.5)];
        }
        p
    });
    // Centre the torso (cells 0..5 × 0..3 × 0..7) on the origin; scale so
    // the torso is about 2 units wide.
    coarse.transform(|p| [0.4 * (p[0] - 2.5), 0.4 * (p[1] - 1.5), 0.4 * (p[2] - 3.5)]);
    subdivision_surface(coarse, size)
}

/// A flat star in the xy plane: a round hub with `arms` straight arms of
/// equal length (2.5 hub radii) with rounded tips; arm 0 points along
/// `(cos θ, sin θ)` with `θ = π / arms`, the others every `2π / arms`. The
/// thickness (along z) equals the arm width. Genus 0, centred on the origin.
///
/// `arms` is raised to at least 1. `size` is the vertex budget as in
/// [`figure`]: about `size` vertices (within 6 % once `size` is twice the
/// minimum), never below a minimum that grows with `arms` (1 122 for 5
/// arms, 5 858 for 12).
///
/// # Panics
/// As [`figure`], when the vertex ids overflow `u32`.
///
/// ```
/// use bfg_mesh::{report::report, shapes::star};
/// let m = star(5, 20_000);
/// assert!((19_000..=21_000).contains(&m.vertex_count()));
/// assert_eq!(report(&m).genus, vec![Some(0)]);
/// ```
pub fn star(arms: usize, size: usize) -> TriMesh {
    let k = arms.max(1);
    let per = if k == 1 { 8 } else { 4 };
    let ring = k * per; // ring points at radius 1
    let tau = std::f64::consts::TAU;
    let mut pos: Vec<[f64; 3]> = vec![[0.0; 3]];
    for j in 0..ring {
        let (s, c) = (tau * j as f64 / ring as f64).sin_cos();
        pos.push([c, s, 0.0]);
    }
    let r = |j: usize| (1 + j % ring) as u32;
    let mut quads = Vec::new();
    for j in (0..ring).step_by(2) {
        quads.push([0, r(j), r(j + 1), r(j + 2)]);
    }
    // Arm i is centred on ring point `per·i + per/2`, two ring edges wide.
    let half = (tau / ring as f64).sin();
    let step = half;
    let rows = (2.5 / step).round().max(1.0) as usize;
    for i in 0..k {
        let mid = per * i + per / 2;
        let (s, c) = (tau * mid as f64 / ring as f64).sin_cos();
        let (d, e) = ([c, s], [-s, c]);
        let mut prev = [r(mid - 1), r(mid), r(mid + 1)];
        for row in 1..=rows {
            let axial = 1.0 + row as f64 * step;
            let next = [-half, 0.0, half].map(|lat| {
                pos.push([axial * d[0] + lat * e[0], axial * d[1] + lat * e[1], 0.0]);
                (pos.len() - 1) as u32
            });
            for m in 0..2 {
                quads.push([prev[m + 1], prev[m], next[m], next[m + 1]]);
            }
            prev = next;
        }
    }
    let coarse = thicken(&QuadMesh { pos, quads }, half);
    subdivision_surface(coarse, size)
}

/// A double torus (genus 2): a flat slab with two holes side by side, like a
/// figure eight, along the x axis, centred on the origin (about 2.8 × 1.2 ×
/// 0.4 units). `size` is the vertex budget as in [`figure`]: about `size`
/// vertices (within 2 % for `size >= 10_000`), never below 262.
///
/// # Panics
/// As [`figure`], when the vertex ids overflow `u32`.
///
/// ```
/// use bfg_mesh::{report::report, shapes::double_torus};
/// let r = report(&double_torus(5_000));
/// assert!(r.is_closed_manifold());
/// assert_eq!(r.genus, vec![Some(2)]);
/// ```
pub fn double_torus(size: usize) -> TriMesh {
    let mut cells = Vec::new();
    for x in 0..7 {
        for y in 0..3 {
            if y == 1 && matches!(x, 1 | 2 | 4 | 5) {
                continue;
            }
            cells.push([x, y, 0]);
        }
    }
    let mut coarse = voxel_surface(&cells);
    coarse.transform(|p| [0.4 * (p[0] - 3.5), 0.4 * (p[1] - 1.5), 0.4 * (p[2] - 0.5)]);
    subdivision_surface(coarse, size)
}

// ---------------------------------------------------------------------------
// Quad-mesh modelling: voxel surfaces, thickening, Catmull–Clark, refinement.

/// A closed, consistently wound quad mesh (corners counter-clockwise seen
/// from outside).
struct QuadMesh {
    pos: Vec<[f64; 3]>,
    quads: Vec<[u32; 4]>,
}

impl QuadMesh {
    fn transform(&mut self, f: impl Fn([f64; 3]) -> [f64; 3]) {
        for p in self.pos.iter_mut() {
            *p = f(*p);
        }
    }
}

/// The boundary of a union of unit cubes (cell `[x, y, z]` is
/// `[x, x+1] × [y, y+1] × [z, z+1]`), outward wound, vertices welded on the
/// lattice. The union must be a solid whose cells meet along whole faces
/// (no two cells touching only along an edge or at a corner, unless a
/// common neighbour joins them), or the result is not manifold.
fn voxel_surface(cells: &[[i32; 3]]) -> QuadMesh {
    let mut cells = cells.to_vec();
    cells.sort_unstable();
    cells.dedup();
    let occupied = |c: [i32; 3]| cells.binary_search(&c).is_ok();
    let mut lattice: Vec<[[i32; 3]; 4]> = Vec::new();
    for &c in &cells {
        for axis in 0..3 {
            for sign in [-1, 1] {
                let mut n = c;
                n[axis] += sign;
                if occupied(n) {
                    continue;
                }
                // Face on the plane `c[axis] + (sign > 0)`, spanned by the
                // two other axes in an order that makes it outward.
                let (b, cc) = ((axis + 1) % 3, (axis + 2) % 3);
                let (u, v) = if sign > 0 { (b, cc) } else { (cc, b) };
                let mut p0 = c;
                if sign > 0 {
                    p0[axis] += 1;
                }
                let mut p1 = p0;
                p1[u] += 1;
                let mut p2 = p1;
                p2[v] += 1;
                let mut p3 = p0;
                p3[v] += 1;
                lattice.push([p0, p1, p2, p3]);
            }
        }
    }
    let mut points: Vec<[i32; 3]> = lattice.iter().flatten().copied().collect();
    points.sort_unstable();
    points.dedup();
    let id = |p: &[i32; 3]| points.binary_search(p).expect("corner") as u32;
    let quads = lattice.iter().map(|q| q.each_ref().map(id)).collect();
    QuadMesh {
        pos: points.iter().map(|p| p.map(f64::from)).collect(),
        quads,
    }
}

/// A closed slab from a planar quad mesh (in z = 0, wound counter-clockwise
/// seen from +z, a disc): a top copy at `z = +h`, a bottom copy at `z = −h`
/// wound the other way, and one wall quad on every boundary edge.
fn thicken(planar: &QuadMesh, h: f64) -> QuadMesh {
    let n = planar.pos.len() as u32;
    let mut pos: Vec<[f64; 3]> = planar.pos.iter().map(|p| [p[0], p[1], h]).collect();
    pos.extend(planar.pos.iter().map(|p| [p[0], p[1], -h]));
    let mut quads: Vec<[u32; 4]> = planar.quads.clone();
    quads.extend(
        planar
            .quads
            .iter()
            .map(|&[a, b, c, d]| [a + n, d + n, c + n, b + n]),
    );
    let edges = QuadEdges::new(planar, false);
    for e in 0..edges.ends.len() {
        if edges.faces[e][1] != u32::MAX {
            continue;
        }
        // The boundary edge as its quad winds it: a -> b.
        let q = edges.faces[e][0] as usize;
        let k = edges.of_quad[q]
            .iter()
            .position(|&x| x as usize == e)
            .expect("side");
        let (a, b) = (planar.quads[q][k], planar.quads[q][(k + 1) % 4]);
        quads.push([b, a, a + n, b + n]);
    }
    QuadMesh { pos, quads }
}

/// The edges of a quad mesh: endpoints `(lo, hi)`, the one or two quads on
/// each (`u32::MAX` when there is only one), and each quad's side ids (side
/// `k` joins corners `k` and `k + 1`).
struct QuadEdges {
    ends: Vec<(u32, u32)>,
    faces: Vec<[u32; 2]>,
    of_quad: Vec<[u32; 4]>,
}

impl QuadEdges {
    /// Groups the sides by sorting; `closed` asserts (in debug builds) that
    /// every edge has exactly two quads.
    fn new(m: &QuadMesh, closed: bool) -> QuadEdges {
        let mut sides: Vec<(u64, u32)> = Vec::with_capacity(4 * m.quads.len());
        for (q, quad) in m.quads.iter().enumerate() {
            for k in 0..4 {
                let (a, b) = (quad[k], quad[(k + 1) % 4]);
                let key = (u64::from(a.min(b)) << 32) | u64::from(a.max(b));
                sides.push((key, (4 * q + k) as u32));
            }
        }
        sides.sort_unstable();
        let mut ends = Vec::with_capacity(sides.len() / 2);
        let mut faces: Vec<[u32; 2]> = Vec::with_capacity(sides.len() / 2);
        let mut of_quad = vec![[0u32; 4]; m.quads.len()];
        for (i, &(key, side)) in sides.iter().enumerate() {
            let (q, k) = (side as usize / 4, side as usize % 4);
            if i == 0 || sides[i - 1].0 != key {
                ends.push(((key >> 32) as u32, key as u32));
                faces.push([q as u32, u32::MAX]);
            } else {
                let last = faces.last_mut().expect("edge");
                debug_assert_eq!(last[1], u32::MAX, "edge with three quads");
                last[1] = q as u32;
            }
            of_quad[q][k] = (ends.len() - 1) as u32;
        }
        debug_assert!(!closed || faces.iter().all(|f| f[1] != u32::MAX));
        QuadEdges {
            ends,
            faces,
            of_quad,
        }
    }
}

/// One level of Catmull–Clark subdivision of a closed quad mesh: vertex
/// points first, then edge points, then face points.
fn catmull_clark(m: &QuadMesh) -> QuadMesh {
    let edges = QuadEdges::new(m, true);
    let (nv, ne) = (m.pos.len(), edges.ends.len());
    let face_pts: Vec<[f64; 3]> = m
        .quads
        .iter()
        .map(|q| {
            scale(
                q.iter().fold([0.0; 3], |s, &v| add(s, m.pos[v as usize])),
                0.25,
            )
        })
        .collect();
    let mut face_sum = vec![[0.0; 3]; nv];
    let mut edge_sum = vec![[0.0; 3]; nv];
    let mut valence = vec![0u32; nv];
    for (q, quad) in m.quads.iter().enumerate() {
        for &v in quad {
            face_sum[v as usize] = add(face_sum[v as usize], face_pts[q]);
            valence[v as usize] += 1;
        }
    }
    let mut pos = Vec::with_capacity(nv + ne + m.quads.len());
    let mut edge_pts = Vec::with_capacity(ne);
    for (e, &(a, b)) in edges.ends.iter().enumerate() {
        let (pa, pb) = (m.pos[a as usize], m.pos[b as usize]);
        let mid = scale(add(pa, pb), 0.5);
        edge_sum[a as usize] = add(edge_sum[a as usize], mid);
        edge_sum[b as usize] = add(edge_sum[b as usize], mid);
        let [f, g] = edges.faces[e].map(|f| face_pts[f as usize]);
        edge_pts.push(scale(add(add(pa, pb), add(f, g)), 0.25));
    }
    for v in 0..nv {
        let n = f64::from(valence[v]);
        let q = scale(face_sum[v], 1.0 / n);
        let r = scale(edge_sum[v], 1.0 / n);
        let p = m.pos[v];
        pos.push(scale(
            add(add(q, scale(r, 2.0)), scale(p, n - 3.0)),
            1.0 / n,
        ));
    }
    pos.extend(edge_pts);
    pos.extend(face_pts);
    let mut quads = Vec::with_capacity(4 * m.quads.len());
    for (q, quad) in m.quads.iter().enumerate() {
        let e = edges.of_quad[q].map(|e| nv as u32 + e);
        let f = (nv + ne + q) as u32;
        for k in 0..4 {
            quads.push([quad[k], e[k], f, e[(k + 3) % 4]]);
        }
    }
    QuadMesh { pos, quads }
}

/// Smooths `coarse` by up to three levels of Catmull–Clark (at least one,
/// more while the result stays within `size` vertices), then refines it to
/// about `size` vertices and triangulates.
fn subdivision_surface(coarse: QuadMesh, size: usize) -> TriMesh {
    let mut m = coarse;
    for level in 0..3 {
        // V + E + F vertices after one more level (E = 2F on a closed quad mesh).
        let next = m.pos.len() + 3 * m.quads.len();
        if level > 0 && next > size {
            break;
        }
        m = catmull_clark(&m);
    }
    refine_to(&m, size)
}

/// Union-find root with path halving.
fn root(parent: &mut [u32], mut x: usize) -> usize {
    while parent[x] as usize != x {
        let p = parent[x] as usize;
        parent[x] = parent[p];
        x = p;
    }
    x
}

/// Cuts every quad of `m` into a grid and triangulates it, choosing the
/// grid so the result has about `target` vertices (never fewer than `m`).
///
/// Edges are grouped into chords (classes of opposite quad sides, which
/// must be cut alike); a chord of mean edge length `l` is cut into
/// `max(1, round(ρ · l))` segments, with the density `ρ` found by bisection.
fn refine_to(m: &QuadMesh, target: usize) -> TriMesh {
    let edges = QuadEdges::new(m, true);
    let ne = edges.ends.len();
    let mut parent: Vec<u32> = (0..ne as u32).collect();
    for sides in &edges.of_quad {
        for (a, b) in [(sides[0], sides[2]), (sides[1], sides[3])] {
            let (ra, rb) = (root(&mut parent, a as usize), root(&mut parent, b as usize));
            if ra != rb {
                parent[ra.max(rb)] = ra.min(rb) as u32;
            }
        }
    }
    let mut total = vec![0.0f64; ne];
    let mut count = vec![0u32; ne];
    let chord: Vec<u32> = (0..ne).map(|e| root(&mut parent, e) as u32).collect();
    for (e, &(a, b)) in edges.ends.iter().enumerate() {
        total[chord[e] as usize] += dist2(m.pos[a as usize], m.pos[b as usize]).sqrt();
        count[chord[e] as usize] += 1;
    }
    let length: Vec<f64> = (0..ne)
        .map(|e| {
            let c = chord[e] as usize;
            total[c] / f64::from(count[c])
        })
        .collect();
    let cuts = |rho: f64| -> Vec<u32> {
        length
            .iter()
            .map(|&l| (rho * l).round().clamp(1.0, 1e9) as u32)
            .collect()
    };
    let vertices = |cuts: &[u32]| -> u64 {
        let mut v = m.pos.len() as u64;
        v += cuts.iter().map(|&c| u64::from(c) - 1).sum::<u64>();
        for s in &edges.of_quad {
            let (a, b) = (cuts[s[0] as usize], cuts[s[1] as usize]);
            v += u64::from(a - 1) * u64::from(b - 1);
        }
        v
    };
    // Bisection on ρ: V(lo) < target <= V(hi), then the closer of the two.
    let target = target as u64;
    let min_len = length.iter().copied().fold(f64::INFINITY, f64::min);
    let mut lo = 0.0;
    let mut hi = 1.0 / min_len.max(1e-300);
    let mut best = cuts(lo);
    if vertices(&best) < target {
        let mut guard = 0;
        while vertices(&cuts(hi)) < target && guard < 64 {
            lo = hi;
            hi *= 2.0;
            guard += 1;
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if vertices(&cuts(mid)) < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (a, b) = (cuts(lo), cuts(hi));
        let (va, vb) = (vertices(&a), vertices(&b));
        best = if target - va <= vb - target { a } else { b };
    }
    refine(m, &edges, &best)
}

/// The grid refinement itself, for given per-edge cut counts (equal on the
/// opposite sides of every quad).
fn refine(m: &QuadMesh, edges: &QuadEdges, cuts: &[u32]) -> TriMesh {
    let nv = m.pos.len();
    // First interior vertex of each edge, then of each quad.
    let mut next = nv as u64;
    let edge_base: Vec<u64> = cuts
        .iter()
        .map(|&c| {
            let b = next;
            next += u64::from(c - 1);
            b
        })
        .collect();
    let quad_base: Vec<u64> = edges
        .of_quad
        .iter()
        .map(|s| {
            let b = next;
            next += u64::from(cuts[s[0] as usize] - 1) * u64::from(cuts[s[1] as usize] - 1);
            b
        })
        .collect();
    assert!(
        next < u64::from(u32::MAX),
        "shape: {next} vertices do not fit in u32 ids"
    );
    let n_faces: u64 = edges
        .of_quad
        .iter()
        .map(|s| 2 * u64::from(cuts[s[0] as usize]) * u64::from(cuts[s[1] as usize]))
        .sum();
    let mut positions = Vec::with_capacity(next as usize);
    positions.extend_from_slice(&m.pos);
    for (e, &(a, b)) in edges.ends.iter().enumerate() {
        let (pa, pb) = (m.pos[a as usize], m.pos[b as usize]);
        let c = f64::from(cuts[e]);
        for k in 1..cuts[e] {
            positions.push(lerp(pa, pb, f64::from(k) / c));
        }
    }
    let mut triangles = Vec::with_capacity(n_faces as usize);
    let mut grid: Vec<u32> = Vec::new();
    for (q, quad) in m.quads.iter().enumerate() {
        let s = edges.of_quad[q];
        let (na, nb) = (cuts[s[0] as usize], cuts[s[1] as usize]);
        let p = quad.map(|v| m.pos[v as usize]);
        // The k-th vertex (0..=n) along edge `e` starting from corner `from`.
        let along = |e: u32, from: u32, k: u32| -> u32 {
            let (lo, hi) = edges.ends[e as usize];
            let n = cuts[e as usize];
            let other = if from == lo { hi } else { lo };
            if k == 0 {
                from
            } else if k == n {
                other
            } else if from == lo {
                (edge_base[e as usize] + u64::from(k - 1)) as u32
            } else {
                (edge_base[e as usize] + u64::from(n - k - 1)) as u32
            }
        };
        grid.clear();
        let w = (na + 1) as usize;
        for j in 0..=nb {
            for i in 0..=na {
                let id = if j == 0 {
                    along(s[0], quad[0], i)
                } else if j == nb {
                    along(s[2], quad[3], i)
                } else if i == 0 {
                    along(s[3], quad[0], j)
                } else if i == na {
                    along(s[1], quad[1], j)
                } else {
                    let id = quad_base[q] + u64::from(j - 1) * u64::from(na - 1) + u64::from(i - 1);
                    debug_assert_eq!(id as usize, positions.len());
                    let (u, v) = (f64::from(i) / f64::from(na), f64::from(j) / f64::from(nb));
                    positions.push(lerp(lerp(p[0], p[1], u), lerp(p[3], p[2], u), v));
                    id as u32
                };
                grid.push(id);
            }
        }
        for j in 0..nb as usize {
            for i in 0..na as usize {
                let a = grid[j * w + i];
                let b = grid[j * w + i + 1];
                let c = grid[(j + 1) * w + i + 1];
                let d = grid[(j + 1) * w + i];
                let pos = |x: u32| positions[x as usize];
                if dist2(pos(a), pos(c)) <= dist2(pos(b), pos(d)) {
                    triangles.push([a, b, c]);
                    triangles.push([a, c, d]);
                } else {
                    triangles.push([a, b, d]);
                    triangles.push([b, c, d]);
                }
            }
        }
    }
    debug_assert_eq!(positions.len() as u64, next);
    TriMesh {
        positions,
        triangles,
    }
}

/// Maps a point on the surface of the cube `[-1, 1]³` to the unit sphere,
/// spreading the points more evenly than a central projection.
fn cube_to_sphere([x, y, z]: [f64; 3]) -> [f64; 3] {
    let (x2, y2, z2) = (x * x, y * y, z * z);
    [
        x * (1.0 - y2 / 2.0 - z2 / 2.0 + y2 * z2 / 3.0).sqrt(),
        y * (1.0 - z2 / 2.0 - x2 / 2.0 + z2 * x2 / 3.0).sqrt(),
        z * (1.0 - x2 / 2.0 - y2 / 2.0 + x2 * y2 / 3.0).sqrt(),
    ]
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

fn lerp(a: [f64; 3], b: [f64; 3], t: f64) -> [f64; 3] {
    [
        a[0] + t * (b[0] - a[0]),
        a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]),
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = sub(a, b);
    dot(d, d)
}

fn normalize(a: [f64; 3]) -> [f64; 3] {
    scale(a, 1.0 / dot(a, a).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::report;

    /// Six times the signed volume; positive when the faces wind outward.
    fn signed_volume6(m: &TriMesh) -> f64 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                dot(a, cross(b, c))
            })
            .sum()
    }

    /// Worst ratio of a face's longest side to its shortest height, over
    /// the equilateral value `2 / sqrt(3)`.
    fn worst_aspect(m: &TriMesh) -> f64 {
        let areas = m.face_areas();
        m.triangles
            .iter()
            .zip(areas)
            .map(|(t, area)| {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                let long = dist2(a, b).max(dist2(b, c)).max(dist2(c, a));
                let height = 2.0 * area / long.sqrt();
                long.sqrt() / height * 3f64.sqrt() / 2.0
            })
            .fold(0.0, f64::max)
    }

    /// Closed, manifold, outward, one component, the right genus, no
    /// degenerate faces or duplicate positions.
    fn check(m: &TriMesh, genus: u32) {
        let r = report(m);
        assert!(r.is_closed_manifold(), "{r}");
        assert_eq!(r.genus, vec![Some(genus)], "{r}");
        assert_eq!(r.components, 1);
        assert_eq!(r.misoriented_edges, 0);
        assert_eq!(r.degenerate_faces, 0);
        assert_eq!(r.duplicate_positions, 0);
        assert!(signed_volume6(m) > 0.0, "faces wind inward");
        assert!(m.positions.iter().flatten().all(|c| c.is_finite()));
    }

    #[test]
    fn tetrahedron_is_closed() {
        check(&tetrahedron(), 0);
    }

    #[test]
    fn icosphere_counts_and_radius() {
        for s in 0..=4 {
            let m = icosphere(s);
            assert_eq!(m.vertex_count(), 10 * 4usize.pow(s) + 2);
            assert_eq!(m.face_count(), 20 * 4usize.pow(s));
            check(&m, 0);
            assert!(m
                .positions
                .iter()
                .all(|&p| (dot(p, p).sqrt() - 1.0).abs() < 1e-12));
        }
    }

    #[test]
    fn torus_is_genus_one() {
        check(&torus(3, 3, 2.0, 0.5), 1);
        check(&torus(40, 12, 3.0, 1.0), 1);
        // Counts below 3 are raised to 3.
        assert_eq!(torus(1, 2, 2.0, 0.5), torus(3, 3, 2.0, 0.5));
    }

    #[test]
    fn double_torus_is_genus_two() {
        for size in [0, 2_000, 30_000] {
            check(&double_torus(size), 2);
        }
        assert_eq!(double_torus(0).vertex_count(), 262);
    }

    #[test]
    fn star_is_a_sphere() {
        for (arms, size) in [
            (0, 0),
            (1, 3_000),
            (2, 3_000),
            (3, 5_000),
            (5, 10_000),
            (8, 20_000),
        ] {
            let m = star(arms, size);
            check(&m, 0);
            if size >= 5_000 {
                let v = m.vertex_count() as f64;
                assert!((v / size as f64 - 1.0).abs() < 0.06, "{arms} arms: {v}");
            }
        }
        // The tips lie 3.5 hub radii out along the documented directions.
        let m = star(5, 5_000);
        let tau = std::f64::consts::TAU;
        for i in 0..5 {
            let a = tau / 10.0 + tau * i as f64 / 5.0;
            let reach = m
                .positions
                .iter()
                .map(|p| p[0] * a.cos() + p[1] * a.sin())
                .fold(f64::MIN, f64::max);
            assert!((3.2..3.6).contains(&reach), "arm {i} reaches {reach}");
        }
    }

    #[test]
    fn figure_is_a_sphere_with_good_triangles() {
        let small = figure(0);
        assert_eq!(small.vertex_count(), 1434);
        check(&small, 0);
        let m = figure(10_000);
        check(&m, 0);
        assert!(worst_aspect(&m) < 4.0, "{}", worst_aspect(&m));
        let (lo, hi) = m.bounding_box().unwrap();
        assert!((lo[0] + 4.6).abs() < 0.1 && (hi[0] - 4.6).abs() < 0.1);
        assert!((lo[2] + 5.4).abs() < 0.1 && (hi[2] - 3.76).abs() < 0.1);
    }

    #[test]
    fn figure_vertex_counts_at_documented_sizes() {
        assert_eq!(figure(10_000).vertex_count(), 10_042);
        let m = figure(100_000);
        assert_eq!(m.vertex_count(), 99_842);
        check(&m, 0);
        assert!(worst_aspect(&m) < 4.0, "{}", worst_aspect(&m));
        assert_eq!(figure(1_000_000).vertex_count(), 997_026);
    }

    #[test]
    fn figure_size_is_a_vertex_budget() {
        for size in [10_000, 25_000, 60_000] {
            let v = figure(size).vertex_count() as f64;
            assert!((v / size as f64 - 1.0).abs() < 0.03, "{size}: {v}");
        }
    }

    #[test]
    fn shapes_are_deterministic() {
        assert_eq!(figure(7_000), figure(7_000));
        assert_eq!(star(5, 4_000), star(5, 4_000));
        assert_eq!(double_torus(4_000), double_torus(4_000));
    }

    /// Breadth-first distances in the mesh graph from `seed`.
    fn bfs(m: &TriMesh, seed: usize) -> Vec<u32> {
        let g = m.graph();
        let mut dist = vec![u32::MAX; m.vertex_count()];
        let mut queue = std::collections::VecDeque::from([seed]);
        dist[seed] = 0;
        while let Some(v) = queue.pop_front() {
            for &w in g.neighbors_slice(v) {
                if dist[w as usize] == u32::MAX {
                    dist[w as usize] = dist[v] + 1;
                    queue.push_back(w as usize);
                }
            }
        }
        dist
    }

    #[test]
    fn figure_tips_are_the_far_ends_of_a_bfs_from_the_torso() {
        let m = figure(10_000);
        let g = m.graph();
        // Seed: the vertex nearest the middle of the torso.
        let seed = (0..m.vertex_count())
            .min_by(|&a, &b| {
                dot(m.positions[a], m.positions[a]).total_cmp(&dot(m.positions[b], m.positions[b]))
            })
            .unwrap();
        let dist = bfs(&m, seed);
        let extreme = |key: &dyn Fn([f64; 3]) -> f64| {
            (0..m.vertex_count())
                .max_by(|&a, &b| key(m.positions[a]).total_cmp(&key(m.positions[b])))
                .unwrap()
        };
        let tips = [
            extreme(&|p| -p[0]),                      // right hand
            extreme(&|p| p[0]),                       // left hand
            extreme(&|p| p[2]),                       // top of the head
            extreme(&|p| -p[2] - (p[0] + 0.4).abs()), // right foot
            extreme(&|p| -p[2] - (p[0] - 0.4).abs()), // left foot
        ];
        for &t in &tips {
            // A local maximum of the distance, and far from the seed.
            assert!(g
                .neighbors_slice(t)
                .iter()
                .all(|&w| dist[w as usize] <= dist[t]));
            assert!(dist[t] > 40, "tip {t} at distance {}", dist[t]);
        }
    }
}
