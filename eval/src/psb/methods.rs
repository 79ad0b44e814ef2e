//! The segmentation methods the benchmark runs, and their names.
//!
//! | name | what |
//! |---|---|
//! | `auto-<domain>[-<tips>][-absorb]` | AutoBFG on `primal` (vertex labels → faces by majority), `edge`, `fan` or `vertex` dual; tips `core` (default, no suffix), `vert`, `deepest`; `-absorb` = junction absorption |
//! | `auto-<domain>-refine` | AutoBFG on the refined seeding (`bfg::SeedOptions::refined`), the literal parts re-cut by front sizes (`bfg::SegmentMethod::Refined`, the default options), face labels snapped (`bfg_mesh::snap`, the default since decision D95) |
//! | `auto-primal-refine-nobody` | the same without trimmed bodies (`bfg::RefineOptions::branching()`, `--trimmed-body inf`): the default before decision D103 (session 13's) |
//! | `auto-primal-refine-snap05` | without limb rests and trimmed branches, the snap's share and stay at 0.5 (`bfg::RefineOptions::bridges()`, `--limb-rest inf --trimmed-elongation inf --trimmed-body inf --snap-share 0.5 --snap-stay 0.5`): the default before decisions D99, D100 and D101 (session 10's) |
//! | `auto-primal-refine-counted` | the same with `bfg::RefineOptions::counted()` and SPEC §4 seeding: the refinement as tuned before issue 13, windows counted in fronts |
//! | `auto-primal-refine-sigma` | the default segmentation on SPEC §4 seeding (the default before decision D62) |
//! | `auto-primal-refine-nosnap` | the default without the boundary snap of its face labels (`--no-snap`): the default before decision D95 |
//! | `auto-primal-refine-nobridge` | `bfg::RefineOptions::limb_units()`, no thin bridges, no trimmed branches, no limb rests and `split_ratio` 1.4 (`--bridge-ratio 0 --split-ratio 1.4 --trimmed-elongation inf --trimmed-body inf --limb-rest inf`): the refinement before decisions D96, D98, D100 and D101 |
//! | `auto-primal-refine-front-size` | the same with `bfg::RefineOptions::front_size()`: the default of decision D34, before limb units (D69, D70) and bridges (D96) |
//! | `topo-<group>-s<k>` | TopoBFG with SplitMix64 seed `k` ([`topo_groups`]: `topo-fan`, `topo-primal` literal, `topo-vertex-refine`) |
//! | `topo-<group>` | the mean over the seeds (an aggregate row, not run) |
//! | `None`, `Every`, `Human` | one segment; a segment per face; each human against the other humans |

use bfg::{RefineOptions, SeedOptions, SegmentMethod, SkeletonOptions, TipRule};
use bfg_mesh::analyse::{AnalyseOptions, Domain, Method};
use bfg_mesh::dual::DualKind;

/// One BFG method run on every mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Variant {
    /// Its name in the tables and the output folder `seg/<name>/`.
    pub name: String,
    /// The options passed to [`bfg_mesh::analyse::analyse`].
    pub options: AnalyseOptions,
}

/// The four domains, in table order, with their names.
pub const DOMAINS: [(&str, Domain); 4] = [
    ("primal", Domain::Vertices),
    ("edge", Domain::Faces(DualKind::Edge)),
    ("fan", Domain::Faces(DualKind::Fan)),
    ("vertex", Domain::Faces(DualKind::Vertex)),
];

/// The name of a domain (`primal`, `edge`, `fan`, `vertex`). O(1).
///
/// ```
/// use bfg_mesh::{analyse::Domain, dual::DualKind};
/// assert_eq!(bfg_eval::psb::methods::domain_name(Domain::Vertices), "primal");
/// assert_eq!(bfg_eval::psb::methods::domain_name(Domain::Faces(DualKind::Fan)), "fan");
/// ```
pub fn domain_name(d: Domain) -> &'static str {
    DOMAINS
        .iter()
        .find(|(_, x)| *x == d)
        .map(|(n, _)| *n)
        .expect("every domain is listed")
}

/// The name of an AutoBFG variant: `auto-<domain>`, then `-vert` or
/// `-deepest` unless the tips are `core`, then `-absorb` if junctions are
/// absorbed.
///
/// ```
/// use bfg::TipRule;
/// use bfg_mesh::{analyse::Domain, dual::DualKind};
/// let f = Domain::Faces(DualKind::Fan);
/// assert_eq!(bfg_eval::psb::methods::auto_name(f, TipRule::Core, false), "auto-fan");
/// assert_eq!(bfg_eval::psb::methods::auto_name(f, TipRule::Deepest, true), "auto-fan-deepest-absorb");
/// ```
pub fn auto_name(domain: Domain, tips: TipRule, absorb: bool) -> String {
    let mut s = format!("auto-{}", domain_name(domain));
    if tips != TipRule::Core {
        s.push('-');
        s.push_str(tips.name());
    }
    if absorb {
        s.push_str("-absorb");
    }
    s
}

/// A group of TopoBFG runs (one per seed) reported with its mean and spread.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TopoGroup {
    /// The aggregate row's name; seed `k` is `<name>-s<k>`.
    pub name: &'static str,
    /// Where it runs.
    pub domain: Domain,
    /// Segmentation method.
    pub segment: SegmentMethod,
}

/// The TopoBFG groups: the literal algorithm on the fan dual and the primal
/// mesh graph, and the refined segmentation on the vertex dual. Each runs
/// once per seed in [`variants`] and is reported as the mean over them.
pub fn topo_groups() -> [TopoGroup; 3] {
    [
        TopoGroup {
            name: "topo-fan",
            domain: Domain::Faces(DualKind::Fan),
            segment: SegmentMethod::Literal,
        },
        TopoGroup {
            name: "topo-primal",
            domain: Domain::Vertices,
            segment: SegmentMethod::Literal,
        },
        TopoGroup {
            name: "topo-vertex-refine",
            domain: Domain::Faces(DualKind::Vertex),
            segment: SegmentMethod::refined(),
        },
    ]
}

/// All variants, in table order:
/// - the literal algorithm (docs/segmentation.md#literal-segmentation): AutoBFG for every domain ×
///   absorption {off, on} × tips {core, vert, deepest} (the edge dual, a
///   negative control, with core tips only): 20;
/// - the refined segmentation ([`bfg::SegmentMethod::Refined`]) on the refined seeding
///   ([`SeedOptions::refined`]), AutoBFG on the primal graph,
///   fan and vertex duals (`auto-<domain>-refine`): 3;
/// - `auto-primal-refine-nobody`: the default without the trimmed
///   bodies of decision D103 ([`RefineOptions::branching`]), session 13's
///   default, for comparison;
/// - `auto-primal-refine-snap05`: [`RefineOptions::bridges`] (no trimmed
///   branches either) with the snap's `max_share` and `stay` at 0.5,
///   session 10's default (before decisions D99, D100 and D101), for
///   comparison;
/// - `auto-primal-refine-nobridge`: the refinement before decisions D96,
///   D98, D100 and D101 ([`RefineOptions::limb_units`]: no thin bridges,
///   no trimmed branches, no limb rests, `split_ratio` 1.4), for
///   comparison;
/// - `auto-primal-refine-front-size`: the default without limb units or
///   bridges ([`RefineOptions::front_size`], decision D34), for comparison;
/// - `auto-primal-refine-counted`: the refinement as tuned before issue 13
///   ([`RefineOptions::counted`], windows counted in fronts, SPEC §4
///   seeding), for comparison;
/// - `auto-primal-refine-sigma`: the default segmentation on SPEC §4's
///   seeding ([`SeedOptions::default`] instead of [`SeedOptions::refined`],
///   decision D62), for comparison;
/// - `auto-primal-refine-nosnap`: the default without the boundary snap
///   (`snap: None`, `--no-snap`; the default before decision D95), for
///   comparison;
/// - `auto-primal-refine-geodesic`: the default on geodesic levels
///   ([`SeedOptions::geodesic_levels`], [`RefineOptions::geodesic_levels`],
///   decisions D89–D90, measured and not the default), for comparison;
/// - the [`topo_groups`] with seeds `0..topo_seeds`.
///
/// Skeleton options are the defaults throughout.
///
/// ```
/// let v = bfg_eval::psb::methods::variants(6);
/// assert_eq!(v.len(), 20 + 3 + 8 + 18);
/// assert_eq!(v[0].name, "auto-primal");
/// assert!(v.iter().any(|x| x.name == "topo-fan-s5"));
/// assert!(v.iter().any(|x| x.name == "auto-vertex-refine"));
/// ```
pub fn variants(topo_seeds: u64) -> Vec<Variant> {
    let mut out = Vec::new();
    for (_, domain) in DOMAINS {
        let edge = domain == Domain::Faces(DualKind::Edge);
        for absorb in [false, true] {
            for tips in [TipRule::Core, TipRule::Vert, TipRule::Deepest] {
                if edge && tips != TipRule::Core {
                    continue;
                }
                out.push(Variant {
                    name: auto_name(domain, tips, absorb),
                    options: AnalyseOptions {
                        method: Method::Auto,
                        domain,
                        seeding: SeedOptions {
                            tips,
                            ..Default::default()
                        },
                        segment: if absorb {
                            SegmentMethod::AbsorbJunctions
                        } else {
                            SegmentMethod::Literal
                        },
                        skeleton: SkeletonOptions::default(),
                        loop_bridges: true,
                        snap: None,
                    },
                });
            }
        }
    }
    for (name, domain) in DOMAINS {
        if domain == Domain::Faces(DualKind::Edge) {
            continue;
        }
        out.push(Variant {
            name: format!("auto-{name}-refine"),
            options: AnalyseOptions {
                method: Method::Auto,
                domain,
                seeding: SeedOptions::refined(),
                segment: SegmentMethod::refined(),
                skeleton: SkeletonOptions::default(),
                loop_bridges: true,
                snap: bfg_mesh::analyse::DEFAULT_SNAP,
            },
        });
    }
    out.push(Variant {
        name: "auto-primal-refine-nobody".into(),
        options: AnalyseOptions {
            segment: SegmentMethod::Refined(RefineOptions::branching()),
            ..AnalyseOptions::default()
        },
    });
    out.push(Variant {
        name: "auto-primal-refine-snap05".into(),
        options: AnalyseOptions {
            segment: SegmentMethod::Refined(RefineOptions::bridges()),
            snap: Some(bfg_mesh::snap::SnapOptions {
                max_share: 0.5,
                stay: 0.5,
                ..bfg_mesh::snap::SnapOptions::DEFAULT
            }),
            ..AnalyseOptions::default()
        },
    });
    out.push(Variant {
        name: "auto-primal-refine-nobridge".into(),
        options: AnalyseOptions {
            segment: SegmentMethod::Refined(RefineOptions::limb_units()),
            ..AnalyseOptions::default()
        },
    });
    out.push(Variant {
        name: "auto-primal-refine-front-size".into(),
        options: AnalyseOptions {
            segment: SegmentMethod::Refined(RefineOptions::front_size()),
            ..AnalyseOptions::default()
        },
    });
    out.push(Variant {
        name: "auto-primal-refine-counted".into(),
        options: AnalyseOptions {
            seeding: SeedOptions::default(),
            segment: SegmentMethod::Refined(RefineOptions::counted()),
            snap: None,
            ..AnalyseOptions::default()
        },
    });
    out.push(Variant {
        name: "auto-primal-refine-nosnap".into(),
        options: AnalyseOptions {
            snap: None,
            ..AnalyseOptions::default()
        },
    });
    out.push(Variant {
        name: "auto-primal-refine-geodesic".into(),
        options: AnalyseOptions {
            seeding: SeedOptions::geodesic_levels(),
            segment: SegmentMethod::Refined(RefineOptions::geodesic_levels()),
            ..AnalyseOptions::default()
        },
    });
    out.push(Variant {
        name: "auto-primal-refine-sigma".into(),
        options: AnalyseOptions {
            seeding: SeedOptions::default(),
            snap: None,
            ..AnalyseOptions::default()
        },
    });
    for group in topo_groups() {
        for seed in 0..topo_seeds {
            out.push(Variant {
                name: format!("{}-s{seed}", group.name),
                options: AnalyseOptions {
                    method: Method::Topo(seed),
                    domain: group.domain,
                    seeding: SeedOptions::default(),
                    segment: group.segment,
                    skeleton: SkeletonOptions::default(),
                    loop_bridges: true,
                    snap: None,
                },
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_defaults_are_plain() {
        let v = variants(6);
        let mut names: Vec<&str> = v.iter().map(|x| x.name.as_str()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 49);
        let nobridge = v.iter().find(|x| x.name == "auto-primal-refine-nobridge");
        assert_eq!(
            nobridge.unwrap().options.segment,
            SegmentMethod::Refined(RefineOptions::limb_units())
        );
        let plain = v.iter().find(|x| x.name == "auto-primal").unwrap();
        assert_eq!(plain.options.segment, SegmentMethod::Literal);
        // The literal variants keep SPEC §4's seeding (D62).
        assert_eq!(plain.options.seeding, SeedOptions::default());
        let sigma = v
            .iter()
            .find(|x| x.name == "auto-primal-refine-sigma")
            .unwrap();
        assert_eq!(sigma.options.seeding, SeedOptions::default());
        assert_eq!(sigma.options.segment, SegmentMethod::refined());
        let best = v.iter().find(|x| x.name == "auto-primal-refine").unwrap();
        assert_eq!(best.options, AnalyseOptions::default());
        let t = v.iter().find(|x| x.name == "topo-primal-s3").unwrap();
        assert_eq!(t.options.method, Method::Topo(3));
        assert!(names.contains(&"auto-primal-vert"));
        assert!(names.contains(&"auto-vertex-deepest-absorb"));
        assert!(names.contains(&"auto-edge-absorb"));
        assert!(!names.contains(&"auto-edge-vert"));
    }
}
