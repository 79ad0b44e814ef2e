//! Running the network benchmark over a folder and writing its tables.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use bfg_network::{
    modularity, read_network, summarise, sweep, Network, SiteMethod, SiteRule, Summary,
    SummaryOptions, SweepRow,
};

use super::scores::{ari, nmi, voronoi};

/// The environment variable naming the networks folder.
pub const NETWORKS_ENV: &str = "BFG_NETWORKS";

/// Draws of the random-Voronoi baseline per row.
const VORONOI_DRAWS: u64 = 10;

/// Finds the networks folder: `explicit`, else `$BFG_NETWORKS`, else
/// `../shared/data/networks` against the working directory and then the
/// workspace root. A folder counts when it holds a README.md.
///
/// # Errors
/// A message naming what was tried.
pub fn locate_networks(explicit: Option<&Path>) -> Result<PathBuf, String> {
    let ok = |p: &Path| p.join("README.md").is_file();
    if let Some(p) = explicit {
        return if ok(p) {
            Ok(p.to_path_buf())
        } else {
            Err(format!(
                "{} is not the networks folder (no README.md)",
                p.display()
            ))
        };
    }
    if let Some(p) = std::env::var_os(NETWORKS_ENV).filter(|p| !p.is_empty()) {
        let p = PathBuf::from(p);
        return if ok(&p) {
            Ok(p)
        } else {
            Err(format!(
                "{} ($BFG_NETWORKS) is not the networks folder",
                p.display()
            ))
        };
    }
    let ws = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    ["../shared/data/networks".into(), ws.join("../shared/data/networks")]
        .into_iter()
        .find(|p: &PathBuf| ok(p))
        .ok_or_else(|| "no networks folder: pass --data DIR, set BFG_NETWORKS, or put it at ../shared/data/networks".to_string())
}

/// The network files of a folder, sorted by name: `.graphml`, `.mtx`,
/// `.edges`, and `.txt` files (ground-truth `.labels.csv` files, scripts
/// and READMEs are not networks).
///
/// # Errors
/// When the folder cannot be listed.
pub fn network_files(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
            matches!(ext, "graphml" | "mtx" | "edges" | "txt")
        })
        .collect();
    v.sort();
    Ok(v)
}

/// One row of the benchmark: a network and one summary setting.
#[derive(Clone, Debug, PartialEq)]
pub struct BenchRow {
    /// The setting: `fronts`, `segments`, `sites b=2 nearest`, …
    pub method: String,
    /// Number of clusters (summary nodes).
    pub clusters: usize,
    /// Modularity.
    pub q: f64,
    /// NMI and ARI against the ground truth, when there is one.
    pub nmi_ari: Option<(f64, f64)>,
    /// Random-Voronoi baseline at the same number of clusters: mean and
    /// standard deviation of Q over the draws, and mean NMI.
    pub voronoi_q: (f64, f64),
    /// Mean NMI of the Voronoi draws, with ground truth.
    pub voronoi_nmi: Option<f64>,
}

/// Everything measured on one network.
#[derive(Clone, Debug, PartialEq)]
pub struct NetworkResult {
    /// File name.
    pub name: String,
    /// Vertices and simple edges.
    pub size: (usize, usize),
    /// BFS depth and the share of the largest front.
    pub depth: u32,
    /// Share of the largest front.
    pub largest_front_share: f64,
    /// Whether the small-world warning was given.
    pub warned: bool,
    /// Seconds to read the file.
    pub read_seconds: f64,
    /// Seconds of the summary (β = 2, refined sites; best of three).
    pub summary_seconds: f64,
    /// The rows.
    pub rows: Vec<BenchRow>,
    /// The β sweep (refined sites).
    pub sweep: Vec<SweepRow>,
}

fn ground_truth(path: &Path, net: &Network) -> Result<Option<Vec<u32>>, String> {
    let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
    let gt = path.with_file_name(format!("{stem}.labels.csv"));
    if !gt.is_file() {
        return Ok(None);
    }
    let text = std::fs::read_to_string(&gt).map_err(|e| format!("{}: {e}", gt.display()))?;
    let index = net.id_index();
    let mut names: Vec<String> = Vec::new();
    let mut labels = vec![u32::MAX; net.vertex_count()];
    for (i, line) in text.lines().enumerate().skip(1) {
        let Some((node, label)) = line.split_once(',') else {
            continue;
        };
        let Some(&v) = index.get(node.trim()) else {
            continue; // a node the graph file does not list (isolated in an edge list)
        };
        let l = match names.iter().position(|x| x == label) {
            Some(p) => p,
            None => {
                names.push(label.to_string());
                names.len() - 1
            }
        };
        labels[v as usize] = l as u32;
        let _ = i;
    }
    // Vertices without a ground-truth label get a label of their own.
    let mut next = names.len() as u32;
    for l in labels.iter_mut() {
        if *l == u32::MAX {
            *l = next;
            next += 1;
        }
    }
    Ok(Some(labels))
}

fn row(net: &Network, method: &str, labels: &[u32], k: usize, gt: Option<&[u32]>) -> BenchRow {
    let g = net.graph();
    let mut qs = Vec::new();
    let mut nm = 0.0;
    for d in 0..VORONOI_DRAWS {
        let cells = voronoi(g, k, d);
        qs.push(modularity(g, &cells));
        if let Some(t) = gt {
            nm += nmi(&cells, t);
        }
    }
    let mean = qs.iter().sum::<f64>() / qs.len() as f64;
    let sd = (qs.iter().map(|q| (q - mean).powi(2)).sum::<f64>() / qs.len() as f64).sqrt();
    BenchRow {
        method: method.to_string(),
        clusters: k,
        q: modularity(g, labels),
        nmi_ari: gt.map(|t| (nmi(labels, t), ari(labels, t))),
        voronoi_q: (mean, sd),
        voronoi_nmi: gt.map(|_| nm / VORONOI_DRAWS as f64),
    }
}

/// Measures one network file (see the module docs).
///
/// # Errors
/// The reader's error, naming the file.
pub fn measure(path: &Path) -> Result<NetworkResult, String> {
    let t = Instant::now();
    let net = read_network(path, &Default::default()).map_err(|e| e.to_string())?;
    let read_seconds = t.elapsed().as_secs_f64();
    let gt = ground_truth(path, &net)?;
    let g = net.graph();
    let opts = SummaryOptions::default();
    let mut best = f64::INFINITY;
    let mut s: Option<Summary> = None;
    for _ in 0..3 {
        let t = Instant::now();
        let x = summarise(g, &opts);
        best = best.min(t.elapsed().as_secs_f64());
        s = Some(x);
    }
    let mut s = s.expect("three runs");
    let gt = gt.as_deref();
    let mut rows = vec![
        row(&net, "fronts", &s.labels.front, s.fronts.node_count(), gt),
        row(
            &net,
            "segments",
            &s.labels.segment,
            s.segments.node_count(),
            gt,
        ),
    ];
    for method in [SiteMethod::Nearest, SiteMethod::Refined] {
        s.set_sites(g, SiteRule::Beta(2), method);
        let name = format!(
            "sites b=2 {}",
            if method == SiteMethod::Nearest {
                "nearest"
            } else {
                "refined"
            }
        );
        rows.push(row(&net, &name, &s.labels.site, s.sites.node_count(), gt));
    }
    let sw = sweep(g, opts.seed, SiteMethod::Refined);
    if let Some(b) = sw
        .iter()
        .max_by(|a, b| a.modularity.total_cmp(&b.modularity))
    {
        for method in [SiteMethod::Nearest, SiteMethod::Refined] {
            s.set_sites(g, SiteRule::Beta(b.beta), method);
            let name = format!(
                "sites best b={} {} (chosen on this file)",
                b.beta,
                if method == SiteMethod::Nearest {
                    "nearest"
                } else {
                    "refined"
                }
            );
            rows.push(row(&net, &name, &s.labels.site, s.sites.node_count(), gt));
        }
    }
    let d = &s.diagnostics;
    Ok(NetworkResult {
        name: path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("?")
            .to_string(),
        size: (d.vertices, d.edges),
        depth: d.bfs_depth,
        largest_front_share: d.largest_front_share,
        warned: d.warning.is_some(),
        read_seconds,
        summary_seconds: best,
        rows,
        sweep: sw,
    })
}

/// Runs the benchmark over `files`, calling `progress` after each, and
/// writes `network.csv`, `network.md` and `sweep.csv` to `out`. A file
/// that cannot be read is reported in the Markdown and does not stop the
/// others. `timing = false` writes zero times (byte-identical outputs).
///
/// # Errors
/// When `out` cannot be written.
pub fn run(
    files: &[PathBuf],
    out: &Path,
    timing: bool,
    mut progress: impl FnMut(&Path),
) -> Result<Vec<Result<NetworkResult, String>>, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut results = Vec::new();
    for f in files {
        results.push(measure(f));
        progress(f);
    }
    let tm = |x: f64| if timing { x } else { 0.0 };
    let mut csv = String::from(
        "network,vertices,edges,bfs_depth,largest_front_share,warned,read_s,summary_s,method,clusters,q,nmi,ari,voronoi_q_mean,voronoi_q_sd,voronoi_nmi\n",
    );
    let mut md = String::from("# Network benchmark\n\n");
    let mut sw = String::from("network,beta,sites,q\n");
    let opt = |x: Option<f64>| x.map_or(String::new(), |v| format!("{v:.4}"));
    let optmd = |x: Option<f64>| x.map_or("–".to_string(), |v| format!("{v:.3}"));
    for r in &results {
        let r = match r {
            Ok(r) => r,
            Err(e) => {
                let _ = writeln!(md, "- **error**: {e}\n");
                continue;
            }
        };
        let _ = writeln!(
            md,
            "## {}\n\n{} vertices, {} edges; BFS depth {}, largest front {:.1}% of the vertices{}; read {:.3} s, summary {:.3} s.\n",
            r.name, r.size.0, r.size.1, r.depth, 100.0 * r.largest_front_share,
            if r.warned { " (**small-world warning**)" } else { "" },
            tm(r.read_seconds), tm(r.summary_seconds)
        );
        md.push_str("| summary | clusters | Q | NMI | ARI | Voronoi Q (same k) | Voronoi NMI |\n|---|---:|---:|---:|---:|---:|---:|\n");
        for b in &r.rows {
            let _ = writeln!(
                csv,
                "{},{},{},{},{:.4},{},{:.4},{:.4},{},{},{:.4},{},{},{:.4},{:.4},{}",
                r.name,
                r.size.0,
                r.size.1,
                r.depth,
                r.largest_front_share,
                r.warned,
                tm(r.read_seconds),
                tm(r.summary_seconds),
                b.method,
                b.clusters,
                b.q,
                opt(b.nmi_ari.map(|x| x.0)),
                opt(b.nmi_ari.map(|x| x.1)),
                b.voronoi_q.0,
                b.voronoi_q.1,
                opt(b.voronoi_nmi)
            );
            let _ = writeln!(
                md,
                "| {} | {} | {:.3} | {} | {} | {:.3} ± {:.3} | {} |",
                b.method,
                b.clusters,
                b.q,
                optmd(b.nmi_ari.map(|x| x.0)),
                optmd(b.nmi_ari.map(|x| x.1)),
                b.voronoi_q.0,
                b.voronoi_q.1,
                optmd(b.voronoi_nmi)
            );
        }
        md.push('\n');
        for s in &r.sweep {
            let _ = writeln!(sw, "{},{},{},{:.4}", r.name, s.beta, s.sites, s.modularity);
        }
    }
    for (name, text) in [
        ("network.csv", &csv),
        ("network.md", &md),
        ("sweep.csv", &sw),
    ] {
        std::fs::write(out.join(name), text)
            .map_err(|e| format!("{}: {e}", out.join(name).display()))?;
    }
    Ok(results)
}
