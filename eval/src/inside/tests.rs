//! The inside tests' own tests: the tester against the plain solid-angle
//! sum on built-in shapes, probe points of every awkward kind, nested and
//! inverted shells, the grid's binning and coarsening, scaling, and (with
//! the data) Princeton benchmark meshes.

use super::predicates::{EPS, UNDERFLOW_2D, UNDERFLOW_3D};
use super::*;
use bfg::vec3::{cross, norm, sub};
use bfg::SplitMix64;
use bfg_mesh::{shapes, TriMesh};
use proptest::prelude::*;

/// Uniform draws from [`bfg::SplitMix64`].
struct Rng(SplitMix64);

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng(SplitMix64::new(seed))
    }
    /// Uniform in `[0, 1)`.
    fn unit(&mut self) -> f64 {
        (self.0.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in `0..n`.
    fn below(&mut self, n: usize) -> usize {
        (self.0.next_u64() % n as u64) as usize
    }
}

fn scaled(mesh: &TriMesh, s: f64) -> TriMesh {
    TriMesh {
        positions: mesh.positions.iter().map(|p| p.map(|c| c * s)).collect(),
        triangles: mesh.triangles.clone(),
    }
}

fn reversed(mesh: &TriMesh) -> TriMesh {
    let mut m = mesh.clone();
    for t in &mut m.triangles {
        t.swap(1, 2);
    }
    m
}

/// The disjoint union of two meshes.
fn union(a: &TriMesh, b: &TriMesh) -> TriMesh {
    let n = a.positions.len() as u32;
    let mut m = a.clone();
    m.positions.extend_from_slice(&b.positions);
    m.triangles
        .extend(b.triangles.iter().map(|t| t.map(|i| i + n)));
    m
}

/// Query points of every kind on and around `mesh`: uniform in its box
/// grown by 10 %, at grid-aligned and round coordinates, on the lines
/// through vertices and edge midpoints along x (the ray then passes
/// through a vertex or an edge), exactly on vertices, edge midpoints and
/// centroids, and 10⁻⁷ of the box diagonal off the centroids along the
/// normal. With each point, whether it is on the surface to rounding
/// (vertex, edge midpoint, centroid).
fn probe_points(mesh: &TriMesh, t: &InsideTester, n: usize, seed: u64) -> Vec<([f64; 3], bool)> {
    let mut rng = Rng::new(seed);
    let (lo, hi) = t.bbox.unwrap();
    let grow = |d: usize| 0.1 * (hi[d] - lo[d]);
    let uniform =
        |rng: &mut Rng, d: usize| lo[d] - grow(d) + (hi[d] - lo[d] + 2.0 * grow(d)) * rng.unit();
    let mut pts = Vec::with_capacity(n);
    while pts.len() < n {
        let tri = mesh.triangles[rng.below(mesh.triangles.len())];
        let [a, b, c] = tri.map(|i| mesh.positions[i as usize]);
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
                let nrm = cross(sub(b, a), sub(c, a));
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
    let rotated = TriMesh {
        positions: mesh.positions.iter().map(|p| [p[1], p[2], p[0]]).collect(),
        triangles: mesh.triangles.clone(),
    };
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
    for (i, &v) in m.positions.iter().enumerate() {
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
    assert!(g.tris.len() <= 16 * m.triangles.len());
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
    let mut open = shapes::icosphere(1);
    open.triangles.pop();
    let t = InsideTester::new(&open);
    assert!(!t.is_closed() && t.grid.is_none());
    assert_eq!(t.crossing_number([0.0; 3]), None);
    let w = winding_number(&open, [0.01, 0.02, 0.03]);
    assert_eq!(t.winding_number([0.01, 0.02, 0.03]), w);
    assert!(w > 0.9 && w < 1.0);
    let mut bad = shapes::tetrahedron();
    bad.positions[0][1] = f64::INFINITY;
    assert!(InsideTester::new(&bad).grid.is_none());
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
    let data = crate::psb::dataset::Dataset::open(&dir).unwrap();
    let ids: Vec<u32> = data.meshes.iter().map(|m| m.id).collect();
    assert!(ids.len() >= 10, "fewer than 10 meshes in {dir:?}");
    let (mut total, mut by_ray) = (0, 0);
    for &id in ids.iter().step_by(ids.len() / 10).take(10) {
        let path = data.mesh_path(id);
        let m = bfg_mesh::read::read_mesh(&path, &Default::default()).unwrap();
        by_ray += check_against_the_sum(&m, 2000, u64::from(id));
        total += 2000;
    }
    eprintln!("{by_ray} of {total} queries answered by the ray");
}

// ---- the plain sum and the tester on a cube ---------------------------------

/// The cube `[0,1]³` with outward (counter-clockwise from outside)
/// triangles; vertex `x + 2y + 4z` is at `(x, y, z)`.
fn cube() -> TriMesh {
    let positions = (0..8)
        .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
        .collect();
    let triangles = vec![
        [0, 2, 3],
        [0, 3, 1], // z = 0
        [4, 5, 7],
        [4, 7, 6], // z = 1
        [0, 1, 5],
        [0, 5, 4], // y = 0
        [2, 6, 7],
        [2, 7, 3], // y = 1
        [0, 4, 6],
        [0, 6, 2], // x = 0
        [1, 3, 7],
        [1, 7, 5], // x = 1
    ];
    TriMesh::new(positions, triangles).unwrap()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

fn wn(mesh: &TriMesh, p: [f64; 3]) -> f64 {
    let w = winding_number(mesh, p);
    let t = InsideTester::new(mesh).winding_number(p);
    assert!((w - t).abs() < 1e-12, "{w} vs {t} at {p:?}");
    w
}

#[test]
fn winding_number_of_closed_meshes() {
    let tet = shapes::tetrahedron();
    assert!(close(wn(&tet, [0.0; 3]), 1.0));
    assert!(close(wn(&tet, [0.3, 0.3, 0.3]), 1.0));
    assert!(wn(&tet, [2.0, 0.0, 0.0]).abs() < 1e-12);
    assert!(wn(&tet, [-0.9, -0.9, -0.9]).abs() < 1e-12); // in the box, outside the solid
    let cube = cube();
    assert!(close(wn(&cube, [0.5; 3]), 1.0));
    assert!(close(wn(&cube, [0.01, 0.99, 0.5]), 1.0));
    assert!(wn(&cube, [1.5, 0.5, 0.5]).abs() < 1e-12);
    assert!(wn(&cube, [-3.0, 7.0, 0.2]).abs() < 1e-12);
    // Reversed orientation: −1 inside.
    let mut inv = cube.clone();
    for t in &mut inv.triangles {
        t.swap(1, 2);
    }
    assert!(close(wn(&inv, [0.5; 3]), -1.0));
    assert!(!InsideTester::new(&inv).is_inside([0.5; 3]));
}

#[test]
fn winding_number_on_the_surface_is_the_principal_value() {
    let cube = cube();
    // Centre of a face (on the diagonal of its two triangles): 1/2.
    assert!(close(wn(&cube, [0.5, 0.5, 0.0]), 0.5));
    assert!(close(wn(&cube, [0.25, 0.5, 1.0]), 0.5));
    // Middle of an edge: interior dihedral angle π/2 over 2π = 1/4.
    assert!(close(wn(&cube, [0.5, 0.0, 0.0]), 0.25));
    // A corner: an octant, 1/8.
    assert!(close(wn(&cube, [0.0, 0.0, 0.0]), 0.125));
    let t = InsideTester::new(&cube);
    assert!(t.is_inside([0.5, 0.5, 0.0]));
    assert!(!t.is_inside([0.5, 0.0, 0.0]));
}

#[test]
fn winding_number_of_an_open_cube() {
    // Without its top: from the centre the five faces subtend 5 · 4π/6.
    let mut open = cube();
    open.triangles.drain(2..4);
    let t = InsideTester::new(&open);
    assert!(!t.is_closed());
    assert!(close(wn(&open, [0.5; 3]), 5.0 / 6.0));
    // Far above the opening it tends to 0 (no bounding-box shortcut here).
    let w = wn(&open, [0.5, 0.5, 1000.0]);
    assert!(w > 0.0 && w < 1e-5);
    assert!(InsideTester::new(&cube()).is_closed());
    assert!(InsideTester::new(&TriMesh::default()).is_closed());
    assert_eq!(
        InsideTester::new(&TriMesh::default()).winding_number([0.0; 3]),
        0.0
    );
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
        let v = m.positions[((x.to_bits() >> 12) % m.positions.len() as u64) as usize];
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

    #[test]
    fn tester_matches_the_plain_sum(x in -1.0f64..2.0, y in -1.0f64..2.0, z in -1.0f64..2.0) {
        let cube = cube();
        let t = InsideTester::new(&cube);
        let w = winding_number(&cube, [x, y, z]);
        prop_assert!((t.winding_number([x, y, z]) - w).abs() < 1e-12);
        // Off the surface of a closed mesh the value is an integer.
        let inside = (0.0..=1.0).contains(&x) && (0.0..=1.0).contains(&y) && (0.0..=1.0).contains(&z);
        let boundary = [x, y, z].iter().any(|&c| c.abs() < 1e-9 || (c - 1.0).abs() < 1e-9);
        if !boundary {
            let want = if inside { 1.0 } else { 0.0 };
            prop_assert!((w - want).abs() < 1e-9, "{} at {:?}", w, [x, y, z]);
        }
    }

}
