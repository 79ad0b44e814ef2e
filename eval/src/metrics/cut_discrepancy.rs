//! Cut Discrepancy: how far the cuts of one segmentation lie from the cuts of
//! the other, along the mesh edges.

use bfg_mesh::TriMesh;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// The mesh edges with their faces, and the vertex adjacency weighted by
/// Euclidean edge lengths (CSR).
#[derive(Clone, Debug)]
pub(crate) struct EdgeGraph {
    /// Endpoints `[a, b]`, `a < b`, of each distinct mesh edge, sorted.
    ends: Vec<[u32; 2]>,
    /// `faces[face_start[e]..face_start[e + 1]]` are the faces of edge `e`.
    face_start: Vec<usize>,
    faces: Vec<u32>,
    /// CSR adjacency: the neighbours of `v` are
    /// `targets[offsets[v]..offsets[v + 1]]`, at distance `lengths[..]`.
    offsets: Vec<usize>,
    targets: Vec<u32>,
    lengths: Vec<f64>,
}

impl EdgeGraph {
    /// Groups the triangle sides by their (unordered) endpoints with one
    /// sort: O(F log F). Sides with equal endpoints (degenerate triangles)
    /// are dropped.
    pub(crate) fn new(mesh: &TriMesh) -> EdgeGraph {
        let mut sides: Vec<(u64, u32)> = Vec::with_capacity(3 * mesh.triangles().len());
        for (f, t) in mesh.triangles().iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                if a != b {
                    let (a, b) = (a.min(b), a.max(b));
                    sides.push(((u64::from(a) << 32) | u64::from(b), f as u32));
                }
            }
        }
        sides.sort_unstable();
        let mut ends = Vec::new();
        let mut face_start = vec![0];
        let mut faces = Vec::with_capacity(sides.len());
        for (k, &(key, f)) in sides.iter().enumerate() {
            if k > 0 && sides[k - 1].0 != key {
                face_start.push(faces.len());
            }
            if k == 0 || sides[k - 1].0 != key {
                ends.push([(key >> 32) as u32, key as u32]);
            }
            faces.push(f);
        }
        if !sides.is_empty() {
            face_start.push(faces.len());
        }
        // CSR of the vertex graph.
        let n = mesh.positions().len();
        let mut offsets = vec![0usize; n + 1];
        for &[a, b] in &ends {
            offsets[a as usize + 1] += 1;
            offsets[b as usize + 1] += 1;
        }
        for v in 0..n {
            offsets[v + 1] += offsets[v];
        }
        let mut fill = offsets.clone();
        let mut targets = vec![0u32; 2 * ends.len()];
        let mut lengths = vec![0f64; 2 * ends.len()];
        for &[a, b] in &ends {
            let (pa, pb) = (mesh.positions()[a as usize], mesh.positions()[b as usize]);
            let len = ((pa[0] - pb[0]).powi(2) + (pa[1] - pb[1]).powi(2) + (pa[2] - pb[2]).powi(2))
                .sqrt();
            for (u, w) in [(a, b), (b, a)] {
                let slot = fill[u as usize];
                targets[slot] = w;
                lengths[slot] = len;
                fill[u as usize] += 1;
            }
        }
        EdgeGraph {
            ends,
            face_start,
            faces,
            offsets,
            targets,
            lengths,
        }
    }

    fn vertex_count(&self) -> usize {
        self.offsets.len() - 1
    }
}

/// The cut vertices of a face segmentation (any labels), in increasing order: the
/// endpoints of every edge whose faces do not all lie in one segment (an edge
/// with one face — a boundary edge — is never cut; on a non-manifold edge,
/// any two differing faces make it a cut). O(E + V).
pub(crate) fn cut_vertices(g: &EdgeGraph, labels: &[u32]) -> Vec<u32> {
    let mut mark = vec![false; g.vertex_count()];
    for (e, &[a, b]) in g.ends.iter().enumerate() {
        let fs = &g.faces[g.face_start[e]..g.face_start[e + 1]];
        let first = labels[fs[0] as usize];
        if fs[1..].iter().any(|&f| labels[f as usize] != first) {
            mark[a as usize] = true;
            mark[b as usize] = true;
        }
    }
    (0..mark.len() as u32)
        .filter(|&v| mark[v as usize])
        .collect()
}

/// Multi-source Dijkstra: the shortest-path length along mesh edges
/// (Euclidean lengths) from every vertex to the nearest of `sources`;
/// infinity where no source is reachable. O(E log V).
///
/// Distances are non-negative, so their IEEE bit patterns order like the
/// numbers and the heap compares plain integers.
pub(crate) fn distances_to(g: &EdgeGraph, sources: &[u32]) -> Vec<f64> {
    let mut dist = vec![f64::INFINITY; g.vertex_count()];
    for &s in sources {
        dist[s as usize] = 0.0;
    }
    let mut heap: BinaryHeap<Reverse<(u64, u32)>> =
        sources.iter().map(|&s| Reverse((0u64, s))).collect();
    while let Some(Reverse((bits, v))) = heap.pop() {
        let d = f64::from_bits(bits);
        let v = v as usize;
        if d > dist[v] {
            continue;
        }
        for k in g.offsets[v]..g.offsets[v + 1] {
            let w = g.targets[k] as usize;
            let nd = d + g.lengths[k];
            if nd < dist[w] {
                dist[w] = nd;
                heap.push(Reverse((nd.to_bits(), w as u32)));
            }
        }
    }
    dist
}

/// The Cut Discrepancy from the cut vertices of both sides and each side's
/// distance field (`to2[v]` = distance from `v` to the cut of side 2).
/// Unreachable vertices (infinite distance) are left out of sums and counts.
pub(crate) fn from_fields(
    cut1: &[u32],
    to2: &[f64],
    cut2: &[u32],
    to1: &[f64],
    radius: f64,
) -> Option<f64> {
    if cut1.is_empty() || cut2.is_empty() || !(radius.is_finite() && radius > 0.0) {
        return None;
    }
    let mut sum = 0.0;
    let mut count = 0usize;
    for (cut, to) in [(cut1, to2), (cut2, to1)] {
        for &v in cut {
            let d = to[v as usize];
            if d.is_finite() {
                sum += d;
                count += 1;
            }
        }
    }
    (count > 0).then(|| sum / count as f64 / radius)
}

/// The radius `R` that normalises the Cut Discrepancy: the face-area-weighted
/// mean distance from the face centroids (unweighted mean of the corners) to
/// the face-area-weighted centroid of the mesh. O(F).
///
/// NaN when the total area is 0 (no faces, or only degenerate ones).
///
/// ```
/// // A unit square as two triangles: the centroids (2/3, 1/3) and (1/3, 2/3)
/// // both lie √2/6 from the centre.
/// let square = bfg_mesh::TriMesh::new(
///     vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
///     vec![[0, 1, 2], [0, 2, 3]],
/// ).unwrap();
/// let r = bfg_eval::metrics::mean_radius(&square);
/// assert!((r - 2f64.sqrt() / 6.0).abs() < 1e-12);
/// ```
pub fn mean_radius(mesh: &TriMesh) -> f64 {
    let areas = mesh.face_areas();
    let cents = mesh.face_centroids();
    let total: f64 = areas.iter().sum();
    let mut c = [0.0; 3];
    for (a, g) in areas.iter().zip(&cents) {
        for k in 0..3 {
            c[k] += a * g[k];
        }
    }
    let c = c.map(|x| x / total);
    let mut r = 0.0;
    for (a, g) in areas.iter().zip(&cents) {
        r += a * ((g[0] - c[0]).powi(2) + (g[1] - c[1]).powi(2) + (g[2] - c[2]).powi(2)).sqrt();
    }
    r / total
}

/// Cut Discrepancy (docs/benchmark.md#cut-discrepancy) between face segmentations `s1` and `s2` of
/// `mesh`.
///
/// Cut edges are the mesh edges whose faces lie in different segments (a
/// boundary edge is never cut); the cut vertices `C1`, `C2` are their
/// endpoints; `d(v, C)` is the shortest-path length along mesh edges
/// (Euclidean edge lengths) from `v` to the nearest vertex of `C`. Then
///
/// `CD = (Σ_{v∈C1} d(v, C2) + Σ_{v∈C2} d(v, C1)) / (|C1| + |C2|) / R`
///
/// with `R` = [`mean_radius`]. This is the sum over both sides divided by
/// the total count, as the benchmark's code does, not the mean of the two
/// directional means.
///
/// Returns `None` (undefined, not 0) when either side has no cut, or when
/// `R` is not a positive number (zero-area mesh). On a mesh with several
/// components, a cut vertex that cannot reach the other side's cut is left
/// out of both the sum and the count (`None` if every one is).
///
/// Cost: O(F log F) to build the edge graph, plus two Dijkstra searches,
/// O(E log V). Use [`super::MeshEvaluator`] to score many pairs.
///
/// # Panics
/// If `s1` or `s2` does not have one label per face.
///
/// ```
/// let mesh = bfg_mesh::shapes::tetrahedron();
/// let cd = bfg_eval::metrics::cut_discrepancy(&mesh, &[0, 0, 1, 1], &[0, 0, 1, 1]);
/// assert_eq!(cd, Some(0.0));
/// assert_eq!(bfg_eval::metrics::cut_discrepancy(&mesh, &[0; 4], &[0, 0, 1, 1]), None);
/// ```
pub fn cut_discrepancy(mesh: &TriMesh, s1: &[u32], s2: &[u32]) -> Option<f64> {
    let n = mesh.face_count();
    assert_eq!(s1.len(), n, "s1 needs one label per face");
    assert_eq!(s2.len(), n, "s2 needs one label per face");
    let g = EdgeGraph::new(mesh);
    // Cuts depend only on label equality: no relabelling needed.
    let (c1, c2) = (cut_vertices(&g, s1), cut_vertices(&g, s2));
    if c1.is_empty() || c2.is_empty() {
        return None;
    }
    let (to1, to2) = (distances_to(&g, &c1), distances_to(&g, &c2));
    from_fields(&c1, &to2, &c2, &to1, mean_radius(mesh))
}
