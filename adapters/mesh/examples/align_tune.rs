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
//!     [classes=Human,Ant] [literal] [peers] [cands]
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

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use bfg::SplitMix64;
use bfg_mesh::align::{
    align, align_candidates, closest_distances, icp, kabsch, principal_axes_align, transform_mesh,
    AlignOptions, Prepared, Refinement, Transform,
};
use bfg_mesh::{read_mesh, ReadOptions, TriMesh};
use rayon::prelude::*;

const CLASSES: [&str; 9] = [
    "Human",
    "Ant",
    "Octopus",
    "Hand",
    "Armadillo",
    "Fourleg",
    "Airplane",
    "Chair",
    "Bird",
];

/// The benchmark's random stream: uniforms and Box–Muller normals in pairs.
struct Rng {
    r: SplitMix64,
    spare: Option<f64>,
}

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng {
            r: SplitMix64::new(seed),
            spare: None,
        }
    }
    fn uniform(&mut self) -> f64 {
        (self.r.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    fn normal(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        let r = (-2.0 * u1.ln()).sqrt();
        let a = 2.0 * std::f64::consts::PI * u2;
        self.spare = Some(r * a.sin());
        r * a.cos()
    }
}

/// The protocol's random rigid transform for (condition, role, mesh).
fn rigid(condition: u64, role: u64, mesh: u64, diag: f64) -> Transform {
    let mut g = Rng::new(0x5EED_0000_0000_0000 ^ (condition << 40) ^ (role << 32) ^ mesh);
    let q = [g.normal(), g.normal(), g.normal(), g.normal()];
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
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
    let t = [0, 1, 2].map(|_| (2.0 * g.uniform() - 1.0) * diag);
    Transform::from_parts(r, t)
}

/// The protocol's noise: every vertex moved by a random unit vector × diag/100.
fn noisy(mesh: &TriMesh, id: u64) -> TriMesh {
    let diag = mesh.bounding_box_diagonal();
    let mut g = Rng::new(0x0A15_E000_0000_0000 ^ id);
    let pos: Vec<[f64; 3]> = mesh
        .positions()
        .iter()
        .map(|p| loop {
            let v = [g.normal(), g.normal(), g.normal()];
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if n >= 1e-12 {
                break [0, 1, 2].map(|k| p[k] + v[k] / n * diag / 100.0);
            }
        })
        .collect();
    TriMesh::new(pos, mesh.triangles().to_vec()).expect("noise keeps coordinates finite")
}

struct Case {
    id: u64,
    class: usize,
    diag: f64,
    landmarks: Vec<u32>,
    /// X0(mesh), as the source.
    source: TriMesh,
    /// X1(noisy mesh) (X1(mesh) under condition i), as the target.
    target: TriMesh,
    x0: Transform,
    x1: Transform,
    original: TriMesh,
}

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

/// Landmark error (Eq. 7.5) of aligning case `p` onto case `q` with `a`.
fn landmark_error(p: &Case, q: &Case, a: &Transform) -> f64 {
    let k = p.landmarks.len().min(q.landmarks.len());
    let mut s = 0.0;
    for i in 0..k {
        let x = a.apply(p.x0.apply(p.original.positions()[p.landmarks[i] as usize]));
        let y = q.x1.apply(q.original.positions()[q.landmarks[i] as usize]);
        s += ((x[0] - y[0]).powi(2) + (x[1] - y[1]).powi(2) + (x[2] - y[2]).powi(2)).sqrt();
    }
    s / k.max(1) as f64 / q.diag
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
        dump(&path, &cases, &jobs, &methods, &prepared);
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

fn load(dir: &Path, classes: &[String], ids: &str, condition: u64) -> Vec<Case> {
    let csv = std::fs::read_to_string(dir.join("classes.csv")).expect("classes.csv");
    let mut list: Vec<(u64, usize)> = Vec::new();
    for line in csv.lines().skip(1) {
        let Some((id, class)) = line.split_once(',') else {
            continue;
        };
        let id: u64 = id.trim().parse().expect("id");
        let keep = match ids {
            "even" => id.is_multiple_of(2),
            "odd" => !id.is_multiple_of(2),
            _ => true,
        };
        if let Some(c) = classes.iter().position(|c| c == class.trim()) {
            if keep {
                list.push((id, c));
            }
        }
    }
    list.par_iter()
        .filter_map(|&(id, class)| {
            let lm = std::fs::read_to_string(dir.join(format!("landmarks/{id}.vts"))).ok()?;
            let landmarks: Vec<u32> = lm
                .lines()
                .filter_map(|l| l.split_whitespace().next()?.parse().ok())
                .collect();
            let mesh =
                read_mesh(&dir.join(format!("off/{id}.off")), &ReadOptions::default()).ok()?;
            let diag = mesh.bounding_box_diagonal();
            let x0 = rigid(condition, 0, id, diag);
            let x1 = rigid(condition, 1, id, diag);
            let target = if condition == 1 {
                transform_mesh(&mesh, &x1)
            } else {
                transform_mesh(&noisy(&mesh, id), &x1)
            };
            Some(Case {
                id,
                class,
                diag,
                landmarks,
                source: transform_mesh(&mesh, &x0),
                target,
                x0,
                x1,
                original: mesh,
            })
        })
        .collect()
}

/// One CSV row per (pair, candidate): the candidate's origin, dRMS, the
/// source→target and target→source closest-point distances summarised, the
/// feature residual, and the landmark error (for choosing a selection score).
fn dump(
    path: &str,
    cases: &[Case],
    jobs: &[(usize, usize)],
    methods: &[Method],
    prepared: &BTreeMap<String, Vec<(Prepared, Prepared)>>,
) {
    use std::fmt::Write as _;
    let Some(Method::Bfg(_, o)) = methods.iter().find(|m| matches!(m, Method::Bfg(..))) else {
        return;
    };
    let key = format!("{:?}/{:?}/{}", o.method, o.skeleton, o.samples);
    let p = &prepared[&key];
    let rows: Vec<String> = jobs
        .par_iter()
        .map(|&(i, j)| {
            let (s, t) = (&p[i].0, &p[j].1);
            let all = align_candidates(s, t, o).expect("candidates");
            let mut out = String::new();
            for (k, a) in all.iter().enumerate() {
                let fwd = closest_distances(s, t, &a.transform);
                let inv = a.transform.inverse();
                let bwd = closest_distances(t, s, &inv);
                let diag = t.diagonal();
                let mut f: Vec<f64> = fwd.iter().map(|x| x.0 / diag).collect();
                let mut b: Vec<f64> = bwd.iter().map(|x| x.0 / diag).collect();
                f.sort_by(|x, y| x.total_cmp(y));
                b.sort_by(|x, y| x.total_cmp(y));
                let tm = |v: &[f64], q: f64| {
                    let n = ((v.len() as f64 * q).ceil() as usize).max(1);
                    v[..n].iter().sum::<f64>() / n as f64
                };
                let inl = |v: &[f64], r: f64| {
                    v.iter().filter(|&&x| x <= r).count() as f64 / v.len() as f64
                };
                // Normal agreement of the inliers.
                let (sn, tn) = (s.sample_normals(), t.sample_normals());
                let mut nagree = 0.0;
                for (idx, &(d, jj)) in fwd.iter().enumerate() {
                    if d / diag <= 0.02 {
                        let n1 = a.transform.apply_vector(sn[idx]);
                        let n2 = tn[jj as usize];
                        if n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2] > 0.7 {
                            nagree += 1.0;
                        }
                    }
                }
                nagree /= fwd.len() as f64;
                // Feature residual: moved source features to the nearest target feature of their kind.
                let mut fr = 0.0;
                let mut fc = 0;
                for fs in s.features() {
                    let x = a.transform.apply(fs.position);
                    let best = t
                        .features()
                        .iter()
                        .filter(|g| g.kind == fs.kind)
                        .map(|g| {
                            ((x[0] - g.position[0]).powi(2)
                                + (x[1] - g.position[1]).powi(2)
                                + (x[2] - g.position[2]).powi(2))
                            .sqrt()
                        })
                        .fold(f64::INFINITY, f64::min);
                    if best.is_finite() {
                        fr += best / diag;
                        fc += 1;
                    }
                }
                let fr = if fc > 0 { fr / fc as f64 } else { f64::NAN };
                let _ = writeln!(
                    out,
                    "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                    cases[i].id,
                    cases[j].id,
                    cases[i].class,
                    k,
                    a.path.name(),
                    a.drms.unwrap_or(f64::NAN),
                    tm(&f, 0.5),
                    tm(&f, 0.8),
                    tm(&f, 0.9),
                    tm(&f, 1.0),
                    tm(&b, 0.5),
                    tm(&b, 0.8),
                    tm(&b, 1.0),
                    inl(&f, 0.01),
                    inl(&f, 0.02),
                    inl(&f, 0.05),
                    nagree,
                    fr,
                    landmark_error(&cases[i], &cases[j], &a.transform)
                );
            }
            out
        })
        .collect();
    let mut text = String::from("src,tgt,class,cand,path,drms,f50,f80,f90,f100,b50,b80,b100,in01,in02,in05,nagree,feat,err\n");
    for r in rows {
        text.push_str(&r);
    }
    std::fs::write(path, text).expect("write dump");
    eprintln!("wrote {path}");
}
