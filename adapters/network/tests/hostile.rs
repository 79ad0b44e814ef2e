//! Hostile network input (docs/robustness.md#hostile-input): XML entity
//! expansion ("billion laughs"), an external DTD, deep nesting, an edge to
//! an undeclared node, edge lists and Matrix Market files whose ids or sizes
//! claim 10^12 vertices, an empty and a one-vertex network. Each outcome is
//! asserted exactly; none may take long or allocate much.

use bfg_network::{read_edge_list_str, read_graphml_bytes, read_matrix_market_str, summarise};
use bfg_network::{EdgeListOptions, IdMode, SummaryOptions};

fn graphml_err(x: &str) -> String {
    match read_graphml_bytes(x.as_bytes()) {
        Ok(n) => panic!("accepted {} vertices", n.graph().vertex_count()),
        Err(e) => e.to_string(),
    }
}

#[test]
fn billion_laughs_is_not_expanded() {
    let mut dtd = String::from("<!DOCTYPE g [<!ENTITY l0 \"ha\">");
    for i in 1..10 {
        let prev = format!("&l{};", i - 1);
        dtd += &format!("<!ENTITY l{i} \"{}\">", prev.repeat(10));
    }
    dtd += "]>\n";
    let doc = format!("{dtd}<graphml><graph><node id=\"&l9;\"/></graph></graphml>");
    let t = std::time::Instant::now();
    let e = graphml_err(&doc);
    assert_eq!(
        e,
        "<input>: line 2 (byte 544): attribute id: at 1..3: unrecognized entity `l9`"
    );
    assert!(t.elapsed().as_secs() < 2);
}

#[test]
fn external_dtd_is_never_fetched() {
    let doc = "<!DOCTYPE graphml SYSTEM \"http://example.invalid/graphml.dtd\">\n<graphml><graph><node id=\"a\"/><node id=\"b\"/><edge source=\"a\" target=\"b\"/></graph></graphml>";
    // The DOCTYPE is skipped; nothing is read from anywhere; the graph is read.
    let n = read_graphml_bytes(doc.as_bytes()).unwrap();
    assert_eq!((n.graph().vertex_count(), n.graph().edge_count()), (2, 1));
}

#[test]
fn deep_nesting_does_not_overflow_the_stack() {
    let depth = 100_000;
    let doc = format!(
        "<graphml><graph><node id=\"a\">{}{}</node></graph></graphml>",
        "<x>".repeat(depth),
        "</x>".repeat(depth)
    );
    // Unknown elements inside a node are skipped, however deep.
    let n = read_graphml_bytes(doc.as_bytes()).unwrap();
    assert_eq!(n.graph().vertex_count(), 1);
}

#[test]
fn edge_to_an_undeclared_node() {
    let e = graphml_err("<graphml><graph>\n<node id=\"a\"/>\n<edge source=\"a\" target=\"zz\"/>\n</graph></graphml>");
    assert!(
        e.contains("line 3") && e.contains("dangling") && e.contains("zz"),
        "{e}"
    );
}

#[test]
fn ids_and_sizes_claiming_a_trillion_vertices_are_refused() {
    let e = read_edge_list_str(
        "0 1000000000000\n",
        &EdgeListOptions {
            ids: IdMode::Index { base: 0 },
        },
    )
    .unwrap_err();
    assert_eq!(e.line, Some(1), "{e}");
    // As numbers (auto) the same line is two vertices: ids are ranked.
    let n = read_edge_list_str("0 1000000000000\n", &EdgeListOptions::default()).unwrap();
    assert_eq!(n.graph().vertex_count(), 2);
    let e = read_matrix_market_str(
        "%%MatrixMarket matrix coordinate pattern symmetric\n1000000000000 1000000000000 1\n1 2\n",
    )
    .unwrap_err();
    assert!(e.line.is_some(), "{e}");
}

#[test]
fn empty_and_one_vertex_networks() {
    let n = read_edge_list_str("# nothing\n", &EdgeListOptions::default()).unwrap();
    assert_eq!(n.graph().vertex_count(), 0);
    let s = summarise(n.graph(), &SummaryOptions::default());
    assert_eq!(s.sites.node_count(), 0);
    let n = read_graphml_bytes(b"<graphml><graph><node id=\"a\"/></graph></graphml>").unwrap();
    let s = summarise(n.graph(), &SummaryOptions::default());
    assert_eq!(s.labels.site, vec![0]);
    assert_eq!(s.sites.node_count(), 1);
}
