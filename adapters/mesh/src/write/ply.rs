//! PLY writer for meshes, optionally coloured by segment.

use std::io::{self, Write};

use super::checks::{buffered, check_len, invalid_input};
use super::palette::segment_color;
use crate::TriMesh;

/// Segment labels to attach to a written mesh.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Labels<'a> {
    /// No labels: positions and faces only.
    #[default]
    None,
    /// One label per vertex (`mesh.vertex_count()` entries).
    PerVertex(&'a [u32]),
    /// One label per face (`mesh.face_count()` entries).
    PerFace(&'a [u32]),
}

/// How [`write_ply_with`] encodes the file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PlyOptions {
    /// `format ascii 1.0` instead of `format binary_little_endian 1.0`
    /// (the default). ASCII is about twice as large and five times slower
    /// to write (measured on a 2M-face grid).
    pub ascii: bool,
}

/// Writes `mesh` as binary little-endian PLY without labels: `element
/// vertex` with `float x y z`, `element face` with `list uchar int
/// vertex_indices`. Same as [`write_ply_with`] with [`Labels::None`] and
/// default options; see there for costs and errors.
///
/// ```
/// let mut out = Vec::new();
/// bfg_mesh::write::write_ply(&mut out, &bfg_mesh::shapes::tetrahedron()).unwrap();
/// assert!(out.starts_with(b"ply\nformat binary_little_endian 1.0\n"));
/// // the header, then 4 vertices of 12 bytes and 4 faces of 13 bytes
/// let header = out.windows(11).position(|w| w == b"end_header\n").unwrap() + 11;
/// assert_eq!(out.len(), header + 4 * 12 + 4 * 13);
/// ```
pub fn write_ply(w: impl Write, mesh: &TriMesh) -> io::Result<()> {
    write_ply_with(w, mesh, Labels::None, PlyOptions::default())
}

/// Writes `mesh` as binary little-endian PLY with segment `labels`: see
/// [`write_ply_with`].
///
/// ```
/// use bfg_mesh::write::{write_ply_segmented, Labels};
/// let m = bfg_mesh::shapes::tetrahedron();
/// let mut out = Vec::new();
/// write_ply_segmented(&mut out, &m, Labels::PerFace(&[0, 0, 1, 1])).unwrap();
/// let text = String::from_utf8_lossy(&out);
/// assert!(text.contains("element face 4\nproperty list uchar int vertex_indices\n\
///                        property uchar red\n"));
/// ```
pub fn write_ply_segmented(w: impl Write, mesh: &TriMesh, labels: Labels<'_>) -> io::Result<()> {
    write_ply_with(w, mesh, labels, PlyOptions::default())
}

/// Writes `mesh` as PLY, binary little-endian or ASCII per `options`.
///
/// Layout (the header lists exactly these, in this order):
/// - `element vertex V`: `property float x`, `y`, `z` (positions rounded to
///   `f32`, which MeshLab and Blender expect);
/// - `element face F`: `property list uchar int vertex_indices` (always 3);
/// - on the labelled element (vertex for [`Labels::PerVertex`], face for
///   [`Labels::PerFace`]): `property uchar red`, `green`, `blue` — the
///   [`segment_color`] of the label — then `property int segment`, the label,
///   with `u32::MAX` (unlabelled) written as `-1`.
///
/// MeshLab shows both vertex and face colours; Blender's importer shows
/// vertex colours only (for faces in Blender use OBJ + MTL). Both ignore the
/// `segment` property, which is there for programs.
/// In binary a vertex takes 12 bytes (+ 7 labelled), a face 13 bytes (+ 7).
/// ASCII numbers use Rust's shortest round-trip formatting of `f32`, so the
/// bytes are deterministic. Cost O(V + F) time, O(1) extra memory (output is
/// buffered internally in 64 KiB chunks).
///
/// # Errors
/// `InvalidInput`, before anything is written, if the label slice has the
/// wrong length, a label other than `u32::MAX` exceeds `i32::MAX`, the mesh
/// has more than `i32::MAX` vertices, or a coordinate does not fit in `f32`
/// (its magnitude exceeds about 3.4e38). Otherwise any I/O error of `w`.
///
/// ```
/// use bfg_mesh::write::{write_ply_with, Labels, PlyOptions};
/// let m = bfg_mesh::TriMesh::new(
///     vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.5, 0.0]],
///     vec![[0, 1, 2]],
/// ).unwrap();
/// let mut out = Vec::new();
/// write_ply_with(&mut out, &m, Labels::PerFace(&[1]), PlyOptions { ascii: true }).unwrap();
/// let text = String::from_utf8(out).unwrap();
/// assert!(text.ends_with("end_header\n0 0 0\n1 0 0\n0 0.5 0\n3 0 1 2 60 180 75 1\n"));
/// ```
pub fn write_ply_with(
    w: impl Write,
    mesh: &TriMesh,
    labels: Labels<'_>,
    options: PlyOptions,
) -> io::Result<()> {
    validate(mesh, labels)?;
    let mut w = buffered(w);
    w.write_all(header(mesh, labels, options.ascii).as_bytes())?;
    let vertex_labels = match labels {
        Labels::PerVertex(l) => Some(l),
        _ => None,
    };
    let face_labels = match labels {
        Labels::PerFace(l) => Some(l),
        _ => None,
    };
    if options.ascii {
        for (v, p) in mesh.positions().iter().enumerate() {
            let [x, y, z] = p.map(|c| c as f32);
            write!(w, "{x} {y} {z}")?;
            if let Some(l) = vertex_labels {
                write_label_ascii(&mut w, l[v])?;
            }
            w.write_all(b"\n")?;
        }
        for (f, t) in mesh.triangles().iter().enumerate() {
            write!(w, "3 {} {} {}", t[0], t[1], t[2])?;
            if let Some(l) = face_labels {
                write_label_ascii(&mut w, l[f])?;
            }
            w.write_all(b"\n")?;
        }
    } else {
        for (v, p) in mesh.positions().iter().enumerate() {
            let mut rec = [0u8; 19];
            for (k, c) in p.iter().enumerate() {
                rec[4 * k..4 * k + 4].copy_from_slice(&(*c as f32).to_le_bytes());
            }
            let n = match vertex_labels {
                Some(l) => {
                    label_bytes(&mut rec[12..19], l[v]);
                    19
                }
                None => 12,
            };
            w.write_all(&rec[..n])?;
        }
        for (f, t) in mesh.triangles().iter().enumerate() {
            let mut rec = [0u8; 20];
            rec[0] = 3;
            for (k, &i) in t.iter().enumerate() {
                // i < vertex_count <= i32::MAX (checked), so `as i32` is exact.
                rec[1 + 4 * k..5 + 4 * k].copy_from_slice(&(i as i32).to_le_bytes());
            }
            let n = match face_labels {
                Some(l) => {
                    label_bytes(&mut rec[13..20], l[f]);
                    20
                }
                None => 13,
            };
            w.write_all(&rec[..n])?;
        }
    }
    w.flush()
}

/// The `int segment` value of a label (`u32::MAX` -> -1; others were checked
/// to fit).
pub(crate) fn segment_int(label: u32) -> i32 {
    if label == u32::MAX {
        -1
    } else {
        label as i32
    }
}

fn write_label_ascii(w: &mut impl Write, label: u32) -> io::Result<()> {
    let [r, g, b] = segment_color(label);
    write!(w, " {r} {g} {b} {}", segment_int(label))
}

fn label_bytes(out: &mut [u8], label: u32) {
    out[..3].copy_from_slice(&segment_color(label));
    out[3..7].copy_from_slice(&segment_int(label).to_le_bytes());
}

/// Checks everything that could make the output wrong, before writing.
fn validate(mesh: &TriMesh, labels: Labels<'_>) -> io::Result<()> {
    if mesh.vertex_count() > i32::MAX as usize {
        return Err(invalid_input(format!(
            "PLY `int` vertex indices hold at most {} vertices, the mesh has {}",
            i32::MAX,
            mesh.vertex_count()
        )));
    }
    let (what, l) = match labels {
        Labels::None => ("", &[][..]),
        Labels::PerVertex(l) => {
            check_len("vertex", l, mesh.vertex_count())?;
            ("vertex", l)
        }
        Labels::PerFace(l) => {
            check_len("face", l, mesh.face_count())?;
            ("face", l)
        }
    };
    check_labels_fit_int(what, l)?;
    if let Some((v, c)) = mesh.positions().iter().enumerate().find_map(|(v, p)| {
        p.iter()
            .find(|c| !(**c as f32).is_finite())
            .map(|c| (v, *c))
    }) {
        return Err(invalid_input(format!(
            "vertex {v} has coordinate {c}, which does not fit in a PLY float (f32)"
        )));
    }
    Ok(())
}

/// Labels other than `u32::MAX` must fit in a PLY `int`.
pub(crate) fn check_labels_fit_int(what: &str, labels: &[u32]) -> io::Result<()> {
    match labels
        .iter()
        .position(|&l| l != u32::MAX && l > i32::MAX as u32)
    {
        Some(i) => Err(invalid_input(format!(
            "{what} {i} has label {}, which does not fit in a PLY int (only u32::MAX, \
             unlabelled, may exceed i32::MAX)",
            labels[i]
        ))),
        None => Ok(()),
    }
}

fn header(mesh: &TriMesh, labels: Labels<'_>, ascii: bool) -> String {
    const LABEL_PROPS: &str = "property uchar red\nproperty uchar green\n\
                               property uchar blue\nproperty int segment\n";
    let mut h = String::from("ply\n");
    h.push_str(if ascii {
        "format ascii 1.0\n"
    } else {
        "format binary_little_endian 1.0\n"
    });
    h.push_str("comment written by bfg-mesh\n");
    if !matches!(labels, Labels::None) {
        h.push_str("comment segment: segment id, -1 = unlabelled\n");
    }
    h.push_str(&format!(
        "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n",
        mesh.vertex_count()
    ));
    if matches!(labels, Labels::PerVertex(_)) {
        h.push_str(LABEL_PROPS);
    }
    h.push_str(&format!(
        "element face {}\nproperty list uchar int vertex_indices\n",
        mesh.face_count()
    ));
    if matches!(labels, Labels::PerFace(_)) {
        h.push_str(LABEL_PROPS);
    }
    h.push_str("end_header\n");
    h
}

#[cfg(test)]
mod tests {
    use super::*;
    use ply_rs_bw::parser::Parser;
    use ply_rs_bw::ply::{DefaultElement, Property};

    fn two_triangles() -> TriMesh {
        TriMesh::new(
            vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [-0.25, 1.0, 1e-3],
            ],
            vec![[0, 1, 2], [0, 2, 3]],
        )
        .unwrap()
    }

    fn ascii(mesh: &TriMesh, labels: Labels<'_>) -> String {
        let mut out = Vec::new();
        write_ply_with(&mut out, mesh, labels, PlyOptions { ascii: true }).unwrap();
        String::from_utf8(out).unwrap()
    }

    fn binary(mesh: &TriMesh, labels: Labels<'_>) -> Vec<u8> {
        let mut out = Vec::new();
        write_ply_segmented(&mut out, mesh, labels).unwrap();
        out
    }

    #[test]
    fn ascii_plain_exact() {
        let expected = "ply\nformat ascii 1.0\ncomment written by bfg-mesh\n\
            element vertex 4\nproperty float x\nproperty float y\nproperty float z\n\
            element face 2\nproperty list uchar int vertex_indices\nend_header\n\
            0 0 0\n1 0 0\n1 1 0\n-0.25 1 0.001\n3 0 1 2\n3 0 2 3\n";
        assert_eq!(ascii(&two_triangles(), Labels::None), expected);
    }

    #[test]
    fn ascii_per_face_exact() {
        let expected = "ply\nformat ascii 1.0\ncomment written by bfg-mesh\n\
            comment segment: segment id, -1 = unlabelled\n\
            element vertex 4\nproperty float x\nproperty float y\nproperty float z\n\
            element face 2\nproperty list uchar int vertex_indices\n\
            property uchar red\nproperty uchar green\nproperty uchar blue\n\
            property int segment\nend_header\n\
            0 0 0\n1 0 0\n1 1 0\n-0.25 1 0.001\n\
            3 0 1 2 67 99 216 3\n3 0 2 3 128 128 128 -1\n";
        let got = ascii(&two_triangles(), Labels::PerFace(&[3, u32::MAX]));
        assert_eq!(got, expected);
    }

    #[test]
    fn ascii_per_vertex_exact() {
        let expected = "ply\nformat ascii 1.0\ncomment written by bfg-mesh\n\
            comment segment: segment id, -1 = unlabelled\n\
            element vertex 4\nproperty float x\nproperty float y\nproperty float z\n\
            property uchar red\nproperty uchar green\nproperty uchar blue\n\
            property int segment\n\
            element face 2\nproperty list uchar int vertex_indices\nend_header\n\
            0 0 0 230 25 75 0\n1 0 0 230 25 75 0\n1 1 0 60 180 75 1\n\
            -0.25 1 0.001 60 180 75 1\n3 0 1 2\n3 0 2 3\n";
        let got = ascii(&two_triangles(), Labels::PerVertex(&[0, 0, 1, 1]));
        assert_eq!(got, expected);
    }

    #[test]
    fn binary_plain_layout_and_length() {
        let m = two_triangles();
        let mut out = Vec::new();
        write_ply(&mut out, &m).unwrap();
        let header = "ply\nformat binary_little_endian 1.0\ncomment written by bfg-mesh\n\
            element vertex 4\nproperty float x\nproperty float y\nproperty float z\n\
            element face 2\nproperty list uchar int vertex_indices\nend_header\n";
        assert!(out.starts_with(header.as_bytes()));
        assert_eq!(out.len(), header.len() + 4 * 12 + 2 * 13);
        let body = &out[header.len()..];
        // vertex 3: -0.25, 1, 0.001 as f32 LE
        assert_eq!(&body[36..40], &(-0.25f32).to_le_bytes());
        assert_eq!(&body[40..44], &1.0f32.to_le_bytes());
        assert_eq!(&body[44..48], &0.001f32.to_le_bytes());
        // face 1: 3, 0, 2, 3
        assert_eq!(&body[61..74], &[3, 0, 0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0][..]);
    }

    #[test]
    fn binary_labelled_lengths() {
        let m = two_triangles();
        let f = binary(&m, Labels::PerFace(&[0, 1]));
        let hf = ascii(&m, Labels::PerFace(&[0, 1]));
        let hf_len = hf.find("end_header\n").unwrap() + "end_header\n".len();
        // the binary header is the ASCII one with another format line
        let extra = "binary_little_endian".len() - "ascii".len();
        assert_eq!(f.len(), hf_len + extra + 4 * 12 + 2 * 20);
        assert_eq!(&f[f.len() - 7..], &[60, 180, 75, 1, 0, 0, 0][..]);
        let v = binary(&m, Labels::PerVertex(&[0, 1, 2, u32::MAX]));
        let hv = ascii(&m, Labels::PerVertex(&[0, 1, 2, 3]));
        let hv_len = hv.find("end_header\n").unwrap() + "end_header\n".len();
        assert_eq!(v.len(), hv_len + extra + 4 * 19 + 2 * 13);
        // last vertex: unlabelled grey, -1
        let last = hv_len + extra + 3 * 19;
        assert_eq!(
            &v[last + 12..last + 19],
            &[128, 128, 128, 255, 255, 255, 255][..]
        );
    }

    fn get<'a>(e: &'a DefaultElement, k: &str) -> &'a Property {
        e.get(k).unwrap_or_else(|| panic!("missing property {k}"))
    }

    #[test]
    fn binary_parses_back_with_ply_rs() {
        let m = two_triangles();
        for labels in [
            Labels::None,
            Labels::PerFace(&[7, u32::MAX]),
            Labels::PerVertex(&[0, 1, 2, 3]),
        ] {
            let bytes = binary(&m, labels);
            let ply = Parser::<DefaultElement>::new()
                .read_ply(&mut &bytes[..])
                .expect("valid PLY");
            let verts = &ply.payload["vertex"];
            let faces = &ply.payload["face"];
            assert_eq!(verts.len(), 4);
            assert_eq!(faces.len(), 2);
            for (v, p) in m.positions().iter().enumerate() {
                for (k, name) in ["x", "y", "z"].iter().enumerate() {
                    assert_eq!(get(&verts[v], name), &Property::Float(p[k] as f32));
                }
            }
            for (f, t) in m.triangles().iter().enumerate() {
                let idx = t.map(|i| i as i32).to_vec();
                assert_eq!(get(&faces[f], "vertex_indices"), &Property::ListInt(idx));
            }
            match labels {
                Labels::PerFace(l) => {
                    for (f, &lab) in l.iter().enumerate() {
                        let [r, g, b] = segment_color(lab);
                        assert_eq!(get(&faces[f], "red"), &Property::UChar(r));
                        assert_eq!(get(&faces[f], "green"), &Property::UChar(g));
                        assert_eq!(get(&faces[f], "blue"), &Property::UChar(b));
                        assert_eq!(get(&faces[f], "segment"), &Property::Int(segment_int(lab)));
                    }
                    assert_eq!(get(&faces[1], "segment"), &Property::Int(-1));
                    assert!(verts[0].get("red").is_none());
                }
                Labels::PerVertex(l) => {
                    for (v, &lab) in l.iter().enumerate() {
                        assert_eq!(get(&verts[v], "segment"), &Property::Int(lab as i32));
                        let [r, _, _] = segment_color(lab);
                        assert_eq!(get(&verts[v], "red"), &Property::UChar(r));
                    }
                    assert!(faces[0].get("red").is_none());
                }
                Labels::None => assert!(verts[0].get("segment").is_none()),
            }
        }
    }

    #[test]
    fn ascii_parses_back_with_ply_rs() {
        let m = two_triangles();
        let text = ascii(&m, Labels::PerFace(&[2, 5]));
        let ply = Parser::<DefaultElement>::new()
            .read_ply(&mut text.as_bytes())
            .expect("valid PLY");
        assert_eq!(get(&ply.payload["face"][1], "segment"), &Property::Int(5));
        assert_eq!(get(&ply.payload["vertex"][3], "x"), &Property::Float(-0.25));
    }

    #[test]
    fn deterministic_bytes() {
        let m = two_triangles();
        let a = binary(&m, Labels::PerFace(&[1, 0]));
        let b = binary(&m, Labels::PerFace(&[1, 0]));
        assert_eq!(a, b);
    }

    #[test]
    fn errors_before_writing() {
        let m = two_triangles();
        let mut out = Vec::new();
        let e = write_ply_segmented(&mut out, &m, Labels::PerFace(&[0])).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::InvalidInput);
        assert_eq!(
            e.to_string(),
            "expected 2 face labels (one per face), got 1"
        );
        let e = write_ply_segmented(&mut out, &m, Labels::PerVertex(&[0; 5])).unwrap_err();
        assert_eq!(
            e.to_string(),
            "expected 4 vertex labels (one per vertex), got 5"
        );
        let big = i32::MAX as u32 + 1;
        let e = write_ply_segmented(&mut out, &m, Labels::PerFace(&[0, big])).unwrap_err();
        assert!(
            e.to_string().starts_with("face 1 has label 2147483648"),
            "{e}"
        );
        let (mut p, t) = m.clone().into_parts();
        p[2][1] = 1e39;
        let far = TriMesh::new(p, t).unwrap();
        let e = write_ply(&mut out, &far).unwrap_err();
        assert!(e.to_string().starts_with("vertex 2 has coordinate"), "{e}");
        assert!(out.is_empty());
    }

    #[test]
    fn empty_mesh() {
        let text = ascii(&TriMesh::default(), Labels::PerFace(&[]));
        assert!(text.contains("element vertex 0\n"));
        assert!(text.ends_with("property int segment\nend_header\n"));
    }
}
