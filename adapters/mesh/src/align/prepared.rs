//! Everything computed once per mesh (docs/alignment.md#prepared-data).

use bfg::{auto_bfg, topo_bfg, Skeleton};

use super::error::AlignError;
use super::features::{feature_set, FeatureSet};
use super::surface::Surface;
use super::types::{AlignOptions, Feature, Method, SkeletonShape};
use crate::TriMesh;

/// The per-mesh data an alignment reads: the distilled BFG's skeleton, its
/// features and their Eq. 7.4 distances, surface samples with face normals
/// and their k-d tree, the surface centroid and principal axes, and the
/// bounding-box diagonal. Build it once per mesh and align any number of
/// pairs from it; it is immutable, so `&Prepared` can be shared across
/// threads.
#[derive(Clone, Debug)]
pub struct Prepared {
    pub(crate) skeleton: Skeleton,
    pub(crate) features: FeatureSet,
    pub(crate) surface: Surface,
    pub(crate) diagonal: f64,
    pub(crate) vertex_count: usize,
}

impl Prepared {
    /// Analyses `mesh` (AutoBFG or TopoBFG by [`AlignOptions::method`],
    /// distilled; the skeleton by [`AlignOptions::skeleton`]), takes its
    /// features (caps and junctions of the skeleton component holding the
    /// most vertices; a middle pipe node on a path or cycle; none for a
    /// single node), their pairwise Eq. 7.4 distances (one Dijkstra per
    /// feature), [`AlignOptions::samples`] area-weighted surface samples
    /// and their k-d tree.
    ///
    /// Cost: the analysis (O(V + F) plus the two traversals) +
    /// O(n_f (F_s + E_s) log F_s) for the distances (n_f features,
    /// F_s skeleton nodes) + O(F + s log s) for s samples.
    ///
    /// # Errors
    /// [`AlignError::EmptyMesh`] without vertices, [`AlignError::NoFaces`]
    /// without triangles, [`AlignError::ZeroArea`] when all faces are
    /// degenerate, [`AlignError::InvalidOptions`] for options out of range.
    /// (A [`TriMesh`] has finite coordinates by construction.)
    ///
    /// ```
    /// use bfg_mesh::align::{AlignOptions, FeatureKind, Prepared};
    /// let mesh = bfg_mesh::shapes::figure(4_000);
    /// let p = Prepared::new(&mesh, &AlignOptions::default()).unwrap();
    /// let caps = p.features().iter().filter(|f| f.kind == FeatureKind::Cap).count();
    /// assert_eq!(caps, 5); // head, arms, legs
    /// assert!(p.diagonal() > 0.0);
    /// let empty = bfg_mesh::TriMesh::default();
    /// assert!(Prepared::new(&empty, &AlignOptions::default()).is_err());
    /// ```
    pub fn new(mesh: &TriMesh, opts: &AlignOptions) -> Result<Prepared, AlignError> {
        opts.validate()?;
        if mesh.vertex_count() == 0 {
            return Err(AlignError::EmptyMesh);
        }
        if mesh.face_count() == 0 {
            return Err(AlignError::NoFaces);
        }
        let surface = Surface::new(mesh, opts.samples).ok_or(AlignError::ZeroArea)?;
        let graph = mesh.graph();
        let analysis = match opts.method {
            Method::Auto => auto_bfg(&graph, mesh.positions(), &opts.seeding),
            Method::Topo(seed) => topo_bfg(&graph, seed, &opts.seeding),
        };
        let bfg = &analysis.bfg;
        let skeleton = Skeleton::new(bfg, mesh.positions(), &opts.skeleton);
        let weights: Vec<usize> = (0..bfg.front_count()).map(|f| bfg.vert_len(f)).collect();
        let features = feature_set(&skeleton, &weights, surface.centroid);
        Ok(Prepared {
            skeleton,
            features,
            surface,
            diagonal: mesh.bounding_box_diagonal(),
            vertex_count: mesh.vertex_count(),
        })
    }

    /// The feature points, by skeleton node id; the indices of
    /// [`crate::align::Alignment::correspondences`] point into this. O(1).
    pub fn features(&self) -> &[Feature] {
        &self.features.features
    }

    /// Eq. 7.4 distance between features `i` and `j`.
    ///
    /// # Panics
    /// When `i` or `j` is not below `features().len()`.
    pub fn feature_distance(&self, i: usize, j: usize) -> f64 {
        self.features.dist[i * self.features.features.len() + j]
    }

    /// Whether the skeleton was branched, a path, a cycle or a single node. O(1).
    pub fn skeleton_shape(&self) -> SkeletonShape {
        self.features.shape
    }

    /// The skeleton of the distilled BFG. O(1).
    pub fn skeleton(&self) -> &Skeleton {
        &self.skeleton
    }

    /// The bounding-box diagonal of the mesh (the unit of the errors). O(1).
    pub fn diagonal(&self) -> f64 {
        self.diagonal
    }

    /// The surface samples (area-weighted, deterministic). O(1).
    pub fn samples(&self) -> &[[f64; 3]] {
        &self.surface.points
    }

    /// The unit normal of the face each sample lies on. O(1).
    pub fn sample_normals(&self) -> &[[f64; 3]] {
        &self.surface.normals
    }

    /// The area-weighted centroid of the surface. O(1).
    pub fn centroid(&self) -> [f64; 3] {
        self.surface.centroid
    }

    /// Principal axes of the surface as rows (unit, by decreasing
    /// variance, right-handed). O(1).
    pub fn principal_axes(&self) -> [[f64; 3]; 3] {
        self.surface.axes
    }

    /// Total surface area of the mesh. O(1).
    pub fn area(&self) -> f64 {
        self.surface.area
    }

    /// Number of mesh vertices. O(1).
    pub fn vertex_count(&self) -> usize {
        self.vertex_count
    }
}
