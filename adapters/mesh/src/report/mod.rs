//! The mesh report (docs/formats.md#mesh-report): what a triangle soup actually is.
//!
//! [`report`] counts vertices, faces and edges, splits the mesh into connected
//! components, finds boundary, non-manifold and inconsistently oriented edges,
//! non-manifold vertices, isolated vertices, degenerate faces and duplicate
//! positions, and gives the genus of every component that is a closed,
//! manifold, orientable surface.
//!
//! The files: `mod.rs` (the [`MeshReport`] and how [`report`] computes it),
//! `edge_sides.rs` (the sides of the faces grouped by edge) and
//! `orientations.rs` (which faces must be wound alike, for orientability).

use std::fmt;

mod edge_sides;
mod orientations;

use bfg::vec3::{cross, sub};
use bfg::UnionFind;

use crate::TriMesh;
use edge_sides::{EdgeSides, Side};
use orientations::Orientations;

/// What a triangle mesh is: counts, defects and the genus of its components.
///
/// Built by [`report`]. All counts are exact; nothing is repaired.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct MeshReport {
    /// Number of vertices (`positions.len()`), isolated ones included.
    pub vertices: usize,
    /// Number of faces (`triangles.len()`), degenerate ones included.
    pub faces: usize,
    /// Number of distinct edges: unordered pairs `{a, b}`, `a != b`, that are
    /// a side of at least one face.
    pub edges: usize,
    /// Number of connected components of the faces (two faces are connected
    /// when they share a vertex, transitively). Isolated vertices are not
    /// components; they are counted in [`MeshReport::isolated_vertices`].
    pub components: usize,
    /// Edges that are a side of exactly one face (the boundary).
    pub boundary_edges: usize,
    /// Edges that are a side of three or more faces.
    pub non_manifold_edges: usize,
    /// Edges with exactly two faces that both traverse it in the same
    /// direction, so their windings disagree. Zero on a consistently oriented
    /// mesh; a component can be orientable and still have such edges (some of
    /// its faces are flipped).
    pub misoriented_edges: usize,
    /// Vertices used by at least one face whose faces do not form a single
    /// fan: the faces around the vertex, joined across edges that have exactly
    /// two faces, fall apart into more than one group (a "bow tie"), or the
    /// vertex lies on a non-manifold edge. Corners of faces with a repeated
    /// index are left out of this test.
    pub non_manifold_vertices: usize,
    /// Vertices not used by any face.
    pub isolated_vertices: usize,
    /// Faces with a repeated corner index or an area of exactly zero (the
    /// cross product of two sides is the zero vector, e.g. three collinear
    /// corners).
    pub degenerate_faces: usize,
    /// Faces with a repeated corner index: a subset of
    /// [`MeshReport::degenerate_faces`]. They make a mesh non-manifold.
    pub repeated_index_faces: usize,
    /// Vertices whose position is bit-identical to that of a vertex with a
    /// smaller id (so `0.0` and `-0.0` differ). Each group of `k` equal
    /// positions counts `k - 1`.
    pub duplicate_positions: usize,
    /// Genus of each component, components ordered by their smallest vertex
    /// id. `Some(g)` from `χ = V − E + F = 2 − 2g` when the component is
    /// closed (no boundary edge), manifold (no non-manifold edge or vertex,
    /// no face with a repeated index) and orientable (its faces can be given
    /// consistent windings; they need not have them already); `None`
    /// otherwise.
    pub genus: Vec<Option<u32>>,
}

impl MeshReport {
    /// The sum of the genera of all components when every one is known
    /// (`Some(0)` for a mesh without faces), else `None`.
    ///
    /// ```
    /// let r = bfg_mesh::report::report(&bfg_mesh::shapes::torus(12, 8, 2.0, 0.5));
    /// assert_eq!(r.genus_total(), Some(1));
    /// ```
    pub fn genus_total(&self) -> Option<u32> {
        self.genus.iter().copied().sum()
    }

    /// Whether the mesh is a closed 2-manifold: it has at least one face,
    /// every edge has exactly two faces, every used vertex has a single fan
    /// of faces, no face repeats an index, and no vertex is isolated.
    /// Orientation is not required (see [`MeshReport::genus`] for that).
    ///
    /// ```
    /// use bfg_mesh::{report::report, shapes, TriMesh};
    /// assert!(report(&shapes::tetrahedron()).is_closed_manifold());
    /// let one = TriMesh::new(
    ///     vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
    ///     vec![[0, 1, 2]],
    /// ).unwrap();
    /// assert!(!report(&one).is_closed_manifold());
    /// ```
    pub fn is_closed_manifold(&self) -> bool {
        self.faces > 0
            && self.boundary_edges == 0
            && self.non_manifold_edges == 0
            && self.non_manifold_vertices == 0
            && self.isolated_vertices == 0
            && self.repeated_index_faces == 0
    }
}

/// A short multi-line summary, as `bfg info` prints it.
///
/// ```
/// let r = bfg_mesh::report::report(&bfg_mesh::shapes::tetrahedron());
/// let s = r.to_string();
/// assert!(s.contains("vertices   4"));
/// assert!(s.contains("genus 0"));
/// ```
impl fmt::Display for MeshReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "vertices   {} ({} isolated, {} non-manifold, {} duplicate positions)",
            self.vertices,
            self.isolated_vertices,
            self.non_manifold_vertices,
            self.duplicate_positions
        )?;
        writeln!(
            f,
            "faces      {} ({} degenerate)",
            self.faces, self.degenerate_faces
        )?;
        writeln!(
            f,
            "edges      {} ({} boundary, {} non-manifold, {} misoriented)",
            self.edges, self.boundary_edges, self.non_manifold_edges, self.misoriented_edges
        )?;
        write!(f, "components {}", self.components)?;
        const SHOWN: usize = 8;
        if !self.genus.is_empty() {
            write!(f, ", genus ")?;
            for (i, g) in self.genus.iter().take(SHOWN).enumerate() {
                if i > 0 {
                    write!(f, ", ")?;
                }
                match g {
                    Some(g) => write!(f, "{g}")?,
                    None => write!(f, "?")?,
                }
            }
            if self.genus.len() > SHOWN {
                write!(f, ", … ({} more)", self.genus.len() - SHOWN)?;
            }
            if self.genus.len() > 1 {
                match self.genus_total() {
                    Some(t) => write!(f, " (total {t})")?,
                    None => write!(f, " (total unknown)")?,
                }
            }
        }
        writeln!(f)?;
        write!(
            f,
            "closed manifold: {}",
            if self.is_closed_manifold() {
                "yes"
            } else {
                "no"
            }
        )
    }
}

/// Reports what `mesh` is (docs/formats.md#mesh-report).
///
/// Accepts any triangle soup: repeated corners, non-manifold edges and
/// vertices, several components, isolated vertices (indices are always in
/// range, see [`TriMesh`]).
///
/// Cost: O(V log V) for the duplicate positions (a sort of the vertex ids
/// by position) plus O(V + F) for the rest (edges are grouped by a counting
/// sort on their smaller endpoint, then each vertex's short list is sorted),
/// and O(V + F) memory (about 42 bytes per face at peak: 8 per side, the orientation and corner union–finds one at a time; docs/robustness.md#memory). No hashing.
///
/// ```
/// use bfg_mesh::{report::report, shapes};
/// let r = report(&shapes::tetrahedron());
/// assert_eq!((r.vertices, r.edges, r.faces), (4, 6, 4));
/// assert_eq!(r.genus, vec![Some(0)]);
/// assert!(r.is_closed_manifold());
/// ```
pub fn report(mesh: &TriMesh) -> MeshReport {
    let n = mesh.positions().len();
    let nf = mesh.triangles().len();
    // Faces whose indices are distinct take part in topology.
    let mut degenerate_faces = 0;
    let mut repeated_index_faces = 0;
    let proper: Vec<bool> = mesh
        .triangles()
        .iter()
        .map(|t| {
            let distinct = t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
            if !distinct {
                degenerate_faces += 1;
                repeated_index_faces += 1;
                return false;
            }
            if zero_area(t.map(|i| mesh.positions()[i as usize])) {
                degenerate_faces += 1;
            }
            true
        })
        .collect();

    // Used vertices and vertex components (union-find over face corners).
    let mut used = vec![false; n];
    let mut uf = UnionFind::new(n);
    for t in mesh.triangles() {
        let [a, b, c] = t.map(|i| i as usize);
        used[a] = true;
        used[b] = true;
        used[c] = true;
        uf.union(a, b);
        uf.union(b, c);
    }
    let isolated_vertices = used.iter().filter(|&&u| !u).count();
    // Component id per used vertex, numbered by smallest vertex id.
    let mut comp_of_root = vec![u32::MAX; n];
    let mut comp = vec![u32::MAX; n];
    let mut components = 0usize;
    for v in 0..n {
        if !used[v] {
            continue;
        }
        let r = uf.find(v);
        if comp_of_root[r] == u32::MAX {
            comp_of_root[r] = components as u32;
            components += 1;
        }
        comp[v] = comp_of_root[r];
    }
    drop(comp_of_root);
    drop(uf);

    let mut per = vec![ComponentCounts::default(); components];
    for v in 0..n {
        if used[v] {
            per[comp[v] as usize].vertices += 1;
        }
    }
    for (f, t) in mesh.triangles().iter().enumerate() {
        let c = &mut per[comp[t[0] as usize] as usize];
        c.faces += 1;
        if !proper[f] {
            c.broken = true;
        }
    }

    // Edges, with orientation unions across manifold edges; then, in a
    // second pass, corner unions (one union–find alive at a time: the peak
    // is the sides and the larger of the two; docs/robustness.md#memory).
    let sides = EdgeSides::new(mesh);
    // The two distinct proper faces of a manifold edge, if it is one.
    let manifold_pair = |group: &[Side]| match group {
        &[s, t] => {
            let (f, g) = (s.face() as usize, t.face() as usize);
            (f != g && proper[f] && proper[g]).then_some((s, t, f, g))
        }
        _ => None,
    };
    let mut orient = Orientations::new(nf);
    let mut boundary_edges = 0;
    let mut non_manifold_edges = 0;
    let mut misoriented_edges = 0;
    for (lo, _, group) in sides.edges() {
        let c = &mut per[comp[lo as usize] as usize];
        c.edges += 1;
        match group.len() {
            1 => {
                boundary_edges += 1;
                c.broken = true;
            }
            2 => {
                let (s, t) = (group[0], group[1]);
                if s.forward() == t.forward() {
                    misoriented_edges += 1;
                }
                if let Some((s, t, f, g)) = manifold_pair(group) {
                    if !orient.relate(f, g, s.forward() == t.forward()) {
                        c.broken = true;
                    }
                }
            }
            _ => {
                non_manifold_edges += 1;
                c.broken = true;
            }
        }
    }
    drop(orient);
    let mut corners = UnionFind::new(3 * nf);
    for (lo, hi, group) in sides.edges() {
        if let Some((_, _, f, g)) = manifold_pair(group) {
            let corner = |face: usize, v: u32| {
                let tri = mesh.triangles()[face];
                3 * face + tri.iter().position(|&x| x == v).unwrap_or(0)
            };
            corners.union(corner(f, lo), corner(g, lo));
            corners.union(corner(f, hi), corner(g, hi));
        }
    }
    drop(sides);

    let bad_vertex = several_fans(n, mesh.triangles(), |f| proper[f], &mut corners);
    drop(corners);
    let mut non_manifold_vertices = 0;
    for v in 0..n {
        if bad_vertex[v] {
            non_manifold_vertices += 1;
            per[comp[v] as usize].broken = true;
        }
    }

    let genus = per
        .iter()
        .map(|c| {
            if c.broken {
                return None;
            }
            let chi = c.vertices as i64 - c.edges as i64 + c.faces as i64;
            if chi > 2 || chi % 2 != 0 {
                return None;
            }
            u32::try_from((2 - chi) / 2).ok()
        })
        .collect();

    MeshReport {
        vertices: n,
        faces: nf,
        edges: per.iter().map(|c| c.edges).sum(),
        components,
        boundary_edges,
        non_manifold_edges,
        misoriented_edges,
        non_manifold_vertices,
        isolated_vertices,
        degenerate_faces,
        duplicate_positions: duplicate_positions(mesh.positions()),
        genus,
        repeated_index_faces,
    }
}

/// The vertices whose proper corners are not all in one class of
/// `corners` (a union–find over the `3 · F` corners, corner `3f + k` being
/// corner `k` of face `f`, joined across manifold edges): the vertices
/// whose faces form more than one fan. Faces for which `proper` is false
/// are left out. Cost O(V + F α). Shared by the report and the
/// simplifier's vertex classes ([`crate::resample`]).
pub(crate) fn several_fans(
    n: usize,
    tris: &[[u32; 3]],
    proper: impl Fn(usize) -> bool,
    corners: &mut UnionFind,
) -> Vec<bool> {
    let mut class = vec![u32::MAX; n];
    let mut bad = vec![false; n];
    for (f, t) in tris.iter().enumerate() {
        if !proper(f) {
            continue;
        }
        for (k, &v) in t.iter().enumerate() {
            let r = corners.find(3 * f + k) as u32;
            let slot = &mut class[v as usize];
            if *slot == u32::MAX {
                *slot = r;
            } else if *slot != r {
                bad[v as usize] = true;
            }
        }
    }
    bad
}

/// Per-component tallies; `broken` when the component is not a closed,
/// manifold, orientable surface.
#[derive(Clone, Copy, Default)]
struct ComponentCounts {
    vertices: usize,
    edges: usize,
    faces: usize,
    broken: bool,
}

/// Whether the cross product of two sides is exactly zero.
fn zero_area([a, b, c]: [[f64; 3]; 3]) -> bool {
    cross(sub(b, a), sub(c, a)) == [0.0; 3]
}

/// Vertices whose position bits equal those of a smaller id.
fn duplicate_positions(positions: &[[f64; 3]]) -> usize {
    let mut keys: Vec<[u64; 3]> = positions.iter().map(|p| p.map(f64::to_bits)).collect();
    keys.sort_unstable();
    keys.windows(2).filter(|w| w[0] == w[1]).count()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes;

    fn mesh(positions: Vec<[f64; 3]>, triangles: Vec<[u32; 3]>) -> TriMesh {
        TriMesh::new(positions, triangles).unwrap()
    }

    /// Distinct positions on the moment curve (no three collinear).
    fn points(n: usize) -> Vec<[f64; 3]> {
        (0..n)
            .map(|i| {
                let t = i as f64 + 1.0;
                [t, t * t, t * t * t]
            })
            .collect()
    }

    #[test]
    fn tetrahedron_is_a_sphere() {
        let r = report(&shapes::tetrahedron());
        assert_eq!((r.vertices, r.edges, r.faces, r.components), (4, 6, 4, 1));
        assert_eq!(
            r.boundary_edges + r.non_manifold_edges + r.misoriented_edges,
            0
        );
        assert_eq!(r.non_manifold_vertices + r.isolated_vertices, 0);
        assert_eq!(r.degenerate_faces + r.duplicate_positions, 0);
        assert_eq!(r.genus, vec![Some(0)]);
        assert_eq!(r.genus_total(), Some(0));
        assert!(r.is_closed_manifold());
    }

    #[test]
    fn flipped_face_is_misoriented_but_orientable() {
        let (p, mut t) = shapes::tetrahedron().into_parts();
        t[0].swap(1, 2);
        let r = report(&mesh(p, t));
        assert_eq!(r.misoriented_edges, 3);
        assert_eq!(r.genus, vec![Some(0)]);
        assert!(r.is_closed_manifold());
    }

    #[test]
    fn single_triangle_has_boundary() {
        let r = report(&mesh(points(3), vec![[0, 1, 2]]));
        assert_eq!((r.edges, r.boundary_edges, r.components), (3, 3, 1));
        assert_eq!(r.genus, vec![None]);
        assert_eq!(r.genus_total(), None);
        assert!(!r.is_closed_manifold());
    }

    #[test]
    fn pillow_of_two_faces_is_a_sphere() {
        let r = report(&mesh(points(3), vec![[0, 1, 2], [0, 2, 1]]));
        assert_eq!((r.edges, r.boundary_edges, r.misoriented_edges), (3, 0, 0));
        assert_eq!(r.genus, vec![Some(0)]);
    }

    #[test]
    fn components_and_isolated_vertices() {
        // Tetrahedron on 0..4, vertex 4 isolated, tetrahedron on 5..9.
        let t = shapes::tetrahedron().triangles().to_vec();
        let mut tris = t.clone();
        tris.extend(t.iter().map(|f| f.map(|i| i + 5)));
        let r = report(&mesh(points(9), tris));
        assert_eq!(r.components, 2);
        assert_eq!(r.isolated_vertices, 1);
        assert_eq!(r.edges, 12);
        assert_eq!(r.genus, vec![Some(0), Some(0)]);
        assert_eq!(r.genus_total(), Some(0));
        assert!(
            !r.is_closed_manifold(),
            "an isolated vertex is not a surface"
        );
    }

    #[test]
    fn bow_tie_vertex_is_non_manifold() {
        // Two tetrahedra sharing vertex 0 only.
        let t = shapes::tetrahedron().triangles().to_vec();
        let mut tris = t.clone();
        tris.extend(t.iter().map(|f| f.map(|i| if i == 0 { 0 } else { i + 3 })));
        let r = report(&mesh(points(7), tris));
        assert_eq!(r.components, 1);
        assert_eq!(r.non_manifold_vertices, 1);
        assert_eq!(r.boundary_edges + r.non_manifold_edges, 0);
        assert_eq!(r.genus, vec![None]);
        assert!(!r.is_closed_manifold());
    }

    #[test]
    fn three_faces_on_one_edge() {
        let r = report(&mesh(points(5), vec![[0, 1, 2], [1, 0, 3], [0, 1, 4]]));
        assert_eq!(r.edges, 7);
        assert_eq!(r.non_manifold_edges, 1);
        assert_eq!(r.boundary_edges, 6);
        // Both ends of the shared edge lie on a non-manifold edge.
        assert_eq!(r.non_manifold_vertices, 2);
        assert_eq!(r.genus, vec![None]);
    }

    #[test]
    fn degenerate_faces_and_duplicate_positions() {
        let positions = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [2.0, 0.0, 0.0], // collinear with 0 and 1
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0],  // duplicate of 0
            [0.0, 0.0, 0.0],  // duplicate of 0
            [-0.0, 0.0, 0.0], // not bit-identical
        ];
        let tris = vec![[0, 1, 2], [0, 0, 3], [0, 1, 3]];
        let r = report(&mesh(positions, tris));
        assert_eq!(r.degenerate_faces, 2);
        assert_eq!(r.repeated_index_faces, 1);
        assert_eq!(r.duplicate_positions, 2);
        assert_eq!(r.isolated_vertices, 3);
        // {0,0} is not an edge: 01 12 20 03 13.
        assert_eq!(r.edges, 5);
        assert_eq!(r.genus, vec![None]);
    }

    #[test]
    fn projective_plane_has_no_genus() {
        // The 6-vertex RP^2: closed, manifold, chi = 1, non-orientable.
        let tris = [
            [1, 2, 3],
            [1, 3, 4],
            [1, 4, 5],
            [1, 5, 6],
            [1, 6, 2],
            [2, 3, 5],
            [3, 4, 6],
            [4, 5, 2],
            [5, 6, 3],
            [6, 2, 4],
        ]
        .map(|t: [u32; 3]| t.map(|i| i - 1));
        let r = report(&mesh(points(6), tris.to_vec()));
        assert_eq!((r.vertices, r.edges, r.faces), (6, 15, 10));
        assert!(r.is_closed_manifold());
        assert_eq!(r.genus, vec![None]);
    }

    #[test]
    fn klein_bottle_is_caught_by_orientation() {
        // A 6 x 6 grid glued as a torus in j and with a flip in i: chi = 0,
        // so only the orientation test can tell it from a torus.
        let (m, n) = (6u32, 6u32);
        let vid = |i: u32, j: u32| {
            if i == m {
                (n - j % n) % n
            } else {
                i * n + j % n
            }
        };
        let mut tris = Vec::new();
        for i in 0..m {
            for j in 0..n {
                let a = vid(i, j);
                let b = vid(i + 1, j);
                let c = vid(i + 1, j + 1);
                let d = vid(i, j + 1);
                tris.push([a, b, c]);
                tris.push([a, c, d]);
            }
        }
        let r = report(&mesh(points((m * n) as usize), tris));
        assert_eq!(r.vertices as i64 - r.edges as i64 + r.faces as i64, 0);
        assert!(r.is_closed_manifold(), "{r}");
        assert_eq!(r.genus, vec![None]);
    }

    #[test]
    fn torus_has_genus_one() {
        let r = report(&shapes::torus(10, 6, 3.0, 1.0));
        assert!(r.is_closed_manifold());
        assert_eq!(r.genus, vec![Some(1)]);
        assert_eq!(r.misoriented_edges, 0);
    }

    #[test]
    fn empty_mesh() {
        let r = report(&TriMesh::default());
        assert_eq!(r.components, 0);
        assert_eq!(r.genus_total(), Some(0));
        assert!(!r.is_closed_manifold());
    }

    #[test]
    fn display_lists_the_counts() {
        let s = report(&shapes::tetrahedron()).to_string();
        assert_eq!(
            s,
            "vertices   4 (0 isolated, 0 non-manifold, 0 duplicate positions)\n\
             faces      4 (0 degenerate)\n\
             edges      6 (0 boundary, 0 non-manifold, 0 misoriented)\n\
             components 1, genus 0\n\
             closed manifold: yes"
        );
    }
}
