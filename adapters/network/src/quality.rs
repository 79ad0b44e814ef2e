//! Modularity, the quality measure every summary reports.

use bfg::{Csr, NONE};

/// Newman's modularity `Q = Σ_c [ L_c / m − (D_c / 2m)² ]` of the partition
/// `labels` of the simple undirected graph `g` (`m` edges, `L_c` edges
/// inside cluster `c`, `D_c` the sum of its degrees). Unweighted, as
/// networkx's `modularity` on the simple graph. Vertices labelled
/// [`NONE`] belong to no cluster (their edges count in `m` only). A graph
/// without edges has `Q = 0`.
///
/// Cost: O(V + E + k) time for `k` clusters, O(k) scratch.
///
/// # Panics
/// When `labels.len() != g.vertex_count()`.
///
/// ```
/// use bfg::Csr;
/// // Two triangles joined by one edge, split at it: Q = 2·(3/7 − (7/14)²) = 5/14.
/// let g = Csr::from_edges(6, [(0, 1), (1, 2), (2, 0), (3, 4), (4, 5), (5, 3), (2, 3)]).unwrap();
/// let q = bfg_network::modularity(&g, &[0, 0, 0, 1, 1, 1]);
/// assert!((q - 5.0 / 14.0).abs() < 1e-12);
/// ```
pub fn modularity(g: &Csr, labels: &[u32]) -> f64 {
    assert_eq!(
        labels.len(),
        g.vertex_count(),
        "modularity: one label per vertex"
    );
    let m = g.edge_count() as f64;
    if m == 0.0 {
        return 0.0;
    }
    let k = labels
        .iter()
        .filter(|&&l| l != NONE)
        .map(|&l| l as usize + 1)
        .max()
        .unwrap_or(0);
    let mut inside = vec![0u64; k];
    let mut degree = vec![0u64; k];
    for v in 0..g.vertex_count() {
        let l = labels[v];
        if l == NONE {
            continue;
        }
        degree[l as usize] += g.degree(v) as u64;
        for &w in g.neighbors_slice(v) {
            if labels[w as usize] == l {
                inside[l as usize] += 1; // each inside edge twice
            }
        }
    }
    (0..k)
        .map(|c| inside[c] as f64 / (2.0 * m) - (degree[c] as f64 / (2.0 * m)).powi(2))
        .sum()
}
