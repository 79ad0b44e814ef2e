//! Issue 13: the default refined segmentation on a shape and on its
//! midpoint subdivision (the same surface, 4× the faces) is nearly the same,
//! and reading geometry (`FrontMeasure::Perimeter`) does not depend on the
//! shape's scale.

use bfg::{
    auto_bfg, segment_with_geometry, FrontMeasure, RefineOptions, SeedOptions, SegmentMethod,
};
use bfg_mesh::resample::{
    majority_to_parent, nearest_faces, simplify_uniform, subdivide_midpoint, UniformOptions,
};
use bfg_mesh::write::face_labels_from_vertex_labels;
use bfg_mesh::{shapes, TriMesh};

/// Face labels of `mesh` under `method` (AutoBFG on the mesh graph, corner
/// majority), as the benchmark scores them.
fn face_labels(mesh: &TriMesh, method: &SegmentMethod) -> Vec<u32> {
    let g = mesh.graph();
    let a = auto_bfg(&g, mesh.positions(), &SeedOptions::default());
    let s = segment_with_geometry(&g, &a.bfg, mesh.positions(), method);
    face_labels_from_vertex_labels(mesh, &s.labels)
}

/// 1 − Rand index of two labelings of the same items: the share of item
/// pairs that one labeling puts together and the other apart. O(n log n)
/// (contingency counts by sorting).
fn one_minus_ri(a: &[u32], b: &[u32]) -> f64 {
    assert_eq!(a.len(), b.len());
    let n = a.len() as f64;
    let pairs = |mut v: Vec<u64>| {
        v.sort_unstable();
        let mut s = 0.0;
        let mut i = 0;
        while i < v.len() {
            let j = i + v[i..].iter().take_while(|&&x| x == v[i]).count();
            let c = (j - i) as f64;
            s += c * (c - 1.0) / 2.0;
            i = j;
        }
        s
    };
    let sa = pairs(a.iter().map(|&x| x as u64).collect());
    let sb = pairs(b.iter().map(|&x| x as u64).collect());
    let sab = pairs(
        a.iter()
            .zip(b)
            .map(|(&x, &y)| ((x as u64) << 32) | y as u64)
            .collect(),
    );
    (sa + sb - 2.0 * sab) / (n * (n - 1.0) / 2.0)
}

#[test]
fn one_minus_ri_by_hand() {
    // 4 items: {0,1},{2,3} against {0,1,2},{3}: pairs together in the
    // first: 01, 23; in the second: 01, 02, 12. Disagreeing: 23, 02, 12 →
    // 3 of 6.
    assert_eq!(one_minus_ri(&[0, 0, 1, 1], &[5, 5, 5, 7]), 0.5);
    assert_eq!(one_minus_ri(&[0, 0, 1, 1], &[3, 3, 2, 2]), 0.0);
}

/// The default's difference between a shape's segmentation and its 4×
/// subdivision's (fine labels mapped back by majority), for each shape.
fn resolution_difference(mesh: &TriMesh, method: &SegmentMethod) -> f64 {
    let coarse = face_labels(mesh, method);
    let sub = subdivide_midpoint(mesh).unwrap();
    let fine = face_labels(&sub.mesh, method);
    let back = majority_to_parent(&fine, &sub.parent, mesh.face_count());
    one_minus_ri(&coarse, &back)
}

/// Measured: figure 0.001 (perimeter 0.002), star 0.007 (0.014), detailed
/// figure with fingers 0.009 (0.009; limb units, D69). Not the
/// torus: its profile is symmetric, every split there is a near-tie, and the
/// two resolutions differ by 1 − RI 0.48 (docs/segmentation.md#front-measure).
#[test]
fn default_is_nearly_the_same_at_4x_on_built_in_shapes() {
    let perimeter = SegmentMethod::Refined(RefineOptions {
        measure: FrontMeasure::Perimeter,
        ..RefineOptions::default()
    });
    for (name, mesh, tol) in [
        ("figure", shapes::figure(10_000), 0.05),
        ("star", shapes::star(5, 10_000), 0.05),
        ("detailed figure", shapes::detailed_figure(20_000), 0.05),
    ] {
        for m in [SegmentMethod::refined(), perimeter] {
            let d = resolution_difference(&mesh, &m);
            assert!(d <= tol, "{name}: 1 - RI {d} between 1x and 4x");
        }
    }
}

#[test]
fn scaling_positions_does_not_change_the_perimeter_segmentation() {
    let m = SegmentMethod::Refined(RefineOptions {
        measure: FrontMeasure::Perimeter,
        ..RefineOptions::default()
    });
    let mesh = shapes::figure(10_000);
    let base = face_labels(&mesh, &m);
    for k in [1e-3, 2.5, 1e4] {
        let (p, t) = mesh.clone().into_parts();
        let scaled = TriMesh::new(p.iter().map(|q| q.map(|c| c * k)).collect(), t).unwrap();
        assert_eq!(face_labels(&scaled, &m), base, "scale {k}");
    }
}

/// Face labels of `mesh` by the product's default pipeline
/// (`SeedOptions::refined()`, `SegmentMethod::refined()`).
fn default_face_labels(mesh: &TriMesh) -> Vec<u32> {
    let g = mesh.graph();
    let a = auto_bfg(&g, mesh.positions(), &SeedOptions::refined());
    let s = segment_with_geometry(&g, &a.bfg, mesh.positions(), &SegmentMethod::refined());
    face_labels_from_vertex_labels(mesh, &s.labels)
}

/// The ¼-faces copy (D48, near uniform) against the original
/// (docs/segmentation.md#where-the-quarter-copy-difference-comes-from):
/// the floor of the measure — the original's default labels carried to
/// the copy and back by nearest face centroid — and the default's own
/// difference, the copy's labels carried to the original faces. Measured
/// (round trip, ¼ vs original): figure 10k 0.0033, 0.0282; star 10k
/// 0.0042, 0.0441. Not the detailed figure: its lattice triangulation
/// gives a hop metric the near-uniform copy does not have, and before
/// the limb rests (D101) at 20k and 80k its ¼ copy differed by 0.57 and
/// 0.55 (a round trip of 0.008 and 0.004; both copies closed, genus 0;
/// the D80 finding); with them 0.068 at 20k
/// (`limb_rests_keep_the_detailed_figure_limbs`).
#[test]
fn quarter_copy_round_trip_and_default_on_built_in_shapes() {
    for (name, mesh, tol) in [
        ("figure", shapes::figure(10_000), 0.05),
        ("star", shapes::star(5, 10_000), 0.05),
    ] {
        let lo = default_face_labels(&mesh);
        let q = simplify_uniform(&mesh, mesh.face_count() / 4, &UniformOptions::default()).mesh;
        let near = nearest_faces(&q, &mesh);
        let back = nearest_faces(&mesh, &q);
        let rt: Vec<u32> = near
            .iter()
            .map(|&g| lo[back[g as usize] as usize])
            .collect();
        let floor = one_minus_ri(&lo, &rt);
        assert!(
            floor <= 0.01,
            "{name}: round trip through the ¼ copy {floor}"
        );
        let lq = default_face_labels(&q);
        let lq: Vec<u32> = near.iter().map(|&g| lq[g as usize]).collect();
        let d = one_minus_ri(&lo, &lq);
        assert!(d <= tol, "{name}: 1 - RI {d} between 1x and the ¼ copy");
    }
}

/// Face labels of `mesh` on geodesic levels (D89–D90,
/// `SeedOptions::geodesic_levels()`, `RefineOptions::geodesic_levels()`).
fn geodesic_face_labels(mesh: &TriMesh) -> Vec<u32> {
    let g = mesh.graph();
    let a = auto_bfg(&g, mesh.positions(), &SeedOptions::geodesic_levels());
    let m = SegmentMethod::Refined(RefineOptions::geodesic_levels());
    let s = segment_with_geometry(&g, &a.bfg, mesh.positions(), &m);
    face_labels_from_vertex_labels(mesh, &s.labels)
}

/// Geodesic levels (docs/segmentation.md#geodesic-levels) on the shapes
/// of the ¼-copy test above, and on the lattice-built detailed figure,
/// whose default segmentation differed from its ¼ copy's by 0.569 before
/// the limb rests (D101; 0.068 with them) because its hop metric is not
/// the copy's: the bands follow the surface, not the triangulation. Measured 1 − RI against the original (¼ copy, 4×):
/// detailed figure 20k 0.0051, 0.0119; figure 10k 0.0136, 0.0477 (the
/// default: 0.0282 at ¼); star 10k 0.0480, 0.0033 (default 0.0441).
#[test]
fn geodesic_levels_hold_on_the_quarter_copy() {
    for (name, mesh, tol_q, tol_4) in [
        (
            "detailed figure",
            shapes::detailed_figure(20_000),
            0.02,
            0.03,
        ),
        ("figure", shapes::figure(10_000), 0.03, 0.06),
        ("star", shapes::star(5, 10_000), 0.06, 0.01),
    ] {
        let lo = geodesic_face_labels(&mesh);
        let q = simplify_uniform(&mesh, mesh.face_count() / 4, &UniformOptions::default()).mesh;
        let near = nearest_faces(&q, &mesh);
        let lq = geodesic_face_labels(&q);
        let lq: Vec<u32> = near.iter().map(|&g| lq[g as usize]).collect();
        let dq = one_minus_ri(&lo, &lq);
        assert!(dq <= tol_q, "{name}: 1 - RI {dq} between 1x and the ¼ copy");
        if name == "detailed figure" {
            // Torso, two legs, two arms, head at both resolutions (the
            // default before D101: six parts here, fourteen on the ¼ copy).
            let parts = |l: &[u32]| l.iter().max().map_or(0, |&m| m as usize + 1);
            assert_eq!((parts(&lo), parts(&lq)), (6, 6), "{name}: part counts");
        }
        let fine = subdivide_midpoint(&mesh).unwrap();
        let l4 = geodesic_face_labels(&fine.mesh);
        let l4 = majority_to_parent(&l4, &fine.parent, mesh.face_count());
        let d4 = one_minus_ri(&lo, &l4);
        assert!(d4 <= tol_4, "{name}: 1 - RI {d4} between 1x and 4x");
    }
}

/// Limb rests (D101, docs/segmentation.md#limb-rests) on the detailed
/// figure, the standing man: without them the default's torso
/// took the arms and the legs (one segment of 85% of the faces, each tip
/// cut ending at a finger or a toe). With them no segment holds more than
/// a quarter of the faces at any resolution (measured: the largest is
/// 22.7% at 1×, 16.4% on the ¼ copy, 22.6% at 4×), and the ¼ copy's
/// segmentation differs from the original's by 1 − RI 0.068 (before
/// D101: 0.569), the 4× copy's by 0.002.
#[test]
fn limb_rests_keep_the_detailed_figure_limbs() {
    let mesh = shapes::detailed_figure(20_000);
    let lo = default_face_labels(&mesh);
    let largest = |l: &[u32]| {
        let mut n = vec![0usize; l.iter().max().map_or(0, |&m| m as usize + 1)];
        for &x in l {
            n[x as usize] += 1;
        }
        n.into_iter().max().unwrap_or(0) as f64 / l.len() as f64
    };
    let q = simplify_uniform(&mesh, mesh.face_count() / 4, &UniformOptions::default()).mesh;
    let near = nearest_faces(&q, &mesh);
    let lq = default_face_labels(&q);
    let lq: Vec<u32> = near.iter().map(|&g| lq[g as usize]).collect();
    let fine = subdivide_midpoint(&mesh).unwrap();
    let l4 = majority_to_parent(
        &default_face_labels(&fine.mesh),
        &fine.parent,
        mesh.face_count(),
    );
    for (what, l) in [("1x", &lo), ("the ¼ copy", &lq), ("4x", &l4)] {
        let big = largest(l);
        assert!(big <= 0.25, "{what}: a segment of {big} of the faces");
    }
    let (dq, d4) = (one_minus_ri(&lo, &lq), one_minus_ri(&lo, &l4));
    assert!(dq <= 0.1, "1 - RI {dq} between 1x and the ¼ copy");
    assert!(d4 <= 0.01, "1 - RI {d4} between 1x and 4x");
}
