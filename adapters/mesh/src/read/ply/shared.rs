//! What the ASCII and binary PLY decoders share: the mesh read so far, the
//! checks of a vertex and a face, the names of elements in messages, and a
//! byte-counting reader for byte offsets in errors.

use std::io::{self, BufRead, Read};

use ply_rs_bw::ply::ElementDef;

use crate::read::assemble::fan;
use crate::MeshErrorKind as Kind;

/// The vertices and triangles read so far.
#[derive(Default)]
pub(super) struct Soup {
    pub(super) positions: Vec<[f64; 3]>,
    pub(super) triangles: Vec<[u32; 3]>,
}

/// Checks a face and appends its fan triangulation; the error's kind and
/// message.
pub(super) fn add_face(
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
pub(super) fn check_vertex(i: u64, p: &[f64; 3]) -> Result<(), (Kind, String)> {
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

/// What the elements are called in "file ends after N of M …" messages.
pub(super) fn plural(e: &ElementDef) -> String {
    match e.name.as_str() {
        "vertex" => "vertices".into(),
        "face" => "faces".into(),
        other => format!("'{other}' elements"),
    }
}

/// What an element is called in messages about one of them.
pub(super) fn singular(e: &ElementDef) -> String {
    match e.name.as_str() {
        "vertex" | "face" => e.name.clone(),
        other => format!("'{other}' element"),
    }
}

/// A [`BufRead`] that counts the bytes consumed (for byte offsets).
pub(super) struct Counting<R> {
    pub(super) inner: R,
    pub(super) pos: u64,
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
