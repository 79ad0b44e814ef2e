//! Assembling what a reader has read into a [`TriMesh`]: the cap on
//! capacities taken from headers, fan triangulation of polygons, the final
//! count checks, and the errors every reader shares.

use std::io;

use crate::{Location, MeshError, MeshErrorKind, TriMesh};

/// Largest capacity reserved from a count found in a file header.
pub(crate) const MAX_PREALLOC: usize = 1 << 16;

/// A capacity for `n` elements announced by a header: at most [`MAX_PREALLOC`].
#[inline]
pub(crate) fn cap(n: u64) -> usize {
    n.min(MAX_PREALLOC as u64) as usize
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
    // Readers grow their vectors by doubling: give back the unused
    // capacity (up to half of each, 24 B/vertex on a large mesh) before the
    // mesh is analysed (docs/robustness.md#memory).
    let (mut positions, mut triangles) = (positions, triangles);
    positions.shrink_to_fit();
    triangles.shrink_to_fit();
    Ok(TriMesh::from_parts_unchecked(positions, triangles))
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
}
