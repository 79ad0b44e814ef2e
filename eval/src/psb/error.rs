//! [`BenchError`], and the file helpers whose errors name the file.

use std::fmt;
use std::path::Path;

use bfg_mesh::MeshError;

/// An error of the benchmark run: a message naming the file or setting at
/// fault.
#[derive(Debug)]
pub struct BenchError {
    message: String,
    source: Option<MeshError>,
}

impl BenchError {
    /// An error with this message and no source.
    ///
    /// ```
    /// let e = bfg_eval::psb::BenchError::new("classes.csv: cannot read".into());
    /// assert_eq!(e.to_string(), "classes.csv: cannot read");
    /// assert!(std::error::Error::source(&e).is_none());
    /// ```
    pub fn new(message: String) -> BenchError {
        BenchError {
            message,
            source: None,
        }
    }
}

impl fmt::Display for BenchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for BenchError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.source
            .as_ref()
            .map(|e| e as &(dyn std::error::Error + 'static))
    }
}

impl From<MeshError> for BenchError {
    fn from(e: MeshError) -> BenchError {
        BenchError {
            message: e.to_string(),
            source: Some(e),
        }
    }
}

/// Writes `text` to `path`; the error names the file.
pub(crate) fn write_file(path: &Path, text: &str) -> Result<(), BenchError> {
    std::fs::write(path, text)
        .map_err(|e| BenchError::new(format!("{}: cannot write: {e}", path.display())))
}

/// Creates `path` and its parents; the error names the folder.
pub(crate) fn create_dir(path: &Path) -> Result<(), BenchError> {
    std::fs::create_dir_all(path)
        .map_err(|e| BenchError::new(format!("{}: cannot create folder: {e}", path.display())))
}
