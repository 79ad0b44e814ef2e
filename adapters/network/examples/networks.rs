//! The three network cases of docs/networks.md, on ../shared/data/networks:
//! a power grid (sites and Q per β), Zachary's karate club (the summary
//! beside the faction ground truth) and an LFR graph (the documented case
//! where the summary degenerates and says so).
//!
//! `cargo run --release -p bfg-network --example networks`

use std::path::PathBuf;

use bfg_network::{modularity, read_network, summarise, sweep, SiteMethod, SummaryOptions};

fn main() {
    let dir = std::env::var_os("BFG_NETWORKS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/networks")
        });
    if !dir.join("README.md").is_file() {
        eprintln!(
            "skipped: no networks folder at {} (set BFG_NETWORKS)",
            dir.display()
        );
        return;
    }
    // 1. Power grid: sites and Q per β.
    let power = read_network(&dir.join("power.edges"), &Default::default()).expect("power.edges");
    println!("power grid: beta, sites, Q (nearest), Q (refined)");
    let near = sweep(power.graph(), 0, SiteMethod::Nearest);
    let refi = sweep(power.graph(), 0, SiteMethod::Refined);
    for (a, b) in near.iter().zip(&refi) {
        println!(
            "  {:>3} {:>5} {:.3} {:.3}",
            a.beta, a.sites, a.modularity, b.modularity
        );
    }
    // 2. Karate: the summary beside the two factions.
    let karate = read_network(&dir.join("karate.graphml"), &Default::default()).expect("karate");
    let s = summarise(karate.graph(), &SummaryOptions::default());
    let club = karate.node_attr("club").expect("club attribute");
    println!("\nkarate: vertex, faction, front, segment, site");
    for v in 0..karate.vertex_count() {
        let f = club
            .get(v)
            .map(|x| x.to_text().into_owned())
            .unwrap_or_default();
        println!(
            "  {:>2} {:<8} {:>2} {:>2} {:>2}",
            karate.id(v),
            f,
            s.labels.front[v],
            s.labels.segment[v],
            s.labels.site[v]
        );
    }
    let truth: Vec<u32> = (0..karate.vertex_count())
        .map(|v| u32::from(club.get(v).is_some_and(|x| x.to_text() == "Officer")))
        .collect();
    println!(
        "  Q of the factions {:.3}; Q of the fronts {:.3}",
        modularity(karate.graph(), &truth),
        s.diagnostics.modularity[0]
    );
    if let Some(w) = &s.diagnostics.warning {
        println!("  warning: {w}");
    }
    // 3. LFR: the degenerate case.
    let lfr = read_network(&dir.join("lfr_n1000_mu0.1.edges"), &Default::default()).expect("lfr");
    let s = summarise(lfr.graph(), &SummaryOptions::default());
    let d = &s.diagnostics;
    println!(
        "\nLFR n=1000 mu=0.1: BFS depth {}, largest front {:.0}% of the vertices, {} sites, Q {:.3}",
        d.bfs_depth, 100.0 * d.largest_front_share, d.counts[2], d.modularity[2]
    );
    println!("  warning: {}", d.warning.as_deref().unwrap_or("(none)"));
}
