//! The triangle-mesh type.

use bfg::{Csr, Geometry, Graph};

/// A triangle mesh: `f64` positions and `u32` corner indices.
///
/// Any triangle soup is accepted; [`crate::report::MeshReport`] says what it is
/// (components, boundary and non-manifold edges, genus…).
/// Readers guarantee every index is `< positions.len()` and every coordinate
/// is finite; code that builds a `TriMesh` by hand should keep to that too
/// ([`TriMesh::new`] checks it).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Triangles as corner indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
}

impl TriMesh {
    /// A mesh from positions and triangles, checking that every index is in
    /// range and every coordinate finite.
    ///
    /// # Errors
    /// A message naming the first bad triangle or vertex.
    ///
    /// ```
    /// let m = bfg_mesh::TriMesh::new(
    ///     vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
    ///     vec![[0, 1, 2]],
    /// ).unwrap();
    /// assert_eq!(m.vertex_count(), 3);
    /// assert!(bfg_mesh::TriMesh::new(vec![[0.0; 3]], vec![[0, 1, 2]]).is_err());
    /// ```
    pub fn new(positions: Vec<[f64; 3]>, triangles: Vec<[u32; 3]>) -> Result<TriMesh, String> {
        if let Some(v) = positions
            .iter()
            .position(|p| p.iter().any(|c| !c.is_finite()))
        {
            return Err(format!("vertex {v} has a non-finite coordinate"));
        }
        let n = positions.len();
        if let Some(f) = triangles
            .iter()
            .position(|t| t.iter().any(|&i| i as usize >= n))
        {
            return Err(format!(
                "triangle {f} has a corner index out of range (the mesh has {n} vertices)"
            ));
        }
        Ok(TriMesh {
            positions,
            triangles,
        })
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// Number of triangles.
    pub fn face_count(&self) -> usize {
        self.triangles.len()
    }

    /// The mesh graph of SPEC §1.2: mesh vertices, joined by the sides of the
    /// triangles. Cost O(V + F).
    ///
    /// ```
    /// let m = bfg_mesh::shapes::tetrahedron();
    /// let g = m.graph();
    /// assert_eq!(g.edge_count(), 6);
    /// ```
    pub fn graph(&self) -> Csr {
        let n = self.positions.len();
        let edges = self.triangles.iter().flat_map(|t| {
            let [a, b, c] = t.map(|i| i as usize);
            [(a, b), (b, c), (c, a)]
        });
        Csr::from_edges(n, edges).expect("TriMesh indices are in range")
    }

    /// Centroid (unweighted mean of the three corners) of every face.
    pub fn face_centroids(&self) -> Vec<[f64; 3]> {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| self.positions[i as usize]);
                [0, 1, 2].map(|k| (a[k] + b[k] + c[k]) / 3.0)
            })
            .collect()
    }

    /// Area of every face.
    pub fn face_areas(&self) -> Vec<f64> {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| self.positions[i as usize]);
                let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
                let x = [
                    u[1] * v[2] - u[2] * v[1],
                    u[2] * v[0] - u[0] * v[2],
                    u[0] * v[1] - u[1] * v[0],
                ];
                0.5 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
            })
            .collect()
    }

    /// Axis-aligned bounding box `(min, max)`; `None` for a mesh without
    /// vertices.
    pub fn bounding_box(&self) -> Option<([f64; 3], [f64; 3])> {
        let first = *self.positions.first()?;
        let mut lo = first;
        let mut hi = first;
        for p in &self.positions {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        Some((lo, hi))
    }

    /// Length of the bounding-box diagonal (0 for an empty mesh).
    pub fn bounding_box_diagonal(&self) -> f64 {
        match self.bounding_box() {
            Some((lo, hi)) => {
                ((hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2) + (hi[2] - lo[2]).powi(2)).sqrt()
            }
            None => 0.0,
        }
    }
}

impl Geometry for TriMesh {
    fn position(&self, v: usize) -> [f64; 3] {
        self.positions[v]
    }
}

/// The mesh as a graph, without building a CSR (neighbours are recomputed on
/// each call, so algorithms convert it to a [`Csr`] first; prefer
/// [`TriMesh::graph`]).
impl Graph for TriMesh {
    fn vertex_count(&self) -> usize {
        self.positions.len()
    }
    fn neighbors(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
        // O(F) per call: only for generic use; algorithms convert to CSR once.
        self.triangles.iter().flat_map(move |t| {
            let t = t.map(|i| i as usize);
            let at = t.iter().position(|&x| x == v);
            let out: [Option<usize>; 2] = match at {
                Some(k) => [Some(t[(k + 1) % 3]), Some(t[(k + 2) % 3])],
                None => [None, None],
            };
            out.into_iter().flatten()
        })
    }
}
