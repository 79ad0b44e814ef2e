//! Hand-computed values, conventions and invariances of the metrics.

use super::*;
use bfg_mesh::shapes;
use proptest::prelude::*;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

/// The unit square as a fan of four triangles around `c`:
///
/// ```text
///  3 ─────── 2
///  │ ╲  f2 ╱ │
///  │f3  4  f1│     f0 = [0,1,4] (bottom), f1 = [1,2,4] (right),
///  │ ╱  f0 ╲ │     f2 = [2,3,4] (top),    f3 = [3,0,4] (left)
///  0 ─────── 1
/// ```
fn square_fan(c: [f64; 2]) -> TriMesh {
    TriMesh::new(
        vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
            [c[0], c[1], 0.0],
        ],
        vec![[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
    )
    .unwrap()
}

/// An `m × m` grid of the unit square, two triangles per cell (2m² faces).
fn grid(m: u32) -> TriMesh {
    let mut positions = Vec::new();
    for y in 0..=m {
        for x in 0..=m {
            positions.push([x as f64 / m as f64, y as f64 / m as f64, 0.0]);
        }
    }
    let id = |x: u32, y: u32| y * (m + 1) + x;
    let mut triangles = Vec::new();
    for y in 0..m {
        for x in 0..m {
            triangles.push([id(x, y), id(x + 1, y), id(x + 1, y + 1)]);
            triangles.push([id(x, y), id(x + 1, y + 1), id(x, y + 1)]);
        }
    }
    TriMesh::new(positions, triangles).unwrap()
}

#[test]
fn relabel_keeps_order_and_counts() {
    assert_eq!(relabel(&[9u32, 3, 9, u32::MAX]), (vec![1, 0, 1, 2], 3));
    assert_eq!(relabel::<u32>(&[]), (vec![], 0));
    assert_eq!(relabel(&[-5i64, -5]), (vec![0, 0], 1));
}

/// Off-centre fan, c = (1/4, 1/2): areas f0 = 1/4, f1 = 3/8, f2 = 1/4,
/// f3 = 1/8 (A = 1). S1 = [0,0,1,1], S2 = [0,0,0,1].
#[test]
fn hand_computed_off_centre_fan() {
    let mesh = square_fan([0.25, 0.5]);
    let areas = mesh.face_areas();
    assert!(close(areas[0], 0.25) && close(areas[1], 0.375) && close(areas[3], 0.125));
    let (s1, s2) = ([0, 0, 1, 1], [0, 0, 0, 1]);
    let s = score(&mesh, &s1, &s2);

    // Hamming: I00 = f0 + f1 = 5/8, I10 = f2 = 1/4, I11 = f3 = 1/8.
    // D12 = 1 − (max(5/8, 1/4) + 1/8) = 1/4; D21 = 1 − (5/8 + max(1/4, 1/8)) = 1/8.
    assert!(close(s.rm, 0.25));
    assert!(close(s.rf, 0.125));
    assert!(close(s.hd, 0.1875));

    // Rand: s = (2, 2), t = (3, 1), n_ij = (2, 1, 1):
    // (C(2) + C(2) + C(3) + C(1) − 2 C(2)) / C(4) = (1 + 1 + 3 − 2) / 6 = 1/2.
    assert!(close(s.ri, 0.5));

    // Consistency: E12 = (0, 0, 1/2, 1/2), E21 = (1/3, 1/3, 2/3, 0).
    // GCE = min(1, 4/3) / 4 = 1/4; LCE = (0 + 0 + 1/2 + 0) / 4 = 1/8.
    assert!(close(s.gce, 0.25));
    assert!(close(s.lce, 0.125));

    // Cuts: S1 cuts edges 2–4 and 0–4, C1 = {0, 2, 4}; S2 cuts 3–4 and 0–4,
    // C2 = {0, 3, 4}. d(2, C2) = |v2 − v4| = √(0.75² + 0.5²) = √0.8125 (via
    // v3 would be 1); d(3, C1) = |v3 − v4| = √(0.25² + 0.5²) = √0.3125.
    // Centroids: f0 (5/12, 1/6), f1 (3/4, 1/2), f2 (5/12, 5/6), f3 (1/12, 1/2);
    // area centroid (1/2, 1/2); R = 2·(1/4)·√(1/144 + 1/9) + (3/8)(1/4) + (1/8)(5/12).
    let r = 0.5 * (1.0f64 / 144.0 + 1.0 / 9.0).sqrt() + 0.375 * 0.25 + 0.125 * 5.0 / 12.0;
    assert!(close(mean_radius(&mesh), r));
    let cd = (0.8125f64.sqrt() + 0.3125f64.sqrt()) / 6.0 / r;
    assert!(close(s.cd.unwrap(), cd), "{:?} vs {cd}", s.cd);

    // The free functions agree with `score`.
    let h = hamming(&areas, &s1, &s2);
    assert_eq!((h.rm, h.rf, h.hd), (s.rm, s.rf, s.hd));
    assert_eq!(one_minus_rand_index(&s1, &s2), s.ri);
    let e = consistency_error(&s1, &s2);
    assert_eq!((e.gce, e.lce), (s.gce, s.lce));
    assert_eq!(cut_discrepancy(&mesh, &s1, &s2), s.cd);
}

/// Centred fan, c = (1/2, 1/2): four faces of area 1/4, crossing halves
/// S1 = [0,0,1,1] (cuts 2–4, 0–4) and S2 = [0,1,1,0] (cuts 1–4, 3–4).
#[test]
fn hand_computed_centred_fan() {
    let mesh = square_fan([0.5, 0.5]);
    let s = score(&mesh, &[0, 0, 1, 1], &[0, 1, 1, 0]);
    // C1 = {0, 2, 4}, C2 = {1, 3, 4}: each corner is √2/2 from the centre,
    // the centre is on both: CD = (4 · √2/2) / 6 / R, R = 1/3 (every
    // centroid is 1/3 from the centre) → CD = √2.
    assert!(close(mean_radius(&mesh), 1.0 / 3.0));
    assert!(close(s.cd.unwrap(), 2f64.sqrt()));
    // Each segment of S1 meets each of S2 in one face of area 1/4:
    // D12 = D21 = 1 − 1/2, RI: (2 + 2 − 0) / 6, E12 = E21 = 1/2 everywhere.
    assert!(close(s.rm, 0.5) && close(s.rf, 0.5) && close(s.hd, 0.5));
    assert!(close(s.ri, 2.0 / 3.0));
    assert!(close(s.gce, 0.5) && close(s.lce, 0.5));
}

/// Every against one face on the regular tetrahedron (edge 2√2).
#[test]
fn hand_computed_tetrahedron_every() {
    let mesh = shapes::tetrahedron();
    let s = score(&mesh, &[0, 1, 2, 3], &[0, 1, 1, 1]);
    // C1 = all 4 vertices (every edge is cut), C2 = {0, 1, 2} (face 0's
    // edges). Only vertex 3 is off C2, at 2√2; R = 1/√3 (each face centroid
    // is 1/√3 from the origin): CD = 2√2 / 7 · √3 = 2√6 / 7.
    assert!(close(mean_radius(&mesh), 1.0 / 3f64.sqrt()));
    assert!(close(s.cd.unwrap(), 2.0 * 6f64.sqrt() / 7.0));
    // Every: Rf = 0; Rm = 1 − (a + a)/4a = 1/2; HD = 1/4.
    assert!(close(s.rf, 0.0) && close(s.rm, 0.5) && close(s.hd, 0.25));
    // 1 − RI = C(3) / C(4) = 3/6.
    assert!(close(s.ri, 0.5));
    assert_eq!((s.gce, s.lce), (0.0, 0.0));
}

#[test]
fn cut_discrepancy_undefined_without_a_cut() {
    let mesh = square_fan([0.5, 0.5]);
    let one = [7u32; 4];
    let cut = [0, 0, 1, 1];
    assert_eq!(cut_discrepancy(&mesh, &one, &cut), None);
    assert_eq!(cut_discrepancy(&mesh, &cut, &one), None);
    assert_eq!(cut_discrepancy(&mesh, &one, &one), None);
    assert_eq!(score(&mesh, &one, &cut).cd, None);
    // A lone triangle has only boundary edges: Every has no cut either.
    let tri = TriMesh::new(
        vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        vec![[0, 1, 2]],
    );
    let tri = tri.unwrap();
    assert_eq!(cut_discrepancy(&tri, &[0], &[1]), None);
    // Zero area: R is NaN, CD undefined.
    let flat = TriMesh::new(vec![[0.0; 3]; 3], vec![[0, 1, 2], [0, 2, 1]]).unwrap();
    assert!(mean_radius(&flat).is_nan());
    assert_eq!(cut_discrepancy(&flat, &[0, 1], &[1, 0]), None);
}

#[test]
fn non_manifold_edge_is_cut_when_its_faces_differ() {
    // Three triangles on the edge 0–1.
    let mesh = TriMesh::new(
        vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
        ],
        vec![[0, 1, 2], [1, 0, 3], [0, 1, 4]],
    )
    .unwrap();
    let g = cut_discrepancy::EdgeGraph::new(&mesh);
    assert_eq!(cut_vertices(&g, &[5, 5, 5]), Vec::<u32>::new());
    assert_eq!(cut_vertices(&g, &[5, 5, 6]), vec![0, 1]);
    // Both sides cut the same edge: CD = 0.
    assert_eq!(cut_discrepancy(&mesh, &[0, 0, 1], &[2, 3, 3]), Some(0.0));
}

#[test]
fn multi_source_dijkstra_on_a_grid() {
    // 2×2 grid: vertex 4 is the centre, distances to corner 0 along edges.
    let mesh = grid(2);
    let g = cut_discrepancy::EdgeGraph::new(&mesh);
    let d = distances_to(&g, &[0]);
    assert!(close(d[1], 0.5) && close(d[2], 1.0));
    assert!(close(d[4], 0.5 * 2f64.sqrt())); // the cell diagonal 0–4
    assert!(close(d[8], 2f64.sqrt()));
    let d = distances_to(&g, &[0, 8]);
    assert!(close(d[2], 1.0) && close(d[5], 0.5) && close(d[4], 0.5 * 2f64.sqrt()));
}

#[test]
fn consistency_errors_vanish_for_the_trivial_methods() {
    let mesh = grid(3);
    let n = mesh.face_count();
    let human: Vec<u32> = (0..n as u32).map(|f| (f * 7 + 3) % 5).collect();
    let none = vec![0u32; n];
    let every: Vec<u32> = (0..n as u32).collect();
    for s in [&none, &every] {
        for (a, b) in [(s, &human), (&human, s)] {
            let e = consistency_error(a, b);
            assert_eq!((e.gce, e.lce), (0.0, 0.0));
        }
    }
    // While a genuine disagreement is not 0.
    assert!(consistency_error(&human, &every.iter().map(|f| f % 3).collect::<Vec<_>>()).gce > 0.0);
}

#[test]
fn trivial_methods_have_the_expected_extremes() {
    let mesh = grid(3);
    let n = mesh.face_count();
    let human: Vec<u32> = (0..n as u32).map(|f| u32::from(f >= 6)).collect();
    let none = score(&mesh, &vec![0; n], &human);
    assert_eq!((none.cd, none.rm), (None, 0.0));
    // Rf = 1 − (largest human segment's area) = 1 − 12/18 (all faces equal).
    assert!(close(none.rf, 6.0 / 18.0));
    let every = score(&mesh, &(0..n as u32).collect::<Vec<_>>(), &human);
    assert_eq!(every.rf, 0.0);
    // Rm = 1 − 2 faces' area of 18.
    assert!(close(every.rm, 1.0 - 2.0 / 18.0));
    // None against Every: every pair disagrees.
    assert_eq!(
        one_minus_rand_index(&vec![0; n], &(0..n as u32).collect::<Vec<_>>()),
        1.0
    );
}

#[test]
fn rand_index_of_a_large_every_is_exact_and_sparse() {
    // k1 = n = 200 000: a dense k1 × k2 table would be 40 G cells.
    let n = 200_000u32;
    let every: Vec<u32> = (0..n).collect();
    let halves: Vec<u32> = (0..n).map(|f| u32::from(f >= n / 2)).collect();
    // (0 + 2 C(n/2) − 0) / C(n) = (n/2 − 1) / (n − 1).
    let want = (f64::from(n) / 2.0 - 1.0) / (f64::from(n) - 1.0);
    assert!(close(one_minus_rand_index(&every, &halves), want));
    assert!(close(one_minus_rand_index(&halves, &every), want));
}

#[test]
fn empty_and_tiny_inputs() {
    assert_eq!(one_minus_rand_index(&[], &[]), 0.0);
    assert_eq!(one_minus_rand_index(&[3], &[4]), 0.0);
    let e = consistency_error(&[], &[]);
    assert_eq!((e.gce, e.lce), (0.0, 0.0));
    let h = hamming(&[0.0, 0.0], &[0, 1], &[0, 0]);
    assert_eq!((h.rm, h.rf, h.hd), (0.0, 0.0, 0.0));
    let s = score(&TriMesh::default(), &[], &[]);
    assert_eq!((s.cd, s.hd, s.ri, s.gce), (None, 0.0, 0.0, 0.0));
}

#[test]
#[should_panic(expected = "one label per face")]
fn wrong_length_panics() {
    score(&shapes::tetrahedron(), &[0, 0, 0], &[0, 0, 0, 0]);
}

#[test]
fn evaluator_averages_and_reuses_prepared_references() {
    let mesh = square_fan([0.25, 0.5]);
    let humans = vec![vec![0, 0, 0, 1], vec![4, 4, 4, 4], vec![0, 1, 1, 0]];
    let computed = [0, 0, 1, 1];
    let pairs: Vec<Scores> = humans.iter().map(|h| score(&mesh, &computed, h)).collect();
    assert_eq!(pairs[1].cd, None);
    let want = Scores::mean(&pairs);
    // CD: the mean over the two defined pairs only.
    assert!(close(
        want.cd.unwrap(),
        (pairs[0].cd.unwrap() + pairs[2].cd.unwrap()) / 2.0
    ));
    assert!(close(
        want.hd,
        (pairs[0].hd + pairs[1].hd + pairs[2].hd) / 3.0
    ));
    let cached = MeshEvaluator::with_humans(&mesh, &humans).evaluate(&computed, &humans);
    let fresh = MeshEvaluator::new(&mesh).evaluate(&computed, &humans);
    assert_eq!(cached, want);
    assert_eq!(fresh, want);
    // A reference that differs from the prepared one at its position is
    // prepared afresh, not confused with it.
    let other = vec![humans[2].clone(), humans[0].clone()];
    let ev = MeshEvaluator::with_humans(&mesh, &humans);
    assert_eq!(
        ev.evaluate(&computed, &other),
        Scores::mean(&[pairs[2], pairs[0]])
    );
    // No references: NaN, undefined CD.
    let none = ev.evaluate(&computed, &[]);
    assert!(none.cd.is_none() && none.hd.is_nan());
    // Nothing defined anywhere: None.
    assert_eq!(ev.evaluate(&[1; 4], &humans).cd, None);
}

// ---- properties ------------------------------------------------------------

/// A random segmentation of `grid(4)` (32 faces) into at most `k` labels.
fn labels(k: u32) -> impl Strategy<Value = Vec<u32>> {
    proptest::collection::vec(0..k, 32)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn metrics_are_invariant_under_relabelling(
        s1 in labels(5), s2 in labels(7), mult in 1u32..1000, add in any::<u32>()
    ) {
        let mesh = grid(4);
        // An injective map of the labels (mult odd keeps it injective mod 2³²).
        let map = |s: &[u32]| -> Vec<u32> {
            s.iter().map(|&l| l.wrapping_mul(2 * mult + 1).wrapping_add(add)).collect()
        };
        let a = score(&mesh, &s1, &s2);
        let b = score(&mesh, &map(&s1), &map(&s2));
        prop_assert_eq!(a, b);
    }

    #[test]
    fn dense_relabelling_matches_the_sorting_one(
        small in proptest::collection::vec(0u32..50, 0..40),
        big in proptest::collection::vec(any::<u32>(), 0..40),
    ) {
        for s in [&small, &big] {
            let d = Dense::new(s);
            prop_assert_eq!((d.labels, d.k), relabel(s));
        }
    }

    #[test]
    fn metrics_are_symmetric_where_the_spec_says(s1 in labels(4), s2 in labels(6)) {
        let mesh = grid(4);
        let a = score(&mesh, &s1, &s2);
        let b = score(&mesh, &s2, &s1);
        prop_assert!((a.hd - b.hd).abs() < 1e-12);
        prop_assert!((a.rm - b.rf).abs() < 1e-12 && (a.rf - b.rm).abs() < 1e-12);
        prop_assert_eq!(a.ri, b.ri);
        prop_assert!((a.gce - b.gce).abs() < 1e-12 && (a.lce - b.lce).abs() < 1e-12);
        match (a.cd, b.cd) {
            (Some(x), Some(y)) => prop_assert!((x - y).abs() < 1e-12),
            (x, y) => prop_assert_eq!(x, y),
        }
    }

    #[test]
    fn metrics_are_bounded_and_zero_on_identity(s1 in labels(4), s2 in labels(6)) {
        let mesh = grid(4);
        let s = score(&mesh, &s1, &s2);
        for x in [s.hd, s.rm, s.rf, s.ri, s.gce, s.lce] {
            prop_assert!((0.0..=1.0).contains(&x));
        }
        prop_assert!(s.lce <= s.gce + 1e-12);
        prop_assert!(s.cd.is_none_or(|c| c >= 0.0));
        let same = score(&mesh, &s1, &s1);
        prop_assert_eq!((same.hd, same.ri, same.gce, same.lce), (0.0, 0.0, 0.0, 0.0));
        prop_assert!(same.cd.is_none_or(|c| c == 0.0));
    }

}
