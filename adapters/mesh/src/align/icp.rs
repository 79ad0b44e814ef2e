//! ICP: between feature points (nearest feature of the same kind), and on
//! the surface samples, point-to-point or point-to-plane, trimmed
//! (docs/alignment.md#icp).

use bfg::vec3::{cross, dist2, dot, sub};
use nalgebra::{Matrix6, Vector6};

use super::kabsch::{kabsch, spread};
use super::prepared::Prepared;
use super::transform::Transform;
use super::types::{AlignOptions, Refinement};

/// Relative change of the RMS below which ICP stops.
pub(crate) const ICP_TOLERANCE: f64 = 1e-12;
/// Most iterations of the feature ICP.
pub(crate) const FEATURE_ICP_ITERATIONS: usize = 50;

/// Feature-point ICP from `t`: every source feature is matched to the
/// nearest target feature of its kind (ties: smallest index), Kabsch on the
/// matches, until the RMS changes by less than 1e-12 relative or 50
/// iterations. Stops early, keeping the last transform, when fewer than
/// three matches remain or they are collinear. Returns the transform and
/// whether a fit repaired a reflection.
pub(crate) fn feature_icp(
    src: &Prepared,
    tgt: &Prepared,
    t: Transform,
    opts: &AlignOptions,
) -> (Transform, bool) {
    let sf = src.features();
    let tf = tgt.features();
    let mut cur = t;
    let mut repaired = false;
    let mut prev_rms = f64::INFINITY;
    for _ in 0..FEATURE_ICP_ITERATIONS {
        let mut a = Vec::with_capacity(sf.len());
        let mut b = Vec::with_capacity(sf.len());
        for f in sf {
            let x = cur.apply(f.position);
            let mut best: Option<(f64, usize)> = None;
            for (j, g) in tf.iter().enumerate() {
                if g.kind != f.kind {
                    continue;
                }
                let d = dist2(x, g.position);
                if best.is_none_or(|(bd, _)| d.total_cmp(&bd).is_lt()) {
                    best = Some((d, j));
                }
            }
            if let Some((_, j)) = best {
                a.push(f.position);
                b.push(tf[j].position);
            }
        }
        let s = spread(&a);
        if a.len() < 3 || !(s[1] > opts.degenerate_ratio * s[0]) {
            break;
        }
        let Ok((next, r)) = kabsch(&a, &b, opts.scale) else {
            break;
        };
        let rms = (a
            .iter()
            .zip(&b)
            .map(|(p, q)| dist2(next.apply(*p), *q))
            .sum::<f64>()
            / a.len() as f64)
            .sqrt();
        if rms > prev_rms {
            break;
        }
        repaired |= r;
        cur = next;
        if prev_rms - rms <= ICP_TOLERANCE * prev_rms || rms == 0.0 {
            break;
        }
        prev_rms = rms;
    }
    (cur, repaired)
}

/// Closest-point distances of the (moved) source samples `ids` to the
/// target samples.
fn closest(
    src: &Prepared,
    tgt: &Prepared,
    t: &Transform,
    stride: usize,
) -> Vec<(f64, usize, usize)> {
    let pts = &src.surface.points;
    (0..pts.len())
        .step_by(stride.max(1))
        .map(|i| {
            let x = t.apply(pts[i]);
            let (d2, j) = tgt.surface.nearest(&x);
            (d2, i, j)
        })
        .collect()
}

/// The nearest `⌈trim · n⌉` (at least one) of the pairs, by distance then
/// source index.
fn trimmed(mut pairs: Vec<(f64, usize, usize)>, trim: f64) -> Vec<(f64, usize, usize)> {
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let keep = ((trim * pairs.len() as f64).ceil() as usize).clamp(1, pairs.len().max(1));
    pairs.truncate(keep);
    pairs
}

/// The trimmed mean closest-point distance from `t`-moved source samples to
/// the target samples, divided by the target diagonal. `stride` subsamples.
pub(crate) fn score(
    src: &Prepared,
    tgt: &Prepared,
    t: &Transform,
    trim: f64,
    stride: usize,
) -> f64 {
    let pairs = trimmed(closest(src, tgt, t, stride), trim);
    let n = pairs.len().max(1) as f64;
    pairs.iter().map(|p| p.0.sqrt()).sum::<f64>() / n / tgt.diagonal.max(f64::MIN_POSITIVE)
}

/// Mean closest-point distance (untrimmed) of every `stride`-th sample.
pub(crate) fn mean_distance(src: &Prepared, tgt: &Prepared, t: &Transform, stride: usize) -> f64 {
    let pairs = closest(src, tgt, t, stride);
    pairs.iter().map(|p| p.0.sqrt()).sum::<f64>() / pairs.len().max(1) as f64
}

/// RMSE and inlier fraction of all source samples under `t`.
pub(crate) fn fit_quality(
    src: &Prepared,
    tgt: &Prepared,
    t: &Transform,
    opts: &AlignOptions,
) -> (f64, f64) {
    let pairs = closest(src, tgt, t, 1);
    let n = pairs.len().max(1) as f64;
    let rmse = (pairs.iter().map(|p| p.0).sum::<f64>() / n).sqrt();
    let lim = opts.inlier_distance * tgt.diagonal;
    let inl = pairs.iter().filter(|p| p.0.sqrt() <= lim).count() as f64 / n;
    (rmse, inl)
}

/// Trimmed surface ICP from `t`, at most `iterations` steps, on every
/// `stride`-th source sample. Point-to-point: Kabsch (Umeyama with
/// `opts.scale`) on the kept pairs; point-to-plane: one linearised
/// Gauss–Newton step of `Σ ((x − y)·n_y)²` about the kept pairs' centroid,
/// the rotation by Rodrigues' formula. Stops when the trimmed RMS changes
/// by less than 1e-12 relative, or a step fails (too few pairs, a singular
/// system) or makes the RMS worse. Returns the transform and whether a
/// point-to-point fit repaired a reflection.
pub(crate) fn surface_icp(
    src: &Prepared,
    tgt: &Prepared,
    t: Transform,
    kind: Refinement,
    iterations: usize,
    stride: usize,
    opts: &AlignOptions,
) -> (Transform, bool) {
    let mut cur = t;
    let mut repaired = false;
    if kind == Refinement::None || !cur.is_finite() {
        return (cur, false);
    }
    let sp = &src.surface.points;
    let tp = &tgt.surface.points;
    let tn = &tgt.surface.normals;
    let mut prev = f64::INFINITY;
    let mut prev_t = cur;
    for _ in 0..iterations {
        let pairs = trimmed(closest(src, tgt, &cur, stride), opts.trim);
        let rms = (pairs.iter().map(|p| p.0).sum::<f64>() / pairs.len().max(1) as f64).sqrt();
        if rms > prev || rms.is_nan() {
            cur = prev_t;
            break;
        }
        if prev.is_finite() && prev - rms <= ICP_TOLERANCE * prev {
            break;
        }
        prev = rms;
        prev_t = cur;
        if rms == 0.0 || pairs.len() < 3 {
            break;
        }
        let next = match kind {
            Refinement::PointToPoint => {
                let a: Vec<[f64; 3]> = pairs.iter().map(|p| sp[p.1]).collect();
                let b: Vec<[f64; 3]> = pairs.iter().map(|p| tp[p.2]).collect();
                match kabsch(&a, &b, opts.scale) {
                    Ok((n, r)) => {
                        repaired |= r;
                        n
                    }
                    Err(_) => break,
                }
            }
            Refinement::PointToPlane => {
                let xs: Vec<[f64; 3]> = pairs.iter().map(|p| cur.apply(sp[p.1])).collect();
                match plane_step(&xs, &pairs, tp, tn) {
                    Some(d) => cur.compose(&d),
                    None => break,
                }
            }
            Refinement::None => unreachable!(),
        };
        if !next.is_finite() {
            break;
        }
        cur = next;
    }
    (cur, repaired)
}

/// One point-to-plane step: the small rotation `ω` about the centroid `c`
/// of `xs` and translation `τ` minimising `Σ ((x − y + ω × (x − c) + τ)·n)²`.
fn plane_step(
    xs: &[[f64; 3]],
    pairs: &[(f64, usize, usize)],
    tp: &[[f64; 3]],
    tn: &[[f64; 3]],
) -> Option<Transform> {
    let n = xs.len() as f64;
    let mut c = [0.0; 3];
    for x in xs {
        for k in 0..3 {
            c[k] += x[k] / n;
        }
    }
    let mut ata = Matrix6::<f64>::zeros();
    let mut atb = Vector6::<f64>::zeros();
    for (x, p) in xs.iter().zip(pairs) {
        let nrm = tn[p.2];
        let r = sub(*x, c);
        let a = cross(r, nrm);
        let row = Vector6::new(a[0], a[1], a[2], nrm[0], nrm[1], nrm[2]);
        let b = -dot(sub(*x, tp[p.2]), nrm);
        ata += row * row.transpose();
        atb += row * b;
    }
    let sol = ata.cholesky()?.solve(&atb);
    if !sol.iter().all(|v| v.is_finite()) {
        return None;
    }
    let w = [sol[0], sol[1], sol[2]];
    let r = rodrigues(w);
    // x ↦ R (x − c) + c + τ.
    let rc = [0, 1, 2].map(|i| r[i][0] * c[0] + r[i][1] * c[1] + r[i][2] * c[2]);
    let t = [0, 1, 2].map(|i| c[i] - rc[i] + sol[3 + i]);
    Some(Transform::from_parts(r, t))
}

/// The rotation by angle `‖w‖` about `w`.
fn rodrigues(w: [f64; 3]) -> [[f64; 3]; 3] {
    let th = dot(w, w).sqrt();
    if th < 1e-300 {
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    }
    let k = w.map(|x| x / th);
    let (s, c) = th.sin_cos();
    let v = 1.0 - c;
    [
        [
            c + k[0] * k[0] * v,
            k[0] * k[1] * v - k[2] * s,
            k[0] * k[2] * v + k[1] * s,
        ],
        [
            k[1] * k[0] * v + k[2] * s,
            c + k[1] * k[1] * v,
            k[1] * k[2] * v - k[0] * s,
        ],
        [
            k[2] * k[0] * v - k[1] * s,
            k[2] * k[1] * v + k[0] * s,
            c + k[2] * k[2] * v,
        ],
    ]
}
