//! GraphML (docs/networks.md#graphml): a reader and a writer on quick-xml.

mod read;
mod write;

pub use read::read_graphml_bytes;
pub use write::write_graphml;
