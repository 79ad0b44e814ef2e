//! Matrix Market coordinate files (docs/networks.md#matrix-market): the
//! adjacency matrix of a graph, 1-based, `pattern`, `integer` or `real`,
//! `general`, `symmetric`, `skew-symmetric` or `hermitian`.

use crate::error::ReadError;
use crate::network::{AttrType, AttrValue, Attribute, Ids, Network};

/// Reads a Matrix Market coordinate matrix from memory as a graph: entry
/// `(i, j)` is an edge between vertices `i - 1` and `j - 1` (ids `1..=n`,
/// written back as such). Values of `integer`/`real` matrices become the
/// edge attribute `weight`. Symmetric storage (one triangle) needs no
/// mirroring, since every edge is undirected anyway; a `general` matrix is
/// taken as undirected with a note. Diagonal entries are self-loops and
/// dropped (counted in the notes).
///
/// The size line's counts are checked, not trusted: the vertex count must
/// be at most 16 per entry plus 2^20 (a guard against a tiny file asking
/// for a huge allocation) and the entries are counted as they are read.
///
/// Cost: O(bytes + n + nnz).
///
/// # Errors
/// A missing or wrong banner, `array` or `complex` matrices, a non-square
/// matrix, a bad size line, an entry out of range or malformed, or a
/// different number of entries than the size line says — with line and byte.
///
/// ```
/// let t = "%%MatrixMarket matrix coordinate pattern symmetric\n% c\n3 3 2\n2 1\n3 2\n";
/// let n = bfg_network::read_matrix_market_str(t).unwrap();
/// assert_eq!((n.vertex_count(), n.graph().edge_count()), (3, 2));
/// assert_eq!(n.id(0), "1");
/// ```
pub fn read_matrix_market_str(text: &str) -> Result<Network, ReadError> {
    let mut byte = 0usize;
    let mut lines = text.split('\n').enumerate().map(move |(i, l)| {
        let at = byte;
        byte += l.len() + 1;
        (i as u64 + 1, at, l.trim_end_matches('\r'))
    });
    let (_, _, banner) = lines
        .next()
        .ok_or_else(|| ReadError::at_line(1, 0, "empty file"))?;
    let words: Vec<String> = banner
        .split_whitespace()
        .map(|w| w.to_ascii_lowercase())
        .collect();
    if words.first().map(String::as_str) != Some("%%matrixmarket") || words.len() < 5 {
        return Err(ReadError::at_line(
            1,
            0,
            format!("expected a banner like \"%%MatrixMarket matrix coordinate pattern symmetric\", found {banner:?}"),
        ));
    }
    if words[1] != "matrix" || words[2] != "coordinate" {
        return Err(ReadError::at_line(
            1,
            0,
            format!(
                "only \"matrix coordinate\" files are graphs; this one is \"{} {}\"",
                words[1], words[2]
            ),
        ));
    }
    let valued = match words[3].as_str() {
        "pattern" => false,
        "integer" | "real" => true,
        "complex" => {
            return Err(ReadError::at_line(
                1,
                0,
                "complex matrices are not supported",
            ))
        }
        o => {
            return Err(ReadError::at_line(
                1,
                0,
                format!("unknown field {o:?}: expected pattern, integer or real"),
            ))
        }
    };
    let symmetry = words[4].clone();
    if !matches!(
        symmetry.as_str(),
        "general" | "symmetric" | "skew-symmetric" | "hermitian"
    ) {
        return Err(ReadError::at_line(
            1,
            0,
            format!("unknown symmetry {symmetry:?}"),
        ));
    }
    // Size line (after comments).
    let (size_no, size_at, size) = loop {
        match lines.next() {
            None => return Err(ReadError::at(text.as_bytes(), text.len(), "no size line")),
            Some((_, _, l)) if l.trim().is_empty() || l.trim_start().starts_with('%') => continue,
            Some(x) => break x,
        }
    };
    let nums: Vec<Option<u64>> = size.split_whitespace().map(|w| w.parse().ok()).collect();
    let [Some(rows), Some(cols), Some(nnz)] = nums[..] else {
        return Err(ReadError::at_line(
            size_no,
            size_at,
            format!("expected the size line \"rows cols entries\", found {size:?}"),
        ));
    };
    if rows != cols {
        return Err(ReadError::at_line(
            size_no,
            size_at,
            format!("the matrix is {rows} x {cols}: a graph's adjacency matrix is square"),
        ));
    }
    if rows > 16 * nnz + (1 << 20) || rows >= (u32::MAX - 1) as u64 {
        return Err(ReadError::at_line(
            size_no,
            size_at,
            format!("{rows} vertices for {nnz} entries: refused (at most 16 per entry plus 2^20)"),
        ));
    }
    let n = rows as usize;
    let cap = (nnz as usize).min(text.len() / 4 + 1);
    let mut edges: Vec<[u32; 2]> = Vec::with_capacity(cap);
    let mut weights: Vec<f64> = Vec::with_capacity(if valued { cap } else { 0 });
    let mut last = (size_no, size_at);
    for (no, at, l) in lines {
        let t = l.trim();
        if t.is_empty() || t.starts_with('%') {
            continue;
        }
        last = (no, at);
        let mut f = t.split_whitespace();
        let mut idx = [0u32; 2];
        for k in 0..2 {
            let w = f.next().ok_or_else(|| {
                ReadError::at_line(
                    no,
                    at,
                    format!(
                        "expected \"row col{}\", found {t:?}",
                        if valued { " value" } else { "" }
                    ),
                )
            })?;
            let x: u64 = w.parse().map_err(|_| {
                ReadError::at_line(no, at, format!("index {w:?} is not a positive integer"))
            })?;
            if x == 0 || x > rows {
                return Err(ReadError::at_line(
                    no,
                    at,
                    format!("index {x} is outside 1..={rows}"),
                ));
            }
            idx[k] = (x - 1) as u32;
        }
        if valued {
            let w = f
                .next()
                .ok_or_else(|| ReadError::at_line(no, at, "missing value"))?;
            let x: f64 = w
                .parse()
                .map_err(|_| ReadError::at_line(no, at, format!("value {w:?} is not a number")))?;
            weights.push(x);
        }
        edges.push(idx);
        if edges.len() as u64 > nnz {
            return Err(ReadError::at_line(
                no,
                at,
                format!("more entries than the {nnz} of the size line"),
            ));
        }
    }
    if (edges.len() as u64) < nnz {
        return Err(ReadError::at_line(
            last.0,
            last.1,
            format!(
                "the size line says {nnz} entries, the file has {}",
                edges.len()
            ),
        ));
    }
    let mut net = Network::new(n, Ids::Index { base: 1 }, edges, false).map_err(ReadError::new)?;
    if symmetry == "general" {
        net.notes
            .push("general (unsymmetric) matrix: entries taken as undirected edges".to_string());
    }
    if valued {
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
    Ok(net)
}
