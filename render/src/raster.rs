//! The triangle rasteriser: a z-buffer of face ids at the supersampled
//! resolution, filled with exact integer edge functions on vertices snapped
//! to 1/[`SUB`] pixel, so coverage is the same on every platform.

use bfg_mesh::TriMesh;

use crate::view::Projection;

/// Supersampling factor per axis: pictures are rasterised at `SS ×` the
/// requested size and box-filtered down.
pub(crate) const SS: u32 = 2;

/// Sub-pixel precision of projected vertices: 1/256 of a (supersampled) pixel.
pub(crate) const SUB: i64 = 256;

/// No face at this pixel.
pub(crate) const EMPTY: u32 = u32::MAX;

/// Per supersampled pixel, row by row: the depth and id of the nearest face
/// ([`EMPTY`] and −∞ where there is none).
pub(crate) struct ZBuffer {
    /// Width in (supersampled) pixels.
    pub(crate) width: usize,
    /// Height in (supersampled) pixels.
    pub(crate) height: usize,
    /// Depth of the nearest face (growing towards the viewer).
    pub(crate) depth: Vec<f32>,
    /// Id of the nearest face.
    pub(crate) ids: Vec<u32>,
}

impl ZBuffer {
    /// Rasterises every triangle of `mesh` projected by `proj` into a
    /// `sw × sh` buffer. Triangles with an out-of-range or non-finite corner
    /// and degenerate ones are skipped. Cost O(V + F + covered pixels); 8
    /// bytes per pixel.
    pub(crate) fn rasterise(mesh: &TriMesh, proj: &Projection, sw: usize, sh: usize) -> ZBuffer {
        let verts: Vec<Option<[i64; 2]>> = mesh
            .positions()
            .iter()
            .map(|p| {
                proj.project(*p).map(|q| {
                    [
                        (q[0] * SUB as f64).round() as i64,
                        (q[1] * SUB as f64).round() as i64,
                    ]
                })
            })
            .collect();
        let depths: Vec<f32> = mesh
            .positions()
            .iter()
            .map(|p| proj.project(*p).map_or(0.0, |q| q[2] as f32))
            .collect();
        let mut z = ZBuffer {
            width: sw,
            height: sh,
            depth: vec![f32::NEG_INFINITY; sw * sh],
            ids: vec![EMPTY; sw * sh],
        };
        for (f, t) in mesh.triangles().iter().enumerate() {
            let corner = |i: u32| -> Option<([i64; 2], f32)> {
                let v = (*verts.get(i as usize)?)?;
                Some((v, depths[i as usize]))
            };
            let (Some(a), Some(b), Some(c)) = (corner(t[0]), corner(t[1]), corner(t[2])) else {
                continue;
            };
            z.triangle(a, b, c, f as u32);
        }
        z
    }

    /// Z-buffers one triangle given in fixed-point pixel coordinates (`SUB`
    /// per pixel) with depths, as face `id`; pixel `(x, y)` is sampled at its
    /// centre. Depth grows towards the viewer; ties keep the earlier face.
    fn triangle(
        &mut self,
        a: ([i64; 2], f32),
        mut b: ([i64; 2], f32),
        mut c: ([i64; 2], f32),
        id: u32,
    ) {
        let (sw, sh) = (self.width, self.height);
        let edge = |p: [i64; 2], q: [i64; 2], r: [i64; 2]| {
            (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
        };
        let mut area = edge(a.0, b.0, c.0);
        if area == 0 {
            return;
        }
        if area < 0 {
            std::mem::swap(&mut b, &mut c);
            area = -area;
        }
        let (pa, pb, pc) = (a.0, b.0, c.0);
        let half = SUB / 2;
        let lo = |v: i64| (v - half + SUB - 1).div_euclid(SUB);
        let hi = |v: i64| (v - half).div_euclid(SUB);
        let x0 = lo(pa[0].min(pb[0]).min(pc[0])).max(0);
        let x1 = hi(pa[0].max(pb[0]).max(pc[0])).min(sw as i64 - 1);
        let y0 = lo(pa[1].min(pb[1]).min(pc[1])).max(0);
        let y1 = hi(pa[1].max(pb[1]).max(pc[1])).min(sh as i64 - 1);
        if x0 > x1 || y0 > y1 {
            return;
        }
        let start = [x0 * SUB + half, y0 * SUB + half];
        // Barycentric weights (times `area`) of a, b, c at the first sample and
        // their exact integer steps per pixel.
        let mut row = [
            edge(pb, pc, start),
            edge(pc, pa, start),
            edge(pa, pb, start),
        ];
        let dx = [
            (pb[1] - pc[1]) * SUB,
            (pc[1] - pa[1]) * SUB,
            (pa[1] - pb[1]) * SUB,
        ];
        let dy = [
            (pc[0] - pb[0]) * SUB,
            (pa[0] - pc[0]) * SUB,
            (pb[0] - pa[0]) * SUB,
        ];
        let inv = 1.0 / area as f64;
        let (za, zb, zc) = (
            f64::from(a.1) * inv,
            f64::from(b.1) * inv,
            f64::from(c.1) * inv,
        );
        for y in y0..=y1 {
            let mut e = row;
            let base = y as usize * sw;
            for x in x0..=x1 {
                if e[0] >= 0 && e[1] >= 0 && e[2] >= 0 {
                    let z = (e[0] as f64 * za + e[1] as f64 * zb + e[2] as f64 * zc) as f32;
                    let i = base + x as usize;
                    if z > self.depth[i] {
                        self.depth[i] = z;
                        self.ids[i] = id;
                    }
                }
                for k in 0..3 {
                    e[k] += dx[k];
                }
            }
            for k in 0..3 {
                row[k] += dy[k];
            }
        }
    }
}
