//! Tests of [`super::simplify_uniform`].

use super::*;
use crate::report::{report, MeshReport};
use crate::shapes;
use proptest::prelude::*;
use rayon::prelude::*;

fn euler(r: &MeshReport) -> i64 {
    r.vertices as i64 - r.edges as i64 + r.faces as i64
}

fn quarter(m: &TriMesh) -> Simplified {
    simplify_uniform(m, m.face_count() / 4, &UniformOptions::default())
}

/// An open `n × n` grid of squares in the plane z = 0, two triangles each.
fn grid(n: u32) -> TriMesh {
    let mut p = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            p.push([i as f64, j as f64, 0.0]);
        }
    }
    let id = |i: u32, j: u32| j * (n + 1) + i;
    let mut t = Vec::new();
    for j in 0..n {
        for i in 0..n {
            t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    TriMesh::new(p, t).unwrap()
}

#[test]
fn closed_shapes_keep_topology_and_reach_a_quarter() {
    for m in [
        shapes::icosphere(4),
        shapes::torus(60, 30, 2.0, 0.6),
        shapes::double_torus(4000),
        shapes::figure(6000),
    ] {
        let r0 = report(&m);
        assert!(r0.is_closed_manifold());
        let s = quarter(&m);
        let r1 = report(&s.mesh);
        let target = m.face_count() / 4;
        assert_eq!(s.stop, Stop::Target, "{r1}");
        // An interior collapse removes two faces: the target or one below.
        assert!(
            (target - 1..=target).contains(&s.mesh.face_count()),
            "{} vs {target}",
            s.mesh.face_count()
        );
        assert!(r1.is_closed_manifold(), "{r1}");
        assert_eq!(r1.genus, r0.genus);
        assert_eq!(euler(&r1), euler(&r0));
        assert_eq!(r1.misoriented_edges, 0);
        assert_eq!(r1.degenerate_faces, 0);
        // Each collapse removes one vertex, three edges and two faces.
        assert_eq!(r0.vertices - r1.vertices, s.collapses);
        assert_eq!(r0.faces - r1.faces, 2 * s.collapses);
    }
}

#[test]
fn icosphere_by_hand() {
    // 5120 faces and 2562 vertices; a quarter is 1280 faces: (5120 - 1280) / 2
    // = 1920 collapses of one vertex each, 2562 - 1920 = 642 vertices.
    let m = shapes::icosphere(4);
    let s = quarter(&m);
    assert_eq!(s.collapses, 1920);
    assert_eq!((s.mesh.vertex_count(), s.mesh.face_count()), (642, 1280));
    // Midpoints of chords of the unit sphere stay inside it, not far.
    for p in s.mesh.positions() {
        let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        assert!((0.9..=1.0 + 1e-12).contains(&r), "{r}");
    }
}

#[test]
fn deterministic_across_runs_and_thread_counts() {
    let meshes = vec![
        shapes::icosphere(3),
        shapes::torus(40, 20, 2.0, 0.5),
        shapes::double_torus(2000),
        shapes::star(5, 3000),
    ];
    let run = |threads: usize| -> Vec<Simplified> {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| meshes.par_iter().map(quarter).collect())
    };
    let one = run(1);
    assert_eq!(one, run(2));
    assert_eq!(one, run(3));
    assert_eq!(one[0], quarter(&meshes[0]));
}

#[test]
fn quadric_placement_keeps_topology_too() {
    let m = shapes::torus(50, 24, 2.0, 0.7);
    let opts = UniformOptions {
        placement: Placement::Quadric,
        ..UniformOptions::default()
    };
    let s = simplify_uniform(&m, m.face_count() / 4, &opts);
    let r = report(&s.mesh);
    assert_eq!(s.stop, Stop::Target);
    assert!(r.is_closed_manifold() && r.genus == vec![Some(1)], "{r}");
}

#[test]
fn at_or_above_the_target_and_empty_are_unchanged() {
    let m = shapes::torus(10, 6, 2.0, 0.5);
    for target in [m.face_count(), m.face_count() + 5] {
        let s = simplify_uniform(&m, target, &UniformOptions::default());
        assert_eq!((s.stop, s.collapses), (Stop::Unchanged, 0));
        assert_eq!(s.mesh, m);
    }
    let e = simplify_uniform(&TriMesh::default(), 0, &UniformOptions::default());
    assert_eq!((e.stop, e.mesh), (Stop::Unchanged, TriMesh::default()));
}

#[test]
fn target_zero_stops_when_no_collapse_is_legal() {
    // A sphere cannot go below the tetrahedron's 4 faces.
    let s = simplify_uniform(&shapes::icosphere(2), 0, &UniformOptions::default());
    assert_eq!(s.stop, Stop::NoLegalCollapse);
    let r = report(&s.mesh);
    assert!(r.is_closed_manifold() && r.genus == vec![Some(0)], "{r}");
    assert!(s.mesh.face_count() >= 4);
    // The tetrahedron itself: nothing to do.
    let t = simplify_uniform(&shapes::tetrahedron(), 0, &UniformOptions::default());
    assert_eq!(
        (t.stop, t.mesh),
        (Stop::NoLegalCollapse, shapes::tetrahedron())
    );
}

#[test]
fn open_grid_keeps_its_outline() {
    let m = grid(20);
    let s = quarter(&m);
    let r = report(&s.mesh);
    assert_eq!(r.boundary_edges, 80);
    assert_eq!((r.non_manifold_edges, r.non_manifold_vertices), (0, 0));
    assert_eq!(r.components, 1);
    // Every boundary vertex is still there, in place.
    let kept = s.mesh.positions();
    for p in m.positions() {
        if p[0] == 0.0 || p[1] == 0.0 || p[0] == 20.0 || p[1] == 20.0 {
            assert!(kept.contains(p), "{p:?}");
        }
    }
    // Flat: nothing leaves the plane; the area is the same.
    assert!(kept.iter().all(|p| p[2] == 0.0));
    let area: f64 = s.mesh.face_areas().iter().sum();
    assert!((area - 400.0).abs() < 1e-9, "{area}");
    assert!(s.mesh.face_count() < m.face_count());
}

#[test]
fn non_manifold_and_degenerate_parts_are_kept() {
    // A torus plus a fin of three faces on one edge of a separate strip,
    // a face with a repeated corner and a zero-area face.
    let t = shapes::torus(30, 16, 2.0, 0.6);
    let (mut p, mut f) = t.clone().into_parts();
    let o = p.len() as u32;
    p.extend([
        [10.0, 0.0, 0.0],
        [11.0, 0.0, 0.0],
        [10.5, 1.0, 0.0],
        [10.5, -1.0, 0.0],
        [10.5, 0.0, 1.0],
        [12.0, 0.0, 0.0],
        [13.0, 0.0, 0.0],
    ]);
    f.extend([
        [o, o + 1, o + 2],
        [o + 1, o, o + 3],
        [o, o + 1, o + 4],
        [o + 5, o + 5, o + 6],
        [o + 5, o + 6, o + 1],
    ]);
    let m = TriMesh::new(p, f).unwrap();
    let s = quarter(&m);
    let r = report(&s.mesh);
    // The torus part was simplified; the odd faces are all still there.
    assert!(s.mesh.face_count() < m.face_count() / 2);
    let r0 = report(&m);
    assert!(r0.non_manifold_edges >= 1);
    assert_eq!(r.non_manifold_edges, r0.non_manifold_edges);
    assert_eq!(r.repeated_index_faces, 1);
    let n = s.mesh.face_count();
    let tail: Vec<[[f64; 3]; 3]> = s.mesh.triangles()[n - 5..]
        .iter()
        .map(|t| t.map(|v| s.mesh.positions()[v as usize]))
        .collect();
    let want: Vec<[[f64; 3]; 3]> = m.triangles()[m.face_count() - 5..]
        .iter()
        .map(|t| t.map(|v| m.positions()[v as usize]))
        .collect();
    assert_eq!(tail, want);
}

#[test]
fn degenerate_input_faces_do_not_panic() {
    // A torus with two vertices moved onto a neighbour: zero-length edges.
    let (mut p, f) = shapes::torus(20, 10, 2.0, 0.5).into_parts();
    p[1] = p[0];
    p[12] = p[11];
    let m = TriMesh::new(p, f).unwrap();
    let s = quarter(&m);
    let r = report(&s.mesh);
    assert!(r.is_closed_manifold() && r.genus == vec![Some(1)], "{r}");
}

/// A torus with its vertices moved by up to `jitter` of the tube radius.
fn jittered_torus(u: usize, v: usize, jitter: f64, seed: u64) -> TriMesh {
    let (mut p, f) = shapes::torus(u, v, 2.0, 0.5).into_parts();
    let mut x = seed | 1;
    let mut rnd = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for q in &mut p {
        for c in q.iter_mut() {
            *c += jitter * 0.5 * rnd();
        }
    }
    TriMesh::new(p, f).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn random_meshes_keep_manifold_and_genus(
        u in 3usize..24, v in 3usize..16, jitter in 0.0f64..0.6,
        seed in any::<u64>(), share in 0.0f64..1.0, which in 0usize..3,
    ) {
        let m = match which {
            0 => jittered_torus(u, v, jitter, seed),
            1 => shapes::icosphere((u % 3) as u32),
            _ => shapes::double_torus(200 + 40 * u),
        };
        let r0 = report(&m);
        let target = (share * m.face_count() as f64) as usize;
        let s = simplify_uniform(&m, target, &UniformOptions::default());
        let r1 = report(&s.mesh);
        prop_assert!(r1.is_closed_manifold(), "{}", r1);
        prop_assert_eq!(&r1.genus, &r0.genus);
        prop_assert_eq!(r1.misoriented_edges, 0);
        prop_assert!(s.mesh.face_count() <= m.face_count());
        if s.stop == Stop::Target {
            prop_assert!(s.mesh.face_count() + 1 >= target && s.mesh.face_count() <= target);
        }
    }

    #[test]
    fn random_soups_do_not_panic(
        tris in proptest::collection::vec((0u32..12, 0u32..12, 0u32..12), 0..40),
        coords in proptest::collection::vec(-1.0f64..1.0, 36),
        target in 0usize..40,
    ) {
        let p: Vec<[f64; 3]> = coords.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
        let t: Vec<[u32; 3]> = tris.iter().map(|&(a, b, c)| [a, b, c]).collect();
        let m = TriMesh::new(p, t).unwrap();
        let r0 = report(&m);
        let s = simplify_uniform(&m, target, &UniformOptions::default());
        let r1 = report(&s.mesh);
        prop_assert!(s.mesh.face_count() <= m.face_count());
        // Boundaries are never collapsed; nothing new becomes non-manifold.
        prop_assert_eq!(r1.boundary_edges, r0.boundary_edges);
        prop_assert!(r1.non_manifold_edges <= r0.non_manifold_edges);
        prop_assert!(r1.non_manifold_vertices <= r0.non_manifold_vertices);
    }
}
