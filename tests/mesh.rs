//! End-to-end tests on meshes: skeleton loops against genus, rigid
//! invariance of AutoBFG, determinism, and the Princeton benchmark when it is
//! present.

use bfg::{auto_bfg, segment, topo_bfg, SeedOptions, SegmentMethod, Skeleton, SkeletonOptions};
use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
use bfg_mesh::{shapes, DualKind, TriMesh};

fn skeleton_loops(mesh: &TriMesh) -> usize {
    let g = mesh.graph();
    let a = auto_bfg(&g, mesh.positions(), &SeedOptions::default());
    Skeleton::new(&a.bfg, mesh.positions(), &SkeletonOptions::default()).loops()
}

#[test]
fn skeleton_loops_follow_genus() {
    assert_eq!(skeleton_loops(&shapes::figure(20_000)), 0);
    assert_eq!(skeleton_loops(&shapes::icosphere(4)), 0);
    assert_eq!(skeleton_loops(&shapes::torus(96, 32, 3.0, 1.0)), 1);
    assert_eq!(skeleton_loops(&shapes::double_torus(20_000)), 2);
}

/// Issue 13: the refinement that counted fronts (`RefineOptions::counted`)
/// merged one to three limbs of the figure into the body at 30k and 50k
/// vertices; the default keeps five tip parts at those sizes and on the
/// midpoint subdivision of the 20k figure (the same surface, 4× the faces).
#[test]
fn figure_keeps_five_limbs_at_every_resolution() {
    let fine = bfg_mesh::resample::subdivide_midpoint(&shapes::figure(20_000))
        .unwrap()
        .mesh;
    for mesh in [
        shapes::figure(5_000),
        shapes::figure(30_000),
        shapes::figure(50_000),
        fine,
    ] {
        let a = analyse(&mesh, &AnalyseOptions::default());
        let [tips, _, _] = a.segmentation.kind_counts();
        assert_eq!(tips, 5, "{} vertices", mesh.vertex_count());
    }
}

#[test]
fn figure_segments_into_five_limbs() {
    let mesh = shapes::figure(20_000);
    for opts in [AnalyseOptions::literal(), AnalyseOptions::default()] {
        let a = analyse(&mesh, &opts);
        let [lone, caps, _pipes, junctions] = a.analysis.bfg.kind_counts();
        assert_eq!((lone, caps), (0, 5), "head, two arms, two legs");
        assert!(junctions >= 1);
        let [tips, _, _] = a.segmentation.kind_counts();
        assert_eq!(tips, 5, "{:?}", opts.segment);
        // Every vertex labelled.
        assert!(a.segmentation.labels.iter().all(|&l| l != bfg::NONE));
    }
    let a = analyse(&mesh, &AnalyseOptions::default());
    // The refined tip parts stop at the torso: each limb part lies beyond
    // the torso ellipsoid (|x| > 1 for arms, z < -1.4 for legs, z > 1.4
    // for the head) for most of its vertices.
    let mut outside = vec![(0usize, 0usize); a.segmentation.segment_count()];
    for (v, &l) in a.segmentation.labels.iter().enumerate() {
        let p = mesh.positions()[v];
        let beyond = p[0].abs() > 1.0 || p[2].abs() > 1.4;
        outside[l as usize].1 += 1;
        if beyond {
            outside[l as usize].0 += 1;
        }
    }
    for (s, &(o, n)) in outside.iter().enumerate() {
        if a.segmentation.kinds[s] == bfg::PartKind::Tip {
            assert!(o * 10 >= n * 9, "tip part {s}: {o} of {n} beyond the torso");
        }
    }
    // The skeleton's caps are near the limb ends: farther from the origin
    // than any junction.
    let sk = &a.skeleton;
    let r = |p: [f64; 3]| (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    let min_cap = (0..sk.node_count())
        .filter(|&i| sk.kinds()[i] == bfg::FrontKind::Cap)
        .map(|i| r(sk.positions()[i]))
        .fold(f64::INFINITY, f64::min);
    let max_junction = (0..sk.node_count())
        .filter(|&i| sk.kinds()[i] == bfg::FrontKind::Junction)
        .map(|i| r(sk.positions()[i]))
        .fold(0.0, f64::max);
    assert!(min_cap > 2.0 * max_junction, "{min_cap} vs {max_junction}");
}

/// Rotation from a (normalised) quaternion.
fn rotate(q: [f64; 4], p: [f64; 3]) -> [f64; 3] {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let [w, x, y, z] = q.map(|c| c / n);
    let m = [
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
    [0, 1, 2].map(|i| m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2])
}

/// The figure with a small deterministic jitter, so no two vertices tie for
/// "nearest to the centroid" (the figure itself is mirror-symmetric).
fn jittered_figure() -> TriMesh {
    let (mut positions, triangles) = shapes::figure(15_000).into_parts();
    let mut rng = bfg::SplitMix64::new(42);
    for p in &mut positions {
        for c in p.iter_mut() {
            *c += 1e-3 * ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 - 0.5);
        }
    }
    TriMesh::new(positions, triangles).unwrap()
}

#[test]
fn auto_bfg_is_invariant_to_rigid_motions() {
    let mesh = jittered_figure();
    let g = mesh.graph();
    let a = auto_bfg(&g, mesh.positions(), &SeedOptions::default());
    for (q, t) in [
        ([0.3, -0.5, 0.7, 0.2], [10.0, -3.0, 2.5]),
        ([1.0, 2.0, 3.0, 4.0], [-100.0, 0.0, 1e3]),
    ] {
        let moved: Vec<[f64; 3]> = mesh
            .positions()
            .iter()
            .map(|&p| {
                let r = rotate(q, p);
                [r[0] + t[0], r[1] + t[1], r[2] + t[2]]
            })
            .collect();
        let b = auto_bfg(&g, &moved, &SeedOptions::default());
        assert_eq!(a.components[0].primer_seed, b.components[0].primer_seed);
        assert_eq!(a.bfg, b.bfg);
    }
}

#[test]
fn analyses_are_deterministic() {
    let mesh = shapes::figure(12_000);
    for domain in [Domain::Vertices, Domain::Faces(DualKind::Fan)] {
        let opts = AnalyseOptions {
            domain,
            ..AnalyseOptions::default()
        };
        let a = analyse(&mesh, &opts);
        let b = analyse(&mesh, &opts);
        assert_eq!(a.analysis, b.analysis);
        assert_eq!(a.segmentation, b.segmentation);
        assert_eq!(a.skeleton, b.skeleton);
        let bytes = |x: &bfg_mesh::analyse::MeshAnalysis| {
            let mut out = Vec::new();
            bfg_mesh::write::write_ply_segmented(
                &mut out,
                &mesh,
                bfg_mesh::write::Labels::PerFace(&x.face_labels(&mesh, domain)),
            )
            .unwrap();
            out
        };
        assert_eq!(bytes(&a), bytes(&b));
    }
}

#[test]
fn psb_one_mesh_of_every_class() {
    let Some(dir) = bfg_eval::data::psb_or_skip("psb_one_mesh_of_every_class") else {
        return;
    };
    let classes = std::fs::read_to_string(dir.join("classes.csv")).unwrap();
    let mut seen = std::collections::BTreeSet::new();
    let mut agree = 0;
    let mut total = 0;
    for line in classes.lines().skip(1) {
        let (id, class) = line.split_once(',').unwrap();
        if !seen.insert(class.to_string()) {
            continue;
        }
        let path = dir.join(format!("off/{id}.off"));
        let mesh = bfg_mesh::read_mesh(&path, &Default::default()).unwrap();
        let report = bfg_mesh::report(&mesh);
        assert!(report.is_closed_manifold(), "{class} {id}");
        let g = mesh.graph();
        let a = auto_bfg(&g, mesh.positions(), &SeedOptions::default());
        assert!(a.bfg.unreached().is_empty());
        assert!(a.distill_rounds >= 1);
        let s = segment(&g, &a.bfg, &SegmentMethod::Literal);
        assert!(s.labels.iter().all(|&l| (l as usize) < s.segment_count()));
        let t = topo_bfg(&g, 0, &SeedOptions::default());
        assert!(t.bfg.unreached().is_empty());
        let sk = Skeleton::new(&a.bfg, mesh.positions(), &SkeletonOptions::default());
        let genus = report.genus_total().unwrap() as usize;
        total += 1;
        if sk.loops() == genus {
            agree += 1;
        }
        eprintln!(
            "{class:>10} {id:>3}: {} vertices, {} fronts, kinds {:?}, {} segments, loops {} / genus {genus}",
            mesh.vertex_count(),
            a.bfg.front_count(),
            a.bfg.kind_counts(),
            s.segment_count(),
            sk.loops()
        );
    }
    assert_eq!(total, 19);
    // docs/algorithms.md#loops-and-genus: loops = genus on 374 of the 380 benchmark meshes.
    assert!(agree >= 17, "skeleton loops = genus on only {agree} of 19");
}

/// The six benchmark meshes whose AutoBFG loses a genus-1 handle
/// (docs/algorithms.md#loops-and-genus): the faces account for every lost
/// loop, and the four with parallel curves get it back as a loop bridge.
#[test]
fn psb_lost_handles_are_found_through_the_faces() {
    let Some(dir) = bfg_eval::data::psb_or_skip("psb_lost_handles_are_found_through_the_faces")
    else {
        return;
    };
    use bfg_mesh::analyse::{analyse, AnalyseOptions};
    for (id, parallel) in [(5, 0), (49, 1), (93, 1), (121, 1), (133, 0), (163, 1)] {
        let mesh =
            bfg_mesh::read_mesh(&dir.join(format!("off/{id}.off")), &Default::default()).unwrap();
        assert_eq!(bfg_mesh::report(&mesh).genus_total(), Some(1), "mesh {id}");
        // SPEC §4's seeds: the six are the dissertation's AutoBFG's losses
        // (the refined pipeline's geodesic seeds, D62, lose other handles:
        // 379 of 380 agree with its bridges, docs/segmentation.md).
        let opts = AnalyseOptions {
            seeding: SeedOptions::default(),
            ..AnalyseOptions::default()
        };
        let a = analyse(&mesh, &opts);
        let b = &a.analysis.bfg;
        let k = bfg_mesh::bands::bands(&mesh, b.levels());
        assert_eq!(b.loops(), 0, "mesh {id}");
        assert_eq!(
            (k.parallel, k.band_genus),
            (parallel, 1 - parallel),
            "mesh {id}"
        );
        assert_eq!(a.skeleton.loops(), parallel, "mesh {id}");
    }
}
