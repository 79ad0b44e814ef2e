//! BFG segmentation (the dissertation's Section 4.2; docs/segmentation.md#literal-segmentation): the vertices
//! of a graph cut into parts by its distilled BFG, with one of three
//! [`SegmentMethod`]s.
//!
//! - [`SegmentMethod::Literal`] — the dissertation's algorithm: adjacent
//!   non-junction fronts merge into one segment, every junction is a segment
//!   of its own (`literal.rs`).
//! - [`SegmentMethod::AbsorbJunctions`] — the literal parts, then each
//!   junction's vertices given to the neighbouring segments (`absorb.rs`).
//! - [`SegmentMethod::Refined`] — the literal parts re-cut where the size of
//!   the fronts changes, limbs that end in small junctions (hands with
//!   fingers) cut like tips (`refine_limb.rs`), thin bridges between
//!   junctions (handles, rungs) kept apart, elongated branches that
//!   distillation trimmed made parts again, cut at their branchings when
//!   several were trimmed off one front (`refine_trimmed.rs`), a limb's
//!   rest after its tip cut kept off the body when it is long for its
//!   girth (an arm whose hand the cut ended), on a BFG that distilled to a
//!   path the front holding the trimmed body made a part of its own, then small
//!   segments merged (`refine.rs`): the setting that measured best on the
//!   Princeton benchmark.
//!
//! Every method starts from the literal parts; the files import only
//! downwards (`mod.rs` → a method → `types.rs`), and a [`Segmentation`] is
//! the one result type.

mod absorb;
mod front_measure;
mod literal;
mod refine;
mod refine_free;
mod refine_limb;
mod refine_options;
mod refine_trimmed;
mod types;

pub use front_measure::FrontMeasure;
pub use refine_options::{RefineOptions, WindowScale};
pub use types::{PartKind, Segmentation};

use crate::bfg::Bfg;
use crate::graph::{Geometry, Graph};

/// Which segmentation [`segment`] computes. The default is
/// [`SegmentMethod::Literal`], the dissertation's algorithm.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum SegmentMethod {
    /// The literal algorithm of the dissertation (docs/segmentation.md#literal-segmentation): adjacent
    /// non-junction fronts merge into one segment, every junction front is
    /// a segment of its own. Reads only the BFG.
    #[default]
    Literal,
    /// The literal parts with every junction absorbed by its neighbouring
    /// non-junction segments (docs/segmentation.md#junction-absorption): all junctions at
    /// once, the seeds being the junction vertices with a graph neighbour in
    /// a non-junction segment (each takes the smallest such label), then a
    /// BFS confined to each junction gives each vertex, at step `d + 1`, the
    /// smallest label among its step-`d` neighbours. Junction vertices the
    /// BFS does not reach keep their junction's label; segments are
    /// renumbered compactly in their old order.
    AbsorbJunctions,
    /// The literal parts re-cut by front sizes, with these parameters:
    /// every connected set of non-tip fronts becomes one body segment, tip
    /// chains are cut where their fronts start to grow, other chains are
    /// split at strong size changes, and small segments merge into the
    /// neighbour they share most edges with (see [`RefineOptions`]).
    /// Junctions end up inside body segments.
    Refined(RefineOptions),
}

impl SegmentMethod {
    /// [`SegmentMethod::Literal`], the same as `SegmentMethod::default()`.
    pub fn literal() -> SegmentMethod {
        SegmentMethod::Literal
    }

    /// [`SegmentMethod::AbsorbJunctions`].
    pub fn absorb_junctions() -> SegmentMethod {
        SegmentMethod::AbsorbJunctions
    }

    /// [`SegmentMethod::Refined`] with [`RefineOptions::default`]: the
    /// setting that measured best on the Princeton benchmark.
    pub fn refined() -> SegmentMethod {
        SegmentMethod::Refined(RefineOptions::default())
    }

    /// `literal`, `absorb-junctions` or `refined` (parameters not shown).
    ///
    /// ```
    /// assert_eq!(bfg::SegmentMethod::refined().name(), "refined");
    /// ```
    pub fn name(&self) -> &'static str {
        match self {
            SegmentMethod::Literal => "literal",
            SegmentMethod::AbsorbJunctions => "absorb-junctions",
            SegmentMethod::Refined(_) => "refined",
        }
    }
}

/// Segments the vertices of `graph` by the (distilled) BFG `bfg` of it, with
/// `method`.
///
/// Every graph vertex gets the segment of the front holding it (core or
/// absorbed, after junction absorption the segment it was given); vertices
/// the BFG did not reach get [`NONE`](crate::NONE). With
/// [`SegmentMethod::Literal`] and [`SegmentMethod::AbsorbJunctions`],
/// segments are numbered `0..k` by their smallest front id (after
/// absorption, renumbered compactly in the same order); with
/// [`SegmentMethod::Refined`], by their smallest vertex. A BFG without
/// fronts gives no segments. Deterministic.
///
/// `graph` is read only by junction absorption and refinement.
///
/// Cost: O(F + E_bfg + V) for the literal parts; absorption adds O(V + E),
/// refinement O(V + E log E + F log F); either adds a CSR copy of `graph`
/// when it is not a [`Csr`](crate::Csr) (absorption) or reads it through
/// [`Graph::neighbors`] (refinement).
///
/// # Panics
/// When `graph` and `bfg` have different vertex counts.
///
/// ```
/// use bfg::{segment, Bfg, Csr, PartKind, SegmentMethod};
/// // A star of three 2-vertex arms around vertex 0, seeded at the centre.
/// let g = Csr::from_edges(7, [(0, 1), (1, 2), (0, 3), (3, 4), (0, 5), (5, 6)]).unwrap();
/// let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
/// let s = segment(&g, &b, &SegmentMethod::Literal);
/// assert_eq!(s.kinds, vec![PartKind::Junction, PartKind::Tip, PartKind::Tip, PartKind::Tip]);
/// assert_eq!(s.labels, vec![0, 1, 1, 2, 2, 3, 3]);
/// let s = segment(&g, &b, &SegmentMethod::AbsorbJunctions);
/// assert_eq!(s.labels, vec![0, 0, 0, 1, 1, 2, 2]); // the centre joins arm 0
/// // Refined: the arms are too short to cut and stay whole tips; the
/// // junction becomes a body.
/// let s = segment(&g, &b, &SegmentMethod::refined());
/// assert_eq!(s.kinds, vec![PartKind::Body, PartKind::Tip, PartKind::Tip, PartKind::Tip]);
/// // The refinement as tuned before issue 13 joins these one-vertex arms
/// // to the body (each is as thick as the centre).
/// let s = segment(&g, &b, &SegmentMethod::Refined(bfg::RefineOptions::counted()));
/// assert_eq!(s.kinds, vec![PartKind::Body]);
/// ```
pub fn segment<G: Graph + ?Sized>(graph: &G, bfg: &Bfg, method: &SegmentMethod) -> Segmentation {
    segment_impl(graph, bfg, None, method)
}

/// [`segment`] with vertex positions, which refinement reads when its
/// [`RefineOptions::measure`] is [`FrontMeasure::Perimeter`]
/// (docs/segmentation.md#front-measure); every other method and measure
/// gives exactly what [`segment`] gives. `geometry` must hold a position for
/// every graph vertex.
///
/// Cost: [`segment`]'s, plus O(V + E) for the perimeters.
///
/// # Panics
/// When `graph` and `bfg` have different vertex counts, or (perimeter
/// only) `geometry` has fewer positions than the graph has vertices.
///
/// ```
/// use bfg::{segment, segment_with_geometry, Bfg, Csr, FrontMeasure, RefineOptions, SegmentMethod};
/// let g = Csr::from_edges(12, (0..11).map(|i| (i, i + 1))).unwrap();
/// let pos: Vec<[f64; 3]> = (0..12).map(|i| [i as f64, 0.0, 0.0]).collect();
/// let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
/// let m = SegmentMethod::Refined(RefineOptions { measure: FrontMeasure::Perimeter, ..RefineOptions::default() });
/// assert_eq!(segment_with_geometry(&g, &b, &pos, &m).segment_count(), 1);
/// assert_eq!(segment_with_geometry(&g, &b, &pos, &m), segment(&g, &b, &SegmentMethod::refined()));
/// ```
pub fn segment_with_geometry<G: Graph + ?Sized, P: Geometry + ?Sized>(
    graph: &G,
    bfg: &Bfg,
    geometry: &P,
    method: &SegmentMethod,
) -> Segmentation {
    segment_impl(graph, bfg, Some(&GeometryRef(geometry)), method)
}

/// `&P` as a `dyn Geometry` (P may be unsized, e.g. a slice).
struct GeometryRef<'a, P: ?Sized>(&'a P);

impl<P: Geometry + ?Sized> Geometry for GeometryRef<'_, P> {
    fn position(&self, v: usize) -> [f64; 3] {
        self.0.position(v)
    }
}

fn segment_impl<G: Graph + ?Sized>(
    graph: &G,
    bfg: &Bfg,
    geometry: Option<&dyn Geometry>,
    method: &SegmentMethod,
) -> Segmentation {
    assert_eq!(
        graph.vertex_count(),
        bfg.vertex_count(),
        "segment: the graph and its BFG differ in vertex count"
    );
    let parts = literal::literal(bfg);
    match method {
        SegmentMethod::Literal => parts,
        SegmentMethod::AbsorbJunctions => absorb::absorb_junctions(graph, parts),
        SegmentMethod::Refined(opts) => refine::refine(graph, bfg, &parts, geometry, opts),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::Csr;

    #[test]
    fn default_is_literal_and_constructors_match_variants() {
        assert_eq!(SegmentMethod::default(), SegmentMethod::Literal);
        assert_eq!(SegmentMethod::literal(), SegmentMethod::Literal);
        assert_eq!(
            SegmentMethod::absorb_junctions(),
            SegmentMethod::AbsorbJunctions
        );
        assert_eq!(
            SegmentMethod::refined(),
            SegmentMethod::Refined(RefineOptions::default())
        );
    }

    #[test]
    fn empty_graph_has_no_segments() {
        let g = Csr::from_edges(0, []).unwrap();
        let b = Bfg::empty();
        for m in [
            SegmentMethod::Literal,
            SegmentMethod::AbsorbJunctions,
            SegmentMethod::refined(),
        ] {
            let s = segment(&g, &b, &m);
            assert_eq!(s.segment_count(), 0);
            assert!(s.labels.is_empty());
        }
    }
}
