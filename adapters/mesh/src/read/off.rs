//! The OFF (Object File Format) reader.

use std::io::BufRead;

use super::assemble::{cap, fan, finish, read_error, too_many_vertices};
use super::block::{Block, Num};
use super::lex::{parse_int, show, Int};
use crate::{Location, MeshError, MeshErrorKind as Kind, TriMesh};

/// Reads an OFF mesh.
///
/// Accepted: a header keyword `[ST][C][N]OFF` (`OFF`, `COFF`, `NOFF`,
/// `CNOFF`, `STOFF`, `STCNOFF`, …; also `nOFF` with dimension 3), then the
/// counts `V F [E]` (on the keyword's line or the next one; `E` is ignored),
/// then `V` vertex lines whose first three numbers are the position (any
/// further values — texture coordinates, colour, normal — are ignored), then
/// `F` face lines `n i0 … i(n-1)` with `n >= 3` (values after the indices,
/// e.g. a face colour, are ignored). `#` starts a comment anywhere; blank
/// lines are skipped. Polygons are fan-triangulated, so the triangle count
/// can exceed `F`. Anything after the last face is ignored. Binary OFF and
/// 4-dimensional OFF are rejected.
///
/// Cost: one pass, O(size of the file); the file is read in 256 KiB
/// blocks and numbers are parsed in place (no copy per line).
///
/// # Errors
/// A [`MeshError`] at [`Location::Line`] for: a missing or unknown header
/// keyword, missing/negative/non-numeric counts, a vertex with fewer than
/// three numbers or a non-finite coordinate, a face with fewer than three
/// vertices, a non-numeric, negative or out-of-range index, or a file that
/// ends early ("file ends after N of M vertices/faces"). I/O errors are
/// passed on with their line. [`MeshError::kind`] tells the causes apart;
/// the error has no path (see [`MeshError::with_path`]).
///
/// ```
/// let text = "COFF # coloured\n4 1 0\n0 0 0 255 0 0\n1 0 0 255 0 0\n1 1 0 0 255 0\n0 1 0 0 0 255\n4 0 1 2 3\n";
/// let m = bfg_mesh::read::read_off(text.as_bytes()).unwrap();
/// assert_eq!(m.positions()[2], [1.0, 1.0, 0.0]);
/// assert_eq!(m.triangles(), vec![[0, 1, 2], [0, 2, 3]]);
/// let err = bfg_mesh::read::read_off("OFF\n3 1 0\n0 0 0\n".as_bytes()).unwrap_err();
/// assert_eq!(err.kind(), bfg_mesh::MeshErrorKind::UnexpectedEof);
/// assert_eq!(err.to_string(), "line 3: file ends after 1 of 3 vertices");
/// ```
pub fn read_off(reader: impl BufRead) -> Result<TriMesh, MeshError> {
    let mut lx = Block::new(reader);
    let err =
        |kind, line: usize, msg: String| MeshError::new(kind, Some(Location::Line(line)), msg);
    macro_rules! next {
        () => {{
            let line = lx.line;
            lx.content_line()
                .map_err(|e| read_error(Location::Line(line + 1), e))?
        }};
    }
    // The tokens of the cursor's line (header lines only: a few tokens).
    let line_tokens = |lx: &mut Block<_>| {
        let mut v: Vec<Vec<u8>> = Vec::new();
        while let Some(t) = lx.token() {
            v.push(t.to_vec());
        }
        lx.skip_line();
        v
    };

    // Header keyword, maybe followed by the counts.
    let Some(ln) = next!() else {
        return Err(err(
            Kind::Empty,
            0,
            "empty file: expected an OFF header ('OFF', 'COFF', 'NOFF', …)".into(),
        ));
    };
    let mut counts = line_tokens(&mut lx);
    let keyword = counts.remove(0);
    let dims_follow = parse_keyword(&keyword).map_err(|(kind, m)| err(kind, ln, m))?;
    if counts
        .first()
        .is_some_and(|t| t.eq_ignore_ascii_case(b"BINARY"))
    {
        return Err(err(
            Kind::UnsupportedFormat,
            ln,
            "binary OFF is not supported: expected an ASCII OFF file".into(),
        ));
    }
    // `nOFF`: the dimension comes first and must be 3.
    let mut need_dim = dims_follow;
    let mut count_line = ln;
    loop {
        if need_dim && !counts.is_empty() {
            let d = counts.remove(0);
            if !matches!(parse_int(&d), Int::Ok(3)) {
                return Err(err(
                    Kind::UnsupportedFormat,
                    count_line,
                    format!("nOFF dimension must be 3, found '{}'", show(&d)),
                ));
            }
            need_dim = false;
        }
        if !counts.is_empty() {
            break;
        }
        let Some(ln) = next!() else {
            return Err(err(
                Kind::UnexpectedEof,
                lx.line,
                "file ends in the header: expected the counts 'V F E'".into(),
            ));
        };
        counts = line_tokens(&mut lx);
        count_line = ln;
    }
    if counts.len() < 2 {
        return Err(err(
            Kind::InvalidHeader,
            count_line,
            format!(
                "expected the counts 'V F E' (vertices, faces, edges), found {} value(s)",
                counts.len()
            ),
        ));
    }
    let count = |k: usize, what: &str| match parse_int(&counts[k]) {
        Int::Ok(n) => Ok(n),
        _ => Err(err(
            Kind::InvalidHeader,
            count_line,
            format!(
                "the {what} count must be a non-negative integer, found '{}'",
                show(&counts[k])
            ),
        )),
    };
    let nv = count(0, "vertex")?;
    let nf = count(1, "face")?;
    if counts.len() > 2 {
        count(2, "edge")?;
    }

    let mut positions: Vec<[f64; 3]> = Vec::with_capacity(cap(nv));
    for i in 0..nv {
        let Some(ln) = next!() else {
            return Err(err(
                Kind::UnexpectedEof,
                lx.line,
                format!("file ends after {i} of {nv} vertices"),
            ));
        };
        let mut p = [0.0; 3];
        for (k, c) in p.iter_mut().enumerate() {
            *c = match lx.float() {
                Num::Ok(x) if x.is_finite() => x,
                Num::Ok(_) => {
                    let m = format!(
                        "vertex {i}: coordinate '{}' is not finite (expected a finite number)",
                        show(lx.last_token())
                    );
                    return Err(err(Kind::NonFiniteCoordinate, ln, m));
                }
                Num::Bad => {
                    let m = format!(
                        "vertex {i}: expected a number, found '{}'",
                        show(lx.last_token())
                    );
                    return Err(err(Kind::InvalidNumber, ln, m));
                }
                Num::End => {
                    let m = format!("vertex {i}: expected 3 coordinates, found {k}");
                    return Err(err(Kind::CountMismatch, ln, m));
                }
            };
        }
        // Texture coordinates, colours, normals after the position.
        lx.skip_line();
        if positions.len() == TriMesh::MAX_VERTICES {
            let (kind, msg) = too_many_vertices();
            return Err(err(kind, ln, msg));
        }
        positions.push(p);
    }

    let mut triangles: Vec<[u32; 3]> = Vec::with_capacity(cap(nf));
    let mut poly: Vec<u32> = Vec::with_capacity(16);
    for j in 0..nf {
        let Some(ln) = next!() else {
            return Err(err(
                Kind::UnexpectedEof,
                lx.line,
                format!("file ends after {j} of {nf} faces"),
            ));
        };
        let n = match lx.int() {
            Num::Ok(Int::Ok(n)) if n >= 3 => n,
            Num::Ok(Int::Ok(n)) => {
                return Err(err(
                    Kind::CountMismatch,
                    ln,
                    format!("face {j} has {n} vertices: expected at least 3"),
                ))
            }
            _ => {
                return Err(err(
                    Kind::InvalidNumber,
                    ln,
                    format!(
                        "face {j}: expected the number of its vertices, found '{}'",
                        show(lx.last_token())
                    ),
                ))
            }
        };
        poly.clear();
        for k in 0..n {
            let idx = match lx.int() {
                Num::Ok(Int::Ok(v)) if v < nv => v as u32,
                Num::Ok(Int::Ok(_) | Int::Negative) => {
                    return Err(err(
                        Kind::IndexOutOfRange,
                        ln,
                        format!(
                            "face {j}: vertex index {} is out of range (expected 0..{nv})",
                            show(lx.last_token())
                        ),
                    ))
                }
                Num::Ok(Int::Bad) | Num::Bad => {
                    return Err(err(
                        Kind::InvalidNumber,
                        ln,
                        format!(
                            "face {j}: expected a vertex index, found '{}'",
                            show(lx.last_token())
                        ),
                    ))
                }
                Num::End => {
                    return Err(err(
                        Kind::CountMismatch,
                        ln,
                        format!("face {j}: expected {n} vertex indices, found {k}"),
                    ))
                }
            };
            poly.push(idx);
        }
        // A face colour after the indices.
        lx.skip_line();
        fan(&poly, &mut triangles);
    }
    finish(positions, triangles)
}

/// Checks an OFF header keyword `[ST][C][N][4][n]OFF`; returns whether a
/// dimension value follows (`nOFF`).
fn parse_keyword(kw: &[u8]) -> Result<bool, (Kind, String)> {
    let bad = || {
        let m = format!(
            "expected an OFF header keyword ('OFF', 'COFF', 'NOFF', 'CNOFF', 'STOFF', …), found '{}'",
            show(kw)
        );
        (Kind::InvalidHeader, m)
    };
    let Some(mut rest) = kw.strip_suffix(b"OFF") else {
        return Err(bad());
    };
    for prefix in [&b"ST"[..], b"C", b"N"] {
        rest = rest.strip_prefix(prefix).unwrap_or(rest);
    }
    match rest {
        b"" => Ok(false),
        b"n" => Ok(true),
        b"4" | b"4n" => Err((
            Kind::UnsupportedFormat,
            "4-dimensional OFF (4OFF) is not supported: expected 3D vertices".into(),
        )),
        _ => Err(bad()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn off(text: &str) -> Result<TriMesh, MeshError> {
        read_off(text.as_bytes())
    }

    fn off_err(text: &str) -> (Location, String) {
        let e = off(text).expect_err("should fail");
        assert_eq!(e.path(), None);
        (e.location().expect("a line"), e.message().to_string())
    }

    fn kind(text: &str) -> Kind {
        off(text).expect_err("should fail").kind()
    }

    #[test]
    fn error_kinds() {
        let v3 = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
        for (text, k) in [
            ("", Kind::Empty),
            ("PLY\n", Kind::InvalidHeader),
            ("OFF\n3\n", Kind::InvalidHeader),
            ("OFF\n-3 1 0\n", Kind::InvalidHeader),
            ("4OFF\n", Kind::UnsupportedFormat),
            ("OFF BINARY\n", Kind::UnsupportedFormat),
            ("nOFF 4 3 1 0\n", Kind::UnsupportedFormat),
            ("OFF\n", Kind::UnexpectedEof),
            ("OFF\n3 1 0\n0 0 0\n", Kind::UnexpectedEof),
            ("OFF\n3 1 0\n0 0 0\n1 0\n", Kind::CountMismatch),
            ("OFF\n3 1 0\n0 zz 0\n", Kind::InvalidNumber),
            ("OFF\n3 1 0\n0 inf 0\n", Kind::NonFiniteCoordinate),
            (v3, Kind::UnexpectedEof),
            (&format!("{v3}2 0 1\n"), Kind::CountMismatch),
            (&format!("{v3}3 0 1\n"), Kind::CountMismatch),
            (&format!("{v3}x 0 1 2\n"), Kind::InvalidNumber),
            (&format!("{v3}3 0 a 2\n"), Kind::InvalidNumber),
            (&format!("{v3}3 0 1 3\n"), Kind::IndexOutOfRange),
            (&format!("{v3}3 0 -1 2\n"), Kind::IndexOutOfRange),
        ] {
            assert_eq!(kind(text), k, "{text:?}");
        }
    }

    #[test]
    fn coff_colours_and_comments() {
        let m = off(
            "# leading comment\nCOFF\n\n3 1 3 # counts\n0.5 0 0 255 0 0 255\n0 1.5 0 0 255 0 255\n0 0 -2e1 0 0 255 255\n3 2 1 0 0.1 0.2 0.3\n",
        )
        .unwrap();
        assert_eq!(
            m.positions(),
            vec![[0.5, 0.0, 0.0], [0.0, 1.5, 0.0], [0.0, 0.0, -20.0]]
        );
        assert_eq!(m.triangles(), vec![[2, 1, 0]]);
    }

    #[test]
    fn quad_becomes_two_triangles_and_counts_on_header_line() {
        let m = off("OFF 5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n9 9 9\n4 0 1 2 3\n3 4 0 1\n").unwrap();
        assert_eq!(m.vertex_count(), 5);
        assert_eq!(m.triangles(), vec![[0, 1, 2], [0, 2, 3], [4, 0, 1]]);
    }

    #[test]
    fn other_header_keywords() {
        let body = "3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n";
        for kw in ["NOFF", "CNOFF", "STOFF", "STCNOFF"] {
            let m = off(&format!("{kw}\n{body}")).unwrap();
            assert_eq!(m.triangles(), vec![[0, 1, 2]], "{kw}");
            assert_eq!(m.positions()[1], [1.0, 0.0, 0.0], "{kw}");
        }
        let m = off(&format!("nOFF\n3\n{body}")).unwrap();
        assert_eq!(m.face_count(), 1);
        let m = off("OFF\r\n3 1 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n").unwrap();
        assert_eq!(m.triangles(), vec![[0, 1, 2]]);
    }

    #[test]
    fn malformed_headers() {
        assert_eq!(off_err("").0, Location::Line(0));
        assert!(off_err("").1.contains("empty file"));
        let (l, m) = off_err("PLY\n3 1 0\n");
        assert_eq!(l, Location::Line(1));
        assert!(
            m.contains("expected an OFF header keyword") && m.contains("'PLY'"),
            "{m}"
        );
        assert!(off_err("4OFF\n").1.contains("4-dimensional"));
        assert!(off_err("OFF BINARY\n").1.contains("binary OFF"));
        assert!(off_err("nOFF 4 3 1 0\n").1.contains("dimension must be 3"));
        let (l, m) = off_err("OFF\n# c\n-3 1 0\n");
        assert_eq!(l, Location::Line(3));
        assert!(
            m.contains("vertex count must be a non-negative integer, found '-3'"),
            "{m}"
        );
        let (l, m) = off_err("OFF\n3 x 0\n");
        assert_eq!(l, Location::Line(2));
        assert!(m.contains("face count") && m.contains("'x'"), "{m}");
        assert!(off_err("OFF\n3\n").1.contains("found 1 value"));
        assert!(off_err("OFF\n").1.contains("file ends in the header"));
    }

    #[test]
    fn truncated_files() {
        let (l, m) = off_err("OFF\n3 1 0\n0 0 0\n1 0 0\n");
        assert_eq!(
            (l, m.as_str()),
            (Location::Line(4), "file ends after 2 of 3 vertices")
        );
        let (l, m) = off_err("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
        assert_eq!(
            (l, m.as_str()),
            (Location::Line(6), "file ends after 1 of 2 faces")
        );
    }

    #[test]
    fn huge_header_count_fails_fast_without_allocating() {
        let (l, m) = off_err("OFF\n1000000000000 1 0\n0 0 0\n1 0 0\n");
        assert_eq!(l, Location::Line(4));
        assert_eq!(m, "file ends after 2 of 1000000000000 vertices");
        let (_, m) = off_err("OFF\n3 1000000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
        assert_eq!(m, "file ends after 1 of 1000000000000 faces");
        // A face claiming a huge vertex count.
        let (_, m) = off_err("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000000 0 1 2\n");
        assert_eq!(m, "face 0: expected 1000000000000 vertex indices, found 3");
    }

    #[test]
    fn bad_vertices() {
        let (l, m) = off_err("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
        assert_eq!(l, Location::Line(4));
        assert!(
            m.contains("vertex 1") && m.contains("'nan' is not finite"),
            "{m}"
        );
        let (_, m) = off_err("OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n");
        assert!(m.contains("'inf' is not finite"), "{m}");
        let (l, m) = off_err("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n");
        assert_eq!(
            (l, m.as_str()),
            (
                Location::Line(4),
                "vertex 1: expected 3 coordinates, found 2"
            )
        );
        let (_, m) = off_err("OFF\n3 1 0\n0 0 0\n1 0 zz\n0 1 0\n3 0 1 2\n");
        assert!(m.contains("expected a number, found 'zz'"), "{m}");
    }

    #[test]
    fn bad_faces() {
        let head = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
        let (l, m) = off_err(&format!("{head}3 0 1 3\n"));
        assert_eq!(l, Location::Line(6));
        assert_eq!(m, "face 0: vertex index 3 is out of range (expected 0..3)");
        let (_, m) = off_err(&format!("{head}3 0 -1 2\n"));
        assert!(m.contains("vertex index -1 is out of range"), "{m}");
        let (_, m) = off_err(&format!("{head}2 0 1\n"));
        assert_eq!(m, "face 0 has 2 vertices: expected at least 3");
        let (_, m) = off_err(&format!("{head}3 0 1\n"));
        assert_eq!(m, "face 0: expected 3 vertex indices, found 2");
        let (_, m) = off_err(&format!("{head}3 0 a 2\n"));
        assert!(m.contains("expected a vertex index, found 'a'"), "{m}");
        let (_, m) = off_err(&format!("{head}three 0 1 2\n"));
        assert!(
            m.contains("expected the number of its vertices, found 'three'"),
            "{m}"
        );
    }

    #[test]
    fn lines_across_blocks_and_longer_than_a_block() {
        // 100,000 vertices (several 256 KiB blocks), a 1 MiB comment, a
        // vertex line with 600 KiB of extra values, CRLF and tabs.
        let n = 100_000;
        let mut text = format!("OFF\r\n# {}\r\n{n}\t{} 0\r\n", "c".repeat(1 << 20), n - 2);
        for i in 0..n {
            text += &format!("{i}.5\t{} -{i}e-3", i % 7);
            if i == 50_000 {
                text += &" 1".repeat(300_000);
            }
            text += "\r\n";
        }
        for j in 0..n - 2 {
            text += &format!("3 {j} {} {}\n", j + 1, j + 2);
        }
        let m = off(&text).unwrap();
        assert_eq!(m.vertex_count(), n);
        assert_eq!(m.face_count(), n - 2);
        assert_eq!(m.positions()[77_778], [77_778.5, 1.0, -77.778]);
        assert_eq!(
            m.triangles()[n - 3],
            [n as u32 - 3, n as u32 - 2, n as u32 - 1]
        );
        // An error after all that names its line: header 3 lines, vertex
        // lines 4..n+3, the bad face on line n + 4 + 10.
        let bad = text.replacen("3 10 11 12\n", "3 10 11 x\n", 1);
        let (l, m) = off_err(&bad);
        assert_eq!(l, Location::Line(n + 4 + 10));
        assert_eq!(m, "face 10: expected a vertex index, found 'x'");
    }

    #[test]
    fn garbage_bytes() {
        let bytes: Vec<u8> = (0..=255u8).cycle().take(2000).collect();
        let e = read_off(&bytes[..]).unwrap_err();
        assert!(
            e.message().contains("expected an OFF header keyword"),
            "{e}"
        );
        let e = read_off(&b"OFF\n3 1 0\n\xff\xfe 0 0\n"[..]).unwrap_err();
        assert_eq!(e.location(), Some(Location::Line(3)));
    }
}
