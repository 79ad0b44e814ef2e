//! Scoring one configuration on one prepared mesh: the seven metrics at
//! each resolution (labels carried to the original faces), the
//! between-resolution 1 − RI and the diagnosis columns, one [`Row`] a mesh;
//! and the benchmark's per-class-mean aggregation of the rows.

use bfg::SegmentMethod;
use bfg_eval::aggregation::Aggregation;
use bfg_eval::metrics::{one_minus_rand_index, Scores};
use bfg_mesh::resample::majority_to_parent;
use bfg_mesh::snap::{snap_boundaries, SnapOptions};
use bfg_mesh::write::face_labels_from_vertex_labels;

use crate::floor::{bands, bands_by, bbox, edge_cv, slabs};
use crate::prepare::{back, literal_structure, Item, Res};

/// Per mesh: the seven metrics at the original (CD as NaN when undefined),
/// 1 − RI, GCE, LCE of the 4× and ¼ copies, the two between-resolution
/// 1 − RI, the segment count at the original, and three `FLOOR`/`SEEDXFER`
/// figures: `rt` 1 − RI between the original's labels and their round trip
/// to the ¼ copy and back (nearest centroids both ways), `slab` the ¼
/// difference of four geometric slabs, `resx` the ¼ difference when the ¼
/// copy is seeded at the original's seeds (NaN without `SEEDXFER`), `band`
/// the ¼ difference of five bands of BFS levels from the vertex nearest the
/// bounding-box centre (a segmentation as coarse as the BFS metric), and
/// `sameq` 1 when the literal tip and junction counts agree at 1× and ¼,
/// `band4` the 4× difference of those bands, `gband` the ¼ difference of
/// five bands of geodesic (Dijkstra, Euclidean edge lengths) distance from
/// the same point, `cv` the coefficient of variation of the original's edge
/// lengths (0 for a perfectly uniform mesh), and `self4` the snap's own
/// 4×-vs-original difference (`SNAPSELF`).
pub const NAMES: [&str; 25] = [
    "CD", "HD", "Rm", "Rf", "RI", "GCE", "LCE", "RI4", "GCE4", "LCE4", "RIq", "GCEq", "LCEq",
    "res4", "resq", "segs", "rt", "slab", "resx", "band", "sameq", "band4", "gband", "cv", "self4",
];
pub const W: usize = NAMES.len();
/// One mesh's figures, in [`NAMES`] order.
pub type Row = [f64; W];

/// The face labels of `m` on `r` (snapped by `snap` if given), on
/// `r.input`'s faces.
pub fn labels(r: &Res, m: &SegmentMethod, snap: Option<&SnapOptions>) -> Vec<u32> {
    let s = bfg::segment_with_geometry(&r.graph, &r.bfg, r.mesh.positions(), m);
    let l = face_labels_from_vertex_labels(&r.mesh, &s.labels);
    back(
        r,
        match snap {
            Some(o) => snap_boundaries(&r.mesh, &l, o),
            None => l,
        },
    )
}

/// The [`Row`] of `m` (snapped by `snap`) on `it`; `snap_self` fills `self4`.
pub fn row(it: &Item, m: &SegmentMethod, snap: Option<&SnapOptions>, snap_self: bool) -> Row {
    let lo = labels(&it.orig, m, snap);
    let lf = majority_to_parent(&labels(&it.fine, m, snap), &it.parent, lo.len());
    let ls_c = labels(&it.simp, m, snap);
    let ls: Vec<u32> = it.near.iter().map(|&g| ls_c[g as usize]).collect();
    let rt: Vec<u32> = it
        .near
        .iter()
        .map(|&g| lo[it.back[g as usize] as usize])
        .collect();
    let (blo, bhi) = bbox(&it.orig.input);
    let sl_o = slabs(&it.orig.input, blo, bhi);
    let sl_c = slabs(&it.simp.input, blo, bhi);
    let sl_q: Vec<u32> = it.near.iter().map(|&g| sl_c[g as usize]).collect();
    let resx = it.xfer.as_ref().map_or(f64::NAN, |x| {
        let lx = labels(x, m, snap);
        let lx: Vec<u32> = it.near.iter().map(|&g| lx[g as usize]).collect();
        one_minus_rand_index(&lo, &lx)
    });
    let centre: [f64; 3] = std::array::from_fn(|k| (blo[k] + bhi[k]) / 2.0);
    let (band_o, at) = bands(&it.orig, centre);
    let (band_c, _) = bands(&it.simp, at);
    let band_q: Vec<u32> = it.near.iter().map(|&g| band_c[g as usize]).collect();
    let (band_f, _) = bands(&it.fine, at);
    let band_f = majority_to_parent(&band_f, &it.parent, lo.len());
    let (gband_o, _) = bands_by(&it.orig, at, true);
    let (gband_c, _) = bands_by(&it.simp, at, true);
    let gband_q: Vec<u32> = it.near.iter().map(|&g| gband_c[g as usize]).collect();
    let sameq = if literal_structure(&it.orig) == literal_structure(&it.simp) {
        1.0
    } else {
        0.0
    };
    let so: Scores = it.eval.evaluate(&lo, &it.humans);
    let sf = it.eval.evaluate(&lf, &it.humans);
    let ss = it.eval.evaluate(&ls, &it.humans);
    [
        so.cd.unwrap_or(f64::NAN),
        so.hd,
        so.rm,
        so.rf,
        so.ri,
        so.gce,
        so.lce,
        sf.ri,
        sf.gce,
        sf.lce,
        ss.ri,
        ss.gce,
        ss.lce,
        one_minus_rand_index(&lo, &lf),
        one_minus_rand_index(&lo, &ls),
        segs(&lo),
        one_minus_rand_index(&lo, &rt),
        one_minus_rand_index(&sl_o, &sl_q),
        resx,
        one_minus_rand_index(&band_o, &band_q),
        sameq,
        one_minus_rand_index(&band_o, &band_f),
        one_minus_rand_index(&gband_o, &gband_q),
        edge_cv(&it.orig),
        self4(it, m, snap, snap_self, &lo),
    ]
}

/// `SNAPSELF=1`: the snap's own resolution dependence, 1 − RI between the
/// snapped original (`lo`) and the unsnapped original's labels carried to
/// the 4× faces, snapped there and carried back (NaN without the env or a
/// snap). Zero when the snap makes the same cut of the same labels at both
/// resolutions, whatever the BFG does.
fn self4(
    it: &Item,
    m: &SegmentMethod,
    snap: Option<&SnapOptions>,
    snap_self: bool,
    lo: &[u32],
) -> f64 {
    let (Some(o), true) = (snap, snap_self) else {
        return f64::NAN;
    };
    let raw = labels(&it.orig, m, None);
    let lifted: Vec<u32> = it.parent.iter().map(|&f| raw[f as usize]).collect();
    let fine = snap_boundaries(&it.fine.mesh, &lifted, o);
    one_minus_rand_index(lo, &majority_to_parent(&fine, &it.parent, lo.len()))
}

fn segs(l: &[u32]) -> f64 {
    let mut v = l.to_vec();
    v.sort_unstable();
    v.dedup();
    v.len() as f64
}

/// The benchmark's rule ([`Aggregation::BENCHMARK`]), column by column:
/// the mean over each class's meshes where the column is defined (not NaN;
/// so CD over the meshes where it is defined), then over the classes where
/// it is defined at all, among those `keep` accepts.
pub fn aggregate(items: &[Item], per: &[Row], keep: &dyn Fn(&str) -> bool) -> Row {
    std::array::from_fn(|k| {
        let defined: Vec<(&str, f64)> = items
            .iter()
            .zip(per)
            .filter(|(it, p)| keep(&it.class) && !p[k].is_nan())
            .map(|(it, p)| (it.class.as_str(), p[k]))
            .collect();
        Aggregation::BENCHMARK.aggregate(&defined).all
    })
}
