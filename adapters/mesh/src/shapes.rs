//! Built-in example meshes.
use crate::TriMesh;

/// A regular tetrahedron (4 vertices, 4 faces), the smallest closed mesh.
pub fn tetrahedron() -> TriMesh {
    TriMesh {
        positions: vec![
            [1.0, 1.0, 1.0],
            [1.0, -1.0, -1.0],
            [-1.0, 1.0, -1.0],
            [-1.0, -1.0, 1.0],
        ],
        triangles: vec![[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]],
    }
}
