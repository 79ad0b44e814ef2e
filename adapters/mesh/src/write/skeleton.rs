//! Curve-skeleton writers: PLY with an edge element, OBJ with lines, SWC.

use std::collections::VecDeque;
use std::io::{self, Write};

use bfg::FrontKind;

use super::checks::{buffered, invalid_input};

/// A curve-skeleton as plain data: nodes (positions, optionally kinds and
/// radii) and undirected edges between them.
///
/// Any graph is accepted: several components, cycles, isolated nodes,
/// repeated edges and self-loops (the writers check only that indices and
/// slice lengths match).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SkeletonData<'a> {
    /// Node positions.
    pub positions: &'a [[f64; 3]],
    /// Edges as pairs of node indices (`< positions.len()`).
    pub edges: &'a [[u32; 2]],
    /// Node kinds, one per node ([`bfg::Skeleton::kinds`]), for colouring
    /// ([`kind_color`]), SWC types ([`swc_type`]) and PLY's `kind` property
    /// ([`kind_code`]).
    pub kinds: Option<&'a [FrontKind]>,
    /// Node radii, one per node (SWC's radius column, PLY's `radius`).
    pub radii: Option<&'a [f64]>,
}

/// The colour of a skeleton node kind: lone purple `[145, 30, 180]`, cap red
/// `[230, 25, 75]`, pipe blue `[67, 99, 216]`, junction green
/// `[60, 180, 75]`. Cost O(1).
///
/// ```
/// use bfg::FrontKind;
/// assert_eq!(bfg_mesh::write::kind_color(FrontKind::Junction), [60, 180, 75]);
/// assert_eq!(bfg_mesh::write::kind_color(FrontKind::Cap), [230, 25, 75]);
/// ```
pub fn kind_color(kind: FrontKind) -> [u8; 3] {
    match kind {
        FrontKind::Lone => [145, 30, 180],
        FrontKind::Cap => [230, 25, 75],
        FrontKind::Pipe => [67, 99, 216],
        FrontKind::Junction => [60, 180, 75],
    }
}

/// The number a skeleton PLY stores in its `kind` property (and its header
/// comment names): 0 lone, 1 cap, 2 pipe, 3 junction. Cost O(1).
///
/// ```
/// use bfg::FrontKind;
/// assert_eq!(bfg_mesh::write::kind_code(FrontKind::Lone), 0);
/// assert_eq!(bfg_mesh::write::kind_code(FrontKind::Junction), 3);
/// ```
pub fn kind_code(kind: FrontKind) -> u8 {
    match kind {
        FrontKind::Lone => 0,
        FrontKind::Cap => 1,
        FrontKind::Pipe => 2,
        FrontKind::Junction => 3,
    }
}

/// The SWC structure type of a skeleton node kind, using the standard SWC
/// codes (Cannon et al. 1998, as NeuroMorpho documents them): lone → 1
/// *soma* (a blob on its own), cap → 6 *end point*, pipe → 3 *dendrite*,
/// junction → 5 *fork point*. Nodes without a kind are written as 0
/// *undefined*. (The SWC header also names 7 *custom* for "other kind",
/// which no [`FrontKind`] maps to; the line stays so written files do not
/// change.) Cost O(1).
///
/// ```
/// use bfg::FrontKind;
/// assert_eq!(bfg_mesh::write::swc_type(FrontKind::Junction), 5);
/// assert_eq!(bfg_mesh::write::swc_type(FrontKind::Cap), 6);
/// ```
pub fn swc_type(kind: FrontKind) -> u8 {
    match kind {
        FrontKind::Lone => 1,
        FrontKind::Cap => 6,
        FrontKind::Pipe => 3,
        FrontKind::Junction => 5,
    }
}

/// Writes the skeleton as ASCII PLY (skeletons are small): `element vertex`
/// with `float x y z`, then `uchar red green blue` ([`kind_color`]) and
/// `uchar kind` ([`kind_code`]) when kinds are given, then `float radius` when radii are
/// given; and `element edge` with `int vertex1`, `int vertex2` (0-based), one
/// per edge in order. MeshLab and Blender show the edges.
///
/// Cost O(V + E).
///
/// # Errors
/// `InvalidInput`, before anything is written, if an edge names a missing
/// node, `kinds` or `radii` does not have one entry per node, there are more
/// than `i32::MAX` nodes, or a coordinate or radius is not finite in `f32`.
/// Otherwise any I/O error of `w`.
///
/// ```
/// use bfg::FrontKind;
/// use bfg_mesh::write::{write_skeleton_ply, SkeletonData};
/// let s = SkeletonData {
///     positions: &[[0.0, 0.0, 0.0], [0.0, 0.0, 2.0]],
///     edges: &[[0, 1]],
///     kinds: Some(&[FrontKind::Cap, FrontKind::Cap]),
///     radii: None,
/// };
/// let mut out = Vec::new();
/// write_skeleton_ply(&mut out, &s).unwrap();
/// let text = String::from_utf8(out).unwrap();
/// assert!(text.ends_with("end_header\n0 0 0 230 25 75 1\n0 0 2 230 25 75 1\n0 1\n"));
/// ```
pub fn write_skeleton_ply(w: impl Write, s: &SkeletonData<'_>) -> io::Result<()> {
    validate(s, true)?;
    let mut w = buffered(w);
    let mut h =
        String::from("ply\nformat ascii 1.0\ncomment written by bfg-mesh: curve-skeleton\n");
    if s.kinds.is_some() {
        h.push_str("comment kind: 0 lone, 1 cap, 2 pipe, 3 junction\n");
    }
    h.push_str(&format!(
        "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n",
        s.positions.len()
    ));
    if s.kinds.is_some() {
        h.push_str(
            "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar kind\n",
        );
    }
    if s.radii.is_some() {
        h.push_str("property float radius\n");
    }
    h.push_str(&format!(
        "element edge {}\nproperty int vertex1\nproperty int vertex2\nend_header\n",
        s.edges.len()
    ));
    w.write_all(h.as_bytes())?;
    for (v, p) in s.positions.iter().enumerate() {
        let [x, y, z] = p.map(|c| c as f32);
        write!(w, "{x} {y} {z}")?;
        if let Some(kinds) = s.kinds {
            let [r, g, b] = kind_color(kinds[v]);
            write!(w, " {r} {g} {b} {}", kind_code(kinds[v]))?;
        }
        if let Some(radii) = s.radii {
            write!(w, " {}", radii[v] as f32)?;
        }
        w.write_all(b"\n")?;
    }
    for [a, b] in s.edges {
        writeln!(w, "{a} {b}")?;
    }
    w.flush()
}

/// Writes the skeleton as OBJ: `v x y z` lines (`f64`, shortest round-trip
/// formatting), followed by `r g b` in `[0, 1]` (six decimals, the
/// [`kind_color`]) when kinds are given — the vertex-colour extension that
/// MeshLab, Blender and tobj read — then one `l a b` line (1-based) per edge
/// in order. Radii are not written (OBJ has no place for them).
///
/// Cost O(V + E).
///
/// # Errors
/// As [`write_skeleton_ply`], except that coordinates need only be finite.
///
/// ```
/// use bfg_mesh::write::{write_skeleton_obj, SkeletonData};
/// let s = SkeletonData {
///     positions: &[[0.0, 0.0, 0.0], [0.0, 0.0, 2.0]],
///     edges: &[[0, 1]],
///     ..Default::default()
/// };
/// let mut out = Vec::new();
/// write_skeleton_obj(&mut out, &s).unwrap();
/// assert_eq!(
///     String::from_utf8(out).unwrap(),
///     "# written by bfg-mesh: curve-skeleton\nv 0 0 0\nv 0 0 2\nl 1 2\n"
/// );
/// ```
pub fn write_skeleton_obj(w: impl Write, s: &SkeletonData<'_>) -> io::Result<()> {
    validate(s, false)?;
    let mut w = buffered(w);
    w.write_all(b"# written by bfg-mesh: curve-skeleton\n")?;
    for (v, [x, y, z]) in s.positions.iter().enumerate() {
        write!(w, "v {x} {y} {z}")?;
        if let Some(kinds) = s.kinds {
            let [r, g, b] = kind_color(kinds[v]).map(|c| f64::from(c) / 255.0);
            write!(w, " {r:.6} {g:.6} {b:.6}")?;
        }
        w.write_all(b"\n")?;
    }
    for [a, b] in s.edges {
        writeln!(w, "l {} {}", a + 1, b + 1)?;
    }
    w.flush()
}

/// Writes the skeleton in the SWC neuron-morphology format: header comments,
/// then one `id type x y z radius parent` line per node.
///
/// SWC stores a forest, so the skeleton graph is turned into a spanning
/// forest by breadth-first search: components are taken in the order of
/// their lowest-numbered node, which is the root (`parent` −1), and each
/// node's neighbours are visited in increasing node order. SWC ids are
/// 1-based in that visiting order, so every parent is listed before its
/// children and has a smaller id; when the nodes are already numbered in
/// that order (e.g. a path 0–1–2) the SWC id is the node index + 1.
/// Edges the forest does not use (edges closing a cycle, repeated edges,
/// self-loops) cannot be represented in SWC: each is written as a header
/// comment `# cycle a b` with the SWC ids of its ends (`a <= b`), sorted,
/// so no information is lost for a reader that looks for them.
/// `type` is [`swc_type`] of the kind (0 without kinds); `radius` comes from
/// `radii` or is 1.
///
/// Cost O(V + E log E) time (edges are sorted into adjacency lists), O(V + E)
/// extra memory; no recursion.
///
/// # Errors
/// As [`write_skeleton_obj`].
///
/// ```
/// use bfg_mesh::write::{write_swc, SkeletonData};
/// // A triangle 0-1-2: the BFS tree from 0 uses 0-1 and 0-2; 1-2 closes the cycle.
/// let s = SkeletonData {
///     positions: &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
///     edges: &[[0, 1], [1, 2], [2, 0]],
///     ..Default::default()
/// };
/// let mut out = Vec::new();
/// write_swc(&mut out, &s).unwrap();
/// let text = String::from_utf8(out).unwrap();
/// assert!(text.contains("# cycle 2 3\n"));
/// assert!(text.ends_with("1 0 0 0 0 1 -1\n2 0 1 0 0 1 1\n3 0 0 1 0 1 1\n"));
/// ```
pub fn write_swc(w: impl Write, s: &SkeletonData<'_>) -> io::Result<()> {
    validate(s, false)?;
    let forest = spanning_forest(s.positions.len(), s.edges);
    let mut w = buffered(w);
    w.write_all(
        b"# SWC written by bfg-mesh from a curve-skeleton\n\
          # columns: id type x y z radius parent\n\
          # ids: 1-based breadth-first order, each component from its lowest-numbered node\n\
          # type: 1 lone node (soma), 6 cap (end point), 3 pipe (dendrite), 5 junction (fork point), 7 other kind, 0 no kind\n\
          # edges outside the spanning forest (cycles) cannot be stored in SWC: each is a '# cycle a b' line (SWC ids)\n",
    )?;
    for [a, b] in &forest.extra {
        writeln!(w, "# cycle {a} {b}")?;
    }
    for (i, &v) in forest.order.iter().enumerate() {
        let v = v as usize;
        let [x, y, z] = s.positions[v];
        let ty = s.kinds.map_or(0, |k| swc_type(k[v]));
        let r = s.radii.map_or(1.0, |r| r[v]);
        let parent = match forest.parent[i] {
            0 => -1,
            p => i64::from(p),
        };
        writeln!(w, "{} {ty} {x} {y} {z} {r} {parent}", i + 1)?;
    }
    w.flush()
}

/// A BFS spanning forest with SWC numbering.
struct Forest {
    /// Skeleton nodes in visiting order (SWC id − 1 → node).
    order: Vec<u32>,
    /// Per SWC position, the parent's SWC id (0 for a root).
    parent: Vec<u32>,
    /// Unused edges as sorted pairs of SWC ids, sorted.
    extra: Vec<[u32; 2]>,
}

fn spanning_forest(n: usize, edges: &[[u32; 2]]) -> Forest {
    // Adjacency by sorting (node, neighbour, edge) triples: deterministic,
    // neighbours in increasing order; self-loops never join the forest.
    let mut half: Vec<(u32, u32, u32)> = Vec::with_capacity(2 * edges.len());
    for (e, &[a, b]) in edges.iter().enumerate() {
        if a != b {
            half.push((a, b, e as u32));
            half.push((b, a, e as u32));
        }
    }
    half.sort_unstable();
    let mut start = vec![0usize; n + 1];
    for &(a, _, _) in &half {
        start[a as usize + 1] += 1;
    }
    for v in 0..n {
        start[v + 1] += start[v];
    }
    let mut id = vec![0u32; n]; // SWC id, 0 = not yet visited
    let mut used = vec![false; edges.len()];
    let mut order = Vec::with_capacity(n);
    let mut parent = Vec::with_capacity(n);
    let mut queue = VecDeque::new();
    for root in 0..n {
        if id[root] != 0 {
            continue;
        }
        order.push(root as u32);
        parent.push(0);
        id[root] = order.len() as u32;
        queue.push_back(root);
        while let Some(u) = queue.pop_front() {
            for &(_, v, e) in &half[start[u]..start[u + 1]] {
                let v = v as usize;
                if id[v] == 0 {
                    order.push(v as u32);
                    parent.push(id[u]);
                    id[v] = order.len() as u32;
                    used[e as usize] = true;
                    queue.push_back(v);
                }
            }
        }
    }
    let mut extra: Vec<[u32; 2]> = edges
        .iter()
        .zip(&used)
        .filter(|(_, &u)| !u)
        .map(|(&[a, b], _)| {
            let (a, b) = (id[a as usize], id[b as usize]);
            [a.min(b), a.max(b)]
        })
        .collect();
    extra.sort_unstable();
    Forest {
        order,
        parent,
        extra,
    }
}

/// Checks indices, slice lengths and finiteness (in `f32` when `as_f32`).
fn validate(s: &SkeletonData<'_>, as_f32: bool) -> io::Result<()> {
    let n = s.positions.len();
    if n > i32::MAX as usize {
        return Err(invalid_input(format!(
            "a skeleton holds at most {} nodes, this one has {n}",
            i32::MAX
        )));
    }
    if let Some(e) = s
        .edges
        .iter()
        .position(|e| e.iter().any(|&v| v as usize >= n))
    {
        let [a, b] = s.edges[e];
        return Err(invalid_input(format!(
            "skeleton edge {e} ({a}, {b}) names a node out of range (the skeleton has {n} nodes)"
        )));
    }
    if let Some(k) = s.kinds {
        if k.len() != n {
            return Err(invalid_input(format!(
                "expected {n} node kinds (one per node), got {}",
                k.len()
            )));
        }
    }
    let finite = |c: f64| {
        if as_f32 {
            (c as f32).is_finite()
        } else {
            c.is_finite()
        }
    };
    let ty = if as_f32 { "finite in f32" } else { "finite" };
    if let Some(r) = s.radii {
        if r.len() != n {
            return Err(invalid_input(format!(
                "expected {n} node radii (one per node), got {}",
                r.len()
            )));
        }
        if let Some(v) = r.iter().position(|&c| !finite(c)) {
            return Err(invalid_input(format!(
                "skeleton node {v} has radius {}, expected a {ty} number",
                r[v]
            )));
        }
    }
    if let Some(v) = s
        .positions
        .iter()
        .position(|p| !p.iter().all(|&c| finite(c)))
    {
        return Err(invalid_input(format!(
            "skeleton node {v} has position {:?}, expected {ty} coordinates",
            s.positions[v]
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn to_string(f: impl Fn(&mut Vec<u8>) -> io::Result<()>) -> String {
        let mut out = Vec::new();
        f(&mut out).unwrap();
        String::from_utf8(out).unwrap()
    }

    const SWC_HEADER: &str = "# SWC written by bfg-mesh from a curve-skeleton\n\
        # columns: id type x y z radius parent\n\
        # ids: 1-based breadth-first order, each component from its lowest-numbered node\n\
        # type: 1 lone node (soma), 6 cap (end point), 3 pipe (dendrite), 5 junction (fork point), 7 other kind, 0 no kind\n\
        # edges outside the spanning forest (cycles) cannot be stored in SWC: each is a '# cycle a b' line (SWC ids)\n";

    // The test tree: junction 2 joined to caps 0, 1 and 3 (through pipe 4),
    // plus a lone node 5.
    //
    //     0 - 2 - 4 - 3
    //         |
    //         1        5
    const TREE_POS: [[f64; 3]; 6] = [
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, 0.0],
        [2.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [5.0, 5.0, 5.0],
    ];
    const TREE_EDGES: [[u32; 2]; 4] = [[4, 3], [2, 0], [1, 2], [2, 4]];
    const TREE_KINDS: [FrontKind; 6] = {
        use FrontKind::*;
        [Cap, Cap, Junction, Cap, Pipe, Lone]
    };
    const TREE_RADII: [f64; 6] = [0.5, 0.5, 2.0, 0.25, 1.0, 3.0];

    #[test]
    fn swc_tree_exact() {
        let (p, e, k, r) = (TREE_POS, TREE_EDGES, TREE_KINDS, TREE_RADII);
        let s = SkeletonData {
            positions: &p,
            edges: &e,
            kinds: Some(&k),
            radii: Some(&r),
        };
        // BFS from 0: 0 (id 1), its neighbour 2 (id 2); from 2: 1 (id 3),
        // 4 (id 4); from 1: nothing; from 4: 3 (id 5). Then root 5 (id 6).
        let expected = format!(
            "{SWC_HEADER}\
             1 6 -1 0 0 0.5 -1\n\
             2 5 0 0 0 2 1\n\
             3 6 0 -1 0 0.5 2\n\
             4 3 1 0 0 1 2\n\
             5 6 2 0 0 0.25 4\n\
             6 1 5 5 5 3 -1\n"
        );
        assert_eq!(to_string(|w| write_swc(w, &s)), expected);
    }

    #[test]
    fn swc_cycle_and_repeats() {
        // A square 0-1-2-3-0 with a repeated edge 1-0 and a self-loop on 2.
        let p = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        let e = [[0, 1], [1, 2], [2, 3], [3, 0], [1, 0], [2, 2]];
        let s = SkeletonData {
            positions: &p,
            edges: &e,
            ..Default::default()
        };
        // BFS from 0: neighbours 1 (edge 0, first in (0,1,0) < (0,1,4)) and
        // 3 -> ids 1, 2 (node 1), 3 (node 3); from 1: 2 -> id 4.
        // Unused: 2-3 (ids 4, 3), 1-0 (ids 2, 1), 2-2 (ids 4, 4).
        let expected = format!(
            "{SWC_HEADER}\
             # cycle 1 2\n# cycle 3 4\n# cycle 4 4\n\
             1 0 0 0 0 1 -1\n\
             2 0 1 0 0 1 1\n\
             3 0 0 1 0 1 1\n\
             4 0 1 1 0 1 2\n"
        );
        assert_eq!(to_string(|w| write_swc(w, &s)), expected);
    }

    #[test]
    fn swc_long_chain_no_recursion() {
        let n = 200_000u32;
        let p = vec![[0.0; 3]; n as usize];
        // Reverse-numbered chain: n-1 - n-2 - … - 0.
        let e: Vec<[u32; 2]> = (1..n).map(|i| [i, i - 1]).collect();
        let s = SkeletonData {
            positions: &p,
            edges: &e,
            ..Default::default()
        };
        let f = spanning_forest(n as usize, s.edges);
        assert!(f.extra.is_empty());
        assert_eq!(f.order[..3], [0, 1, 2]);
        assert_eq!(f.parent[..3], [0, 1, 2]);
        let text = to_string(|w| write_swc(w, &s));
        assert!(text.ends_with("200000 0 0 0 0 1 199999\n"));
    }

    #[test]
    fn ply_exact() {
        let (p, e, k, r) = (TREE_POS, TREE_EDGES, TREE_KINDS, TREE_RADII);
        let s = SkeletonData {
            positions: &p[..3],
            edges: &e[1..3],
            kinds: Some(&k[..3]),
            radii: Some(&r[..3]),
        };
        let expected = "ply\nformat ascii 1.0\ncomment written by bfg-mesh: curve-skeleton\n\
            comment kind: 0 lone, 1 cap, 2 pipe, 3 junction\n\
            element vertex 3\nproperty float x\nproperty float y\nproperty float z\n\
            property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar kind\n\
            property float radius\n\
            element edge 2\nproperty int vertex1\nproperty int vertex2\nend_header\n\
            -1 0 0 230 25 75 1 0.5\n0 -1 0 230 25 75 1 0.5\n0 0 0 60 180 75 3 2\n\
            2 0\n1 2\n";
        assert_eq!(to_string(|w| write_skeleton_ply(w, &s)), expected);
    }

    #[test]
    fn ply_plain_parses_with_ply_rs() {
        use ply_rs_bw::parser::Parser;
        use ply_rs_bw::ply::{DefaultElement, Property};
        let (p, e) = (TREE_POS, TREE_EDGES);
        let s = SkeletonData {
            positions: &p,
            edges: &e,
            ..Default::default()
        };
        let text = to_string(|w| write_skeleton_ply(w, &s));
        assert!(text.contains(
            "element vertex 6\nproperty float x\nproperty float y\n\
                               property float z\nelement edge 4\n"
        ));
        let ply = Parser::<DefaultElement>::new()
            .read_ply(&mut text.as_bytes())
            .unwrap();
        let edges = &ply.payload["edge"];
        assert_eq!(edges.len(), 4);
        assert_eq!(edges[0]["vertex1"], Property::Int(4));
        assert_eq!(edges[0]["vertex2"], Property::Int(3));
        assert_eq!(ply.payload["vertex"][5]["z"], Property::Float(5.0));
    }

    #[test]
    fn obj_exact_with_colours() {
        let p = [[0.5, 0.0, 0.0], [0.0, 0.0, 1e-3]];
        let s = SkeletonData {
            positions: &p,
            edges: &[[1, 0]],
            kinds: Some(&[FrontKind::Junction, FrontKind::Lone]),
            radii: Some(&[1.0, 1.0]),
        };
        let expected = "# written by bfg-mesh: curve-skeleton\n\
            v 0.5 0 0 0.235294 0.705882 0.294118\n\
            v 0 0 0.001 0.568627 0.117647 0.705882\n\
            l 2 1\n";
        assert_eq!(to_string(|w| write_skeleton_obj(w, &s)), expected);
    }

    #[test]
    fn empty_skeleton() {
        let s = SkeletonData::default();
        assert_eq!(to_string(|w| write_swc(w, &s)), SWC_HEADER);
        assert!(to_string(|w| write_skeleton_ply(w, &s)).contains("element edge 0\n"));
    }

    #[test]
    fn errors_before_writing() {
        let p = [[0.0; 3], [1.0, 0.0, 0.0]];
        let check = |s: SkeletonData<'_>, msg: &str| {
            type Writer = fn(&mut Vec<u8>, &SkeletonData<'_>) -> io::Result<()>;
            let writers: [Writer; 3] = [
                |w, s| write_swc(w, s),
                |w, s| write_skeleton_obj(w, s),
                |w, s| write_skeleton_ply(w, s),
            ];
            for f in writers {
                let mut out = Vec::new();
                let e = f(&mut out, &s).unwrap_err();
                assert_eq!(e.kind(), io::ErrorKind::InvalidInput);
                assert_eq!(e.to_string(), msg);
                assert!(out.is_empty());
            }
        };
        let base = SkeletonData {
            positions: &p,
            ..Default::default()
        };
        check(
            SkeletonData {
                edges: &[[0, 1], [1, 2]],
                ..base
            },
            "skeleton edge 1 (1, 2) names a node out of range (the skeleton has 2 nodes)",
        );
        check(
            SkeletonData {
                kinds: Some(&[FrontKind::Cap]),
                ..base
            },
            "expected 2 node kinds (one per node), got 1",
        );
        check(
            SkeletonData {
                radii: Some(&[1.0, 2.0, 3.0]),
                ..base
            },
            "expected 2 node radii (one per node), got 3",
        );
        let mut out = Vec::new();
        let bad = [[0.0, f64::NAN, 0.0]];
        let e = write_swc(
            &mut out,
            &SkeletonData {
                positions: &bad,
                ..base
            },
        )
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "skeleton node 0 has position [0.0, NaN, 0.0], expected finite coordinates"
        );
        let far = [[0.0, 1e300, 0.0]];
        let far = SkeletonData {
            positions: &far,
            ..base
        };
        assert!(write_skeleton_ply(&mut out, &far).is_err());
        assert!(write_skeleton_obj(&mut out, &far).is_ok());
    }

    #[test]
    fn kind_mappings() {
        use FrontKind::*;
        let all = [Lone, Cap, Pipe, Junction];
        assert_eq!(all.map(swc_type), [1, 6, 3, 5]);
        assert_eq!(all.map(kind_code), [0, 1, 2, 3]);
        // The codes are the enum's order (as Bfg::kind_counts indexes it).
        assert!(all.iter().all(|&k| kind_code(k) == k as u8));
        assert_eq!(
            all.map(kind_color),
            [[145, 30, 180], [230, 25, 75], [67, 99, 216], [60, 180, 75]]
        );
    }
}
