//! Dual graphs for face segmentation (docs/segmentation.md#dual-graphs): graphs whose vertices are
//! the faces of a mesh.
//!
//! Vertex `f` of a dual graph is face `f` of the mesh; its position is the
//! face centroid, [`TriMesh::face_centroids`]. Three adjacency rules,
//! [`DualKind`]: shared edge, shared edge or fan chord, shared vertex.

use std::fmt;
use std::str::FromStr;

use bfg::Csr;

use crate::TriMesh;

/// Which faces a dual graph joins (docs/segmentation.md#dual-graphs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DualKind {
    /// Faces sharing a mesh edge; on a non-manifold edge every pair of its
    /// faces. The plain dual `M*`, degree at most 3 on a manifold.
    Edge,
    /// Faces sharing an edge, plus the fan triangulation of the polygon of
    /// faces around every vertex where they form one closed cycle, and every
    /// pair of faces around any other vertex. The dissertation's choice.
    Fan,
    /// Faces sharing at least one mesh vertex.
    Vertex,
}

impl DualKind {
    /// All kinds, in the order `edge`, `fan`, `vertex`.
    pub const ALL: [DualKind; 3] = [DualKind::Edge, DualKind::Fan, DualKind::Vertex];

    /// The lower-case name: `"edge"`, `"fan"` or `"vertex"` (what
    /// [`FromStr`] accepts).
    ///
    /// ```
    /// use bfg_mesh::dual::DualKind;
    /// assert_eq!(DualKind::Fan.name(), "fan");
    /// assert_eq!("vertex".parse::<DualKind>().unwrap(), DualKind::Vertex);
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            DualKind::Edge => "edge",
            DualKind::Fan => "fan",
            DualKind::Vertex => "vertex",
        }
    }
}

impl fmt::Display for DualKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A string that names no [`DualKind`]; it holds the string.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseDualKindError(pub String);

impl fmt::Display for ParseDualKindError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown dual graph `{}` (expected edge, fan or vertex)",
            self.0
        )
    }
}

impl std::error::Error for ParseDualKindError {}

/// Parses `edge`, `fan` or `vertex` (exactly, lower case).
impl FromStr for DualKind {
    type Err = ParseDualKindError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        DualKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| ParseDualKindError(s.to_string()))
    }
}

/// The dual graph of `mesh` of the given kind: vertex `f` is face `f`.
///
/// - [`DualKind::Edge`]: `f`–`g` when they share a mesh edge; on an edge with
///   three or more faces, every pair of them.
/// - [`DualKind::Vertex`]: `f`–`g` when they share a mesh vertex.
/// - [`DualKind::Fan`]: the edge adjacency, plus, around each mesh vertex
///   `v`: when the faces around `v` form one closed cycle (every edge
///   `(v, w)` lies in exactly two of them, none repeats a vertex, and
///   walking across shared edges from the face with the smallest id, `f_0`,
///   visits all of them before returning), `f_0`–`g` for every face `g`
///   around `v`; otherwise (a boundary, non-manifold or degenerate vertex)
///   every pair of faces around `v`, as in the vertex rule. On a closed
///   manifold of genus `g` this triangulates the surface and has
///   `3F − 6 + 6g` edges.
///
/// Faces with a repeated corner index take part through their distinct
/// corners and sides (a side `(a, a)` is no edge).
///
/// Cost: O(V + F) to group the faces by vertex (a counting sort), a sort of
/// the `2d` other corners of the `d` faces around each vertex (O(F log d)
/// in all), and, for the fan and vertex rules, O(d²) at every vertex where
/// every pair of its faces is joined (a vertex with a huge non-manifold fan
/// is quadratic in its degree, as the rule demands). Memory O(F + output);
/// no hashing. The edge rule takes each edge at its smaller endpoint, so
/// all three kinds share one pass.
///
/// ```
/// use bfg_mesh::{dual::{dual_graph, DualKind}, shapes};
/// let m = shapes::icosphere(1); // 80 faces, genus 0
/// assert_eq!(dual_graph(&m, DualKind::Edge).edge_count(), 120);
/// assert_eq!(dual_graph(&m, DualKind::Fan).edge_count(), 3 * 80 - 6);
/// let positions = m.face_centroids(); // positions of the dual vertices
/// assert_eq!(positions.len(), 80);
/// ```
pub fn dual_graph(mesh: &TriMesh, kind: DualKind) -> Csr {
    let nf = mesh.triangles().len();
    let around = FacesAroundVertices::new(mesh);
    let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(match kind {
        DualKind::Edge => 3 * nf / 2,
        DualKind::Fan | DualKind::Vertex => 3 * nf,
    });
    let mut scratch = FanScratch::default();
    for v in 0..mesh.positions().len() {
        let faces = around.faces(v);
        if faces.len() < 2 {
            continue;
        }
        if kind == DualKind::Vertex {
            // Every pair of faces around v; no cycle test needed.
            for (i, &f) in faces.iter().enumerate() {
                pairs.extend(faces[i + 1..].iter().map(|&g| (f, g)));
            }
            continue;
        }
        let proper = scratch.load(mesh, v as u32, faces);
        {
            // Faces sharing the edge (v, w), each edge taken at its smaller end.
            for group in scratch.by_corner.chunk_by(|a, b| a.0 == b.0) {
                if group[0].0 as usize > v {
                    for (i, &(_, a)) in group.iter().enumerate() {
                        pairs.extend(
                            group[i + 1..]
                                .iter()
                                .map(|&(_, b)| (faces[a as usize], faces[b as usize])),
                        );
                    }
                }
            }
        }
        match kind {
            DualKind::Edge => {}
            DualKind::Fan if proper && scratch.is_closed_cycle() => {
                let f0 = faces[0];
                pairs.extend(faces[1..].iter().map(|&g| (f0, g)));
            }
            DualKind::Fan | DualKind::Vertex => {
                for (i, &f) in faces.iter().enumerate() {
                    pairs.extend(faces[i + 1..].iter().map(|&g| (f, g)));
                }
            }
        }
    }
    Csr::from_edges(nf, pairs.iter().map(|&(f, g)| (f as usize, g as usize)))
        .expect("TriMesh invariant: at most MAX_FACES faces, so face ids fit in u32")
}

/// For each vertex, the faces that use it, ascending and without repeats:
/// a CSR built by counting sort.
struct FacesAroundVertices {
    offsets: Vec<usize>,
    faces: Vec<u32>,
}

impl FacesAroundVertices {
    fn new(mesh: &TriMesh) -> Self {
        let n = mesh.positions().len();
        // The distinct corners of face `t`.
        let corners = |t: &[u32; 3]| {
            let [a, b, c] = *t;
            [
                Some(a),
                (b != a).then_some(b),
                (c != a && c != b).then_some(c),
            ]
            .into_iter()
            .flatten()
        };
        let mut offsets = vec![0usize; n + 1];
        for t in mesh.triangles() {
            for v in corners(t) {
                offsets[v as usize + 1] += 1;
            }
        }
        for v in 0..n {
            offsets[v + 1] += offsets[v];
        }
        let mut cursor = offsets.clone();
        let mut faces = vec![0u32; offsets[n]];
        for (f, t) in mesh.triangles().iter().enumerate() {
            for v in corners(t) {
                faces[cursor[v as usize]] = f as u32;
                cursor[v as usize] += 1;
            }
        }
        FacesAroundVertices { offsets, faces }
    }

    fn faces(&self, v: usize) -> &[u32] {
        &self.faces[self.offsets[v]..self.offsets[v + 1]]
    }
}

/// Reused buffers for the closed-cycle test (no allocation per vertex).
#[derive(Default)]
struct FanScratch {
    /// The two other corners of each face around the vertex, in winding
    /// order after it.
    others: Vec<[u32; 2]>,
    /// `(w, local face)` for every corner `w`, sorted.
    by_corner: Vec<(u32, u32)>,
    /// `across[2 i + s]`: the local face on the other side of edge
    /// `(v, others[i][s])`.
    across: Vec<u32>,
}

impl FanScratch {
    /// Fills the buffers for the faces around `v` (all use `v`); returns
    /// `false` when one of them repeats a corner index.
    fn load(&mut self, mesh: &TriMesh, v: u32, faces: &[u32]) -> bool {
        self.others.clear();
        self.by_corner.clear();
        let mut proper = true;
        for (i, &f) in faces.iter().enumerate() {
            let t = mesh.triangles()[f as usize];
            let k = t.iter().position(|&x| x == v).expect("face uses v");
            let o = [t[(k + 1) % 3], t[(k + 2) % 3]];
            self.others.push(o);
            // The distinct corners other than v: each makes an edge (v, w).
            if o[0] != v {
                self.by_corner.push((o[0], i as u32));
            }
            if o[1] != v && o[1] != o[0] {
                self.by_corner.push((o[1], i as u32));
            }
            proper &= o[0] != v && o[1] != v && o[0] != o[1];
        }
        self.by_corner.sort_unstable();
        proper
    }

    /// Whether the faces loaded by [`FanScratch::load`] (none repeating a
    /// corner) form one closed cycle in the sense of docs/segmentation.md#fan-dual.
    fn is_closed_cycle(&mut self) -> bool {
        let d = self.others.len();
        // Every corner must appear exactly twice: pairs match, and no pair
        // continues into the next.
        if self
            .by_corner
            .windows(3)
            .step_by(2)
            .any(|w| w[1].0 == w[2].0)
        {
            return false;
        }
        self.across.clear();
        self.across.resize(2 * d, u32::MAX);
        for pair in self.by_corner.chunks(2) {
            let &[(w, i), (w2, j)] = pair else {
                return false;
            };
            if w != w2 {
                return false;
            }
            let slot = |k: u32| 2 * k as usize + usize::from(self.others[k as usize][0] != w);
            let (si, sj) = (slot(i), slot(j));
            self.across[si] = j;
            self.across[sj] = i;
        }
        // Walk from local face 0 and count the faces until it comes back.
        let mut cur = 0usize;
        let mut slot = 1usize;
        for step in 1..=d {
            let w = self.others[cur][slot];
            let next = self.across[2 * cur + slot] as usize;
            if next == 0 {
                return step == d;
            }
            let entered = usize::from(self.others[next][0] != w);
            slot = 1 - entered;
            cur = next;
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::report;
    use crate::shapes;

    fn counts(m: &TriMesh) -> [usize; 3] {
        DualKind::ALL.map(|k| dual_graph(m, k).edge_count())
    }

    fn octahedron() -> TriMesh {
        let p = vec![
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ];
        let t = vec![
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ];
        TriMesh::new(p, t).unwrap()
    }

    /// Checks the closed-manifold formulas: edge dual 3F/2, fan dual
    /// 3F − 6 + 6g.
    fn check_closed(m: &TriMesh, genus: u32) {
        let r = report(m);
        assert!(r.is_closed_manifold());
        assert_eq!(r.genus_total(), Some(genus));
        let f = m.face_count();
        let [e, fan, _] = counts(m);
        assert_eq!(e, 3 * f / 2);
        assert_eq!(fan, 3 * f + 6 * genus as usize - 6);
        // Every dual vertex has degree exactly 3 in the edge dual.
        let g = dual_graph(m, DualKind::Edge);
        assert!((0..f).all(|v| g.degree(v) == 3));
    }

    #[test]
    fn parse_and_name() {
        for k in DualKind::ALL {
            assert_eq!(k.name().parse::<DualKind>(), Ok(k));
            assert_eq!(k.to_string(), k.name());
        }
        let err = "Fan".parse::<DualKind>().unwrap_err();
        assert_eq!(
            err.to_string(),
            "unknown dual graph `Fan` (expected edge, fan or vertex)"
        );
    }

    #[test]
    fn tetrahedron_duals_are_complete() {
        assert_eq!(counts(&shapes::tetrahedron()), [6, 6, 6]);
    }

    #[test]
    fn octahedron_hand_counts() {
        // Each face shares an edge with 3 faces, a vertex with 6 (all but
        // itself and its opposite): 8·3/2 = 12 and 8·6/2 = 24. Fan: 3·8 − 6.
        assert_eq!(counts(&octahedron()), [12, 18, 24]);
        check_closed(&octahedron(), 0);
    }

    #[test]
    fn icosahedron_hand_counts() {
        // 20 faces; vertex dual: each face meets 3·4 others at its corners,
        // 3 of them twice (edge neighbours), so 9 neighbours: 20·9/2 = 90.
        assert_eq!(counts(&shapes::icosphere(0)), [30, 54, 90]);
    }

    #[test]
    fn closed_surfaces_match_euler() {
        check_closed(&shapes::icosphere(2), 0);
        check_closed(&shapes::torus(9, 5, 3.0, 1.0), 1);
        check_closed(&shapes::double_torus(2000), 2);
        check_closed(&shapes::figure(3000), 0);
    }

    #[test]
    fn fan_is_rooted_at_smallest_face() {
        // Closed cycle around vertex 0 of the octahedron is faces 0..4; the
        // fan adds the chord 0–2 (1–3 is not added).
        let g = dual_graph(&octahedron(), DualKind::Fan);
        assert!(g.neighbors_slice(0).contains(&2));
        assert!(!g.neighbors_slice(1).contains(&3));
    }

    #[test]
    fn open_fan_uses_the_vertex_rule() {
        // Three faces around vertex 0, open: 0 is a boundary vertex.
        let p = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
            [-1.0, 1.0, 0.0],
        ];
        let m = TriMesh::new(p, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]).unwrap();
        assert_eq!(counts(&m), [2, 3, 3]);
        let fan = dual_graph(&m, DualKind::Fan);
        assert_eq!(fan.neighbors_slice(0), &[1, 2]);
    }

    #[test]
    fn closed_disc_fans_its_interior_vertex() {
        // Hexagonal disc: six faces around interior vertex 0 (a closed
        // cycle), rim vertices on the boundary with two faces each.
        let mut p = vec![[0.0, 0.0, 0.0]];
        for i in 0..6 {
            let a = i as f64 * std::f64::consts::PI / 3.0;
            p.push([a.cos(), a.sin(), 0.0]);
        }
        let t = (0..6u32).map(|i| [0, 1 + i, 1 + (i + 1) % 6]).collect();
        let m = TriMesh::new(p, t).unwrap();
        // Edge: the 6-cycle. Fan: plus chords 0–2, 0–3, 0–4. Vertex: K6.
        assert_eq!(counts(&m), [6, 9, 15]);
        let fan = dual_graph(&m, DualKind::Fan);
        assert_eq!(fan.neighbors_slice(0), &[1, 2, 3, 4, 5]);
        assert_eq!(fan.neighbors_slice(3), &[0, 2, 4]);
    }

    #[test]
    fn non_manifold_edge_joins_all_its_faces() {
        let p = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.5, 1.0, 0.0],
            [0.5, -1.0, 0.0],
            [0.5, 0.0, 1.0],
        ];
        let m = TriMesh::new(p, vec![[0, 1, 2], [1, 0, 3], [0, 1, 4]]).unwrap();
        assert_eq!(counts(&m), [3, 3, 3]);
        let e = dual_graph(&m, DualKind::Edge);
        assert_eq!(e.neighbors_slice(1), &[0, 2]);
    }

    #[test]
    fn non_manifold_edge_inside_a_closed_mesh() {
        // A tetrahedron plus a fin [0, 1, 4] on edge 0–1: at vertices 0 and 1
        // the vertex rule applies, elsewhere the fan.
        let (mut p, mut t) = shapes::tetrahedron().into_parts();
        p.push([0.0, 0.0, 3.0]);
        t.push([0, 1, 4]);
        let m = TriMesh::new(p, t).unwrap();
        let [e, fan, vert] = counts(&m);
        // Edge: the tetrahedron's 6 plus the fin with the two faces on 0–1.
        assert_eq!(e, 8);
        // Every face of the tetrahedron touches 0 or 1 and so meets the fin.
        assert_eq!(vert, 10);
        assert_eq!(fan, 10);
    }

    #[test]
    fn degenerate_faces_do_not_panic() {
        // A face with a repeated corner, one beside it, one on its own.
        let p = (0..6).map(|i| [f64::from(i), 0.0, 0.0]).collect();
        let m = TriMesh::new(p, vec![[0, 0, 1], [0, 1, 2], [3, 4, 5]]).unwrap();
        for k in DualKind::ALL {
            let g = dual_graph(&m, k);
            assert_eq!(g.vertex_count(), 3);
            assert_eq!(g.neighbors_slice(0), &[1], "{k}");
            assert_eq!(g.degree(2), 0, "{k}");
        }
    }
}
