//! Built-in example meshes: closed, manifold, consistently (outward) wound
//! triangle meshes, all deterministic.
//!
//! - [`tetrahedron`] and [`icosphere`]: spheres (genus 0).
//! - [`torus`] (genus 1) and [`double_torus`] (genus 2).
//! - [`figure`]: an articulated figure — torso, head, two arms, two legs —
//!   and [`star`]: a flat star with any number of arms; both genus 0, made
//!   for segmentation and skeleton tests and benchmarks; [`detailed_figure`]:
//!   the figure with fingers, toes, ears and a nose (`detailed.rs`).
//!
//! The organic shapes ([`figure`], [`star`], [`double_torus`]) are modelled
//! as a coarse closed quad mesh (a union of unit cubes, or a thickened planar
//! star), smoothed by Catmull–Clark subdivision (at most three levels), then
//! refined to the requested vertex budget `size` by cutting each quad into a
//! grid whose resolution follows the length of its edges, so triangles stay
//! close to isotropic. Their vertex count is close to `size` (see each
//! function) and grows linearly with it; cost is O(size) time and memory.
//!
//! The files: `primitives.rs` (the tetrahedron, icosphere and torus, built
//! directly), `figures.rs` (the organic shapes: their coarse quad meshes and
//! how they are rounded), `quad.rs` (the quad-mesh modelling tools: voxel
//! surfaces, thickening, edge grouping, Catmull–Clark) and `subdivision.rs`
//! (smoothing to the vertex budget and the final grid refinement into
//! triangles).

mod detailed;
mod figures;
mod primitives;
mod quad;
mod subdivision;

pub use detailed::detailed_figure;
pub use figures::{double_torus, figure, star};
pub use primitives::{icosphere, tetrahedron, torus};

/// Checks shared by the tests of the shapes.
#[cfg(test)]
mod checks {
    use bfg::vec3::{cross, dist2, dot};

    use crate::report::report;
    use crate::TriMesh;

    /// Six times the signed volume; positive when the faces wind outward.
    pub(super) fn signed_volume6(m: &TriMesh) -> f64 {
        m.triangles()
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions()[i as usize]);
                dot(a, cross(b, c))
            })
            .sum()
    }

    /// Worst ratio of a face's longest side to its shortest height, over
    /// the equilateral value `2 / sqrt(3)`.
    pub(super) fn worst_aspect(m: &TriMesh) -> f64 {
        let areas = m.face_areas();
        m.triangles()
            .iter()
            .zip(areas)
            .map(|(t, area)| {
                let [a, b, c] = t.map(|i| m.positions()[i as usize]);
                let long = dist2(a, b).max(dist2(b, c)).max(dist2(c, a));
                let height = 2.0 * area / long.sqrt();
                long.sqrt() / height * 3f64.sqrt() / 2.0
            })
            .fold(0.0, f64::max)
    }

    /// Closed, manifold, outward, one component, the right genus, no
    /// degenerate faces or duplicate positions.
    pub(super) fn check(m: &TriMesh, genus: u32) {
        let r = report(m);
        assert!(r.is_closed_manifold(), "{r}");
        assert_eq!(r.genus, vec![Some(genus)], "{r}");
        assert_eq!(r.components, 1);
        assert_eq!(r.misoriented_edges, 0);
        assert_eq!(r.degenerate_faces, 0);
        assert_eq!(r.duplicate_positions, 0);
        assert!(signed_volume6(m) > 0.0, "faces wind inward");
        assert!(m.positions().iter().flatten().all(|c| c.is_finite()));
    }
}
