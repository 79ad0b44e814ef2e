//! Feature points of a skeleton and their Eq. 7.4 distances
//! (docs/alignment.md#features).

use bfg::vec3::{dist, dist2};
use bfg::{FrontKind, Skeleton};

use super::types::{Feature, FeatureKind, SkeletonShape};

/// The features of one skeleton and their pairwise distances.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct FeatureSet {
    pub features: Vec<Feature>,
    /// Eq. 7.4, row-major `n × n`.
    pub dist: Vec<f64>,
    pub shape: SkeletonShape,
}

/// The features of the skeleton component that holds the most mesh
/// vertices (`weights[node]` = vertices of the node's front; ties: the
/// component with the smallest node). `centroid` is the surface centroid,
/// used to pick the ends of a cycle.
pub(crate) fn feature_set(sk: &Skeleton, weights: &[usize], centroid: [f64; 3]) -> FeatureSet {
    let comp = main_component(sk, weights);
    let kinds = sk.kinds();
    let pos = sk.positions();
    let caps: Vec<u32> = comp
        .iter()
        .copied()
        .filter(|&v| kinds[v as usize] == FrontKind::Cap)
        .collect();
    let junctions = comp
        .iter()
        .any(|&v| kinds[v as usize] == FrontKind::Junction);
    let empty = FeatureSet {
        features: Vec::new(),
        dist: Vec::new(),
        shape: SkeletonShape::Single,
    };
    if junctions {
        let features: Vec<Feature> = comp
            .iter()
            .filter_map(|&v| {
                let kind = match kinds[v as usize] {
                    FrontKind::Cap => FeatureKind::Cap,
                    FrontKind::Junction => FeatureKind::Junction,
                    _ => return None,
                };
                Some(Feature {
                    node: v,
                    kind,
                    position: pos[v as usize],
                })
            })
            .collect();
        let gd: Vec<Vec<f64>> = features
            .iter()
            .map(|a| {
                let d = sk.distances_from(a.node as usize);
                features.iter().map(|b| d[b.node as usize]).collect()
            })
            .collect();
        return FeatureSet {
            dist: eq_7_4(&features, &gd),
            features,
            shape: SkeletonShape::Branched,
        };
    }
    // No junction: a path between two caps, a cycle of pipes, or one node.
    let (walk, shape) = if caps.len() == 2 {
        (walk_path(sk, caps[0], None), SkeletonShape::Path)
    } else if caps.is_empty()
        && comp.len() >= 3
        && comp.iter().all(|&v| kinds[v as usize] == FrontKind::Pipe)
    {
        // The node farthest from the centroid (ties: smallest id) and its
        // farther neighbour (ties: smallest id) become the ends.
        let mut a = comp[0];
        for &v in &comp {
            if dist2(pos[v as usize], centroid) > dist2(pos[a as usize], centroid) {
                a = v;
            }
        }
        let nb = sk.neighbors(a as usize);
        let mut b = nb[0];
        for &v in nb {
            if dist2(pos[v as usize], centroid) > dist2(pos[b as usize], centroid) {
                b = v;
            }
        }
        let (start, end) = (a.min(b), a.max(b));
        (walk_path(sk, start, Some(end)), SkeletonShape::Cycle)
    } else {
        return empty;
    };
    if walk.len() < 2 {
        return empty;
    }
    // Walked from the end with the smaller id; the middle pipe at ⌊len/2⌋.
    let (first, last) = (walk[0], walk[walk.len() - 1]);
    let mid = walk.len() / 2;
    let mut picks = vec![
        (first, FeatureKind::Cap, 0usize),
        (last, FeatureKind::Cap, walk.len() - 1),
    ];
    if mid != 0 && mid != walk.len() - 1 {
        picks.push((walk[mid], FeatureKind::Pipe, mid));
    }
    picks.sort_by_key(|&(v, _, _)| v);
    // Geodesics along the walk (a cycle is cut between its two ends).
    let mut along = vec![0.0; walk.len()];
    for i in 1..walk.len() {
        along[i] = along[i - 1] + dist(pos[walk[i - 1] as usize], pos[walk[i] as usize]);
    }
    let features: Vec<Feature> = picks
        .iter()
        .map(|&(v, kind, _)| Feature {
            node: v,
            kind,
            position: pos[v as usize],
        })
        .collect();
    let gd: Vec<Vec<f64>> = picks
        .iter()
        .map(|&(_, _, i)| {
            picks
                .iter()
                .map(|&(_, _, j)| (along[i] - along[j]).abs())
                .collect()
        })
        .collect();
    FeatureSet {
        dist: eq_7_4(&features, &gd),
        features,
        shape,
    }
}

/// Eq. 7.4: `dist(i, j) = ‖p_i − p_j‖ + gd(i, j) + |agd(i) − agd(j)|`, with
/// `agd(i)` the mean of `gd(i, ·)` over the other features (0 for a single
/// feature). Row-major `n × n`, zero diagonal.
pub(crate) fn eq_7_4(features: &[Feature], gd: &[Vec<f64>]) -> Vec<f64> {
    let n = features.len();
    let agd: Vec<f64> = (0..n)
        .map(|i| {
            if n < 2 {
                0.0
            } else {
                (0..n).filter(|&j| j != i).map(|j| gd[i][j]).sum::<f64>() / (n - 1) as f64
            }
        })
        .collect();
    let mut d = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            if i != j {
                d[i * n + j] = dist(features[i].position, features[j].position)
                    + gd[i][j]
                    + (agd[i] - agd[j]).abs();
            }
        }
    }
    d
}

/// Nodes of the component with the largest total weight, ascending.
fn main_component(sk: &Skeleton, weights: &[usize]) -> Vec<u32> {
    let n = sk.node_count();
    let mut comp = vec![u32::MAX; n];
    let mut best: (usize, Vec<u32>) = (0, Vec::new());
    for s in 0..n {
        if comp[s] != u32::MAX {
            continue;
        }
        let mut nodes = vec![s as u32];
        comp[s] = s as u32;
        let mut i = 0;
        while i < nodes.len() {
            let x = nodes[i] as usize;
            i += 1;
            for &y in sk.neighbors(x) {
                if comp[y as usize] == u32::MAX {
                    comp[y as usize] = s as u32;
                    nodes.push(y);
                }
            }
        }
        let w: usize = nodes
            .iter()
            .map(|&v| weights.get(v as usize).copied().unwrap_or(0))
            .sum();
        if best.1.is_empty() || w > best.0 {
            nodes.sort_unstable();
            best = (w, nodes);
        }
    }
    best.1
}

/// The nodes from `start` along a chain of degree ≤ 2 nodes: to the other
/// end of a path, or, on a cycle, around the long way to `end` (the edge
/// `start`–`end` is not taken). The first step goes to the smallest
/// admissible neighbour.
fn walk_path(sk: &Skeleton, start: u32, end: Option<u32>) -> Vec<u32> {
    let mut walk = vec![start];
    let mut prev = u32::MAX;
    let mut cur = start;
    loop {
        let next = sk
            .neighbors(cur as usize)
            .iter()
            .copied()
            .find(|&v| v != prev && !(cur == start && Some(v) == end) && v != start);
        match next {
            Some(v) if walk.len() <= sk.node_count() => {
                walk.push(v);
                if Some(v) == end {
                    break;
                }
                prev = cur;
                cur = v;
            }
            _ => break,
        }
    }
    walk
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(node: u32, position: [f64; 3]) -> Feature {
        Feature {
            node,
            kind: FeatureKind::Cap,
            position,
        }
    }

    #[test]
    fn eq_7_4_by_hand() {
        // Three features on a line at x = 0, 3, 4 with geodesics 3, 1, 4 + 1.
        let fs = [f(0, [0.0; 3]), f(1, [3.0, 0.0, 0.0]), f(2, [4.0, 0.0, 0.0])];
        let gd = vec![
            vec![0.0, 3.0, 5.0],
            vec![3.0, 0.0, 2.0],
            vec![5.0, 2.0, 0.0],
        ];
        // agd = (4, 2.5, 3.5).
        let d = eq_7_4(&fs, &gd);
        assert_eq!(d[1], 3.0 + 3.0 + 1.5);
        assert_eq!(d[2], 4.0 + 5.0 + 0.5);
        assert_eq!(d[5], 1.0 + 2.0 + 1.0);
        assert_eq!(d[3], d[1]);
        assert_eq!(d[0], 0.0);
    }
}

#[cfg(test)]
mod shape_tests {
    use super::*;
    use bfg::{Bfg, Csr, SkeletonOptions};

    fn skeleton(n: usize, edges: &[(usize, usize)], pos: &[[f64; 3]]) -> Skeleton {
        let g = Csr::from_edges(n, edges.iter().copied()).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap();
        let opts = SkeletonOptions {
            iterations: 0,
            ..Default::default()
        };
        Skeleton::new(&b, pos, &opts)
    }

    #[test]
    fn a_path_gets_its_middle_pipe() {
        // 0-1-2-3-4 on the x axis, seeded at 0: caps 0 and 4, pipe 2 in the middle.
        let pos: Vec<[f64; 3]> = (0..5).map(|i| [i as f64, 0.0, 0.0]).collect();
        let sk = skeleton(5, &[(0, 1), (1, 2), (2, 3), (3, 4)], &pos);
        let fs = feature_set(&sk, &[1; 5], [2.0, 0.0, 0.0]);
        assert_eq!(fs.shape, SkeletonShape::Path);
        let got: Vec<(u32, FeatureKind)> = fs.features.iter().map(|f| (f.node, f.kind)).collect();
        assert_eq!(
            got,
            vec![
                (0, FeatureKind::Cap),
                (2, FeatureKind::Pipe),
                (4, FeatureKind::Cap)
            ]
        );
        // gd(0, 4) = 4, gd(0, 2) = 2, gd(2, 4) = 2; agd = (3, 2, 3).
        // dist(0, 4) = 4 + 4 + 0; dist(0, 2) = 2 + 2 + 1.
        assert_eq!(fs.dist[2], 8.0);
        assert_eq!(fs.dist[1], 5.0);
    }

    #[test]
    fn a_cycle_is_cut_at_its_farthest_node() {
        // A ring of 6 seeded at 0 gives 6 pipe fronts: {0}, {1}, {5}, {2}, {4}, {3}.
        let pos = [
            [1.0, 0.0, 0.0],
            [0.5, 0.8, 0.0],
            [-0.5, 0.8, 0.0],
            [-3.0, 0.0, 0.0], // vertex 3 = front 5, farthest from the centroid
            [-0.5, -0.8, 0.0],
            [0.5, -0.9, 0.0], // vertex 5 = front 2
        ];
        let sk = skeleton(6, &[(0, 1), (1, 2), (2, 3), (3, 4), (4, 5), (5, 0)], &pos);
        assert!(sk.kinds().iter().all(|&k| k == FrontKind::Pipe));
        let fs = feature_set(&sk, &[1; 6], [0.0; 3]);
        assert_eq!(fs.shape, SkeletonShape::Cycle);
        // Front 5 (vertex 3) is the farthest; of its neighbours, fronts 3
        // (vertex 2, at 0.943) and 4 (vertex 4, at 0.943): a tie, to front 3.
        // The ends are 3 and 5; the walk from 3 goes the long way round:
        // 3, 1, 0, 2, 4, 5; its middle (index 3) is front 2.
        let got: Vec<(u32, FeatureKind)> = fs.features.iter().map(|f| (f.node, f.kind)).collect();
        assert_eq!(
            got,
            vec![
                (2, FeatureKind::Pipe),
                (3, FeatureKind::Cap),
                (5, FeatureKind::Cap)
            ]
        );
    }

    #[test]
    fn a_single_node_has_no_features() {
        let sk = skeleton(1, &[], &[[0.0; 3]]);
        let fs = feature_set(&sk, &[1], [0.0; 3]);
        assert_eq!(fs.shape, SkeletonShape::Single);
        assert!(fs.features.is_empty());
    }
}
