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

/// A document with one string node key `k` and `body` inside `<graph>`.
fn with_key(body: &str) -> String {
    format!("<graphml><key id=\"k\" for=\"node\" attr.name=\"label\" attr.type=\"string\"/><graph>{body}</graph></graphml>")
}

#[test]
fn deep_unknown_elements_in_graph_node_and_data_are_skipped() {
    let depth = 100_000;
    let (open, close) = ("<x:deep>".repeat(depth), "</x:deep>".repeat(depth));
    // Inside <graph>: skipped with their children; the nodes around them
    // are read.
    let n = read_graphml_bytes(
        with_key(&format!(
            "<node id=\"a\"/>{open}<node id=\"hidden\"/>{close}<node id=\"b\"/>"
        ))
        .as_bytes(),
    )
    .unwrap();
    assert_eq!(n.graph().vertex_count(), 2);
    assert_eq!((n.id(0), n.id(1)), ("a".into(), "b".into()));
    // Inside <data>: foreign markup (as yEd's) is not read, its text
    // neither; the text outside it is the value.
    let n = read_graphml_bytes(
        with_key(&format!(
            "<node id=\"a\"><data key=\"k\">lab{open}ignored{close}el</data></node>"
        ))
        .as_bytes(),
    )
    .unwrap();
    let label = n.node_attr("label").unwrap();
    assert_eq!(
        label.get(0),
        Some(&bfg_network::AttrValue::Str("label".into()))
    );
    // Never closed: the end of the file inside <graphml>, at its last byte.
    let doc = with_key(&format!("<node id=\"a\">{open}"));
    let doc = &doc[..doc.len() - "</graph></graphml>".len()];
    assert_eq!(
        graphml_err(doc),
        format!(
            "<input>: line 1 (byte {}): unexpected end of file inside <graphml>",
            doc.len()
        )
    );
    // Closed by the wrong name deep down: quick-xml's mismatch, with the
    // byte of the closing tag.
    let doc = with_key(&format!("<node id=\"a\">{open}</y>{close}</node>"));
    let at = doc.find("</y>").unwrap();
    let e = graphml_err(&doc);
    assert!(
        e.starts_with(&format!("<input>: line 1 (byte {at}): malformed XML: "))
            && e.contains("x:deep"),
        "{e}"
    );
}

#[test]
fn nested_graphml_elements_are_refused_where_they_start() {
    let depth = 100_000;
    // <graph> in <node>, 100,000 deep: refused at the first one.
    let doc = with_key(&format!(
        "<node id=\"a\">\n{}{}</node>",
        "<graph><node id=\"n\">".repeat(depth),
        "</node></graph>".repeat(depth)
    ));
    let at = doc.find("<graph><node id=\"n\">").unwrap();
    assert_eq!(
        graphml_err(&doc),
        format!("<input>: line 2 (byte {at}): nested <graph> is not supported")
    );
    // <node> in <node>: refused (it used to be skipped, losing the node).
    let doc = with_key(&format!(
        "<node id=\"a\">\n{}{}</node>",
        "<node id=\"n\">".repeat(depth),
        "</node>".repeat(depth)
    ));
    let at = doc.find("<node id=\"n\">").unwrap();
    assert_eq!(
        graphml_err(&doc),
        format!("<input>: line 2 (byte {at}): <node> inside <node>: expected <node> directly inside <graph>")
    );
    let doc = with_key(
        "<node id=\"a\"/><edge source=\"a\" target=\"a\"><edge source=\"a\" target=\"a\"/></edge>",
    );
    let at = doc.rfind("<edge").unwrap();
    assert_eq!(
        graphml_err(&doc),
        format!("<input>: line 1 (byte {at}): <edge> inside <edge>: expected <edge> directly inside <graph>")
    );
    // <data> in <data>, 100,000 deep: the inner ones are markup inside the
    // value, not read; the outer text is the value.
    let doc = with_key(&format!(
        "<node id=\"a\"><data key=\"k\">v{}{}</data></node>",
        "<data key=\"k\">w".repeat(depth),
        "</data>".repeat(depth)
    ));
    let n = read_graphml_bytes(doc.as_bytes()).unwrap();
    assert_eq!(
        n.node_attr("label").unwrap().get(0),
        Some(&bfg_network::AttrValue::Str("v".into()))
    );
}

#[test]
fn long_values_and_many_attributes() {
    // A node id of 4 MiB is read whole; messages that name it show 60
    // characters and its length.
    let long = "n".repeat(4 << 20);
    let doc = with_key(&format!("<node id=\"{long}\"/><node id=\"b\"/>"));
    let n = read_graphml_bytes(doc.as_bytes()).unwrap();
    assert_eq!(n.id(0).len(), 4 << 20);
    let doc = with_key(&format!("<node id=\"{long}\"/>\n<node id=\"{long}\"/>"));
    let at = doc.rfind("<node").unwrap();
    assert_eq!(
        graphml_err(&doc),
        format!(
            "<input>: line 2 (byte {at}): duplicate node id \"{}… ({} bytes)\"",
            "n".repeat(60),
            4 << 20
        )
    );
    // A 4 MiB value that is not the key's type: the message is short.
    let doc = format!(
        "<graphml><key id=\"w\" for=\"node\" attr.name=\"w\" attr.type=\"double\"/><graph><node id=\"a\"><data key=\"w\">{}</data></node></graph></graphml>",
        "x".repeat(4 << 20)
    );
    let e = graphml_err(&doc);
    assert!(e.len() < 300, "{} bytes", e.len());
    assert!(
        e.ends_with(&format!(
            "<data key=\"w\">: \"{}… ({} bytes)\" is not a double value",
            "x".repeat(60),
            4 << 20
        )),
        "{e}"
    );
    // 100,000 attributes on a node, its id last: read (each lookup is one
    // pass over the attributes, not a duplicate check of every pair).
    let attrs: String = (0..100_000).map(|i| format!(" a{i}=\"{i}\"")).collect();
    let doc = with_key(&format!(
        "<node{attrs} id=\"a\"/><node id=\"b\"{attrs}/><edge{attrs} source=\"a\" target=\"b\"/>"
    ));
    let n = read_graphml_bytes(doc.as_bytes()).unwrap();
    assert_eq!((n.graph().vertex_count(), n.graph().edge_count()), (2, 1));
    // An attribute value that never ends: malformed XML at the attribute.
    let doc = format!("<graphml><graph><node id=\"{}", "q".repeat(1 << 20));
    let e = graphml_err(&doc);
    assert!(e.starts_with("<input>: line 1 (byte "), "{e}");
    assert!(e.contains("malformed XML"), "{e}");
    assert!(e.len() < 300, "{} bytes", e.len());
}
