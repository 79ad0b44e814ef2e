//! [`detailed_figure`]: the articulated figure with hands, feet and a head
//! that end in small appendages (fingers, toes, ears and a nose), the kind
//! of detail a body scan has and the Princeton benchmark's smooth humans
//! rarely show (issue 13, docs/segmentation.md#limb-units).

use super::figures::{onto_ellipsoids, push_block};
use super::quad::voxel_surface;
use super::subdivision::subdivision_surface;
use crate::TriMesh;

/// An articulated figure standing along +z, like [`figure`](super::figure)
/// but with detail at the ends of its limbs: each hand is a flat block with
/// three fingers, each foot a block with three toes pointing forward (+y),
/// and the head has two ears and a nose. Genus 0, one component. Modelled
/// on a lattice of 0.2 units: the torso is an ellipsoid about 2 × 1.2 × 2.8
/// units centred on the origin, the arms (0.4 × 0.4 thick before
/// smoothing) reach with their fingers to about x = ±5.2, the soles to
/// z ≈ −6.2, the head to z ≈ 3.6 (smoothing shrinks the ends a little). The fingers and toes are one lattice cell
/// thick (0.2 × 0.4 and 0.2 × 0.2 before smoothing), the ears and the nose
/// one cell, so on a BFG from the torso each is a cap and each hand, foot
/// and the head is a junction: every limb is then a chain *between two
/// junctions*.
///
/// `size` is the vertex budget as in [`figure`](super::figure): the vertex
/// count is about `size` and never below the smoothed base shape's
/// (8 050). Cost O(size) time and memory.
///
/// # Panics
/// As [`figure`](super::figure), when vertex or face ids overflow `u32`.
///
/// ```
/// use bfg_mesh::{report::report, shapes::detailed_figure};
/// let m = detailed_figure(20_000);
/// let r = report(&m);
/// assert!(r.is_closed_manifold());
/// assert_eq!(r.genus, vec![Some(0)]);
/// ```
pub fn detailed_figure(size: usize) -> TriMesh {
    let mut cells = Vec::new();
    let mut block = |lo: [i32; 3], hi: [i32; 3]| push_block(&mut cells, lo, hi);
    block([0, 0, 0], [10, 6, 14]); // torso
    block([4, 2, 14], [6, 4, 19]); // neck
    block([2, 0, 19], [8, 6, 25]); // head
    block([0, 2, 21], [2, 3, 22]); // right ear
    block([8, 2, 21], [10, 3, 22]); // left ear
    block([4, 6, 21], [6, 8, 22]); // nose
    block([-14, 2, 10], [0, 4, 12]); // right arm (−x)
    block([10, 2, 10], [24, 4, 12]); // left arm (+x)
    block([-17, 2, 8], [-14, 4, 14]); // right hand
    block([24, 2, 8], [27, 4, 14]); // left hand
    for z in [8, 10, 12] {
        block([-21, 2, z], [-17, 4, z + 1]); // right fingers
        block([27, 2, z], [31, 4, z + 1]); // left fingers
    }
    block([1, 2, -20], [3, 4, 0]); // right leg
    block([7, 2, -20], [9, 4, 0]); // left leg
    block([-1, 0, -24], [4, 6, -20]); // right foot
    block([6, 0, -24], [11, 6, -20]); // left foot
    for x in [-1, 1, 3, 6, 8, 10] {
        block([x, 6, -24], [x + 1, 9, -23]); // toes
    }
    let mut coarse = voxel_surface(&cells);
    coarse.transform(|p| {
        // Round the torso and the head (their boxes' vertices, including
        // the rings where limbs attach, go to the inscribed ellipsoid).
        onto_ellipsoids(
            p,
            &[
                ([0.0, 0.0, 0.0], [10.0, 6.0, 14.0]),
                ([2.0, 0.0, 19.0], [8.0, 6.0, 25.0]),
            ],
        )
        .unwrap_or(p)
    });
    coarse.transform(|p| [0.2 * (p[0] - 5.0), 0.2 * (p[1] - 3.0), 0.2 * (p[2] - 7.0)]);
    subdivision_surface(coarse, size)
}

#[cfg(test)]
mod tests {
    use super::super::checks::check;
    use super::*;

    #[test]
    fn detailed_figure_is_a_closed_sphere() {
        let m = detailed_figure(20_000);
        check(&m, 0);
        let v = m.vertex_count() as f64;
        assert!((v / 20_000.0 - 1.0).abs() < 0.1, "{v}");
        let (lo, hi) = m.bounding_box().unwrap();
        // The fingers reach 5.2 before smoothing, a little less after.
        assert!(lo[0] < -5.0 && hi[0] > 5.0, "{lo:?} {hi:?}");
        assert_eq!(detailed_figure(9_000), detailed_figure(9_000));
        // The smoothed base shape: the least it gives.
        let base = detailed_figure(0);
        assert_eq!(base.vertex_count(), 8_050);
        check(&base, 0);
    }
}
