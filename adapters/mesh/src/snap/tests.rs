//! Hand-computed cuts and properties of [`super::snap_boundaries`].

use super::*;
use proptest::prelude::*;

/// A strip of `n` unit squares along the path `s ∈ [0, n]`, `y ∈ [0, 1]`,
/// placed by `at(s, y)`; two triangles per square, faces `2i, 2i + 1` in
/// square `i`, normals `+z` on the floor.
fn strip(n: u32, at: impl Fn(f64, f64) -> [f64; 3]) -> TriMesh {
    let mut p = Vec::new();
    for i in 0..=n {
        p.push(at(i as f64, 0.0));
        p.push(at(i as f64, 1.0));
    }
    let t = (0..n)
        .flat_map(|i| {
            [
                [2 * i, 2 * i + 2, 2 * i + 1],
                [2 * i + 1, 2 * i + 2, 2 * i + 3],
            ]
        })
        .collect();
    TriMesh::new(p, t).unwrap()
}

fn opts(width: f64) -> SnapOptions {
    SnapOptions {
        width,
        ..SnapOptions::default()
    }
}

/// The crease cost at its landmarks: flat −ln ε, a concave right angle
/// −ln ½, a convex one −ln(0.04), a fold back 0.
#[test]
fn crease_costs() {
    let pi = std::f64::consts::PI;
    assert!((crease_cost(0.0, true, 0.08) - 12.206).abs() < 1e-3);
    assert!((crease_cost(pi / 2.0, true, 0.08) - 2f64.ln()).abs() < 1e-12);
    assert!((crease_cost(pi / 2.0, false, 0.08) + 0.04f64.ln()).abs() < 1e-12);
    assert_eq!(crease_cost(pi, true, 0.08), 0.0);
    assert_eq!(
        crease_cost(f64::NAN, true, 0.08),
        crease_cost(0.0, true, 0.08)
    );
}

/// A flat strip of 16 squares cut between squares 5 and 6: every cut
/// across the strip costs the same (one unit edge, flat), and moving costs
/// `stay`, so the cut does not move — at any band width.
#[test]
fn flat_strip_cut_does_not_move() {
    let m = strip(16, |s, y| [s, y, 0.0]);
    let labels: Vec<u32> = (0..32).map(|f| u32::from(f >= 12)).collect();
    for w in [0.5, 3.0, 2.0 * std::f64::consts::TAU] {
        assert_eq!(snap_boundaries(&m, &labels, &opts(w)), labels, "width {w}");
    }
}

/// The strip folded up into a wall at `s = 8` (a concave right angle, like
/// the floor meeting the wall of a room), cut at `s = 6`. The piece is one
/// unit edge long; width `6π` gives a band of half-width 3 units. Crossing
/// at the fold costs `−ln ½ ≈ 0.69` plus the stay of the 4 triangles of
/// squares 6 and 7 (area 2 · ½ / 3 ≈ 0.33); any flat crossing costs 12.2.
/// So the cut moves to the fold: faces 0–15 (floor) `a`, 16–31 (wall) `b`.
#[test]
fn folded_strip_cut_moves_to_the_fold() {
    let m = strip(16, |s, y| {
        if s <= 8.0 {
            [s, y, 0.0]
        } else {
            [8.0, y, s - 8.0]
        }
    });
    let labels: Vec<u32> = (0..32).map(|f| u32::from(f >= 12)).collect();
    let want: Vec<u32> = (0..32).map(|f| u32::from(f >= 16)).collect();
    assert_eq!(
        snap_boundaries(&m, &labels, &opts(3.0 * std::f64::consts::TAU)),
        want
    );
    // Too narrow a band (half-width 1 < the 2 units to the fold): it stays.
    assert_eq!(
        snap_boundaries(&m, &labels, &opts(std::f64::consts::TAU)),
        labels
    );
    // The same fold made convex (the strip bent down): not cheap enough to
    // pay the move? −ln(0.04) ≈ 3.2 + 0.33 < 12.2: it still moves there,
    // convex edges are dearer than concave ones but cheaper than flat.
    let down = strip(16, |s, y| {
        if s <= 8.0 {
            [s, y, 0.0]
        } else {
            [8.0, y, 8.0 - s]
        }
    });
    assert_eq!(
        snap_boundaries(&down, &labels, &opts(3.0 * std::f64::consts::TAU)),
        want
    );
}

/// A closed octagonal tube along z: rings of 8 vertices at `z = 0..=18`,
/// radius 2 except 0.5 at `z = 9` (a neck), closed by an apex at `z = −1`
/// and `z = 19`; faces outward.
fn two_boxes_and_a_neck() -> TriMesh {
    let k = 8u32;
    let mut p = Vec::new();
    for j in 0..=18 {
        let r = if j == 9 { 0.5 } else { 2.0 };
        for i in 0..k {
            let a = std::f64::consts::TAU * i as f64 / k as f64;
            p.push([r * a.cos(), r * a.sin(), j as f64]);
        }
    }
    let bottom = p.len() as u32;
    p.push([0.0, 0.0, -1.0]);
    p.push([0.0, 0.0, 19.0]);
    let top = bottom + 1;
    let v = |j: u32, i: u32| j * k + i % k;
    let mut t = Vec::new();
    for i in 0..k {
        t.push([bottom, v(0, i + 1), v(0, i)]);
    }
    for j in 0..18 {
        for i in 0..k {
            t.push([v(j, i), v(j, i + 1), v(j + 1, i + 1)]);
            t.push([v(j, i), v(j + 1, i + 1), v(j + 1, i)]);
        }
    }
    for i in 0..k {
        t.push([v(18, i), v(18, i + 1), top]);
    }
    TriMesh::new(p, t).unwrap()
}

/// Two boxes joined by a neck, cut at the ring `z = 12` on the upper box: the
/// piece is the ring of length `8 · 4 sin(π/8) ≈ 12.25`, width 3 gives a
/// half-width of about 5.85, which reaches the neck (3.8 away along the
/// surface) and leaves faces of both segments outside. The neck ring costs
/// about `3.06 · 0.47 ≈ 1.4` plus the stay of the faces it moves (about
/// 7); any ring of the upper box costs 12.25 · 12.2. The cut lands at the
/// neck: every face below `z = 9` is `a`, every face above is `b`.
#[test]
fn two_boxes_cut_at_the_neck() {
    let m = two_boxes_and_a_neck();
    let c = m.face_centroids();
    // Outward orientation (so the concave test reads the neck as concave).
    for (f, t) in m.triangles().iter().enumerate() {
        let n = unit_normal(m.positions(), *t).unwrap();
        assert!(dot(n, [c[f][0], c[f][1], 0.0]) > 0.0 || t.contains(&152) || t.contains(&153));
    }
    let labels: Vec<u32> = c.iter().map(|x| u32::from(x[2] > 12.0)).collect();
    let want: Vec<u32> = c.iter().map(|x| u32::from(x[2] > 9.0)).collect();
    let got = snap_boundaries(&m, &labels, &opts(3.0));
    assert_eq!(got, want);
    // Both the 4× subdivision and the original land at the neck.
    let sub = crate::resample::subdivide_midpoint(&m).unwrap();
    let fine: Vec<u32> = sub.parent.iter().map(|&f| labels[f as usize]).collect();
    let got_fine = snap_boundaries(&sub.mesh, &fine, &opts(3.0));
    let want_fine: Vec<u32> = sub.parent.iter().map(|&f| want[f as usize]).collect();
    assert_eq!(got_fine, want_fine);
}

/// Without the share limit (D94) a segment that lies entirely inside the
/// band (a ring of the tube two units tall) is kept as it is; with it, at
/// most half of the ring joins a band, the rest anchors it, and its upper
/// boundary moves up to the neck (the cheaper cut, 4 units away, within
/// the band's half-width `3 · L/2π ≈ 5.9` for the octagon of radius 2
/// that the piece is). Open boundaries,
/// a degenerate face and NONE faces are kept.
#[test]
fn odd_input_is_kept() {
    let m = two_boxes_and_a_neck();
    let c = m.face_centroids();
    let ring: Vec<u32> = c
        .iter()
        .map(|x| u32::from(x[2] > 3.0 && x[2] < 5.0))
        .collect();
    let unlimited = SnapOptions {
        max_share: f64::INFINITY,
        ..opts(3.0)
    };
    assert_eq!(snap_boundaries(&m, &ring, &unlimited), ring);
    let to_neck: Vec<u32> = c
        .iter()
        .map(|x| u32::from(x[2] > 3.0 && x[2] < 9.0))
        .collect();
    assert_eq!(snap_boundaries(&m, &ring, &opts(3.0)), to_neck);
    // Unlabelled faces never change and never join a band.
    let mut none = ring.clone();
    none[0] = NONE;
    assert_eq!(snap_boundaries(&m, &none, &opts(3.0))[0], NONE);
    // A zero-area face and an edge of three faces: no panic, a partition.
    let p = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [2.0, 0.0, 0.0],
    ];
    let t = vec![[0, 1, 2], [1, 0, 3], [0, 1, 4], [1, 2, 3]];
    let m = TriMesh::new(p, t).unwrap();
    let got = snap_boundaries(&m, &[0, 1, 2, 1], &opts(10.0));
    assert!(got.iter().all(|&l| l <= 2));
    assert_eq!(got.len(), 4);
}

/// `snap_boundaries` on a torus with `k` random seeds grown by BFS over
/// faces: labels stay a partition over the same label set, faces further
/// from every boundary than any band could reach keep their labels, and
/// a second run gives the same labels.
fn bfs_labels(m: &TriMesh, seeds: &[usize]) -> Vec<u32> {
    let d = Dual::new(m, 0.08);
    let mut l = vec![NONE; m.face_count()];
    let mut q = std::collections::VecDeque::new();
    for (k, &s) in seeds.iter().enumerate() {
        if l[s] == NONE {
            l[s] = k as u32;
            q.push_back(s);
        }
    }
    while let Some(f) = q.pop_front() {
        for &e in d.edges(f) {
            let g = d.other(e as usize, f);
            if l[g] == NONE {
                l[g] = l[f];
                q.push_back(g);
            }
        }
    }
    l
}

/// Σ length × crease cost over the edges between two labelled faces of
/// different labels.
fn cut_cost(d: &Dual<'_>, l: &[u32]) -> f64 {
    d.ends
        .iter()
        .enumerate()
        .filter(|(_, e)| {
            let (x, y) = (l[e[0] as usize], l[e[1] as usize]);
            x != y && x != NONE && y != NONE
        })
        .map(|(k, _)| d.cap(k))
        .sum()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn partition_outside_bands_and_determinism(
        seeds in proptest::collection::vec(0usize..1152, 1..6),
        width in 0.05f64..3.0,
        stay in 0.0f64..2.0,
        convex in 0.0f64..1.0,
        curvature in any::<bool>(),
    ) {
        let m = crate::shapes::torus(48, 12, 3.0, 1.0);
        let labels = bfs_labels(&m, &seeds);
        let o = SnapOptions { width, stay, convex_factor: convex, curvature, ..SnapOptions::default() };
        let got = snap_boundaries(&m, &labels, &o);
        prop_assert_eq!(&got, &snap_boundaries(&m, &labels, &o));
        let mut before: Vec<u32> = labels.clone();
        before.sort_unstable();
        before.dedup();
        prop_assert!(got.iter().all(|l| before.binary_search(l).is_ok()));
        // Each piece's cut plus stay is at most its current cut, so the
        // total boundary cost never grows (with the raw angles, whose costs
        // do not depend on the piece).
        if !curvature {
            let dd = Dual::new(&m, convex);
            prop_assert!(cut_cost(&dd, &got) <= cut_cost(&dd, &labels) * (1.0 + 1e-9) + 1e-9);
        }
        // Reach: each piece's band is at most width · (all boundary length)
        // / 2π deep around a boundary that earlier pieces moved by as much,
        // so faces further than pieces · that from the original boundary
        // (along the dual graph) cannot change.
        let d = Dual::new(&m, 0.08);
        let ps = pieces(&d, &labels);
        let total: f64 = ps.iter().flat_map(|p| &p.edges).map(|&e| d.len(e as usize)).sum();
        let reach = ps.len() as f64 * width * total / std::f64::consts::TAU;
        let mut dist = vec![f64::INFINITY; m.face_count()];
        let mut heap = BinaryHeap::new();
        for p in &ps {
            for &e in &p.edges {
                for f in d.ends[e as usize] {
                    dist[f as usize] = 0.0;
                    heap.push(Reverse((0u64, f)));
                }
            }
        }
        while let Some(Reverse((b, f))) = heap.pop() {
            let df = f64::from_bits(b);
            if df > dist[f as usize] { continue; }
            for &e in d.edges(f as usize) {
                let g = d.other(e as usize, f as usize);
                let dg = df + d.step(e as usize);
                if dg < dist[g] {
                    dist[g] = dg;
                    heap.push(Reverse((dg.to_bits(), g as u32)));
                }
            }
        }
        for f in 0..m.face_count() {
            if dist[f] > reach * (1.0 + 1e-9) {
                prop_assert_eq!(got[f], labels[f], "face {} at {} > {}", f, dist[f], reach);
            }
        }
        // Every segment that had a face beyond the reach keeps one.
        for &l in &before {
            if (0..m.face_count()).any(|f| labels[f] == l && dist[f] > reach) {
                prop_assert!(got.contains(&l));
            }
        }
    }
}

proptest! {
    /// The counting sort of the dual's sides is the full lexicographic
    /// sort, on soups of triangles with repeated corners and edges shared
    /// by any number of faces.
    #[test]
    fn sides_come_out_fully_sorted(
        tris in proptest::collection::vec(proptest::array::uniform3(0u32..12), 0..40),
    ) {
        let mut expected = Vec::new();
        for (f, t) in tris.iter().enumerate() {
            for k in 0..3 {
                let (u, v) = (t[k], t[(k + 1) % 3]);
                if u != v {
                    expected.push((u.min(v), u.max(v), f as u32, k as u8));
                }
            }
        }
        expected.sort_unstable();
        prop_assert_eq!(sorted_sides(12, &tris), expected);
    }
}

/// D94: a wide band cannot swallow a segment. The strip folded up into a
/// wall at `s = 1` and cut at `s = 4`: segment `a` is squares 0–3 (area
/// 4), `b` the rest. A band of half-width 3 holds squares 1–3 of `a`, so
/// without the share limit the cut moves to the fold and leaves `a` one
/// square; with the default limit (0.6 of each segment since D99, 0.5
/// before: 2.4 or 2 of `a`'s 4 squares) `a`'s side of the band holds at
/// most squares 2–3, the fold is out of reach, and on flat
/// strip every crossing costs the same, so the cut stays.
#[test]
fn a_band_holds_at_most_half_of_a_segment() {
    let m = strip(16, |s, y| {
        if s <= 1.0 {
            [s, y, 0.0]
        } else {
            [1.0, y, s - 1.0]
        }
    });
    let labels: Vec<u32> = (0..32).map(|f| u32::from(f >= 8)).collect();
    let wide = opts(3.0 * std::f64::consts::TAU);
    let unlimited = SnapOptions {
        max_share: f64::INFINITY,
        ..wide
    };
    let to_fold: Vec<u32> = (0..32).map(|f| u32::from(f >= 2)).collect();
    assert_eq!(snap_boundaries(&m, &labels, &unlimited), to_fold);
    assert_eq!(snap_boundaries(&m, &labels, &wide), labels);
    // Sparse label ids (not below the face count) are ranked once for the
    // segments' areas (O(F log F), not a sum over all faces per piece):
    // the same cuts under any names.
    let rename =
        |l: &[u32]| -> Vec<u32> { l.iter().map(|&x| [7, 1_000_000][x as usize]).collect() };
    assert_eq!(
        snap_boundaries(&m, &rename(&labels), &wide),
        rename(&labels)
    );
    assert_eq!(
        snap_boundaries(&m, &rename(&labels), &unlimited),
        rename(&to_fold)
    );
    // NaN turns the limit off, as infinity does.
    let nan = SnapOptions {
        max_share: f64::NAN,
        ..wide
    };
    assert_eq!(snap_boundaries(&m, &labels, &nan), to_fold);
}
