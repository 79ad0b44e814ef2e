//! Merging vertices with identical positions.

use crate::TriMesh;

/// Merges vertices whose positions are bit-identical (`f64::to_bits` of all
/// three coordinates equal; so `0.0` and `-0.0` stay apart) and returns the
/// welded mesh with the map `old vertex -> new vertex`.
///
/// Deterministic: new vertices are numbered in the order of their first
/// occurrence among the old ones, and each keeps the position of that first
/// occurrence. Triangles keep their order and orientation. Triangles that
/// become degenerate (two corners welded together) are **kept**, not dropped,
/// so that the mesh report can count them; isolated vertices are kept too.
///
/// Cost: O(V log V) for one sort of the vertex indices by position (no hash
/// map), plus O(F) to remap the triangles; memory O(V).
///
/// ```
/// use bfg_mesh::{read::weld, TriMesh};
/// let soup = TriMesh::new(
///     vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0; 3]],
///     vec![[0, 1, 2], [4, 3, 2]],
/// ).unwrap();
/// let (mesh, map) = weld(&soup);
/// assert_eq!(map, vec![0, 1, 2, 1, 0]);
/// assert_eq!(mesh.vertex_count(), 3);
/// assert_eq!(mesh.triangles(), [[0, 1, 2], [0, 1, 2]]);
/// ```
pub fn weld(mesh: &TriMesh) -> (TriMesh, Vec<u32>) {
    let n = mesh.vertex_count();
    let key = |v: u32| mesh.positions()[v as usize].map(f64::to_bits);
    // Sort by (position bits, index): equal positions become adjacent, the
    // first occurrence first.
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_unstable_by_key(|&v| (key(v), v));
    // rep[v] = first occurrence of v's position.
    let mut rep: Vec<u32> = vec![0; n];
    let mut i = 0;
    while i < n {
        let first = order[i];
        let k = key(first);
        let mut j = i;
        while j < n && key(order[j]) == k {
            rep[order[j] as usize] = first;
            j += 1;
        }
        i = j;
    }
    let mut map: Vec<u32> = vec![0; n];
    let mut positions = Vec::new();
    for v in 0..n {
        let r = rep[v] as usize;
        if r == v {
            map[v] = positions.len() as u32;
            positions.push(mesh.positions()[v]);
        } else {
            // r < v, so its new id is already assigned.
            map[v] = map[r];
        }
    }
    let triangles = mesh
        .triangles()
        .iter()
        .map(|t| t.map(|c| map[c as usize]))
        .collect();
    // Fewer or as many vertices, the same triangles remapped: still valid.
    (TriMesh::from_parts_unchecked(positions, triangles), map)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_occurrence_order_and_kept_degenerate() {
        let m = TriMesh::new(
            vec![
                [5.0, 0.0, 0.0],  // 0 -> 0
                [1.0, 0.0, 0.0],  // 1 -> 1
                [5.0, 0.0, 0.0],  // 2 -> 0
                [0.0, 0.0, 0.0],  // 3 -> 2
                [-0.0, 0.0, 0.0], // 4 -> 3 (different bits)
                [1.0, 0.0, 0.0],  // 5 -> 1
            ],
            vec![[0, 1, 2], [3, 4, 5]],
        )
        .unwrap();
        let (w, map) = weld(&m);
        assert_eq!(map, vec![0, 1, 0, 2, 3, 1]);
        assert_eq!(
            w.positions(),
            [
                [5.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 0.0, 0.0],
                [-0.0, 0.0, 0.0]
            ]
        );
        assert_eq!(w.triangles(), [[0, 1, 0], [2, 3, 1]]);
    }

    #[test]
    fn empty_and_already_welded() {
        let (w, map) = weld(&TriMesh::default());
        assert!(w.positions().is_empty() && map.is_empty());
        let t = crate::shapes::tetrahedron();
        let (w, map) = weld(&t);
        assert_eq!(w, t);
        assert_eq!(map, vec![0, 1, 2, 3]);
    }
}
