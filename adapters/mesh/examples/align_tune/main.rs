//! Measures alignment settings on the Princeton benchmark, to choose
//! `AlignOptions::default()` (docs/alignment.md#defaults).
//!
//! The protocol of the Chapter 7 benchmark on the EVEN-numbered meshes of
//! the nine articulated classes only (the benchmark reports all meshes; the
//! odd ones were never looked at while tuning): per class the self-pairs and
//! the unordered pairs of its even meshes, both directions, `X0(P)` aligned
//! onto `X1(noisy Q)` (condition iii; `condition=1` and `condition=2` give
//! the others), and the mean normalised landmark error per class.
//!
//! ```sh
//! cargo run --release -p bfg-mesh --features align --example align_tune -- \
//!     [PSB_DIR] [KEY=V1,V2,...]... [condition=3] [ids=even|odd|all] \
//!     [classes=Human,Ant] [lm=noisy|clean] [literal] [peers] [cands]
//! ```
//!
//! KEY is an option of `AlignOptions`: `hyp` (hypotheses), `refine`
//! (none, p2p, p2plane), `samples`, `icp_samples`, `pca` (pca_candidates),
//! `trim`, `strim` (score_trim), `sym` (symmetric_score, 0/1), `screen`
//! (screen_iterations), `iters` (icp_iterations), `ratio`
//! (degenerate_ratio), `fallback` (detect_degenerate, 0/1), `ficp`
//! (feature_icp, 0/1), `symicp` (symmetric_icp, 0/1), `inlier`; the grid is the product of the lists, the
//! defaults fill the rest. `cands` adds, per setting, the choice among all
//! fully refined candidates by score and by landmark error (an oracle pick,
//! for diagnosis). `ALIGN_DUMP=file.csv` writes per-candidate measures of
//! the first setting.
//!
//! `PSB_DIR` defaults to `$BFG_PSB`, then `../shared/data/psb`. `literal` adds the dissertation's method,
//! `peers` the principal-axes + ICP and ICP-alone comparators and the
//! landmark oracle. Output: one row per setting, mean landmark error per
//! class and over the classes (mean of class means), and milliseconds per
//! alignment (Prepared excluded).

mod dump;
mod protocol;

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::atomic::Ordering;

use std::time::Instant;

use bfg_mesh::align::{
    align, align_candidates, icp, kabsch, principal_axes_align, AlignOptions, Prepared, Refinement,
    Transform,
};
use rayon::prelude::*;

use protocol::{landmark_error, load, CLASSES, NOISY_LANDMARKS};

#[derive(Clone, Debug)]
enum Method {
    Bfg(String, AlignOptions),
    /// Every candidate refined; pick by score (false) or by landmark error (true).
    Cands(String, AlignOptions, bool),
    Pca(AlignOptions),
    Icp(AlignOptions),
    Oracle,
}

impl Method {
    fn label(&self) -> String {
        match self {
            Method::Bfg(l, _) => l.clone(),
            Method::Cands(l, _, oracle) => {
                format!(
                    "{l} [all refined, {}]",
                    if *oracle { "oracle pick" } else { "score pick" }
                )
            }
            Method::Pca(_) => "peer: principal axes + ICP".into(),
            Method::Icp(_) => "peer: ICP from the initial pose".into(),
            Method::Oracle => "oracle: landmark Kabsch".into(),
        }
    }
    fn prep_opts(&self) -> Option<&AlignOptions> {
        match self {
            Method::Bfg(_, o) | Method::Cands(_, o, _) | Method::Pca(o) | Method::Icp(o) => Some(o),
            Method::Oracle => None,
        }
    }
}

/// Sets option `key` to `value` (or, with `None`, says whether `key` is an option).
fn set(o: &mut AlignOptions, key: &str, value: Option<&str>) -> bool {
    let Some(v) = value else {
        return matches!(
            key,
            "hyp"
                | "refine"
                | "samples"
                | "trim"
                | "strim"
                | "sym"
                | "screen"
                | "iters"
                | "ratio"
                | "fallback"
                | "pca"
                | "icp_samples"
                | "ficp"
                | "inlier"
                | "symicp"
        );
    };
    let f = || v.parse::<f64>().expect("number");
    let u = || v.parse::<usize>().expect("integer");
    match key {
        "hyp" => o.hypotheses = u(),
        "refine" => {
            o.refine = match v {
                "none" => Refinement::None,
                "p2p" => Refinement::PointToPoint,
                _ => Refinement::PointToPlane,
            }
        }
        "samples" => o.samples = u(),
        "trim" => o.trim = f(),
        "strim" => o.score_trim = f(),
        "sym" => o.symmetric_score = v == "1",
        "screen" => o.screen_iterations = u(),
        "iters" => o.icp_iterations = u(),
        "ratio" => o.degenerate_ratio = f(),
        "fallback" => o.detect_degenerate = v == "1",
        "pca" => o.pca_candidates = u(),
        "icp_samples" => o.icp_samples = u(),
        "ficp" => o.feature_icp = v == "1",
        "inlier" => o.inlier_distance = f(),
        "symicp" => o.symmetric_icp = v == "1",
        _ => return false,
    }
    true
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut dir: Option<PathBuf> = None;
    let mut grid: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let mut literal = false;
    let mut peers = false;
    let mut cands = false;
    for a in &args {
        if let Some((k, v)) = a.split_once('=') {
            grid.insert(k.to_string(), v.split(',').map(str::to_string).collect());
        } else if a == "literal" {
            literal = true;
        } else if a == "cands" {
            cands = true;
        } else if a == "peers" {
            peers = true;
        } else {
            dir = Some(PathBuf::from(a));
        }
    }
    let dir = dir
        .or_else(|| std::env::var_os("BFG_PSB").map(PathBuf::from))
        .unwrap_or_else(|| PathBuf::from("../shared/data/psb"));
    let take = |k: &str, d: &str| -> Vec<String> {
        grid.get(k).cloned().unwrap_or_else(|| vec![d.to_string()])
    };
    let condition: u64 = take("condition", "3")[0].parse().expect("condition");
    NOISY_LANDMARKS.store(take("lm", "noisy")[0] != "clean", Ordering::Relaxed);
    let ids = take("ids", "even")[0].clone();
    let classes: Vec<String> = grid
        .get("classes")
        .cloned()
        .unwrap_or_else(|| CLASSES.iter().map(|s| s.to_string()).collect());
    let cases = load(&dir, &classes, &ids, condition);
    eprintln!("{} meshes loaded", cases.len());

    let mut methods: Vec<Method> = Vec::new();
    // The grid: the product of every option key given (the defaults otherwise).
    let keys: Vec<&String> = grid
        .keys()
        .filter(|k| set(&mut AlignOptions::default(), k, None))
        .collect();
    let mut settings: Vec<(String, AlignOptions)> = vec![(String::new(), AlignOptions::default())];
    for k in keys {
        let mut next = Vec::new();
        for (label, o) in &settings {
            for v in &grid[k] {
                let mut o = o.clone();
                set(&mut o, k, Some(v));
                next.push((format!("{label}{k}={v} "), o));
            }
        }
        settings = next;
    }
    for (label, o) in settings {
        let label = if label.is_empty() {
            "default".to_string()
        } else {
            label.trim_end().to_string()
        };
        if cands {
            methods.push(Method::Cands(label.clone(), o.clone(), false));
            methods.push(Method::Cands(label.clone(), o.clone(), true));
        }
        methods.push(Method::Bfg(label, o));
    }
    if literal {
        methods.push(Method::Bfg(
            "literal (dissertation)".into(),
            AlignOptions::literal(),
        ));
    }
    if peers {
        let o = AlignOptions {
            refine: Refinement::PointToPoint,
            ..AlignOptions::default()
        };
        methods.push(Method::Pca(o.clone()));
        methods.push(Method::Icp(o));
        methods.push(Method::Oracle);
    }

    // Pairs: self-pairs and both directions of every unordered pair, per class.
    let mut jobs: Vec<(usize, usize)> = Vec::new();
    for i in 0..cases.len() {
        for j in 0..cases.len() {
            // Conditions (i) and (ii) compare a mesh with itself only.
            if cases[i].class == cases[j].class && (condition == 3 || i == j) {
                jobs.push((i, j));
            }
        }
    }
    let mut prepared: BTreeMap<String, Vec<(Prepared, Prepared)>> = BTreeMap::new();
    print!("| setting |");
    for c in &classes {
        print!(" {c} |");
    }
    println!(" mean | ms/pair |");
    print!("|---|");
    for _ in &classes {
        print!("---:|");
    }
    println!("---:|---:|");
    for m in &methods {
        let key = m
            .prep_opts()
            .map(|o| format!("{:?}/{:?}/{}", o.method, o.skeleton, o.samples))
            .unwrap_or_default();
        if let Some(o) = m.prep_opts() {
            prepared.entry(key.clone()).or_insert_with(|| {
                let t = Instant::now();
                let v: Vec<(Prepared, Prepared)> = cases
                    .par_iter()
                    .map(|c| {
                        (
                            Prepared::new(&c.source, o).expect("prepare source"),
                            Prepared::new(&c.target, o).expect("prepare target"),
                        )
                    })
                    .collect();
                eprintln!(
                    "prepared {} meshes in {:.1} s",
                    2 * v.len(),
                    t.elapsed().as_secs_f64()
                );
                v
            });
        }
        let prep = prepared.get(&key);
        let results: Vec<(f64, f64)> = jobs
            .par_iter()
            .map(|&(i, j)| {
                let t = Instant::now();
                let tr = match m {
                    Method::Bfg(_, o) => {
                        let p = prep.expect("prepared");
                        align(&p[i].0, &p[j].1, o).expect("align").transform
                    }
                    Method::Cands(_, o, oracle) => {
                        let p = prep.expect("prepared");
                        let all = align_candidates(&p[i].0, &p[j].1, o).expect("candidates");
                        let key = |a: &bfg_mesh::align::Alignment| {
                            if *oracle {
                                landmark_error(&cases[i], &cases[j], &a.transform)
                            } else {
                                a.score.unwrap_or(f64::INFINITY)
                            }
                        };
                        all.iter()
                            .min_by(|a, b| key(a).total_cmp(&key(b)))
                            .expect("a candidate")
                            .transform
                    }
                    Method::Pca(o) => {
                        let p = prep.expect("prepared");
                        principal_axes_align(&p[i].0, &p[j].1, o).transform
                    }
                    Method::Icp(o) => {
                        let p = prep.expect("prepared");
                        icp(&p[i].0, &p[j].1, &Transform::identity(), o).transform
                    }
                    Method::Oracle => {
                        let (p, q) = (&cases[i], &cases[j]);
                        let k = p.landmarks.len().min(q.landmarks.len());
                        let a: Vec<[f64; 3]> = (0..k)
                            .map(|x| p.source.positions()[p.landmarks[x] as usize])
                            .collect();
                        let b: Vec<[f64; 3]> = (0..k)
                            .map(|x| q.target.positions()[q.landmarks[x] as usize])
                            .collect();
                        kabsch(&a, &b, false).expect("oracle").0
                    }
                };
                let secs = t.elapsed().as_secs_f64();
                (landmark_error(&cases[i], &cases[j], &tr), secs)
            })
            .collect();
        // Per class: mean over self-pairs and unordered pairs (Eq. 7.6 averages both directions).
        let mut per: Vec<(f64, usize)> = vec![(0.0, 0); classes.len()];
        let index: BTreeMap<(usize, usize), f64> = jobs
            .iter()
            .zip(&results)
            .map(|(&k, &(e, _))| (k, e))
            .collect();
        for (&(i, j), &e) in &index {
            if i > j {
                continue;
            }
            let v = if i == j {
                e
            } else {
                0.5 * (e + index[&(j, i)])
            };
            let c = cases[i].class;
            per[c].0 += v;
            per[c].1 += 1;
        }
        print!("| {} |", m.label());
        let mut total = 0.0;
        let mut counted = 0;
        for (s, n) in &per {
            if *n > 0 {
                print!(" {:.3} |", s / *n as f64);
                total += s / *n as f64;
                counted += 1;
            } else {
                print!(" – |");
            }
        }
        let ms = results.iter().map(|r| r.1).sum::<f64>() / results.len().max(1) as f64 * 1e3;
        println!(" **{:.3}** | {:.2} |", total / counted.max(1) as f64, ms);
    }
    if let Ok(path) = std::env::var("ALIGN_DUMP") {
        if let Some(Method::Bfg(_, o)) = methods.iter().find(|m| matches!(m, Method::Bfg(..))) {
            let key = format!("{:?}/{:?}/{}", o.method, o.skeleton, o.samples);
            dump::dump(&path, &cases, &jobs, o, &prepared[&key]);
        }
    }
    if condition == 1 {
        // Condition (i): the worst error of a mesh whose skeleton has a junction.
        if let Some(p) = prepared.values().next() {
            let m = methods.iter().find_map(|m| match m {
                Method::Bfg(_, o) => Some(o.clone()),
                _ => None,
            });
            if let Some(o) = m {
                let mut worst: (f64, u64) = (0.0, 0);
                let mut others = Vec::new();
                for (i, c) in cases.iter().enumerate() {
                    let tr = align(&p[i].0, &p[i].1, &o).expect("align").transform;
                    let e = landmark_error(c, c, &tr);
                    if p[i].0.skeleton_shape() == bfg_mesh::align::SkeletonShape::Branched {
                        if e > worst.0 {
                            worst = (e, c.id);
                        }
                    } else {
                        others.push((c.id, e));
                    }
                }
                println!(
                    "condition (i): worst error with a junction {:.3e} (mesh {})",
                    worst.0, worst.1
                );
                println!("condition (i) without a junction: {others:?}");
            }
        }
    }
}
