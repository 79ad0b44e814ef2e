//! obj reader (in progress)
use crate::{MeshError, TriMesh};
/// tmp
pub fn read_obj(_r: impl std::io::BufRead, _p: &std::path::Path) -> Result<TriMesh, MeshError> {
    todo!()
}
