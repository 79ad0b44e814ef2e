//! Mesh readers: OFF, OBJ, PLY and STL into a [`TriMesh`].
//!
//! [`read_mesh`] picks the reader from the file extension; the per-format
//! functions ([`read_off`], [`read_obj`], [`read_ply`], [`read_stl`]) read from
//! any [`BufRead`] and know no path: their errors name the line or byte, and
//! [`read_mesh`] adds the path (callers that open files themselves can do the
//! same with [`MeshError::with_path`]).
//!
//! Every reader guarantees the [`TriMesh`] invariants (indices in range,
//! finite coordinates), fan-triangulates polygons `(v0, v1, v2, v3, …)` into
//! `(v0, v1, v2), (v0, v2, v3), …`, keeps the file's vertex order, and returns
//! a [`MeshError`] — its [`kind`](MeshError::kind), the line (text formats)
//! or byte offset (binary formats) and what was expected — for any malformed
//! input, instead of panicking. Counts from file headers are never trusted for allocation:
//! capacities taken from headers are capped at 2^16 elements, so a header
//! claiming 10^12 vertices fails quickly with "file ends after N of
//! 1000000000000 vertices" instead of allocating.

use std::fs::File;
use std::io::{self, BufRead, BufReader};
use std::path::Path;

use crate::{Location, MeshError, MeshErrorKind, TriMesh};

mod obj;
mod off;
mod ply;
mod stl;
mod weld;

pub use obj::read_obj;
pub use off::read_off;
pub use ply::read_ply;
pub use stl::read_stl;
pub use weld::weld;

/// Options of [`read_mesh`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ReadOptions {
    /// Merge vertices with bit-identical positions (see [`weld`]).
    /// Default `false`: OFF, OBJ and PLY keep the file's vertices as they are.
    /// STL is always welded, whatever this says, because STL stores every
    /// triangle with its own three corners and has no shared vertices.
    pub weld: bool,
}

/// The extensions [`read_mesh`] understands, lower case, without the dot.
pub const SUPPORTED_EXTENSIONS: [&str; 4] = ["off", "obj", "ply", "stl"];

/// Reads the mesh at `path`, choosing the reader from the extension
/// (`.off`, `.obj`, `.ply`, `.stl`, case-insensitive), then welds it if
/// `opts.weld` is set.
///
/// Cost: one pass over the file, O(V + F) time and memory (plus
/// O(V log V) when welding).
///
/// # Errors
/// A [`MeshError`] naming `path`: of kind [`MeshErrorKind::Io`] if the file
/// cannot be opened or read, [`MeshErrorKind::UnsupportedFormat`] if its
/// extension is not one of the supported ones (the message lists them), or
/// the kind the format reader reports for malformed contents.
///
/// ```
/// use bfg_mesh::read::{read_mesh, ReadOptions};
/// let path = std::env::temp_dir().join("bfg_mesh_doctest_read_mesh.off");
/// std::fs::write(&path, "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n").unwrap();
/// let mesh = read_mesh(&path, &ReadOptions::default()).unwrap();
/// assert_eq!(mesh.triangles(), [[0, 1, 2], [0, 2, 3]]);
/// let err = read_mesh(Path::new("shape.xyz"), &ReadOptions::default()).unwrap_err();
/// assert_eq!(err.kind(), bfg_mesh::MeshErrorKind::UnsupportedFormat);
/// assert!(err.to_string().starts_with("shape.xyz: "));
/// assert!(err.to_string().contains(".off, .obj, .ply, .stl"));
/// # use std::path::Path;
/// # std::fs::remove_file(&path).ok();
/// ```
pub fn read_mesh(path: &Path, opts: &ReadOptions) -> Result<TriMesh, MeshError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .unwrap_or_default();
    if !SUPPORTED_EXTENSIONS.contains(&ext.as_str()) {
        let found = if ext.is_empty() {
            "no extension".to_string()
        } else {
            format!("extension '.{ext}'")
        };
        return Err(MeshError::new(
            MeshErrorKind::UnsupportedFormat,
            None,
            format!("cannot read a mesh from a file with {found}: expected one of .off, .obj, .ply, .stl"),
        )
        .with_path(path));
    }
    let file = File::open(path).map_err(|e| MeshError::io(e).with_path(path))?;
    let reader = BufReader::with_capacity(1 << 16, file);
    let mesh = match ext.as_str() {
        "off" => read_off(reader),
        "obj" => read_obj(reader),
        "ply" => read_ply(reader),
        _ => read_stl(reader),
    }
    .map_err(|e| e.with_path(path))?;
    // STL is welded by its reader already.
    Ok(if opts.weld && ext != "stl" {
        weld(&mesh).0
    } else {
        mesh
    })
}

/// Largest capacity reserved from a count found in a file header.
pub(crate) const MAX_PREALLOC: usize = 1 << 16;

/// A capacity for `n` elements announced by a header: at most [`MAX_PREALLOC`].
pub(crate) fn cap(n: u64) -> usize {
    n.min(MAX_PREALLOC as u64) as usize
}

/// A readable excerpt of a token for messages (lossy UTF-8, at most 40 chars).
pub(crate) fn show(token: &[u8]) -> String {
    let s = String::from_utf8_lossy(token);
    if s.chars().count() > 40 {
        let cut: String = s.chars().take(40).collect();
        format!("{cut}…")
    } else {
        s.into_owned()
    }
}

/// An I/O error while reading, at a known place in the file: "read error:
/// …", with `err` as the source.
pub(crate) fn read_error(location: Location, err: io::Error) -> MeshError {
    MeshError::new(
        MeshErrorKind::Io,
        Some(location),
        format!("read error: {err}"),
    )
    .with_source(err)
}

/// The error for a vertex beyond [`TriMesh::MAX_VERTICES`]: kind and message.
pub(crate) fn too_many_vertices() -> (MeshErrorKind, String) {
    (
        MeshErrorKind::TooLarge,
        format!(
            "more than {} vertices are not supported",
            TriMesh::MAX_VERTICES
        ),
    )
}

/// The mesh a reader has read, checking as it went that coordinates are
/// finite, indices in range and vertices at most [`TriMesh::MAX_VERTICES`]
/// (stopping at the first vertex too many); this checks the counts once
/// more and the triangle count (O(1)).
pub(crate) fn finish(
    positions: Vec<[f64; 3]>,
    triangles: Vec<[u32; 3]>,
) -> Result<TriMesh, MeshError> {
    if positions.len() > TriMesh::MAX_VERTICES {
        let (kind, msg) = too_many_vertices();
        return Err(MeshError::new(kind, None, msg));
    }
    if triangles.len() > TriMesh::MAX_FACES {
        return Err(MeshError::new(
            MeshErrorKind::TooLarge,
            None,
            format!(
                "more than {} triangles are not supported",
                TriMesh::MAX_FACES
            ),
        ));
    }
    Ok(TriMesh::from_parts_unchecked(positions, triangles))
}

/// Whitespace-separated tokens of a line.
pub(crate) fn tokens(line: &[u8]) -> impl Iterator<Item = &[u8]> {
    line.split(|b| b.is_ascii_whitespace())
        .filter(|t| !t.is_empty())
}

/// A decimal floating-point number (as Rust's `f64` parser accepts it,
/// including `inf` and `NaN`, which callers reject).
#[inline]
pub(crate) fn parse_f64(token: &[u8]) -> Option<f64> {
    std::str::from_utf8(token).ok()?.parse().ok()
}

/// The position of vertex `i` from the first three of `tokens` (the rest
/// are left unread), or the error's kind and message: fewer than three
/// tokens, one that is not a number, or one that is not finite.
#[inline]
pub(crate) fn parse_position<'a>(
    i: u64,
    tokens: &mut impl Iterator<Item = &'a [u8]>,
) -> Result<[f64; 3], (MeshErrorKind, String)> {
    let mut p = [0.0; 3];
    for (k, c) in p.iter_mut().enumerate() {
        let Some(tok) = tokens.next() else {
            return Err((
                MeshErrorKind::CountMismatch,
                format!("vertex {i}: expected 3 coordinates, found {k}"),
            ));
        };
        *c = match parse_f64(tok) {
            Some(x) if x.is_finite() => x,
            Some(_) => {
                return Err((
                    MeshErrorKind::NonFiniteCoordinate,
                    format!(
                        "vertex {i}: coordinate '{}' is not finite (expected a finite number)",
                        show(tok)
                    ),
                ))
            }
            None => {
                return Err((
                    MeshErrorKind::InvalidNumber,
                    format!("vertex {i}: expected a number, found '{}'", show(tok)),
                ))
            }
        };
    }
    Ok(p)
}

/// What a token that should be a non-negative integer is.
pub(crate) enum Int {
    /// A non-negative integer.
    Ok(u64),
    /// A negative integer (its absolute value may not fit).
    Negative,
    /// Not an integer at all (or one beyond `u64`).
    Bad,
}

/// Parses a decimal integer token, telling negative numbers apart.
#[inline]
pub(crate) fn parse_int(token: &[u8]) -> Int {
    if let [b'-', rest @ ..] = token {
        return if !rest.is_empty() && rest.iter().all(u8::is_ascii_digit) {
            Int::Negative
        } else {
            Int::Bad
        };
    }
    let digits = token.strip_prefix(b"+").unwrap_or(token);
    if digits.is_empty() || digits.len() > 19 {
        // 19 digits always fit in a u64; longer tokens are rare: slow path.
        return match std::str::from_utf8(digits).ok().map(str::parse::<u64>) {
            Some(Ok(n)) if !digits.is_empty() && digits.iter().all(u8::is_ascii_digit) => {
                Int::Ok(n)
            }
            _ => Int::Bad,
        };
    }
    let mut n: u64 = 0;
    for &d in digits {
        let v = d.wrapping_sub(b'0');
        if v > 9 {
            return Int::Bad;
        }
        n = n * 10 + u64::from(v);
    }
    Int::Ok(n)
}

/// Line-by-line reading of a text file with one reusable buffer, counting
/// 1-based line numbers.
pub(crate) struct Lines<R> {
    reader: R,
    buf: Vec<u8>,
    /// Number of the line last returned (0 before the first).
    pub line: usize,
}

impl<R: BufRead> Lines<R> {
    pub(crate) fn new(reader: R) -> Self {
        Lines {
            reader,
            buf: Vec::with_capacity(256),
            line: 0,
        }
    }

    /// The next line (without its line break) with its number, or `None` at
    /// the end of the file.
    pub(crate) fn next_line(&mut self) -> io::Result<Option<(usize, &[u8])>> {
        self.buf.clear();
        if self.reader.read_until(b'\n', &mut self.buf)? == 0 {
            return Ok(None);
        }
        self.line += 1;
        let mut s = &self.buf[..];
        if let [rest @ .., b'\n'] = s {
            s = rest;
        }
        if let [rest @ .., b'\r'] = s {
            s = rest;
        }
        Ok(Some((self.line, s)))
    }

    /// The next line that is not blank once the part from `comment` on is
    /// removed, with that part removed, and its number; `None` at the end of
    /// the file.
    pub(crate) fn next_content(&mut self, comment: u8) -> io::Result<Option<(usize, &[u8])>> {
        let end = loop {
            self.buf.clear();
            if self.reader.read_until(b'\n', &mut self.buf)? == 0 {
                return Ok(None);
            }
            self.line += 1;
            // One pass: find the comment and whether anything precedes it.
            let mut end = self.buf.len();
            let mut content = false;
            for (k, &b) in self.buf.iter().enumerate() {
                if b == comment {
                    end = k;
                    break;
                }
                content |= !b.is_ascii_whitespace();
            }
            if content {
                while matches!(self.buf[end - 1], b'\n' | b'\r') {
                    end -= 1;
                }
                break end;
            }
        };
        Ok(Some((self.line, &self.buf[..end])))
    }
}

/// Appends the fan triangulation `(a, b, c), (a, c, d), …` of a polygon given
/// as an iterator of corner indices (at least three).
#[inline]
pub(crate) fn fan(poly: &[u32], out: &mut Vec<[u32; 3]>) {
    for w in 1..poly.len().saturating_sub(1) {
        out.push([poly[0], poly[w], poly[w + 1]]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fan_of_a_pentagon() {
        let mut out = Vec::new();
        fan(&[7, 8, 9, 10, 11], &mut out);
        assert_eq!(out, vec![[7, 8, 9], [7, 9, 10], [7, 10, 11]]);
    }

    #[test]
    fn integer_tokens() {
        assert!(matches!(parse_int(b"42"), Int::Ok(42)));
        assert!(matches!(parse_int(b"+3"), Int::Ok(3)));
        assert!(matches!(parse_int(b"-3"), Int::Negative));
        assert!(matches!(parse_int(b"3.0"), Int::Bad));
        assert!(matches!(parse_int(b"-"), Int::Bad));
        assert!(matches!(parse_int(b"99999999999999999999999"), Int::Bad));
    }

    #[test]
    fn lines_strip_comments_and_count() {
        let text = b"a # x\r\n\n   # only comment\nb\n";
        let mut l = Lines::new(&text[..]);
        assert_eq!(l.next_content(b'#').unwrap(), Some((1, &b"a "[..])));
        assert_eq!(l.next_content(b'#').unwrap(), Some((4, &b"b"[..])));
        assert_eq!(l.next_content(b'#').unwrap(), None);
    }

    #[test]
    fn unknown_extension_lists_supported_ones() {
        let e = read_mesh(Path::new("x/mesh.3ds"), &ReadOptions::default()).unwrap_err();
        assert_eq!(e.location(), None);
        assert_eq!(e.kind(), MeshErrorKind::UnsupportedFormat);
        assert_eq!(e.path(), Some(Path::new("x/mesh.3ds")));
        assert!(e.message().contains("'.3ds'"), "{e}");
        assert!(e.message().contains(".off, .obj, .ply, .stl"), "{e}");
        let e = read_mesh(Path::new("x/mesh"), &ReadOptions::default()).unwrap_err();
        assert!(e.message().contains("no extension"), "{e}");
    }

    #[test]
    fn extension_is_case_insensitive_and_weld_applies() {
        let dir = std::env::temp_dir().join(format!("bfg_mesh_read_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("Two.OFF");
        // Two triangles whose shared edge is stored twice.
        std::fs::write(
            &p,
            "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 3 5 4\n",
        )
        .unwrap();
        let raw = read_mesh(&p, &ReadOptions::default()).unwrap();
        assert_eq!(raw.vertex_count(), 6);
        let welded = read_mesh(&p, &ReadOptions { weld: true }).unwrap();
        assert_eq!(welded.vertex_count(), 4);
        assert_eq!(welded.triangles(), [[0, 1, 2], [1, 3, 2]]);
        let e = read_mesh(&dir.join("missing.ply"), &ReadOptions::default()).unwrap_err();
        assert_eq!(e.kind(), MeshErrorKind::Io);
        assert!(std::error::Error::source(&e).is_some());
        // Errors of the format readers get the path, once.
        let bad = dir.join("bad.obj");
        std::fs::write(&bad, "v 0 0 0\nf 1 2 3\n").unwrap();
        let e = read_mesh(&bad, &ReadOptions::default()).unwrap_err();
        assert_eq!(e.path(), Some(bad.as_path()));
        assert_eq!(
            e.to_string(),
            format!(
                "{}:line 2: face 0: vertex index 3 is out of range (the file has 1 vertices)",
                bad.display()
            )
        );
        let bad = dir.join("bad.stl");
        std::fs::write(&bad, "").unwrap();
        let e = read_mesh(&bad, &ReadOptions::default()).unwrap_err();
        assert_eq!(
            (e.kind(), e.path()),
            (MeshErrorKind::Empty, Some(bad.as_path()))
        );
        std::fs::remove_dir_all(&dir).ok();
    }

    mod fuzz {
        use super::*;
        use proptest::prelude::*;

        fn all_readers(bytes: &[u8]) {
            for r in [read_off, read_obj, read_ply, read_stl] {
                if let Ok(m) = r(bytes) {
                    // Whatever is accepted keeps the TriMesh invariants.
                    let n = m.vertex_count();
                    assert!(m.triangles().iter().flatten().all(|&i| (i as usize) < n));
                    assert!(m.positions().iter().flatten().all(|c| c.is_finite()));
                }
            }
        }

        fn valid_files() -> Vec<Vec<u8>> {
            let off = b"OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 3 2 1\n".to_vec();
            let ascii = b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n".to_vec();
            let mut bin = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n".to_vec();
            for c in [0f32, 0., 0., 1., 0., 0., 0., 1., 0.] {
                bin.extend(c.to_le_bytes());
            }
            bin.push(3);
            for i in [0i32, 1, 2] {
                bin.extend(i.to_le_bytes());
            }
            let obj = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf -3 -2 -1\n".to_vec();
            vec![off, ascii, bin, obj]
        }

        #[test]
        fn valid_files_are_valid() {
            let f = valid_files();
            assert_eq!(read_off(&f[0][..]).unwrap().face_count(), 3);
            assert_eq!(read_ply(&f[1][..]).unwrap().face_count(), 1);
            assert_eq!(read_ply(&f[2][..]).unwrap().face_count(), 1);
            assert_eq!(read_obj(&f[3][..]).unwrap().face_count(), 2);
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(400))]

            #[test]
            fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..600)) {
                all_readers(&bytes);
            }

            #[test]
            fn mutated_files_never_panic(
                which in 0usize..4,
                edits in proptest::collection::vec((any::<usize>(), any::<u8>(), 0u8..3), 1..8),
                cut in any::<usize>(),
            ) {
                let mut b = valid_files()[which].clone();
                for (at, byte, kind) in edits {
                    let at = at % (b.len() + 1);
                    match kind {
                        0 if at < b.len() => b[at] = byte,
                        1 => b.insert(at, byte),
                        _ if at < b.len() => { b.remove(at); }
                        _ => {}
                    }
                }
                all_readers(&b);
                let cut = cut % (b.len() + 1);
                all_readers(&b[..cut]);
            }
        }
    }
}
