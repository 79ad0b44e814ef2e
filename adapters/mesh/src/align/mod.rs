//! Rigid alignment of two shapes of the same class from their BFG
//! skeletons (the dissertation's Chapter 7), with surface refinement and a
//! principal-axes fallback; behind the cargo feature `align`.
//! docs/alignment.md describes the method and every decision.
//!
//! Prepare each mesh once ([`Prepared::new`]), then [`align`] any pairs:
//!
//! ```
//! use bfg_mesh::align::{align, transform_mesh, AlignOptions, Prepared, Transform};
//! let mesh = bfg_mesh::shapes::star(5, 3_000);
//! let x = Transform::from_parts([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]], [0.5, 0.0, 0.0]);
//! let opts = AlignOptions::default();
//! let source = Prepared::new(&mesh, &opts)?;
//! let target = Prepared::new(&transform_mesh(&mesh, &x), &opts)?;
//! let a = align(&source, &target, &opts)?;
//! assert!(a.transform.max_abs_difference(&x) < 1e-9);
//! # Ok::<(), bfg_mesh::align::AlignError>(())
//! ```
//!
//! Files: `types.rs` (options and results), `error.rs`, `transform.rs`,
//! `kabsch.rs`, `surface.rs` (samples, k-d tree, principal axes),
//! `features.rs` (features, Eq. 7.4), `prepared.rs`, `correspond.rs`
//! (Algorithm 5, dRMS), `icp.rs`, `pca.rs` (the 24 axis choices),
//! `candidates.rs` (the poses that compete) and
//! `pipeline.rs` ([`align`], [`icp`], [`principal_axes_align`]); each
//! imports only files before it in this list.

mod candidates;
mod correspond;
mod error;
mod features;
mod icp;
mod kabsch;
mod pca;
mod pipeline;
mod prepared;
mod surface;
mod transform;
mod types;

pub use error::AlignError;
pub use icp::closest_distances;
pub use kabsch::{kabsch, spread};
pub use pipeline::{align, align_candidates, icp, principal_axes_align};
pub use prepared::Prepared;
pub use transform::{transform_mesh, try_transform_mesh, Transform};
pub use types::{
    AlignOptions, AlignPath, Alignment, Feature, FeatureKind, Method, Refinement, SkeletonShape,
};
