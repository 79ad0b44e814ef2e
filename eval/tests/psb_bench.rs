//! Runs the benchmark on one mesh of each of three classes, when the data is
//! present ($BFG_PSB, else `../shared/data/psb` or `target/psb` from the
//! workspace root); otherwise prints why and passes.

fn fields(line: &str) -> Vec<&str> {
    line.split(',').collect()
}

#[test]
fn limit_one_on_three_classes() {
    let Some(data) = bfg_eval::data::psb_or_skip("psb_bench") else {
        return;
    };
    let out = std::env::temp_dir().join(format!("bfg_psb_bench_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let classes = vec!["Ant".to_string(), "Cup".to_string(), "Glasses".to_string()];
    let opts = bfg_eval::psb::BenchOptions {
        limit: Some(1),
        classes: Some(classes.clone()),
        jobs: Some(2),
        topo_seeds: 2,
        ..bfg_eval::psb::BenchOptions::new(data, out.clone())
    };
    let finished = std::sync::atomic::AtomicUsize::new(0);
    let summary = bfg_eval::psb::run(&opts, &|p| {
        if let bfg_eval::psb::Progress::Finished { error, .. } = p {
            assert_eq!(error, None);
            finished.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        }
    })
    .unwrap();
    assert_eq!(finished.into_inner(), 3);
    assert_eq!((summary.meshes, summary.failed.len()), (3, 0));
    assert!(summary.best.starts_with("auto-"));
    assert!(summary.text.contains("ALL, sorted by 1 − RI"));

    for f in [
        "segmentation.csv",
        "segmentation.md",
        "topo_spread.csv",
        "timing.csv",
        "skeleton.md",
        "table6_1.csv",
        "table6_2.csv",
        "table6_3.csv",
        "table4_1.csv",
        "loops.csv",
        "charts/RI.svg",
        "charts/CD.svg",
        "seg/auto-fan/81.seg",
        "seg/auto-vertex-refine/41.seg",
        "gallery.png",
        "seg/topo-primal-s1/21.seg",
        "seg/auto-primal-refine-counted/41.seg",
        "seg/auto-primal-refine-nobody/41.seg",
        "seg/auto-primal-refine-snap05/41.seg",
        "seg/auto-primal-refine-nosnap/41.seg",
        "seg/auto-primal-refine-front-size/41.seg",
        "seg/auto-primal-refine-nobridge/41.seg",
    ] {
        assert!(out.join(f).is_file(), "missing {f}");
    }
    assert!(!out.join("seg/topo-fan-s2").exists()); // two seeds only
    assert!(!out.join("resolution.csv").exists()); // not asked for

    let csv = std::fs::read_to_string(out.join("segmentation.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "method,class,CD,HD,Rm,Rf,RI,GCE,LCE");
    // 20 literal AutoBFG + 3 refined + refine-nobody + refine-snap05 + refine-front-size
    // + refine-nobridge + refine-counted + refine-sigma + refine-nosnap + refine-geodesic
    // + 3×2 TopoBFG seeds
    // + 3 TopoBFG means + None, Every, Human, each with 3 classes and ALL.
    assert_eq!(lines.len(), 1 + (20 + 3 + 8 + 6 + 3 + 3) * 4);
    let rows = |m: &str| -> Vec<Vec<&str>> {
        lines
            .iter()
            .filter(|l| l.starts_with(&format!("{m},")))
            .map(|l| fields(l))
            .collect()
    };
    let none = rows("None");
    let every = rows("Every");
    assert_eq!(none.len(), 4);
    assert_eq!(every.len(), 4);
    let classes_seen: Vec<&str> = none.iter().map(|r| r[1]).collect();
    assert_eq!(classes_seen, vec!["Ant", "Cup", "Glasses", "ALL"]);
    for r in &none {
        assert_eq!(r.len(), 9);
        assert_eq!(r[2], "", "None has no cut: CD undefined");
        assert_eq!((r[4], r[7], r[8]), ("0.000000", "0.000000", "0.000000"));
        let (hd, rf): (f64, f64) = (r[3].parse().unwrap(), r[5].parse().unwrap());
        assert!((hd - rf / 2.0).abs() < 1e-6);
        let ri: f64 = r[6].parse().unwrap();
        assert!(ri > 0.2 && ri < 1.0);
    }
    for r in &every {
        assert_eq!(r.len(), 9);
        let cd: f64 = r[2].parse().unwrap();
        assert!(cd > 0.0);
        assert_eq!((r[5], r[7], r[8]), ("0.000000", "0.000000", "0.000000"));
        let rm: f64 = r[4].parse().unwrap();
        assert!(rm > 0.99);
    }
    let timing = std::fs::read_to_string(out.join("timing.csv")).unwrap();
    assert_eq!(timing.lines().count(), 4);
    assert_eq!(
        fields(timing.lines().next().unwrap()).len(),
        3 + 20 + 3 + 8 + 6
    );
    let loops = std::fs::read_to_string(out.join("loops.csv")).unwrap();
    assert_eq!(loops.lines().count(), 4);
    // Tables 6.2 (AutoBFG) and 6.3 (TopoBFG seed 0): a row per class + ALL.
    // Table 6.3 once came out empty because no variant matched its run.
    for t in ["table6_2.csv", "table6_3.csv"] {
        let csv = std::fs::read_to_string(out.join(t)).unwrap();
        assert_eq!(csv.lines().count(), 1 + 3 + 1, "{t}:\n{csv}");
    }
    let svg = std::fs::read_to_string(out.join("charts/RI.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("Glasses"));
    std::fs::remove_dir_all(&out).unwrap();
}

/// `--resolution` on the first Ant mesh: every variant on the 4× and ¼
/// copies, three rows per variant in `resolution.csv`, the table printed.
#[test]
fn resolution_on_one_mesh() {
    let Some(data) = bfg_eval::data::psb_or_skip("psb_bench resolution") else {
        return;
    };
    let out = std::env::temp_dir().join(format!("bfg_psb_res_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let opts = bfg_eval::psb::BenchOptions {
        limit: Some(1),
        classes: Some(vec!["Ant".to_string()]),
        jobs: Some(2),
        topo_seeds: 1,
        resolution: true,
        ..bfg_eval::psb::BenchOptions::new(data, out.clone())
    };
    let summary = bfg_eval::psb::run(&opts, &|_| {}).unwrap();
    assert_eq!((summary.meshes, summary.failed.len()), (1, 0));
    assert!(summary.text.contains("# Resolution test (1 meshes)"));
    let csv = std::fs::read_to_string(out.join("resolution.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "method,copy,CD,HD,Rm,Rf,RI,GCE,LCE,RI_vs_original"
    );
    let variants = 20 + 3 + 8 + 3;
    assert_eq!(lines.len(), 1 + 3 * variants);
    // The original row of each variant equals its segmentation.csv ALL row.
    let seg = std::fs::read_to_string(out.join("segmentation.csv")).unwrap();
    let all = seg
        .lines()
        .find(|l| l.starts_with("auto-primal-refine,ALL,"))
        .unwrap();
    let orig = lines
        .iter()
        .find(|l| l.starts_with("auto-primal-refine,original,"))
        .unwrap();
    assert_eq!(
        all.split(',').skip(2).collect::<Vec<_>>(),
        orig.split(',').skip(2).take(7).collect::<Vec<_>>()
    );
    for l in lines
        .iter()
        .filter(|l| l.contains(",4x,") || l.contains(",quarter,"))
    {
        let vs: f64 = l.rsplit(',').next().unwrap().parse().unwrap();
        assert!((0.0..=1.0).contains(&vs), "{l}");
    }
    std::fs::remove_dir_all(&out).unwrap();
}
