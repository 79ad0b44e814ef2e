//! `bfg network` and `bfg network-bench`: the BFG summary of a network
//! (`bfg_network`) and the network benchmark (`bfg_eval::network_bench`).
//! Only parses flags, calls the libraries and writes their outputs.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use bfg_network::{
    best_beta, labelled_network, quotient_network, read_network, summarise, summary_svg, sweep,
    write_graphml, EdgeListOptions, IdMode, SiteMethod, SiteRule, SummaryOptions,
};
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;

#[derive(Args)]
pub struct NetworkArgs {
    /// The network: GraphML (.graphml), Matrix Market (.mtx) or an edge
    /// list (anything else: "u v [weight]" lines, whitespace or commas).
    file: PathBuf,
    /// Output folder (created if missing).
    #[arg(short, long)]
    output: PathBuf,
    /// Junctions of BFG degree above B are cluster sites (default 2: every
    /// junction).
    #[arg(long, conflicts_with_all = ["sites", "sweep"])]
    beta: Option<usize>,
    /// Choose the K junctions of highest degree as sites.
    #[arg(long, value_name = "K", conflicts_with = "sweep")]
    sites: Option<usize>,
    /// Try every β; write sweep.csv and the summary at the β of highest Q.
    #[arg(long)]
    sweep: bool,
    /// How segments join sites.
    #[arg(long, value_enum, default_value_t = MethodArg::Refined)]
    method: MethodArg,
    /// TopoBFG seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Edge-list ids: auto (numbers in ascending order, else names), names,
    /// 0 or 1 (indices from that base).
    #[arg(long, default_value = "auto")]
    ids: String,
    /// Also write the input graph with the labels as node attributes
    /// (labelled.graphml: bfg_front, bfg_segment, bfg_site) for Gephi.
    #[arg(long)]
    labels: bool,
    /// Write `summary_seconds` as 0 in diagnostics.json, so that the outputs
    /// are byte-identical across runs and thread counts (docs/determinism.md).
    #[arg(long)]
    no_timing: bool,
}

#[derive(Clone, Copy, ValueEnum)]
enum MethodArg {
    /// Each segment joins its nearest site (the literal rule).
    Nearest,
    /// Nearest, then segments move between sites when modularity rises.
    Refined,
}

fn write(dir: &Path, name: &str, text: &str) -> Result<()> {
    let p = dir.join(name);
    std::fs::write(&p, text).with_context(|| format!("cannot write {}", p.display()))
}

pub fn network(a: NetworkArgs) -> Result<ExitCode> {
    let ids = match a.ids.as_str() {
        "auto" => IdMode::Auto,
        "names" => IdMode::Names,
        "0" => IdMode::Index { base: 0 },
        "1" => IdMode::Index { base: 1 },
        o => anyhow::bail!("--ids {o:?}: expected auto, names, 0 or 1"),
    };
    let net = read_network(&a.file, &EdgeListOptions { ids })?;
    for n in &net.notes {
        eprintln!("note: {}: {n}", a.file.display());
    }
    let method = match a.method {
        MethodArg::Nearest => SiteMethod::Nearest,
        MethodArg::Refined => SiteMethod::Refined,
    };
    std::fs::create_dir_all(&a.output)
        .with_context(|| format!("cannot create {}", a.output.display()))?;
    let g = net.graph();
    let mut chosen_by = "beta";
    let rule = if a.sweep {
        let rows = sweep(g, a.seed, method);
        let mut csv = String::from("beta,sites,q\n");
        for r in &rows {
            let _ = writeln!(csv, "{},{},{:.6}", r.beta, r.sites, r.modularity);
        }
        write(&a.output, "sweep.csv", &csv)?;
        chosen_by = "sweep (highest Q)";
        SiteRule::Beta(best_beta(&rows).unwrap_or(2))
    } else if let Some(k) = a.sites {
        chosen_by = "target site count";
        SiteRule::Target(k)
    } else {
        SiteRule::Beta(a.beta.unwrap_or(2))
    };
    let opts = SummaryOptions {
        seed: a.seed,
        sites: rule,
        method,
    };
    let t = std::time::Instant::now();
    let s = summarise(g, &opts);
    let seconds = if a.no_timing {
        0.0
    } else {
        t.elapsed().as_secs_f64()
    };
    let d = &s.diagnostics;

    write(
        &a.output,
        "summary.graphml",
        &write_graphml(&quotient_network(&s.sites, "c")),
    )?;
    write(
        &a.output,
        "segments.graphml",
        &write_graphml(&quotient_network(&s.segments, "s")),
    )?;
    write(
        &a.output,
        "fronts.graphml",
        &write_graphml(&quotient_network(&s.fronts, "f")),
    )?;
    let mut csv = String::with_capacity(24 * net.vertex_count() + 32);
    csv.push_str("vertex,front,segment,site\n");
    for v in 0..net.vertex_count() {
        let id = net.id(v);
        let id = if id.contains([',', '"', '\n']) {
            format!("\"{}\"", id.replace('"', "\"\""))
        } else {
            id.into_owned()
        };
        let _ = writeln!(
            csv,
            "{id},{},{},{}",
            s.labels.front[v], s.labels.segment[v], s.labels.site[v]
        );
    }
    write(&a.output, "labels.csv", &csv)?;
    let name = a
        .file
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or("network");
    let title = format!(
        "{name}: {} sites of {} vertices, Q = {:.3}{}",
        d.counts[2],
        d.vertices,
        d.modularity[2],
        if d.warning.is_some() {
            " (small-world: see diagnostics.json)"
        } else {
            ""
        }
    );
    write(
        &a.output,
        "summary.svg",
        &summary_svg(&s.sites, 800.0, &title),
    )?;
    if a.labels {
        write(
            &a.output,
            "labelled.graphml",
            &write_graphml(&labelled_network(&net, &s)),
        )?;
    }
    let (beta, target) = match rule {
        SiteRule::Beta(b) => (Some(b), None),
        SiteRule::Target(k) => (None, Some(k)),
    };
    let j = json!({
        "file": a.file.display().to_string(),
        "vertices": d.vertices,
        "edges": d.edges,
        "components": d.components,
        "directed_input": net.directed,
        "notes": net.notes,
        "seed": a.seed,
        "site_rule": { "beta": beta, "target_sites": target, "chosen_by": chosen_by,
                       "method": if method == SiteMethod::Nearest { "nearest" } else { "refined" },
                       "min_site_degree": d.min_site_degree },
        "bfs_depth": d.bfs_depth,
        "largest_front": d.largest_front,
        "largest_front_share": d.largest_front_share,
        "counts": { "fronts": d.counts[0], "segments": d.counts[1], "sites": d.counts[2] },
        "compression": { "fronts": d.compression[0], "segments": d.compression[1], "sites": d.compression[2] },
        "modularity": { "fronts": d.modularity[0], "segments": d.modularity[1], "sites": d.modularity[2] },
        "warning": d.warning,
        "summary_seconds": seconds,
    });
    write(
        &a.output,
        "diagnostics.json",
        &(serde_json::to_string_pretty(&j)? + "\n"),
    )?;
    println!(
        "{name}: {} vertices, {} edges, BFS depth {}, largest front {:.1}%\n  fronts {} (Q {:.3}), segments {} (Q {:.3}), sites {} (Q {:.3}); summary {:.3} s",
        d.vertices, d.edges, d.bfs_depth, 100.0 * d.largest_front_share,
        d.counts[0], d.modularity[0], d.counts[1], d.modularity[1], d.counts[2], d.modularity[2], seconds
    );
    if let Some(w) = &d.warning {
        eprintln!("warning: {w}");
    }
    Ok(ExitCode::SUCCESS)
}

#[derive(Args)]
pub struct NetworkBenchArgs {
    /// Folder of networks (default: $BFG_NETWORKS, else ../shared/data/networks).
    #[arg(long)]
    data: Option<PathBuf>,
    /// Output folder (network.csv, network.md, sweep.csv).
    #[arg(short, long)]
    output: PathBuf,
    /// Write zero times (byte-identical outputs across runs).
    #[arg(long)]
    no_timing: bool,
}

pub fn network_bench(a: NetworkBenchArgs) -> Result<ExitCode> {
    use bfg_eval::network_bench as nb;
    let dir = nb::locate_networks(a.data.as_deref()).map_err(anyhow::Error::msg)?;
    let files = nb::network_files(&dir).map_err(anyhow::Error::msg)?;
    let bar = ProgressBar::new(files.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed} {msg}")
            .expect("valid template"),
    );
    let results = nb::run(&files, &a.output, !a.no_timing, |p| {
        bar.set_message(
            p.file_name()
                .and_then(|n| n.to_str())
                .unwrap_or("")
                .to_string(),
        );
        bar.inc(1);
    })
    .map_err(anyhow::Error::msg)?;
    bar.finish_and_clear();
    let mut failed = 0;
    for r in &results {
        if let Err(e) = r {
            eprintln!("error: {e}");
            failed += 1;
        }
    }
    print!("{}", std::fs::read_to_string(a.output.join("network.md"))?);
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
