//! Quad-mesh modelling: closed quad meshes from voxels or by thickening a
//! planar one, their edges, and one level of Catmull–Clark subdivision.

use bfg::vec3::{add, scale};

/// A closed, consistently wound quad mesh (corners counter-clockwise seen
/// from outside).
pub(super) struct QuadMesh {
    pub(super) pos: Vec<[f64; 3]>,
    pub(super) quads: Vec<[u32; 4]>,
}

impl QuadMesh {
    pub(super) fn transform(&mut self, f: impl Fn([f64; 3]) -> [f64; 3]) {
        for p in self.pos.iter_mut() {
            *p = f(*p);
        }
    }
}

/// The boundary of a union of unit cubes (cell `[x, y, z]` is
/// `[x, x+1] × [y, y+1] × [z, z+1]`), outward wound, vertices welded on the
/// lattice. The union must be a solid whose cells meet along whole faces
/// (no two cells touching only along an edge or at a corner, unless a
/// common neighbour joins them), or the result is not manifold.
pub(super) fn voxel_surface(cells: &[[i32; 3]]) -> QuadMesh {
    let mut cells = cells.to_vec();
    cells.sort_unstable();
    cells.dedup();
    let occupied = |c: [i32; 3]| cells.binary_search(&c).is_ok();
    let mut lattice: Vec<[[i32; 3]; 4]> = Vec::new();
    for &c in &cells {
        for axis in 0..3 {
            for sign in [-1, 1] {
                let mut n = c;
                n[axis] += sign;
                if occupied(n) {
                    continue;
                }
                // Face on the plane `c[axis] + (sign > 0)`, spanned by the
                // two other axes in an order that makes it outward.
                let (b, cc) = ((axis + 1) % 3, (axis + 2) % 3);
                let (u, v) = if sign > 0 { (b, cc) } else { (cc, b) };
                let mut p0 = c;
                if sign > 0 {
                    p0[axis] += 1;
                }
                let mut p1 = p0;
                p1[u] += 1;
                let mut p2 = p1;
                p2[v] += 1;
                let mut p3 = p0;
                p3[v] += 1;
                lattice.push([p0, p1, p2, p3]);
            }
        }
    }
    let mut points: Vec<[i32; 3]> = lattice.iter().flatten().copied().collect();
    points.sort_unstable();
    points.dedup();
    let id = |p: &[i32; 3]| points.binary_search(p).expect("corner") as u32;
    let quads = lattice.iter().map(|q| q.each_ref().map(id)).collect();
    QuadMesh {
        pos: points.iter().map(|p| p.map(f64::from)).collect(),
        quads,
    }
}

/// A closed slab from a planar quad mesh (in z = 0, wound counter-clockwise
/// seen from +z, a disc): a top copy at `z = +h`, a bottom copy at `z = −h`
/// wound the other way, and one wall quad on every boundary edge.
pub(super) fn thicken(planar: &QuadMesh, h: f64) -> QuadMesh {
    let n = planar.pos.len() as u32;
    let mut pos: Vec<[f64; 3]> = planar.pos.iter().map(|p| [p[0], p[1], h]).collect();
    pos.extend(planar.pos.iter().map(|p| [p[0], p[1], -h]));
    let mut quads: Vec<[u32; 4]> = planar.quads.clone();
    quads.extend(
        planar
            .quads
            .iter()
            .map(|&[a, b, c, d]| [a + n, d + n, c + n, b + n]),
    );
    let edges = QuadEdges::new(planar, false);
    for e in 0..edges.ends.len() {
        if edges.faces[e][1] != u32::MAX {
            continue;
        }
        // The boundary edge as its quad winds it: a -> b.
        let q = edges.faces[e][0] as usize;
        let k = edges.of_quad[q]
            .iter()
            .position(|&x| x as usize == e)
            .expect("side");
        let (a, b) = (planar.quads[q][k], planar.quads[q][(k + 1) % 4]);
        quads.push([b, a, a + n, b + n]);
    }
    QuadMesh { pos, quads }
}

/// The edges of a quad mesh: endpoints `(lo, hi)`, the one or two quads on
/// each (`u32::MAX` when there is only one), and each quad's side ids (side
/// `k` joins corners `k` and `k + 1`).
pub(super) struct QuadEdges {
    pub(super) ends: Vec<(u32, u32)>,
    pub(super) faces: Vec<[u32; 2]>,
    pub(super) of_quad: Vec<[u32; 4]>,
}

impl QuadEdges {
    /// Groups the sides by sorting; `closed` asserts (in debug builds) that
    /// every edge has exactly two quads.
    pub(super) fn new(m: &QuadMesh, closed: bool) -> QuadEdges {
        let mut sides: Vec<(u64, u32)> = Vec::with_capacity(4 * m.quads.len());
        for (q, quad) in m.quads.iter().enumerate() {
            for k in 0..4 {
                let (a, b) = (quad[k], quad[(k + 1) % 4]);
                let key = (u64::from(a.min(b)) << 32) | u64::from(a.max(b));
                sides.push((key, (4 * q + k) as u32));
            }
        }
        sides.sort_unstable();
        let mut ends = Vec::with_capacity(sides.len() / 2);
        let mut faces: Vec<[u32; 2]> = Vec::with_capacity(sides.len() / 2);
        let mut of_quad = vec![[0u32; 4]; m.quads.len()];
        for (i, &(key, side)) in sides.iter().enumerate() {
            let (q, k) = (side as usize / 4, side as usize % 4);
            if i == 0 || sides[i - 1].0 != key {
                ends.push(((key >> 32) as u32, key as u32));
                faces.push([q as u32, u32::MAX]);
            } else {
                let last = faces.last_mut().expect("edge");
                debug_assert_eq!(last[1], u32::MAX, "edge with three quads");
                last[1] = q as u32;
            }
            of_quad[q][k] = (ends.len() - 1) as u32;
        }
        debug_assert!(!closed || faces.iter().all(|f| f[1] != u32::MAX));
        QuadEdges {
            ends,
            faces,
            of_quad,
        }
    }
}

/// One level of Catmull–Clark subdivision of a closed quad mesh: vertex
/// points first, then edge points, then face points.
pub(super) fn catmull_clark(m: &QuadMesh) -> QuadMesh {
    let edges = QuadEdges::new(m, true);
    let (nv, ne) = (m.pos.len(), edges.ends.len());
    let face_pts: Vec<[f64; 3]> = m
        .quads
        .iter()
        .map(|q| {
            scale(
                q.iter().fold([0.0; 3], |s, &v| add(s, m.pos[v as usize])),
                0.25,
            )
        })
        .collect();
    let mut face_sum = vec![[0.0; 3]; nv];
    let mut edge_sum = vec![[0.0; 3]; nv];
    let mut valence = vec![0u32; nv];
    for (q, quad) in m.quads.iter().enumerate() {
        for &v in quad {
            face_sum[v as usize] = add(face_sum[v as usize], face_pts[q]);
            valence[v as usize] += 1;
        }
    }
    let mut pos = Vec::with_capacity(nv + ne + m.quads.len());
    let mut edge_pts = Vec::with_capacity(ne);
    for (e, &(a, b)) in edges.ends.iter().enumerate() {
        let (pa, pb) = (m.pos[a as usize], m.pos[b as usize]);
        let mid = scale(add(pa, pb), 0.5);
        edge_sum[a as usize] = add(edge_sum[a as usize], mid);
        edge_sum[b as usize] = add(edge_sum[b as usize], mid);
        let [f, g] = edges.faces[e].map(|f| face_pts[f as usize]);
        edge_pts.push(scale(add(add(pa, pb), add(f, g)), 0.25));
    }
    for v in 0..nv {
        let n = f64::from(valence[v]);
        let q = scale(face_sum[v], 1.0 / n);
        let r = scale(edge_sum[v], 1.0 / n);
        let p = m.pos[v];
        pos.push(scale(
            add(add(q, scale(r, 2.0)), scale(p, n - 3.0)),
            1.0 / n,
        ));
    }
    pos.extend(edge_pts);
    pos.extend(face_pts);
    let mut quads = Vec::with_capacity(4 * m.quads.len());
    for (q, quad) in m.quads.iter().enumerate() {
        let e = edges.of_quad[q].map(|e| nv as u32 + e);
        let f = (nv + ne + q) as u32;
        for k in 0..4 {
            quads.push([quad[k], e[k], f, e[(k + 3) % 4]]);
        }
    }
    QuadMesh { pos, quads }
}
