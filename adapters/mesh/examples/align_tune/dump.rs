//! `ALIGN_DUMP`: per-candidate measures, for choosing a selection score.

use bfg_mesh::align::{align_candidates, closest_distances, AlignOptions, Prepared, Transform};
use rayon::prelude::*;

use crate::protocol::{landmark_error, Case};

/// One CSV row per (pair, candidate): the candidate's origin, dRMS, the
/// source→target and target→source closest-point distances summarised, the
/// feature residual, and the landmark error (for choosing a selection score).
pub fn dump(
    path: &str,
    cases: &[Case],
    jobs: &[(usize, usize)],
    o: &AlignOptions,
    p: &[(Prepared, Prepared)],
) {
    use std::fmt::Write as _;
    let rows: Vec<String> = jobs
        .par_iter()
        .map(|&(i, j)| {
            let (s, t) = (&p[i].0, &p[j].1);
            let all = align_candidates(s, t, o).expect("candidates");
            let mut out = String::new();
            for (k, a) in all.iter().enumerate() {
                let fwd = closest_distances(s, t, &a.transform);
                let inv = a.transform.inverse();
                let bwd = closest_distances(t, s, &inv);
                let diag = t.diagonal();
                let mut f: Vec<f64> = fwd.iter().map(|x| x.0 / diag).collect();
                let mut b: Vec<f64> = bwd.iter().map(|x| x.0 / diag).collect();
                f.sort_by(|x, y| x.total_cmp(y));
                b.sort_by(|x, y| x.total_cmp(y));
                let tm = |v: &[f64], q: f64| {
                    let n = ((v.len() as f64 * q).ceil() as usize).max(1);
                    v[..n].iter().sum::<f64>() / n as f64
                };
                let inl = |v: &[f64], r: f64| {
                    v.iter().filter(|&&x| x <= r).count() as f64 / v.len() as f64
                };
                // Normal agreement of the inliers.
                let (sn, tn) = (s.sample_normals(), t.sample_normals());
                let mut nagree = 0.0;
                for (idx, &(d, jj)) in fwd.iter().enumerate() {
                    if d / diag <= 0.02 {
                        let n1 = a.transform.apply_vector(sn[idx]);
                        let n2 = tn[jj as usize];
                        if n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2] > 0.7 {
                            nagree += 1.0;
                        }
                    }
                }
                nagree /= fwd.len() as f64;
                // Feature residual: moved source features to the nearest target feature of their kind.
                let mut fr = 0.0;
                let mut fc = 0;
                for fs in s.features() {
                    let x = a.transform.apply(fs.position);
                    let best = t
                        .features()
                        .iter()
                        .filter(|g| g.kind == fs.kind)
                        .map(|g| {
                            ((x[0] - g.position[0]).powi(2)
                                + (x[1] - g.position[1]).powi(2)
                                + (x[2] - g.position[2]).powi(2))
                            .sqrt()
                        })
                        .fold(f64::INFINITY, f64::min);
                    if best.is_finite() {
                        fr += best / diag;
                        fc += 1;
                    }
                }
                let fr = if fc > 0 { fr / fc as f64 } else { f64::NAN };
                // Symmetric chamfer distance between the skeleton nodes.
                let chamfer = |a: &[[f64; 3]], b: &[[f64; 3]], t: &Transform| {
                    a.iter()
                        .map(|&p| {
                            let x = t.apply(p);
                            b.iter()
                                .map(|q| {
                                    ((x[0] - q[0]).powi(2)
                                        + (x[1] - q[1]).powi(2)
                                        + (x[2] - q[2]).powi(2))
                                    .sqrt()
                                })
                                .fold(f64::INFINITY, f64::min)
                        })
                        .sum::<f64>()
                        / a.len().max(1) as f64
                };
                let sks = s.skeleton().positions();
                let skt = t.skeleton().positions();
                let skel = 0.5 * (chamfer(sks, skt, &a.transform) + chamfer(skt, sks, &inv)) / diag;
                let _ = writeln!(
                    out,
                    "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                    cases[i].id,
                    cases[j].id,
                    cases[i].class,
                    k,
                    a.path.name(),
                    a.drms.unwrap_or(f64::NAN),
                    tm(&f, 0.5),
                    tm(&f, 0.8),
                    tm(&f, 0.9),
                    tm(&f, 1.0),
                    tm(&b, 0.5),
                    tm(&b, 0.8),
                    tm(&b, 1.0),
                    inl(&f, 0.01),
                    inl(&f, 0.02),
                    inl(&f, 0.05),
                    nagree,
                    fr,
                    skel,
                    landmark_error(&cases[i], &cases[j], &a.transform)
                );
            }
            out
        })
        .collect();
    let mut text = String::from("src,tgt,class,cand,path,drms,f50,f80,f90,f100,b50,b80,b100,in01,in02,in05,nagree,feat,skel,err\n");
    for r in rows {
        text.push_str(&r);
    }
    std::fs::write(path, text).expect("write dump");
    eprintln!("wrote {path}");
}
