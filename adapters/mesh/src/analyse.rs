//! The whole pipeline on one mesh: graph (primal or dual) → AutoBFG/TopoBFG →
//! segmentation → skeleton, with the options the command line exposes.

use std::borrow::Cow;
use std::time::Instant;

use bfg::{
    auto_bfg, segment_with_geometry, topo_bfg, Analysis, Csr, SeedOptions, SegmentMethod,
    Segmentation, Skeleton, SkeletonOptions,
};

use crate::dual::{dual_graph, DualKind};
use crate::TriMesh;

/// How the primer seed is chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// AutoBFG: the vertex nearest the centroid (rigid-invariant).
    Auto,
    /// TopoBFG: a SplitMix64 draw with this seed (no geometry).
    Topo(u64),
}

impl Method {
    /// `auto` or `topo`.
    pub fn name(self) -> &'static str {
        match self {
            Method::Auto => "auto",
            Method::Topo(_) => "topo",
        }
    }
}

/// What is segmented: the mesh vertices, or its faces through a dual graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Domain {
    /// The mesh graph (docs/segmentation.md#mesh-graph); labels are per vertex.
    Vertices,
    /// A dual graph (docs/segmentation.md#dual-graphs); labels are per face.
    Faces(DualKind),
}

/// Options of [`analyse`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnalyseOptions {
    /// AutoBFG or TopoBFG.
    pub method: Method,
    /// Vertices or faces.
    pub domain: Domain,
    /// Tip rule.
    pub seeding: SeedOptions,
    /// Segmentation method: literal, junctions absorbed, or refined.
    pub segment: SegmentMethod,
    /// Skeleton placement and smoothing.
    pub skeleton: SkeletonOptions,
    /// On the vertex domain, add a skeleton node for every loop the BFG
    /// misses as parallel half-level curves ([`crate::bands::loop_bridges`],
    /// docs/algorithms.md#loops-and-genus); default `true`, `false` in
    /// [`AnalyseOptions::literal`]. Never changes the BFG or the
    /// segmentation; ignored on a dual graph.
    pub loop_bridges: bool,
}

/// The defaults are the settings that measured best on the Princeton
/// benchmark: AutoBFG with core tips and the refined segmentation
/// ([`SegmentMethod::refined`], whose windows since decision D34 stretch
/// with the mesh resolution) on the mesh vertices, whose
/// [`MeshAnalysis::face_labels`] (majority of the corners) were also the
/// best face segmentation, ahead of every dual graph.
/// [`AnalyseOptions::literal`] is the dissertation's algorithm.
impl Default for AnalyseOptions {
    fn default() -> Self {
        AnalyseOptions {
            method: Method::Auto,
            domain: Domain::Vertices,
            seeding: SeedOptions::default(),
            segment: SegmentMethod::refined(),
            skeleton: SkeletonOptions::default(),
            loop_bridges: true,
        }
    }
}

impl AnalyseOptions {
    /// The dissertation's algorithm, literally: AutoBFG, core tips, literal
    /// segmentation (docs/segmentation.md#literal-segmentation), on the mesh vertices,
    /// and a skeleton without loop bridges.
    pub fn literal() -> AnalyseOptions {
        AnalyseOptions {
            segment: SegmentMethod::Literal,
            loop_bridges: false,
            ..AnalyseOptions::default()
        }
    }
}

/// Everything [`analyse`] computes.
#[derive(Clone, Debug)]
pub struct MeshAnalysis {
    /// The final distilled BFG and how it was reached.
    pub analysis: Analysis,
    /// Labels of the graph's vertices: mesh vertices, or faces for a dual.
    pub segmentation: Segmentation,
    /// The skeleton, embedded by vertex positions or face centroids.
    pub skeleton: Skeleton,
    /// Wall-clock seconds of the analysis (graph building included, reading
    /// excluded).
    pub seconds: f64,
}

impl MeshAnalysis {
    /// Per-face labels: the segmentation itself for a face domain, else the
    /// majority of each face's corners (ties: smallest label).
    pub fn face_labels(&self, mesh: &TriMesh, domain: Domain) -> Vec<u32> {
        match domain {
            Domain::Faces(_) => self.segmentation.labels.clone(),
            Domain::Vertices => {
                crate::write::face_labels_from_vertex_labels(mesh, &self.segmentation.labels)
            }
        }
    }
}

/// The graph an analysis runs on, with its positions (the mesh's own, not
/// copied, for the vertex domain; face centroids for a dual).
pub fn domain_graph(mesh: &TriMesh, domain: Domain) -> (Csr, Cow<'_, [[f64; 3]]>) {
    match domain {
        Domain::Vertices => (mesh.graph(), Cow::Borrowed(mesh.positions())),
        Domain::Faces(kind) => (dual_graph(mesh, kind), Cow::Owned(mesh.face_centroids())),
    }
}

/// Runs the pipeline on `mesh`.
///
/// Cost: O(V + F) plus the two traversals (docs/algorithms.md#automatic-seeding).
///
/// ```
/// use bfg_mesh::analyse::{analyse, AnalyseOptions};
/// let mesh = bfg_mesh::shapes::tetrahedron();
/// let a = analyse(&mesh, &AnalyseOptions::default());
/// assert_eq!(a.segmentation.labels.len(), 4);
/// assert_eq!(a.skeleton.loops(), 0);
/// ```
pub fn analyse(mesh: &TriMesh, opts: &AnalyseOptions) -> MeshAnalysis {
    let start = Instant::now();
    let (graph, positions) = domain_graph(mesh, opts.domain);
    let analysis = match opts.method {
        Method::Auto => auto_bfg(&graph, &*positions, &opts.seeding),
        Method::Topo(seed) => topo_bfg(&graph, seed, &opts.seeding),
    };
    let segmentation = segment_with_geometry(&graph, &analysis.bfg, &*positions, &opts.segment);
    let mut skeleton = Skeleton::new(&analysis.bfg, &*positions, &opts.skeleton);
    if opts.loop_bridges && opts.domain == Domain::Vertices {
        skeleton = skeleton.with_bridges(&crate::bands::loop_bridges(mesh, &analysis.bfg));
    }
    MeshAnalysis {
        analysis,
        segmentation,
        skeleton,
        seconds: start.elapsed().as_secs_f64(),
    }
}
