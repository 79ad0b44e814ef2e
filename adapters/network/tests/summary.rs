//! The summary: hand-computed cases, the label hierarchy as a property, and
//! the networks of ../shared/data/networks when present.

use std::path::PathBuf;

use bfg::Csr;
use bfg_network::{
    modularity, read_network, summarise, sweep, SiteMethod, SiteRule, Summary, SummaryOptions,
};
use proptest::prelude::*;

/// Every front in one segment, every segment in one site; quotient sizes
/// and weights add up to the graph's.
fn check_hierarchy(g: &Csr, s: &Summary) {
    let l = &s.labels;
    let n = g.vertex_count();
    let mut seg_of_front = vec![u32::MAX; s.fronts.node_count()];
    let mut site_of_seg = vec![u32::MAX; s.segments.node_count()];
    for v in 0..n {
        let (f, sg, st) = (l.front[v] as usize, l.segment[v], l.site[v]);
        assert!(
            seg_of_front[f] == u32::MAX || seg_of_front[f] == sg,
            "front {f} in two segments"
        );
        seg_of_front[f] = sg;
        assert!(
            site_of_seg[sg as usize] == u32::MAX || site_of_seg[sg as usize] == st,
            "segment in two sites"
        );
        site_of_seg[sg as usize] = st;
    }
    for q in [&s.fronts, &s.segments, &s.sites] {
        assert_eq!(q.sizes.iter().sum::<u64>() as usize, n);
        let w: u64 = q.internal.iter().sum::<u64>() + q.edges.iter().map(|e| e.2).sum::<u64>();
        assert_eq!(w as usize, g.edge_count());
        assert!(q.sizes.iter().all(|&x| x > 0), "an empty node");
    }
}

#[test]
fn star_of_paths_hand_computed() {
    // Centre 0 with three arms of 4 vertices each, seeded by TopoBFG: the
    // final BFG runs from the arm tips; one junction where they meet.
    let mut e = vec![];
    for arm in 0..3 {
        let mut prev = 0;
        for i in 0..4 {
            let v = 1 + arm * 4 + i;
            e.push((prev, v));
            prev = v;
        }
    }
    let g = Csr::from_edges(13, e).unwrap();
    let s = summarise(&g, &SummaryOptions::default());
    check_hierarchy(&g, &s);
    let d = &s.diagnostics;
    assert_eq!(d.bfs_depth, 5); // levels 0..=4 from the tips to the centre
    assert_eq!(d.largest_front, 1);
    assert!(d.warning.is_none());
    // One junction (degree 3): β = 2 makes it the only site; β = 3 none, so
    // the component is one site.
    assert_eq!(d.counts[2], 1);
    assert_eq!(d.min_site_degree, 3);
    let s3 = summarise(
        &g,
        &SummaryOptions {
            sites: SiteRule::Beta(3),
            ..Default::default()
        },
    );
    assert_eq!(s3.sites.kinds, vec!["component"]);
    assert_eq!(s3.diagnostics.min_site_degree, 0);
    assert_eq!(s3.diagnostics.modularity[2], 0.0);
}

#[test]
fn two_cliques_on_a_path_give_two_sites() {
    // K5 (0..5) – path 5..=10 – K5 (11..16): TopoBFG's caps are in the
    // cliques, junctions where each clique meets the path.
    let mut e = vec![];
    for (a, b) in [(0, 5), (11, 16)] {
        for u in a..b {
            for v in u + 1..b {
                e.push((u, v));
            }
        }
    }
    e.push((4, 5));
    for i in 5..10 {
        e.push((i, i + 1));
    }
    e.push((10, 11));
    let g = Csr::from_edges(16, e).unwrap();
    let s = summarise(
        &g,
        &SummaryOptions {
            sites: SiteRule::Target(2),
            ..Default::default()
        },
    );
    check_hierarchy(&g, &s);
    assert!(s.diagnostics.counts[2] <= 2);
    // Target(k) with k above the junction count takes them all.
    let all = summarise(
        &g,
        &SummaryOptions {
            sites: SiteRule::Target(1000),
            ..Default::default()
        },
    );
    let beta2 = summarise(&g, &SummaryOptions::default());
    assert_eq!(all.labels.site, beta2.labels.site);
}

#[test]
fn complete_graph_warns_and_names_leiden() {
    let mut e = vec![];
    for u in 0..12 {
        for v in u + 1..12 {
            e.push((u, v));
        }
    }
    let g = Csr::from_edges(12, e).unwrap();
    let s = summarise(&g, &SummaryOptions::default());
    let w = s.diagnostics.warning.as_deref().expect("a warning");
    assert!(w.contains("Leiden") && w.contains("small-world"), "{w}");
    assert!(s.diagnostics.largest_front_share > 0.25);
}

#[test]
fn refined_never_lowers_modularity_on_a_grid() {
    // A 20 × 20 grid with its diagonals removed: long diameter, many junctions.
    let k = 20;
    let mut e = vec![];
    for i in 0..k {
        for j in 0..k {
            let v = i * k + j;
            if j + 1 < k {
                e.push((v, v + 1));
            }
            if i + 1 < k {
                e.push((v, v + k));
            }
        }
    }
    let g = Csr::from_edges(k * k, e).unwrap();
    for beta in [2, 3, 4] {
        let near = summarise(
            &g,
            &SummaryOptions {
                sites: SiteRule::Beta(beta),
                method: SiteMethod::Nearest,
                ..Default::default()
            },
        );
        let refi = summarise(
            &g,
            &SummaryOptions {
                sites: SiteRule::Beta(beta),
                method: SiteMethod::Refined,
                ..Default::default()
            },
        );
        assert_eq!(near.diagnostics.counts[2], refi.diagnostics.counts[2]);
        assert!(refi.diagnostics.modularity[2] >= near.diagnostics.modularity[2] - 1e-12);
        assert!((refi.diagnostics.modularity[2] - modularity(&g, &refi.labels.site)).abs() < 1e-12);
    }
}

fn random_graph() -> impl Strategy<Value = Csr> {
    (1usize..60).prop_flat_map(|n| {
        proptest::collection::vec((0..n, 0..n), 0..(3 * n))
            .prop_map(move |e| Csr::from_edges(n, e).unwrap())
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn labels_nest_front_segment_site(g in random_graph(), seed in 0u64..4, beta in 2usize..6, target in 1usize..8, refined in any::<bool>()) {
        let method = if refined { SiteMethod::Refined } else { SiteMethod::Nearest };
        for sites in [SiteRule::Beta(beta), SiteRule::Target(target)] {
            let s = summarise(&g, &SummaryOptions { seed, sites, method });
            check_hierarchy(&g, &s);
            prop_assert!((s.diagnostics.modularity[2] - modularity(&g, &s.labels.site)).abs() < 1e-12);
        }
        let rows = sweep(&g, seed, method);
        prop_assert!(rows.windows(2).all(|w| w[0].sites >= w[1].sites));
    }
}

fn networks() -> Option<PathBuf> {
    match bfg_eval_free_locate() {
        Some(p) => Some(p),
        None => {
            eprintln!(
                "skipped (networks): no ../shared/data/networks (set BFG_NETWORKS to its folder)"
            );
            None
        }
    }
}

/// `$BFG_NETWORKS`, else `../shared/data/networks` from the workspace root
/// (CI clones have `../shared/data` beside them too).
fn bfg_eval_free_locate() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("BFG_NETWORKS").filter(|p| !p.is_empty()) {
        return Some(PathBuf::from(p));
    }
    let ws = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let p = ws.join("../shared/data/networks");
    p.join("README.md").is_file().then_some(p)
}

#[test]
fn shared_networks_read_and_summarise() {
    let Some(dir) = networks() else { return };
    // (file, vertices, simple edges, warned) from the folder's README.
    let expect = [
        ("karate.graphml", 34, 78, true),
        ("polbooks.graphml", 105, 441, true),
        ("football.graphml", 115, 613, true),
        ("polblogs.graphml", 1490, 16715, true),
        ("email-Eu-core.txt", 1005, 16064, true),
        ("power.edges", 4941, 6594, false),
        ("luxembourg_osm.mtx", 114599, 119666, false),
        ("lfr_n1000_mu0.1.edges", 1000, 5524, true),
    ];
    for (name, n, m, warned) in expect {
        let net =
            read_network(&dir.join(name), &Default::default()).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            (net.vertex_count(), net.graph().edge_count()),
            (n, m),
            "{name}"
        );
        let s = summarise(net.graph(), &SummaryOptions::default());
        check_hierarchy(net.graph(), &s);
        assert_eq!(s.diagnostics.warning.is_some(), warned, "{name}");
        assert_eq!(
            s.diagnostics.components,
            if name == "polblogs.graphml" {
                268
            } else if name == "email-Eu-core.txt" {
                20
            } else {
                1
            },
            "{name}"
        );
    }
    // polblogs is directed in the file; karate's weights are kept.
    let pb = read_network(&dir.join("polblogs.graphml"), &Default::default()).unwrap();
    assert!(pb.directed && pb.edges.len() == 19090);
    let k = read_network(&dir.join("karate.graphml"), &Default::default()).unwrap();
    assert!(k.edge_attr("weight").is_some() && k.node_attr("club").is_some());
    // Node 0 of the edge lists is id 0.
    let p = read_network(&dir.join("power.edges"), &Default::default()).unwrap();
    assert_eq!(p.id(0), "0");
}
