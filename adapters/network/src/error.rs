//! The one error type of the readers: what went wrong, in which file, at
//! which line and byte.

use std::fmt;
use std::path::{Path, PathBuf};

/// Why a network file could not be read. `Display` gives
/// `FILE:LINE: (byte B) MESSAGE`, or `FILE: MESSAGE` when the problem has no
/// position (an unreadable file, an unknown format).
///
/// ```
/// let e = bfg_network::read_edge_list_str("0 1\n1\n", &Default::default()).unwrap_err();
/// assert_eq!(e.line, Some(2));
/// assert!(e.to_string().contains("line 2"));
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReadError {
    /// The file (empty for text read from memory).
    pub file: PathBuf,
    /// 1-based line of the problem, when known.
    pub line: Option<u64>,
    /// 0-based byte offset of the problem, when known.
    pub byte: Option<u64>,
    /// What was found and what was expected.
    pub message: String,
}

impl ReadError {
    /// An error without a position.
    pub fn new(message: impl Into<String>) -> ReadError {
        ReadError {
            file: PathBuf::new(),
            line: None,
            byte: None,
            message: message.into(),
        }
    }

    /// An error at `byte` of `text`; the line is counted from the text
    /// (O(byte), paid only when an error is made).
    pub fn at(text: &[u8], byte: usize, message: impl Into<String>) -> ReadError {
        let byte = byte.min(text.len());
        let line = 1 + text[..byte].iter().filter(|&&c| c == b'\n').count() as u64;
        ReadError {
            file: PathBuf::new(),
            line: Some(line),
            byte: Some(byte as u64),
            message: message.into(),
        }
    }

    /// An error on 1-based `line` starting at `byte`.
    pub fn at_line(line: u64, byte: usize, message: impl Into<String>) -> ReadError {
        ReadError {
            file: PathBuf::new(),
            line: Some(line),
            byte: Some(byte as u64),
            message: message.into(),
        }
    }

    /// The same error, naming `file`.
    pub fn in_file(mut self, file: &Path) -> ReadError {
        self.file = file.to_path_buf();
        self
    }
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let file = if self.file.as_os_str().is_empty() {
            "<input>".to_string()
        } else {
            self.file.display().to_string()
        };
        match (self.line, self.byte) {
            (Some(l), Some(b)) => write!(f, "{file}: line {l} (byte {b}): {}", self.message),
            (Some(l), None) => write!(f, "{file}: line {l}: {}", self.message),
            (None, Some(b)) => write!(f, "{file}: byte {b}: {}", self.message),
            (None, None) => write!(f, "{file}: {}", self.message),
        }
    }
}

impl std::error::Error for ReadError {}
