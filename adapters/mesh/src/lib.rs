//! Triangle meshes for [`bfg`]: the [`TriMesh`] type, readers for OFF, OBJ,
//! PLY and STL, the mesh report, the dual graphs used for face segmentation,
//! writers for segmented meshes and skeletons, built-in example shapes and the
//! segmentation metrics of the Princeton benchmark.
#![deny(missing_docs)]

pub mod analyse;
pub mod dual;
mod error;
pub mod eval;
mod mesh;
pub mod read;
pub mod render;
pub mod report;
pub mod shapes;
pub mod write;

pub use dual::{dual_graph, DualKind};
pub use error::{Location, MeshError};
pub use mesh::TriMesh;
pub use read::{read_mesh, ReadOptions};
pub use report::{report, MeshReport};
