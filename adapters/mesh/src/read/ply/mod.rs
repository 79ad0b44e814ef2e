//! The PLY reader: [`read_ply`] parses the header with `ply-rs-bw`
//! ([`header`]: its grammar, with line numbers in its errors, and the
//! [`header::Layout`] of the mesh data in it), then decodes the payload:
//! ASCII through `ply-rs-bw` ([`ascii`], where parsing the text dominates
//! anyway), binary through a direct decoder of this crate ([`binary`], whose
//! documentation gives the measurements that justify it). This file holds
//! only the dispatch; what both payload decoders share (the checks of a vertex
//! and a face, the names of elements in messages, a byte-counting reader) is
//! in [`shared`].

mod ascii;
mod binary;
mod header;
mod shared;

use std::io::BufRead;

use ply_rs_bw::parser::{Parser, Reader};
use ply_rs_bw::ply::Encoding;

use crate::read::assemble::finish;
use crate::{MeshError, MeshErrorKind as Kind, TriMesh};
use ascii::read_ascii;
use binary::read_binary;
use header::{header_error, Layout, Skip};
use shared::{Counting, Soup};

/// Reads a PLY mesh (ASCII, binary little endian or binary big endian).
///
/// The `vertex` element must have scalar properties `x`, `y`, `z` of any
/// numeric type (converted to `f64`); the optional `face` element must have a
/// list property `vertex_indices` or `vertex_index` with an integer count type
/// and any integer index type. Other properties and other elements (edges,
/// materials, …) are skipped. Polygons are fan-triangulated. A file without a
/// `face` element gives a mesh without triangles. Data after the last element
/// is ignored.
///
/// Cost: one pass, O(size of the file); binary payloads are decoded directly
/// (at about 40 M elements/s; `read/ply/binary.rs` says why `ply-rs-bw` is
/// not used there), ASCII ones line by line by `ply-rs-bw`.
///
/// # Errors
/// A [`MeshError`] for a malformed header (at the header line, as reported by
/// `ply-rs-bw`), a missing `vertex` element or `x`/`y`/`z` property, a face
/// with fewer than three vertices, a negative or out-of-range index, a
/// non-finite coordinate, or a file that ends early ("file ends after N of M
/// vertices/faces"). Positions are [`Location::Line`](crate::Location::Line) for the header and
/// ASCII payloads and [`Location::Byte`](crate::Location::Byte) (offset of the record, or of the end
/// of the file when it is truncated) for binary payloads; errors about the
/// header as a whole (a missing element or property) have no location.
/// [`MeshError::kind`] tells the causes apart; the error has no path (see
/// [`MeshError::with_path`]).
///
/// ```
/// let text = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n\
///             property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\
///             0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
/// let m = bfg_mesh::read::read_ply(text.as_bytes()).unwrap();
/// assert_eq!(m.positions()[1], [1.0, 0.0, 0.0]);
/// assert_eq!(m.triangles(), vec![[0, 1, 2], [0, 2, 3]]);
/// ```
pub fn read_ply(reader: impl BufRead) -> Result<TriMesh, MeshError> {
    let mut counted = Counting {
        inner: reader,
        pos: 0,
    };
    let (header, first_payload_line) = {
        let mut pr = Reader::new(&mut counted);
        let header = Parser::<Skip>::new()
            .read_header(&mut pr)
            .map_err(|e| header_error(&e))?;
        (header, pr.line())
    };
    let layout = Layout::new(&header).map_err(|m| MeshError::new(Kind::InvalidHeader, None, m))?;
    let mut mesh = Soup::default();
    let mut faces_first = false;
    match header.encoding {
        Encoding::Ascii => read_ascii(
            &mut counted,
            &header,
            &layout,
            first_payload_line,
            &mut mesh,
            &mut faces_first,
        )?,
        Encoding::BinaryLittleEndian | Encoding::BinaryBigEndian => {
            let big = header.encoding == Encoding::BinaryBigEndian;
            read_binary(
                &mut counted,
                &header,
                &layout,
                big,
                &mut mesh,
                &mut faces_first,
            )?
        }
    }
    if faces_first {
        // The face element came before the vertex element: check now.
        let n = mesh.positions.len();
        if let Some(j) = mesh
            .triangles
            .iter()
            .position(|t| t.iter().any(|&c| c as usize >= n))
        {
            return Err(MeshError::new(
                Kind::IndexOutOfRange,
                None,
                format!("triangle {j} has a vertex index out of range (expected 0..{n})"),
            ));
        }
    }
    finish(mesh.positions, mesh.triangles)
}

/// Inputs and helpers shared by the tests of the PLY modules.
#[cfg(test)]
mod fixtures {
    use super::*;
    use crate::Location;

    pub(super) fn ply(bytes: &[u8]) -> Result<TriMesh, MeshError> {
        read_ply(bytes)
    }

    pub(super) fn ply_err(bytes: &[u8]) -> (Option<Location>, String) {
        let e = ply(bytes).expect_err("should fail");
        assert_eq!(e.path(), None);
        (e.location(), e.message().to_string())
    }

    pub(super) fn kind(bytes: &[u8]) -> Kind {
        ply(bytes).expect_err("should fail").kind()
    }

    pub(super) const ASCII: &str = "ply\nformat ascii 1.0\ncomment a square and a triangle\n\
element vertex 5\nproperty double x\nproperty float y\nproperty int z\nproperty uchar red\n\
element face 2\nproperty list uchar uint vertex_indices\nproperty float quality\n\
element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n\
0 0 0 255\n1.5 0 0 0\n1 1 -2 7\n0 1 0 0\n\n9 9 9 9\n4 0 1 2 3 0.5\n3 4 0 1 1\n0 1\n";

    /// A binary PLY: `positions` as float (or double) x y z plus an extra
    /// uchar property, faces as `list uchar int vertex_indices`.
    pub(super) fn binary(
        big: bool,
        positions: &[[f64; 3]],
        faces: &[Vec<i32>],
        double: bool,
    ) -> Vec<u8> {
        let t = if double { "double" } else { "float" };
        let mut out = format!(
            "ply\nformat binary_{}_endian 1.0\nelement vertex {}\nproperty {t} x\nproperty uchar flag\nproperty {t} y\nproperty {t} z\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
            if big { "big" } else { "little" },
            positions.len(),
            faces.len()
        )
        .into_bytes();
        for p in positions {
            for (k, c) in p.iter().enumerate() {
                let b: Vec<u8> = match (double, big) {
                    (true, true) => c.to_be_bytes().to_vec(),
                    (true, false) => c.to_le_bytes().to_vec(),
                    (false, true) => (*c as f32).to_be_bytes().to_vec(),
                    (false, false) => (*c as f32).to_le_bytes().to_vec(),
                };
                out.extend(b);
                if k == 0 {
                    out.push(0xAB);
                }
            }
        }
        for f in faces {
            out.push(f.len() as u8);
            for &i in f {
                out.extend(if big {
                    i.to_be_bytes()
                } else {
                    i.to_le_bytes()
                });
            }
        }
        out
    }

    pub(super) fn header_len(bytes: &[u8]) -> u64 {
        let s = b"end_header\n";
        (bytes.windows(s.len()).position(|w| w == s).unwrap() + s.len()) as u64
    }

    /// `bytes` with `from` replaced by `to` in the header only.
    pub(super) fn edit_header(bytes: &[u8], from: &str, to: &str) -> Vec<u8> {
        let h = header_len(bytes) as usize;
        let head = std::str::from_utf8(&bytes[..h]).unwrap().replace(from, to);
        let mut out = head.into_bytes();
        out.extend(&bytes[h..]);
        out
    }

    pub(super) const P: [[f64; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.5],
        [0.0, 1.0, -0.25],
    ];
}

#[cfg(test)]
mod tests {
    use super::fixtures::*;
    use crate::{Location, MeshErrorKind as Kind};

    #[test]
    fn huge_header_counts_fail_fast() {
        let good = binary(false, &P, &[vec![0, 1, 2]], false);
        let b = edit_header(&good, "element vertex 4", "element vertex 1000000000000");
        let (_, m) = ply_err(&b);
        // 52 bytes of vertices + 13 bytes of the face = 5 records.
        assert_eq!(m, "file ends after 5 of 1000000000000 vertices");
        let a = ASCII.replace("element face 2", "element face 1000000000000");
        let a = a.strip_suffix("0 1\n").unwrap();
        let (l, m) = ply_err(a.as_bytes());
        assert_eq!(
            (l, m.as_str()),
            (
                Some(Location::Line(23)),
                "file ends after 2 of 1000000000000 faces"
            )
        );
        // A face list claiming 2^31 entries.
        let b = binary(false, &P, &[], false);
        let b = edit_header(&b, "element face 0", "element face 1");
        let mut b = edit_header(&b, "list uchar int", "list int int");
        b.extend(i32::MAX.to_le_bytes());
        b.extend([0u8; 100]);
        assert_eq!(ply_err(&b).1, "file ends after 0 of 1 faces");
    }

    #[test]
    fn error_kinds() {
        let good = binary(false, &P, &[vec![0, 1, 2]], false);
        let h = header_len(&good) as usize;
        let mut nan = P;
        nan[1][0] = f64::NAN;
        let vertex_list = b"ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty list char float n\nproperty float x\nproperty float y\nproperty float z\nend_header\n\xff";
        for (bytes, k) in [
            (b"".to_vec(), Kind::InvalidHeader),
            (
                ASCII
                    .replace("element vertex", "element point")
                    .into_bytes(),
                Kind::InvalidHeader,
            ),
            (good[..h + 20].to_vec(), Kind::UnexpectedEof),
            (
                ASCII.replace("1.5 0 0 0", "1.5 zero 0 0").into_bytes(),
                Kind::Syntax,
            ),
            (
                ASCII.replace("1.5 0 0 0", "1.5 1e99 0 0").into_bytes(),
                Kind::NonFiniteCoordinate,
            ),
            (binary(false, &nan, &[], true), Kind::NonFiniteCoordinate),
            (
                binary(false, &P, &[vec![0, 1, 4]], false),
                Kind::IndexOutOfRange,
            ),
            (
                ASCII.replace("3 4 0 1 1", "3 4 0 5 1").into_bytes(),
                Kind::IndexOutOfRange,
            ),
            (binary(true, &P, &[vec![0, 1]], false), Kind::CountMismatch),
            (vertex_list.to_vec(), Kind::InvalidNumber),
        ] {
            assert_eq!(kind(&bytes), k, "{}", String::from_utf8_lossy(&bytes));
        }
    }

    #[test]
    fn faces_before_vertices_are_checked_at_the_end() {
        let a = "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n3 0 1 2\n0 0 0\n1 0 0\n0 1 0\n";
        assert_eq!(ply(a.as_bytes()).unwrap().triangles(), [[0, 1, 2]]);
        let e = ply(a.replace("3 0 1 2", "3 0 1 3").as_bytes()).unwrap_err();
        assert!(
            e.message()
                .contains("triangle 0 has a vertex index out of range"),
            "{e}"
        );
        assert_eq!(e.kind(), Kind::IndexOutOfRange);
    }
}
