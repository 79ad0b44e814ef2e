//! Resampling a mesh — the same surface with more or fewer triangles — and
//! the face correspondences that carry face labels between the copies
//! (docs/segmentation.md#resampling). Tests and benchmarks use them to ask
//! whether a segmentation depends on the mesh rather than on the shape.
//!
//! - [`subdivide_midpoint`]: every triangle → 4, one new vertex at the
//!   midpoint of every edge (shared by the faces on that edge). The surface
//!   is exactly the same; closedness, manifoldness and genus are kept.
//!   Fine face `4 f + k` lies inside coarse face `f`.
//! - [`simplify_uniform`]: our own edge collapses to a target face count,
//!   shortest edge first at the midpoint, never changing the topology
//!   (closed manifolds stay closed manifolds of the same genus) — near
//!   uniform triangles, so BFS fronts keep their shape (decision D48).
//! - [`simplify`]: edge collapses by meshoptimizer (the `meshopt` crate) to
//!   a target face count, then the unused vertices dropped: adaptive (flat
//!   parts get big triangles) and not always manifold; kept for comparison.
//! - [`coarsen`]: either of the two, by [`Simplifier`].
//! - [`majority_to_parent`]: fine labels → coarse faces, by majority of the
//!   children of each coarse face.
//! - [`nearest_faces`]: for every face of one mesh, the face of another
//!   whose centroid is nearest (a k-d tree over centroids).

use kiddo::immutable::float::kdtree::ImmutableKdTree;
use kiddo::SquaredEuclidean;

use crate::TriMesh;
use bfg::NONE;

mod classify;
mod uniform;
#[cfg(test)]
mod uniform_tests;

pub use uniform::{simplify_uniform, Placement, Simplified, Stop, UniformOptions};

/// The simplifier that makes a coarse copy ([`coarsen`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Simplifier {
    /// [`simplify_uniform`] with its defaults: near uniform, topology kept.
    #[default]
    Uniform,
    /// [`simplify`]: meshoptimizer's quadric simplifier (adaptive; may
    /// break manifoldness).
    Meshopt,
}

impl Simplifier {
    /// The name used on command lines and in reports: `uniform` or `meshopt`.
    pub fn name(self) -> &'static str {
        match self {
            Simplifier::Uniform => "uniform",
            Simplifier::Meshopt => "meshopt",
        }
    }
}

/// A copy of `mesh` with about `target_faces` faces made by `which`
/// ([`simplify_uniform`] with default options, or [`simplify`]); the mesh
/// itself when it has no more faces than the target. Cost and odd-input
/// behaviour: those of the simplifier chosen.
///
/// ```
/// use bfg_mesh::resample::{coarsen, Simplifier};
/// let m = bfg_mesh::shapes::icosphere(3);
/// let c = coarsen(&m, m.face_count() / 4, Simplifier::Uniform);
/// assert!(c.face_count() <= m.face_count() / 4);
/// ```
pub fn coarsen(mesh: &TriMesh, target_faces: usize, which: Simplifier) -> TriMesh {
    match which {
        Simplifier::Uniform => {
            simplify_uniform(mesh, target_faces, &UniformOptions::default()).mesh
        }
        Simplifier::Meshopt => simplify(mesh, target_faces),
    }
}

/// A mesh subdivided by [`subdivide_midpoint`], with the coarse face each
/// fine face lies in.
#[derive(Clone, Debug, PartialEq)]
pub struct Subdivided {
    /// The fine mesh: the coarse vertices first (same ids), then one vertex
    /// per distinct coarse edge.
    pub mesh: TriMesh,
    /// `parent[g]` is the coarse face that fine face `g` lies in
    /// (`parent[g] == g / 4`).
    pub parent: Vec<u32>,
}

/// Midpoint subdivision: each triangle `(a, b, c)` becomes the four
/// triangles `(a, ab, ca)`, `(ab, b, bc)`, `(ca, bc, c)`, `(ab, bc, ca)` —
/// fine faces `4 f .. 4 f + 4`, orientation kept — where `ab` is the
/// midpoint of edge `{a, b}`, one vertex per distinct undirected edge
/// (numbered after the coarse vertices, in order of `(min, max)` corner
/// ids), so faces that share an edge share its midpoint and a closed
/// manifold stays a closed manifold of the same genus (`V' = V + E`,
/// `F' = 4 F`, `E' = 2 E + 3 F`). The side `(a, a)` of a face with a
/// repeated corner has no midpoint: `a` itself is used.
///
/// Cost: O(V + F log F) (the edges are found by sorting, no hashing).
/// Returns an error only when the fine mesh would exceed the limits of
/// [`TriMesh`] (more than [`TriMesh::MAX_FACES`] faces).
///
/// ```
/// use bfg_mesh::resample::subdivide_midpoint;
/// let t = bfg_mesh::shapes::tetrahedron();
/// let s = subdivide_midpoint(&t).unwrap();
/// assert_eq!((s.mesh.vertex_count(), s.mesh.face_count()), (4 + 6, 16));
/// assert_eq!(s.parent[5], 1);
/// ```
pub fn subdivide_midpoint(mesh: &TriMesh) -> Result<Subdivided, crate::MeshError> {
    let tris = mesh.triangles();
    let pos = mesh.positions();
    if tris.len() > TriMesh::MAX_FACES / 4 {
        return Err(crate::MeshError::new(
            crate::MeshErrorKind::TooLarge,
            None,
            format!(
                "{} triangles: subdivision would exceed {} faces",
                tris.len(),
                TriMesh::MAX_FACES
            ),
        ));
    }
    // Every side as (min, max, corner slot 3 f + k); sorted, equal keys are one edge.
    let mut sides: Vec<(u32, u32, u32)> = Vec::with_capacity(3 * tris.len());
    for (f, t) in tris.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            if a != b {
                sides.push((a.min(b), a.max(b), (3 * f + k) as u32));
            }
        }
    }
    sides.sort_unstable();
    let mut positions = pos.to_vec();
    // mid[3 f + k]: the midpoint vertex of side k (corner k to k + 1) of face f.
    let mut mid: Vec<u32> = (0..3 * tris.len())
        .map(|s| tris[s / 3][s % 3]) // a repeated corner: the corner itself
        .collect();
    let mut i = 0;
    while i < sides.len() {
        let (a, b, _) = sides[i];
        let id = positions.len() as u32;
        let (p, q) = (pos[a as usize], pos[b as usize]);
        positions.push([0, 1, 2].map(|k| 0.5 * (p[k] + q[k])));
        while i < sides.len() && (sides[i].0, sides[i].1) == (a, b) {
            mid[sides[i].2 as usize] = id;
            i += 1;
        }
    }
    if positions.len() > TriMesh::MAX_VERTICES {
        return Err(crate::MeshError::new(
            crate::MeshErrorKind::TooLarge,
            None,
            format!(
                "subdivision would have {} vertices (at most {})",
                positions.len(),
                TriMesh::MAX_VERTICES
            ),
        ));
    }
    let mut triangles = Vec::with_capacity(4 * tris.len());
    for (f, &[a, b, c]) in tris.iter().enumerate() {
        let (ab, bc, ca) = (mid[3 * f], mid[3 * f + 1], mid[3 * f + 2]);
        triangles.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
    }
    let parent = (0..triangles.len() as u32).map(|g| g / 4).collect();
    Ok(Subdivided {
        mesh: TriMesh::from_parts_unchecked(positions, triangles),
        parent,
    })
}

/// Simplifies `mesh` towards `target_faces` triangles with meshoptimizer's
/// edge-collapse simplifier (`meshopt::simplify`, quadric error, no error
/// bound, borders locked so that an open mesh keeps its outline), then
/// drops the vertices no face uses (the kept ones in their old order).
/// Coordinates pass through `f32` for the simplifier, but the kept
/// vertices keep their `f64` positions exactly (meshoptimizer only removes
/// vertices, it never moves them). Meshoptimizer may stop above the target
/// where a collapse would flip a triangle or change the topology it sees;
/// it does not promise a manifold result (docs/segmentation.md#resampling
/// reports what it does on the benchmark). A mesh at or below the target
/// is returned unchanged.
///
/// Cost: about O(F log F) in meshoptimizer, plus O(V + F).
///
/// ```
/// let m = bfg_mesh::shapes::torus(40, 20, 2.0, 0.5);
/// let s = bfg_mesh::resample::simplify(&m, 400);
/// assert!(s.face_count() <= 420 && s.face_count() >= 300, "{}", s.face_count());
/// ```
pub fn simplify(mesh: &TriMesh, target_faces: usize) -> TriMesh {
    if mesh.face_count() <= target_faces {
        return mesh.clone();
    }
    let points: Vec<[f32; 3]> = mesh
        .positions()
        .iter()
        .map(|p| p.map(|c| c as f32))
        .collect();
    let indices: Vec<u32> = mesh.triangles().iter().flatten().copied().collect();
    let out = meshopt::simplify_decoder(
        &indices,
        &points,
        3 * target_faces,
        f32::MAX,
        meshopt::SimplifyOptions::LockBorder,
        None,
    );
    let mut map = vec![NONE; mesh.vertex_count()];
    let mut positions = Vec::new();
    for &v in &out {
        if map[v as usize] == NONE {
            map[v as usize] = 0; // mark used
        }
    }
    for (v, m) in map.iter_mut().enumerate() {
        if *m != NONE {
            *m = positions.len() as u32;
            positions.push(mesh.positions()[v]);
        }
    }
    let triangles = out
        .chunks_exact(3)
        .map(|t| [map[t[0] as usize], map[t[1] as usize], map[t[2] as usize]])
        .collect();
    TriMesh::from_parts_unchecked(positions, triangles)
}

/// Coarse face labels from fine ones: each coarse face `c` in
/// `0..coarse_faces` takes the label held by most of the fine faces `g`
/// with `parent[g] == c` (ties: the smallest label; a face without
/// children gets [`NONE`]). [`NONE`] labels count like any other.
///
/// Cost: O(F_fine log F_fine) (the pairs are sorted).
///
/// # Panics
/// When `fine` and `parent` differ in length or a parent is not below
/// `coarse_faces`.
///
/// ```
/// use bfg_mesh::resample::majority_to_parent;
/// // Two coarse faces of four children each.
/// let parent = [0, 0, 0, 0, 1, 1, 1, 1];
/// let fine = [7, 3, 7, 3, 5, 5, 5, 2];
/// assert_eq!(majority_to_parent(&fine, &parent, 2), vec![3, 5]);
/// ```
pub fn majority_to_parent(fine: &[u32], parent: &[u32], coarse_faces: usize) -> Vec<u32> {
    assert_eq!(fine.len(), parent.len(), "one parent per fine face");
    let mut pairs: Vec<(u32, u32)> = parent.iter().copied().zip(fine.iter().copied()).collect();
    pairs.sort_unstable();
    let mut out = vec![NONE; coarse_faces];
    let mut best = vec![0usize; coarse_faces];
    let mut i = 0;
    while i < pairs.len() {
        let mut j = i;
        while j < pairs.len() && pairs[j] == pairs[i] {
            j += 1;
        }
        let (c, l) = pairs[i];
        // Labels of one parent come in increasing order, so `>` keeps the
        // smallest of equal counts.
        if j - i > best[c as usize] {
            best[c as usize] = j - i;
            out[c as usize] = l;
        }
        i = j;
    }
    out
}

/// For every face of `to`, the face of `from` whose centroid is nearest to
/// its centroid (ties: as the k-d tree returns them, deterministically).
/// Used to carry labels from a simplified copy back to the original:
/// `labels_on_to[g] = labels_on_from[map[g]]`. An empty `from` gives
/// [`NONE`] everywhere.
///
/// Cost: O(F_from log F_from) to build the tree, about O(log F_from) per
/// query.
///
/// ```
/// use bfg_mesh::resample::{nearest_faces, subdivide_midpoint};
/// let t = bfg_mesh::shapes::tetrahedron();
/// let s = subdivide_midpoint(&t).unwrap();
/// // The middle child (4 f + 3) has the same centroid as its parent.
/// let map = nearest_faces(&t, &s.mesh);
/// assert_eq!(map[4 * 2 + 3], 2);
/// ```
pub fn nearest_faces(from: &TriMesh, to: &TriMesh) -> Vec<u32> {
    if from.face_count() == 0 {
        return vec![NONE; to.face_count()];
    }
    let c = from.face_centroids();
    let tree: ImmutableKdTree<f64, u32, 3, 32> = ImmutableKdTree::new_from_slice(&c);
    to.face_centroids()
        .iter()
        .map(|q| tree.nearest_one::<SquaredEuclidean>(q).item)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::report;
    use crate::shapes;
    use proptest::prelude::*;

    fn area(m: &TriMesh) -> f64 {
        m.face_areas().iter().sum()
    }

    #[test]
    fn subdivision_keeps_area_closedness_and_genus() {
        for m in [
            shapes::tetrahedron(),
            shapes::torus(12, 8, 2.0, 0.6),
            shapes::figure(2000),
            shapes::double_torus(800),
        ] {
            let r0 = report(&m);
            let s = subdivide_midpoint(&m).unwrap();
            let r1 = report(&s.mesh);
            assert_eq!(r1.faces, 4 * r0.faces);
            assert_eq!(r1.vertices, r0.vertices + r0.edges);
            assert_eq!(r1.edges, 2 * r0.edges + 3 * r0.faces);
            assert_eq!(r1.is_closed_manifold(), r0.is_closed_manifold());
            assert_eq!(r1.genus, r0.genus);
            assert!((area(&s.mesh) - area(&m)).abs() <= 1e-9 * area(&m));
            // Each child lies in its parent: a quarter of its area.
            let (a0, a1) = (m.face_areas(), s.mesh.face_areas());
            for (g, &p) in s.parent.iter().enumerate() {
                assert!((a1[g] - a0[p as usize] / 4.0).abs() <= 1e-9 * a0[p as usize].max(1e-300));
            }
        }
    }

    #[test]
    fn subdivided_open_triangle_by_hand() {
        let m = TriMesh::new(
            vec![[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]],
            vec![[0, 1, 2]],
        )
        .unwrap();
        let s = subdivide_midpoint(&m).unwrap();
        // Edges sorted: (0,1) → 3, (0,2) → 4, (1,2) → 5.
        assert_eq!(
            s.mesh.positions()[3..],
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]]
        );
        assert_eq!(
            s.mesh.triangles(),
            [[0, 3, 4], [3, 1, 5], [4, 5, 2], [3, 5, 4]]
        );
        assert_eq!(s.parent, vec![0; 4]);
    }

    #[test]
    fn repeated_corner_uses_the_corner() {
        let m = TriMesh::new(vec![[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]], vec![[0, 0, 1]]).unwrap();
        let s = subdivide_midpoint(&m).unwrap();
        assert_eq!(s.mesh.vertex_count(), 3); // one real edge (0, 1)
        assert_eq!(s.mesh.triangles()[0], [0, 0, 2]);
    }

    #[test]
    fn majority_by_hand() {
        // Ties go to the smallest label; NONE counts; a childless parent is NONE.
        let parent = [0, 0, 0, 0, 2, 2, 2, 2];
        let fine = [4, 4, 1, 1, NONE, NONE, NONE, 6];
        assert_eq!(majority_to_parent(&fine, &parent, 3), vec![1, NONE, NONE]);
    }

    #[test]
    fn simplify_reaches_the_target_and_keeps_the_torus() {
        let m = shapes::torus(60, 30, 2.0, 0.6);
        let s = simplify(&m, m.face_count() / 4);
        let r = report(&s);
        assert!(
            s.face_count() <= m.face_count() / 4 + 8,
            "{}",
            s.face_count()
        );
        assert!(r.is_closed_manifold(), "{r}");
        assert_eq!(r.genus, vec![Some(1)]);
        assert_eq!(r.isolated_vertices, 0);
        // Unchanged when already small enough.
        assert_eq!(simplify(&m, m.face_count()), m);
    }

    #[test]
    fn nearest_faces_maps_children_back() {
        let m = shapes::torus(10, 6, 2.0, 0.6);
        let s = subdivide_midpoint(&m).unwrap();
        let map = nearest_faces(&m, &s.mesh);
        // The middle child shares its parent's centroid exactly.
        for f in 0..m.face_count() {
            assert_eq!(map[4 * f + 3], f as u32);
        }
        assert_eq!(
            nearest_faces(&TriMesh::default(), &m),
            vec![NONE; m.face_count()]
        );
    }

    proptest! {
        #[test]
        fn subdivision_of_tori_keeps_genus_and_area(u in 3usize..14, v in 3usize..10) {
            let m = shapes::torus(u, v, 2.0, 0.5);
            let s = subdivide_midpoint(&m).unwrap();
            let r = report(&s.mesh);
            prop_assert!(r.is_closed_manifold());
            prop_assert_eq!(r.genus, vec![Some(1)]);
            prop_assert!((area(&s.mesh) - area(&m)).abs() <= 1e-9 * area(&m));
            // Majority of the children's labels when they all carry the parent's id.
            let fine: Vec<u32> = s.parent.clone();
            let back = majority_to_parent(&fine, &s.parent, m.face_count());
            prop_assert_eq!(back, (0..m.face_count() as u32).collect::<Vec<_>>());
        }
    }
}
