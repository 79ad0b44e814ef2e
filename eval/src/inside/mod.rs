//! Inside tests by the generalised winding number, and the sampling of
//! skeleton edges used to score curve-skeletons (Table 6.1, docs/benchmark.md#inside-test).
//!
//! - [`winding_number`]: the exact O(F) sum of signed solid angles, the
//!   reference (`winding.rs`).
//! - [`InsideTester`]: the same answer for many queries on one mesh, by
//!   counting ray crossings over a grid of triangles (`tester.rs`,
//!   `grid.rs`) with certified orientation predicates (`predicates.rs`),
//!   falling back to the sum where a crossing is not certain.
//! - [`sample_segment`]: the evenly spaced points on a skeleton edge that
//!   are tested (`sampling.rs`).
//!
//! ```
//! use bfg_eval::inside::{sample_segment, winding_number, InsideTester};
//! let mesh = bfg_mesh::shapes::tetrahedron();
//! let tester = InsideTester::new(&mesh);
//! // 9 samples at x = −2, −1.5, …, 2 on the x axis through the centre.
//! let samples: Vec<_> = sample_segment([-2.0, 0.0, 0.0], [2.0, 0.0, 0.0], 0.5).collect();
//! assert_eq!(samples.len(), 9);
//! // Inside: x = −0.5, 0, 0.5 (x = ±1 are midpoints of edges, winding
//! // number about 0.2).
//! let inside = samples.iter().filter(|p| tester.is_inside(**p)).count();
//! assert_eq!(inside, 3);
//! assert!((winding_number(&mesh, [0.1, 0.0, 0.0]) - 1.0).abs() < 1e-12);
//! ```

mod grid;
mod predicates;
mod sampling;
mod tester;
mod winding;

pub use sampling::sample_segment;
pub use tester::InsideTester;
pub use winding::winding_number;

#[cfg(test)]
mod tests;
