//! The sides of all faces grouped by edge, for the mesh report: a counting
//! sort on the smaller endpoint, no hashing.

use crate::TriMesh;

/// One side of a face, as stored in [`EdgeSides`]: the larger endpoint of
/// its edge, and the face with the direction packed in one `u32`. The
/// derived order is `(hi, face, forward)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(super) struct Side {
    /// The larger endpoint of the edge.
    hi: u32,
    /// `face << 1 | forward`.
    packed: u32,
}

impl Side {
    /// The face.
    pub(super) fn face(self) -> u32 {
        self.packed >> 1
    }

    /// Whether the face traverses the edge from its smaller endpoint to its
    /// larger one.
    pub(super) fn forward(self) -> bool {
        self.packed & 1 == 1
    }
}

/// The sides of all faces grouped by edge: sides by smaller endpoint
/// `lo`, and within a vertex sorted by `(hi, face, forward)`, so an edge's
/// sides are a run of equal `hi`. Sides `(a, a)` of faces with a repeated
/// index are left out.
///
/// Built in O(V + F) plus the sort of each vertex's list of sides
/// (counting sort on the smaller endpoint). Memory: 8 bytes per side and 4
/// per vertex, nothing per edge — `u32` offsets suffice because a mesh has
/// at most `u32::MAX / 3` faces, so at most `u32::MAX` sides, and a face id
/// shifted left by one, with the direction in the low bit, fits in a `u32`
/// (docs/robustness.md#memory).
pub(super) struct EdgeSides {
    /// `offsets[lo]..offsets[lo + 1]` are the sides whose smaller endpoint
    /// is `lo`.
    offsets: Vec<u32>,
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
        let mut sides = vec![Side { hi: 0, packed: 0 }; total];
        for (f, t) in mesh.triangles().iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                if a != b {
                    let lo = a.min(b) as usize;
                    sides[cursor[lo] as usize] = Side {
                        hi: a.max(b),
                        packed: (f as u32) << 1 | u32::from(a < b),
                    };
                    cursor[lo] += 1;
                }
            }
        }
        drop(cursor);
        for lo in 0..n {
            sides[offsets[lo] as usize..offsets[lo + 1] as usize].sort_unstable();
        }
        EdgeSides { offsets, sides }
    }

    /// Every edge once, as `(lo, hi, its sides)`, sorted by `(lo, hi)`.
    pub(super) fn edges(&self) -> impl Iterator<Item = (u32, u32, &[Side])> + '_ {
        (0..self.offsets.len().saturating_sub(1)).flat_map(move |lo| {
            let row = &self.sides[self.offsets[lo] as usize..self.offsets[lo + 1] as usize];
            row.chunk_by(|a, b| a.hi == b.hi)
                .map(move |group| (lo as u32, group[0].hi, group))
        })
    }
}
