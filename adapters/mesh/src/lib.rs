//! Triangle meshes for [`bfg`]: the [`TriMesh`] type, readers for OFF, OBJ,
//! PLY and STL, the mesh report, the dual graphs used for face segmentation,
//! writers for segmented meshes and skeletons, built-in example shapes and the
//! analysis pipeline ([`analyse`]). Pictures are drawn by the `bfg-render`
//! crate and the benchmarks live in `bfg-eval`, so reading meshes needs
//! neither a PNG encoder nor the benchmark code.
#![deny(missing_docs)]

#[cfg(feature = "align")]
pub mod align;
pub mod analyse;
pub mod bands;
pub mod dual;
mod error;
mod mesh;
pub mod read;
pub mod report;
pub mod resample;
pub mod shapes;
pub mod snap;
pub mod write;

pub use dual::{dual_graph, DualKind};
pub use error::{Location, MeshError, MeshErrorKind};
pub use mesh::TriMesh;
pub use read::{read_mesh, ReadOptions};
pub use report::{report, MeshReport};
