//! The core on arbitrary graphs (multi-edges, self-loops, isolated
//! vertices, many components) and seeds: the BFG and its distillation
//! against the naive reference (SPEC §2 I1–I3, I5, §3; I4 is a property
//! test), AutoBFG and TopoBFG with every tip rule (§4: every vertex covered,
//! one BFG component per graph component), every segmentation method with
//! drawn refinement options (§5.1) and the skeleton (§5.2). Positions are
//! small and finite on the asserting path; a second AutoBFG and skeleton
//! run on any bit patterns (NaN, ±inf, 1e308) and must only not panic.
#![no_main]
use bfg::{
    auto_bfg, segment_with_geometry, topo_bfg, Csr, FrontMeasure, RefineOptions, SeedOptions,
    SegmentMethod, Skeleton, SkeletonOptions, TipRule, WindowScale,
};
use bfg_fuzz::{invariants, Draw};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut d = Draw::new(data);
    let n = usize::from(d.u8() % 64) + 1;
    let m = d.below(3 * n + 1);
    let edges: Vec<(usize, usize)> = (0..m).map(|_| (d.below(n), d.below(n))).collect();
    let seeds: Vec<usize> = (0..=usize::from(d.u8() % 4)).map(|_| d.below(n)).collect();
    invariants::check_bfg(n, &edges, &seeds);

    let g = Csr::from_edges(n, edges.iter().copied()).unwrap();
    let pos: Vec<[f64; 3]> = (0..n)
        .map(|i| {
            let p = [d.coord(), d.coord(), d.coord()];
            if p.iter().all(|c| c.is_finite() && c.abs() < 1e6) {
                p
            } else {
                [i as f64, 0.0, 0.0]
            }
        })
        .collect();
    let refine = RefineOptions {
        tip_jump: d.coord(),
        tip_min_fronts: d.below(8),
        behind: d.below(8),
        ahead: d.below(8),
        thick_tip: d.coord(),
        split_ratio: d.coord(),
        free_split_ratio: d.coord(),
        split_window: d.below(8),
        split_min_fronts: d.below(8),
        min_fraction: d.coord(),
        limb_share: d.coord(),
        limb_whole: d.below(2) == 1,
        bridge_ratio: d.coord(),
        trimmed_elongation: d.coord(),
        trimmed_split: d.below(2) == 1,
        trimmed_body: d.coord(),
        limb_rest: d.coord(),
        // Any unit, with a drawn (possibly zero, negative or non-finite)
        // reference.
        scale: match d.below(3) {
            0 => WindowScale::Fronts,
            1 => WindowScale::Depth(d.coord()),
            _ => WindowScale::FrontSize(d.coord()),
        },
        // Vertex counts, or perimeters read from the drawn positions.
        measure: if d.below(2) == 0 {
            FrontMeasure::Core
        } else {
            FrontMeasure::Perimeter
        },
    };
    let methods = [
        SegmentMethod::Literal,
        SegmentMethod::AbsorbJunctions,
        SegmentMethod::refined(),
        SegmentMethod::Refined(refine),
    ];
    let sk_opts = SkeletonOptions {
        iterations: u32::from(d.u8() % 20),
        lambda: f64::from(d.u8()) / 255.0,
        ..SkeletonOptions::default()
    };
    let seed = u64::from(d.u16()) | (u64::from(d.u16()) << 48);
    // The cap rules of D61 too, τ drawn in [0, 1.27].
    let tau = f64::from(d.u8() % 128) / 100.0;
    let caps = match d.u8() % 4 {
        0 => bfg::CapRule::Sigma,
        1 => bfg::CapRule::Persistence(tau),
        2 => bfg::CapRule::SigmaPersistence(tau),
        _ => bfg::CapRule::Geodesic(tau),
    };
    for tips in [TipRule::Core, TipRule::Vert, TipRule::Deepest] {
        let opts = SeedOptions {
            tips,
            caps,
            ..Default::default()
        };
        let runs = [auto_bfg(&g, &pos, &opts), topo_bfg(&g, seed, &opts)];
        for a in &runs {
            invariants::check_analysis(&g, a);
            for method in &methods {
                let s = segment_with_geometry(&g, &a.bfg, &pos, method);
                invariants::check_segmentation(&a.bfg, &s);
            }
            let sk = Skeleton::new(&a.bfg, &pos, &sk_opts);
            invariants::check_skeleton(&a.bfg, &sk, true);
        }
        assert_eq!(
            runs[1],
            topo_bfg(&g, seed, &opts),
            "TopoBFG not deterministic"
        );
    }
    // Any bit patterns: no panic, whatever the coordinates.
    let wild: Vec<[f64; 3]> = (0..n).map(|_| [d.coord(), d.coord(), d.coord()]).collect();
    let a = auto_bfg(&g, &wild, &SeedOptions::default());
    invariants::check_analysis(&g, &a);
    let sk = Skeleton::new(&a.bfg, &wild, &SkeletonOptions::default());
    assert_eq!(sk.node_count(), a.bfg.front_count());
    let _ = sk.distances_from(0.min(sk.node_count().saturating_sub(1)));
});
