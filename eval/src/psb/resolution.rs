//! The resolution test of `psb-bench --resolution` (docs/benchmark.md#resolution):
//! every variant also run on two resampled copies of each mesh — the midpoint
//! subdivision (4× the faces, the same surface) and a simplification to
//! about ¼ of the faces ([`Simplifier::Uniform`] by default, meshoptimizer's
//! [`Simplifier::Meshopt`] on request) — with the labels carried back to
//! the original faces, scored there against the humans, and compared with
//! the variant's own segmentation of the original (1 − RI).
//!
//! Fine labels go to the original faces by majority of each face's four
//! children ([`majority_to_parent`]); the simplified copy's labels go to
//! every original face from the simplified face whose centroid is nearest
//! ([`nearest_faces`]).

use bfg_mesh::analyse::{analyse, AnalyseOptions};
use bfg_mesh::resample::{
    coarsen, majority_to_parent, nearest_faces, subdivide_midpoint, Simplifier,
};
use bfg_mesh::TriMesh;

use crate::aggregation::Aggregation;
use crate::metrics::{one_minus_rand_index, MeshEvaluator, Scores};
use crate::psb::error::BenchError;
use crate::psb::methods::Variant;
use crate::psb::run::MeshResult;

/// The resampled copies, in output order.
pub const COPIES: [&str; 2] = ["4x", "quarter"];

/// What the resolution test measured on one mesh, per copy ([`COPIES`]
/// order) and per variant (variant order).
#[derive(Clone, Debug, PartialEq)]
pub struct ResolutionRecord {
    /// Faces of each copy.
    pub faces: [usize; 2],
    /// The copy's segmentation, carried to the original faces, against the
    /// humans (mean over them).
    pub scores: [Vec<Scores>; 2],
    /// 1 − RI between the copy's carried segmentation and the variant's
    /// segmentation of the original.
    pub vs_original: [Vec<f64>; 2],
}

/// The labels of `opts` on `copy`, carried to the original's faces by `carry`.
fn carried(copy: &TriMesh, opts: &AnalyseOptions, carry: &dyn Fn(&[u32]) -> Vec<u32>) -> Vec<u32> {
    let a = analyse(copy, opts);
    carry(&a.face_labels(copy, opts.domain))
}

/// Runs every variant on the two copies of `mesh` and scores them;
/// `original[k]` are variant `k`'s face labels on `mesh`; `coarse` makes
/// the ¼-faces copy ([`coarsen`]). Cost: the
/// subdivision and simplification (O(F log F)), one analysis per variant
/// on each copy (the 4× copy about four times the original's), and one
/// scoring per variant and copy on the original's evaluator.
///
/// # Errors
/// When the subdivided mesh would exceed the mesh limits.
pub fn measure(
    mesh: &TriMesh,
    ev: &MeshEvaluator,
    humans: &[Vec<u32>],
    variants: &[Variant],
    original: &[Vec<u32>],
    coarse: Simplifier,
) -> Result<ResolutionRecord, BenchError> {
    let fine = subdivide_midpoint(mesh).map_err(|e| BenchError::new(e.to_string()))?;
    let coarse = coarsen(mesh, mesh.face_count() / 4, coarse);
    let near = nearest_faces(&coarse, mesh);
    let n = mesh.face_count();
    let up = |l: &[u32]| majority_to_parent(l, &fine.parent, n);
    let down = |l: &[u32]| near.iter().map(|&g| l[g as usize]).collect::<Vec<u32>>();
    let mut scores = [Vec::new(), Vec::new()];
    let mut vs = [Vec::new(), Vec::new()];
    for (v, orig) in variants.iter().zip(original) {
        for (c, labels) in [
            carried(&fine.mesh, &v.options, &up),
            carried(&coarse, &v.options, &down),
        ]
        .into_iter()
        .enumerate()
        {
            scores[c].push(ev.evaluate(&labels, humans));
            vs[c].push(one_minus_rand_index(orig, &labels));
        }
    }
    Ok(ResolutionRecord {
        faces: [fine.mesh.face_count(), coarse.face_count()],
        scores,
        vs_original: vs,
    })
}

/// One variant's aggregated resolution figures.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolutionRow {
    /// Variant name.
    pub method: String,
    /// `ALL` scores at the original resolution, then on each copy.
    pub all: [Scores; 3],
    /// `ALL` 1 − RI between each copy's segmentation and the original's.
    pub vs_original: [f64; 2],
}

/// Aggregates the resolution records of `results` (those that have one)
/// by `rule`, one row per variant. Cost O(variants · meshes · log meshes).
pub fn resolution_rows(
    results: &[MeshResult],
    variants: &[Variant],
    rule: Aggregation,
) -> Vec<ResolutionRow> {
    let with: Vec<(&MeshResult, &ResolutionRecord)> = results
        .iter()
        .filter_map(|r| r.resolution.as_ref().map(|x| (r, x)))
        .collect();
    (0..variants.len())
        .map(|k| {
            let s = |f: &dyn Fn(&MeshResult, &ResolutionRecord) -> Scores| {
                let per: Vec<(&str, Scores)> = with
                    .iter()
                    .map(|(r, x)| (r.class.as_str(), f(r, x)))
                    .collect();
                rule.aggregate(&per).all
            };
            let d = |c: usize| {
                let per: Vec<(&str, f64)> = with
                    .iter()
                    .map(|(r, x)| (r.class.as_str(), x.vs_original[c][k]))
                    .collect();
                rule.aggregate(&per).all
            };
            ResolutionRow {
                method: variants[k].name.clone(),
                all: [
                    s(&|r, _| r.scores[k]),
                    s(&|_, x| x.scores[0][k]),
                    s(&|_, x| x.scores[1][k]),
                ],
                vs_original: [d(0), d(1)],
            }
        })
        .collect()
}

fn cd(s: &Scores) -> String {
    s.cd.map_or(String::new(), |c| format!("{c:.6}"))
}

/// `resolution.csv`: `method,copy,CD,HD,Rm,Rf,RI,GCE,LCE,RI_vs_original`
/// (RI = 1 − RI; copy `original`, `4x` or `quarter`; the last column empty
/// for the original).
pub fn resolution_csv(rows: &[ResolutionRow]) -> String {
    let mut out = String::from("method,copy,CD,HD,Rm,Rf,RI,GCE,LCE,RI_vs_original\n");
    for r in rows {
        for (c, name) in ["original", COPIES[0], COPIES[1]].iter().enumerate() {
            let s = &r.all[c];
            let vs = if c == 0 {
                String::new()
            } else {
                format!("{:.6}", r.vs_original[c - 1])
            };
            out.push_str(&format!(
                "{},{name},{},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{vs}\n",
                r.method,
                cd(s),
                s.hd,
                s.rm,
                s.rf,
                s.ri,
                s.gce,
                s.lce
            ));
        }
    }
    out
}

/// `resolution.md`: per variant, 1 − RI against the humans at each
/// resolution and between each copy's segmentation and the original's.
pub fn resolution_md(rows: &[ResolutionRow], meshes: usize, coarse: Simplifier) -> String {
    let mut out = format!(
        "# Resolution test ({meshes} meshes)\n\n\
         Each variant on the original, its midpoint subdivision (4×) and a ¼-faces \
         simplification (`--coarse {}`); labels carried to the original faces (majority of the children; \
         nearest face centroid). 1 − RI against the humans, ALL (mean of class means), and \
         1 − RI between each copy's segmentation and the original's.\n\n\
         | method | original | 4× | ¼ | 4× vs original | ¼ vs original |\n|---|---:|---:|---:|---:|---:|\n",
        coarse.name()
    );
    for r in rows {
        out.push_str(&format!(
            "| {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |\n",
            r.method, r.all[0].ri, r.all[1].ri, r.all[2].ri, r.vs_original[0], r.vs_original[1]
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::psb::methods::variants;

    #[test]
    fn a_torus_measured_at_three_resolutions() {
        let mesh = bfg_mesh::shapes::torus(40, 16, 2.0, 0.6);
        let f = mesh.face_count();
        let humans = vec![(0..f as u32)
            .map(|i| u32::from(i < f as u32 / 2))
            .collect::<Vec<_>>()];
        let ev = MeshEvaluator::with_humans(&mesh, &humans);
        let vs: Vec<Variant> = variants(0)
            .into_iter()
            .filter(|v| v.name == "auto-primal" || v.name == "auto-primal-refine")
            .collect();
        let original: Vec<Vec<u32>> = vs
            .iter()
            .map(|v| analyse(&mesh, &v.options).face_labels(&mesh, v.options.domain))
            .collect();
        for coarse in [Simplifier::Meshopt, Simplifier::Uniform] {
            let r = measure(&mesh, &ev, &humans, &vs, &original, coarse).unwrap();
            assert_eq!(r.faces[0], 4 * f);
            assert!(r.faces[1] <= f / 4 + 8, "{}", r.faces[1]);
            check(&r, &original);
        }
        let md = resolution_md(&[], 1, Simplifier::Uniform);
        assert!(md.contains("(`--coarse uniform`)"), "{md}");
    }

    fn check(r: &ResolutionRecord, original: &[Vec<u32>]) {
        for c in 0..2 {
            assert_eq!(r.scores[c].len(), 2);
            for k in 0..2 {
                let d = r.vs_original[c][k];
                assert!((0.0..=1.0).contains(&d));
                // Scoring the original's own labels against themselves is 0.
                assert_eq!(one_minus_rand_index(&original[k], &original[k]), 0.0);
                assert!((0.0..=1.0).contains(&r.scores[c][k].ri));
            }
        }
    }
}
