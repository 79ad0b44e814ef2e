//! The sides of all faces grouped by edge, for the mesh report: a counting
//! sort on the smaller endpoint, no hashing.

use crate::TriMesh;

/// One side of a face, as stored in [`EdgeSides`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Side {
    /// The face.
    pub(super) face: u32,
    /// Whether the face traverses the edge from its smaller endpoint to its
    /// larger one.
    pub(super) forward: bool,
}

/// The sides of all faces grouped by edge: edges sorted by `(lo, hi)`, and
/// within an edge its sides sorted by face. Sides `(a, a)` of faces with a
/// repeated index are left out.
///
/// Built in O(V + F) plus the sort of each vertex's list of higher
/// neighbours (counting sort on the smaller endpoint). Memory: 8 bytes per
/// side, 12 per edge and 4 per vertex — `u32` offsets suffice because a
/// mesh has at most `u32::MAX / 3` faces, so at most `u32::MAX` sides, and
/// a face id shifted left by one, with the direction in the low bit, fits
/// in a `u32` (docs/robustness.md#memory).
pub(super) struct EdgeSides {
    /// `starts[e]..starts[e + 1]` are the sides of edge `e`.
    starts: Vec<u32>,
    /// Endpoints `(lo, hi)` of each edge.
    ends: Vec<(u32, u32)>,
    sides: Vec<Side>,
}

impl EdgeSides {
    pub(super) fn new(mesh: &TriMesh) -> EdgeSides {
        let n = mesh.positions().len();
        // Counting sort of the sides by their smaller endpoint.
        let mut offsets = vec![0u32; n + 1];
        for t in mesh.triangles() {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                if a != b {
                    offsets[a.min(b) as usize + 1] += 1;
                }
            }
        }
        for v in 0..n {
            offsets[v + 1] += offsets[v];
        }
        let total = offsets[n] as usize;
        let mut cursor = offsets.clone();
        // (hi, face << 1 | forward) per side: sorting these pairs sorts by
        // (hi, face, forward).
        let mut raw = vec![(0u32, 0u32); total];
        for (f, t) in mesh.triangles().iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                if a != b {
                    let lo = a.min(b) as usize;
                    raw[cursor[lo] as usize] = (a.max(b), (f as u32) << 1 | u32::from(a < b));
                    cursor[lo] += 1;
                }
            }
        }
        drop(cursor);
        let mut starts = Vec::with_capacity(total / 2 + 1);
        let mut ends = Vec::with_capacity(total / 2);
        for lo in 0..n {
            let (from, to) = (offsets[lo] as usize, offsets[lo + 1] as usize);
            let list = &mut raw[from..to];
            list.sort_unstable();
            for (i, s) in list.iter().enumerate() {
                if i == 0 || list[i - 1].0 != s.0 {
                    starts.push((from + i) as u32);
                    ends.push((lo as u32, s.0));
                }
            }
        }
        drop(offsets);
        starts.push(total as u32);
        starts.shrink_to_fit();
        ends.shrink_to_fit();
        // In place: (u32, u32) and Side have the same size and alignment.
        let sides = raw
            .into_iter()
            .map(|(_, packed)| Side {
                face: packed >> 1,
                forward: packed & 1 == 1,
            })
            .collect();
        EdgeSides {
            starts,
            ends,
            sides,
        }
    }

    pub(super) fn edge_count(&self) -> usize {
        self.ends.len()
    }

    pub(super) fn endpoints(&self, e: usize) -> (u32, u32) {
        self.ends[e]
    }

    pub(super) fn sides(&self, e: usize) -> &[Side] {
        &self.sides[self.starts[e] as usize..self.starts[e + 1] as usize]
    }
}
