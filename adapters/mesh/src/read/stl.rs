//! The STL reader (ASCII and binary, through `stl_io`).

use std::io::{BufRead, Cursor};

use super::assemble::{cap, read_error};
use super::weld;
use crate::{Location, MeshError, MeshErrorKind as Kind, TriMesh};

/// Reads an STL mesh, ASCII (`solid … endsolid`) or binary (80-byte header,
/// `u32` triangle count, 50 bytes per triangle), and welds it: STL stores
/// three corners per triangle and no shared vertices, so corners with
/// bit-identical positions are merged (see [`weld`]; new vertex ids in order
/// of first occurrence, degenerate triangles kept). Normals and attribute
/// bytes are ignored.
///
/// Binary or ASCII: a file whose size is exactly `84 + 50 × count` is binary
/// even if its header starts with `solid` (as many exporters write); one that
/// starts with `solid` and has no NUL byte in its first kilobyte is ASCII;
/// anything else is binary.
///
/// Cost: the file is read into memory (O(size)), decoded by `stl_io`, then
/// welded in O(F log F).
///
/// # Errors
/// A [`MeshError`] for an empty file, a binary file shorter than its count
/// says ("file ends after N of M faces", at the byte where it ends), a
/// non-finite coordinate (binary: at the byte of the vertex), or an ASCII
/// syntax error reported by `stl_io` (at the line of the facet it was
/// reading; its messages say what it expected). [`MeshError::kind`] tells
/// the causes apart; the error has no path (see [`MeshError::with_path`]).
///
/// ```
/// let text = "solid two\n\
///   facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n endloop\n endfacet\n\
///   facet normal 0 0 1\n outer loop\n  vertex 1 0 0\n  vertex 1 1 0\n  vertex 0 1 0\n endloop\n endfacet\n\
///   endsolid two\n";
/// let m = bfg_mesh::read::read_stl(text.as_bytes()).unwrap();
/// assert_eq!(m.vertex_count(), 4);
/// assert_eq!(m.triangles(), vec![[0, 1, 2], [1, 3, 2]]);
/// ```
pub fn read_stl(mut reader: impl BufRead) -> Result<TriMesh, MeshError> {
    let mut data = Vec::new();
    reader
        .read_to_end(&mut data)
        .map_err(|e| read_error(Location::Byte(data.len() as u64), e))?;
    let err = |kind, loc: Option<Location>, msg: String| MeshError::new(kind, loc, msg);
    if data.is_empty() {
        return Err(err(
            Kind::Empty,
            None,
            "empty file: expected an ASCII ('solid …') or binary STL".into(),
        ));
    }
    let len = data.len() as u64;
    let count = (data.len() >= 84).then(|| u32::from_le_bytes(data[80..84].try_into().unwrap()));
    let exact_binary = count.is_some_and(|n| 84 + 50 * u64::from(n) == len);
    let ascii =
        !exact_binary && data.starts_with(b"solid") && !data[..data.len().min(1024)].contains(&0);

    let mut positions: Vec<[f64; 3]> = Vec::new();
    if ascii {
        let mut cur = Cursor::new(&data[..]);
        let iter = stl_io::create_stl_reader(&mut cur).map_err(|e| {
            err(
                Kind::Syntax,
                Some(Location::Line(1)),
                format!("invalid ASCII STL: {e}"),
            )
        })?;
        for (k, t) in iter.enumerate() {
            let t = t.map_err(|e| {
                err(
                    Kind::Syntax,
                    Some(Location::Line(facet_line(&data, k))),
                    format!("facet {k}: {e}"),
                )
            })?;
            positions.extend(t.vertices.iter().map(|v| v.0.map(f64::from)));
        }
    } else {
        let Some(n) = count else {
            return Err(err(
                Kind::UnexpectedEof,
                Some(Location::Byte(len)),
                format!("file ends after {len} of the 84 bytes of a binary STL header"),
            ));
        };
        let whole = (len - 84) / 50;
        if whole < u64::from(n) {
            return Err(err(
                Kind::UnexpectedEof,
                Some(Location::Byte(len)),
                format!("file ends after {whole} of {n} faces"),
            ));
        }
        positions.reserve(cap(3 * u64::from(n)));
        // Keep stl_io from probing a binary file as ASCII.
        if data.starts_with(b"solid ") {
            data[0] = b'S';
        }
        let mut cur = Cursor::new(&data[..]);
        let iter = stl_io::create_stl_reader(&mut cur).map_err(|e| {
            err(
                Kind::Syntax,
                Some(Location::Byte(0)),
                format!("invalid binary STL: {e}"),
            )
        })?;
        for (k, t) in iter.enumerate() {
            let at = 84 + 50 * k as u64;
            let t = t.map_err(|e| {
                err(
                    Kind::Syntax,
                    Some(Location::Byte(at)),
                    format!("face {k}: {e}"),
                )
            })?;
            for (c, v) in t.vertices.iter().enumerate() {
                if let Some(axis) = v.0.iter().position(|x| !x.is_finite()) {
                    return Err(err(
                        Kind::NonFiniteCoordinate,
                        Some(Location::Byte(at + 12 + 12 * c as u64 + 4 * axis as u64)),
                        format!(
                            "face {k}, corner {c}: coordinate {} = {} is not finite (expected a finite number)",
                            ["x", "y", "z"][axis],
                            v.0[axis]
                        ),
                    ));
                }
                positions.push(v.0.map(f64::from));
            }
        }
    }
    if positions.len() > TriMesh::MAX_VERTICES {
        return Err(err(
            Kind::TooLarge,
            None,
            "too many triangles for u32 vertex indices".into(),
        ));
    }
    let triangles = (0..positions.len() as u32 / 3)
        .map(|k| [3 * k, 3 * k + 1, 3 * k + 2])
        .collect();
    Ok(weld(&TriMesh::from_parts_unchecked(positions, triangles)).0)
}

/// 1-based line of the `k`-th `facet` keyword of an ASCII STL (or the last
/// line when there are fewer).
fn facet_line(data: &[u8], k: usize) -> usize {
    let mut seen = 0;
    let mut last = 1;
    for (i, line) in data.split(|&b| b == b'\n').enumerate() {
        last = i + 1;
        let first = line
            .split(|b| b.is_ascii_whitespace())
            .find(|t| !t.is_empty());
        if first == Some(b"facet") {
            if seen == k {
                return i + 1;
            }
            seen += 1;
        }
    }
    last
}

#[cfg(test)]
mod tests {
    use super::*;

    fn binary(header: &[u8], tris: &[[[f32; 3]; 3]], count: u32) -> Vec<u8> {
        let mut out = header.to_vec();
        out.resize(80, b' ');
        out.extend(count.to_le_bytes());
        for t in tris {
            out.extend([0u8; 12]); // normal
            for v in t {
                for c in v {
                    out.extend(c.to_le_bytes());
                }
            }
            out.extend([0u8; 2]);
        }
        out
    }

    const QUAD: [[[f32; 3]; 3]; 2] = [
        [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
    ];

    fn stl(b: &[u8]) -> Result<TriMesh, MeshError> {
        read_stl(b)
    }

    #[test]
    fn binary_is_welded_even_with_a_solid_header() {
        for header in [&b"binary"[..], b"solid but binary"] {
            let m = stl(&binary(header, &QUAD, 2)).unwrap();
            assert_eq!(
                m.positions(),
                vec![
                    [0.0, 0.0, 0.0],
                    [1.0, 0.0, 0.0],
                    [0.0, 1.0, 0.0],
                    [1.0, 1.0, 0.0]
                ]
            );
            assert_eq!(m.triangles(), vec![[0, 1, 2], [1, 3, 2]]);
        }
    }

    #[test]
    fn ascii_values() {
        let text = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0.5 0 0\nvertex 1 0 -2.5\nvertex 0 1e1 0\nendloop\nendfacet\nendsolid s\n";
        let m = stl(text.as_bytes()).unwrap();
        assert_eq!(
            m.positions(),
            vec![[0.5, 0.0, 0.0], [1.0, 0.0, -2.5], [0.0, 10.0, 0.0]]
        );
        assert_eq!(m.triangles(), vec![[0, 1, 2]]);
    }

    #[test]
    fn malformed_binary() {
        let e = stl(b"").unwrap_err();
        assert!(e.message().contains("empty file"), "{e}");
        assert_eq!((e.kind(), e.location()), (Kind::Empty, None));
        let e = stl(&[7u8; 40]).unwrap_err();
        assert_eq!(e.location(), Some(Location::Byte(40)));
        assert_eq!(e.kind(), Kind::UnexpectedEof);
        assert!(
            e.message().contains("file ends after 40 of the 84 bytes"),
            "{e}"
        );
        let mut b = binary(b"x", &QUAD, 2);
        b.truncate(84 + 50 + 20);
        let e = stl(&b).unwrap_err();
        assert_eq!(
            (e.location(), e.message()),
            (Some(Location::Byte(154)), "file ends after 1 of 2 faces")
        );
        // A huge count fails at once.
        let e = stl(&binary(b"x", &QUAD, u32::MAX)).unwrap_err();
        assert_eq!(
            e.message(),
            format!("file ends after 2 of {} faces", u32::MAX)
        );
        let mut q = QUAD;
        q[1][2][1] = f32::NAN;
        let e = stl(&binary(b"x", &q, 2)).unwrap_err();
        assert_eq!(e.location(), Some(Location::Byte(84 + 50 + 12 + 24 + 4)));
        assert_eq!(e.kind(), Kind::NonFiniteCoordinate);
        assert!(
            e.message()
                .contains("face 1, corner 2: coordinate y = NaN is not finite"),
            "{e}"
        );
    }

    #[test]
    fn malformed_ascii() {
        let text = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 zz 0\n";
        let e = stl(text.as_bytes()).unwrap_err();
        assert_eq!(e.location(), Some(Location::Line(9)));
        assert_eq!(e.kind(), Kind::Syntax);
        assert!(e.message().starts_with("facet 1: "), "{e}");
        let e = stl("solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 inf 0\n".as_bytes())
            .unwrap_err();
        assert_eq!(e.location(), Some(Location::Line(2)));
        assert!(e.message().contains("finite"), "{e}");
        // Beyond f32: stl_io reads it as infinity, which is refused too.
        let e = stl("solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 1e39 0\n".as_bytes())
            .unwrap_err();
        assert_eq!(e.location(), Some(Location::Line(2)));
    }
}
