//! The analysis and alignment options, parsed from Python keyword arguments
//! with the CLI's names and values (`bfg segment --help`, `bfg align
//! --help`), so a call reads like the command line it matches.

use bfg::{
    CapRule, LevelRule, NodePosition, RefineOptions, SeedOptions, SegmentMethod, SkeletonOptions,
    TipRule,
};
use bfg_mesh::align::{AlignOptions, Refinement};
use bfg_mesh::analyse::{AnalyseOptions, Domain, Method};
use bfg_mesh::DualKind;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::bad_option;

/// The keyword arguments of the analysis, in the CLI's spelling.
pub const ANALYSIS_KEYS: [&str; 18] = [
    "dual",
    "method",
    "seed",
    "tips",
    "literal",
    "absorb_junctions",
    "centroid",
    "smooth",
    "loop_bridges",
    "cap_rule",
    "levels",
    "limb_share",
    "bridge_ratio",
    "trimmed_elongation",
    "limb_rest",
    "trimmed_split",
    "trimmed_body",
    "snap",
];

/// The keyword arguments of the alignment, in the CLI's spelling.
pub const ALIGN_KEYS: [&str; 7] = [
    "refine",
    "method",
    "seed",
    "scale",
    "literal",
    "hypotheses",
    "samples",
];

fn check_keys(kwargs: Option<&Bound<'_, PyDict>>, allowed: &[&str]) -> PyResult<()> {
    if let Some(kw) = kwargs {
        for k in kw.keys() {
            let k: String = k.extract()?;
            if !allowed.contains(&k.as_str()) {
                return Err(PyTypeError::new_err(format!(
                    "unexpected keyword argument {k:?} (expected one of: {})",
                    allowed.join(", ")
                )));
            }
        }
    }
    Ok(())
}

fn get<'py, T: FromPyObjectOwned<'py>>(
    kwargs: Option<&Bound<'py, PyDict>>,
    key: &str,
) -> PyResult<Option<T>> {
    match kwargs.map(|kw| kw.get_item(key)).transpose()?.flatten() {
        Some(v) if !v.is_none() => v.extract::<T>().map(Some).map_err(|e| {
            let e: PyErr = e.into();
            PyTypeError::new_err(format!("keyword argument {key:?}: {}", e.value(v.py())))
        }),
        _ => Ok(None),
    }
}

fn choice<'a>(value: Option<String>, key: &str, allowed: &[&'a str]) -> PyResult<Option<&'a str>> {
    match value {
        None => Ok(None),
        Some(v) => allowed
            .iter()
            .copied()
            .find(|a| *a == v)
            .map(Some)
            .ok_or_else(|| {
                bad_option(format!(
                    "{key}={v:?}: expected one of {}",
                    allowed
                        .iter()
                        .map(|a| format!("{a:?}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
            }),
    }
}

fn method(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Option<Method>> {
    let seed: u64 = get(kwargs, "seed")?.unwrap_or(0);
    Ok(
        match choice(get(kwargs, "method")?, "method", &["auto", "topo"])? {
            None => None,
            Some("topo") => Some(Method::Topo(seed)),
            Some(_) => Some(Method::Auto),
        },
    )
}

/// The library's options for `bfg segment`/`bfg skeleton` with the same
/// flags: `faces` is `--faces`, the keywords are the other flags.
pub fn analyse_options(
    faces: bool,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<AnalyseOptions> {
    check_keys(kwargs, &ANALYSIS_KEYS)?;
    let dual = choice(
        get(kwargs, "dual")?,
        "dual",
        &["primal", "edge", "fan", "vertex"],
    )?
    .unwrap_or("primal");
    let domain = match (faces, dual) {
        (_, "primal") => Domain::Vertices,
        (false, d) => {
            return Err(bad_option(format!(
                "dual={d:?} segments faces: it needs faces=True"
            )))
        }
        (true, "edge") => Domain::Faces(DualKind::Edge),
        (true, "fan") => Domain::Faces(DualKind::Fan),
        (true, _) => Domain::Faces(DualKind::Vertex),
    };
    let tips = match choice(get(kwargs, "tips")?, "tips", &["core", "vert", "deepest"])? {
        Some("vert") => TipRule::Vert,
        Some("deepest") => TipRule::Deepest,
        _ => TipRule::Core,
    };
    let literal: bool = get(kwargs, "literal")?.unwrap_or(false);
    let absorb: bool = get(kwargs, "absorb_junctions")?.unwrap_or(false);
    let position = match choice(get(kwargs, "centroid")?, "centroid", &["core", "vert"])? {
        Some("vert") => NodePosition::Vert,
        _ => NodePosition::Core,
    };
    let smooth: u32 = get(kwargs, "smooth")?.unwrap_or(10);
    let loop_bridges: bool = get(kwargs, "loop_bridges")?.unwrap_or(true);
    if smooth > 100_000 {
        return Err(bad_option(format!(
            "smooth={smooth}: at most 100000 smoothing iterations"
        )));
    }
    // SPEC §4 for the literal segmentations, else the refined pipeline's
    // seeding (as the command line does).
    let base = if literal || absorb {
        SeedOptions::default()
    } else {
        SeedOptions::refined()
    };
    let caps = match get::<String>(kwargs, "cap_rule")? {
        None => base.caps,
        Some(r) => r
            .parse::<CapRule>()
            .map_err(|e| bad_option(format!("cap_rule={r:?}: {e}")))?,
    };
    let levels = match get::<String>(kwargs, "levels")? {
        None => LevelRule::Hops,
        Some(r) => r
            .parse::<LevelRule>()
            .map_err(|e| bad_option(format!("levels={r:?}: {e}")))?,
    };
    let limb_share: Option<f64> = get(kwargs, "limb_share")?;
    let bridge_ratio: Option<f64> = get(kwargs, "bridge_ratio")?;
    let trimmed_elongation: Option<f64> = get(kwargs, "trimmed_elongation")?;
    let limb_rest: Option<f64> = get(kwargs, "limb_rest")?;
    let trimmed_split: Option<bool> = get(kwargs, "trimmed_split")?;
    let trimmed_body: Option<f64> = get(kwargs, "trimmed_body")?;
    for (key, set) in [
        ("limb_share", limb_share.is_some()),
        ("bridge_ratio", bridge_ratio.is_some()),
        ("trimmed_elongation", trimmed_elongation.is_some()),
        ("limb_rest", limb_rest.is_some()),
        ("trimmed_split", trimmed_split.is_some()),
        ("trimmed_body", trimmed_body.is_some()),
    ] {
        if set && (literal || absorb) {
            return Err(bad_option(format!(
                "{key} refines the segmentation: not with literal or absorb_junctions"
            )));
        }
    }
    // None: the default (snapped unless literal or absorb); False: off.
    let snap: Option<bool> = get(kwargs, "snap")?;
    Ok(AnalyseOptions {
        method: method(kwargs)?.unwrap_or(Method::Auto),
        domain,
        seeding: SeedOptions {
            tips,
            caps,
            levels,
            ..base
        },
        segment: if absorb {
            SegmentMethod::AbsorbJunctions
        } else if literal {
            SegmentMethod::Literal
        } else {
            // As the CLI: geodesic levels come with their refinement (D90).
            let d = match levels {
                LevelRule::Geodesic(_) => RefineOptions::geodesic_levels(),
                LevelRule::Hops => RefineOptions::default(),
            };
            SegmentMethod::Refined(RefineOptions {
                limb_share: limb_share.unwrap_or(d.limb_share),
                bridge_ratio: bridge_ratio.unwrap_or(d.bridge_ratio),
                trimmed_elongation: trimmed_elongation.unwrap_or(d.trimmed_elongation),
                limb_rest: limb_rest.unwrap_or(d.limb_rest),
                trimmed_split: trimmed_split.unwrap_or(d.trimmed_split),
                trimmed_body: trimmed_body.unwrap_or(d.trimmed_body),
                ..d
            })
        },
        skeleton: SkeletonOptions {
            position,
            iterations: smooth,
            ..SkeletonOptions::default()
        },
        loop_bridges,
        snap: match snap {
            Some(true) => Some(bfg_mesh::snap::SnapOptions::default()),
            Some(false) => None,
            None if literal || absorb => None,
            None => bfg_mesh::analyse::DEFAULT_SNAP,
        },
    })
}

/// The library's options for `bfg align` with the same flags: its defaults
/// (what measured best), or the dissertation's with `literal=True`, then
/// every keyword given. `refine` is `"none"`, `"point"` or `"plane"` as on
/// the command line; `None` keeps the default.
pub fn align_options(
    refine: Option<String>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<AlignOptions> {
    check_keys(kwargs, &ALIGN_KEYS)?;
    let literal: bool = get(kwargs, "literal")?.unwrap_or(false);
    let mut o = if literal {
        AlignOptions::literal()
    } else {
        AlignOptions::default()
    };
    if let Some(m) = method(kwargs)? {
        o.method = m;
    }
    match choice(refine, "refine", &["none", "point", "plane"])? {
        Some("none") => o.refine = Refinement::None,
        Some("point") => o.refine = Refinement::PointToPoint,
        Some("plane") => o.refine = Refinement::PointToPlane,
        _ => {}
    }
    o.scale |= get::<bool>(kwargs, "scale")?.unwrap_or(false);
    if let Some(h) = get(kwargs, "hypotheses")? {
        o.hypotheses = h;
    }
    if let Some(s) = get(kwargs, "samples")? {
        o.samples = s;
    }
    o.validate()
        .map_err(|e| crate::errors::align_error(None, &e))?;
    Ok(o)
}

/// The CLI name of a refinement.
pub fn refine_name(r: Refinement) -> &'static str {
    match r {
        Refinement::None => "none",
        Refinement::PointToPoint => "point",
        Refinement::PointToPlane => "plane",
    }
}
