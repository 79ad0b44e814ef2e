//! `bfg.Analysis` and `bfg.Skeleton`: what `bfg_mesh::analyse::analyse`
//! computes, as numpy arrays and dicts.

use std::sync::Arc;

use bfg::{FrontKind, SegmentMethod};
use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain, MeshAnalysis, Method};
use bfg_mesh::{write, TriMesh};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{catch, internal};

/// Runs the analysis on `mesh` without the GIL.
pub fn analyse_on(
    py: Python<'_>,
    mesh: &Arc<TriMesh>,
    opts: AnalyseOptions,
    faces: bool,
) -> PyResult<Analysis> {
    let m = Arc::clone(mesh);
    let result = py
        .detach(move || catch(|| analyse(&m, &opts)))
        .map_err(internal)?;
    Ok(Analysis::new(Arc::clone(mesh), opts, faces, result))
}

/// The result of :meth:`bfg.Mesh.analyse`: the final BFG, the segmentation
/// and the skeleton of one mesh with one set of options.
#[pyclass(frozen, module = "bfg")]
pub struct Analysis {
    mesh: Arc<TriMesh>,
    opts: AnalyseOptions,
    faces: bool,
    result: Arc<MeshAnalysis>,
    /// Labels of what was asked for: per face with `faces`, else per vertex.
    labels: Vec<u32>,
}

impl Analysis {
    pub(crate) fn new(
        mesh: Arc<TriMesh>,
        opts: AnalyseOptions,
        faces: bool,
        result: MeshAnalysis,
    ) -> Analysis {
        let labels = if faces {
            result.face_labels(&mesh, opts.domain)
        } else {
            result.segmentation.labels.clone()
        };
        Analysis {
            mesh,
            opts,
            faces,
            result: Arc::new(result),
            labels,
        }
    }

    pub(crate) fn labels_array<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        labels_to_array(py, &self.labels)
    }

    pub(crate) fn skeleton_object(&self) -> Skeleton {
        Skeleton {
            result: Arc::clone(&self.result),
        }
    }
}

/// Labels as int64, unlabelled (`u32::MAX`) as -1.
pub fn labels_to_array<'py>(py: Python<'py>, labels: &[u32]) -> Bound<'py, PyArray1<i64>> {
    let v: Vec<i64> = labels
        .iter()
        .map(|&l| if l == u32::MAX { -1 } else { l as i64 })
        .collect();
    PyArray1::from_vec(py, v)
}

fn kind_name(k: FrontKind) -> &'static str {
    match k {
        FrontKind::Lone => "lone",
        FrontKind::Cap => "cap",
        FrontKind::Pipe => "pipe",
        FrontKind::Junction => "junction",
    }
}

#[pymethods]
impl Analysis {
    /// Segment labels (int64): one per face when analysed with
    /// ``faces=True`` (the ``.seg`` file of ``bfg segment --faces``), else
    /// one per vertex (the ``.labels`` file). -1 marks an element the BFG
    /// did not reach (never on a mesh without isolated vertices).
    #[getter]
    fn labels<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        self.labels_array(py)
    }

    /// Per-face labels, whatever the domain (vertex labels by corner
    /// majority, ties to the smallest).
    #[getter]
    fn face_labels<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        labels_to_array(py, &self.result.face_labels(&self.mesh, self.opts.domain))
    }

    /// Number of segments.
    #[getter]
    fn n_segments(&self) -> usize {
        self.result.segmentation.segment_count()
    }

    /// The kind of each segment: ``"tip"``, ``"junction"`` or ``"body"``.
    #[getter]
    fn segment_kinds(&self) -> Vec<String> {
        self.result
            .segmentation
            .kinds
            .iter()
            .map(|k| format!("{k:?}").to_lowercase())
            .collect()
    }

    /// The curve-skeleton.
    #[getter]
    fn skeleton(&self) -> Skeleton {
        self.skeleton_object()
    }

    /// Wall-clock seconds of the analysis (graph building included).
    #[getter]
    fn seconds(&self) -> f64 {
        self.result.seconds
    }

    /// The numbers of the JSON summary ``bfg segment`` writes (without
    /// ``input``, the mesh report's fields and the timings): domain, method,
    /// seed, tips, segmentation, fronts, junctions, caps, pipes, lone,
    /// bfg_loops, distill_rounds, final_is_primer, primer_seeds, segments,
    /// segment_kinds, skeleton_nodes, skeleton_edges, skeleton_loops.
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let a = &self.result;
        let o = &self.opts;
        let b = &a.analysis.bfg;
        let [lone, caps, pipes, junctions] = b.kind_counts();
        let [tip, junction, body] = a.segmentation.kind_counts();
        let d = PyDict::new(py);
        d.set_item(
            "domain",
            match o.domain {
                Domain::Vertices => "vertices".to_string(),
                Domain::Faces(k) => format!("faces ({} dual)", k.name()),
            },
        )?;
        d.set_item("method", o.method.name())?;
        d.set_item(
            "seed",
            match o.method {
                Method::Topo(s) => Some(s),
                Method::Auto => None,
            },
        )?;
        d.set_item("tips", o.seeding.tips.name())?;
        d.set_item("segmentation", o.segment.name())?;
        d.set_item(
            "absorb_junctions",
            o.segment == SegmentMethod::AbsorbJunctions,
        )?;
        d.set_item("fronts", b.front_count())?;
        d.set_item("junctions", junctions)?;
        d.set_item("caps", caps)?;
        d.set_item("pipes", pipes)?;
        d.set_item("lone", lone)?;
        d.set_item("bfg_loops", b.loops())?;
        d.set_item("distill_rounds", a.analysis.distill_rounds)?;
        let comps = &a.analysis.components;
        d.set_item(
            "final_is_primer",
            comps.iter().map(|c| c.final_is_primer).collect::<Vec<_>>(),
        )?;
        d.set_item(
            "primer_seeds",
            comps.iter().map(|c| c.primer_seed).collect::<Vec<_>>(),
        )?;
        d.set_item("segments", a.segmentation.segment_count())?;
        let kinds = PyDict::new(py);
        kinds.set_item("tip", tip)?;
        kinds.set_item("junction", junction)?;
        kinds.set_item("body", body)?;
        d.set_item("segment_kinds", kinds)?;
        d.set_item("skeleton_nodes", a.skeleton.node_count())?;
        d.set_item("skeleton_edges", a.skeleton.edges().len())?;
        d.set_item("skeleton_loops", a.skeleton.loops())?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "bfg.Analysis({} segments per {}, skeleton of {} nodes)",
            self.result.segmentation.segment_count(),
            if self.faces { "face" } else { "vertex" },
            self.result.skeleton.node_count()
        )
    }
}

/// A BFG curve-skeleton: one node per front of the final BFG, placed at the
/// front's centroid and smoothed, with edges between adjacent fronts, plus
/// one node per loop bridge (`loop_bridges`, docs/skeleton.md#loop-bridges).
#[pyclass(frozen, module = "bfg")]
pub struct Skeleton {
    result: Arc<MeshAnalysis>,
}

#[pymethods]
impl Skeleton {
    /// Node positions, (k, 3) float64.
    #[getter]
    fn positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let s = &self.result.skeleton;
        let flat: Vec<f64> = s.positions().iter().flatten().copied().collect();
        PyArray1::from_vec(py, flat).reshape([s.node_count(), 3])
    }

    /// Edges as node index pairs, (e, 2) int64.
    #[getter]
    fn edges<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let s = &self.result.skeleton;
        let flat: Vec<i64> = s.edges().iter().flatten().map(|&i| i as i64).collect();
        PyArray1::from_vec(py, flat).reshape([s.edges().len(), 2])
    }

    /// The kind of each node: ``"lone"``, ``"cap"`` (the end of an
    /// appendage), ``"pipe"`` or ``"junction"`` (where appendages meet).
    #[getter]
    fn kinds(&self) -> Vec<&'static str> {
        self.result
            .skeleton
            .kinds()
            .iter()
            .map(|&k| kind_name(k))
            .collect()
    }

    /// The kind of each node as the code the skeleton PLY stores: 0 lone,
    /// 1 cap, 2 pipe, 3 junction (uint8).
    #[getter]
    fn kind_codes<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u8>> {
        let v: Vec<u8> = self
            .result
            .skeleton
            .kinds()
            .iter()
            .map(|&k| write::kind_code(k))
            .collect();
        PyArray1::from_vec(py, v)
    }

    /// The radius of each node (mean distance of its front's vertices to
    /// the node), float64.
    #[getter]
    fn radii<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.result.skeleton.radii().to_vec())
    }

    /// Number of nodes.
    #[getter]
    fn n_nodes(&self) -> usize {
        self.result.skeleton.node_count()
    }

    /// Number of independent cycles (E − V + components).
    #[getter]
    fn loops(&self) -> usize {
        self.result.skeleton.loops()
    }

    /// Total edge length.
    #[getter]
    fn length(&self) -> f64 {
        self.result.skeleton.total_length()
    }

    fn __repr__(&self) -> String {
        let s = &self.result.skeleton;
        format!(
            "bfg.Skeleton({} nodes, {} edges, {} loops)",
            s.node_count(),
            s.edges().len(),
            s.loops()
        )
    }
}
