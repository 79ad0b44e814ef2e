//! Edge lists (docs/networks.md#edge-lists): `u v [w]` per line, separated
//! by whitespace or commas, `#`, `%` or `//` comment lines, an optional
//! CSV header, ids as names or as 0- or 1-based indices.

use std::collections::HashMap;

use crate::error::ReadError;
use crate::network::{AttrType, AttrValue, Attribute, Ids, Network};

/// How edge-list ids become vertices.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum IdMode {
    /// Numbers when every id is a plain decimal number (no sign, no leading
    /// zero): vertices are the distinct numbers in ascending order, so id 0
    /// (or the smallest id) is vertex 0; otherwise as [`IdMode::Names`].
    /// Only ids that appear in some line are vertices.
    #[default]
    Auto,
    /// Ids are indices from `base` (0 or 1): vertex `id - base`, and every
    /// index up to the largest is a vertex (isolated when no line names it).
    Index {
        /// The smallest id (0 or 1).
        base: u64,
    },
    /// Ids are names: vertices in order of first appearance.
    Names,
}

/// Options of the edge-list reader.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EdgeListOptions {
    /// How ids become vertices.
    pub ids: IdMode,
}

/// Reads an edge list from memory (see [`crate::read_network`] for files).
///
/// Each data line holds two ids and optionally a weight (any further
/// fields are ignored, with a note). The separator is a comma when the
/// first data line has one, else any run of spaces and tabs; `\r\n` line
/// ends are accepted. Lines that are empty or start with `#`, `%` or `//`
/// are comments. A first data line whose first two fields are a known
/// header pair (`source,target`, `from,to`, `u,v`, `node1,node2`,
/// `src,dst`, `id1,id2`, any case) is a header and skipped. When the first
/// data line has a third field, every line must have a numeric weight,
/// kept as the edge attribute `weight` (double).
///
/// Cost: O(bytes + E) time; ids in `Auto` mode take a rank table
/// (O(V + largest id)) or a sort when the ids are sparse.
///
/// # Errors
/// A line with fewer than two ids, a weight that is not a number, a missing
/// weight, an index below its base, or (index mode) an id so large that
/// the vertex table would be more than 16 entries per edge line larger than
/// the file warrants — each with its line and byte.
///
/// ```
/// use bfg_network::{read_edge_list_str, EdgeListOptions, IdMode};
/// let n = read_edge_list_str("# c\n1,2,0.5\n2,3,1\n", &EdgeListOptions::default()).unwrap();
/// assert_eq!(n.vertex_count(), 3);
/// assert_eq!(n.id(0), "1");
/// let one = EdgeListOptions { ids: IdMode::Index { base: 0 } };
/// let n = read_edge_list_str("1 3\n", &one).unwrap();
/// assert_eq!(n.vertex_count(), 4); // 0 and 2 are isolated
/// ```
pub fn read_edge_list_str(text: &str, opts: &EdgeListOptions) -> Result<Network, ReadError> {
    let bytes = text.as_bytes();
    let mut tokens: Vec<(usize, usize)> = Vec::new(); // byte ranges of ids
    let mut weights: Vec<f64> = Vec::new();
    let mut line_starts: Vec<(u64, usize)> = Vec::new(); // (line, byte) of each edge
    let mut comma: Option<bool> = None;
    let mut has_weight = false;
    let mut extra_fields = 0usize;
    let mut header_skipped = false;
    let mut line_no = 0u64;
    let mut start = 0usize;
    while start < bytes.len() {
        line_no += 1;
        let end = memchr_nl(&bytes[start..]).map_or(bytes.len(), |i| start + i);
        let line = &text[start..end];
        let line_start = start;
        start = end + 1;
        let trimmed = line.trim();
        if trimmed.is_empty()
            || trimmed.starts_with('#')
            || trimmed.starts_with('%')
            || trimmed.starts_with("//")
        {
            continue;
        }
        let first = comma.is_none();
        let is_comma = *comma.get_or_insert_with(|| trimmed.contains(','));
        let off = line_start + (trimmed.as_ptr() as usize - line.as_ptr() as usize);
        let mut fields: [(usize, usize); 3] = [(0, 0); 3];
        let mut count = 0usize;
        for (a, b) in split_fields(trimmed, is_comma) {
            if count < 3 {
                fields[count] = (off + a, off + b);
            }
            count += 1;
        }
        let field = |i: usize| &text[fields[i].0..fields[i].1];
        if first && count >= 2 && is_header(field(0), field(1)) {
            header_skipped = true;
            continue;
        }
        if tokens.is_empty() {
            has_weight = count >= 3;
        }
        if count < 2 || field(0).is_empty() || field(1).is_empty() {
            return Err(ReadError::at_line(
                line_no,
                line_start,
                format!(
                    "expected two node ids{}, found {trimmed:?}",
                    if has_weight { " and a weight" } else { "" }
                ),
            ));
        }
        if has_weight {
            if count < 3 {
                return Err(ReadError::at_line(
                    line_no,
                    line_start,
                    "missing weight (the first edge line has a third field, so every line needs one)",
                ));
            }
            let w: f64 = field(2).parse().map_err(|_| {
                ReadError::at_line(
                    line_no,
                    fields[2].0,
                    format!("weight {:?} is not a number", field(2)),
                )
            })?;
            weights.push(w);
        }
        if count > if has_weight { 3 } else { 2 } {
            extra_fields += 1;
        }
        tokens.push(fields[0]);
        tokens.push(fields[1]);
        line_starts.push((line_no, line_start));
    }
    let tok = |i: usize| &text[tokens[i].0..tokens[i].1];
    let m = tokens.len() / 2;
    let numeric = |s: &str| {
        !s.is_empty() && s.bytes().all(|c| c.is_ascii_digit()) && (s == "0" || !s.starts_with('0'))
    };
    let mode = match opts.ids {
        IdMode::Auto if (0..tokens.len()).all(|i| numeric(tok(i))) => Mode::Numbers,
        IdMode::Auto | IdMode::Names => Mode::Names,
        IdMode::Index { base } => Mode::Index(base),
    };
    let mut edges: Vec<[u32; 2]> = Vec::with_capacity(m);
    let (n, ids) = match mode {
        Mode::Names => {
            let mut index: HashMap<&str, u32> = HashMap::new();
            let mut names: Vec<String> = Vec::new();
            let mut ends = [0u32; 2];
            for e in 0..m {
                for k in 0..2 {
                    let s = tok(2 * e + k);
                    ends[k] = *index.entry(s).or_insert_with(|| {
                        names.push(s.to_string());
                        (names.len() - 1) as u32
                    });
                }
                edges.push(ends);
            }
            (names.len(), Ids::Names(names))
        }
        Mode::Numbers => {
            let vals: Vec<u64> = (0..tokens.len())
                .map(|i| parse_u64(tok(i)).unwrap_or(u64::MAX))
                .collect();
            if let Some(i) = vals.iter().position(|&x| x == u64::MAX) {
                let (l, b) = line_starts[i / 2];
                return Err(ReadError::at_line(
                    l,
                    b,
                    format!("id {:?} is too large", tok(i)),
                ));
            }
            let max = vals.iter().copied().max().unwrap_or(0);
            let mut distinct: Vec<u64>;
            let rank: Box<dyn Fn(u64) -> u32>;
            if (max as usize) < 4 * vals.len() + 1024 {
                let mut table = vec![u32::MAX; max as usize + 1];
                for &x in &vals {
                    table[x as usize] = 0;
                }
                distinct = Vec::new();
                for (x, t) in table.iter_mut().enumerate() {
                    if *t == 0 {
                        *t = distinct.len() as u32;
                        distinct.push(x as u64);
                    }
                }
                rank = Box::new(move |x| table[x as usize]);
            } else {
                distinct = vals.clone();
                distinct.sort_unstable();
                distinct.dedup();
                let d = distinct.clone();
                rank = Box::new(move |x| d.binary_search(&x).expect("present") as u32);
            }
            for e in 0..m {
                edges.push([rank(vals[2 * e]), rank(vals[2 * e + 1])]);
            }
            let names = distinct.iter().map(|x| x.to_string()).collect::<Vec<_>>();
            (names.len(), Ids::Names(names))
        }
        Mode::Index(base) => {
            let mut max = 0u64;
            for i in 0..tokens.len() {
                let (l, b) = line_starts[i / 2];
                let x = parse_u64(tok(i)).ok_or_else(|| {
                    ReadError::at_line(
                        l,
                        b,
                        format!("id {:?} is not a non-negative integer (index ids)", tok(i)),
                    )
                })?;
                if x < base {
                    return Err(ReadError::at_line(
                        l,
                        b,
                        format!("id {x} is below the index base {base}"),
                    ));
                }
                let v = x - base;
                let limit = 16 * (m as u64) + (1 << 20);
                if v >= limit || v >= (u32::MAX - 1) as u64 {
                    return Err(ReadError::at_line(
                        l,
                        b,
                        format!("id {x} would make {} vertices for {m} edge lines; read the ids as names instead", v + 1),
                    ));
                }
                max = max.max(v + 1);
                if i % 2 == 1 {
                    let u = parse_u64(tok(i - 1)).expect("checked") - base;
                    edges.push([u as u32, v as u32]);
                }
            }
            (max as usize, Ids::Index { base })
        }
    };
    let mut net = Network::new(n, ids, edges, false).map_err(ReadError::new)?;
    if has_weight {
        net.edge_attrs.push(Attribute {
            id: "weight".to_string(),
            name: "weight".to_string(),
            ty: AttrType::Double,
            default: None,
            values: weights
                .into_iter()
                .map(|w| Some(AttrValue::Float(w)))
                .collect(),
        });
    }
    if header_skipped {
        net.notes
            .insert(0, "first line read as a header and skipped".to_string());
    }
    if extra_fields > 0 {
        net.notes
            .push(format!("{extra_fields} line(s) had extra fields, ignored"));
    }
    Ok(net)
}

enum Mode {
    Names,
    Numbers,
    Index(u64),
}

fn memchr_nl(b: &[u8]) -> Option<usize> {
    b.iter().position(|&c| c == b'\n')
}

fn parse_u64(s: &str) -> Option<u64> {
    s.parse().ok()
}

fn is_header(a: &str, b: &str) -> bool {
    const PAIRS: [(&str, &str); 7] = [
        ("source", "target"),
        ("from", "to"),
        ("u", "v"),
        ("node1", "node2"),
        ("src", "dst"),
        ("id1", "id2"),
        ("nodea", "nodeb"),
    ];
    let (a, b) = (
        a.trim_matches('"').to_ascii_lowercase(),
        b.trim_matches('"').to_ascii_lowercase(),
    );
    PAIRS.iter().any(|&(x, y)| a == x && b == y)
}

/// Byte ranges of the fields of a trimmed line (commas: each field trimmed;
/// whitespace: runs of spaces and tabs separate).
fn split_fields(line: &str, comma: bool) -> impl Iterator<Item = (usize, usize)> + '_ {
    let b = line.as_bytes();
    let mut i = 0usize;
    let mut done = false;
    std::iter::from_fn(move || {
        if done {
            return None;
        }
        if comma {
            let end = b[i..]
                .iter()
                .position(|&c| c == b',')
                .map_or(b.len(), |k| i + k);
            let (mut s, mut e) = (i, end);
            while s < e && b[s].is_ascii_whitespace() {
                s += 1;
            }
            while e > s && b[e - 1].is_ascii_whitespace() {
                e -= 1;
            }
            if end == b.len() {
                done = true;
            } else {
                i = end + 1;
            }
            Some((s, e))
        } else {
            while i < b.len() && b[i].is_ascii_whitespace() {
                i += 1;
            }
            if i >= b.len() {
                done = true;
                return None;
            }
            let s = i;
            while i < b.len() && !b[i].is_ascii_whitespace() {
                i += 1;
            }
            Some((s, i))
        }
    })
}
