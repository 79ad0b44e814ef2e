//! The Python exceptions of the module and the conversions from the Rust
//! errors: every message is the library's own `Display` text (file, line or
//! byte offset, what was expected), and the parts are attributes.

use bfg_mesh::align::AlignError as RustAlignError;
use bfg_mesh::{Location, MeshError as RustMeshError};
use pyo3::exceptions::{PyException, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    bfg,
    BfgError,
    PyException,
    "Base class of the errors raised by bfg."
);
pyo3::create_exception!(
    bfg,
    MeshError,
    BfgError,
    "A mesh could not be read, written or built.\n\n\
     ``str(e)`` is the library's message, e.g. ``'a.off:line 3: file ends after 1 of 3 \
     vertices'``. Attributes: ``path`` (str or None), ``line`` (1-based, text files), \
     ``offset`` (0-based byte, binary files), ``kind`` (e.g. ``'unexpected end of data'``) \
     and ``reason`` (the message without path and place)."
);
pyo3::create_exception!(
    bfg,
    AlignError,
    BfgError,
    "An alignment input was refused (empty mesh, no faces, zero area, an \
     option out of range); ``str(e)`` says which."
);

pyo3::create_exception!(
    bfg,
    NetworkError,
    BfgError,
    "A network could not be read or built.\n\n\
     ``str(e)`` is the library's message, e.g. ``'a.edges: line 2 (byte 4): expected two \
     vertex ids'``. Attributes: ``path`` (str or None), ``line`` (1-based), ``offset`` \
     (0-based byte) and ``reason`` (the message without path and place)."
);

/// The Python exception for a network reader's error, with its parts as
/// attributes.
pub fn network_error(py: Python<'_>, e: &bfg_network::ReadError) -> PyErr {
    let err = NetworkError::new_err(e.to_string());
    let value = err.value(py);
    let path = (!e.file.as_os_str().is_empty()).then(|| e.file.display().to_string());
    let _ = value.setattr("path", path);
    let _ = value.setattr("line", e.line);
    let _ = value.setattr("offset", e.byte);
    let _ = value.setattr("reason", e.message.as_str());
    err
}

/// A [`NetworkError`] without a file or position (an edge array's problem).
pub fn network_input_error(py: Python<'_>, msg: String) -> PyErr {
    let err = NetworkError::new_err(msg.clone());
    let value = err.value(py);
    for k in ["path", "line", "offset"] {
        let _ = value.setattr(k, py.None());
    }
    let _ = value.setattr("reason", msg);
    err
}

/// The Python exception for a mesh error, with its parts as attributes.
pub fn mesh_error(py: Python<'_>, e: &RustMeshError) -> PyErr {
    let err = MeshError::new_err(e.to_string());
    let value = err.value(py);
    let (line, offset) = match e.location() {
        Some(Location::Line(l)) => (Some(l as u64), None),
        Some(Location::Byte(b)) => (None, Some(b)),
        None => (None, None),
    };
    let path = e.path().map(|p| p.display().to_string());
    // Setting attributes on a fresh exception instance cannot fail short of
    // memory exhaustion; the message is there either way.
    let _ = value.setattr("path", path);
    let _ = value.setattr("line", line);
    let _ = value.setattr("offset", offset);
    let _ = value.setattr("kind", e.kind().description());
    let _ = value.setattr("reason", e.message());
    err
}

/// The Python exception for an alignment error, naming the mesh when known.
pub fn align_error(what: Option<&str>, e: &RustAlignError) -> PyErr {
    match what {
        Some(w) => AlignError::new_err(format!("{w}: {e}")),
        None => AlignError::new_err(e.to_string()),
    }
}

/// A `ValueError` for a bad option.
pub fn bad_option(msg: impl Into<String>) -> PyErr {
    PyValueError::new_err(msg.into())
}

/// Runs `f`, turning a panic of the library into a [`BfgError`] (a bug,
/// but one that must not take the interpreter down with a Rust backtrace).
pub fn catch<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).map_err(|p| {
        let msg = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".into());
        format!("internal error (please report): {msg}")
    })
}

/// The [`BfgError`] for a caught panic.
pub fn internal(msg: String) -> PyErr {
    BfgError::new_err(msg)
}
