//! `bfg.Mesh`, `bfg.read_mesh` and the built-in shapes: a triangle mesh
//! shared with the library (`Arc<TriMesh>`, so analyses run on it without
//! the GIL and without a copy).

use std::path::PathBuf;
use std::sync::Arc;

use bfg_mesh::read::{read_mesh as rust_read_mesh, ReadOptions};
use bfg_mesh::{shapes, write, TriMesh};
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::analysis::{analyse_on, Analysis, Skeleton};
use crate::errors::{bad_option, mesh_error};
use crate::options::analyse_options;

/// A triangle mesh: ``vertices`` (n, 3) float64 and ``faces`` (m, 3) int.
///
/// Build one from arrays, ``bfg.Mesh(vertices, faces)`` (anything numpy
/// converts: trimesh's ``mesh.vertices, mesh.faces``, Open3D's
/// ``np.asarray(m.vertices), np.asarray(m.triangles)``), or read one with
/// :func:`bfg.read_mesh`. The arrays are copied once; the mesh is immutable.
/// Raises :class:`bfg.MeshError` for a NaN or infinite coordinate or a face
/// index out of range, ``ValueError`` for a wrong shape, ``TypeError`` for
/// non-integer faces.
#[pyclass(frozen, module = "bfg")]
pub struct Mesh {
    pub(crate) inner: Arc<TriMesh>,
}

impl Mesh {
    pub(crate) fn from_rust(mesh: TriMesh) -> Mesh {
        Mesh {
            inner: Arc::new(mesh),
        }
    }
}

pub(crate) fn as_array<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    dtype: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let np = py.import("numpy")?;
    let kw = PyDict::new(py);
    kw.set_item("dtype", dtype)?;
    np.getattr("ascontiguousarray")?.call((x,), Some(&kw))
}

fn shape_error(name: &str, shape: &[usize]) -> PyErr {
    PyValueError::new_err(format!("{name} must have shape (n, 3), got {:?}", shape))
}

#[pymethods]
impl Mesh {
    #[new]
    fn new(
        py: Python<'_>,
        vertices: &Bound<'_, PyAny>,
        faces: &Bound<'_, PyAny>,
    ) -> PyResult<Mesh> {
        let v = as_array(py, vertices, "float64")?;
        let v: PyReadonlyArray2<'_, f64> = v
            .extract()
            .map_err(|_| shape_error("vertices", &shape_of(&v)))?;
        if v.shape()[1] != 3 {
            return Err(shape_error("vertices", v.shape()));
        }
        let positions: Vec<[f64; 3]> = v
            .as_array()
            .rows()
            .into_iter()
            .map(|r| [r[0], r[1], r[2]])
            .collect();
        let np = py.import("numpy")?;
        let f0 = np.getattr("asarray")?.call1((faces,))?;
        let kind: String = f0.getattr("dtype")?.getattr("kind")?.extract()?;
        let size: usize = f0.getattr("size")?.extract()?;
        if size > 0 && kind != "i" && kind != "u" {
            return Err(PyTypeError::new_err(format!(
                "faces must be integers, got dtype {}",
                f0.getattr("dtype")?.str()?
            )));
        }
        let f = as_array(py, &f0, "int64")?;
        let f: PyReadonlyArray2<'_, i64> = f
            .extract()
            .map_err(|_| shape_error("faces", &shape_of(&f)))?;
        if f.shape()[1] != 3 {
            return Err(shape_error("faces", f.shape()));
        }
        let n = positions.len() as i64;
        let mut triangles = Vec::with_capacity(f.shape()[0]);
        for (i, r) in f.as_array().rows().into_iter().enumerate() {
            let t = [r[0], r[1], r[2]];
            if let Some(bad) = t.iter().find(|&&c| c < 0 || c >= n) {
                return Err(mesh_error(
                    py,
                    &bfg_mesh::MeshError::new(
                        bfg_mesh::MeshErrorKind::IndexOutOfRange,
                        None,
                        format!("face {i} has corner index {bad}, expected 0..{n}"),
                    ),
                ));
            }
            triangles.push([t[0] as u32, t[1] as u32, t[2] as u32]);
        }
        TriMesh::new(positions, triangles)
            .map(Mesh::from_rust)
            .map_err(|e| mesh_error(py, &e))
    }

    /// The vertex positions, a new (n, 3) float64 array.
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let flat: Vec<f64> = self.inner.positions().iter().flatten().copied().collect();
        PyArray1::from_vec(py, flat).reshape([self.inner.vertex_count(), 3])
    }

    /// The triangles, a new (m, 3) int64 array of vertex indices.
    #[getter]
    fn faces<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let flat: Vec<i64> = self
            .inner
            .triangles()
            .iter()
            .flatten()
            .map(|&i| i as i64)
            .collect();
        PyArray1::from_vec(py, flat).reshape([self.inner.face_count(), 3])
    }

    /// Number of vertices.
    #[getter]
    fn n_vertices(&self) -> usize {
        self.inner.vertex_count()
    }

    /// Number of faces.
    #[getter]
    fn n_faces(&self) -> usize {
        self.inner.face_count()
    }

    fn __repr__(&self) -> String {
        format!(
            "bfg.Mesh({} vertices, {} faces)",
            self.inner.vertex_count(),
            self.inner.face_count()
        )
    }

    /// The mesh report, as ``bfg info --json`` prints it (without ``input``):
    /// vertices, faces, edges, components, genus (None unless every component
    /// is closed, manifold and orientable), genus_per_component,
    /// boundary_edges, non_manifold_edges, isolated_vertices,
    /// degenerate_faces, duplicate_positions. O(V + F).
    fn report<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let mesh = Arc::clone(&self.inner);
        let r = py.detach(move || bfg_mesh::report::report(&mesh));
        let d = PyDict::new(py);
        d.set_item("vertices", r.vertices)?;
        d.set_item("faces", r.faces)?;
        d.set_item("edges", r.edges)?;
        d.set_item("components", r.components)?;
        d.set_item("genus", r.genus_total())?;
        d.set_item("genus_per_component", PyList::new(py, &r.genus)?)?;
        d.set_item("boundary_edges", r.boundary_edges)?;
        d.set_item("non_manifold_edges", r.non_manifold_edges)?;
        d.set_item("isolated_vertices", r.isolated_vertices)?;
        d.set_item("degenerate_faces", r.degenerate_faces)?;
        d.set_item("duplicate_positions", r.duplicate_positions)?;
        d.set_item("closed_manifold", r.is_closed_manifold())?;
        Ok(d)
    }

    /// The full analysis (AutoBFG/TopoBFG, segmentation, skeleton) with the
    /// options of ``bfg segment``; see :class:`bfg.Analysis`. The GIL is
    /// released while it runs. Cost O(V + F).
    #[pyo3(signature = (faces = false, **kwargs))]
    fn analyse(
        &self,
        py: Python<'_>,
        faces: bool,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Analysis> {
        let opts = analyse_options(faces, kwargs)?;
        analyse_on(py, &self.inner, opts, faces)
    }

    /// One segment label per face (``faces=True``, identical to the ``.seg``
    /// file of ``bfg segment --faces`` with the same options) or per vertex
    /// (``faces=False``, the ``.labels`` file), as an int64 array.
    #[pyo3(signature = (faces = true, **kwargs))]
    fn segment<'py>(
        &self,
        py: Python<'py>,
        faces: bool,
        kwargs: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyArray1<i64>>> {
        let opts = analyse_options(faces, kwargs)?;
        let a = analyse_on(py, &self.inner, opts, faces)?;
        Ok(a.labels_array(py))
    }

    /// The curve-skeleton (what ``bfg skeleton`` writes) with the same
    /// options; see :class:`bfg.Skeleton`.
    #[pyo3(signature = (faces = false, **kwargs))]
    fn skeleton(
        &self,
        py: Python<'_>,
        faces: bool,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Skeleton> {
        let opts = analyse_options(faces, kwargs)?;
        Ok(analyse_on(py, &self.inner, opts, faces)?.skeleton_object())
    }

    /// Writes the mesh as ``.ply`` (binary) or ``.obj`` by extension.
    /// Raises :class:`bfg.MeshError` naming the file when it cannot be
    /// written.
    fn write(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        if ext != "ply" && ext != "obj" {
            return Err(bad_option(format!(
                "{}: cannot write {ext:?} (expected .ply or .obj)",
                path.display()
            )));
        }
        let mesh = Arc::clone(&self.inner);
        let p = path.clone();
        py.detach(move || -> Result<(), bfg_mesh::MeshError> {
            let mut w = write::create(&p)?;
            let io = if ext == "ply" {
                write::write_ply(&mut w, &mesh)
            } else {
                write::write_obj(&mut w, &mesh)
            };
            io.and_then(|_| std::io::Write::flush(&mut w)).map_err(|e| {
                bfg_mesh::MeshError::new(
                    bfg_mesh::MeshErrorKind::Io,
                    None,
                    format!("cannot write: {e}"),
                )
                .with_path(&p)
            })
        })
        .map_err(|e| mesh_error(py, &e))
    }
}

pub(crate) fn shape_of(x: &Bound<'_, PyAny>) -> Vec<usize> {
    x.getattr("shape")
        .and_then(|s| s.extract())
        .unwrap_or_default()
}

/// Reads a mesh file: ``.off``, ``.obj``, ``.ply`` (ASCII or binary) or
/// ``.stl``, by extension. ``weld=True`` merges vertices with identical
/// positions (STL always is). Raises :class:`bfg.MeshError` naming the
/// file, the line or byte offset and what was expected.
#[pyfunction]
#[pyo3(signature = (path, weld = false))]
pub fn read_mesh(py: Python<'_>, path: PathBuf, weld: bool) -> PyResult<Mesh> {
    py.detach(|| rust_read_mesh(&path, &ReadOptions { weld }))
        .map(Mesh::from_rust)
        .map_err(|e| mesh_error(py, &e))
}

/// The largest vertex budget of the built-in shapes (10⁷).
const MAX_SIZE: usize = 10_000_000;

fn size_ok(size: usize) -> PyResult<usize> {
    if size > MAX_SIZE {
        return Err(bad_option(format!("size={size}: at most {MAX_SIZE}")));
    }
    Ok(size)
}

/// A built-in example mesh, closed and manifold (the library's
/// ``bfg_mesh::shapes``): ``"figure"`` (an articulated figure: torso, head,
/// arms, legs), ``"star"`` (a flat star with ``arms`` arms), ``"double_torus"``
/// (genus 2), each with about ``size`` vertices; ``"icosphere"``
/// (``subdivisions``), ``"torus"``, ``"tetrahedron"``.
#[pyfunction]
#[pyo3(signature = (name, size = 5000, arms = 5, subdivisions = 3))]
pub fn shape(name: &str, size: usize, arms: usize, subdivisions: u32) -> PyResult<Mesh> {
    let m = match name {
        "figure" => shapes::figure(size_ok(size)?),
        "star" => {
            if !(1..=64).contains(&arms) {
                return Err(bad_option(format!("arms={arms}: expected 1..=64")));
            }
            shapes::star(arms, size_ok(size)?)
        }
        "double_torus" => shapes::double_torus(size_ok(size)?),
        "icosphere" => {
            if subdivisions > 9 {
                return Err(bad_option(format!(
                    "subdivisions={subdivisions}: at most 9 (2.6 million vertices)"
                )));
            }
            shapes::icosphere(subdivisions)
        }
        "torus" => shapes::torus(48, 16, 2.0, 0.5),
        "tetrahedron" => shapes::tetrahedron(),
        _ => {
            return Err(bad_option(format!(
                "unknown shape {name:?}: expected \"figure\", \"star\", \"double_torus\", \
                 \"icosphere\", \"torus\" or \"tetrahedron\""
            )))
        }
    };
    Ok(Mesh::from_rust(m))
}
