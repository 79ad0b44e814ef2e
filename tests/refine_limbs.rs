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

/// Probe points of `detailed_figure`: torso, then the middle of each
/// forearm, shin and the head.
const PROBES: [(&str, [f64; 3]); 6] = [
    ("torso", [0.0, 0.0, 0.0]),
    ("right forearm", [-3.2, 0.0, 0.8]),
    ("left forearm", [3.2, 0.0, 0.8]),
    ("right shin", [-0.6, 0.0, -4.4]),
    ("left shin", [0.6, 0.0, -4.4]),
    ("head", [0.0, 0.0, 3.0]),
];

fn probe_labels(mesh: &TriMesh, method: &SegmentMethod) -> Vec<u32> {
    let l = labels(mesh, method);
    PROBES.iter().map(|&(_, p)| l[nearest(mesh, p)]).collect()
}

#[test]
fn probe() {
    let m = shapes::detailed_figure(20_000);
    let sub = subdivide_midpoint(&m).unwrap().mesh;
    for share in [0.0, 0.15, 0.25, 0.35] {
        let o = SegmentMethod::Refined(RefineOptions {
            limb_share: share,
            ..RefineOptions::default()
        });
        for (name, mesh) in [("1x", &m), ("4x", &sub)] {
            let l = labels(mesh, &o);
            let k = l.iter().max().unwrap() + 1;
            eprintln!(
                "{share} {name}: {} segments, probes {:?}",
                k,
                probe_labels(mesh, &o)
            );
            for seg in 0..k {
                let vs: Vec<usize> = (0..l.len()).filter(|&v| l[v] == seg).collect();
                let c: Vec<f64> = (0..3)
                    .map(|d| {
                        vs.iter().map(|&v| mesh.positions()[v][d]).sum::<f64>() / vs.len() as f64
                    })
                    .collect();
                eprintln!("   seg {seg}: {} vertices at {:.2?}", vs.len(), c);
            }
        }
    }
}
