//! Partition agreement (NMI, ARI) and the random-Voronoi baseline.

use bfg::{Csr, SplitMix64, NONE};

/// Normalised mutual information `2 I(A;B) / (H(A) + H(B))` (the
/// arithmetic normalisation, scikit-learn's default) of two labellings of
/// the same items; 1 when both have a single cluster. Natural logarithms.
///
/// Cost: O(n log n) (one sort of the label pairs).
///
/// ```
/// let a = [0, 0, 1, 1];
/// assert!((bfg_eval::network_bench::nmi(&a, &[5, 5, 7, 7]) - 1.0).abs() < 1e-12);
/// assert!(bfg_eval::network_bench::nmi(&a, &[0, 1, 0, 1]).abs() < 1e-12);
/// ```
pub fn nmi(a: &[u32], b: &[u32]) -> f64 {
    let (na, nb, cells, n) = table(a, b);
    let h = |c: &[u64]| -> f64 {
        c.iter()
            .filter(|&&x| x > 0)
            .map(|&x| {
                let p = x as f64 / n;
                -p * p.ln()
            })
            .sum()
    };
    let (ha, hb) = (h(&na), h(&nb));
    if ha + hb == 0.0 {
        return 1.0;
    }
    let mut i = 0.0;
    for &(x, y, c) in &cells {
        let p = c as f64 / n;
        i += p * (p * n * n / (na[x as usize] as f64 * nb[y as usize] as f64)).ln();
    }
    (2.0 * i / (ha + hb)).clamp(0.0, 1.0)
}

/// Adjusted Rand index (Hubert & Arabie) of two labellings; 1 for identical
/// partitions, about 0 for independent ones; 1 when both are trivial.
///
/// Cost: O(n log n).
///
/// ```
/// assert!((bfg_eval::network_bench::ari(&[0, 0, 1, 1], &[1, 1, 0, 0]) - 1.0).abs() < 1e-12);
/// ```
pub fn ari(a: &[u32], b: &[u32]) -> f64 {
    let (na, nb, cells, n) = table(a, b);
    let c2 = |x: f64| x * (x - 1.0) / 2.0;
    let sum_ij: f64 = cells.iter().map(|c| c2(c.2 as f64)).sum();
    let sa: f64 = na.iter().map(|&x| c2(x as f64)).sum();
    let sb: f64 = nb.iter().map(|&x| c2(x as f64)).sum();
    let expected = sa * sb / c2(n);
    let max = (sa + sb) / 2.0;
    if max == expected {
        return 1.0;
    }
    (sum_ij - expected) / (max - expected)
}

/// Cluster sizes of both labellings, the non-empty cells `(i, j, n_ij)`, n.
type Table = (Vec<u64>, Vec<u64>, Vec<(u32, u32, u64)>, f64);

/// The contingency table of two labellings.
fn table(a: &[u32], b: &[u32]) -> Table {
    assert_eq!(a.len(), b.len(), "labellings differ in length");
    let dense = |x: &[u32]| {
        let mut s: Vec<u32> = x.to_vec();
        s.sort_unstable();
        s.dedup();
        let d: Vec<u32> = x
            .iter()
            .map(|v| s.binary_search(v).unwrap() as u32)
            .collect();
        (d, s.len())
    };
    let (da, ka) = dense(a);
    let (db, kb) = dense(b);
    let mut na = vec![0u64; ka];
    let mut nb = vec![0u64; kb];
    let mut keys: Vec<u64> = Vec::with_capacity(a.len());
    for i in 0..a.len() {
        na[da[i] as usize] += 1;
        nb[db[i] as usize] += 1;
        keys.push(((da[i] as u64) << 32) | db[i] as u64);
    }
    keys.sort_unstable();
    let mut cells: Vec<(u32, u32, u64)> = Vec::new();
    for k in keys {
        let (x, y) = ((k >> 32) as u32, k as u32);
        match cells.last_mut() {
            Some(c) if c.0 == x && c.1 == y => c.2 += 1,
            _ => cells.push((x, y, 1)),
        }
    }
    (na, nb, cells, a.len() as f64)
}

/// Random Voronoi cells: `k` distinct centres drawn uniformly (SplitMix64
/// with `seed`, a partial Fisher–Yates shuffle), every vertex labelled with
/// the centre a multi-source BFS reaches it from (ties to the centre drawn
/// first); each connected component without a centre is one more cell.
/// The structureless baseline of docs/networks.md#baseline.
///
/// Cost: O(V + E).
///
/// ```
/// let g = bfg::Csr::from_edges(4, [(0, 1), (1, 2), (2, 3)]).unwrap();
/// let cells = bfg_eval::network_bench::voronoi(&g, 2, 7);
/// assert_eq!(cells.iter().max(), Some(&1));
/// ```
pub fn voronoi(g: &Csr, k: usize, seed: u64) -> Vec<u32> {
    let n = g.vertex_count();
    let k = k.min(n);
    let mut rng = SplitMix64::new(seed);
    let mut perm: Vec<u32> = (0..n as u32).collect();
    for i in 0..k {
        let j = i + (rng.next_u64() % (n - i) as u64) as usize;
        perm.swap(i, j);
    }
    let mut label = vec![NONE; n];
    let mut queue: Vec<u32> = Vec::with_capacity(n);
    for (c, &v) in perm[..k].iter().enumerate() {
        label[v as usize] = c as u32;
        queue.push(v);
    }
    let mut next = k as u32;
    let mut head = 0;
    let mut start = 0usize;
    loop {
        while head < queue.len() {
            let u = queue[head] as usize;
            head += 1;
            for &w in g.neighbors_slice(u) {
                if label[w as usize] == NONE {
                    label[w as usize] = label[u];
                    queue.push(w);
                }
            }
        }
        while start < n && label[start] != NONE {
            start += 1;
        }
        if start == n {
            break;
        }
        label[start] = next;
        next += 1;
        queue.push(start as u32);
    }
    label
}
