//! The PLY reader: header and ASCII payload through `ply-rs-bw`, binary
//! payload through a direct decoder.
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

use std::io::{self, BufRead, Read};

use ply_rs_bw::parser::{Parser, Reader};
use ply_rs_bw::ply::{
    ElementDef, Encoding, Header, Property, PropertyAccess, PropertyAccessResult, PropertyType,
    ScalarType,
};

use super::{cap, fan, finish, read_error, too_many_vertices, Lines};
use crate::{Location, MeshError, MeshErrorKind as Kind, TriMesh};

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
/// (see the module documentation), ASCII ones line by line by `ply-rs-bw`.
///
/// # Errors
/// A [`MeshError`] for a malformed header (at the header line, as reported by
/// `ply-rs-bw`), a missing `vertex` element or `x`/`y`/`z` property, a face
/// with fewer than three vertices, a negative or out-of-range index, a
/// non-finite coordinate, or a file that ends early ("file ends after N of M
/// vertices/faces"). Positions are [`Location::Line`] for the header and
/// ASCII payloads and [`Location::Byte`] (offset of the record, or of the end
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

/// The vertices and triangles read so far.
#[derive(Default)]
struct Soup {
    positions: Vec<[f64; 3]>,
    triangles: Vec<[u32; 3]>,
}

/// A `ply-rs-bw` header error as a [`MeshError`] at its line.
fn header_error(e: &ply_rs_bw::parser::ParseError) -> MeshError {
    let text = e.to_string();
    match e.line() {
        Some(l) => {
            let prefix = format!("Line {l}: ");
            let msg = text.strip_prefix(&prefix).unwrap_or(&text);
            MeshError::new(
                Kind::InvalidHeader,
                Some(Location::Line(l)),
                format!("invalid PLY header: {msg}"),
            )
        }
        None => MeshError::new(
            Kind::InvalidHeader,
            None,
            format!("invalid PLY header: {text}"),
        ),
    }
}

/// Where the mesh data is in the header: element indices and the property
/// positions inside them.
struct Layout {
    /// Index of the `vertex` element and of its `x`, `y`, `z` properties.
    vertex: (usize, [usize; 3]),
    /// Index of the `face` element and of its index-list property.
    face: Option<(usize, usize)>,
}

impl Layout {
    fn new(header: &Header) -> Result<Layout, String> {
        let elements: Vec<&ElementDef> = header.elements.values().collect();
        let Some(vi) = elements.iter().position(|e| e.name == "vertex") else {
            return Err("the PLY header has no 'vertex' element".into());
        };
        let v = elements[vi];
        let mut xyz = [0; 3];
        for (k, name) in ["x", "y", "z"].iter().enumerate() {
            let Some(p) = v.properties.get_index_of(*name) else {
                return Err(format!("the 'vertex' element has no property '{name}'"));
            };
            if !matches!(v.properties[p].data_type, PropertyType::Scalar(_)) {
                return Err(format!(
                    "vertex property '{name}' is a list: expected a scalar number"
                ));
            }
            xyz[k] = p;
        }
        let face = match elements.iter().position(|e| e.name == "face") {
            None => None,
            Some(fi) => {
                let f = elements[fi];
                let Some(p) = f
                    .properties
                    .get_index_of("vertex_indices")
                    .or_else(|| f.properties.get_index_of("vertex_index"))
                else {
                    return Err(
                        "the 'face' element has no list property 'vertex_indices' or 'vertex_index'"
                            .into(),
                    );
                };
                match &f.properties[p].data_type {
                    PropertyType::List(count, item) if is_int(count) && is_int(item) => {}
                    t => {
                        return Err(format!(
                            "face property '{}' has type {t:?}: expected a list of integers with an integer count",
                            f.properties[p].name
                        ))
                    }
                }
                Some((fi, p))
            }
        };
        // Every list count type must be an integer for the payload to be
        // readable at all.
        for e in &elements {
            for p in e.properties.values() {
                if let PropertyType::List(c, _) = &p.data_type {
                    if !is_int(c) {
                        return Err(format!(
                            "property '{}' of element '{}' has a list count of type {c:?}: expected an integer type",
                            p.name, e.name
                        ));
                    }
                }
            }
        }
        Ok(Layout {
            vertex: (vi, xyz),
            face,
        })
    }
}

fn is_int(t: &ScalarType) -> bool {
    !matches!(t, ScalarType::Float | ScalarType::Double)
}

/// What the elements are called in "file ends after N of M …" messages.
fn plural(e: &ElementDef) -> String {
    match e.name.as_str() {
        "vertex" => "vertices".into(),
        "face" => "faces".into(),
        other => format!("'{other}' elements"),
    }
}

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

/// An element whose properties are all ignored.
struct Skip;

impl PropertyAccess for Skip {
    fn new() -> Self {
        Skip
    }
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

/// Checks a face and appends its fan triangulation; the error's kind and
/// message.
fn add_face(
    j: u64,
    indices: impl ExactSizeIterator<Item = i64>,
    nv: Option<usize>,
    poly: &mut Vec<u32>,
    out: &mut Vec<[u32; 3]>,
) -> Result<(), (Kind, String)> {
    let n = indices.len();
    if n < 3 {
        return Err((
            Kind::CountMismatch,
            format!("face {j} has {n} vertices: expected at least 3"),
        ));
    }
    poly.clear();
    for i in indices {
        let ok = match nv {
            Some(nv) => (0..nv as i64).contains(&i),
            None => (0..=u32::MAX as i64).contains(&i),
        };
        if !ok {
            let range = nv.map_or_else(|| "a u32".into(), |nv| format!("0..{nv}"));
            return Err((
                Kind::IndexOutOfRange,
                format!("face {j}: vertex index {i} is out of range (expected {range})"),
            ));
        }
        poly.push(i as u32);
    }
    fan(poly, out);
    Ok(())
}

/// Checks that vertex `i` is finite; the error's kind and message.
fn check_vertex(i: u64, p: &[f64; 3]) -> Result<(), (Kind, String)> {
    match p.iter().position(|c| !c.is_finite()) {
        None => Ok(()),
        Some(k) => Err((
            Kind::NonFiniteCoordinate,
            format!(
                "vertex {i}: coordinate {} = {} is not finite (expected a finite number)",
                ["x", "y", "z"][k],
                p[k]
            ),
        )),
    }
}

/// ASCII payload: one line per element, decoded by `ply-rs-bw`.
fn read_ascii<R: BufRead>(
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

fn singular(e: &ElementDef) -> String {
    match e.name.as_str() {
        "vertex" | "face" => e.name.clone(),
        other => format!("'{other}' element"),
    }
}

/// Byte size of a scalar type.
fn size(t: &ScalarType) -> usize {
    match t {
        ScalarType::Char | ScalarType::UChar => 1,
        ScalarType::Short | ScalarType::UShort => 2,
        ScalarType::Int | ScalarType::UInt | ScalarType::Float => 4,
        ScalarType::Double => 8,
    }
}

/// Decodes a scalar of type `t` from the start of `b` (which holds at least
/// `size(t)` bytes).
#[inline(always)]
fn decode(t: &ScalarType, b: &[u8], big: bool) -> f64 {
    macro_rules! num {
        ($ty:ty, $n:expr) => {{
            let a: [u8; $n] = b[..$n].try_into().unwrap();
            (if big {
                <$ty>::from_be_bytes(a)
            } else {
                <$ty>::from_le_bytes(a)
            }) as f64
        }};
    }
    match t {
        ScalarType::Char => b[0] as i8 as f64,
        ScalarType::UChar => b[0] as f64,
        ScalarType::Short => num!(i16, 2),
        ScalarType::UShort => num!(u16, 2),
        ScalarType::Int => num!(i32, 4),
        ScalarType::UInt => num!(u32, 4),
        ScalarType::Float => num!(f32, 4),
        ScalarType::Double => num!(f64, 8),
    }
}

/// Decodes an integer scalar (list counts and indices; `t` is not a float).
#[inline(always)]
fn decode_int(t: &ScalarType, b: &[u8], big: bool) -> i64 {
    macro_rules! int {
        ($ty:ty, $n:expr) => {{
            let a: [u8; $n] = b[..$n].try_into().unwrap();
            (if big {
                <$ty>::from_be_bytes(a)
            } else {
                <$ty>::from_le_bytes(a)
            }) as i64
        }};
    }
    match t {
        ScalarType::Char => b[0] as i8 as i64,
        ScalarType::UChar => b[0] as i64,
        ScalarType::Short => int!(i16, 2),
        ScalarType::UShort => int!(u16, 2),
        ScalarType::Int => int!(i32, 4),
        ScalarType::UInt => int!(u32, 4),
        ScalarType::Float | ScalarType::Double => unreachable!("checked by Layout::new"),
    }
}

/// Binary payload, decoded directly from memory: the rest of the input is
/// read at once (memory O(file size), never more than the file holds,
/// whatever the header claims), then records are decoded from the slice.
fn read_binary<R: BufRead>(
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
                let a: [u8; 4] = b[..4].try_into().unwrap();
                let u = if big {
                    u32::from_be_bytes(a)
                } else {
                    u32::from_le_bytes(a)
                };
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

/// A [`BufRead`] that counts the bytes consumed (for byte offsets).
struct Counting<R> {
    inner: R,
    pos: u64,
}

impl<R: BufRead> Read for Counting<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.pos += n as u64;
        Ok(n)
    }
}

impl<R: BufRead> BufRead for Counting<R> {
    fn fill_buf(&mut self) -> io::Result<&[u8]> {
        self.inner.fill_buf()
    }
    fn consume(&mut self, amt: usize) {
        self.pos += amt as u64;
        self.inner.consume(amt);
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    fn ply(bytes: &[u8]) -> Result<TriMesh, MeshError> {
        read_ply(bytes)
    }

    fn ply_err(bytes: &[u8]) -> (Option<Location>, String) {
        let e = ply(bytes).expect_err("should fail");
        assert_eq!(e.path(), None);
        (e.location(), e.message().to_string())
    }

    fn kind(bytes: &[u8]) -> Kind {
        ply(bytes).expect_err("should fail").kind()
    }

    const ASCII: &str = "ply\nformat ascii 1.0\ncomment a square and a triangle\n\
element vertex 5\nproperty double x\nproperty float y\nproperty int z\nproperty uchar red\n\
element face 2\nproperty list uchar uint vertex_indices\nproperty float quality\n\
element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n\
0 0 0 255\n1.5 0 0 0\n1 1 -2 7\n0 1 0 0\n\n9 9 9 9\n4 0 1 2 3 0.5\n3 4 0 1 1\n0 1\n";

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

    /// A binary PLY: `positions` as float (or double) x y z plus an extra
    /// uchar property, faces as `list uchar int vertex_indices`.
    pub(crate) fn binary(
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

    fn header_len(bytes: &[u8]) -> u64 {
        let s = b"end_header\n";
        (bytes.windows(s.len()).position(|w| w == s).unwrap() + s.len()) as u64
    }

    /// `bytes` with `from` replaced by `to` in the header only.
    fn edit_header(bytes: &[u8], from: &str, to: &str) -> Vec<u8> {
        let h = header_len(bytes) as usize;
        let head = std::str::from_utf8(&bytes[..h]).unwrap().replace(from, to);
        let mut out = head.into_bytes();
        out.extend(&bytes[h..]);
        out
    }

    const P: [[f64; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.5],
        [0.0, 1.0, -0.25],
    ];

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

    #[test]
    fn bad_headers() {
        let (l, m) = ply_err(b"");
        assert_eq!(l, None);
        assert!(m.contains("invalid PLY header"), "{m}");
        let (l, m) = ply_err(
            ASCII
                .replace("element vertex 5", "element vertex -5")
                .as_bytes(),
        );
        assert_eq!(l, Some(Location::Line(4)));
        assert!(m.contains("invalid PLY header"), "{m}");
        let (_, m) = ply_err(ASCII.replace("property int z", "property int w").as_bytes());
        assert_eq!(m, "the 'vertex' element has no property 'z'");
        let (_, m) = ply_err(ASCII.replace("vertex_indices", "corners").as_bytes());
        assert!(m.contains("no list property 'vertex_indices'"), "{m}");
        let (_, m) = ply_err(ASCII.replace("element vertex", "element point").as_bytes());
        assert_eq!(m, "the PLY header has no 'vertex' element");
        let (_, m) = ply_err(
            ASCII
                .replace("list uchar uint", "list float uint")
                .as_bytes(),
        );
        assert!(m.contains("expected a list of integers"), "{m}");
        let garbage: Vec<u8> = (0..=255u8).rev().cycle().take(3000).collect();
        assert!(ply_err(&garbage).1.contains("invalid PLY header"));
        let (l, _) = ply_err(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
        assert!(matches!(l, Some(Location::Line(_))), "{l:?}");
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
