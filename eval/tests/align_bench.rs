//! Runs the alignment benchmark on the first meshes of Ant, when the data
//! is present ($BFG_PSB, else `../shared/data/psb` or `target/psb` from the
//! workspace root); otherwise prints why and passes.

use bfg_eval::align_bench::{run, AlignBenchOptions, Progress};

fn opts(
    data: std::path::PathBuf,
    out: &std::path::Path,
    limit: usize,
    jobs: usize,
) -> AlignBenchOptions {
    AlignBenchOptions {
        classes: Some(vec!["Ant".to_string()]),
        limit: Some(limit),
        jobs: Some(jobs),
        ..AlignBenchOptions::new(data, out.to_path_buf())
    }
}

#[test]
fn ant_limit_three() {
    let Some(data) = bfg_eval::data::psb_or_skip("align_bench") else {
        return;
    };
    let out = std::env::temp_dir().join(format!("bfg_align_bench_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let units = std::sync::atomic::AtomicUsize::new(0);
    let summary = run(&opts(data, &out, 3, 2), &|p| match p {
        Progress::Advanced { units: u } => {
            units.fetch_add(u, std::sync::atomic::Ordering::Relaxed);
        }
        Progress::MeshFailed { id, error } => panic!("mesh {id}: {error}"),
        Progress::Started { .. } => {}
    })
    .unwrap();
    // 3 meshes × 6 instances × 2 preparations + 11 methods × (3 + 3 + 3 + 2·3) directions.
    assert_eq!(units.into_inner(), 36 + 11 * 15);
    assert!(summary.results.failed_meshes.is_empty());
    for f in [
        "errors.csv",
        "errors.md",
        "cases.csv",
        "timing.csv",
        "timing.md",
        "curves/i-Ant.svg",
        "curves/iii-Ant.svg",
        "curves/iii-HEADLINE.svg",
        "curves/ii-ALL.svg",
    ] {
        assert!(out.join(f).is_file(), "missing {f}");
    }
    let errors = std::fs::read_to_string(out.join("errors.csv")).unwrap();
    let lines: Vec<&str> = errors.lines().collect();
    assert_eq!(
        lines[0],
        "condition,method,kind,group,n,mean,median,area,mean_cross,n_odd,mean_odd,failures"
    );
    // 3 conditions × 11 methods × (Ant, HEADLINE, ALL).
    assert_eq!(lines.len(), 1 + 3 * 11 * 3);
    let cases = std::fs::read_to_string(out.join("cases.csv")).unwrap();
    // Per method: 3 (i) + 3 (ii) + 3 self-pairs and 3 pairs (iii).
    assert_eq!(cases.lines().count(), 1 + 11 * 12);
    let field = |cond: &str, method: &str, group: &str, k: usize| -> f64 {
        let l = lines
            .iter()
            .find(|l| {
                l.starts_with(&format!("{cond},{method},")) && l.split(',').nth(3) == Some(group)
            })
            .unwrap_or_else(|| panic!("no row {cond} {method} {group}"));
        l.split(',').nth(k).unwrap().parse().unwrap()
    };
    // The oracle recovers identical meshes to rounding error; (iii) has 6 values.
    assert!(field("i", "oracle", "Ant", 5) < 1e-12);
    assert_eq!(field("iii", "oracle", "ALL", 4), 6.0);
    // Ant's skeletons have junctions: AutoBFG aligns (i) exactly, too.
    assert!(field("i", "auto", "Ant", 5) < 1e-9, "{errors}");
    // (ii): noise of 1/100 of the diagonal; the oracle's error is about that.
    let o2 = field("ii", "oracle", "Ant", 5);
    assert!(o2 > 0.003 && o2 < 0.012, "{o2}");
    assert!(summary.text.contains("| auto |"));
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn figures_do_not_depend_on_the_thread_count() {
    let Some(data) = bfg_eval::data::psb_or_skip("align_bench") else {
        return;
    };
    let base = std::env::temp_dir().join(format!("bfg_align_bench_j_{}", std::process::id()));
    let mut texts = Vec::new();
    for jobs in [1, 2] {
        let out = base.join(jobs.to_string());
        run(&opts(data.clone(), &out, 2, jobs), &|_| {}).unwrap();
        texts.push((
            std::fs::read_to_string(out.join("cases.csv")).unwrap(),
            std::fs::read_to_string(out.join("errors.csv")).unwrap(),
        ));
    }
    assert_eq!(texts[0], texts[1]);
    std::fs::remove_dir_all(&base).unwrap();
}
