//! Reading a network file of any supported format, chosen by extension
//! (content for unknown extensions).

use std::path::Path;

use crate::edgelist::{read_edge_list_str, EdgeListOptions};
use crate::error::ReadError;
use crate::graphml::read_graphml_bytes;
use crate::mtx::read_matrix_market_str;
use crate::network::Network;

/// A network file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// GraphML (`.graphml`, `.xml`).
    GraphMl,
    /// Matrix Market coordinate (`.mtx`, `.mm`).
    MatrixMarket,
    /// An edge list (anything else: `.edges`, `.txt`, `.csv`, `.tsv`, …).
    EdgeList,
}

impl Format {
    /// The format of `path` by its extension, else by its first bytes
    /// (`<` → GraphML, `%%MatrixMarket` → Matrix Market, else edge list).
    pub fn detect(path: &Path, head: &[u8]) -> Format {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase());
        match ext.as_deref() {
            Some("graphml") | Some("xml") => Format::GraphMl,
            Some("mtx") | Some("mm") => Format::MatrixMarket,
            _ => {
                let t = head.trim_ascii_start();
                if t.starts_with(b"<") {
                    Format::GraphMl
                } else if t.len() >= 14 && t[..14].eq_ignore_ascii_case(b"%%MatrixMarket") {
                    Format::MatrixMarket
                } else {
                    Format::EdgeList
                }
            }
        }
    }
}

/// Reads a GraphML file. Errors name the file.
///
/// # Errors
/// See [`read_graphml_bytes`]; an unreadable file is an error too.
pub fn read_graphml(path: &Path) -> Result<Network, ReadError> {
    let bytes = std::fs::read(path)
        .map_err(|e| ReadError::new(format!("cannot read: {e}")).in_file(path))?;
    read_graphml_bytes(&bytes).map_err(|e| e.in_file(path))
}

/// Reads a network file, its format by [`Format::detect`]; `edge_list`
/// applies to edge lists only. Errors name the file.
///
/// Cost: the file in memory once, then one pass (see each reader).
///
/// # Errors
/// The reader's [`ReadError`] with the file's name; a file that is not
/// valid UTF-8 (edge lists and Matrix Market) or cannot be read.
///
/// ```no_run
/// let n = bfg_network::read_network(std::path::Path::new("power.edges"), &Default::default()).unwrap();
/// println!("{} vertices", n.vertex_count());
/// ```
pub fn read_network(path: &Path, edge_list: &EdgeListOptions) -> Result<Network, ReadError> {
    let bytes = std::fs::read(path)
        .map_err(|e| ReadError::new(format!("cannot read: {e}")).in_file(path))?;
    let head = &bytes[..bytes.len().min(64)];
    let r = match Format::detect(path, head) {
        Format::GraphMl => read_graphml_bytes(&bytes),
        f => match std::str::from_utf8(&bytes) {
            Err(e) => Err(ReadError::at(
                &bytes,
                e.valid_up_to(),
                "not valid UTF-8 text",
            )),
            Ok(t) if f == Format::MatrixMarket => read_matrix_market_str(t),
            Ok(t) => read_edge_list_str(t, edge_list),
        },
    };
    r.map_err(|e| e.in_file(path))
}
