//! Limb units (decision D69): on a figure whose hands, feet and head end
//! in small appendages (fingers, toes, ears), every limb is a chain between
//! two junctions; the default merges such limbs into the body, the limb rule
//! gives each its own part, at 1× and at 4× the faces.

use bfg::{auto_bfg, segment_with_geometry, RefineOptions, SeedOptions, SegmentMethod};
use bfg_mesh::resample::subdivide_midpoint;
use bfg_mesh::{shapes, TriMesh};

/// Vertex labels of `mesh` under `method` (AutoBFG on the mesh graph).
fn labels(mesh: &TriMesh, method: &SegmentMethod) -> Vec<u32> {
    let g = mesh.graph();
    let a = auto_bfg(&g, mesh.positions(), &SeedOptions::default());
    segment_with_geometry(&g, &a.bfg, mesh.positions(), method).labels
}

/// The vertex nearest `p`.
fn nearest(mesh: &TriMesh, p: [f64; 3]) -> usize {
    let d = |q: [f64; 3]| (0..3).map(|k| (q[k] - p[k]).powi(2)).sum::<f64>();
    (0..mesh.vertex_count())
        .min_by(|&a, &b| d(mesh.positions()[a]).total_cmp(&d(mesh.positions()[b])))
        .unwrap()
}

/// Probe points of `detailed_figure`: the torso, then each limb's far end
/// (hand, foot, the head's top half) and its middle (forearm, shin, neck).
const PROBES: [(&str, [f64; 3], [f64; 3]); 5] = [
    ("right arm", [-4.1, 0.0, 0.8], [-3.0, 0.0, 0.8]),
    ("left arm", [4.1, 0.0, 0.8], [3.0, 0.0, 0.8]),
    ("right leg", [-0.6, 0.0, -5.8], [-0.6, 0.0, -4.4]),
    ("left leg", [0.6, 0.0, -5.8], [0.6, 0.0, -4.4]),
    ("head", [0.0, 0.0, 3.0], [0.0, 0.0, 2.5]),
];

/// For each limb of [`PROBES`], the labels at its end and its middle; and
/// the torso's label.
fn limb_labels(mesh: &TriMesh, method: &SegmentMethod) -> (u32, Vec<[u32; 2]>) {
    let l = labels(mesh, method);
    let at = |p| l[nearest(mesh, p)];
    let limbs = PROBES.iter().map(|&(_, a, b)| [at(a), at(b)]).collect();
    (at([0.0, 0.0, 0.0]), limbs)
}

/// Measured (`detailed_figure(20_000)`): `front_size()` (limb units off) puts
/// both hands, both feet and the head into the torso's segment (the chain
/// splits cut the arms and legs near the body, so the limbs' middles are
/// parts of their own but their ends are not); with limb units every
/// limb's end and middle share one part of its own, at 1× and 4×.
#[test]
fn limb_units_give_each_limb_of_a_detailed_figure_its_own_part() {
    let m = shapes::detailed_figure(20_000);
    let sub = subdivide_midpoint(&m).unwrap().mesh;
    let on = SegmentMethod::refined(); // limb_share 0.25
    let off = SegmentMethod::Refined(RefineOptions::front_size());
    for (res, mesh) in [("1x", &m), ("4x", &sub)] {
        let (torso, limbs) = limb_labels(mesh, &off);
        let merged = limbs.iter().filter(|l| l[0] == torso).count();
        assert_eq!(merged, 5, "{res}, off: {torso} {limbs:?}");
        let (torso, limbs) = limb_labels(mesh, &on);
        for (&(name, _, _), l) in PROBES.iter().zip(&limbs) {
            assert_eq!(l[0], l[1], "{res}, {name}: end and middle apart");
            assert_ne!(l[0], torso, "{res}, {name}: in the torso");
        }
        let mut own: Vec<u32> = limbs.iter().map(|l| l[0]).collect();
        own.sort_unstable();
        own.dedup();
        assert_eq!(own.len(), 5, "{res}: limbs share parts {limbs:?}");
    }
}
