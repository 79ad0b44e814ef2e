//! What the batch functions share: inputs that are meshes or paths, read in
//! parallel; failures kept per item (one bad file does not stop the others)
//! and turned into Python exceptions at the end; the thread pool; and
//! `bfg.segment_many`.

use std::path::PathBuf;
use std::sync::Arc;

use bfg_mesh::align::AlignError as RustAlignError;
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::{MeshError as RustMeshError, TriMesh};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use crate::analysis::Analysis;
use crate::errors::{align_error, bad_option, catch, internal, mesh_error};
use crate::mesh::Mesh;
use crate::options::analyse_options;

/// A mesh given to a function: a `bfg.Mesh` or a path to read.
pub enum Input {
    /// An existing mesh.
    Mesh(Arc<TriMesh>),
    /// A file, read without the GIL.
    Path(PathBuf),
}

/// Why one item of a batch failed, kept without the GIL.
pub enum Failure {
    /// Reading a mesh.
    Mesh(RustMeshError),
    /// The alignment refused a mesh (`what` names it) or the options.
    Align(Option<String>, RustAlignError),
    /// A panic of the library, caught.
    Internal(String),
    /// A copy of a mesh error shared by several pairs: its text only.
    MeshText(String),
}

impl Failure {
    /// The Python exception.
    pub fn into_py(self, py: Python<'_>) -> PyErr {
        match self {
            Failure::Mesh(e) => mesh_error(py, &e),
            Failure::Align(w, e) => align_error(w.as_deref(), &e),
            Failure::Internal(m) => internal(m),
            Failure::MeshText(m) => crate::errors::MeshError::new_err(m),
        }
    }

    /// A copy for a second pair that shares the failed mesh (a mesh error
    /// keeps its text, not its attributes).
    pub fn copy(&self) -> Failure {
        match self {
            Failure::Mesh(e) => Failure::MeshText(e.to_string()),
            Failure::Align(w, e) => Failure::Align(w.clone(), e.clone()),
            Failure::Internal(m) => Failure::Internal(m.clone()),
            Failure::MeshText(m) => Failure::MeshText(m.clone()),
        }
    }
}

/// `x` as an input: a `bfg.Mesh`, or a `str`/`os.PathLike` path.
pub fn input_of(x: &Bound<'_, PyAny>) -> PyResult<Input> {
    if let Ok(m) = x.cast::<Mesh>() {
        return Ok(Input::Mesh(Arc::clone(&m.get().inner)));
    }
    x.extract::<PathBuf>().map(Input::Path).map_err(|_| {
        PyTypeError::new_err(format!(
            "expected a bfg.Mesh or a path, got {}",
            x.get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })
}

/// The mesh of an input, reading a path (call without the GIL).
pub fn load(input: &Input) -> Result<Arc<TriMesh>, Failure> {
    match input {
        Input::Mesh(m) => Ok(Arc::clone(m)),
        Input::Path(p) => read_mesh(p, &ReadOptions::default())
            .map(Arc::new)
            .map_err(Failure::Mesh),
    }
}

/// A pool of `jobs` threads (`None` or 0: all cores).
pub fn pool(jobs: Option<usize>) -> PyResult<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .map_err(|e| internal(format!("cannot start the thread pool: {e}")))
}

/// `errors="raise"` (true) or `errors="return"` (false).
pub fn raise_mode(errors: &str) -> PyResult<bool> {
    match errors {
        "raise" => Ok(true),
        "return" => Ok(false),
        _ => Err(bad_option(format!(
            "errors={errors:?}: expected \"raise\" or \"return\""
        ))),
    }
}

/// The results as Python objects; the first failure raised when `raise`,
/// else each failure in its place as an exception instance.
pub fn collect<T: pyo3::PyClass + Into<pyo3::PyClassInitializer<T>>>(
    py: Python<'_>,
    results: Vec<Result<T, Failure>>,
    raise: bool,
) -> PyResult<Vec<Py<PyAny>>> {
    let mut out = Vec::with_capacity(results.len());
    for r in results {
        match r {
            Ok(v) => out.push(Py::new(py, v)?.into_any()),
            Err(f) => {
                let e = f.into_py(py);
                if raise {
                    return Err(e);
                }
                out.push(e.into_value(py).into_any());
            }
        }
    }
    Ok(out)
}

/// Analyses many meshes (``bfg.Mesh`` objects or paths) in parallel with
/// the same options, as ``bfg segment`` does for many files, and returns one
/// :class:`bfg.Analysis` per input, in order (``jobs`` threads, default all
/// cores). Files are read in parallel too. A failing input holds its
/// exception (``errors="return"``), or the first failure is raised after
/// all have run (``errors="raise"``, the default). Results do not depend on
/// ``jobs``.
#[pyfunction]
#[pyo3(signature = (meshes, faces = true, jobs = None, errors = "raise", **kwargs))]
pub fn analyse_many(
    py: Python<'_>,
    meshes: &Bound<'_, PyAny>,
    faces: bool,
    jobs: Option<usize>,
    errors: &str,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Vec<Py<PyAny>>> {
    let opts = analyse_options(faces, kwargs)?;
    let raise = raise_mode(errors)?;
    let inputs: Vec<Input> = meshes
        .try_iter()?
        .map(|x| input_of(&x?))
        .collect::<PyResult<_>>()?;
    let pool = pool(jobs)?;
    let results: Vec<Result<Analysis, Failure>> = py.detach(|| {
        pool.install(|| {
            inputs
                .par_iter()
                .map(|i| {
                    let mesh = load(i)?;
                    let r = catch(|| bfg_mesh::analyse::analyse(&mesh, &opts))
                        .map_err(Failure::Internal)?;
                    Ok(Analysis::new(mesh, opts, faces, r))
                })
                .collect()
        })
    });
    collect(py, results, raise)
}
