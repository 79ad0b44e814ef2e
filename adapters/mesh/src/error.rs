//! The error type of the readers and writers.

use std::fmt;
use std::path::PathBuf;

/// Where in a file an error is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// 1-based line number in a text file.
    Line(usize),
    /// 0-based byte offset in a binary file.
    Byte(u64),
    /// The file as a whole (e.g. it could not be opened).
    File,
}

/// Why reading or writing a mesh failed: the file, where in it, and what was
/// expected. Displayed as `path:line 12: expected …, found …`.
#[derive(Debug)]
pub struct MeshError {
    /// The file (empty when reading from memory).
    pub path: PathBuf,
    /// Where in the file.
    pub location: Location,
    /// What was wrong, saying what was expected.
    pub message: String,
    /// The underlying I/O error, if any.
    pub source: Option<std::io::Error>,
}

impl MeshError {
    /// An error at `location` of `path`.
    pub fn new(path: impl Into<PathBuf>, location: Location, message: impl Into<String>) -> Self {
        MeshError {
            path: path.into(),
            location,
            message: message.into(),
            source: None,
        }
    }

    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, err: std::io::Error) -> Self {
        MeshError {
            path: path.into(),
            location: Location::File,
            message: err.to_string(),
            source: Some(err),
        }
    }
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let path = if self.path.as_os_str().is_empty() {
            "<memory>".into()
        } else {
            self.path.display().to_string()
        };
        match self.location {
            Location::Line(l) => write!(f, "{path}:line {l}: {}", self.message),
            Location::Byte(b) => write!(f, "{path}:byte {b}: {}", self.message),
            Location::File => write!(f, "{path}: {}", self.message),
        }
    }
}

impl std::error::Error for MeshError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.source
            .as_ref()
            .map(|e| e as &(dyn std::error::Error + 'static))
    }
}
