//! The alignment of one pair from prepared data: the candidates, their
//! surface refinement, the choice among them and the result
//! (docs/alignment.md#pipeline).

use super::candidates::{candidates, Candidate};
use super::error::AlignError;
use super::icp::{fit_quality, score, score_below, surface_icp};
use super::pca::best_axis_transform;
use super::prepared::Prepared;
use super::transform::Transform;
use super::types::{AlignOptions, AlignPath, Alignment, Refinement, SkeletonShape};

/// A later candidate must beat the best score so far by more than this (in
/// units of the target diagonal): exact pairs score about 1e-17 whichever
/// pose wins, and the earlier (feature, lowest dRMS) candidate keeps them.
const SCORE_MARGIN: f64 = 1e-12;

/// Aligns `source` onto `target`: the returned transform maps source
/// coordinates to target coordinates.
///
/// 1. Algorithm 5 on the Eq. 7.4 feature distances gives the
///    [`AlignOptions::hypotheses`] correspondences of lowest dRMS.
/// 2. Each is fitted by [`kabsch`](crate::align::kabsch) (reflections repaired) and, with
///    [`AlignOptions::feature_icp`], refined by ICP between the features.
///    With [`AlignOptions::detect_degenerate`], a correspondence whose
///    centred source points have `σ₂/σ₁` below
///    [`AlignOptions::degenerate_ratio`] (collinear) is dropped, and one
///    with `σ₃/σ₁` below it (coplanar) makes the fallback compete.
/// 3. No correspondence (a single-node skeleton, no same-kind pair,
///    everything collinear) or a degenerate one adds the fallback:
///    [`principal_axes_align`]'s best of the 24 axis choices, refined by
///    surface ICP.
/// 4. With several candidates, each gets [`AlignOptions::screen_iterations`]
///    of surface ICP ([`AlignOptions::refine`]; none without refinement)
///    and the one with the lowest trimmed mean closest-point distance wins
///    (ties: the lowest dRMS, the fallback last); the winner is refined to
///    the end.
///
/// Cost: O(n_P² n_Q²) for Algorithm 5 (n features), O(n) per feature ICP
/// step, and O(s log s) per surface ICP iteration for s samples. Deterministic:
/// no threads, no hashing; the same inputs give the same bits.
///
/// # Errors
/// [`AlignError::InvalidOptions`] for options out of range. A [`Prepared`]
/// is valid by construction, so nothing else fails.
///
/// ```
/// use bfg_mesh::align::{align, transform_mesh, AlignOptions, AlignPath, Prepared, Transform};
/// let mesh = bfg_mesh::shapes::figure(4_000);
/// // Turn the figure a quarter about z and shift it.
/// let x = Transform::from_parts([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]], [1.0, 2.0, 3.0]);
/// let moved = transform_mesh(&mesh, &x);
/// let opts = AlignOptions::default();
/// let (p, q) = (Prepared::new(&mesh, &opts).unwrap(), Prepared::new(&moved, &opts).unwrap());
/// let a = align(&p, &q, &opts).unwrap();
/// assert_eq!(a.path, AlignPath::Features);
/// assert!(a.transform.max_abs_difference(&x) < 1e-9);
/// ```
pub fn align(
    source: &Prepared,
    target: &Prepared,
    opts: &AlignOptions,
) -> Result<Alignment, AlignError> {
    opts.validate()?;
    let mut cands = candidates(source, target, opts);
    let stride = stride(source, opts);
    let winner = if cands.len() == 1 {
        cands.pop().unwrap_or_else(unreachable_candidate)
    } else {
        let mut best: Option<(f64, Candidate)> = None;
        for mut c in cands {
            let (t, r) = surface_icp(
                source,
                target,
                c.t,
                kind_of(&c, opts),
                opts.screen_iterations,
                stride,
                opts,
            );
            c.t = t;
            c.repaired |= r;
            // A candidate must beat the best by the margin; its score stops
            // early once it cannot (the winner is the same as scoring all).
            // (A NaN best, which only a NaN pose could give, is replaced.)
            let bound = match &best {
                Some((bs, _)) if !bs.is_nan() => bs - SCORE_MARGIN,
                _ => f64::INFINITY,
            };
            if let Some(s) = score_below(source, target, &c.t, opts, stride, bound) {
                if bound == f64::INFINITY || s < bound {
                    best = Some((s, c));
                }
            }
        }
        best.map(|b| b.1).unwrap_or_else(unreachable_candidate)
    };
    Ok(finish(source, target, winner, opts))
}

/// Every candidate of [`align`] refined to the end on its own, in the
/// order they were made (the feature hypotheses by dRMS, then the
/// principal-axes poses), each with its [`Alignment::score`]: what
/// [`align`] chooses from, for diagnostics and for callers with a
/// criterion of their own. [`align`] itself screens the candidates with
/// [`AlignOptions::screen_iterations`] only, so its winner is the lowest
/// score of the screened, not of these fully refined, poses.
///
/// Cost: that of [`align`] with every candidate fully refined.
///
/// # Errors
/// [`AlignError::InvalidOptions`] for options out of range.
///
/// ```
/// use bfg_mesh::align::{align_candidates, AlignOptions, Prepared};
/// let mesh = bfg_mesh::shapes::figure(4_000);
/// let opts = AlignOptions::default();
/// let p = Prepared::new(&mesh, &opts).unwrap();
/// let all = align_candidates(&p, &p, &opts).unwrap();
/// assert!(all.len() >= 2); // feature hypotheses and a principal-axes pose
/// assert!(all[0].score.unwrap() < 1e-9);
/// ```
pub fn align_candidates(
    source: &Prepared,
    target: &Prepared,
    opts: &AlignOptions,
) -> Result<Vec<Alignment>, AlignError> {
    opts.validate()?;
    Ok(candidates(source, target, opts)
        .into_iter()
        .map(|c| finish(source, target, c, opts))
        .collect())
}

/// Every `k`-th source sample, for about [`AlignOptions::icp_samples`].
fn stride(source: &Prepared, opts: &AlignOptions) -> usize {
    source
        .samples()
        .len()
        .div_ceil(opts.icp_samples.max(1))
        .max(1)
}

/// A candidate's refinement: the option's, or point-to-point ICP for a
/// principal-axes pose when the option is none (the fallback always ends
/// with surface ICP).
fn kind_of(c: &Candidate, opts: &AlignOptions) -> Refinement {
    match (c.drms, opts.refine) {
        (None, Refinement::None) => Refinement::PointToPoint,
        (_, k) => k,
    }
}

/// Refines the chosen candidate to the end and reports it.
fn finish(
    source: &Prepared,
    target: &Prepared,
    mut winner: Candidate,
    opts: &AlignOptions,
) -> Alignment {
    let fallback = winner.drms.is_none();
    let kind = kind_of(&winner, opts);
    let surface = kind != Refinement::None;
    if surface {
        let (t, r) = surface_icp(
            source,
            target,
            winner.t,
            kind,
            opts.icp_iterations,
            stride(source, opts),
            opts,
        );
        winner.t = t;
        winner.repaired |= r;
    }
    let (rmse, inliers) = if surface {
        let (r, i) = fit_quality(source, target, &winner.t, opts);
        (Some(r), Some(i))
    } else {
        (None, None)
    };
    let degenerate = |s: SkeletonShape| matches!(s, SkeletonShape::Path | SkeletonShape::Cycle);
    let path = if fallback {
        AlignPath::Fallback
    } else if degenerate(source.skeleton_shape()) || degenerate(target.skeleton_shape()) {
        AlignPath::DegeneratePath
    } else {
        AlignPath::Features
    };
    let mut correspondences = winner.pairs;
    correspondences.sort_unstable();
    Alignment {
        score: Some(score(source, target, &winner.t, opts, 1)),
        transform: winner.t,
        correspondences,
        drms: winner.drms,
        path,
        reflection_repaired: winner.repaired,
        rmse,
        inlier_fraction: inliers,
    }
}

/// A candidate list is never empty here (the fallback is always added
/// when no hypothesis survives); this keeps the code free of panics.
fn unreachable_candidate() -> Candidate {
    Candidate {
        t: Transform::identity(),
        pairs: Vec::new(),
        drms: None,
        repaired: false,
    }
}

/// Surface ICP from `initial` (source → target): trimmed point-to-point or
/// point-to-plane by [`AlignOptions::refine`] (point-to-point when it is
/// [`Refinement::None`]), at most [`AlignOptions::icp_iterations`]
/// steps, on all source samples against the target's k-d tree. The classical
/// comparator "ICP from the initial pose" with the identity. Reported on the
/// [`AlignPath::Fallback`] path (no feature correspondence).
///
/// A non-finite `initial` is returned as it is, without quality figures.
/// Cost O(iterations · s log s).
///
/// ```
/// use bfg_mesh::align::{icp, AlignOptions, Prepared, Transform, transform_mesh};
/// let mesh = bfg_mesh::shapes::icosphere(3);
/// let shift = Transform::translation([0.01, 0.0, 0.0]);
/// let opts = AlignOptions::default();
/// let p = Prepared::new(&mesh, &opts).unwrap();
/// let q = Prepared::new(&transform_mesh(&mesh, &shift), &opts).unwrap();
/// let a = icp(&p, &q, &Transform::identity(), &opts);
/// assert!(a.rmse.unwrap() < 1e-3);
/// ```
pub fn icp(
    source: &Prepared,
    target: &Prepared,
    initial: &Transform,
    opts: &AlignOptions,
) -> Alignment {
    let kind = match opts.refine {
        Refinement::None => Refinement::PointToPoint,
        k => k,
    };
    finish_surface(source, target, *initial, kind, opts)
}

/// Principal axes of the two surfaces, the best of the 24 proper axis/sign
/// choices by mean closest-point distance (about 500 source samples; ties:
/// the first in a fixed order), then [`icp`]. The classical comparator
/// "principal axes + ICP", and the fallback of [`align`].
///
/// Cost: 24 × 500 nearest-neighbour queries + the ICP.
///
/// ```
/// use bfg_mesh::align::{principal_axes_align, AlignOptions, AlignPath, Prepared};
/// let mesh = bfg_mesh::shapes::figure(4_000);
/// let opts = AlignOptions::default();
/// let p = Prepared::new(&mesh, &opts).unwrap();
/// let a = principal_axes_align(&p, &p, &opts);
/// assert_eq!(a.path, AlignPath::Fallback);
/// assert!(a.inlier_fraction.unwrap() > 0.99);
/// ```
pub fn principal_axes_align(
    source: &Prepared,
    target: &Prepared,
    opts: &AlignOptions,
) -> Alignment {
    let t0 = best_axis_transform(source, target, opts.scale);
    icp(source, target, &t0, opts)
}

fn finish_surface(
    source: &Prepared,
    target: &Prepared,
    t0: Transform,
    kind: Refinement,
    opts: &AlignOptions,
) -> Alignment {
    if !t0.is_finite() {
        return Alignment {
            transform: t0,
            correspondences: Vec::new(),
            drms: None,
            path: AlignPath::Fallback,
            reflection_repaired: false,
            rmse: None,
            inlier_fraction: None,
            score: None,
        };
    }
    let (t, repaired) = surface_icp(
        source,
        target,
        t0,
        kind,
        opts.icp_iterations,
        stride(source, opts),
        opts,
    );
    let (rmse, inl) = fit_quality(source, target, &t, opts);
    Alignment {
        score: Some(score(source, target, &t, opts, 1)),
        transform: t,
        correspondences: Vec::new(),
        drms: None,
        path: AlignPath::Fallback,
        reflection_repaired: repaired,
        rmse: Some(rmse),
        inlier_fraction: Some(inl),
    }
}
