//! Readers and writer: hand-computed values and errors with positions.

use bfg_network::{
    read_edge_list_str, read_graphml_bytes, read_matrix_market_str, write_graphml, AttrType,
    AttrValue, EdgeListOptions, IdMode,
};

const TYPED: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<graphml xmlns="http://graphml.graphdrawing.org/xmlns">
  <key id="d0" for="node" attr.name="label" attr.type="string"/>
  <key id="d1" for="node" attr.name="age" attr.type="integer"><default>7</default></key>
  <key id="d2" for="node" attr.name="vip" attr.type="boolean"/>
  <key id="d3" for="edge" attr.name="weight" attr.type="double"/>
  <key id="d4" for="all" attr.name="note"/>
  <graph id="G" edgedefault="undirected">
    <node id="n0"><data key="d0">A &amp; B &#65;</data><data key="d1">40</data><data key="d2">TRUE</data></node>
    <node id="n1"><data key="d2">0</data><data key="d4">x</data></node>
    <edge source="n0" target="n1"><data key="d3">1.5</data></edge>
    <edge source="n1" target="n2"/>
    <node id="n2"/>
  </graph>
</graphml>"#;

#[test]
fn graphml_typed_keys_defaults_and_late_nodes() {
    let n = read_graphml_bytes(TYPED.as_bytes()).unwrap();
    assert_eq!(n.vertex_count(), 3);
    assert_eq!(
        (n.id(0), n.id(1), n.id(2)),
        ("n0".into(), "n1".into(), "n2".into())
    );
    assert_eq!(n.edges, vec![[0, 1], [1, 2]]);
    assert!(!n.directed);
    let label = n.node_attr("label").unwrap();
    assert_eq!(label.get(0), Some(&AttrValue::Str("A & B A".into())));
    let age = n.node_attr("age").unwrap();
    assert_eq!(age.ty, AttrType::Int);
    assert_eq!(age.get(0), Some(&AttrValue::Int(40)));
    assert_eq!(age.get(1), Some(&AttrValue::Int(7))); // the default
    assert_eq!(age.values[1], None);
    let vip = n.node_attr("vip").unwrap();
    assert_eq!(vip.get(0), Some(&AttrValue::Bool(true)));
    assert_eq!(vip.get(1), Some(&AttrValue::Bool(false)));
    assert_eq!(
        n.edge_attr("weight").unwrap().get(0),
        Some(&AttrValue::Float(1.5))
    );
    assert_eq!(n.edge_attr("weight").unwrap().get(1), None);
    // A key for="all" without attr.type: a string column on nodes and edges, with a note.
    assert_eq!(
        n.node_attr("note").unwrap().get(1),
        Some(&AttrValue::Str("x".into()))
    );
    assert!(n.edge_attr("note").is_some());
    assert!(n.notes.iter().any(|s| s.contains("no attr.type")));
}

#[test]
fn graphml_round_trip() {
    let n = read_graphml_bytes(TYPED.as_bytes()).unwrap();
    let text = write_graphml(&n);
    let m = read_graphml_bytes(text.as_bytes()).unwrap();
    assert_eq!(m.edges, n.edges);
    assert_eq!(m.node_attrs.len(), n.node_attrs.len());
    for (a, b) in m.node_attrs.iter().zip(&n.node_attrs) {
        assert_eq!(
            (&a.name, a.ty, &a.values, &a.default),
            (&b.name, b.ty, &b.values, &b.default)
        );
    }
    assert_eq!(
        m.edge_attr("weight").unwrap().values,
        n.edge_attr("weight").unwrap().values
    );
    assert_eq!(write_graphml(&m), text); // a fixed point
}

#[test]
fn graphml_directed_made_undirected_with_note() {
    let x = r#"<graphml><graph edgedefault="directed"><node id="a"/><node id="b"/>
<edge source="a" target="b"/><edge source="b" target="a"/></graph></graphml>"#;
    let n = read_graphml_bytes(x.as_bytes()).unwrap();
    assert!(n.directed);
    assert_eq!(n.graph().edge_count(), 1);
    assert!(n
        .notes
        .iter()
        .any(|s| s.contains("directed input made undirected")));
}

fn err(x: &str) -> bfg_network::ReadError {
    read_graphml_bytes(x.as_bytes()).unwrap_err()
}

#[test]
fn graphml_errors_have_positions() {
    // A dangling endpoint: line 3, at the edge.
    let e = err("<graphml><graph>\n<node id=\"a\"/>\n<edge source=\"a\" target=\"zz\"/>\n</graph></graphml>");
    assert_eq!(e.line, Some(3), "{e}");
    assert_eq!(e.byte, Some(32));
    assert!(
        e.message.contains("dangling") && e.message.contains("zz"),
        "{e}"
    );
    // Malformed XML: a mismatched end tag on line 2.
    let e = err("<graphml><graph>\n<node id=\"a\"></edge>\n</graph></graphml>");
    assert_eq!(e.line, Some(2), "{e}");
    assert!(e.message.contains("malformed XML"), "{e}");
    // An entity from a DTD is never expanded.
    let e = err("<!DOCTYPE g [<!ENTITY x \"boom\">]>\n<graphml><key id=\"k\" for=\"node\" attr.name=\"l\" attr.type=\"string\"/><graph><node id=\"a\"><data key=\"k\">&x;</data></node></graph></graphml>");
    assert_eq!(e.line, Some(2), "{e}");
    assert!(e.message.contains("undefined entity &x;"), "{e}");
    // A value that is not its key's type.
    let e = err("<graphml><key id=\"w\" for=\"edge\" attr.name=\"weight\" attr.type=\"double\"/>\n<graph><node id=\"a\"/><node id=\"b\"/>\n<edge source=\"a\" target=\"b\"><data key=\"w\">heavy</data></edge></graph></graphml>");
    assert_eq!(e.line, Some(3), "{e}");
    assert!(e.message.contains("\"heavy\" is not a double"), "{e}");
    // Duplicate ids, unknown keys, wrong root, no graph.
    assert!(
        err("<graphml><graph><node id=\"a\"/><node id=\"a\"/></graph></graphml>")
            .message
            .contains("duplicate node id")
    );
    assert!(err(
        "<graphml><graph><node id=\"a\"><data key=\"q\">1</data></node></graph></graphml>"
    )
    .message
    .contains("no <key>"));
    assert!(err("<gexf/>").message.contains("root element"));
    assert!(err("<graphml></graphml>").message.contains("no <graph>"));
    assert!(err("<graphml><graph>").message.contains("end of file"));
    // Display names the file position.
    assert!(err("<graphml><graph><node/></graph></graphml>")
        .to_string()
        .starts_with("<input>: line 1"));
}

#[test]
fn edge_list_whitespace_comments_and_numbers() {
    let t = "# a comment\n% another\n\n10 2\n2\t5\r\n// c\n5 10\n5 5\n";
    let n = read_edge_list_str(t, &EdgeListOptions::default()).unwrap();
    // Distinct numbers ascending: 2, 5, 10 are vertices 0, 1, 2.
    assert_eq!(n.vertex_count(), 3);
    assert_eq!(
        (n.id(0), n.id(1), n.id(2)),
        ("2".into(), "5".into(), "10".into())
    );
    assert_eq!(n.edges, vec![[2, 0], [0, 1], [1, 2], [1, 1]]);
    assert_eq!(n.graph().edge_count(), 3);
    assert!(n.notes.iter().any(|s| s.contains("1 self-loop")));
    assert!(n.edge_attrs.is_empty());
}

#[test]
fn edge_list_csv_header_weights_and_names() {
    let t = "Source,Target,Weight\nalice, bob ,2.5\nbob,carol,1\n";
    let n = read_edge_list_str(t, &EdgeListOptions::default()).unwrap();
    assert_eq!(n.vertex_count(), 3);
    assert_eq!((n.id(0), n.id(2)), ("alice".into(), "carol".into()));
    let w = n.edge_attr("weight").unwrap();
    assert_eq!(
        w.values,
        vec![Some(AttrValue::Float(2.5)), Some(AttrValue::Float(1.0))]
    );
    assert!(n.notes[0].contains("header"));
    // Leading zeros are names, not numbers.
    let n = read_edge_list_str("007 1\n", &EdgeListOptions::default()).unwrap();
    assert_eq!(n.id(0), "007");
}

#[test]
fn edge_list_index_bases() {
    let one = EdgeListOptions {
        ids: IdMode::Index { base: 1 },
    };
    let n = read_edge_list_str("1 2\n4 2\n", &one).unwrap();
    assert_eq!(n.vertex_count(), 4); // vertex 2 (id 3) isolated
    assert_eq!(n.edges, vec![[0, 1], [3, 1]]);
    assert_eq!(n.id(3), "4");
    let zero = EdgeListOptions {
        ids: IdMode::Index { base: 0 },
    };
    assert_eq!(
        read_edge_list_str("0 3\n", &zero).unwrap().vertex_count(),
        4
    );
    let e = read_edge_list_str("1 2\n0 2\n", &one).unwrap_err();
    assert_eq!(e.line, Some(2));
    assert!(e.message.contains("below the index base 1"));
    let e = read_edge_list_str("0 99999999999\n", &zero).unwrap_err();
    assert!(e.message.contains("vertices for 1 edge lines"), "{e}");
    let names = EdgeListOptions { ids: IdMode::Names };
    let n = read_edge_list_str("5 3\n3 1\n", &names).unwrap();
    assert_eq!(
        (n.id(0), n.id(1), n.id(2)),
        ("5".into(), "3".into(), "1".into())
    );
}

#[test]
fn edge_list_errors_have_lines() {
    let e = read_edge_list_str("# h\n1 2 0.5\n2 3\n", &EdgeListOptions::default()).unwrap_err();
    assert_eq!((e.line, e.byte), (Some(3), Some(12)));
    assert!(e.message.contains("missing weight"));
    let e = read_edge_list_str("1 2 x\n", &EdgeListOptions::default()).unwrap_err();
    assert_eq!((e.line, e.byte), (Some(1), Some(4)));
    assert!(e.message.contains("\"x\" is not a number"));
    let e = read_edge_list_str("1 2\n3\n", &EdgeListOptions::default()).unwrap_err();
    assert_eq!(e.line, Some(2));
    assert!(e.message.contains("expected two node ids"));
}

#[test]
fn matrix_market_variants() {
    let sym = "%%MatrixMarket matrix coordinate pattern symmetric\n%c\n4 4 3\n2 1\n3 1\n4 4\n";
    let n = read_matrix_market_str(sym).unwrap();
    assert_eq!(n.vertex_count(), 4);
    assert_eq!(n.edges, vec![[1, 0], [2, 0], [3, 3]]);
    assert_eq!(n.graph().edge_count(), 2); // the diagonal entry is a self-loop
    assert_eq!(n.id(3), "4");
    assert!(n.edge_attrs.is_empty());
    let gen = "%%MatrixMarket matrix coordinate real general\n3 3 3\n1 2 0.5\n2 1 0.5\n2 3 -2e1\n";
    let n = read_matrix_market_str(gen).unwrap();
    assert_eq!(n.graph().edge_count(), 2); // (1,2) and (2,1) are one edge
    let w = n.edge_attr("weight").unwrap();
    assert_eq!(w.get(2), Some(&AttrValue::Float(-20.0)));
    assert!(n.notes.iter().any(|s| s.contains("general")));
    let int = "%%MatrixMarket matrix coordinate integer symmetric\n2 2 1\n2 1 3\n";
    assert_eq!(
        read_matrix_market_str(int)
            .unwrap()
            .edge_attr("weight")
            .unwrap()
            .get(0),
        Some(&AttrValue::Float(3.0))
    );
}

#[test]
fn matrix_market_errors() {
    let e =
        read_matrix_market_str("%%MatrixMarket matrix coordinate pattern general\n3 4 1\n1 2\n")
            .unwrap_err();
    assert_eq!(e.line, Some(2));
    assert!(e.message.contains("3 x 4"));
    let e = read_matrix_market_str(
        "%%MatrixMarket matrix coordinate pattern general\n3 3 2\n1 2\n1 9\n",
    )
    .unwrap_err();
    assert_eq!((e.line, e.byte), (Some(4), Some(59)));
    assert!(e.message.contains("outside 1..=3"));
    let e =
        read_matrix_market_str("%%MatrixMarket matrix coordinate pattern general\n3 3 3\n1 2\n")
            .unwrap_err();
    assert!(e.message.contains("says 3 entries, the file has 1"));
    let e = read_matrix_market_str("%%MatrixMarket matrix array real general\n3 3\n").unwrap_err();
    assert!(e.message.contains("coordinate"));
    let e = read_matrix_market_str(
        "%%MatrixMarket matrix coordinate pattern general\n999999999 999999999 1\n1 2\n",
    )
    .unwrap_err();
    assert!(e.message.contains("refused"));
    assert!(read_matrix_market_str("1 2\n")
        .unwrap_err()
        .message
        .contains("banner"));
}
