//! Persistence of maxima (docs/segmentation.md#resolution-stable-seeding):
//! the elder-rule sweep behind [`crate::CapRule::Persistence`] and
//! [`crate::CapRule::Geodesic`] (the Dijkstra distance the latter sweeps is
//! `dijkstra.rs`'s).
//!
//! The sweep visits elements in decreasing value (ties: smallest id first)
//! and joins each to its already visited neighbours with a union–find. An
//! element with no visited neighbour is a local maximum and starts a
//! component; when an element joins two or more components, all but the
//! oldest (highest maximum, ties: earliest in the order) die there, and a
//! dead component's maximum gets the persistence `value(maximum) −
//! value(element)`. The oldest maximum of each connected set never dies:
//! its persistence is `+∞`. This is 0-dimensional persistence of the
//! superlevel sets (the merge tree's branch lengths).

use crate::union_find::UnionFind;

/// Persistence of every element: `+∞` for the oldest maximum of each
/// connected set, `value(max) − value(death)` for the other maxima,
/// `−∞` for elements that are not maxima. `neighbors(x, out)` pushes the
/// neighbours of `x` into `out` (cleared before each call).
///
/// Cost: O(n log n) for the order (a sort of `n` 16-byte integer keys)
/// plus O((n + m) α(n)) for the sweep; one scratch `Vec` for the
/// neighbours, no per-element allocation.
pub(crate) fn maxima_persistence(
    value: &[f64],
    mut neighbors: impl FnMut(usize, &mut Vec<u32>),
) -> Vec<f64> {
    let n = value.len();
    let order = descending_order(value);
    let mut rank = vec![0u32; n];
    for (r, &x) in order.iter().enumerate() {
        rank[x as usize] = r as u32;
    }
    let mut pers = vec![f64::NEG_INFINITY; n];
    // The maximum of each component, stored at its root.
    let mut peak = vec![u32::MAX; n];
    let mut uf = UnionFind::new(n);
    let mut nb: Vec<u32> = Vec::new();
    let mut roots: Vec<u32> = Vec::new();
    for &x in &order {
        let x = x as usize;
        nb.clear();
        neighbors(x, &mut nb);
        roots.clear();
        for &y in &nb {
            if rank[y as usize] < rank[x] {
                roots.push(uf.find(y as usize) as u32);
            }
        }
        if roots.is_empty() {
            pers[x] = f64::INFINITY;
            peak[x] = x as u32;
            continue;
        }
        roots.sort_unstable();
        roots.dedup();
        // The oldest component: its maximum comes first in the order.
        let oldest = *roots
            .iter()
            .min_by_key(|&&r| rank[peak[r as usize] as usize])
            .expect("non-empty");
        let keep = peak[oldest as usize];
        for &r in &roots {
            let p = peak[r as usize];
            if p != keep {
                pers[p as usize] = value[p as usize] - value[x];
            }
            uf.union(r as usize, oldest as usize);
        }
        uf.union(x, oldest as usize);
        let root = uf.find(x);
        peak[root] = keep;
    }
    pers
}

/// The ids `0..n` by decreasing value ([`f64::total_cmp`]), ties by
/// the smaller id: one integer key per element, `!total(value) · 2³² + id`,
/// so the sort compares plain integers instead of looking both values up.
/// O(n log n), one `Vec` of 16-byte keys.
fn descending_order(value: &[f64]) -> Vec<u32> {
    let mut keyed: Vec<u128> = value
        .iter()
        .enumerate()
        .map(|(i, &x)| ((!total_order_key(x) as u128) << 32) | i as u128)
        .collect();
    keyed.sort_unstable();
    keyed.iter().map(|&k| k as u32).collect()
}

/// A `u64` that orders like [`f64::total_cmp`]: the same bit flip
/// `total_cmp` makes (negative numbers' magnitude bits inverted), then the
/// sign bit flipped so that the signed order becomes the unsigned one.
fn total_order_key(x: f64) -> u64 {
    let b = x.to_bits() as i64;
    ((b ^ ((((b >> 63) as u64) >> 1) as i64)) as u64) ^ (1 << 63)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn descending_order_is_the_comparator_sort(
            value in proptest::collection::vec(
                prop_oneof![
                    (0u8..6).prop_map(f64::from),
                    any::<f64>(),
                    Just(f64::INFINITY),
                    Just(f64::NEG_INFINITY),
                    Just(-0.0),
                ],
                0..60,
            )
        ) {
            let mut want: Vec<u32> = (0..value.len() as u32).collect();
            want.sort_unstable_by(|&a, &b| {
                value[b as usize].total_cmp(&value[a as usize]).then(a.cmp(&b))
            });
            prop_assert_eq!(descending_order(&value), want);
        }
    }

    #[test]
    fn path_valley_has_one_dying_maximum() {
        // Values along a path 0-1-2-3-4: 5 1 3 0 4. Maxima 0 (5), 2 (3), 4 (4).
        // Sweep: 0, 4, 2, 1 (joins 0 and 2: 2 dies at 1, persistence 2),
        // 3 (joins {0,1,2} and 4: 4 dies at 0, persistence 4).
        let v = [5.0, 1.0, 3.0, 0.0, 4.0];
        let p = maxima_persistence(&v, |x, out| {
            if x > 0 {
                out.push(x as u32 - 1);
            }
            if x < 4 {
                out.push(x as u32 + 1);
            }
        });
        assert_eq!(p[0], f64::INFINITY);
        assert_eq!(p[2], 2.0);
        assert_eq!(p[4], 4.0);
        assert_eq!(p[1], f64::NEG_INFINITY);
        assert_eq!(p[3], f64::NEG_INFINITY);
    }

    #[test]
    fn equal_maxima_smallest_id_is_oldest() {
        // 3 1 3 on a path: both ends tie; vertex 0 is older, 2 dies (2).
        let v = [3.0, 1.0, 3.0];
        let p = maxima_persistence(&v, |x, out| {
            if x > 0 {
                out.push(x as u32 - 1);
            }
            if x < 2 {
                out.push(x as u32 + 1);
            }
        });
        assert_eq!((p[0], p[2]), (f64::INFINITY, 2.0));
    }

    #[test]
    fn total_order_key_orders_like_total_cmp() {
        let xs = [
            f64::NEG_INFINITY,
            -1e300,
            -1.0,
            -f64::MIN_POSITIVE,
            -0.0,
            0.0,
            f64::MIN_POSITIVE,
            0.5,
            1.0,
            1e300,
            f64::INFINITY,
            f64::NAN,
            -f64::NAN,
        ];
        for &a in &xs {
            for &b in &xs {
                assert_eq!(
                    total_order_key(a).cmp(&total_order_key(b)),
                    a.total_cmp(&b),
                    "{a} vs {b}"
                );
            }
        }
    }
}
