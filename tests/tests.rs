//! Integration tests of the core and the mesh pipeline (one test binary, as
//! ripgrep does).

mod cap_rules;
mod distill_rules;
mod invariants;
mod junction_regions;
mod mesh;
mod props;
mod reference;
mod refine_limbs;
mod refine_resolution;
