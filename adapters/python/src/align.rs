//! `bfg.align` and `bfg.align_many`: the library's rigid alignment
//! (`bfg_mesh::align`, feature `align`) with the transform as a 4×4 numpy
//! array and the diagnostics of `bfg align --json`.

use std::time::Instant;

use bfg_mesh::align::{align as rust_align, AlignOptions, Alignment as RustAlignment, Prepared};
use bfg_mesh::TriMesh;
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use rayon::prelude::*;

use crate::batch::{collect, input_of, load, pool, raise_mode, Failure, Input};
use crate::errors::catch;
use crate::options::{align_options, refine_name};

/// The result of :func:`bfg.align`: the transform that moves the source
/// onto the target and the diagnostics.
#[pyclass(frozen, module = "bfg")]
pub struct Alignment {
    a: RustAlignment,
    features: [usize; 2],
    diagonal: [f64; 2],
    skeleton: [&'static str; 2],
    seconds: f64,
    refine: &'static str,
}

#[pymethods]
impl Alignment {
    /// The 4×4 homogeneous transform (float64), source → target
    /// coordinates: ``target ≈ (T @ [*p, 1])[:3]`` for a source point ``p``.
    #[getter]
    fn transform<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        PyArray1::from_vec(py, self.a.transform.row_major().to_vec()).reshape([4, 4])
    }

    /// How the result was reached: ``"features"``, ``"degenerate-path"``
    /// or ``"fallback"`` (principal axes).
    #[getter]
    fn path(&self) -> &'static str {
        self.a.path.name()
    }

    /// dRMS of the chosen correspondence (None when features were not used).
    #[getter]
    fn drms(&self) -> Option<f64> {
        self.a.drms
    }

    /// The feature correspondences, (c, 2) int64 of (source, target) feature ids.
    #[getter]
    fn correspondences<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let c = &self.a.correspondences;
        let flat: Vec<i64> = c.iter().flat_map(|&(s, t)| [s as i64, t as i64]).collect();
        PyArray1::from_vec(py, flat).reshape([c.len(), 2])
    }

    /// Whether a reflection had to be repaired.
    #[getter]
    fn reflection_repaired(&self) -> bool {
        self.a.reflection_repaired
    }

    /// RMSE of the surface samples after refinement (None if not measured).
    #[getter]
    fn rmse(&self) -> Option<f64> {
        self.a.rmse
    }

    /// Fraction of source samples within 2 % of the target's diagonal.
    #[getter]
    fn inlier_fraction(&self) -> Option<f64> {
        self.a.inlier_fraction
    }

    /// The uniform scale of the transform (1 unless ``scale=True``).
    #[getter]
    fn scale(&self) -> f64 {
        self.a.transform.scale()
    }

    /// Wall-clock seconds: preparing both meshes and aligning.
    #[getter]
    fn seconds(&self) -> f64 {
        self.seconds
    }

    /// The diagnostics as ``bfg align --json`` writes them (``transform``
    /// row-major as 16 numbers; ``seconds`` is the total).
    fn as_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let a = &self.a;
        d.set_item("transform", a.transform.row_major().to_vec())?;
        d.set_item("path", a.path.name())?;
        d.set_item("drms", a.drms)?;
        let c: Vec<[u32; 2]> = a.correspondences.iter().map(|&(s, t)| [s, t]).collect();
        d.set_item("correspondences", PyList::new(py, c)?)?;
        d.set_item("reflection_repaired", a.reflection_repaired)?;
        d.set_item("rmse", a.rmse)?;
        d.set_item("inlier_fraction", a.inlier_fraction)?;
        d.set_item("score", a.score)?;
        d.set_item("scale", a.transform.scale())?;
        d.set_item("features", source_target(py, self.features)?)?;
        d.set_item("diagonal", source_target(py, self.diagonal)?)?;
        d.set_item("skeleton", source_target(py, self.skeleton)?)?;
        d.set_item("refine", self.refine)?;
        d.set_item("seconds", self.seconds)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        let opt = |x: Option<f64>| x.map_or("None".to_string(), |v| format!("{v:.6}"));
        format!(
            "bfg.Alignment(path={:?}, rmse={}, inlier_fraction={})",
            self.a.path.name(),
            opt(self.a.rmse),
            opt(self.a.inlier_fraction)
        )
    }
}

/// `{"source": x[0], "target": x[1]}`, as `bfg align --json` writes pairs.
fn source_target<'py, T: IntoPyObject<'py> + Copy>(
    py: Python<'py>,
    x: [T; 2],
) -> PyResult<Bound<'py, PyDict>> {
    let p = PyDict::new(py);
    p.set_item("source", x[0])?;
    p.set_item("target", x[1])?;
    Ok(p)
}

/// Prepares `mesh`, naming it `what` in errors.
fn prepare(mesh: &TriMesh, opts: &AlignOptions, what: &str) -> Result<Prepared, Failure> {
    catch(|| Prepared::new(mesh, opts))
        .map_err(Failure::Internal)?
        .map_err(|e| Failure::Align(Some(what.to_string()), e))
}

fn finish(
    s: &Prepared,
    t: &Prepared,
    opts: &AlignOptions,
    start: Instant,
) -> Result<Alignment, Failure> {
    let a = catch(|| rust_align(s, t, opts))
        .map_err(Failure::Internal)?
        .map_err(|e| Failure::Align(None, e))?;
    Ok(Alignment {
        a,
        features: [s.features().len(), t.features().len()],
        diagonal: [s.diagonal(), t.diagonal()],
        skeleton: [s.skeleton_shape().name(), t.skeleton_shape().name()],
        seconds: start.elapsed().as_secs_f64(),
        refine: refine_name(opts.refine),
    })
}

/// Aligns ``source`` onto ``target`` (each a :class:`bfg.Mesh` or a path)
/// from their BFG skeletons, as ``bfg align`` does with the same options,
/// and returns an :class:`bfg.Alignment`. The GIL is released while it runs.
#[pyfunction]
#[pyo3(signature = (source, target, refine = None, **kwargs))]
pub fn align(
    py: Python<'_>,
    source: &Bound<'_, PyAny>,
    target: &Bound<'_, PyAny>,
    refine: Option<String>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Alignment> {
    let opts = align_options(refine, kwargs)?;
    let s = input_of(source)?;
    let t = input_of(target)?;
    py.detach(move || {
        let start = Instant::now();
        let (ps, pt) = rayon::join(
            || load(&s).and_then(|m| prepare(&m, &opts, "source")),
            || load(&t).and_then(|m| prepare(&m, &opts, "target")),
        );
        finish(&ps?, &pt?, &opts, start)
    })
    .map_err(|f| f.into_py(py))
}

/// Aligns many ``(source, target)`` pairs (meshes or paths), as ``bfg
/// align-batch`` does: each distinct mesh (the same object, or equal paths)
/// is read and prepared once, in parallel, then the pairs run in parallel
/// (``jobs`` threads, default all cores). Returns one :class:`bfg.Alignment`
/// per pair, in order; a failing pair holds its exception
/// (``errors="return"``), or the first failure is raised after all have run
/// (``errors="raise"``, the default).
#[pyfunction]
#[pyo3(signature = (pairs, refine = None, jobs = None, errors = "raise", **kwargs))]
pub fn align_many(
    py: Python<'_>,
    pairs: &Bound<'_, PyAny>,
    refine: Option<String>,
    jobs: Option<usize>,
    errors: &str,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Vec<Py<PyAny>>> {
    let opts = align_options(refine, kwargs)?;
    let raise = raise_mode(errors)?;
    let mut keys: Vec<Py<PyAny>> = Vec::new();
    let mut inputs: Vec<Input> = Vec::new();
    let mut idx: Vec<[usize; 2]> = Vec::new();
    for p in pairs.try_iter()? {
        let (s, t): (Bound<'_, PyAny>, Bound<'_, PyAny>) = p?.extract()?;
        let mut pair = [0; 2];
        for (k, x) in [s, t].iter().enumerate() {
            let found = keys
                .iter()
                .position(|key| key.bind(py).is(x) || key.bind(py).eq(x).unwrap_or(false));
            pair[k] = match found {
                Some(i) => i,
                None => {
                    inputs.push(input_of(x)?);
                    keys.push(x.clone().unbind());
                    keys.len() - 1
                }
            };
        }
        idx.push(pair);
    }
    let pool = pool(jobs)?;
    let results: Vec<Result<Alignment, Failure>> = py.detach(|| {
        pool.install(|| {
            let start = Instant::now();
            let prepared: Vec<Result<Prepared, Failure>> = inputs
                .par_iter()
                .enumerate()
                .map(|(i, input)| {
                    load(input).and_then(|m| prepare(&m, &opts, &format!("mesh {i}")))
                })
                .collect();
            idx.par_iter()
                .map(|&[s, t]| match (&prepared[s], &prepared[t]) {
                    (Ok(ps), Ok(pt)) => finish(ps, pt, &opts, start),
                    (Err(e), _) | (_, Err(e)) => Err(e.copy()),
                })
                .collect()
        })
    });
    collect(py, results, raise)
}
