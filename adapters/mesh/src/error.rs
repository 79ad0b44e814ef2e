//! The error type of the readers, writers and [`crate::TriMesh::new`].
//!
//! Layered like the errors of `quick-xml`: a [`MeshError`] holds *what* went
//! wrong as a [`MeshErrorKind`] a caller can match on, *where* as an optional
//! [`Location`], a message that says what was expected and found, the
//! underlying error if there is one ([`std::error::Error::source`]), and the
//! file. The format readers read from any `BufRead` and do not know the
//! file; [`crate::read_mesh`] attaches its path once, with
//! [`MeshError::with_path`], and so can any caller that opens files itself.

use std::error::Error;
use std::fmt;
use std::path::{Path, PathBuf};

/// Where in a file an error is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Location {
    /// 1-based line number in a text file (0 when the file has no line at
    /// all, e.g. an empty OFF file).
    Line(usize),
    /// 0-based byte offset in a binary file.
    Byte(u64),
}

/// What went wrong: the cause of a [`MeshError`], for callers that react to
/// causes rather than print messages.
///
/// New kinds may be added; match with a wildcard arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum MeshErrorKind {
    /// Opening, creating, reading or writing failed; the I/O error is the
    /// [`source`](std::error::Error::source).
    Io,
    /// A format or variant that is not read: an unknown file extension,
    /// binary OFF, 4-dimensional OFF, an `nOFF` dimension other than 3.
    UnsupportedFormat,
    /// The header is malformed or lacks what a mesh needs: an unknown OFF
    /// keyword, missing or non-numeric OFF counts, a PLY header that does not
    /// parse, a PLY file without a `vertex` element, an `x`/`y`/`z` property
    /// or a face index list.
    InvalidHeader,
    /// There is no mesh at all: an empty file, or an OBJ file without a
    /// single vertex.
    Empty,
    /// The data ends before the header or the counts say it should ("file
    /// ends after N of M vertices").
    UnexpectedEof,
    /// A value that should be a number is not one (`zz` as a coordinate,
    /// `a` as an index, a negative list length or segment id).
    InvalidNumber,
    /// A record that does not follow the format's grammar, as reported by
    /// the parser that read it (`ply-rs-bw` for ASCII PLY elements,
    /// `stl_io` for STL), or text that is not UTF-8.
    Syntax,
    /// A record has the wrong number of values: a vertex with fewer than
    /// three coordinates, a face with fewer than three corners or fewer
    /// indices than it announces, a segment file with more or fewer ids than
    /// the mesh has faces or more than one id on a line.
    CountMismatch,
    /// A vertex index outside the vertices of the mesh (negative, 0 in OBJ,
    /// or at least the vertex count).
    IndexOutOfRange,
    /// A coordinate that is NaN or infinite (after conversion to `f64`).
    NonFiniteCoordinate,
    /// More than this crate handles: more vertices or faces than
    /// [`crate::TriMesh::MAX_VERTICES`] / [`crate::TriMesh::MAX_FACES`], a
    /// segment id above `u32::MAX`, a line longer than a segment file
    /// allows.
    TooLarge,
}

impl MeshErrorKind {
    /// A short lower-case description, e.g. `"unexpected end of data"` (also
    /// what `Display` prints).
    ///
    /// ```
    /// use bfg_mesh::MeshErrorKind;
    /// assert_eq!(MeshErrorKind::UnexpectedEof.description(), "unexpected end of data");
    /// assert_eq!(MeshErrorKind::Io.to_string(), "I/O error");
    /// ```
    pub fn description(self) -> &'static str {
        match self {
            MeshErrorKind::Io => "I/O error",
            MeshErrorKind::UnsupportedFormat => "unsupported format",
            MeshErrorKind::InvalidHeader => "invalid header",
            MeshErrorKind::Empty => "no mesh in the input",
            MeshErrorKind::UnexpectedEof => "unexpected end of data",
            MeshErrorKind::InvalidNumber => "invalid number",
            MeshErrorKind::Syntax => "syntax error",
            MeshErrorKind::CountMismatch => "wrong number of values",
            MeshErrorKind::IndexOutOfRange => "vertex index out of range",
            MeshErrorKind::NonFiniteCoordinate => "non-finite coordinate",
            MeshErrorKind::TooLarge => "too large",
        }
    }
}

impl fmt::Display for MeshErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.description())
    }
}

/// Why reading or writing a mesh, or building one, failed: the cause
/// ([`MeshError::kind`]), the file ([`MeshError::path`]), where in it
/// ([`MeshError::location`]) and what was expected ([`MeshError::message`]).
///
/// Displayed as `path:line 12: message`, `path:byte 84: message` or
/// `path: message`; without a path (a format reader reading from memory,
/// [`crate::TriMesh::new`]) the `path:` part is left out, so `line 12:
/// message`, or only the message.
///
/// ```
/// use bfg_mesh::{read::read_off, Location, MeshErrorKind};
/// let err = read_off("OFF\n3 1 0\n0 0 0\n".as_bytes()).unwrap_err();
/// assert_eq!(err.kind(), MeshErrorKind::UnexpectedEof);
/// assert_eq!(err.location(), Some(Location::Line(3)));
/// assert_eq!(err.to_string(), "line 3: file ends after 1 of 3 vertices");
/// let err = err.with_path("t.off");
/// assert_eq!(err.to_string(), "t.off:line 3: file ends after 1 of 3 vertices");
/// ```
#[derive(Debug)]
pub struct MeshError {
    kind: MeshErrorKind,
    location: Option<Location>,
    message: String,
    path: Option<PathBuf>,
    source: Option<Box<dyn Error + Send + Sync + 'static>>,
}

impl MeshError {
    /// An error of `kind` at `location` (`None`: no particular place), with
    /// a message saying what was expected; no path and no source.
    ///
    /// ```
    /// use bfg_mesh::{Location, MeshError, MeshErrorKind};
    /// let e = MeshError::new(MeshErrorKind::Syntax, Some(Location::Byte(7)), "bad record");
    /// assert_eq!(e.to_string(), "byte 7: bad record");
    /// ```
    pub fn new(
        kind: MeshErrorKind,
        location: Option<Location>,
        message: impl Into<String>,
    ) -> MeshError {
        MeshError {
            kind,
            location,
            message: message.into(),
            path: None,
            source: None,
        }
    }

    /// The same error, naming the file at `path` (replacing any path it
    /// had). [`crate::read_mesh`] does this for the format readers; do the
    /// same when calling a reader on a file opened yourself.
    pub fn with_path(mut self, path: impl Into<PathBuf>) -> MeshError {
        self.path = Some(path.into());
        self
    }

    /// An I/O error with the message `err.to_string()`, no location, and
    /// `err` as the source.
    pub(crate) fn io(err: std::io::Error) -> MeshError {
        MeshError::new(MeshErrorKind::Io, None, err.to_string()).with_source(err)
    }

    /// The same error with `source` as its underlying cause.
    pub(crate) fn with_source(
        mut self,
        source: impl Into<Box<dyn Error + Send + Sync + 'static>>,
    ) -> MeshError {
        self.source = Some(source.into());
        self
    }

    /// What went wrong.
    pub fn kind(&self) -> MeshErrorKind {
        self.kind
    }

    /// Where in the file, if at a particular line or byte.
    pub fn location(&self) -> Option<Location> {
        self.location
    }

    /// What was wrong, saying what was expected (without the path and the
    /// location).
    pub fn message(&self) -> &str {
        &self.message
    }

    /// The file, when known (see [`MeshError::with_path`]).
    pub fn path(&self) -> Option<&Path> {
        self.path.as_deref()
    }
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(p) = &self.path {
            write!(f, "{}", p.display())?;
        }
        let colon = if self.path.is_some() { ":" } else { "" };
        match self.location {
            Some(Location::Line(l)) => write!(f, "{colon}line {l}: ")?,
            Some(Location::Byte(b)) => write!(f, "{colon}byte {b}: ")?,
            None if self.path.is_some() => f.write_str(": ")?,
            None => {}
        }
        f.write_str(&self.message)
    }
}

impl Error for MeshError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        self.source.as_deref().map(|e| e as &(dyn Error + 'static))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_with_and_without_path_and_location() {
        let e = |l| MeshError::new(MeshErrorKind::Syntax, l, "m");
        assert_eq!(e(None).to_string(), "m");
        assert_eq!(e(Some(Location::Line(2))).to_string(), "line 2: m");
        assert_eq!(e(Some(Location::Byte(9))).to_string(), "byte 9: m");
        assert_eq!(e(None).with_path("a/b.off").to_string(), "a/b.off: m");
        assert_eq!(
            e(Some(Location::Line(2))).with_path("x.obj").to_string(),
            "x.obj:line 2: m"
        );
        assert_eq!(
            e(Some(Location::Byte(9))).with_path("x.ply").to_string(),
            "x.ply:byte 9: m"
        );
    }

    #[test]
    fn io_errors_keep_their_source() {
        let io = std::io::Error::new(std::io::ErrorKind::NotFound, "gone");
        let e = MeshError::io(io).with_path("m.ply");
        assert_eq!(e.kind(), MeshErrorKind::Io);
        assert_eq!(e.path(), Some(Path::new("m.ply")));
        assert_eq!(e.to_string(), "m.ply: gone");
        let src = e.source().expect("source");
        let io = src.downcast_ref::<std::io::Error>().expect("an io::Error");
        assert_eq!(io.kind(), std::io::ErrorKind::NotFound);
    }

    #[test]
    fn errors_can_cross_threads() {
        fn send_sync<T: Send + Sync + 'static>() {}
        send_sync::<MeshError>();
    }
}
