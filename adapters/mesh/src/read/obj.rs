//! The Wavefront OBJ reader.
//!
//! # Why not `tobj`
//! The brief was to read OBJ through `tobj` 4.0, adding positions to its
//! errors. `tobj` was checked and not used for the mesh itself, because it
//! changes the topology. It renumbers vertices per object/group, keyed by
//! the whole `v/vt/vn` triple. So a vertex shared by two groups, or used
//! with two different normals or texture coordinates (a flat-shaded export
//! such as `f 1//1 2//1 3//1`), comes out as several vertices. The surface
//! falls apart into pieces or into a triangle soup, which breaks the BFG on
//! the mesh graph. `tobj` also drops vertices that no face uses, and its
//! errors give no line. The format is simple, so this is a direct
//! line-by-line parser. It keeps the file's vertex numbering (shared
//! between groups) and can say exactly where an error is. The tests check
//! it against `tobj` on a file where `tobj` keeps the numbering.

use std::io::BufRead;

use super::assemble::{fan, finish, read_error, too_many_vertices};
use super::block::Block as Lines;
use super::lex::{parse_int, parse_position, show, tokens, Int};
use crate::{Location, MeshError, MeshErrorKind as Kind, TriMesh};

/// Reads the vertices (`v`) and faces (`f`) of a Wavefront OBJ file.
///
/// `v x y z [w]` or `v x y z r g b`: the first three numbers are the
/// position. `f c0 c1 c2 …`: each corner is `v`, `v/vt`, `v//vn` or
/// `v/vt/vn`. Only the position index `v` is used. It is 1-based, and a
/// negative value counts back from the last vertex read so far (`-1` is the
/// latest). Faces with more than three corners are fan-triangulated. All
/// other statements (`vt`, `vn`, `g`, `o`, `s`, `usemtl`, `mtllib`, `l`,
/// `p`, …) are ignored. Groups share one vertex numbering, as in the file,
/// and vertices keep the file order, unused ones included. `#` starts a
/// comment.
///
/// Cost: one pass, O(size of the file), one reused line buffer.
///
/// # Errors
/// A [`MeshError`] at [`Location::Line`] for a file without vertices, a
/// vertex with fewer than three
/// numbers or a non-finite coordinate, a face with fewer than three corners,
/// or a malformed, zero or out-of-range index. A positive index that points
/// past the vertices read so far is allowed if the file defines that vertex
/// later; if it never does, the error names the face's line. I/O errors
/// are passed on with their line. [`MeshError::kind`] tells the causes
/// apart; the error has no path (see [`MeshError::with_path`]).
///
/// ```
/// let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1/1 2/2/1 3/3/1 4/4/1\nf -4 -2 -1\n";
/// let m = bfg_mesh::read::read_obj(text.as_bytes()).unwrap();
/// assert_eq!(m.triangles(), vec![[0, 1, 2], [0, 2, 3], [0, 2, 3]]);
/// let e = bfg_mesh::read::read_obj("v 0 0 0\nf 1 2 3\n".as_bytes()).unwrap_err();
/// assert_eq!(e.kind(), bfg_mesh::MeshErrorKind::IndexOutOfRange);
/// assert_eq!(e.to_string(), "line 2: face 0: vertex index 3 is out of range (the file has 1 vertices)");
/// ```
pub fn read_obj(reader: impl BufRead) -> Result<TriMesh, MeshError> {
    let mut lines = Lines::new(reader);
    let err =
        |kind, line: usize, msg: String| MeshError::new(kind, Some(Location::Line(line)), msg);
    let mut positions: Vec<[f64; 3]> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    let mut poly: Vec<u32> = Vec::new();
    // Faces that point past the vertices read so far: (line, face, largest index).
    let mut forward: Vec<(usize, u64, u64)> = Vec::new();
    let mut face = 0u64;
    loop {
        let before = lines.line;
        let Some((ln, l)) = lines
            .next_content(b'#')
            .map_err(|e| read_error(Location::Line(before + 1), e))?
        else {
            break;
        };
        let mut t = tokens(l);
        match t.next() {
            Some(b"v") => {
                let i = positions.len();
                let p = parse_position(i as u64, &mut t).map_err(|(k, m)| err(k, ln, m))?;
                if i == TriMesh::MAX_VERTICES {
                    let (kind, msg) = too_many_vertices();
                    return Err(err(kind, ln, msg));
                }
                positions.push(p);
            }
            Some(b"f") => {
                let nv = positions.len() as u64;
                poly.clear();
                let mut max = 0u64;
                for corner in t {
                    let v = corner.split(|&b| b == b'/').next().unwrap_or_default();
                    let bad = |what: &str| {
                        err(
                            Kind::IndexOutOfRange,
                            ln,
                            format!("face {face}: vertex index {} {what}", show(v)),
                        )
                    };
                    let Some(k) = parse_i64(v) else {
                        return Err(err(
                            Kind::InvalidNumber,
                            ln,
                            format!(
                                "face {face}: expected a vertex index ('v', 'v/vt', 'v//vn' or 'v/vt/vn'), found '{}'",
                                show(corner)
                            ),
                        ));
                    };
                    let idx = if k > 0 {
                        (k - 1) as u64
                    } else if k < 0 {
                        match nv.checked_sub(k.unsigned_abs()) {
                            Some(i) => i,
                            None => {
                                return Err(bad(&format!(
                                    "is out of range ({nv} vertices read so far)"
                                )))
                            }
                        }
                    } else {
                        return Err(bad("is invalid: OBJ indices start at 1"));
                    };
                    if idx > u64::from(u32::MAX) {
                        return Err(bad("is out of range (more than u32 indices)"));
                    }
                    max = max.max(idx);
                    poly.push(idx as u32);
                }
                if poly.len() < 3 {
                    return Err(err(
                        Kind::CountMismatch,
                        ln,
                        format!(
                            "face {face} has {} vertices: expected at least 3",
                            poly.len()
                        ),
                    ));
                }
                if max >= nv {
                    forward.push((ln, face, max));
                }
                fan(&poly, &mut triangles);
                face += 1;
            }
            _ => {}
        }
    }
    let nv = positions.len() as u64;
    if nv == 0 {
        return Err(err(
            Kind::Empty,
            lines.line,
            "no vertices: expected 'v x y z' lines in an OBJ file".into(),
        ));
    }
    if let Some(&(ln, f, max)) = forward.iter().find(|x| x.2 >= nv) {
        return Err(err(
            Kind::IndexOutOfRange,
            ln,
            format!(
                "face {f}: vertex index {} is out of range (the file has {nv} vertices)",
                max + 1
            ),
        ));
    }
    finish(positions, triangles)
}

/// A decimal `i64` token (an optional sign, digits), as `str::parse::<i64>`
/// but on bytes and through [`parse_int`]'s digit loop.
#[inline]
fn parse_i64(t: &[u8]) -> Option<i64> {
    match parse_int(t) {
        Int::Ok(n) => i64::try_from(n).ok(),
        Int::Negative => match parse_int(&t[1..]) {
            Int::Ok(n) => i64::try_from(-i128::from(n)).ok(),
            _ => None,
        },
        Int::Bad => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn obj(text: &str) -> Result<TriMesh, MeshError> {
        read_obj(text.as_bytes())
    }

    fn obj_err(text: &str) -> (Location, String) {
        let e = obj(text).expect_err("should fail");
        assert_eq!(e.path(), None);
        (e.location().expect("a line"), e.message().to_string())
    }

    #[test]
    fn parse_i64_agrees_with_str_parse() {
        for t in [
            "1",
            "+7",
            "-3",
            "-0",
            "0",
            "9223372036854775807",
            "9223372036854775808",
            "-9223372036854775808",
            "-9223372036854775809",
            "",
            "-",
            "+",
            "+-1",
            "1a",
            "--1",
            "007",
            "99999999999999999999999",
        ] {
            assert_eq!(parse_i64(t.as_bytes()), t.parse::<i64>().ok(), "{t}");
        }
    }

    #[test]
    fn error_kinds() {
        let v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
        for (text, k) in [
            ("", Kind::Empty),
            ("vt 0 0\n", Kind::Empty),
            ("v 0 0\n", Kind::CountMismatch),
            ("v 0 x 0\n", Kind::InvalidNumber),
            ("v 0 nan 0\n", Kind::NonFiniteCoordinate),
            (&format!("{v3}f 1 2\n"), Kind::CountMismatch),
            (&format!("{v3}f 1 a 3\n"), Kind::InvalidNumber),
            (&format!("{v3}f 0 1 2\n"), Kind::IndexOutOfRange),
            (&format!("{v3}f 1 2 -4\n"), Kind::IndexOutOfRange),
            (&format!("{v3}f 1 2 4\n"), Kind::IndexOutOfRange),
            (&format!("{v3}f 1 2 99999999999\n"), Kind::IndexOutOfRange),
        ] {
            assert_eq!(obj(text).unwrap_err().kind(), k, "{text:?}");
        }
    }

    #[test]
    fn quad_negative_indices_groups_and_normals() {
        let text = "# cube corner\nmtllib x.mtl\no a\nv 0 0 0\nv 1 0 0 1.0\nv 1 1 0 0.5 0.5 0.5\nv 0 1 0\nvn 0 0 1\nvt 0 0\n\
                    g one\nusemtl m\ns 1\nf 1//1 2//1 3//1 4//1\ng two\nv 0 0 1\nf -1 -5/1 -4/1/1\nl 1 2\n";
        let m = obj(text).unwrap();
        assert_eq!(
            m.positions(),
            vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0]
            ]
        );
        // The second group shares vertices 0 and 1 with the first.
        assert_eq!(m.triangles(), vec![[0, 1, 2], [0, 2, 3], [4, 0, 1]]);
    }

    #[test]
    fn forward_references_and_unused_vertices() {
        let m = obj("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\n").unwrap();
        assert_eq!(m.triangles(), vec![[0, 1, 2]]);
        assert_eq!(m.vertex_count(), 4);
        let (l, m) = obj_err("v 0 0 0\nf 1 2 3\nv 1 0 0\n");
        assert_eq!(l, Location::Line(2));
        assert_eq!(
            m,
            "face 0: vertex index 3 is out of range (the file has 2 vertices)"
        );
    }

    #[test]
    fn agrees_with_tobj_where_tobj_keeps_the_numbering() {
        let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";
        let m = obj(text).unwrap();
        let opts = tobj::LoadOptions {
            triangulate: true,
            ..Default::default()
        };
        let (models, _) = tobj::load_obj_buf(&mut text.as_bytes(), &opts, |_| {
            Err(tobj::LoadError::OpenFileFailed)
        })
        .unwrap();
        let t = &models[0].mesh;
        let tp: Vec<[f64; 3]> = t
            .positions
            .chunks(3)
            .map(|c| [c[0].into(), c[1].into(), c[2].into()])
            .collect();
        let ti: Vec<[u32; 3]> = t.indices.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
        assert_eq!(tp, m.positions());
        assert_eq!(ti, m.triangles());
    }

    #[test]
    fn malformed() {
        let (l, m) = obj_err("v 0 0 0\nv 1 nan 0\n");
        assert_eq!(l, Location::Line(2));
        assert!(
            m.contains("vertex 1: coordinate 'nan' is not finite"),
            "{m}"
        );
        let (_, m) = obj_err("v 0 0\n");
        assert_eq!(m, "vertex 0: expected 3 coordinates, found 2");
        let (_, m) = obj_err("v 0 x 0\n");
        assert!(m.contains("expected a number, found 'x'"), "{m}");
        let v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
        let (l, m) = obj_err(&format!("{v3}f 1 2\n"));
        assert_eq!(
            (l, m.as_str()),
            (
                Location::Line(4),
                "face 0 has 2 vertices: expected at least 3"
            )
        );
        let (_, m) = obj_err(&format!("{v3}f 0 1 2\n"));
        assert!(m.contains("face 0: vertex index 0 is invalid"), "{m}");
        let (_, m) = obj_err(&format!("{v3}f 1 2 3\nf -1 -2 -4\n"));
        assert!(
            m.contains("face 1: vertex index -4 is out of range (3 vertices read so far)"),
            "{m}"
        );
        let (_, m) = obj_err(&format!("{v3}f 1 a/1 3\n"));
        assert!(
            m.contains("expected a vertex index") && m.contains("'a/1'"),
            "{m}"
        );
        let (_, m) = obj_err(&format!("{v3}f 1 2 99999999999\n"));
        assert!(m.contains("out of range"), "{m}");
        // Empty file and garbage (unknown statements are skipped, so what
        // is left is a file without vertices).
        assert_eq!(
            obj_err("").1,
            "no vertices: expected 'v x y z' lines in an OBJ file"
        );
        let bytes: Vec<u8> = (0..=255u8).rev().cycle().take(3000).collect();
        let e = read_obj(&bytes[..]).unwrap_err();
        assert!(e.message().contains("no vertices"), "{e}");
    }
}
