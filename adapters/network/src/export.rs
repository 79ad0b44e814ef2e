//! Summaries as networks, for the GraphML writer: the quotient graph with
//! Gephi/Cytoscape attributes, and the input with the labels as node
//! attributes.

use crate::network::{AttrType, AttrValue, Attribute, Ids, Network};
use crate::summary::{Quotient, Summary};

fn column(id: &str, ty: AttrType, values: Vec<AttrValue>) -> Attribute {
    Attribute {
        id: id.to_string(),
        name: id.to_string(),
        ty,
        default: None,
        values: values.into_iter().map(Some).collect(),
    }
}

/// The quotient graph `q` as a network: node ids `PREFIX0, PREFIX1, …`
/// (`prefix` is `f`, `s` or `c` by convention), node attributes `label`,
/// `size` (double, the vertex count: Gephi sizes nodes by it), `vertices`,
/// `kind`, `level` and `internal_edges`; edge attribute `weight` (double,
/// the number of original edges). O(k + edges).
///
/// ```
/// let g = bfg::Csr::from_edges(4, [(0, 1), (1, 2), (2, 3)]).unwrap();
/// let s = bfg_network::summarise(&g, &Default::default());
/// let net = bfg_network::quotient_network(&s.fronts, "f");
/// assert_eq!(net.vertex_count(), s.fronts.node_count());
/// assert!(bfg_network::write_graphml(&net).contains("attr.name=\"size\""));
/// ```
pub fn quotient_network(q: &Quotient, prefix: &str) -> Network {
    let k = q.node_count();
    let names: Vec<String> = (0..k).map(|i| format!("{prefix}{i}")).collect();
    let edges: Vec<[u32; 2]> = q.edges.iter().map(|&(a, b, _)| [a, b]).collect();
    let mut net =
        Network::new(k, Ids::Names(names.clone()), edges, false).expect("quotient is a graph");
    net.notes.clear();
    net.node_attrs = vec![
        column(
            "label",
            AttrType::String,
            (0..k)
                .map(|i| AttrValue::Str(format!("{} {i}", q.kinds[i])))
                .collect(),
        ),
        column(
            "size",
            AttrType::Double,
            q.sizes
                .iter()
                .map(|&s| AttrValue::Float(s as f64))
                .collect(),
        ),
        column(
            "vertices",
            AttrType::Long,
            q.sizes.iter().map(|&s| AttrValue::Int(s as i64)).collect(),
        ),
        column(
            "kind",
            AttrType::String,
            q.kinds
                .iter()
                .map(|k| AttrValue::Str(k.to_string()))
                .collect(),
        ),
        column(
            "level",
            AttrType::Int,
            q.levels.iter().map(|&l| AttrValue::Int(l as i64)).collect(),
        ),
        column(
            "internal_edges",
            AttrType::Long,
            q.internal
                .iter()
                .map(|&s| AttrValue::Int(s as i64))
                .collect(),
        ),
    ];
    net.edge_attrs = vec![column(
        "weight",
        AttrType::Double,
        q.edges
            .iter()
            .map(|e| AttrValue::Float(e.2 as f64))
            .collect(),
    )];
    net
}

/// The input network with the summary's labels added as node attributes
/// `bfg_front`, `bfg_segment`, `bfg_site` (ints; key ids made unique if the
/// input already uses these), so Gephi can colour the original network by
/// them. O(V).
///
/// # Panics
/// When the summary was made for a graph with another vertex count.
pub fn labelled_network(net: &Network, s: &Summary) -> Network {
    assert_eq!(
        net.vertex_count(),
        s.labels.front.len(),
        "summary of another network"
    );
    let mut out = net.clone();
    for (name, labels) in [
        ("bfg_front", &s.labels.front),
        ("bfg_segment", &s.labels.segment),
        ("bfg_site", &s.labels.site),
    ] {
        let mut id = name.to_string();
        while out
            .node_attrs
            .iter()
            .chain(&out.edge_attrs)
            .any(|a| a.id == id)
        {
            id.push('_');
        }
        let mut a = column(
            name,
            AttrType::Int,
            labels.iter().map(|&l| AttrValue::Int(l as i64)).collect(),
        );
        a.id = id;
        out.node_attrs.push(a);
    }
    out
}
