//! The literal BFG segmentation (the dissertation's Section 4.2): adjacent
//! non-junction fronts merge into one segment, every junction is a segment
//! of its own.

use super::types::{PartKind, Segmentation};
use crate::bfg::{Bfg, FrontKind};
use crate::graph::NONE;

/// The literal parts of the (distilled) BFG `bfg`: segments numbered `0..k`
/// by their smallest front id, each graph vertex labelled with the segment
/// of the front holding it (core or absorbed), unreached vertices [`NONE`].
/// Reads only the BFG. O(F + E_bfg + V).
pub(super) fn literal(bfg: &Bfg) -> Segmentation {
    let f = bfg.front_count();
    let mut seg = vec![NONE; f];
    let mut kinds = Vec::new();
    let mut stack: Vec<u32> = Vec::new();
    for s in 0..f {
        if seg[s] != NONE {
            continue;
        }
        let id = kinds.len() as u32;
        seg[s] = id;
        if bfg.kind(s) == FrontKind::Junction {
            kinds.push(PartKind::Junction);
            continue;
        }
        let mut has_cap = false;
        stack.push(s as u32);
        while let Some(x) = stack.pop() {
            has_cap |= bfg.kind(x as usize) == FrontKind::Cap;
            for &y in bfg.front_neighbors(x as usize) {
                let y = y as usize;
                if seg[y] == NONE && bfg.kind(y) != FrontKind::Junction {
                    seg[y] = id;
                    stack.push(y as u32);
                }
            }
        }
        kinds.push(if has_cap {
            PartKind::Tip
        } else {
            PartKind::Body
        });
    }
    let labels: Vec<u32> = bfg
        .owners()
        .iter()
        .map(|&o| if o == NONE { NONE } else { seg[o as usize] })
        .collect();
    Segmentation {
        labels,
        kinds,
        front_segment: seg,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::Csr;

    #[test]
    fn junction_free_component_is_one_body_or_tip() {
        // A cycle seeded at 0: all pipes, one body segment.
        let g = Csr::from_edges(6, (0..6).map(|i| (i, (i + 1) % 6))).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap();
        let s = literal(&b);
        assert_eq!(s.kinds, vec![PartKind::Body]);
        assert!(s.labels.iter().all(|&l| l == 0));
        // A path: one tip segment.
        let g = Csr::from_edges(3, [(0, 1), (1, 2)]).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap();
        let s = literal(&b);
        assert_eq!(s.kinds, vec![PartKind::Tip]);
    }

    #[test]
    fn unreached_vertices_have_no_label() {
        let g = Csr::from_edges(3, [(0, 1)]).unwrap();
        let b = Bfg::new(&g, &[0]).unwrap();
        let s = literal(&b);
        assert_eq!(s.labels, vec![0, 0, NONE]);
    }
}
