//! Segmentation metrics of the Princeton benchmark (Chen, Golovinskiy &
//! Funkhouser, *A Benchmark for 3D Mesh Segmentation*, SIGGRAPH 2009; see
//! docs/benchmark.md#segmentation-metrics). The inside test that scores
//! curve-skeletons (docs/benchmark.md#inside-test) is
//! [`crate::inside`].
//!
//! A *face segmentation* is one label per face of a [`TriMesh`]: a `&[u32]`
//! whose `i`-th entry is the segment of triangle `i`. Labels are arbitrary
//! (they need not be `0..k`, nor contiguous); the count- and area-based
//! metrics first relabel them to `0..k−1` ([`relabel`]) and the Cut
//! Discrepancy compares only label equality, so only the partition matters.
//!
//! | metric | function | weights | range |
//! |---|---|---|---|
//! | Cut Discrepancy | [`cut_discrepancy`] | Euclidean edge lengths, normalised by [`mean_radius`] | `≥ 0`, `None` when undefined |
//! | Hamming distance `Rm`, `Rf`, `HD` | [`hamming`] | face areas | `[0, 1]` |
//! | Rand index, as `1 − RI` | [`one_minus_rand_index`] | face counts | `[0, 1]` |
//! | GCE and LCE | [`consistency_error`] | face counts | `[0, 1]` |
//!
//! All are *distances*: 0 for identical segmentations. The first argument is
//! the computed segmentation `S1` and the second the reference (human) one
//! `S2`; only `Rm`/`Rf` depend on the order (`Rm(S1, S2) = Rf(S2, S1)`).
//!
//! To score one method against the ~11 human segmentations of a benchmark
//! mesh, build a [`MeshEvaluator`] once (it precomputes the edge graph, face
//! areas, the radius and, with [`MeshEvaluator::with_humans`], each human
//! side's cut vertices and cut-distance field) and call
//! [`MeshEvaluator::evaluate`]; [`score`] is the one-shot form for one pair.
//! How per-mesh scores become per-class means and `ALL` is not a metric but
//! a rule, [`crate::aggregation`].
//!
//! Cost of one pair: O(F + E) for the count- and area-based metrics (a sparse
//! contingency table built with a counting sort, never a `k1 × k2` matrix nor
//! a hash map) plus one multi-source Dijkstra, O(E log V), for the Cut
//! Discrepancy.

// `dense` (relabelling) and `contingency` (the shared table) hold what the
// metric files need; this file only declares, re-exports and composes them.
mod consistency_error;
mod contingency;
mod cut_discrepancy;
mod dense;
mod hamming;
mod rand_index;

pub use consistency_error::{consistency_error, ConsistencyError};
pub use cut_discrepancy::{cut_discrepancy, mean_radius};
pub use dense::relabel;
pub use hamming::{hamming, Hamming};
pub use rand_index::one_minus_rand_index;

use bfg_mesh::TriMesh;
use contingency::Contingency;
use cut_discrepancy::{cut_vertices, distances_to, EdgeGraph};
use dense::Dense;

/// The scores of one computed segmentation against one reference (or, from
/// [`MeshEvaluator::evaluate`] and [`Scores::mean`], their means).
///
/// Every field is a distance: 0 means the two segmentations agree.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scores {
    /// Cut Discrepancy; `None` when undefined (one side has no cut, see
    /// [`cut_discrepancy`]).
    pub cd: Option<f64>,
    /// Hamming distance `(Rm + Rf) / 2`.
    pub hd: f64,
    /// Missing rate `Rm = D12 / A` (see [`hamming`]).
    pub rm: f64,
    /// False-alarm rate `Rf = D21 / A`.
    pub rf: f64,
    /// `1 − RI`, the Rand index stored as a distance.
    pub ri: f64,
    /// Global Consistency Error.
    pub gce: f64,
    /// Local Consistency Error.
    pub lce: f64,
}

impl Scores {
    /// The field-wise mean of `scores`; `cd` is the mean over the entries
    /// where it is defined and `None` when it is defined in none. An empty
    /// slice gives NaN in every other field.
    ///
    /// ```
    /// use bfg_eval::metrics::Scores;
    /// let a = Scores { cd: Some(1.0), hd: 0.2, rm: 0.1, rf: 0.3, ri: 0.4, gce: 0.1, lce: 0.0 };
    /// let b = Scores { cd: None, hd: 0.4, ..a };
    /// let m = Scores::mean(&[a, b]);
    /// assert_eq!(m.cd, Some(1.0));
    /// assert!((m.hd - 0.3).abs() < 1e-12);
    /// ```
    pub fn mean(scores: &[Scores]) -> Scores {
        let n = scores.len() as f64;
        let avg = |f: fn(&Scores) -> f64| scores.iter().map(f).sum::<f64>() / n;
        let cds: Vec<f64> = scores.iter().filter_map(|s| s.cd).collect();
        Scores {
            cd: (!cds.is_empty()).then(|| cds.iter().sum::<f64>() / cds.len() as f64),
            hd: avg(|s| s.hd),
            rm: avg(|s| s.rm),
            rf: avg(|s| s.rf),
            ri: avg(|s| s.ri),
            gce: avg(|s| s.gce),
            lce: avg(|s| s.lce),
        }
    }
}

/// All metrics of docs/benchmark.md#segmentation-metrics for a computed face segmentation against a
/// reference (human) one of `mesh`.
///
/// One-shot form of [`MeshEvaluator::score`]: it builds the per-mesh data
/// (edge graph, areas, radius) each call, O(F log F); prefer a
/// [`MeshEvaluator`] to score many segmentations of the same mesh.
///
/// # Panics
/// If `computed` or `human` does not have one label per face.
///
/// ```
/// use bfg_eval::metrics::score;
/// let mesh = bfg_mesh::shapes::tetrahedron();
/// let s = score(&mesh, &[0, 0, 1, 1], &[0, 0, 1, 1]);
/// assert_eq!(s.cd, Some(0.0));
/// assert_eq!((s.hd, s.ri, s.gce, s.lce), (0.0, 0.0, 0.0, 0.0));
/// // One segment: no cut, so the Cut Discrepancy is undefined.
/// assert_eq!(score(&mesh, &[5; 4], &[0, 0, 1, 1]).cd, None);
/// ```
pub fn score(mesh: &TriMesh, computed: &[u32], human: &[u32]) -> Scores {
    MeshEvaluator::new(mesh).score(computed, human)
}

/// A segmentation prepared for scoring: relabelled, with its cut vertices and
/// (when it has a cut) the graph distance of every vertex to that cut.
#[derive(Clone, Debug)]
struct Prepared {
    raw: Vec<u32>,
    dense: Dense,
    cut: Vec<u32>,
    dist: Option<Vec<f64>>,
}

/// Scores segmentations of one mesh, computing the per-mesh data once.
///
/// [`MeshEvaluator::new`] builds the mesh-edge graph with Euclidean edge
/// lengths, the edge → faces adjacency, the face areas and the radius `R`
/// (O(F log F)). [`MeshEvaluator::with_humans`] also prepares reference
/// segmentations: relabelling, cut vertices and the multi-source Dijkstra
/// field from their cut (one O(E log V) search each), so that
/// [`MeshEvaluator::evaluate`] costs one search for the computed side plus
/// O(F + E) per reference.
///
/// Memory: about `80 F + 8 V` bytes for the mesh data (on a closed manifold,
/// `E = 1.5 F`), plus at most `8 F + 12 V` per
/// prepared reference.
///
/// ```
/// use bfg_eval::metrics::MeshEvaluator;
/// let mesh = bfg_mesh::shapes::tetrahedron();
/// let humans = vec![vec![0, 0, 1, 1], vec![0, 1, 1, 1]];
/// let ev = MeshEvaluator::with_humans(&mesh, &humans);
/// let s = ev.evaluate(&[3, 3, 9, 9], &humans);
/// // The mean of a perfect match and a partial one.
/// assert!(s.hd > 0.0 && s.hd < 0.5);
/// assert_eq!(ev.evaluate(&[0, 1, 2, 3], &humans).rf, 0.0); // "Every" never over-segments
/// ```
#[derive(Clone, Debug)]
pub struct MeshEvaluator {
    faces: usize,
    areas: Vec<f64>,
    radius: f64,
    graph: EdgeGraph,
    humans: Vec<Prepared>,
}

impl MeshEvaluator {
    /// The per-mesh data of `mesh`, without references. Cost O(F log F).
    pub fn new(mesh: &TriMesh) -> MeshEvaluator {
        MeshEvaluator {
            faces: mesh.face_count(),
            areas: mesh.face_areas(),
            radius: mean_radius(mesh),
            graph: EdgeGraph::new(mesh),
            humans: Vec::new(),
        }
    }

    /// The per-mesh data of `mesh` and the prepared reference segmentations
    /// `humans` (cut vertices and cut-distance field of each): O(F log F)
    /// plus one Dijkstra, O(E log V), per reference.
    ///
    /// # Panics
    /// If a reference does not have one label per face.
    pub fn with_humans(mesh: &TriMesh, humans: &[Vec<u32>]) -> MeshEvaluator {
        let mut ev = MeshEvaluator::new(mesh);
        ev.humans = humans.iter().map(|h| ev.prepare(h, true)).collect();
        ev
    }

    /// Number of faces of the mesh.
    pub fn face_count(&self) -> usize {
        self.faces
    }

    /// The radius `R` of the mesh that normalises the Cut Discrepancy (see
    /// [`mean_radius`]).
    pub fn radius(&self) -> f64 {
        self.radius
    }

    fn prepare(&self, labels: &[u32], with_distances: bool) -> Prepared {
        assert_eq!(
            labels.len(),
            self.faces,
            "a segmentation needs one label per face ({} faces, {} labels)",
            self.faces,
            labels.len()
        );
        let dense = Dense::new(labels);
        let cut = cut_vertices(&self.graph, &dense.labels);
        let dist = (with_distances && !cut.is_empty()).then(|| distances_to(&self.graph, &cut));
        Prepared {
            raw: labels.to_vec(),
            dense,
            cut,
            dist,
        }
    }

    /// All metrics of `computed` against one reference `human`.
    /// Cost: two Dijkstra searches plus O(F + E).
    ///
    /// # Panics
    /// If either slice does not have one label per face.
    ///
    /// ```
    /// let mesh = bfg_mesh::shapes::tetrahedron();
    /// let ev = bfg_eval::metrics::MeshEvaluator::new(&mesh);
    /// let s = ev.score(&[0, 0, 0, 0], &[0, 0, 1, 1]);
    /// assert_eq!((s.cd, s.rm), (None, 0.0)); // one segment: nothing is missed, no cut
    /// ```
    pub fn score(&self, computed: &[u32], human: &[u32]) -> Scores {
        let c = self.prepare(computed, true);
        let h = self.prepare(human, true);
        self.score_prepared(&c, &h)
    }

    /// The mean scores of `computed` over the references `humans` (docs/benchmark.md#per-mesh:
    /// the per-mesh figure of the benchmark). The Cut Discrepancy is the mean
    /// over the pairs where it is defined, `None` if it is defined for none.
    ///
    /// A reference equal (label for label) to the one at the same position
    /// given to [`MeshEvaluator::with_humans`] reuses its prepared data;
    /// any other is prepared on the fly (one more Dijkstra search).
    /// With no reference every field is NaN and `cd` is `None`.
    ///
    /// # Panics
    /// If a slice does not have one label per face.
    ///
    /// ```
    /// use bfg_eval::metrics::MeshEvaluator;
    /// let mesh = bfg_mesh::shapes::tetrahedron();
    /// let humans = vec![vec![0, 0, 1, 1]];
    /// let ev = MeshEvaluator::with_humans(&mesh, &humans);
    /// assert_eq!(ev.evaluate(&[1, 1, 0, 0], &humans).ri, 0.0);
    /// ```
    pub fn evaluate(&self, computed: &[u32], humans: &[Vec<u32>]) -> Scores {
        let c = self.prepare(computed, true);
        let scores: Vec<Scores> = humans
            .iter()
            .enumerate()
            .map(|(k, h)| match self.humans.get(k) {
                Some(p) if p.raw == *h => self.score_prepared(&c, p),
                _ => self.score_prepared(&c, &self.prepare(h, true)),
            })
            .collect();
        Scores::mean(&scores)
    }

    fn score_prepared(&self, c: &Prepared, h: &Prepared) -> Scores {
        let table = Contingency::new(&c.dense, &h.dense, Some(&self.areas));
        let hm = hamming::from_table(&table);
        let ce = consistency_error::from_table(&table);
        let cd = match (&c.dist, &h.dist) {
            (Some(dc), Some(dh)) => {
                cut_discrepancy::from_fields(&c.cut, dh, &h.cut, dc, self.radius)
            }
            _ => None,
        };
        Scores {
            cd,
            hd: hm.hd,
            rm: hm.rm,
            rf: hm.rf,
            ri: rand_index::from_table(&table),
            gce: ce.gce,
            lce: ce.lce,
        }
    }
}

#[cfg(test)]
mod tests;
