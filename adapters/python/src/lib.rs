//! Python bindings of bfg, built by maturin into the native module
//! `bfg._bfg` of the Python package `bfg` (`python/bfg/`), an abi3 wheel
//! for CPython 3.10 and later. The package re-exports everything from here;
//! docs/python.md is the user's guide.
//!
//! Files: `errors.rs` (the exceptions), `options.rs` (keyword arguments →
//! library options, with the CLI's names), `mesh.rs` (`Mesh`, `read_mesh`,
//! `shape`), `analysis.rs` (`Analysis`, `Skeleton`), `batch.rs` (inputs,
//! per-item failures, `analyse_many`), `align.rs` (`align`, `align_many`,
//! `Alignment`), `network.rs` (the native halves of `bfg.summary`).
//! Every call that computes releases the GIL
//! (`Python::detach`, PyO3's new name of `allow_threads`); batch functions
//! run on a rayon pool.

mod align;
mod analysis;
mod batch;
mod errors;
mod mesh;
mod network;
mod options;

use numpy::{PyArray2, PyArrayMethods, PyReadonlyArray1};
use pyo3::prelude::*;

/// The colour of each label, as the CLI's coloured PLY and OBJ files use:
/// an (n, 3) uint8 array; -1 (unlabelled) is mid grey.
#[pyfunction]
fn segment_colors<'py>(
    py: Python<'py>,
    labels: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<u8>>> {
    let kw = pyo3::types::PyDict::new(py);
    kw.set_item("dtype", "int64")?;
    let arr = py
        .import("numpy")?
        .getattr("ascontiguousarray")?
        .call((labels,), Some(&kw))?;
    let labels: PyReadonlyArray1<'py, i64> = arr.extract().map_err(|_| {
        pyo3::exceptions::PyValueError::new_err("labels must be a one-dimensional integer array")
    })?;
    let l = labels.as_array();
    let flat: Vec<u8> = l
        .iter()
        .flat_map(|&x| {
            let label = u32::try_from(x).unwrap_or(u32::MAX);
            bfg_mesh::write::segment_color(label)
        })
        .collect();
    numpy::PyArray1::from_vec(py, flat).reshape([l.len(), 3])
}

#[pymodule]
fn _bfg(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("BfgError", py.get_type::<errors::BfgError>())?;
    m.add("MeshError", py.get_type::<errors::MeshError>())?;
    m.add("AlignError", py.get_type::<errors::AlignError>())?;
    m.add("NetworkError", py.get_type::<errors::NetworkError>())?;
    m.add_class::<mesh::Mesh>()?;
    m.add_class::<analysis::Analysis>()?;
    m.add_class::<analysis::Skeleton>()?;
    m.add_class::<align::Alignment>()?;
    m.add_function(wrap_pyfunction!(mesh::read_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(mesh::shape, m)?)?;
    m.add_function(wrap_pyfunction!(batch::analyse_many, m)?)?;
    m.add_function(wrap_pyfunction!(align::align, m)?)?;
    m.add_function(wrap_pyfunction!(align::align_many, m)?)?;
    m.add_function(wrap_pyfunction!(segment_colors, m)?)?;
    m.add_function(wrap_pyfunction!(network::_summary_edges, m)?)?;
    m.add_function(wrap_pyfunction!(network::_summary_file, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
