//! The methods the benchmark runs, their names, and the mesh preparations
//! they share.
//!
//! | name | what |
//! |---|---|
//! | `auto` | AutoBFG features, `AlignOptions::default()` (our best: several hypotheses, surface refinement) |
//! | `auto-norefine` | the same without surface refinement |
//! | `auto-literal` | `AlignOptions::literal()`: the dissertation's method (one hypothesis, Kabsch, feature ICP) |
//! | `auto-literal-refine` | the literal method plus the default surface refinement |
//! | `topo`, `topo-norefine`, `topo-literal`, `topo-literal-refine` | the same four with TopoBFG (seed 0) features |
//! | `oracle` | Kabsch on the known landmark correspondences (a lower bound) |
//! | `icp` | surface ICP from the initial pose (the identity) |
//! | `pca-icp` | principal axes (best of 24 axis/sign choices) + surface ICP |
//!
//! A *preparation* is the option set `Prepared::new` is called with; methods
//! whose options agree on the fields `Prepared::new` reads (method, samples,
//! seeding, skeleton) share one, so each mesh instance is analysed once per
//! BFG method, not once per method.

use bfg_mesh::align::{AlignOptions, Method, Refinement};

use crate::align_bench::results::{MethodInfo, MethodKind};

/// How a method aligns one direction.
#[derive(Clone, Debug, PartialEq)]
pub enum Runner {
    /// `align` with these options.
    Align(AlignOptions),
    /// `kabsch` on the landmark correspondences.
    Oracle,
    /// `icp` from the identity, with these options.
    Icp(AlignOptions),
    /// `principal_axes_align`, with these options.
    PrincipalAxes(AlignOptions),
}

/// A method of the run.
#[derive(Clone, Debug, PartialEq)]
pub struct BenchMethod {
    /// Name and kind for the tables.
    pub info: MethodInfo,
    /// How it runs.
    pub runner: Runner,
    /// Its preparation's index in [`Plan::preparations`] (`None`: the
    /// oracle, which needs none).
    pub preparation: Option<usize>,
}

/// A set of options `Prepared::new` is called with on every mesh instance.
#[derive(Clone, Debug, PartialEq)]
pub struct Preparation {
    /// `auto` or `topo-s0` (with a suffix if another option set needs its
    /// own preparation).
    pub name: String,
    /// The options.
    pub options: AlignOptions,
}

/// The methods and the preparations they need.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Preparations, in first-use order.
    pub preparations: Vec<Preparation>,
    /// Methods, in table order.
    pub methods: Vec<BenchMethod>,
}

/// Whether `a` and `b` give the same `Prepared` (they agree on every field
/// `Prepared::new` reads: method, samples, seeding, skeleton).
pub fn same_preparation(a: &AlignOptions, b: &AlignOptions) -> bool {
    a.method == b.method
        && a.samples == b.samples
        && a.seeding == b.seeding
        && a.skeleton == b.skeleton
}

/// The options with surface refinement: the default's refinement, or
/// point-to-plane if the default has none.
fn refined(o: AlignOptions) -> AlignOptions {
    let r = match AlignOptions::default().refine {
        Refinement::None => Refinement::PointToPlane,
        r => r,
    };
    AlignOptions { refine: r, ..o }
}

impl Plan {
    /// The benchmark's methods (the table of the module docs).
    ///
    /// ```
    /// let plan = bfg_eval::align_bench::methods::Plan::benchmark();
    /// let names: Vec<&str> = plan.methods.iter().map(|m| m.info.name.as_str()).collect();
    /// assert_eq!(names[..4], ["auto", "auto-norefine", "auto-literal", "auto-literal-refine"]);
    /// assert_eq!(names[8..], ["oracle", "icp", "pca-icp"]);
    /// ```
    pub fn benchmark() -> Plan {
        let mut plan = Plan {
            preparations: Vec::new(),
            methods: Vec::new(),
        };
        for (prefix, method, label) in [
            ("auto", Method::Auto, "AutoBFG"),
            ("topo", Method::Topo(0), "TopoBFG (seed 0)"),
        ] {
            let default = AlignOptions {
                method,
                ..AlignOptions::default()
            };
            let literal = AlignOptions {
                method,
                ..AlignOptions::literal()
            };
            let variants = [
                (
                    prefix.to_string(),
                    default.clone(),
                    format!(
                        "{label} features, AlignOptions::default() (refinement {})",
                        default.refine.name()
                    ),
                ),
                (
                    format!("{prefix}-norefine"),
                    AlignOptions {
                        refine: Refinement::None,
                        ..default.clone()
                    },
                    format!("{label} features, the defaults without surface refinement"),
                ),
                (
                    format!("{prefix}-literal"),
                    literal.clone(),
                    format!(
                        "{label} features, AlignOptions::literal() (the dissertation's method)"
                    ),
                ),
                (
                    format!("{prefix}-literal-refine"),
                    refined(literal),
                    format!("{label} features, the literal method plus surface refinement"),
                ),
            ];
            for (name, options, about) in variants {
                let preparation = Some(plan.preparation_for(prefix, &options));
                plan.methods.push(BenchMethod {
                    info: MethodInfo {
                        name,
                        kind: MethodKind::Bfg,
                        about,
                    },
                    runner: Runner::Align(options),
                    preparation,
                });
            }
        }
        let d = AlignOptions::default();
        let auto = plan.preparation_for("auto", &d);
        plan.methods.push(BenchMethod {
            info: MethodInfo {
                name: "oracle".into(),
                kind: MethodKind::Oracle,
                about: "Kabsch on the known landmark correspondences (lower bound)".into(),
            },
            runner: Runner::Oracle,
            preparation: None,
        });
        plan.methods.push(BenchMethod {
            info: MethodInfo {
                name: "icp".into(),
                kind: MethodKind::Classical,
                about: "surface ICP from the initial pose (the identity), default options".into(),
            },
            runner: Runner::Icp(d.clone()),
            preparation: Some(auto),
        });
        plan.methods.push(BenchMethod {
            info: MethodInfo {
                name: "pca-icp".into(),
                kind: MethodKind::Classical,
                about: "principal axes, best of 24 axis/sign choices, then surface ICP".into(),
            },
            runner: Runner::PrincipalAxes(d),
            preparation: Some(auto),
        });
        plan
    }

    /// The index of a preparation serving `options`, added if none does.
    fn preparation_for(&mut self, prefix: &str, options: &AlignOptions) -> usize {
        if let Some(i) = self
            .preparations
            .iter()
            .position(|p| same_preparation(&p.options, options))
        {
            return i;
        }
        let base = match options.method {
            Method::Auto => prefix.to_string(),
            Method::Topo(s) => format!("topo-s{s}"),
        };
        let taken = self
            .preparations
            .iter()
            .filter(|p| p.name.starts_with(&base))
            .count();
        let name = if taken == 0 {
            base
        } else {
            format!("{base}-{taken}")
        };
        self.preparations.push(Preparation {
            name,
            options: options.clone(),
        });
        self.preparations.len() - 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_preparations_serve_all_methods() {
        let plan = Plan::benchmark();
        assert_eq!(plan.methods.len(), 11);
        let names: Vec<&str> = plan.preparations.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["auto", "topo-s0"]);
        let lit = &plan.methods[2];
        assert_eq!(lit.runner, Runner::Align(AlignOptions::literal()));
        let Runner::Align(r) = &plan.methods[3].runner else {
            panic!()
        };
        assert_ne!(r.refine, Refinement::None);
        let Runner::Align(t) = &plan.methods[4].runner else {
            panic!()
        };
        assert_eq!(t.method, Method::Topo(0));
        assert_eq!(plan.methods[4].preparation, Some(1));
        assert_eq!(plan.methods[8].preparation, None);
    }
}
