//! The option and result types shared by every file of the module.

use bfg::{SeedOptions, SkeletonOptions};

use super::error::AlignError;
use super::transform::Transform;
pub use crate::analyse::Method;

/// Surface refinement after the feature fit (docs/alignment.md#surface-refinement).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refinement {
    /// No surface refinement: the feature fit (and feature ICP) is the result.
    None,
    /// Trimmed point-to-point ICP on the surface samples.
    PointToPoint,
    /// Trimmed point-to-plane ICP on the surface samples (target normals).
    PointToPlane,
}

impl Refinement {
    /// `none`, `p2p` or `p2plane`.
    pub fn name(self) -> &'static str {
        match self {
            Refinement::None => "none",
            Refinement::PointToPoint => "p2p",
            Refinement::PointToPlane => "p2plane",
        }
    }
}

/// Options of [`crate::align::Prepared::new`] and [`crate::align::align`].
///
/// The defaults are the settings that measured best on the even-numbered
/// meshes of the nine articulated classes of the Princeton benchmark
/// (docs/alignment.md#defaults); [`AlignOptions::literal`] is the
/// dissertation's method.
#[derive(Clone, Debug, PartialEq)]
pub struct AlignOptions {
    /// AutoBFG or TopoBFG (default [`Method::Auto`]).
    pub method: Method,
    /// Surface refinement (default [`Refinement::PointToPlane`]).
    pub refine: Refinement,
    /// Fit a uniform scale too (Umeyama); default `false`.
    pub scale: bool,
    /// Correspondences kept from Algorithm 5, lowest dRMS first (1 = the
    /// dissertation's); with more than one the winner is chosen by the
    /// trimmed surface distance. Must be ≥ 1.
    pub hypotheses: usize,
    /// Surface samples per mesh, area-weighted and deterministic
    /// ([`crate::align::Prepared::new`]). Must be ≥ 1.
    pub samples: usize,
    /// Run ICP between the feature points after the Kabsch fit (step 7 of
    /// the dissertation's method); default `true`.
    pub feature_icp: bool,
    /// Detect collinear and coplanar correspondences and fall back to the
    /// principal axes (docs/alignment.md#degenerate-feature-sets); default
    /// `true`, `false` in [`AlignOptions::literal`].
    pub detect_degenerate: bool,
    /// Threshold of `σ₂/σ₁` (collinear) and `σ₃/σ₁` (coplanar) of the centred
    /// source correspondences; default `1e-3`.
    pub degenerate_ratio: f64,
    /// Most iterations of the surface ICP (default 30).
    pub icp_iterations: usize,
    /// Surface ICP iterations given to each hypothesis before the best one is
    /// chosen and refined to the end (default 5).
    pub screen_iterations: usize,
    /// Surface ICP matches both ways: every kept source sample to its
    /// nearest target sample and every kept target sample to its nearest
    /// source sample, in one fit (default `true`).
    pub symmetric_icp: bool,
    /// Source samples used per surface-ICP iteration and per screening
    /// score (every k-th sample; default 175); the final quality figures
    /// use all samples.
    pub icp_samples: usize,
    /// Principal-axes poses (the best of the 24 by mean closest-point
    /// distance) that always compete with the feature hypotheses; 0 = only
    /// when the features are degenerate (then 1). Default 3.
    pub pca_candidates: usize,
    /// Fraction of closest-point pairs kept (the nearest ones) by the
    /// trimmed surface ICP; in `(0, 1]`, default 0.8.
    pub trim: f64,
    /// Fraction of closest-point distances (the nearest ones) averaged by
    /// the score that chooses among candidates; in `(0, 1]`, default 1
    /// (no trimming measured best).
    pub score_trim: f64,
    /// Average the score over both directions (source samples to the
    /// target, target samples to the source); default `true`.
    pub symmetric_score: bool,
    /// A sample is an inlier when its closest target sample is nearer than
    /// this fraction of the target's bounding-box diagonal (default 0.02).
    pub inlier_distance: f64,
    /// Tip rule of the BFG seeding.
    pub seeding: SeedOptions,
    /// Skeleton placement and smoothing.
    pub skeleton: SkeletonOptions,
}

impl Default for AlignOptions {
    fn default() -> Self {
        AlignOptions {
            method: Method::Auto,
            refine: Refinement::PointToPlane,
            scale: false,
            hypotheses: 5,
            samples: 2000,
            feature_icp: true,
            detect_degenerate: true,
            degenerate_ratio: 1e-3,
            icp_iterations: 30,
            screen_iterations: 5,
            icp_samples: 175,
            symmetric_icp: true,
            pca_candidates: 3,
            trim: 0.8,
            score_trim: 1.0,
            symmetric_score: true,
            inlier_distance: 0.02,
            seeding: SeedOptions::default(),
            skeleton: SkeletonOptions::default(),
        }
    }
}

impl AlignOptions {
    /// The dissertation's method: AutoBFG features, one hypothesis
    /// (Algorithm 5's lowest dRMS), Kabsch, feature ICP, no degeneracy
    /// check and no surface refinement. Skeletons with a single node or no
    /// features still take the fallback, as the dissertation leaves them
    /// without an answer.
    ///
    /// ```
    /// use bfg_mesh::align::{AlignOptions, Refinement};
    /// let o = AlignOptions::literal();
    /// assert_eq!((o.hypotheses, o.refine, o.feature_icp), (1, Refinement::None, true));
    /// ```
    pub fn literal() -> AlignOptions {
        AlignOptions {
            refine: Refinement::None,
            hypotheses: 1,
            detect_degenerate: false,
            pca_candidates: 0,
            ..AlignOptions::default()
        }
    }

    /// The most surface samples [`AlignOptions::samples`] may ask for (2²⁶).
    pub const MAX_SAMPLES: usize = 1 << 26;

    /// Checks the ranges: `hypotheses ≥ 1`, `samples` in `1..=2²⁶`, `trim` in
    /// `(0, 1]`, `degenerate_ratio` and `inlier_distance` finite and ≥ 0.
    ///
    /// # Errors
    /// [`AlignError::InvalidOptions`] naming the first bad field.
    pub fn validate(&self) -> Result<(), AlignError> {
        let bad = |s: &str| Err(AlignError::InvalidOptions(s.to_string()));
        if self.hypotheses == 0 {
            return bad("hypotheses must be at least 1");
        }
        if self.samples == 0 || self.samples > Self::MAX_SAMPLES {
            return bad("samples must be between 1 and 2^26");
        }
        if !(self.trim > 0.0 && self.trim <= 1.0) {
            return bad("trim must be in (0, 1]");
        }
        if !(self.score_trim > 0.0 && self.score_trim <= 1.0) {
            return bad("score_trim must be in (0, 1]");
        }
        if !(self.degenerate_ratio.is_finite() && self.degenerate_ratio >= 0.0) {
            return bad("degenerate_ratio must be finite and non-negative");
        }
        if !(self.inlier_distance.is_finite() && self.inlier_distance >= 0.0) {
            return bad("inlier_distance must be finite and non-negative");
        }
        Ok(())
    }
}

/// What the skeleton's main component is, for the feature step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SkeletonShape {
    /// It has a junction: features are its caps and junctions.
    Branched,
    /// A path (two caps, no junction): the caps and the middle pipe node.
    Path,
    /// A cycle (only pipes): two ends chosen on it and the middle of the
    /// path between them.
    Cycle,
    /// A single node, or nothing usable: no features.
    Single,
}

impl SkeletonShape {
    /// `branched`, `path`, `cycle` or `single`.
    pub fn name(self) -> &'static str {
        match self {
            SkeletonShape::Branched => "branched",
            SkeletonShape::Path => "path",
            SkeletonShape::Cycle => "cycle",
            SkeletonShape::Single => "single",
        }
    }
}

/// The kind of a feature point; only features of the same kind correspond.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FeatureKind {
    /// A cap of the distilled BFG (a limb tip), or an end chosen on a cycle.
    Cap,
    /// A junction of the distilled BFG.
    Junction,
    /// The middle pipe node of a junction-free (path or cycle) skeleton.
    Pipe,
}

impl FeatureKind {
    /// `cap`, `junction` or `pipe`.
    pub fn name(self) -> &'static str {
        match self {
            FeatureKind::Cap => "cap",
            FeatureKind::Junction => "junction",
            FeatureKind::Pipe => "pipe",
        }
    }
}

/// A feature point: a skeleton node with its kind and smoothed position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Feature {
    /// The skeleton node (= front id of the distilled BFG).
    pub node: u32,
    /// Cap, junction or pipe.
    pub kind: FeatureKind,
    /// The node's smoothed skeleton position.
    pub position: [f64; 3],
}

/// Which way an alignment was reached.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AlignPath {
    /// Feature correspondences of two skeletons with junctions.
    Features,
    /// Feature correspondences where at least one skeleton is a path or a
    /// cycle (caps plus a middle pipe feature).
    DegeneratePath,
    /// No usable correspondence (single-node skeleton, collinear or coplanar
    /// features, no same-kind pair): principal axes + surface ICP; also the
    /// path of [`crate::align::icp`] and [`crate::align::principal_axes_align`].
    Fallback,
}

impl AlignPath {
    /// `features`, `degenerate-path` or `fallback`.
    pub fn name(self) -> &'static str {
        match self {
            AlignPath::Features => "features",
            AlignPath::DegeneratePath => "degenerate-path",
            AlignPath::Fallback => "fallback",
        }
    }
}

/// The result of an alignment.
#[derive(Clone, Debug, PartialEq)]
pub struct Alignment {
    /// Source coordinates → target coordinates.
    pub transform: Transform,
    /// The correspondence the transform came from: (feature index in the
    /// source, feature index in the target), by source index; empty on the
    /// fallback path.
    pub correspondences: Vec<(u32, u32)>,
    /// dRMS (Eq. 7.3) of the correspondences; `None` on the fallback path.
    pub drms: Option<f64>,
    /// Features, degenerate path or fallback.
    pub path: AlignPath,
    /// Whether a Kabsch fit on the way found a reflection and repaired it.
    pub reflection_repaired: bool,
    /// After surface refinement: root mean square of the distances from
    /// every source sample (moved) to its closest target sample; `None`
    /// without refinement.
    pub rmse: Option<f64>,
    /// After surface refinement: the fraction of source samples whose
    /// closest target sample is within
    /// [`AlignOptions::inlier_distance`] × the target's diagonal.
    pub inlier_fraction: Option<f64>,
    /// The trimmed mean closest-point distance of the result, divided by
    /// the target's diagonal (the score that chose among hypotheses).
    pub score: Option<f64>,
}
