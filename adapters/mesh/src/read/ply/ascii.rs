//! ASCII PLY payloads, one line per element, decoded by `ply-rs-bw`.

use std::io::BufRead;

use ply_rs_bw::parser::Parser;
use ply_rs_bw::ply::{Header, Property, PropertyAccess, PropertyAccessResult};

use super::header::{Layout, Skip};
use super::shared::{add_face, check_vertex, plural, singular, Soup};
use crate::read::assemble::{cap, read_error, too_many_vertices};
use crate::read::block::Block as Lines;
use crate::{Location, MeshError, MeshErrorKind as Kind, TriMesh};

/// Converts a `ply-rs-bw` face list to `i64` indices.
fn list_i64(p: Property) -> Option<Vec<i64>> {
    Some(match p {
        Property::ListChar(v) => v.into_iter().map(i64::from).collect(),
        Property::ListUChar(v) => v.into_iter().map(i64::from).collect(),
        Property::ListShort(v) => v.into_iter().map(i64::from).collect(),
        Property::ListUShort(v) => v.into_iter().map(i64::from).collect(),
        Property::ListInt(v) => v.into_iter().map(i64::from).collect(),
        Property::ListUInt(v) => v.into_iter().map(i64::from).collect(),
        _ => return None,
    })
}

/// A scalar `ply-rs-bw` property as `f64`.
fn scalar_f64(p: &Property) -> Option<f64> {
    Some(match *p {
        Property::Char(v) => v.into(),
        Property::UChar(v) => v.into(),
        Property::Short(v) => v.into(),
        Property::UShort(v) => v.into(),
        Property::Int(v) => v.into(),
        Property::UInt(v) => v.into(),
        Property::Float(v) => v.into(),
        Property::Double(v) => v,
        _ => return None,
    })
}

/// A vertex as decoded by `ply-rs-bw`.
#[derive(Default)]
struct PlyVertex {
    p: [f64; 3],
}

impl PropertyAccess for PlyVertex {
    fn new() -> Self {
        PlyVertex::default()
    }
    fn set_property(&mut self, name: &str, property: Property) -> PropertyAccessResult {
        let k = match name {
            "x" => 0,
            "y" => 1,
            "z" => 2,
            _ => return PropertyAccessResult::Ignored,
        };
        match scalar_f64(&property) {
            Some(v) => {
                self.p[k] = v;
                PropertyAccessResult::Set
            }
            None => PropertyAccessResult::UnsupportedType,
        }
    }
}

/// A face as decoded by `ply-rs-bw`.
#[derive(Default)]
struct PlyFace {
    indices: Vec<i64>,
}

impl PropertyAccess for PlyFace {
    fn new() -> Self {
        PlyFace::default()
    }
    fn set_property(&mut self, name: &str, property: Property) -> PropertyAccessResult {
        if name != "vertex_indices" && name != "vertex_index" {
            return PropertyAccessResult::Ignored;
        }
        match list_i64(property) {
            Some(v) => {
                self.indices = v;
                PropertyAccessResult::Set
            }
            None => PropertyAccessResult::UnsupportedType,
        }
    }
}

/// ASCII payload: one line per element, decoded by `ply-rs-bw`.
pub(super) fn read_ascii<R: BufRead>(
    reader: R,
    header: &Header,
    layout: &Layout,
    first_line: usize,
    mesh: &mut Soup,
    faces_first: &mut bool,
) -> Result<(), MeshError> {
    let mut lines = Lines::new(reader);
    lines.line = first_line.saturating_sub(1);
    let err = |(kind, msg): (Kind, String), line: usize| {
        MeshError::new(kind, Some(Location::Line(line)), msg)
    };
    let pv = Parser::<PlyVertex>::new();
    let pf = Parser::<PlyFace>::new();
    let ps = Parser::<Skip>::new();
    let mut poly = Vec::new();
    let mut vertices_done = false;
    for (ei, def) in header.elements.values().enumerate() {
        let total = def.count as u64;
        let is_vertex = ei == layout.vertex.0;
        let is_face = layout.face.is_some_and(|f| f.0 == ei);
        if is_vertex {
            mesh.positions.reserve(cap(total));
        } else if is_face {
            mesh.triangles.reserve(cap(total));
            *faces_first = !vertices_done;
        }
        for i in 0..total {
            let before = lines.line;
            let (ln, bytes) = loop {
                match lines.next_line() {
                    Err(e) => return Err(read_error(Location::Line(before + 1), e)),
                    Ok(None) => {
                        return Err(err(
                            (
                                Kind::UnexpectedEof,
                                format!("file ends after {i} of {total} {}", plural(def)),
                            ),
                            before,
                        ))
                    }
                    Ok(Some((ln, b))) if b.iter().all(u8::is_ascii_whitespace) => {
                        let _ = ln;
                        continue;
                    }
                    Ok(Some(x)) => break x,
                }
            };
            let Ok(text) = std::str::from_utf8(bytes) else {
                return Err(err(
                    (
                        Kind::Syntax,
                        "expected ASCII text, found invalid UTF-8".into(),
                    ),
                    ln,
                ));
            };
            let decode_err = |e: ply_rs_bw::parser::ParseError| {
                let msg = format!(
                    "cannot read {} {i}: {}",
                    singular(def),
                    e.to_string().replace("\n\t", "; ").trim_end()
                );
                err((Kind::Syntax, msg), ln)
            };
            if is_vertex {
                let v = pv.read_ascii_element(text, def).map_err(decode_err)?;
                check_vertex(i, &v.p).map_err(|e| err(e, ln))?;
                if mesh.positions.len() == TriMesh::MAX_VERTICES {
                    return Err(err(too_many_vertices(), ln));
                }
                mesh.positions.push(v.p);
            } else if is_face {
                let f = pf.read_ascii_element(text, def).map_err(decode_err)?;
                let nv = vertices_done.then_some(mesh.positions.len());
                add_face(i, f.indices.into_iter(), nv, &mut poly, &mut mesh.triangles)
                    .map_err(|e| err(e, ln))?;
            } else {
                ps.read_ascii_element(text, def).map_err(decode_err)?;
            }
        }
        if is_vertex {
            vertices_done = true;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::*;
    use crate::Location;

    #[test]
    fn ascii_with_extra_properties_and_elements() {
        let m = ply(ASCII.as_bytes()).unwrap();
        assert_eq!(
            m.positions(),
            vec![
                [0.0, 0.0, 0.0],
                [1.5, 0.0, 0.0],
                [1.0, 1.0, -2.0],
                [0.0, 1.0, 0.0],
                [9.0, 9.0, 9.0]
            ]
        );
        assert_eq!(m.triangles(), vec![[0, 1, 2], [0, 2, 3], [4, 0, 1]]);
    }

    #[test]
    fn ascii_errors_name_the_line() {
        // ply-rs-bw's grammar rejects "nan" and "inf" itself.
        let (l, m) = ply_err(ASCII.replace("1.5 0 0 0", "1.5 nan 0 0").as_bytes());
        assert_eq!(l, Some(Location::Line(17)));
        assert!(
            m.starts_with("cannot read vertex 1: ") && m.contains("'1.5 nan 0 0'"),
            "{m}"
        );
        assert!(!m.contains('\n'), "{m}");
        // Out of f32 range: parses to infinity.
        let (l, m) = ply_err(ASCII.replace("1.5 0 0 0", "1.5 1e99 0 0").as_bytes());
        assert_eq!(l, Some(Location::Line(17)));
        assert!(
            m.contains("vertex 1: coordinate y = inf is not finite"),
            "{m}"
        );
        let (l, m) = ply_err(ASCII.replace("3 4 0 1 1", "3 4 0 5 1").as_bytes());
        assert_eq!(l, Some(Location::Line(23)));
        assert_eq!(m, "face 1: vertex index 5 is out of range (expected 0..5)");
        let (l, m) = ply_err(ASCII.replace("1.5 0 0 0", "1.5 zero 0 0").as_bytes());
        assert_eq!(l, Some(Location::Line(17)));
        assert!(m.contains("cannot read vertex 1"), "{m}");
        let (l, m) = ply_err(ASCII.replace("3 4 0 1 1", "2 4 0 1").as_bytes());
        assert_eq!(
            (l, m.as_str()),
            (
                Some(Location::Line(23)),
                "face 1 has 2 vertices: expected at least 3"
            )
        );
        let cut = &ASCII[..ASCII.find("1 1 -2 7").unwrap()];
        let (l, m) = ply_err(cut.as_bytes());
        assert_eq!(
            (l, m.as_str()),
            (Some(Location::Line(17)), "file ends after 2 of 5 vertices")
        );
    }
}
