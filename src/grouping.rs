//! Grouping by owner: the counting sort that turns "which group holds each
//! element" into CSR lists, shared by the BFG's fronts and the connected
//! components.

use crate::graph::NONE;

/// Vertices grouped by `owner` (ascending ids within a group); entries equal
/// to [`NONE`] are skipped. Returns CSR offsets and the flat list.
///
/// Cost: O(n + groups), two passes; no sorting.
///
/// # Panics
/// When an owner is neither `NONE` nor below `groups`.
pub(crate) fn group_by_owner(owner: &[u32], groups: usize) -> (Vec<usize>, Vec<u32>) {
    let mut offsets = vec![0usize; groups + 1];
    for &o in owner {
        if o != NONE {
            offsets[o as usize + 1] += 1;
        }
    }
    for i in 0..groups {
        offsets[i + 1] += offsets[i];
    }
    let mut cursor = offsets.clone();
    let mut list = vec![0u32; offsets[groups]];
    for (v, &o) in owner.iter().enumerate() {
        if o != NONE {
            list[cursor[o as usize]] = v as u32;
            cursor[o as usize] += 1;
        }
    }
    (offsets, list)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_in_ascending_order() {
        let (offsets, list) = group_by_owner(&[2, NONE, 0, 2, 0], 3);
        assert_eq!(offsets, vec![0, 2, 2, 4]);
        assert_eq!(list, vec![2, 4, 0, 3]);
    }
}
