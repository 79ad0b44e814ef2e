//! The candidate poses of one pair: Kabsch fits of Algorithm 5's
//! hypotheses (with feature ICP), and principal-axes poses
//! (docs/alignment.md#candidates).

use super::correspond::{hypotheses, Side};
use super::icp::feature_icp;
use super::kabsch::{collinear, coplanar, kabsch, spread};
use super::pca::best_axis_transforms;
use super::prepared::Prepared;
use super::transform::Transform;
use super::types::{AlignOptions, FeatureKind};

/// One pose competing to be the answer.
pub(crate) struct Candidate {
    pub t: Transform,
    /// Feature correspondence it came from (empty for a principal-axes pose).
    pub pairs: Vec<(u32, u32)>,
    /// dRMS of `pairs`; `None` for a principal-axes pose.
    pub drms: Option<f64>,
    pub repaired: bool,
}

/// The feature hypotheses (lowest dRMS first), each fitted by Kabsch and
/// feature ICP, then the principal-axes poses: [`AlignOptions::pca_candidates`]
/// of them, at least one when no hypothesis is usable or one was
/// degenerate (with [`AlignOptions::detect_degenerate`]). Never empty.
pub(crate) fn candidates(
    source: &Prepared,
    target: &Prepared,
    opts: &AlignOptions,
) -> Vec<Candidate> {
    let sk: Vec<FeatureKind> = source.features().iter().map(|f| f.kind).collect();
    let tk: Vec<FeatureKind> = target.features().iter().map(|f| f.kind).collect();
    let p = Side {
        kinds: &sk,
        dist: &source.features.dist,
    };
    let q = Side {
        kinds: &tk,
        dist: &target.features.dist,
    };
    let hyps = if sk.is_empty() || tk.is_empty() {
        Vec::new()
    } else {
        hypotheses(&p, &q, opts.hypotheses)
    };
    let mut cands: Vec<Candidate> = Vec::new();
    let mut need_fallback = false;
    for h in hyps {
        let a: Vec<[f64; 3]> = h
            .pairs
            .iter()
            .map(|&(i, _)| source.features()[i as usize].position)
            .collect();
        let b: Vec<[f64; 3]> = h
            .pairs
            .iter()
            .map(|&(_, j)| target.features()[j as usize].position)
            .collect();
        if opts.detect_degenerate {
            let s = spread(&a);
            if collinear(s, opts.degenerate_ratio) {
                need_fallback = true;
                continue;
            }
            if coplanar(s, opts.degenerate_ratio) {
                need_fallback = true;
            }
        }
        let Ok((mut t, mut repaired)) = kabsch(&a, &b, opts.scale) else {
            continue;
        };
        if opts.feature_icp {
            let (t2, r2) = feature_icp(source, target, t, opts);
            t = t2;
            repaired |= r2;
        }
        cands.push(Candidate {
            t,
            pairs: h.pairs,
            drms: Some(h.drms),
            repaired,
        });
    }
    if cands.is_empty() {
        need_fallback = true;
    }
    let pca = if need_fallback {
        opts.pca_candidates.max(1)
    } else {
        opts.pca_candidates
    };
    for t in best_axis_transforms(source, target, opts.scale, pca) {
        cands.push(Candidate {
            t,
            pairs: Vec::new(),
            drms: None,
            repaired: false,
        });
    }
    cands
}
