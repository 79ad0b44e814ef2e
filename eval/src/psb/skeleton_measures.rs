//! The skeleton measures of one mesh (docs/benchmark.md#skeleton-measures),
//! taken by [`run`](mod@crate::psb::run) on each mesh: the shape of a final BFG
//! ([`BfgCounts`]: fronts, junctions, caps, distillation rounds, loops) and
//! the inside test of Table 6.1 ([`inside_samples`], [`inside_count`]),
//! gathered in a [`SkeletonRecord`]. The per-class tables built from them
//! are in [`skeleton_tables`](crate::psb::skeleton_tables).

use crate::inside::{sample_segment, InsideTester};
use bfg_mesh::analyse::MeshAnalysis;
use rayon::prelude::*;

use crate::psb::clock::CpuClock;

/// The shape of one final distilled BFG and its skeleton.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BfgCounts {
    /// Fronts of the final BFG (junction fronts, caps and the rest below
    /// count fronts, not regions).
    pub fronts: usize,
    /// Junction fronts.
    pub junctions: usize,
    /// Cap fronts.
    pub caps: usize,
    /// `distill_rounds` of the final BFG.
    pub distill_rounds: u32,
    /// Skeleton loops `E − V + C` (with the analysis's loop bridges,
    /// docs/algorithms.md#loops-and-genus).
    pub loops: usize,
    /// The BFG's own loops (`Bfg::loops`, no bridges: the literal figure).
    pub bfg_loops: usize,
    /// Junction regions of the skeleton at [`REGION_FACTOR`]
    /// (`Skeleton::junction_regions`, docs/skeleton.md#junction-regions).
    pub junction_regions: usize,
}

/// The factor of `Skeleton::junction_regions` the tables use: 1, "the
/// other junction's node lies inside this junction's tube radius" (decision
/// D52; fixed by that reading, not tuned: docs/skeleton.md#junction-regions
/// has the figures for other factors on both halves of the benchmark).
pub const REGION_FACTOR: f64 = 1.0;

impl BfgCounts {
    /// The counts of an analysis: fronts, `kind_counts()` (lone, cap, pipe,
    /// junction), rounds and skeleton loops. O(fronts).
    ///
    /// ```
    /// use bfg_mesh::analyse::{analyse, AnalyseOptions};
    /// let a = analyse(&bfg_mesh::shapes::figure(2_000), &AnalyseOptions::default());
    /// let c = bfg_eval::psb::skeleton_measures::BfgCounts::of(&a);
    /// assert!(c.caps >= 2 && c.junctions <= c.fronts && c.distill_rounds >= 1);
    /// assert_eq!(c.loops, 0); // the figure has genus 0
    /// ```
    pub fn of(a: &MeshAnalysis) -> BfgCounts {
        let k = a.analysis.bfg.kind_counts();
        BfgCounts {
            fronts: a.analysis.bfg.front_count(),
            junctions: k[3],
            caps: k[1],
            distill_rounds: a.analysis.distill_rounds,
            loops: a.skeleton.loops(),
            bfg_loops: a.analysis.bfg.loops(),
            junction_regions: a.skeleton.junction_regions(REGION_FACTOR).0,
        }
    }
}

/// The skeleton figures of one mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SkeletonRecord {
    /// Surface genus ([`bfg_mesh::report::MeshReport::genus_total`]).
    pub genus: Option<u32>,
    /// AutoBFG on the primal mesh graph, default options.
    pub auto: BfgCounts,
    /// TopoBFG seed 0 on the primal mesh graph (`None` when not run).
    pub topo: Option<BfgCounts>,
    /// Samples of the AutoBFG skeleton (see [`inside_samples`]).
    pub samples: usize,
    /// How many of them are inside the mesh.
    pub inside: usize,
    /// Wall seconds of the inside test.
    pub inside_seconds: f64,
}

/// The sample points of a skeleton (`positions` of its nodes, `edges`
/// between them) for Table 6.1: every node once, plus the interior points
/// of [`sample_segment`] on every edge with `step`. So a node
/// shared by several edges is counted once (deduplicated), which is what
/// "nodes included" means here; an edge of length `L` adds `⌈L/step⌉ − 1`
/// points. Cost O(samples).
///
/// # Panics
/// If `step` is not positive and finite, or an edge names a missing node.
///
/// ```
/// let positions = [[0.0; 3], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]];
/// // 3 nodes + 3 interior points on each unit edge at step 0.25.
/// let s = bfg_eval::psb::skeleton_measures::inside_samples(&positions, &[[0, 1], [1, 2]], 0.25);
/// assert_eq!(s.len(), 3 + 3 + 3);
/// ```
pub fn inside_samples(positions: &[[f64; 3]], edges: &[[u32; 2]], step: f64) -> Vec<[f64; 3]> {
    let mut out = positions.to_vec();
    for &[a, b] in edges {
        let pts = sample_segment(positions[a as usize], positions[b as usize], step);
        let m = pts.len();
        if m > 2 {
            out.extend(pts.skip(1).take(m - 2));
        }
    }
    out
}

/// `(samples, inside, cpu_seconds)`: the [`inside_samples`] of a skeleton
/// at 1/128 of `diagonal`, how many have winding number ≥ 0.5 under
/// `tester`, and the CPU seconds of the queries summed over the threads that
/// ran them. The queries run in parallel (rayon, chunks of 16); on a closed
/// mesh each is a ray-crossing count over one grid cell (O(F) only for a
/// ray through an edge or vertex, see [`InsideTester`]). A zero or
/// non-finite diagonal (a degenerate mesh) tests the nodes only.
///
/// # Panics
/// If an edge names a missing node.
///
/// ```
/// use bfg_eval::{inside::InsideTester, psb::skeleton_measures::inside_count};
/// let mesh = bfg_mesh::shapes::tetrahedron();
/// let tester = InsideTester::new(&mesh);
/// // A node at the centre and one far outside, no edge.
/// let nodes = [[0.0; 3], [9.0, 9.0, 9.0]];
/// let (samples, inside, _cpu) = inside_count(&tester, &nodes, &[], mesh.bounding_box_diagonal());
/// assert_eq!((samples, inside), (2, 1));
/// ```
pub fn inside_count(
    tester: &InsideTester,
    positions: &[[f64; 3]],
    edges: &[[u32; 2]],
    diagonal: f64,
) -> (usize, usize, f64) {
    let pts = if diagonal.is_finite() && diagonal > 0.0 {
        inside_samples(positions, edges, diagonal / 128.0)
    } else {
        positions.to_vec()
    };
    let (inside, cpu) = pts
        .par_chunks(16)
        .map(|chunk| {
            let clock = CpuClock::start();
            let n = chunk.iter().filter(|p| tester.is_inside(**p)).count();
            (n, clock.seconds())
        })
        .reduce(|| (0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
    (pts.len(), inside, cpu)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_dedupe_nodes_and_keep_lone_nodes() {
        let pos = [[0.0; 3], [0.0, 0.0, 1.0], [5.0, 5.0, 5.0]];
        // Each unit edge at step 0.5: ends + 1 interior point; 3 nodes + 2.
        let p = inside_samples(&pos, &[[0, 1], [1, 0]], 0.5);
        assert_eq!(p.len(), 5);
        assert_eq!(p[3], [0.0, 0.0, 0.5]);
    }

    #[test]
    fn inside_count_on_a_tetrahedron() {
        let mesh = bfg_mesh::shapes::tetrahedron();
        let t = InsideTester::new(&mesh);
        let pos = [[0.0; 3], [9.0, 9.0, 9.0]];
        let (n, inside, cpu) = inside_count(&t, &pos, &[], mesh.bounding_box_diagonal());
        assert_eq!((n, inside), (2, 1));
        assert!(cpu >= 0.0);
    }
}
