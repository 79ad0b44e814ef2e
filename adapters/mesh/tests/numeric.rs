//! Numerical robustness (docs/robustness.md#numerical-robustness): meshes
//! scaled by 1e-6 and 1e6, collinear, coplanar and coincident feature sets,
//! skeletons without a junction or without a cap, and coordinates so large
//! that their differences overflow. Each case asserts the documented result.
#![cfg(feature = "align")]

use bfg_mesh::align::{
    align, kabsch, transform_mesh, AlignOptions, Prepared, SkeletonShape, Transform,
};
use bfg_mesh::analyse::{analyse, AnalyseOptions};
use bfg_mesh::{shapes, TriMesh};

fn scaled(m: &TriMesh, s: f64) -> TriMesh {
    let (p, t) = m.clone().into_parts();
    TriMesh::new(p.into_iter().map(|q| q.map(|c| c * s)).collect(), t).unwrap()
}

/// A quarter turn about z and a shift.
fn motion(shift: f64) -> Transform {
    Transform::from_parts(
        [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
        [shift, 2.0 * shift, -shift],
    )
}

/// Segmentation never reads positions except for AutoBFG's primer seed
/// (the vertex nearest the centroid), which scaling by a power of ten keeps
/// (up to rounding on near-ties, none on this shape): the labels at 1e-6
/// and 1e6 are the labels at 1.
#[test]
fn segmentation_is_scale_invariant() {
    let m = shapes::figure(4_000);
    let base = analyse(&m, &AnalyseOptions::default());
    for s in [1e-6, 1e6] {
        let a = analyse(&scaled(&m, s), &AnalyseOptions::default());
        assert_eq!(a.segmentation.labels, base.segmentation.labels, "scale {s}");
        assert_eq!(a.analysis.bfg, base.analysis.bfg, "scale {s}");
        // The skeleton scales with the mesh.
        for (p, q) in a.skeleton.positions().iter().zip(base.skeleton.positions()) {
            for k in 0..3 {
                assert!((p[k] - q[k] * s).abs() <= 1e-9 * s, "scale {s}");
            }
        }
    }
}

/// Alignment at 1e-6 and 1e6: every distance threshold is relative to the
/// bounding-box diagonal, so a rigid motion is recovered at any scale, the
/// translation to within 1e-9 of the mesh's size.
#[test]
fn alignment_recovers_motions_at_any_scale() {
    let opts = AlignOptions::default();
    for s in [1e-6, 1.0, 1e6] {
        let m = scaled(&shapes::figure(4_000), s);
        let x = motion(0.3 * s);
        let p = Prepared::new(&m, &opts).unwrap();
        let q = Prepared::new(&transform_mesh(&m, &x), &opts).unwrap();
        let a = align(&p, &q, &opts).unwrap();
        let l = a.transform.linear();
        let xl = x.linear();
        for i in 0..3 {
            for j in 0..3 {
                assert!((l[i][j] - xl[i][j]).abs() < 1e-9, "scale {s}: {l:?}");
            }
        }
        let (t, xt) = (a.transform.translation_part(), x.translation_part());
        for k in 0..3 {
            assert!(
                (t[k] - xt[k]).abs() < 1e-9 * s,
                "scale {s}: {t:?} vs {xt:?}"
            );
        }
    }
}

fn apply_all(t: &Transform, pts: &[[f64; 3]]) -> Vec<[f64; 3]> {
    pts.iter().map(|p| t.apply(*p)).collect()
}

fn close(a: &[[f64; 3]], b: &[[f64; 3]], tol: f64) -> bool {
    a.iter()
        .zip(b)
        .all(|(p, q)| (0..3).all(|k| (p[k] - q[k]).abs() <= tol))
}

/// Collinear features leave the rotation about their line undetermined:
/// Kabsch returns some proper rotation (deterministically) that still maps
/// every point onto its partner exactly.
#[test]
fn collinear_features_are_fitted_exactly_with_some_rotation() {
    let src: Vec<[f64; 3]> = (0..5).map(|i| [i as f64, 2.0 * i as f64, 0.5]).collect();
    let x = motion(1.0);
    let dst = apply_all(&x, &src);
    let (t, repaired) = kabsch(&src, &dst, false).unwrap();
    assert!(!repaired);
    assert!(close(&apply_all(&t, &src), &dst, 1e-9));
    assert!((t.scale() - 1.0).abs() < 1e-12);
    assert_eq!(kabsch(&src, &dst, false).unwrap().0, t, "deterministic");
}

/// Coplanar (and not collinear) features determine the rotation: Kabsch
/// recovers it exactly, with a reflection repaired when the best orthogonal
/// map would mirror the plane.
#[test]
fn coplanar_features_determine_the_rotation() {
    let src = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 2.0, 0.0],
        [3.0, 1.0, 0.0],
    ];
    let x = motion(-2.0);
    let dst = apply_all(&x, &src);
    let (t, repaired) = kabsch(&src, &dst, false).unwrap();
    assert!(t.max_abs_difference(&x) < 1e-12);
    // The SVD of a planar H has a zero singular value; det(VUᵀ) may come out
    // −1, which is repaired — either way the fit is exact.
    let _ = repaired;
    assert!(close(&apply_all(&t, &src), &dst, 1e-12));
}

/// All feature points identical: only the translation is determined; Kabsch
/// returns a rotation (the SVD of the zero matrix) plus the translation
/// that maps the point onto its partner, and scale 1 (documented: "1 when
/// the source points coincide").
#[test]
fn identical_features_give_the_translation() {
    let src = [[1.0, 2.0, 3.0]; 4];
    let dst = [[-1.0, 0.5, 7.0]; 4];
    for scale in [false, true] {
        let (t, _) = kabsch(&src, &dst, scale).unwrap();
        assert!(close(&apply_all(&t, &src), &dst, 1e-12), "scale {scale}");
        assert!((t.scale() - 1.0).abs() < 1e-12, "scale {scale}");
    }
    // Coincident targets with distinct sources and a fitted scale: the
    // least-squares fit collapses the source onto the point (s = 0) — found
    // by the `align` fuzz target, documented, not an error.
    let src = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    let (t, _) = kabsch(&src, &dst[..3], true).unwrap();
    assert_eq!(t.scale(), 0.0);
    assert!(close(&apply_all(&t, &src), &dst[..3], 1e-12));
}

/// Skeletons without a junction (a path: two caps) or without a cap (a
/// cycle) or with neither (a single node): the features follow the
/// documented rule (path or cycle: the ends and the middle; single: none,
/// the principal-axes fallback answers), and a rigid motion of each shape is
/// recovered up to its symmetry — the surface distance after alignment is
/// what must be small.
#[test]
fn skeletons_without_junctions_or_caps() {
    let opts = AlignOptions::default();
    let mut seen = Vec::new();
    for (name, m) in [
        ("icosphere", shapes::icosphere(3)),
        ("torus", shapes::torus(48, 16, 3.0, 1.0)),
        ("thin torus", shapes::torus(200, 6, 10.0, 0.3)),
        ("tetrahedron", shapes::tetrahedron()),
    ] {
        let p = Prepared::new(&m, &opts).unwrap();
        let shape = p.skeleton_shape();
        let n = p.features().len();
        match shape {
            // The two ends and the middle node (none on a two-node path).
            SkeletonShape::Path | SkeletonShape::Cycle => {
                assert!((2..=3).contains(&n), "{name}: {shape:?} {n}")
            }
            SkeletonShape::Single => assert_eq!(n, 0, "{name}"),
            // Caps and junctions: a torus has junctions and no cap.
            SkeletonShape::Branched => assert!(n >= 1, "{name}"),
        }
        seen.push((name, shape));
        let q = Prepared::new(&transform_mesh(&m, &motion(0.5)), &opts).unwrap();
        let a = align(&p, &q, &opts).unwrap();
        assert!(a.transform.is_finite(), "{name}");
        assert!(
            a.rmse.unwrap() < 2e-2 * p.diagonal(),
            "{name} {shape:?}: {:?}",
            a.rmse
        );
    }
    println!("{seen:?}");
    assert!(
        seen.iter().any(|(_, s)| *s != SkeletonShape::Branched),
        "{seen:?}"
    );
}

/// Found by the `align` fuzz target: a mesh 5.5e303 away from the origin
/// made a surface-ICP query non-finite, and kiddo panicked comparing NaN
/// distances. Queries with a non-finite coordinate now count as infinitely
/// far (bfg_mesh::align surface.rs); alignment answers without a panic.
#[test]
fn regression_far_away_mesh_does_not_panic_the_kd_tree() {
    let pos = vec![
        [-8.0, -6.9921875, -4.984375],
        [-2.9765625, -0.96875, 1.0390625],
        [3.046875, 5.6796875, 7.0625],
        [3.62604440436583e-217, -8.0, -8.0],
        [-7.71484375, -8.0, -5.98828125],
    ];
    let faces = vec![[1, 0, 4], [3, 1, 0], [0, 4, 2], [4, 0, 0]];
    let a = TriMesh::new(pos, faces).unwrap();
    let b = transform_mesh(
        &a,
        &Transform::translation([-7.0, -7.0, -5.498178540624533e303]),
    );
    let opts = AlignOptions {
        hypotheses: 2,
        samples: 256,
        icp_iterations: 3,
        screen_iterations: 0,
        ..AlignOptions::default()
    };
    let p = Prepared::new(&a, &opts).unwrap();
    let q = Prepared::new(&b, &opts).unwrap();
    let r = align(&p, &q, &opts).unwrap();
    assert_eq!(r.correspondences.is_empty(), r.drms.is_none());
}

/// Found by the `align` fuzz target: a mesh 3.6e307 from the origin. The
/// centroid sums overflow, so the transform is not finite — documented
/// behaviour beyond the finite range (docs/robustness.md#numerical-range),
/// and no panic.
#[test]
fn regression_beyond_the_finite_range_alignment_answers_without_a_panic() {
    let pos = vec![
        [-4.0, -8.0, 0.0],
        [1.0, -7.875, -6.0],
        [-6.21484375, 5.562701372587764e-309, 0.1875],
        [-3.92578125, -8.0, -7.5390625],
        [-8.0, -8.0, -8.0],
        [-7.00390625, -7.0, -8.0],
        [-7.01171875, -3.720660694942353e-103, 2.0390625],
        [-6.0, -7.0, -8.0],
        [-7.0, -5.0, -7.0],
    ];
    let faces = vec![[2, 6, 8], [0, 3, 6], [6, 6, 0], [0, 0, 0]];
    let a = TriMesh::new(pos, faces).unwrap();
    let b = transform_mesh(
        &a,
        &Transform::translation([-3.6218229334726067e307, 0.0, -8.0]),
    );
    let opts = AlignOptions {
        scale: true,
        hypotheses: 1,
        samples: 1,
        icp_iterations: 0,
        screen_iterations: 0,
        ..AlignOptions::default()
    };
    let p = Prepared::new(&a, &opts).unwrap();
    let q = Prepared::new(&b, &opts).unwrap();
    let r = align(&p, &q, &opts).unwrap();
    assert!(!r.transform.is_finite());
}
