//! The ray-casting grid of [`InsideTester`](super::InsideTester): triangles
//! binned by their `(y, z)` boxes, so a ray along `+x` meets only the
//! triangles of one cell.

/// Triangles binned by their `(y, z)` bounding boxes into a uniform grid
/// over the mesh's `(y, z)` box, in CSR form.
#[derive(Clone, Debug)]
pub(super) struct RayGrid {
    /// Lower corner of the grid, `(y, z)`.
    pub(super) lo: [f64; 2],
    /// Cells per unit length in `y` and `z` (0 for a flat extent).
    pub(super) scale: [f64; 2],
    /// Cells in `y` and `z`.
    pub(super) n: [usize; 2],
    /// Cell `iy + n_y · iz` holds `tris[start[cell]..start[cell + 1]]`.
    pub(super) start: Vec<u32>,
    /// Triangle ids, ascending within each cell.
    pub(super) tris: Vec<u32>,
    /// Largest absolute corner coordinate, for the underflow allowance of
    /// [`orient3`](super::predicates::orient3).
    pub(super) max_abs: f64,
}

/// At most this many (cell, triangle) entries per triangle on average; a
/// finer grid that would need more is coarsened.
const ENTRIES_PER_TRIANGLE: u64 = 16;

impl RayGrid {
    /// The grid for the triangle `corners` with bounding box `lo..hi`, or
    /// `None` when a coordinate is not finite or there are too many
    /// triangles for `u32` offsets. About one cell per triangle, shaped like
    /// the box; halved in both directions until the entries fit in
    /// [`ENTRIES_PER_TRIANGLE`]` · F`. Cost O(F) per attempt (at most ~30).
    pub(super) fn new(corners: &[[f64; 9]], lo: [f64; 3], hi: [f64; 3]) -> Option<RayGrid> {
        let f = corners.len();
        if f == 0
            || f as u64 > u64::from(u32::MAX) / ENTRIES_PER_TRIANGLE
            || !corners.iter().flatten().all(|c| c.is_finite())
        {
            return None;
        }
        let ext = [hi[1] - lo[1], hi[2] - lo[2]];
        if !ext.iter().all(|e| e.is_finite()) {
            return None;
        }
        let ff = f as f64;
        let dims = match (ext[0] > 0.0, ext[1] > 0.0) {
            (true, true) => {
                let r = ext[0] / ext[1];
                [(ff * r).sqrt(), (ff / r).sqrt()]
            }
            (true, false) => [ff, 1.0],
            (false, true) => [1.0, ff],
            (false, false) => [1.0, 1.0],
        };
        // `as` saturates (and maps NaN to 0); cells ≈ F, each side in 1..=F.
        let mut n = dims.map(|d| (d.round() as usize).clamp(1, f));
        let max_abs = corners.iter().flatten().fold(0.0f64, |m, c| m.max(c.abs()));
        // The (y, z) box `[y0, y1, z0, z1]` of each triangle.
        let boxes: Vec<[f64; 4]> = corners
            .iter()
            .map(|c| {
                [
                    c[1].min(c[4]).min(c[7]),
                    c[1].max(c[4]).max(c[7]),
                    c[2].min(c[5]).min(c[8]),
                    c[2].max(c[5]).max(c[8]),
                ]
            })
            .collect();
        loop {
            let mut grid = RayGrid {
                lo: [lo[1], lo[2]],
                scale: [0, 1].map(|d| {
                    if ext[d] > 0.0 {
                        n[d] as f64 / ext[d]
                    } else {
                        0.0
                    }
                }),
                n,
                start: Vec::new(),
                tris: Vec::new(),
                max_abs,
            };
            // Cell ranges `[i0, i1, j0, j1]` of each triangle's box.
            let ranges: Vec<[usize; 4]> = boxes
                .iter()
                .map(|b| {
                    [
                        grid.index(0, b[0]),
                        grid.index(0, b[1]),
                        grid.index(1, b[2]),
                        grid.index(1, b[3]),
                    ]
                })
                .collect();
            let entries: u64 = ranges
                .iter()
                .map(|r| ((r[1] - r[0] + 1) * (r[3] - r[2] + 1)) as u64)
                .sum();
            if entries > ENTRIES_PER_TRIANGLE * f as u64 && n != [1, 1] {
                n = n.map(|k| k.div_ceil(2));
                continue;
            }
            // Counting sort of the (cell, triangle) entries.
            let cells = n[0] * n[1];
            let mut start = vec![0u32; cells + 1];
            for r in &ranges {
                for j in r[2]..=r[3] {
                    for i in r[0]..=r[1] {
                        start[i + n[0] * j + 1] += 1;
                    }
                }
            }
            for k in 0..cells {
                start[k + 1] += start[k];
            }
            let mut next = start.clone();
            let mut tris = vec![0u32; entries as usize];
            for (t, r) in ranges.iter().enumerate() {
                for j in r[2]..=r[3] {
                    for i in r[0]..=r[1] {
                        let slot = &mut next[i + n[0] * j];
                        tris[*slot as usize] = t as u32;
                        *slot += 1;
                    }
                }
            }
            grid.start = start;
            grid.tris = tris;
            return Some(grid);
        }
    }

    /// The cell coordinate of `v` along grid axis `d` (0: y, 1: z),
    /// clamped to the grid. Monotone in `v`, so a triangle whose box
    /// contains a point is binned in the point's cell.
    fn index(&self, d: usize, v: f64) -> usize {
        // `as` maps negatives (and NaN) to 0.
        (((v - self.lo[d]) * self.scale[d]) as usize).min(self.n[d] - 1)
    }

    /// The cell of the ray through `(y, z)`.
    pub(super) fn cell(&self, y: f64, z: f64) -> usize {
        self.index(0, y) + self.n[0] * self.index(1, z)
    }
}
