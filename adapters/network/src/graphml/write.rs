//! The GraphML writer: keys first (Gephi reads only keys declared before
//! `<graph>`), then nodes and edges with their `<data>`.

use std::fmt::Write as _;

use quick_xml::escape::escape;

use crate::network::{Attribute, Network};

/// The network as a GraphML document: every node and edge attribute as a
/// typed `<key>` (for node and edge keys alike the key `id` is the
/// attribute's `id` as read, so Gephi's files keep their key names), nodes
/// in dense order with their input ids, edges as the file listed them
/// (`edgedefault` directed when the input was). Values that are missing
/// and have no default are left out. Text is escaped; floats are written
/// as the shortest decimal that reads back exactly, so reading the output
/// gives the same network.
///
/// Cost: O(V + E + attribute values), one `String`.
///
/// ```
/// use bfg_network::{read_graphml_bytes, write_graphml};
/// let xml = r#"<graphml><key id="l" for="node" attr.name="label" attr.type="string"/>
/// <graph><node id="a"><data key="l">A &amp; B</data></node><node id="b"/>
/// <edge source="a" target="b"/></graph></graphml>"#;
/// let n = read_graphml_bytes(xml.as_bytes()).unwrap();
/// let again = read_graphml_bytes(write_graphml(&n).as_bytes()).unwrap();
/// assert_eq!(again.node_attrs, n.node_attrs);
/// assert_eq!(again.edges, n.edges);
/// ```
pub fn write_graphml(net: &Network) -> String {
    let mut out = String::with_capacity(64 * (net.vertex_count() + net.edges.len()) + 256);
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str(
        "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\" \
         xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" \
         xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns \
         http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd\">\n",
    );
    let mut used = std::collections::HashSet::new();
    let node_ids = key_ids(&net.node_attrs, &mut used);
    let edge_ids = key_ids(&net.edge_attrs, &mut used);
    for (a, id) in net.node_attrs.iter().zip(&node_ids) {
        write_key(&mut out, a, id, "node");
    }
    for (a, id) in net.edge_attrs.iter().zip(&edge_ids) {
        write_key(&mut out, a, id, "edge");
    }
    let _ = writeln!(
        out,
        "  <graph id=\"G\" edgedefault=\"{}\">",
        if net.directed {
            "directed"
        } else {
            "undirected"
        }
    );
    for v in 0..net.vertex_count() {
        let _ = write!(out, "    <node id=\"{}\"", escape(net.id(v).as_ref()));
        let any = data(&mut out, &net.node_attrs, &node_ids, v);
        out.push_str(if any { "</node>\n" } else { "/>\n" });
    }
    for (i, &[u, v]) in net.edges.iter().enumerate() {
        let _ = write!(
            out,
            "    <edge source=\"{}\" target=\"{}\"",
            escape(net.id(u as usize).as_ref()),
            escape(net.id(v as usize).as_ref())
        );
        let any = data(&mut out, &net.edge_attrs, &edge_ids, i);
        out.push_str(if any { "</edge>\n" } else { "/>\n" });
    }
    out.push_str("  </graph>\n</graphml>\n");
    out
}

/// Key ids: the attribute's own id, made unique with a suffix when a node
/// key and an edge key share it.
fn key_ids(attrs: &[Attribute], used: &mut std::collections::HashSet<String>) -> Vec<String> {
    attrs
        .iter()
        .map(|a| {
            let mut id = a.id.clone();
            let mut k = 1;
            while !used.insert(id.clone()) {
                id = format!("{}_{k}", a.id);
                k += 1;
            }
            id
        })
        .collect()
}

fn write_key(out: &mut String, a: &Attribute, id: &str, domain: &str) {
    let _ = write!(
        out,
        "  <key id=\"{}\" for=\"{domain}\" attr.name=\"{}\" attr.type=\"{}\"",
        escape(id),
        escape(a.name.as_str()),
        a.ty.name()
    );
    match &a.default {
        Some(d) => {
            let _ = writeln!(
                out,
                "><default>{}</default></key>",
                escape(d.to_text().as_ref())
            );
        }
        None => out.push_str("/>\n"),
    }
}

/// Writes the element's `<data>` after its start tag; true when there was
/// any (the caller then closes with an end tag, else with `/>`).
fn data(out: &mut String, attrs: &[Attribute], ids: &[String], i: usize) -> bool {
    let mut any = false;
    for (a, id) in attrs.iter().zip(ids) {
        if let Some(v) = a.values.get(i).and_then(|v| v.as_ref()) {
            if !any {
                out.push('>');
                any = true;
            }
            let _ = write!(
                out,
                "<data key=\"{}\">{}</data>",
                escape(id.as_str()),
                escape(v.to_text().as_ref())
            );
        }
    }
    any
}
