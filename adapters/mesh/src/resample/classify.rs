//! Which vertices [`super::simplify_uniform`] may move or remove: interior
//! manifold vertices are free, manifold vertices on a boundary are kept in
//! place (they may absorb an interior neighbour), and everything else —
//! vertices of faces with a repeated corner, of edges with more than two
//! faces or with two faces that disagree in orientation, and vertices whose
//! faces form more than one fan — is locked.

use bfg::UnionFind;

/// Interior manifold vertex: may be removed or moved.
pub(super) const FREE: u8 = 0;
/// Manifold vertex on a boundary: stays where it is.
pub(super) const BORDER: u8 = 1;
/// Not a manifold vertex (or on a bad face): never touched.
pub(super) const LOCKED: u8 = 2;

/// The class of every vertex, and the distinct edges `(min, max)` between
/// proper faces' corners (sorted). Cost O(V + F log F): the sides are
/// sorted, the corners of each vertex are grouped into fans by union-find
/// across the manifold edges (as [`crate::report::report`] does).
pub(super) fn classify(n: usize, tris: &[[u32; 3]]) -> (Vec<u8>, Vec<(u32, u32)>) {
    let mut kind = vec![FREE; n];
    let proper = |t: &[u32; 3]| t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
    // (min, max, forward, corner of min, corner of max)
    let mut sides: Vec<(u32, u32, bool, u32, u32)> = Vec::with_capacity(3 * tris.len());
    for (f, t) in tris.iter().enumerate() {
        if !proper(t) {
            for &v in t {
                kind[v as usize] = LOCKED;
            }
            continue;
        }
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let (ca, cb) = ((3 * f + k) as u32, (3 * f + (k + 1) % 3) as u32);
            if a < b {
                sides.push((a, b, true, ca, cb));
            } else {
                sides.push((b, a, false, cb, ca));
            }
        }
    }
    sides.sort_unstable();
    let mut corners = UnionFind::new(3 * tris.len());
    let mut edges = Vec::with_capacity(sides.len() / 2 + 1);
    let mut border = vec![false; n];
    let mut i = 0;
    while i < sides.len() {
        let (a, b) = (sides[i].0, sides[i].1);
        let mut j = i;
        while j < sides.len() && (sides[j].0, sides[j].1) == (a, b) {
            j += 1;
        }
        edges.push((a, b));
        match j - i {
            1 => {
                border[a as usize] = true;
                border[b as usize] = true;
            }
            2 if sides[i].2 != sides[i + 1].2 => {
                corners.union(sides[i].3 as usize, sides[i + 1].3 as usize);
                corners.union(sides[i].4 as usize, sides[i + 1].4 as usize);
            }
            _ => {
                kind[a as usize] = LOCKED;
                kind[b as usize] = LOCKED;
            }
        }
        i = j;
    }
    // A vertex is manifold when all its corners are one fan.
    let fans = crate::report::several_fans(n, tris, |f| proper(&tris[f]), &mut corners);
    for v in 0..n {
        if fans[v] {
            kind[v] = LOCKED;
        } else if kind[v] == FREE && border[v] {
            kind[v] = BORDER;
        }
    }
    (kind, edges)
}
