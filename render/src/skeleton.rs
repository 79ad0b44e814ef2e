//! The skeleton overlay: [`SkeletonOverlay`] and how it is drawn over the
//! shaded picture (halos, ink, node dots; not depth tested).

use crate::raster::SS;
use crate::view::{Projection, View};

/// A skeleton to draw over the mesh: node positions, edges between nodes and
/// optionally one colour per node.
///
/// Edges naming a node that does not exist, and nodes with a non-finite
/// position, are skipped; missing node colours are white, missing node radii
/// are [`View::node_radius`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SkeletonOverlay<'a> {
    /// Node positions (world coordinates, like the mesh).
    pub positions: &'a [[f64; 3]],
    /// Edges as pairs of node indices.
    pub edges: &'a [[u32; 2]],
    /// One colour per node (e.g. [`bfg_mesh::write::kind_color`] of its kind);
    /// `None` draws every node white.
    pub node_colors: Option<&'a [[u8; 3]]>,
    /// One dot radius in pixels per node (0 hides the dot), e.g. small for
    /// pipe nodes and large for caps and junctions; `None` uses
    /// [`View::node_radius`] for all.
    pub node_radii: Option<&'a [f64]>,
}

/// Colour of skeleton edges and of the rim of node dots.
pub(crate) const INK: [u8; 3] = [25, 25, 25];
/// Colour of the halo around skeleton edges.
const HALO: [u8; 3] = [255, 255, 255];

/// Paints every supersampled pixel whose centre is within `r` of the segment
/// `p`–`q` (a disc when `p == q`).
fn stamp_segment(
    hi: &mut [[u8; 3]],
    sw: usize,
    sh: usize,
    p: [f64; 2],
    q: [f64; 2],
    r: f64,
    color: [u8; 3],
) {
    if r <= 0.0 {
        return;
    }
    let x0 = ((p[0].min(q[0]) - r - 0.5).floor().max(0.0)) as usize;
    let y0 = ((p[1].min(q[1]) - r - 0.5).floor().max(0.0)) as usize;
    let x1 = (p[0].max(q[0]) + r).ceil().min(sw as f64 - 1.0);
    let y1 = (p[1].max(q[1]) + r).ceil().min(sh as f64 - 1.0);
    if x1 < 0.0 || y1 < 0.0 {
        return;
    }
    let (x1, y1) = (x1 as usize, y1 as usize);
    let d = [q[0] - p[0], q[1] - p[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    for y in y0..=y1 {
        for x in x0..=x1 {
            let c = [x as f64 + 0.5 - p[0], y as f64 + 0.5 - p[1]];
            let t = if len2 > 0.0 {
                ((c[0] * d[0] + c[1] * d[1]) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let e = [c[0] - t * d[0], c[1] - t * d[1]];
            if e[0] * e[0] + e[1] * e[1] <= r * r {
                hi[y * sw + x] = color;
            }
        }
    }
}

/// Draws the skeleton over the supersampled picture: the halos of all edges,
/// then their ink, far to near, then node dots far to near.
pub(crate) fn draw_skeleton(
    hi: &mut [[u8; 3]],
    sw: usize,
    sh: usize,
    s: &SkeletonOverlay<'_>,
    proj: &Projection,
    view: &View,
) {
    let ss = f64::from(SS);
    let nodes: Vec<Option<[f64; 3]>> = s.positions.iter().map(|p| proj.project(*p)).collect();
    let mut edges: Vec<([f64; 3], [f64; 3])> = s
        .edges
        .iter()
        .filter_map(|e| {
            let a = (*nodes.get(e[0] as usize)?)?;
            let b = (*nodes.get(e[1] as usize)?)?;
            Some((a, b))
        })
        .collect();
    edges.sort_by(|x, y| (x.0[2] + x.1[2]).total_cmp(&(y.0[2] + y.1[2])));
    let core = 0.5 * view.line_width.max(0.0) * ss;
    if core > 0.0 {
        // All halos first: a halo drawn after the ink of the edge before it
        // would cut the line at every shared node.
        for (radius, color) in [(core + 0.75 * ss, HALO), (core, INK)] {
            for (a, b) in &edges {
                stamp_segment(hi, sw, sh, [a[0], a[1]], [b[0], b[1]], radius, color);
            }
        }
    }
    {
        let mut order: Vec<(usize, [f64; 3])> = nodes
            .iter()
            .enumerate()
            .filter_map(|(i, n)| Some((i, (*n)?)))
            .collect();
        order.sort_by(|x, y| x.1[2].total_cmp(&y.1[2]));
        for (i, n) in order {
            let fill = s
                .node_colors
                .and_then(|c| c.get(i))
                .copied()
                .unwrap_or([255, 255, 255]);
            let r = s
                .node_radii
                .and_then(|r| r.get(i))
                .copied()
                .unwrap_or(view.node_radius);
            let r = if r.is_finite() { r.max(0.0) * ss } else { 0.0 };
            if r <= 0.0 {
                continue;
            }
            let p = [n[0], n[1]];
            // Small dots (dense pipe nodes) go without a rim, which would
            // otherwise turn a run of them into a black bar.
            if r >= 2.0 * ss {
                stamp_segment(hi, sw, sh, p, p, r + 0.75 * ss, INK);
            }
            stamp_segment(hi, sw, sh, p, p, r, fill);
        }
    }
}
