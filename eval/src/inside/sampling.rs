//! Sampling of skeleton edges for the inside test (docs/benchmark.md#inside-samples).

use bfg::vec3::{lerp, norm, sub};

/// Evenly spaced samples of the segment from `a` to `b`, both ends included,
/// at most `step` apart: with `L = |b − a|` and `m = ⌈L / step⌉`, the
/// `m + 1` points `a + (i/m)(b − a)` for `i = 0, …, m` (the last is `b`
/// exactly). When `L` is an exact multiple of `step` they are exactly `step`
/// apart; otherwise slightly closer, and there are as many as sampling "every
/// `step` from `a`, plus `b`" would give. A zero-length segment (or one with
/// a non-finite coordinate) yields only `a`.
///
/// The benchmark (docs/benchmark.md#inside-samples) samples every skeleton edge with `step` = 1/128 of the mesh's
/// bounding-box diagonal; the nodes are included, so a node shared by several
/// edges is produced once per edge.
///
/// Lazy: O(1) memory whatever the count.
///
/// # Panics
/// If `step` is not a positive finite number.
///
/// ```
/// let pts: Vec<_> = bfg_eval::inside::sample_segment([0.0; 3], [1.0, 0.0, 0.0], 0.4).collect();
/// assert_eq!(pts, vec![[0.0, 0.0, 0.0], [1.0 / 3.0, 0.0, 0.0], [2.0 / 3.0, 0.0, 0.0], [1.0, 0.0, 0.0]]);
/// ```
pub fn sample_segment(
    a: [f64; 3],
    b: [f64; 3],
    step: f64,
) -> impl ExactSizeIterator<Item = [f64; 3]> {
    assert!(
        step.is_finite() && step > 0.0,
        "sample_segment: step must be positive and finite, got {step}"
    );
    let len = norm(sub(b, a));
    let m = if len.is_finite() && len > 0.0 {
        // `as` saturates; keep room for the `+ 1`.
        ((len / step).ceil() as usize).clamp(1, usize::MAX - 1)
    } else {
        0
    };
    (0..m + 1).map(move |i| {
        if i == m {
            if m == 0 {
                a
            } else {
                b
            }
        } else {
            // `a + t (b − a)`, coordinate by coordinate.
            lerp(a, b, i as f64 / m as f64)
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn sample_segment_spacing_and_ends() {
        let a = [1.0, 2.0, 3.0];
        // Length 1, step 0.25: an exact multiple, 5 points 0.25 apart.
        let pts: Vec<_> = sample_segment(a, [1.0, 2.0, 4.0], 0.25).collect();
        assert_eq!(
            pts,
            vec![
                [1.0, 2.0, 3.0],
                [1.0, 2.0, 3.25],
                [1.0, 2.0, 3.5],
                [1.0, 2.0, 3.75],
                [1.0, 2.0, 4.0]
            ]
        );
        // Length 1, step 0.3: ⌈3.33⌉ = 4 segments, 5 points 0.25 apart.
        assert_eq!(sample_segment(a, [2.0, 2.0, 3.0], 0.3).len(), 5);
        // Shorter than a step: just the two ends.
        let pts: Vec<_> = sample_segment(a, [1.0, 2.1, 3.0], 1.0).collect();
        assert_eq!(pts, vec![a, [1.0, 2.1, 3.0]]);
        // A point: itself, once.
        assert_eq!(sample_segment(a, a, 0.1).collect::<Vec<_>>(), vec![a]);
    }

    #[test]
    #[should_panic(expected = "step must be positive")]
    fn sample_segment_rejects_a_zero_step() {
        let _ = sample_segment([0.0; 3], [1.0; 3], 0.0);
    }

    proptest! {
    #[test]
    fn samples_are_evenly_spaced(
        a in proptest::array::uniform3(-10.0f64..10.0),
        b in proptest::array::uniform3(-10.0f64..10.0),
        step in 0.05f64..5.0,
    ) {
        let pts: Vec<_> = sample_segment(a, b, step).collect();
        prop_assert_eq!(pts[0], a);
        prop_assert_eq!(*pts.last().unwrap(), b);
        let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
        prop_assert_eq!(pts.len(), (len / step).ceil().max(1.0) as usize + 1);
        for w in pts.windows(2) {
            let d = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)
                + (w[1][2] - w[0][2]).powi(2)).sqrt();
            prop_assert!(d <= step * (1.0 + 1e-9));
        }
    }
    }
}
