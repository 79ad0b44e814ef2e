//! The triangle-mesh type.

use bfg::vec3::{cross, norm, sub};
use bfg::{Csr, Geometry, Graph};

use crate::{MeshError, MeshErrorKind};

/// A triangle mesh: `f64` positions and `u32` corner indices.
///
/// Any triangle soup is accepted; [`crate::report::MeshReport`] says what it is
/// (components, boundary and non-manifold edges, genus…). What every
/// `TriMesh` guarantees — checked by [`TriMesh::new`], kept by the readers,
/// [`crate::read::weld`] and the [`crate::shapes`] — is that every corner
/// index is `< vertex_count()`, every coordinate is finite, and there are at
/// most [`TriMesh::MAX_VERTICES`] vertices and [`TriMesh::MAX_FACES`]
/// triangles. So nothing that takes a `TriMesh` panics on its indices. The
/// fields are private to keep it so: read them with [`TriMesh::positions`]
/// and [`TriMesh::triangles`]; to change a mesh, take it apart with
/// [`TriMesh::into_parts`] and build it again with [`TriMesh::new`].
///
/// ```
/// use bfg_mesh::TriMesh;
/// let m = bfg_mesh::shapes::tetrahedron();
/// // Flip every face: take the mesh apart and build it again.
/// let (positions, mut triangles) = m.into_parts();
/// for t in &mut triangles {
///     t.swap(1, 2);
/// }
/// let flipped = TriMesh::new(positions, triangles).unwrap();
/// assert_eq!(flipped.triangles()[0], [0, 2, 1]);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions, all finite.
    positions: Vec<[f64; 3]>,
    /// Triangles as corner indices into `positions`, all in range.
    triangles: Vec<[u32; 3]>,
}

impl TriMesh {
    /// The most vertices a mesh may have: `u32::MAX - 1`, so that every
    /// vertex id fits in a `u32` and `u32::MAX` stays free as
    /// [`bfg::NONE`] in the graphs built from the mesh.
    pub const MAX_VERTICES: usize = u32::MAX as usize - 1;

    /// The most triangles a mesh may have: `u32::MAX / 3` (about 1.4·10⁹),
    /// so that face ids (the vertices of the [`crate::dual_graph`]) and
    /// corner ids `3 f + k` (used by [`crate::report()`]) fit in a `u32`.
    pub const MAX_FACES: usize = (u32::MAX / 3) as usize;

    /// A mesh from positions and triangles, checking that every coordinate
    /// is finite, every index is in range and the counts are at most
    /// [`TriMesh::MAX_VERTICES`] and [`TriMesh::MAX_FACES`]. Cost O(V + F).
    ///
    /// # Errors
    /// A [`MeshError`] without a path or location naming the first bad
    /// vertex ([`MeshErrorKind::NonFiniteCoordinate`]) or triangle
    /// ([`MeshErrorKind::IndexOutOfRange`]), or the count that is too large
    /// ([`MeshErrorKind::TooLarge`]).
    ///
    /// ```
    /// use bfg_mesh::{MeshErrorKind, TriMesh};
    /// let m = TriMesh::new(
    ///     vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
    ///     vec![[0, 1, 2]],
    /// ).unwrap();
    /// assert_eq!(m.vertex_count(), 3);
    /// let err = TriMesh::new(vec![[0.0; 3]], vec![[0, 1, 2]]).unwrap_err();
    /// assert_eq!(err.kind(), MeshErrorKind::IndexOutOfRange);
    /// let err = TriMesh::new(vec![[f64::NAN, 0.0, 0.0]], vec![]).unwrap_err();
    /// assert_eq!(err.to_string(), "vertex 0 has a non-finite coordinate");
    /// ```
    pub fn new(positions: Vec<[f64; 3]>, triangles: Vec<[u32; 3]>) -> Result<TriMesh, MeshError> {
        check(&positions, &triangles)?;
        Ok(TriMesh {
            positions,
            triangles,
        })
    }

    /// A mesh from parts the caller built valid (the readers check as they
    /// read, the shapes and [`crate::read::weld`] are valid by construction).
    /// The invariants are checked in debug builds only.
    pub(crate) fn from_parts_unchecked(
        positions: Vec<[f64; 3]>,
        triangles: Vec<[u32; 3]>,
    ) -> TriMesh {
        debug_assert!(
            check(&positions, &triangles).is_ok(),
            "{:?}",
            check(&positions, &triangles)
        );
        TriMesh {
            positions,
            triangles,
        }
    }

    /// The vertex positions, all finite; vertex `v` is at `positions()[v]`.
    pub fn positions(&self) -> &[[f64; 3]] {
        &self.positions
    }

    /// The triangles as corner indices into [`TriMesh::positions`], all in
    /// range.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The positions and triangles, for changing them and building a new
    /// mesh with [`TriMesh::new`]. O(1): the vectors are moved out.
    ///
    /// ```
    /// let (positions, triangles) = bfg_mesh::shapes::tetrahedron().into_parts();
    /// assert_eq!((positions.len(), triangles.len()), (4, 4));
    /// ```
    pub fn into_parts(self) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
        (self.positions, self.triangles)
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// Number of triangles.
    pub fn face_count(&self) -> usize {
        self.triangles.len()
    }

    /// The mesh graph (docs/segmentation.md#mesh-graph): mesh vertices, joined by the sides of the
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
        Csr::from_edges(n, edges).expect("TriMesh invariant: indices in range, n < u32::MAX")
    }

    /// Centroid (unweighted mean of the three corners) of every face, in
    /// face order. O(F).
    pub fn face_centroids(&self) -> Vec<[f64; 3]> {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| self.positions[i as usize]);
                [0, 1, 2].map(|k| (a[k] + b[k] + c[k]) / 3.0)
            })
            .collect()
    }

    /// Area of every face, in face order (0 for a degenerate face). O(F).
    pub fn face_areas(&self) -> Vec<f64> {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| self.positions[i as usize]);
                0.5 * norm(cross(sub(b, a), sub(c, a)))
            })
            .collect()
    }

    /// Axis-aligned bounding box `(min, max)` of all vertices, isolated ones
    /// included; `None` for a mesh without vertices. O(V).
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

    /// Length of the bounding-box diagonal (0 for an empty mesh). O(V).
    pub fn bounding_box_diagonal(&self) -> f64 {
        match self.bounding_box() {
            Some((lo, hi)) => {
                ((hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2) + (hi[2] - lo[2]).powi(2)).sqrt()
            }
            None => 0.0,
        }
    }
}

/// Checks the [`TriMesh`] invariants: counts within the limits, finite
/// coordinates, indices in range. O(V + F).
fn check(positions: &[[f64; 3]], triangles: &[[u32; 3]]) -> Result<(), MeshError> {
    let err = |kind, msg: String| Err(MeshError::new(kind, None, msg));
    if positions.len() > TriMesh::MAX_VERTICES {
        return err(
            MeshErrorKind::TooLarge,
            format!(
                "{} vertices: at most {} are supported",
                positions.len(),
                TriMesh::MAX_VERTICES
            ),
        );
    }
    if triangles.len() > TriMesh::MAX_FACES {
        return err(
            MeshErrorKind::TooLarge,
            format!(
                "{} triangles: at most {} are supported",
                triangles.len(),
                TriMesh::MAX_FACES
            ),
        );
    }
    if let Some(v) = positions
        .iter()
        .position(|p| p.iter().any(|c| !c.is_finite()))
    {
        return err(
            MeshErrorKind::NonFiniteCoordinate,
            format!("vertex {v} has a non-finite coordinate"),
        );
    }
    let n = positions.len();
    if let Some(f) = triangles
        .iter()
        .position(|t| t.iter().any(|&i| i as usize >= n))
    {
        return err(
            MeshErrorKind::IndexOutOfRange,
            format!("triangle {f} has a corner index out of range (the mesh has {n} vertices)"),
        );
    }
    Ok(())
}

/// The vertex positions. `position(v)` panics when `v >= vertex_count()`,
/// as slice indexing does.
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
