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
            .find(|&v| v != prev && !(cur == start && Some(v) == end) && !(v == start));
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
