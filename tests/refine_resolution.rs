//! Issue 13: the default refined segmentation on a shape and on its
//! midpoint subdivision (the same surface, 4× the faces) is nearly the same,
//! and reading geometry (`FrontMeasure::Perimeter`) does not depend on the
//! shape's scale.

use bfg::{
    auto_bfg, segment_with_geometry, FrontMeasure, RefineOptions, SeedOptions, SegmentMethod,
};
use bfg_mesh::resample::{majority_to_parent, subdivide_midpoint};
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
