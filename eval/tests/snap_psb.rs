//! Boundary snapping (`bfg_mesh::snap`) on the first benchmark mesh of
//! every class, when the data is present ($BFG_PSB, else
//! `../shared/data/psb` or `target/psb`); otherwise prints why and passes.

use bfg_eval::metrics::MeshEvaluator;
use bfg_eval::psb::dataset::Dataset;
use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::snap::{snap_boundaries, SnapOptions};

/// On every class's first mesh the snapped labels are a partition into the
/// same segments (none lost: each has faces outside its bands on these
/// meshes), the same on a second run, and they move only part of the
/// faces; over the 19 meshes the people's GCE does not get worse.
#[test]
fn snapping_the_default_on_one_mesh_per_class() {
    let Some(root) = bfg_eval::data::psb_or_skip("snap_psb") else {
        return;
    };
    let mut data = Dataset::open(&root).unwrap();
    data.limit_per_class(1);
    let o = SnapOptions::default();
    let (mut before, mut after) = (0.0, 0.0);
    for e in &data.meshes {
        let mesh = read_mesh(&data.mesh_path(e.id), &ReadOptions::default()).unwrap();
        let humans = data.read_humans(e.id, mesh.face_count()).unwrap();
        let opts = AnalyseOptions {
            snap: None,
            ..AnalyseOptions::default()
        };
        let labels = analyse(&mesh, &opts).face_labels(&mesh, Domain::Vertices);
        let snapped = snap_boundaries(&mesh, &labels, &o);
        assert_eq!(
            snapped,
            snap_boundaries(&mesh, &labels, &o),
            "mesh {}",
            e.id
        );
        let set = |l: &[u32]| {
            let mut v = l.to_vec();
            v.sort_unstable();
            v.dedup();
            v
        };
        assert!(set(&snapped).iter().all(|x| set(&labels).contains(x)));
        let moved = snapped.iter().zip(&labels).filter(|(a, b)| a != b).count();
        assert!(
            moved < mesh.face_count() / 2,
            "mesh {}: {moved} faces moved",
            e.id
        );
        let ev = MeshEvaluator::with_humans(&mesh, &humans);
        let (g0, g1) = (
            ev.evaluate(&labels, &humans).gce,
            ev.evaluate(&snapped, &humans).gce,
        );
        println!(
            "mesh {} {}: GCE {g0:.3} -> {g1:.3}, {moved} faces moved",
            e.id, e.class
        );
        before += g0;
        after += g1;
    }
    assert!(after <= before, "GCE {before} -> {after}");
}
