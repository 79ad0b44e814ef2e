//! The GraphML reader: one pass of quick-xml events over the bytes of the
//! file, a small state machine (docs/networks.md#graphml), no DTD, no
//! entity expansion, no network access.

use std::collections::HashMap;

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use crate::error::ReadError;
use crate::network::{AttrType, Attribute, Ids, Network};

/// Which elements a key applies to.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Domain {
    Node,
    Edge,
    Graph,
    All,
}

struct Key {
    domain: Domain,
    attr: Attribute,
    /// Column in `node_attrs` / `edge_attrs` when it applies there.
    node_col: Option<usize>,
    edge_col: Option<usize>,
}

/// Where the reader is.
#[derive(Clone, Copy, PartialEq, Eq)]
enum State {
    Start,
    InGraphml,
    InKey(usize),
    InDefault(usize),
    InGraph,
    InNode,
    InEdge,
    /// Inside `<data>`: the key, and whether it is a node's or an edge's.
    InData(usize, Owner),
    /// Skipping an element we do not read (and its children), with depth.
    Skip(u32),
    Done,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Owner {
    Node,
    Edge,
    Graph,
}

struct Parser<'a> {
    text: &'a [u8],
    keys: Vec<Key>,
    key_index: HashMap<String, usize>,
    node_index: HashMap<String, u32, FastHash>,
    names: Vec<String>,
    /// Byte of the first edge that named a node not (yet) declared.
    pending: Vec<Option<usize>>,
    edges: Vec<[u32; 2]>,
    directed_default: bool,
    any_directed: bool,
    node_attrs: Vec<Attribute>,
    edge_attrs: Vec<Attribute>,
    notes: Vec<String>,
    data_text: String,
    /// Depth of foreign elements inside the current `<data>`.
    data_depth: u32,
    /// State to return to after a skipped element or a `<data>`.
    back: State,
    graphs: u32,
    /// The node whose `<data>` is being read.
    current_node: usize,
}

/// Reads a GraphML document from memory (see [`crate::read_graphml`]).
///
/// # Errors
/// A [`ReadError`] with line and byte for malformed XML, an undefined
/// entity, an unknown key or type, a value that does not parse as its key's
/// type, a duplicate node id, an edge endpoint that is no node, nested
/// graphs, a `<node>` or `<edge>` inside a `<node>` or `<edge>`, or
/// hyperedges. Values from the file are cut to 60 characters in messages.
///
/// Nesting costs no stack: the reader is a state machine with depth
/// counters, so unknown elements nested 100,000 deep (inside `<graph>`,
/// `<node>` or `<data>`) are skipped in one pass; memory is O(file size).
///
/// ```
/// let xml = r#"<graphml><key id="w" for="edge" attr.name="weight" attr.type="double"/>
/// <graph edgedefault="undirected"><node id="a"/><node id="b"/>
/// <edge source="a" target="b"><data key="w">2.5</data></edge></graph></graphml>"#;
/// let n = bfg_network::read_graphml_bytes(xml.as_bytes()).unwrap();
/// assert_eq!(n.vertex_count(), 2);
/// assert_eq!(n.edge_attr("weight").unwrap().get(0), Some(&bfg_network::AttrValue::Float(2.5)));
/// ```
pub fn read_graphml_bytes(text: &[u8]) -> Result<Network, ReadError> {
    let mut p = Parser {
        text,
        keys: Vec::new(),
        key_index: HashMap::new(),
        node_index: HashMap::with_hasher(FastHash),
        names: Vec::new(),
        pending: Vec::new(),
        edges: Vec::new(),
        directed_default: false,
        any_directed: false,
        node_attrs: Vec::new(),
        edge_attrs: Vec::new(),
        notes: Vec::new(),
        data_text: String::new(),
        data_depth: 0,
        back: State::Start,
        graphs: 0,
        current_node: 0,
    };
    p.run()?;
    p.finish()
}

/// At most [`SHORT`] characters of a value from the file, for messages: a
/// longer one (an id or a `<data>` text of megabytes) is cut, with "…" and
/// its length in bytes, so no message echoes a whole hostile value.
fn short(s: &str) -> std::borrow::Cow<'_, str> {
    match s.char_indices().nth(SHORT) {
        None => s.into(),
        Some((cut, _)) => format!("{}… ({} bytes)", &s[..cut], s.len()).into(),
    }
}

/// Characters of a file's value that a message shows (see [`short`]).
const SHORT: usize = 60;

fn local(name: &[u8]) -> &[u8] {
    match name.iter().rposition(|&c| c == b':') {
        Some(i) => &name[i + 1..],
        None => name,
    }
}

impl<'a> Parser<'a> {
    fn err(&self, byte: usize, msg: impl Into<String>) -> ReadError {
        ReadError::at(self.text, byte, msg)
    }

    fn run(&mut self) -> Result<(), ReadError> {
        let mut reader = Reader::from_reader(self.text);
        reader.config_mut().check_end_names = true;
        let mut state = State::Start;
        loop {
            let pos = reader.buffer_position() as usize;
            let ev = match reader.read_event() {
                Ok(e) => e,
                Err(e) => {
                    let at = reader.error_position() as usize;
                    return Err(self.err(at, format!("malformed XML: {e}")));
                }
            };
            // Leading whitespace of the event is not the element's position.
            let pos = pos
                + self.text[pos..]
                    .iter()
                    .take_while(|c| c.is_ascii_whitespace())
                    .count();
            match ev {
                Event::Eof => {
                    return match state {
                        State::Done => Ok(()),
                        State::Start => Err(self.err(pos, "no <graphml> element")),
                        _ => Err(self.err(pos, "unexpected end of file inside <graphml>")),
                    }
                }
                Event::Start(e) => state = self.open(state, &e, pos, false)?,
                Event::Empty(e) => {
                    let s = self.open(state, &e, pos, true)?;
                    state = self.close(s, pos)?;
                }
                Event::End(_) => state = self.close(state, pos)?,
                Event::Text(t) => {
                    if let State::InData(..) | State::InDefault(_) = state {
                        if self.data_depth == 0 {
                            let s = t
                                .xml_content()
                                .map_err(|e| self.err(pos, format!("bad text: {e}")))?;
                            self.data_text.push_str(&s);
                        }
                    } else if !t.iter().all(|c| c.is_ascii_whitespace()) && state != State::Start {
                        if let State::Skip(_) = state {
                        } else {
                            return Err(
                                self.err(pos, "unexpected text outside <data> or <default>")
                            );
                        }
                    }
                }
                Event::CData(t) => {
                    if let State::InData(..) | State::InDefault(_) = state {
                        if self.data_depth == 0 {
                            let s = t
                                .decode()
                                .map_err(|e| self.err(pos, format!("bad CDATA: {e}")))?;
                            self.data_text.push_str(&s);
                        }
                    }
                }
                Event::GeneralRef(r) => {
                    let ch = r
                        .resolve_char_ref()
                        .map_err(|e| self.err(pos, format!("bad character reference: {e}")))?;
                    let name = r
                        .decode()
                        .map_err(|e| self.err(pos, format!("bad entity reference: {e}")))?;
                    let s: String = match ch {
                        Some(c) => c.to_string(),
                        None => match quick_xml::escape::resolve_predefined_entity(&name) {
                            Some(s) => s.to_string(),
                            None => {
                                return Err(self.err(
                                    pos,
                                    format!(
                                        "undefined entity &{}; (only the five XML entities and character references are read; DTD entities are never expanded)",
                                        short(&name)
                                    ),
                                ))
                            }
                        },
                    };
                    if let State::InData(..) | State::InDefault(_) = state {
                        if self.data_depth == 0 {
                            self.data_text.push_str(&s);
                        }
                    }
                }
                Event::DocType(_) => self.notes.push(
                    "<!DOCTYPE> ignored: no DTD is read and no entity defined there is expanded"
                        .to_string(),
                ),
                Event::Decl(_) | Event::PI(_) | Event::Comment(_) => {}
            }
        }
    }

    fn attr(&self, e: &BytesStart, name: &str, pos: usize) -> Result<Option<String>, ReadError> {
        Ok(self.attr_cow(e, name, pos)?.map(|c| c.into_owned()))
    }

    /// An attribute's unescaped value, borrowed when it has no escapes.
    fn attr_cow<'e>(
        &self,
        e: &'e BytesStart,
        name: &str,
        pos: usize,
    ) -> Result<Option<std::borrow::Cow<'e, str>>, ReadError> {
        for a in e.attributes().with_checks(false) {
            let a = a.map_err(|err| self.err(pos, format!("malformed attribute: {err}")))?;
            if local(a.key.as_ref()) == name.as_bytes() {
                return match a.value {
                    std::borrow::Cow::Borrowed(b) if !b.contains(&b'&') => std::str::from_utf8(b)
                        .map(|s| Some(std::borrow::Cow::Borrowed(s)))
                        .map_err(|err| self.err(pos, format!("attribute {name}: {err}"))),
                    _ => a
                        .unescape_value()
                        .map(|v| Some(std::borrow::Cow::Owned(v.into_owned())))
                        .map_err(|err| self.err(pos, format!("attribute {name}: {err}"))),
                };
            }
        }
        Ok(None)
    }

    fn need(
        &self,
        e: &BytesStart,
        name: &str,
        pos: usize,
        what: &str,
    ) -> Result<String, ReadError> {
        self.attr(e, name, pos)?.ok_or_else(|| {
            self.err(
                pos,
                format!("<{what}> without the required attribute {name}"),
            )
        })
    }

    fn open(
        &mut self,
        state: State,
        e: &BytesStart,
        pos: usize,
        _empty: bool,
    ) -> Result<State, ReadError> {
        let qname = e.name();
        let name = local(qname.as_ref());
        Ok(match (state, name) {
            (State::Skip(d), _) => State::Skip(d + 1),
            (State::Start, b"graphml") => State::InGraphml,
            (State::Start, _) => {
                return Err(self.err(
                    pos,
                    format!(
                        "expected <graphml> as the root element, found <{}>",
                        String::from_utf8_lossy(name)
                    ),
                ))
            }
            (State::InGraphml, b"key") => State::InKey(self.key(e, pos)?),
            (State::InKey(k), b"default") => {
                self.data_text.clear();
                State::InDefault(k)
            }
            (State::InGraphml, b"graph") => {
                self.graphs += 1;
                if self.graphs > 1 {
                    self.notes
                        .push("more than one <graph>: only the first is read".to_string());
                    self.back = State::InGraphml;
                    return Ok(State::Skip(0));
                }
                let ed = self.attr(e, "edgedefault", pos)?;
                self.directed_default = match ed.as_deref() {
                    None | Some("undirected") => false,
                    Some("directed") => true,
                    Some(o) => {
                        return Err(self.err(
                            pos,
                            format!(
                                "edgedefault {:?}: expected directed or undirected",
                                short(o)
                            ),
                        ))
                    }
                };
                State::InGraph
            }
            (State::InGraph, b"node") => {
                let id = self.need(e, "id", pos, "node")?;
                self.declare(id, pos)?;
                State::InNode
            }
            (State::InGraph, b"edge") => {
                let s = self
                    .attr_cow(e, "source", pos)?
                    .ok_or_else(|| self.err(pos, "<edge> without the required attribute source"))?;
                let t = self
                    .attr_cow(e, "target", pos)?
                    .ok_or_else(|| self.err(pos, "<edge> without the required attribute target"))?;
                let directed = match self.attr_cow(e, "directed", pos)?.as_deref() {
                    None => self.directed_default,
                    Some("true") => true,
                    Some("false") => false,
                    Some(o) => {
                        return Err(self.err(
                            pos,
                            format!("directed={:?}: expected true or false", short(o)),
                        ))
                    }
                };
                self.any_directed |= directed;
                let u = self.reference(&s, pos);
                let v = self.reference(&t, pos);
                self.edges.push([u, v]);
                State::InEdge
            }
            (State::InGraph, b"hyperedge") => {
                return Err(self.err(pos, "<hyperedge> is not supported (only nodes and edges)"))
            }
            (State::InNode | State::InEdge, b"graph") => {
                return Err(self.err(pos, "nested <graph> is not supported"))
            }
            (State::InNode | State::InEdge, b"node" | b"edge") => {
                let (inner, outer) = (
                    String::from_utf8_lossy(name),
                    if state == State::InNode {
                        "node"
                    } else {
                        "edge"
                    },
                );
                return Err(self.err(
                    pos,
                    format!(
                        "<{inner}> inside <{outer}>: expected <{inner}> directly inside <graph>"
                    ),
                ));
            }
            (State::InNode | State::InEdge | State::InGraph, b"data") => {
                let owner = match state {
                    State::InNode => Owner::Node,
                    State::InEdge => Owner::Edge,
                    _ => Owner::Graph,
                };
                let key = self.need(e, "key", pos, "data")?;
                let k = *self.key_index.get(&key).ok_or_else(|| {
                    self.err(
                        pos,
                        format!("<data key=\"{}\">: no <key> with this id", short(&key)),
                    )
                })?;
                let dom = self.keys[k].domain;
                let ok = matches!(
                    (dom, owner),
                    (Domain::All, _)
                        | (Domain::Node, Owner::Node)
                        | (Domain::Edge, Owner::Edge)
                        | (Domain::Graph, Owner::Graph)
                );
                if !ok {
                    return Err(self.err(
                        pos,
                        format!(
                            "<data key=\"{}\">: the key is for {:?} elements, not this one",
                            short(&key),
                            dom
                        )
                        .to_lowercase(),
                    ));
                }
                self.back = state;
                self.data_text.clear();
                self.data_depth = 0;
                State::InData(k, owner)
            }
            (State::InData(..), _) => {
                // Foreign markup inside <data> (yEd's shapes): not read.
                self.data_depth += 1;
                state
            }
            _ => {
                // Foreign or unsupported elements (ports, yEd namespaces,
                // <desc>, <locator>): skipped with their children.
                self.back = state;
                State::Skip(0)
            }
        })
    }

    fn close(&mut self, state: State, pos: usize) -> Result<State, ReadError> {
        Ok(match state {
            State::Skip(0) => self.back,
            State::Skip(d) => State::Skip(d - 1),
            State::InData(k, owner) if self.data_depth > 0 => {
                self.data_depth -= 1;
                State::InData(k, owner)
            }
            State::InData(k, owner) => {
                let key = &self.keys[k];
                let ty = key.attr.ty;
                let v = ty.parse(&self.data_text).ok_or_else(|| {
                    self.err(
                        pos,
                        format!(
                            "<data key=\"{}\">: {:?} is not a {} value",
                            short(&key.attr.id),
                            short(&self.data_text),
                            ty.name()
                        ),
                    )
                })?;
                match owner {
                    Owner::Node => {
                        let c = key.node_col.expect("node key has a node column");
                        let col = &mut self.node_attrs[c].values;
                        if col.len() <= self.current_node {
                            col.resize(self.current_node + 1, None);
                        }
                        col[self.current_node] = Some(v);
                    }
                    Owner::Edge => {
                        let c = key.edge_col.expect("edge key has an edge column");
                        let col = &mut self.edge_attrs[c].values;
                        let e = self.edges.len() - 1;
                        if col.len() <= e {
                            col.resize(e + 1, None);
                        }
                        col[e] = Some(v);
                    }
                    Owner::Graph => {}
                }
                self.back
            }
            State::InDefault(k) => {
                let ty = self.keys[k].attr.ty;
                let v = ty.parse(&self.data_text).ok_or_else(|| {
                    self.err(
                        pos,
                        format!(
                            "<default>: {:?} is not a {} value",
                            short(&self.data_text),
                            ty.name()
                        ),
                    )
                })?;
                self.keys[k].attr.default = Some(v.clone());
                if let Some(c) = self.keys[k].node_col {
                    self.node_attrs[c].default = Some(v.clone());
                }
                if let Some(c) = self.keys[k].edge_col {
                    self.edge_attrs[c].default = Some(v);
                }
                State::InKey(k)
            }
            State::InKey(_) => State::InGraphml,
            State::InNode | State::InEdge => State::InGraph,
            State::InGraph => State::InGraphml,
            State::InGraphml => State::Done,
            State::Start | State::Done => return Err(self.err(pos, "unexpected closing tag")),
        })
    }

    fn key(&mut self, e: &BytesStart, pos: usize) -> Result<usize, ReadError> {
        let id = self.need(e, "id", pos, "key")?;
        if self.key_index.contains_key(&id) {
            return Err(self.err(pos, format!("duplicate <key id=\"{}\">", short(&id))));
        }
        let name = self.attr(e, "attr.name", pos)?;
        let name = match name {
            Some(n) => n,
            None => {
                return Err(self.err(
                    pos,
                    format!("<key id=\"{}\"> without attr.name", short(&id)),
                ));
            }
        };
        let ty = match self.attr(e, "attr.type", pos)? {
            Some(t) => AttrType::from_name(&t).ok_or_else(|| {
                self.err(pos, format!(
                    "<key id=\"{}\">: attr.type {:?} is not one of boolean, int, long, float, double, string",
                    short(&id), short(&t)
                ))
            })?,
            None => {
                self.notes.push(format!("key {:?} has no attr.type: read as string", short(&id)));
                AttrType::String
            }
        };
        let domain = match self.attr(e, "for", pos)?.as_deref() {
            None | Some("all") => Domain::All,
            Some("node") => Domain::Node,
            Some("edge") => Domain::Edge,
            Some("graph") | Some("graphml") => Domain::Graph,
            Some(o) => {
                return Err(self.err(
                    pos,
                    format!(
                        "<key id=\"{}\">: for={:?} is not supported",
                        short(&id),
                        short(o)
                    ),
                ))
            }
        };
        let attr = Attribute {
            id: id.clone(),
            name,
            ty,
            default: None,
            values: Vec::new(),
        };
        let node_col = matches!(domain, Domain::Node | Domain::All).then(|| {
            self.node_attrs.push(attr.clone());
            self.node_attrs.len() - 1
        });
        let edge_col = matches!(domain, Domain::Edge | Domain::All).then(|| {
            self.edge_attrs.push(attr.clone());
            self.edge_attrs.len() - 1
        });
        self.keys.push(Key {
            domain,
            attr,
            node_col,
            edge_col,
        });
        self.key_index.insert(id, self.keys.len() - 1);
        Ok(self.keys.len() - 1)
    }
}

impl Parser<'_> {
    /// A `<node id>`: new, or one an earlier edge named.
    fn declare(&mut self, id: String, pos: usize) -> Result<(), ReadError> {
        if let Some(&v) = self.node_index.get(&id) {
            if self.pending[v as usize].take().is_none() {
                return Err(self.err(pos, format!("duplicate node id {:?}", short(&id))));
            }
            self.current_node = v as usize;
            return Ok(());
        }
        let v = self.names.len();
        if v >= (u32::MAX - 1) as usize {
            return Err(self.err(pos, "more than u32::MAX - 1 nodes"));
        }
        self.node_index.insert(id.clone(), v as u32);
        self.names.push(id);
        self.pending.push(None);
        self.current_node = v;
        Ok(())
    }

    /// An edge endpoint: a node's dense id, provisional until its `<node>`.
    fn reference(&mut self, id: &str, pos: usize) -> u32 {
        if let Some(&v) = self.node_index.get(id) {
            return v;
        }
        let v = self.names.len() as u32;
        self.node_index.insert(id.to_string(), v);
        self.names.push(id.to_string());
        self.pending.push(Some(pos));
        v
    }

    fn finish(mut self) -> Result<Network, ReadError> {
        if let Some((v, pos)) = self
            .pending
            .iter()
            .enumerate()
            .find_map(|(v, p)| p.map(|p| (v, p)))
        {
            return Err(self.err(
                pos,
                format!(
                    "dangling edge endpoint: node {:?} is named by an edge but has no <node> element",
                    short(&self.names[v])
                ),
            ));
        }
        if self.graphs == 0 {
            return Err(self.err(self.text.len(), "no <graph> element"));
        }
        let n = self.names.len();
        let m = self.edges.len();
        for a in &mut self.node_attrs {
            a.values.resize(n, None);
        }
        for a in &mut self.edge_attrs {
            a.values.resize(m, None);
        }
        let mut net = Network::new(n, Ids::Names(self.names), self.edges, self.any_directed)
            .map_err(ReadError::new)?;
        net.node_attrs = self.node_attrs;
        net.edge_attrs = self.edge_attrs;
        self.notes.append(&mut net.notes);
        net.notes = self.notes;
        Ok(net)
    }
}

/// FxHash-style hashing of node ids (one multiply per word): ids come from
/// the file, and a slow keyed hash dominated reading (HashDoS is not a
/// concern for a local file read once).
#[derive(Clone, Copy, Default)]
struct FastHash;

impl std::hash::BuildHasher for FastHash {
    type Hasher = FxHasher;
    fn build_hasher(&self) -> FxHasher {
        FxHasher(0)
    }
}

struct FxHasher(u64);

impl std::hash::Hasher for FxHasher {
    fn write(&mut self, bytes: &[u8]) {
        const K: u64 = 0x51_7c_c1_b7_27_22_0a_95;
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            let w = u64::from_le_bytes(c.try_into().expect("8 bytes"));
            self.0 = (self.0.rotate_left(5) ^ w).wrapping_mul(K);
        }
        for &b in chunks.remainder() {
            self.0 = (self.0.rotate_left(5) ^ b as u64).wrapping_mul(K);
        }
    }
    fn finish(&self) -> u64 {
        self.0
    }
}
