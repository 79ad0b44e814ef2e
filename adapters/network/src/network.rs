//! The network type every reader returns and every writer takes: vertices
//! with the input's own ids, the edges as the file listed them, attributes,
//! and the simple undirected graph the BFG runs on.

use std::borrow::Cow;

use bfg::Csr;

/// The ids of a network's vertices, as the input wrote them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Ids {
    /// Vertex `v` has id `base + v` (Matrix Market, and edge lists whose
    /// ids are indices): no strings stored.
    Index {
        /// The id of vertex 0 (0 or 1).
        base: u64,
    },
    /// Vertex `v` has id `names[v]`: GraphML node ids, edge-list names,
    /// or the distinct numbers of an edge list in ascending order.
    Names(Vec<String>),
}

/// A value of a GraphML attribute, typed by its `<key>`.
#[derive(Clone, Debug, PartialEq)]
pub enum AttrValue {
    /// `boolean`.
    Bool(bool),
    /// `int`, `long` (and Gephi's `integer`).
    Int(i64),
    /// `float`, `double`.
    Float(f64),
    /// `string`.
    Str(String),
}

impl AttrValue {
    /// The value as GraphML text: `true`/`false`, decimal integers, the
    /// shortest decimal that reads back as the same `f64`, or the string.
    pub fn to_text(&self) -> Cow<'_, str> {
        match self {
            AttrValue::Bool(b) => Cow::Borrowed(if *b { "true" } else { "false" }),
            AttrValue::Int(i) => Cow::Owned(i.to_string()),
            AttrValue::Float(x) => Cow::Owned(x.to_string()),
            AttrValue::Str(s) => Cow::Borrowed(s),
        }
    }

    /// The value as a number, when it is one (booleans are 0/1).
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            AttrValue::Bool(b) => Some(f64::from(u8::from(*b))),
            AttrValue::Int(i) => Some(*i as f64),
            AttrValue::Float(x) => Some(*x),
            AttrValue::Str(_) => None,
        }
    }
}

/// The type of a GraphML `<key>` (`attr.type`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AttrType {
    /// `boolean`: `true`/`false` in any case, or `1`/`0`.
    Boolean,
    /// `int` (also Gephi's `integer`).
    Int,
    /// `long`.
    Long,
    /// `float`.
    Float,
    /// `double`.
    Double,
    /// `string` (also a key without `attr.type`).
    String,
}

impl AttrType {
    /// The `attr.type` text of this type.
    pub fn name(self) -> &'static str {
        match self {
            AttrType::Boolean => "boolean",
            AttrType::Int => "int",
            AttrType::Long => "long",
            AttrType::Float => "float",
            AttrType::Double => "double",
            AttrType::String => "string",
        }
    }

    /// Parses an `attr.type` (case-insensitive; `integer` is `int`).
    pub fn from_name(s: &str) -> Option<AttrType> {
        Some(match s.to_ascii_lowercase().as_str() {
            "boolean" | "bool" => AttrType::Boolean,
            "int" | "integer" => AttrType::Int,
            "long" => AttrType::Long,
            "float" => AttrType::Float,
            "double" => AttrType::Double,
            "string" => AttrType::String,
            _ => return None,
        })
    }

    /// Parses one value of this type from its text (surrounding whitespace
    /// ignored for non-strings). `None` when the text is not such a value.
    pub fn parse(self, text: &str) -> Option<AttrValue> {
        let t = text.trim();
        match self {
            AttrType::Boolean => match t.to_ascii_lowercase().as_str() {
                "true" | "1" => Some(AttrValue::Bool(true)),
                "false" | "0" => Some(AttrValue::Bool(false)),
                _ => None,
            },
            AttrType::Int | AttrType::Long => t.parse().ok().map(AttrValue::Int),
            AttrType::Float | AttrType::Double => t.parse().ok().map(AttrValue::Float),
            AttrType::String => Some(AttrValue::Str(text.to_string())),
        }
    }
}

/// One attribute column: a GraphML `<key>` and its value on every element
/// (node or edge) of the network.
#[derive(Clone, Debug, PartialEq)]
pub struct Attribute {
    /// The key's `id` in the file (what `<data key=…>` names).
    pub id: String,
    /// The key's `attr.name`.
    pub name: String,
    /// The key's `attr.type`.
    pub ty: AttrType,
    /// The key's `<default>`, when given.
    pub default: Option<AttrValue>,
    /// The value on each element, `None` where the element has no `<data>`
    /// for this key (the default then applies).
    pub values: Vec<Option<AttrValue>>,
}

impl Attribute {
    /// The value on element `i`: its own, else the default.
    pub fn get(&self, i: usize) -> Option<&AttrValue> {
        self.values
            .get(i)
            .and_then(|v| v.as_ref())
            .or(self.default.as_ref())
    }
}

/// A network as read from a file.
///
/// `edges` keeps the file's entries in order (self-loops, repeated and
/// reversed pairs included) so that writers can give the input back with
/// its edge attributes; [`Network::graph`] is the simple undirected graph
/// the BFG runs on (self-loops and repeated pairs dropped,
/// directed arcs made undirected).
#[derive(Clone, Debug, PartialEq)]
pub struct Network {
    /// The vertices' ids as the input wrote them.
    pub ids: Ids,
    /// The file's edges (arcs when `directed`), as dense vertex pairs.
    pub edges: Vec<[u32; 2]>,
    /// True when the input declared its edges directed (GraphML
    /// `edgedefault="directed"` or `directed="true"` on an edge).
    pub directed: bool,
    /// Node attributes, one column per node `<key>` (edge lists: none).
    pub node_attrs: Vec<Attribute>,
    /// Edge attributes, one column per edge `<key>` (edge lists and Matrix
    /// Market files with values: `weight`, a double).
    pub edge_attrs: Vec<Attribute>,
    /// Things the reader did that the user should know (directed input made
    /// undirected, a DOCTYPE ignored, self-loops dropped, a header skipped).
    pub notes: Vec<String>,
    graph: Csr,
}

impl Network {
    /// Assembles a network from its parts and builds the simple undirected
    /// graph of `edges`. O(V + E).
    ///
    /// # Errors
    /// When an edge names a vertex `>= vertex_count`, or `vertex_count`
    /// exceeds the core's `u32` limit.
    ///
    /// ```
    /// use bfg_network::{Ids, Network};
    /// let n = Network::new(3, Ids::Index { base: 1 }, vec![[0, 1], [1, 0], [2, 2]], false).unwrap();
    /// assert_eq!(n.graph().edge_count(), 1);
    /// assert_eq!(n.id(2), "3");
    /// assert!(n.notes.iter().any(|s| s.contains("self-loop")));
    /// ```
    pub fn new(
        vertex_count: usize,
        ids: Ids,
        edges: Vec<[u32; 2]>,
        directed: bool,
    ) -> Result<Network, String> {
        if let Ids::Names(names) = &ids {
            if names.len() != vertex_count {
                return Err(format!("{} names for {vertex_count} vertices", names.len()));
            }
        }
        let graph = Csr::from_edges(
            vertex_count,
            edges.iter().map(|&[u, v]| (u as usize, v as usize)),
        )
        .map_err(|e| e.to_string())?;
        let loops = edges.iter().filter(|[u, v]| u == v).count();
        let mut notes = Vec::new();
        if loops > 0 {
            notes.push(format!("{loops} self-loop(s) dropped"));
        }
        let simple = graph.edge_count();
        let non_loop = edges.len() - loops;
        if non_loop > simple {
            notes.push(format!(
                "{} repeated or reversed edge entries merged ({non_loop} entries, {simple} distinct undirected edges)",
                non_loop - simple
            ));
        }
        if directed {
            notes.push(
                "directed input made undirected: an arc u->v makes u and v neighbours".to_string(),
            );
        }
        Ok(Network {
            ids,
            edges,
            directed,
            node_attrs: Vec::new(),
            edge_attrs: Vec::new(),
            notes,
            graph,
        })
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.graph.vertex_count()
    }

    /// The simple undirected graph (CSR) the BFG runs on.
    pub fn graph(&self) -> &Csr {
        &self.graph
    }

    /// The input's id of vertex `v`. O(1) for names, a formatted number
    /// for index ids.
    ///
    /// # Panics
    /// When `v >= vertex_count()` and the ids are names.
    pub fn id(&self, v: usize) -> Cow<'_, str> {
        match &self.ids {
            Ids::Index { base } => Cow::Owned((base + v as u64).to_string()),
            Ids::Names(n) => Cow::Borrowed(&n[v]),
        }
    }

    /// The node attribute named `name` (its `attr.name`), if any.
    pub fn node_attr(&self, name: &str) -> Option<&Attribute> {
        self.node_attrs.iter().find(|a| a.name == name)
    }

    /// The edge attribute named `name` (its `attr.name`), if any.
    pub fn edge_attr(&self, name: &str) -> Option<&Attribute> {
        self.edge_attrs.iter().find(|a| a.name == name)
    }

    /// The dense vertex of every id (a lookup table for ground-truth files,
    /// O(V) to build).
    pub fn id_index(&self) -> std::collections::HashMap<String, u32> {
        (0..self.vertex_count())
            .map(|v| (self.id(v).into_owned(), v as u32))
            .collect()
    }
}
