//! stl reader (in progress)
use crate::{MeshError, TriMesh};
/// tmp
pub fn read_stl(_r: impl std::io::BufRead, _p: &std::path::Path) -> Result<TriMesh, MeshError> {
    todo!()
}
