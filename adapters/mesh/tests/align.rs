//! The alignment module end to end on built-in shapes: random rigid motions
//! recovered exactly, determinism, and errors instead of panics.
#![cfg(feature = "align")]

use std::sync::OnceLock;

use bfg::SplitMix64;
use bfg_mesh::align::{
    align, icp, kabsch, principal_axes_align, transform_mesh, AlignError, AlignOptions, AlignPath,
    Prepared, Refinement, SkeletonShape, Transform,
};
use bfg_mesh::{shapes, TriMesh};
use proptest::prelude::*;

/// A rotation from a unit quaternion of four numbers, and a translation.
fn rigid(q: [f64; 4], t: [f64; 3]) -> Transform {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-9);
    let [w, x, y, z] = q.map(|v| v / n);
    let r = [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ];
    Transform::from_parts(r, t)
}

/// Mean distance of the mesh vertices under two transforms, over the diagonal
/// (the landmark error with every vertex a landmark).
fn vertex_error(mesh: &TriMesh, a: &Transform, b: &Transform) -> f64 {
    let s: f64 = mesh
        .positions()
        .iter()
        .map(|&p| {
            let (x, y) = (a.apply(p), b.apply(p));
            ((x[0] - y[0]).powi(2) + (x[1] - y[1]).powi(2) + (x[2] - y[2]).powi(2)).sqrt()
        })
        .sum();
    s / mesh.vertex_count() as f64 / mesh.bounding_box_diagonal()
}

struct Shape {
    mesh: TriMesh,
    prepared: Prepared,
}

fn figure() -> &'static Shape {
    static S: OnceLock<Shape> = OnceLock::new();
    S.get_or_init(|| {
        let mesh = shapes::figure(3_000);
        let prepared = Prepared::new(&mesh, &AlignOptions::default()).unwrap();
        Shape { mesh, prepared }
    })
}

fn star() -> &'static Shape {
    static S: OnceLock<Shape> = OnceLock::new();
    S.get_or_init(|| {
        let mesh = shapes::star(4, 2_000);
        let prepared = Prepared::new(&mesh, &AlignOptions::default()).unwrap();
        Shape { mesh, prepared }
    })
}

fn recovers(shape: &Shape, x: Transform, opts: &AlignOptions) -> Result<(), TestCaseError> {
    let moved = transform_mesh(&shape.mesh, &x);
    let q = Prepared::new(&moved, opts).unwrap();
    let a = align(&shape.prepared, &q, opts).unwrap();
    prop_assert_eq!(a.path, AlignPath::Features);
    let e = vertex_error(&shape.mesh, &a.transform, &x);
    prop_assert!(e <= 1e-9, "vertex error {e}");
    prop_assert!(
        a.transform.max_abs_difference(&x) <= 1e-9 * (1.0 + shape.mesh.bounding_box_diagonal())
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 6, ..ProptestConfig::default() })]

    #[test]
    fn a_rigid_motion_of_the_figure_is_recovered(
        q in prop::array::uniform4(-1.0f64..1.0),
        t in prop::array::uniform3(-5.0f64..5.0),
    ) {
        prop_assume!(q.iter().map(|x| x * x).sum::<f64>() > 0.01);
        recovers(figure(), rigid(q, t), &AlignOptions::default())?;
    }

    #[test]
    fn a_rigid_motion_of_the_star_is_recovered(
        q in prop::array::uniform4(-1.0f64..1.0),
        t in prop::array::uniform3(-5.0f64..5.0),
    ) {
        prop_assume!(q.iter().map(|x| x * x).sum::<f64>() > 0.01);
        recovers(star(), rigid(q, t), &AlignOptions::default())?;
    }

    #[test]
    fn kabsch_recovers_any_rotation(
        q in prop::array::uniform4(-1.0f64..1.0),
        t in prop::array::uniform3(-5.0f64..5.0),
        pts in prop::collection::vec(prop::array::uniform3(-1.0f64..1.0), 4..20),
    ) {
        prop_assume!(q.iter().map(|x| x * x).sum::<f64>() > 0.01);
        let x = rigid(q, t);
        let dst: Vec<[f64; 3]> = pts.iter().map(|&p| x.apply(p)).collect();
        let (got, repaired) = kabsch(&pts, &dst, false).unwrap();
        prop_assert!(!repaired);
        prop_assert!(got.max_abs_difference(&x) < 1e-9);
        let (inv, _) = kabsch(&dst, &pts, false).unwrap();
        prop_assert!(inv.max_abs_difference(&x.inverse()) < 1e-9);
    }
}

#[test]
fn literal_recovers_the_figure() {
    let x = rigid([0.3, -0.5, 0.2, 0.9], [1.0, -2.0, 0.5]);
    let opts = AlignOptions::literal();
    let p = Prepared::new(&figure().mesh, &opts).unwrap();
    let q = Prepared::new(&transform_mesh(&figure().mesh, &x), &opts).unwrap();
    let a = align(&p, &q, &opts).unwrap();
    assert_eq!(a.path, AlignPath::Features);
    assert!(a.drms.unwrap() < 1e-9);
    assert_eq!(a.rmse, None);
    assert!(vertex_error(&figure().mesh, &a.transform, &x) < 1e-9);
}

#[test]
fn results_are_identical_across_runs() {
    let x = rigid([0.1, 0.7, -0.4, 0.2], [0.0, 3.0, 1.0]);
    // Some noise, so that the pair is not exact and refinement works.
    let mut rng = SplitMix64::new(5);
    let (pos, tris) = transform_mesh(&figure().mesh, &x).into_parts();
    let pos = pos
        .into_iter()
        .map(|p| p.map(|c| c + ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 1e-2))
        .collect();
    let noisy = TriMesh::new(pos, tris).unwrap();
    for refine in [
        Refinement::None,
        Refinement::PointToPoint,
        Refinement::PointToPlane,
    ] {
        let opts = AlignOptions {
            refine,
            ..AlignOptions::default()
        };
        let q1 = Prepared::new(&noisy, &opts).unwrap();
        let q2 = Prepared::new(&noisy, &opts).unwrap();
        let a1 = align(&figure().prepared, &q1, &opts).unwrap();
        let a2 = align(&figure().prepared, &q2, &opts).unwrap();
        assert_eq!(a1, a2);
        assert_eq!(
            a1.transform.row_major().map(f64::to_bits),
            a2.transform.row_major().map(f64::to_bits)
        );
        // From threads, too.
        let a3 = std::thread::scope(|s| {
            s.spawn(|| align(&figure().prepared, &q1, &opts).unwrap())
                .join()
                .unwrap()
        });
        assert_eq!(a1, a3);
        assert!(vertex_error(&figure().mesh, &a1.transform, &x) < 0.02);
    }
}

#[test]
fn errors_not_panics() {
    let o = AlignOptions::default();
    assert_eq!(
        Prepared::new(&TriMesh::default(), &o).unwrap_err(),
        AlignError::EmptyMesh
    );
    let points = TriMesh::new(vec![[0.0; 3], [1.0, 0.0, 0.0]], vec![]).unwrap();
    assert_eq!(Prepared::new(&points, &o).unwrap_err(), AlignError::NoFaces);
    let flat = TriMesh::new(
        vec![[0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]],
        vec![[0, 1, 2]],
    )
    .unwrap();
    assert_eq!(Prepared::new(&flat, &o).unwrap_err(), AlignError::ZeroArea);
    let bad = AlignOptions {
        hypotheses: 0,
        ..AlignOptions::default()
    };
    assert!(matches!(
        Prepared::new(&figure().mesh, &bad),
        Err(AlignError::InvalidOptions(_))
    ));
    assert!(matches!(
        align(&figure().prepared, &figure().prepared, &bad),
        Err(AlignError::InvalidOptions(_))
    ));
    for trim in [0.0, 1.5, f64::NAN] {
        let bad = AlignOptions {
            trim,
            ..AlignOptions::default()
        };
        assert!(bad.validate().is_err());
    }
    let huge = AlignOptions {
        samples: usize::MAX,
        ..AlignOptions::default()
    };
    assert!(matches!(
        Prepared::new(&figure().mesh, &huge),
        Err(AlignError::InvalidOptions(_))
    ));
    // A NaN initial pose for ICP comes back unchanged, without figures.
    let nan = Transform::translation([f64::NAN, 0.0, 0.0]);
    let a = icp(&figure().prepared, &figure().prepared, &nan, &o);
    assert!(a.rmse.is_none());
    assert!(AlignError::EmptyMesh.to_string().contains("no vertices"));
}

#[test]
fn degenerate_meshes_take_the_fallback() {
    let o = AlignOptions::default();
    // One triangle: a single skeleton node or a path of caps, no junction.
    let tri = TriMesh::new(
        vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        vec![[0, 1, 2]],
    )
    .unwrap();
    let p = Prepared::new(&tri, &o).unwrap();
    assert_ne!(p.skeleton_shape(), SkeletonShape::Branched);
    let a = align(&p, &p, &o).unwrap();
    assert!(a.transform.is_finite());
    // A tetrahedron against the figure: whatever the path, an answer.
    let t = Prepared::new(&shapes::tetrahedron(), &o).unwrap();
    let b = align(&t, &figure().prepared, &o).unwrap();
    assert!(b.transform.is_finite());
    // A torus: a cycle skeleton.
    let torus = shapes::torus(40, 12, 2.0, 0.5);
    let x = rigid([0.2, 0.1, 0.9, -0.3], [1.0, 1.0, 1.0]);
    let tp = Prepared::new(&torus, &o).unwrap();
    let tq = Prepared::new(&transform_mesh(&torus, &x), &o).unwrap();
    let c = align(&tp, &tq, &o).unwrap();
    assert!(c.transform.is_finite());
    assert!(c.rmse.unwrap() < 0.05 * tq.diagonal(), "{c:?}");
}

#[test]
fn principal_axes_recover_a_turned_figure() {
    let o = AlignOptions::default();
    let x = rigid([0.9, 0.1, 0.3, 0.2], [2.0, 0.0, 0.0]);
    let q = Prepared::new(&transform_mesh(&figure().mesh, &x), &o).unwrap();
    let a = principal_axes_align(&figure().prepared, &q, &o);
    assert_eq!(a.path, AlignPath::Fallback);
    assert!(vertex_error(&figure().mesh, &a.transform, &x) < 1e-3);
}
