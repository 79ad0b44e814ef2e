//! Binary PLY payloads (little and big endian), decoded directly.
//!
//! # Why binary PLY has its own decoder
//! `ply-rs-bw` 4.0 decodes one element at a time through the
//! [`PropertyAccess`] trait: for every element it constructs a value, matches
//! every property name as a string and, for list properties, allocates a
//! `Vec` per face; its default `DefaultElement` is even a map per element.
//! Measured on a 1M-vertex / 2M-face binary little-endian mesh held in
//! memory (release build, CPU time of the reading thread on this 2-core
//! machine): `DefaultElement` 1.1 M elements/s, the typed per-element path
//! (`Parser::<T>::read_payload_for_element` with small `PropertyAccess`
//! structs) 7.1 M/s, this module's direct decoder 41 M/s. The project asks
//! for at least 20 M (vertices + faces)/s. The direct decoder reads the rest
//! of the input into memory once (its size is that of the file, whatever the
//! header claims) and decodes records from the slice, with the property
//! layout resolved once from the header and a special loop for the usual
//! `list uchar int vertex_indices` triangle. It handles any binary layout
//! (scalar or list properties of any type, extra elements, which are
//! skipped), so binary files never need `ply-rs-bw`'s element decoding and
//! there is no fallback. `ply-rs-bw` still parses the header (its
//! grammar, with line numbers in its errors) and decodes ASCII payloads,
//! where parsing the text dominates anyway.

use std::io::BufRead;

use ply_rs_bw::ply::{Header, PropertyType, ScalarType};

use super::header::Layout;
use super::shared::{add_face, check_vertex, plural, singular, Counting, Soup};
use crate::read::assemble::{read_error, too_many_vertices};
use crate::{Location, MeshError, MeshErrorKind as Kind, TriMesh};

/// Byte size of a scalar type.
fn size(t: &ScalarType) -> usize {
    match t {
        ScalarType::Char | ScalarType::UChar => 1,
        ScalarType::Short | ScalarType::UShort => 2,
        ScalarType::Int | ScalarType::UInt | ScalarType::Float => 4,
        ScalarType::Double => 8,
    }
}

/// The `$ty` held in the first `$n` bytes of `$b`, in big-endian byte
/// order if `$big`, else little-endian.
macro_rules! from_bytes {
    ($ty:ty, $n:expr, $b:expr, $big:expr) => {{
        let a: [u8; $n] = $b[..$n].try_into().unwrap();
        if $big {
            <$ty>::from_be_bytes(a)
        } else {
            <$ty>::from_le_bytes(a)
        }
    }};
}

/// Decodes a scalar of type `t` from the start of `b` (which holds at least
/// `size(t)` bytes).
#[inline(always)]
fn decode(t: &ScalarType, b: &[u8], big: bool) -> f64 {
    match t {
        ScalarType::Char => b[0] as i8 as f64,
        ScalarType::UChar => b[0] as f64,
        ScalarType::Short => from_bytes!(i16, 2, b, big) as f64,
        ScalarType::UShort => from_bytes!(u16, 2, b, big) as f64,
        ScalarType::Int => from_bytes!(i32, 4, b, big) as f64,
        ScalarType::UInt => from_bytes!(u32, 4, b, big) as f64,
        ScalarType::Float => from_bytes!(f32, 4, b, big) as f64,
        ScalarType::Double => from_bytes!(f64, 8, b, big),
    }
}

/// Decodes an integer scalar (list counts and indices; `t` is not a float).
#[inline(always)]
fn decode_int(t: &ScalarType, b: &[u8], big: bool) -> i64 {
    match t {
        ScalarType::Char => b[0] as i8 as i64,
        ScalarType::UChar => b[0] as i64,
        ScalarType::Short => from_bytes!(i16, 2, b, big) as i64,
        ScalarType::UShort => from_bytes!(u16, 2, b, big) as i64,
        ScalarType::Int => from_bytes!(i32, 4, b, big) as i64,
        ScalarType::UInt => from_bytes!(u32, 4, b, big) as i64,
        ScalarType::Float | ScalarType::Double => unreachable!("checked by Layout::new"),
    }
}

/// Binary payload, decoded directly from memory: the rest of the input is
/// read at once (memory O(file size), never more than the file holds,
/// whatever the header claims), then records are decoded from the slice.
pub(super) fn read_binary<R: BufRead>(
    reader: &mut Counting<R>,
    header: &Header,
    layout: &Layout,
    big: bool,
    mesh: &mut Soup,
    faces_first: &mut bool,
) -> Result<(), MeshError> {
    let base = reader.pos;
    let mut data = Vec::new();
    // `inner`, not the counting wrapper: `BufRead`/`File` implement
    // `read_to_end` without zeroing the buffer first.
    reader
        .inner
        .read_to_end(&mut data)
        .map_err(|e| read_error(Location::Byte(base + data.len() as u64), e))?;
    let data = &data[..];
    let len = data.len();
    let err = |at: usize, (kind, msg): (Kind, String)| {
        MeshError::new(kind, Some(Location::Byte(base + at as u64)), msg)
    };
    let mut at = 0usize;
    let mut poly = Vec::new();
    let mut idx: Vec<i64> = Vec::new();
    let mut vertices_done = false;
    for (ei, def) in header.elements.values().enumerate() {
        let total = def.count as u64;
        let is_vertex = ei == layout.vertex.0;
        let face_prop = layout.face.filter(|f| f.0 == ei).map(|f| f.1);
        let props: Vec<&PropertyType> = def.properties.values().map(|p| &p.data_type).collect();
        let ends = |i: u64| {
            err(
                len,
                (
                    Kind::UnexpectedEof,
                    format!("file ends after {i} of {total} {}", plural(def)),
                ),
            )
        };
        let fixed: Option<usize> = props
            .iter()
            .map(|t| match t {
                PropertyType::Scalar(s) => Some(size(s)),
                PropertyType::List(..) => None,
            })
            .sum();
        // Capacities: what the header claims, but no more than the rest of
        // the file can hold (a vertex record has at least one byte, a face
        // at least 1 + 3 bytes).
        let rest = (len - at) as u64;
        if is_vertex {
            let min = fixed.unwrap_or(1).max(1) as u64;
            mesh.positions.reserve(total.min(rest / min) as usize);
        } else if face_prop.is_some() {
            mesh.triangles.reserve(total.min(rest / 4) as usize);
            *faces_first = !vertices_done;
        }
        let nv = vertices_done.then_some(mesh.positions.len());
        if let Some(stride) = fixed {
            // Only scalar properties: fixed-size records.
            let avail = (len - at)
                .checked_div(stride)
                .map_or(u64::MAX, |n| n as u64);
            let whole = total.min(avail) as usize;
            if is_vertex {
                let mut offs = [
                    (0usize, ScalarType::Float),
                    (0, ScalarType::Float),
                    (0, ScalarType::Float),
                ];
                for (k, &p) in layout.vertex.1.iter().enumerate() {
                    let off: usize = props[..p]
                        .iter()
                        .map(|t| match t {
                            PropertyType::Scalar(s) => size(s),
                            PropertyType::List(..) => 0,
                        })
                        .sum();
                    let PropertyType::Scalar(s) = props[p] else {
                        unreachable!("checked by Layout::new")
                    };
                    offs[k] = (off, s.clone());
                }
                let [(o0, t0), (o1, t1), (o2, t2)] = &offs;
                let records = &data[at..at + whole * stride];
                for (r, rec) in records.chunks_exact(stride).enumerate() {
                    let p = [
                        decode(t0, &rec[*o0..], big),
                        decode(t1, &rec[*o1..], big),
                        decode(t2, &rec[*o2..], big),
                    ];
                    if !(p[0].is_finite() && p[1].is_finite() && p[2].is_finite()) {
                        return Err(err(
                            at + r * stride,
                            check_vertex(r as u64, &p).unwrap_err(),
                        ));
                    }
                    if mesh.positions.len() == TriMesh::MAX_VERTICES {
                        return Err(err(at + r * stride, too_many_vertices()));
                    }
                    mesh.positions.push(p);
                }
            }
            if (whole as u64) < total {
                return Err(ends(whole as u64));
            }
            at += whole * stride;
        } else if let (
            Some(_),
            [PropertyType::List(ScalarType::UChar, it @ (ScalarType::Int | ScalarType::UInt))],
        ) = (face_prop, &props[..])
        {
            // The common face layout: `list uchar int|uint vertex_indices`.
            let signed = matches!(it, ScalarType::Int);
            let limit = nv.map_or(u32::MAX as u64 + 1, |n| n as u64);
            let word = |b: &[u8]| -> i64 {
                let u = from_bytes!(u32, 4, b, big);
                if signed {
                    u as i32 as i64
                } else {
                    u as i64
                }
            };
            for j in 0..total {
                let Some(&n) = data.get(at) else {
                    return Err(ends(j));
                };
                let n = n as usize;
                let end = at + 1 + 4 * n;
                if end > len {
                    return Err(ends(j));
                }
                let rec = &data[at + 1..end];
                if n == 3 {
                    let t = [word(rec), word(&rec[4..]), word(&rec[8..])];
                    if t.iter().all(|&c| (0..limit as i64).contains(&c)) {
                        mesh.triangles.push(t.map(|c| c as u32));
                        at = end;
                        continue;
                    }
                }
                add_face(
                    j,
                    rec.chunks_exact(4).map(word),
                    nv,
                    &mut poly,
                    &mut mesh.triangles,
                )
                .map_err(|m| err(at, m))?;
                at = end;
            }
        } else {
            // Some list property: walk each record.
            let mut p3 = [0.0f64; 3];
            for i in 0..total {
                let start = at;
                for (pi, t) in props.iter().enumerate() {
                    match t {
                        PropertyType::Scalar(s) => {
                            let n = size(s);
                            if at + n > len {
                                return Err(ends(i));
                            }
                            if is_vertex {
                                if let Some(k) = layout.vertex.1.iter().position(|&q| q == pi) {
                                    p3[k] = decode(s, &data[at..], big);
                                }
                            }
                            at += n;
                        }
                        PropertyType::List(ct, it) => {
                            let n = size(ct);
                            if at + n > len {
                                return Err(ends(i));
                            }
                            let count = decode_int(ct, &data[at..], big);
                            at += n;
                            if count < 0 {
                                return Err(err(
                                    start,
                                    (
                                        Kind::InvalidNumber,
                                        format!(
                                            "{} {i}: list length {count} is negative",
                                            singular(def)
                                        ),
                                    ),
                                ));
                            }
                            let item = size(it);
                            let bytes = count as u64 * item as u64;
                            if bytes > (len - at) as u64 {
                                return Err(ends(i));
                            }
                            let list = &data[at..at + bytes as usize];
                            at += bytes as usize;
                            if face_prop == Some(pi) {
                                idx.clear();
                                idx.extend(list.chunks_exact(item).map(|b| decode_int(it, b, big)));
                                add_face(
                                    i,
                                    idx.iter().copied(),
                                    nv,
                                    &mut poly,
                                    &mut mesh.triangles,
                                )
                                .map_err(|m| err(start, m))?;
                            }
                        }
                    }
                }
                if is_vertex {
                    check_vertex(i, &p3).map_err(|m| err(start, m))?;
                    if mesh.positions.len() == TriMesh::MAX_VERTICES {
                        return Err(err(start, too_many_vertices()));
                    }
                    mesh.positions.push(p3);
                }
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
    fn binary_little_and_big_endian() {
        for big in [false, true] {
            for double in [false, true] {
                let b = binary(big, &P, &[vec![0, 1, 2, 3], vec![3, 2, 1]], double);
                let m = ply(&b).unwrap();
                assert_eq!(m.positions(), P.to_vec(), "big {big} double {double}");
                assert_eq!(m.triangles(), vec![[0, 1, 2], [0, 2, 3], [3, 2, 1]]);
            }
        }
    }

    #[test]
    fn binary_vertex_element_with_a_list_and_short_indices() {
        // Vertex with a list property (slow walk), face indices as ushort,
        // face element before an extra element with a list.
        let mut b = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty list uchar float normal\nproperty short x\nproperty short y\nproperty short z\nelement face 1\nproperty list ushort ushort vertex_index\nelement extra 1\nproperty list int double stuff\nend_header\n".to_vec();
        for (k, p) in [[0i16, 0, 0], [2, 0, 0], [0, 3, -1]].iter().enumerate() {
            b.push(k as u8);
            b.extend(std::iter::repeat_n(0u8, 4 * k));
            for c in p {
                b.extend(c.to_le_bytes());
            }
        }
        b.extend(3u16.to_le_bytes());
        for i in [2u16, 1, 0] {
            b.extend(i.to_le_bytes());
        }
        b.extend(1i32.to_le_bytes());
        b.extend(7.5f64.to_le_bytes());
        let m = ply(&b).unwrap();
        assert_eq!(
            m.positions(),
            vec![[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 3.0, -1.0]]
        );
        assert_eq!(m.triangles(), vec![[2, 1, 0]]);
    }

    #[test]
    fn binary_errors_name_the_byte() {
        let good = binary(false, &P, &[vec![0, 1, 2]], false);
        let h = header_len(&good);
        // Vertex records are 13 bytes; faces start at h + 52.
        let (l, m) = ply_err(&good[..(h + 20) as usize]);
        assert_eq!(
            (l, m.as_str()),
            (
                Some(Location::Byte(h + 20)),
                "file ends after 1 of 4 vertices"
            )
        );
        let (l, m) = ply_err(&good[..(h + 52 + 5) as usize]);
        assert_eq!(
            (l, m.as_str()),
            (Some(Location::Byte(h + 57)), "file ends after 0 of 1 faces")
        );
        let bad = binary(false, &P, &[vec![0, 1, 4]], false);
        let (l, m) = ply_err(&bad);
        assert_eq!(l, Some(Location::Byte(h + 52)));
        assert_eq!(m, "face 0: vertex index 4 is out of range (expected 0..4)");
        let bad = binary(false, &P, &[vec![0, -1, 2]], false);
        assert!(ply_err(&bad).1.contains("vertex index -1 is out of range"));
        let bad = binary(false, &P, &[vec![0, 1]], false);
        assert_eq!(
            ply_err(&bad).1,
            "face 0 has 2 vertices: expected at least 3"
        );
        let mut nan = P;
        nan[2][1] = f64::NAN;
        let b = binary(true, &nan, &[], false);
        let (l, m) = ply_err(&b);
        assert_eq!(l, Some(Location::Byte(header_len(&b) + 26)));
        assert!(
            m.contains("vertex 2: coordinate y = NaN is not finite"),
            "{m}"
        );
    }
}
