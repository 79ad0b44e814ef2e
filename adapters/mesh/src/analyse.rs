//! The whole pipeline on one mesh: graph (primal or dual) → AutoBFG/TopoBFG →
//! segmentation → skeleton, with the options the command line exposes.

use std::borrow::Cow;
use std::time::Instant;

use bfg::{
    auto_bfg, segment_with_geometry, topo_bfg, Analysis, Csr, LevelRule, SeedOptions,
    SegmentMethod, Segmentation, Skeleton, SkeletonOptions,
};

use crate::dual::{dual_graph, DualKind};
use crate::snap::SnapOptions;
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
    /// Boundary snapping of the face labels ([`crate::snap`],
    /// docs/segmentation.md#boundary-snapping): `Some` re-cuts every
    /// boundary between two segments along nearby concave creases in
    /// [`MeshAnalysis::face_labels`]. The vertex or face segmentation
    /// itself is never changed. `None` in [`AnalyseOptions::literal`].
    pub snap: Option<SnapOptions>,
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
            seeding: SeedOptions::refined(),
            segment: SegmentMethod::refined(),
            skeleton: SkeletonOptions::default(),
            loop_bridges: true,
            snap: DEFAULT_SNAP,
        }
    }
}

/// The default of [`AnalyseOptions::snap`]: the boundary snap with
/// [`SnapOptions::DEFAULT`] (decision D95,
/// docs/segmentation.md#snapping-by-default-d95). With the share limit
/// (D94) it lowers the benchmark's 1 − RI from 0.256 to 0.236 and keeps
/// the 4× difference at 0.050; before it, snapping raised that to 0.067
/// and was an option (D67). `--no-snap` (`snap: None`) keeps the
/// segmentation's own boundaries.
pub const DEFAULT_SNAP: Option<SnapOptions> = Some(SnapOptions::DEFAULT);

impl AnalyseOptions {
    /// The dissertation's algorithm, literally: AutoBFG, core tips, literal
    /// segmentation (docs/segmentation.md#literal-segmentation), on the mesh vertices,
    /// and a skeleton without loop bridges.
    pub fn literal() -> AnalyseOptions {
        AnalyseOptions {
            seeding: SeedOptions::default(),
            segment: SegmentMethod::Literal,
            loop_bridges: false,
            snap: None,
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
    /// The skeleton, embedded by vertex positions or face centroids. Always
    /// of a BFG on BFS levels: with [`LevelRule::Geodesic`] seeding it is
    /// the skeleton of a second, hop-level AutoBFG with the same options
    /// (decision D92), so its fronts are not `analysis.bfg`'s.
    pub skeleton: Skeleton,
    /// Wall-clock seconds of the analysis (graph building included, reading
    /// excluded).
    pub seconds: f64,
    /// The boundary snap [`MeshAnalysis::face_labels`] applies
    /// ([`AnalyseOptions::snap`]).
    pub snap: Option<SnapOptions>,
}

impl MeshAnalysis {
    /// Per-face labels: the segmentation itself for a face domain, else the
    /// majority of each face's corners (ties: smallest label); then, when
    /// [`MeshAnalysis::snap`] is set, the boundaries snapped to nearby
    /// concave creases ([`crate::snap::snap_boundaries`]). Cost O(F), plus
    /// the snap's when set.
    pub fn face_labels(&self, mesh: &TriMesh, domain: Domain) -> Vec<u32> {
        let labels = match domain {
            Domain::Faces(_) => self.segmentation.labels.clone(),
            Domain::Vertices => {
                crate::write::face_labels_from_vertex_labels(mesh, &self.segmentation.labels)
            }
        };
        match &self.snap {
            Some(o) if labels.len() == mesh.face_count() => {
                crate::snap::snap_boundaries(mesh, &labels, o)
            }
            _ => labels,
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

/// Whether the BFG can have lost a loop, so that the face bands
/// (`bands::loop_bridges`, O(F log F): most of the analysis' time on a
/// genus-0 mesh) are worth reading. On a closed mesh (every edge in two
/// faces: `2E = 3F`) with `C` components and Euler characteristic
/// `χ = V − E + F`, the total genus is `(2C − χ) / 2`, and the BFG's loops
/// plus the lost ones add up to it (docs/algorithms.md#loops-and-genus); when
/// the skeleton already has that many loops nothing is lost and the bands
/// would find no bridge. Any other mesh (open, non-manifold) is always read.
/// O(1).
fn may_have_lost_loops(mesh: &TriMesh, graph: &Csr, skeleton: &Skeleton) -> bool {
    let (v, e, f) = (
        mesh.vertex_count() as i128,
        graph.edge_count() as i128,
        mesh.face_count() as i128,
    );
    if 2 * e != 3 * f {
        return true;
    }
    let twice_genus = 2 * skeleton.component_count() as i128 - (v - e + f);
    (2 * skeleton.loops() as i128) < twice_genus
}

/// Runs the pipeline on `mesh`.
///
/// Cost: O(V + F) plus the two traversals (docs/algorithms.md#automatic-seeding);
/// with [`LevelRule::Geodesic`] seeding (AutoBFG) a second, hop-level
/// AutoBFG for the skeleton (decision D92).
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
    // The skeleton always runs on BFS levels (D92): on geodesic levels the
    // bands are too wide for it (handles thinner than a band are lost,
    // chords through ten band centroids leave bent limbs), so it is built
    // from the hop-level AutoBFG of the same options instead.
    let hop_bfg = match (opts.method, opts.seeding.levels) {
        (Method::Auto, LevelRule::Geodesic(_)) => {
            let hops = SeedOptions {
                levels: LevelRule::Hops,
                ..opts.seeding
            };
            Some(auto_bfg(&graph, &*positions, &hops).bfg)
        }
        _ => None,
    };
    let skeleton_bfg = hop_bfg.as_ref().unwrap_or(&analysis.bfg);
    let mut skeleton = Skeleton::new(skeleton_bfg, &*positions, &opts.skeleton);
    if opts.loop_bridges
        && opts.domain == Domain::Vertices
        && may_have_lost_loops(mesh, &graph, &skeleton)
    {
        skeleton = skeleton.with_bridges(&crate::bands::loop_bridges(mesh, skeleton_bfg));
    }
    MeshAnalysis {
        analysis,
        segmentation,
        skeleton,
        seconds: start.elapsed().as_secs_f64(),
        snap: opts.snap,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes;

    fn lost_possible(mesh: &TriMesh) -> bool {
        let graph = mesh.graph();
        let bfg = bfg::Bfg::new(&graph, &[0]).unwrap();
        let skeleton = Skeleton::new(&bfg, mesh.positions(), &SkeletonOptions::default());
        may_have_lost_loops(mesh, &graph, &skeleton)
    }

    /// D92: on geodesic levels the segmentation is the bands' but the
    /// skeleton is the hop-level analysis's, i.e. the default's.
    #[test]
    fn geodesic_levels_keep_the_default_skeleton() {
        let mesh = shapes::figure(4_000);
        let default = analyse(&mesh, &AnalyseOptions::default());
        let geodesic = analyse(
            &mesh,
            &AnalyseOptions {
                seeding: SeedOptions::geodesic_levels(),
                segment: SegmentMethod::Refined(bfg::RefineOptions::geodesic_levels()),
                ..AnalyseOptions::default()
            },
        );
        assert_eq!(geodesic.skeleton, default.skeleton);
        assert!(geodesic.analysis.bfg.band_width().is_some());
        assert!(default.analysis.bfg.band_width().is_none());
        assert_ne!(geodesic.analysis.bfg, default.analysis.bfg);
    }

    /// Genus-0 closed meshes skip the bands; a torus whose BFG has no loop
    /// (genus 1 > 0 loops) and an open mesh (2E ≠ 3F) read them.
    #[test]
    fn the_band_scan_is_skipped_only_when_nothing_can_be_lost() {
        assert!(!lost_possible(&shapes::tetrahedron()));
        assert!(!lost_possible(&shapes::icosphere(2)));
        assert!(lost_possible(&shapes::torus(4, 6, 2.0, 0.3)));
        // A torus whose BFG keeps its loop: nothing to find.
        assert!(!lost_possible(&shapes::torus(32, 12, 2.0, 0.5)));
        let one = TriMesh::new(
            vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            vec![[0, 1, 2]],
        )
        .unwrap();
        assert!(lost_possible(&one));
    }
}
