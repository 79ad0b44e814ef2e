//! ICP: between feature points (nearest feature of the same kind), and on
//! the surface samples, point-to-point or point-to-plane, trimmed
//! (docs/alignment.md#icp).

use bfg::vec3::{cross, dist2, dot, sub};
use nalgebra::{Matrix6, Vector6};

use super::kabsch::{collinear, kabsch, spread};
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
        if a.len() < 3 || collinear(s, opts.degenerate_ratio) {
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

/// The sum of the closest-point distances of every `stride`-th source
/// sample (moved by `t`) to the target samples, added in sample order, and
/// the number of samples; `None` as soon as the sum exceeds `bound` (the
/// distances are non-negative, so the whole sum would too).
fn bounded_sum(
    src: &Prepared,
    tgt: &Prepared,
    t: &Transform,
    stride: usize,
    bound: f64,
) -> Option<(f64, usize)> {
    let pts = &src.surface.points;
    let mut s = 0.0;
    let mut n = 0;
    for i in (0..pts.len()).step_by(stride.max(1)) {
        s += tgt.surface.nearest(&t.apply(pts[i])).0.sqrt();
        n += 1;
        if s > bound {
            return None;
        }
    }
    Some((s, n))
}

/// Number of samples [`bounded_sum`] visits.
fn strided(src: &Prepared, stride: usize) -> usize {
    src.surface.points.len().div_ceil(stride.max(1))
}

/// The selection score of a pose: the mean closest-point distance from the
/// moved source samples (every `stride`-th) to the target samples —
/// trimmed to the nearest `⌈score_trim · n⌉` when `score_trim < 1` — and
/// with `symmetric` averaged with the same from the target samples to the
/// source samples moved back, divided by the target diagonal.
pub(crate) fn score(
    src: &Prepared,
    tgt: &Prepared,
    t: &Transform,
    opts: &AlignOptions,
    stride: usize,
) -> f64 {
    score_below(src, tgt, t, opts, stride, f64::INFINITY).unwrap_or(f64::INFINITY)
}

/// [`score`], or `None` as soon as it is certain to exceed `bound` (only
/// untrimmed scores stop early; a trimmed one is computed in full). The
/// value, when returned, is the same bits as [`score`]'s.
pub(crate) fn score_below(
    src: &Prepared,
    tgt: &Prepared,
    t: &Transform,
    opts: &AlignOptions,
    stride: usize,
    bound: f64,
) -> Option<f64> {
    let diag = tgt.diagonal.max(f64::MIN_POSITIVE);
    if opts.score_trim < 1.0 {
        let one = |a: &Prepared, b: &Prepared, t: &Transform| {
            let pairs = trimmed(closest(a, b, t, stride), opts.score_trim);
            let n = pairs.len().max(1) as f64;
            pairs.iter().map(|p| p.0.sqrt()).sum::<f64>() / n
        };
        let mut s = one(src, tgt, t);
        if opts.symmetric_score {
            s = 0.5 * (s + one(tgt, src, &t.inverse()));
        }
        return Some(s / diag);
    }
    let half = if opts.symmetric_score { 2.0 } else { 1.0 };
    let nf = strided(src, stride) as f64;
    let (sf, _) = bounded_sum(src, tgt, t, stride, half * bound * diag * nf)?;
    let mf = sf / nf.max(1.0);
    if !opts.symmetric_score {
        return Some(mf / diag);
    }
    let nb = strided(tgt, stride) as f64;
    let (sb, _) = bounded_sum(
        tgt,
        src,
        &t.inverse(),
        stride,
        (2.0 * bound * diag - mf) * nb,
    )?;
    let mb = sb / nb.max(1.0);
    Some(0.5 * (mf + mb) / diag)
}

/// Mean closest-point distance (untrimmed) of every `stride`-th sample, or
/// `None` once it is certain to exceed `bound`.
pub(crate) fn mean_distance_below(
    src: &Prepared,
    tgt: &Prepared,
    t: &Transform,
    stride: usize,
    bound: f64,
) -> Option<f64> {
    let n = strided(src, stride) as f64;
    bounded_sum(src, tgt, t, stride, bound * n).map(|(s, _)| s / n.max(1.0))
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
    let (sp, sn) = (&src.surface.points, &src.surface.normals);
    let (tp, tn) = (&tgt.surface.points, &tgt.surface.normals);
    let mut prev = f64::INFINITY;
    let mut prev_t = cur;
    for _ in 0..iterations {
        // Pairs (source sample, target sample, normal in target coordinates):
        // each kept source sample with its nearest target sample and that
        // sample's normal; with `symmetric_icp` also each kept target sample
        // with its nearest (moved) source sample and that one's moved normal.
        let fwd = trimmed(closest(src, tgt, &cur, stride), opts.trim);
        let mut d2: Vec<f64> = fwd.iter().map(|p| p.0).collect();
        let mut a: Vec<[f64; 3]> = fwd.iter().map(|p| sp[p.1]).collect();
        let mut b: Vec<[f64; 3]> = fwd.iter().map(|p| tp[p.2]).collect();
        let mut nrm: Vec<[f64; 3]> = fwd.iter().map(|p| tn[p.2]).collect();
        if opts.symmetric_icp {
            let bwd = trimmed(closest(tgt, src, &cur.inverse(), stride), opts.trim);
            d2.extend(bwd.iter().map(|p| p.0));
            a.extend(bwd.iter().map(|p| sp[p.2]));
            b.extend(bwd.iter().map(|p| tp[p.1]));
            nrm.extend(bwd.iter().map(|p| unit(cur.apply_vector(sn[p.2]))));
        }
        let rms = (d2.iter().sum::<f64>() / d2.len().max(1) as f64).sqrt();
        if rms > prev || rms.is_nan() {
            cur = prev_t;
            break;
        }
        if prev.is_finite() && prev - rms <= ICP_TOLERANCE * prev {
            break;
        }
        prev = rms;
        prev_t = cur;
        if rms == 0.0 || a.len() < 3 {
            break;
        }
        let next = match kind {
            Refinement::PointToPoint => match kabsch(&a, &b, opts.scale) {
                Ok((n, r)) => {
                    repaired |= r;
                    n
                }
                Err(_) => break,
            },
            Refinement::PointToPlane => {
                let xs: Vec<[f64; 3]> = a.iter().map(|&p| cur.apply(p)).collect();
                match plane_step(&xs, &b, &nrm) {
                    Some(d) => cur.compose(&d),
                    None => break,
                }
            }
            Refinement::None => break,
        };
        if !next.is_finite() {
            break;
        }
        cur = next;
    }
    (cur, repaired)
}

/// `v / ‖v‖`, or zero for a zero vector.
fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = dot(v, v).sqrt();
    if n > 0.0 {
        v.map(|x| x / n)
    } else {
        [0.0; 3]
    }
}

/// One point-to-plane step: the small rotation `ω` about the centroid `c`
/// of `xs` and translation `τ` minimising `Σ ((x − y + ω × (x − c) + τ)·n)²`.
fn plane_step(xs: &[[f64; 3]], ys: &[[f64; 3]], normals: &[[f64; 3]]) -> Option<Transform> {
    let n = xs.len() as f64;
    let mut c = [0.0; 3];
    for x in xs {
        for k in 0..3 {
            c[k] += x[k] / n;
        }
    }
    let mut ata = Matrix6::<f64>::zeros();
    let mut atb = Vector6::<f64>::zeros();
    for ((x, y), &nrm) in xs.iter().zip(ys).zip(normals) {
        let r = sub(*x, c);
        let a = cross(r, nrm);
        let row = Vector6::new(a[0], a[1], a[2], nrm[0], nrm[1], nrm[2]);
        let b = -dot(sub(*x, *y), nrm);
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

/// For every source sample moved by `t`: the distance to its closest target
/// sample and that sample's id (the k-d tree's answer; exact ties go to
/// whichever the tree finds first, deterministically). Cost O(s log s).
///
/// ```
/// use bfg_mesh::align::{closest_distances, AlignOptions, Prepared, Transform};
/// let p = Prepared::new(&bfg_mesh::shapes::icosphere(2), &AlignOptions::default()).unwrap();
/// let d = closest_distances(&p, &p, &Transform::identity());
/// assert_eq!(d.len(), p.samples().len());
/// assert!(d.iter().all(|&(x, _)| x == 0.0));
/// ```
pub fn closest_distances(source: &Prepared, target: &Prepared, t: &Transform) -> Vec<(f64, u32)> {
    closest(source, target, t, 1)
        .into_iter()
        .map(|(d2, _, j)| (d2.sqrt(), j as u32))
        .collect()
}
