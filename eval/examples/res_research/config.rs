//! The command line's configuration specs and the environment, read once
//! (the keys are documented in the example's header, `main.rs`).

use bfg::{RefineOptions, SeedOptions, SegmentMethod, WindowScale};
use bfg_mesh::resample::Simplifier;
use bfg_mesh::snap::SnapOptions;

/// The environment of one run.
pub struct Config {
    /// `LIMIT`: meshes per class.
    pub limit: Option<usize>,
    /// `NORM=T`: segment a near-uniform simplification to `T` faces.
    pub norm: Option<usize>,
    /// `TIPS`, `SEEDRULE`, `FINALRULE`, `LEVELS`: AutoBFG's options.
    pub seeding: SeedOptions,
    /// `CENTRE`: `None` off, `Some(true)` for `deepest`.
    pub centre: Option<bool>,
    /// `COARSE`: how the coarse copy is made.
    pub coarse: Simplifier,
    /// `QDIV`: the coarse copy has 1/QDIV of the faces (default 4).
    pub qdiv: usize,
    /// `SEEDXFER`.
    pub seed_transfer: bool,
    /// `SNAPSELF`.
    pub snap_self: bool,
    /// `AT=q`: `PERMESH` and `STRUCT` look at the ¼ copy instead of the 4×.
    pub quarter: bool,
    /// `PERMESH=N`.
    pub per_mesh: Option<usize>,
    /// `STRUCT`.
    pub structure: bool,
    /// `PERCLASS`.
    pub per_class: bool,
    /// `DUMP=FILE`.
    pub dump: Option<String>,
    /// `SNAP`: the snaps to score, each with its name suffix.
    pub snaps: Vec<(String, Option<SnapOptions>)>,
}

fn var(k: &str) -> Option<String> {
    std::env::var(k).ok()
}

impl Config {
    /// Reads the environment; panics on a value that does not parse.
    pub fn from_env() -> Config {
        let seeding = SeedOptions {
            tips: std::env::var("TIPS").map_or(Default::default(), |t| t.parse().unwrap()),
            caps: std::env::var("SEEDRULE").map_or(Default::default(), |t| t.parse().unwrap()),
            distill: std::env::var("FINALRULE").map_or(Default::default(), |t| t.parse().unwrap()),
            levels: std::env::var("LEVELS").map_or(Default::default(), |t| t.parse().unwrap()),
        };
        let coarse = match std::env::var("COARSE").as_deref() {
            Ok("meshopt") => Simplifier::Meshopt,
            Ok("uniform") | Err(_) => Simplifier::Uniform,
            Ok(other) => panic!("COARSE={other}: expected uniform or meshopt"),
        };
        Config {
            limit: var("LIMIT").map(|n| n.parse().unwrap()),
            norm: var("NORM").map(|t| t.parse().unwrap()),
            seeding,
            centre: var("CENTRE").map(|c| c == "deepest"),
            coarse,
            qdiv: var("QDIV").map_or(4, |q| q.parse().unwrap()),
            seed_transfer: var("SEEDXFER").is_some(),
            snap_self: var("SNAPSELF").is_some(),
            quarter: var("AT").as_deref() == Some("q"),
            per_mesh: var("PERMESH").map(|n| n.parse().unwrap()),
            structure: var("STRUCT").is_some(),
            per_class: var("PERCLASS").is_some(),
            dump: var("DUMP"),
            snaps: snaps(),
        }
    }
}

/// One configuration spec of the command line (see the header's keys).
pub fn parse(spec: &str) -> SegmentMethod {
    match spec {
        "literal" => return SegmentMethod::Literal,
        "counted" => return SegmentMethod::Refined(RefineOptions::counted()),
        "default" => return SegmentMethod::refined(),
        "front_size" => return SegmentMethod::Refined(RefineOptions::front_size()),
        _ => {}
    }
    let mut o = RefineOptions::counted();
    for kv in spec.split(',') {
        match kv {
            "default" => {
                o = RefineOptions::default();
                continue;
            }
            "counted" => {
                o = RefineOptions::counted();
                continue;
            }
            "front_size" => {
                o = RefineOptions::front_size();
                continue;
            }
            _ => {}
        }
        let (k, v) = kv.split_once('=').expect("key=value");
        let f: f64 = v.parse().expect("number");
        match k {
            "depth" => o.scale = WindowScale::Depth(f),
            "size" => o.scale = WindowScale::FrontSize(f),
            "tip_jump" => o.tip_jump = f,
            "tip_min" => o.tip_min_fronts = f as usize,
            "behind" => o.behind = f as usize,
            "ahead" => o.ahead = f as usize,
            "thick" => o.thick_tip = f,
            "split_ratio" => o.split_ratio = f,
            "bridge" => o.bridge_ratio = f,
            "elong" => o.trimmed_elongation = f,
            "rest" => o.limb_rest = f,
            "tsplit" => o.trimmed_split = f > 0.0,
            "tbody" => o.trimmed_body = f,
            "perimeter" => {
                o.measure = if f > 0.0 {
                    bfg::FrontMeasure::Perimeter
                } else {
                    bfg::FrontMeasure::Core
                }
            }
            "area" => {
                o.measure = if f > 0.0 {
                    bfg::FrontMeasure::Area
                } else {
                    bfg::FrontMeasure::Core
                }
            }
            "free_split" => o.free_split_ratio = f,
            "split_window" => o.split_window = f as usize,
            "split_min" => o.split_min_fronts = f as usize,
            "min_fraction" => o.min_fraction = f,
            "limb" => o.limb_share = f,
            "limb_whole" => o.limb_whole = f != 0.0,
            _ => panic!("unknown key {k}"),
        }
    }
    SegmentMethod::Refined(o)
}

/// `SNAP=w[:stay[:c][:sX]],…`: the snap settings to score (None = unsnapped),
/// each with the suffix its configuration's name gets.
fn snaps() -> Vec<(String, Option<SnapOptions>)> {
    let v = std::env::var("SNAP").unwrap_or_else(|_| "off".into());
    v.split(',')
        .map(|x| {
            let mut parts = x.split(':');
            let w = parts.next().unwrap_or("off");
            let stay = parts.next().unwrap_or("");
            let rest: Vec<&str> = parts.collect();
            let curvature = rest.contains(&"c");
            let share = rest
                .iter()
                .find_map(|t| t.strip_prefix('s'))
                .map(|v| v.parse::<f64>().expect("SNAP share"));
            if w == "off" || w == "0" {
                return ("".into(), None);
            }
            let mut o = SnapOptions {
                width: w.parse().expect("SNAP width"),
                ..SnapOptions::default()
            };
            if !stay.is_empty() {
                o.stay = stay.parse().expect("SNAP stay");
            }
            o.curvature = curvature;
            if let Some(x) = share {
                o.max_share = x;
            }
            let c = if curvature { ":c" } else { "" };
            (format!(" snap={w}:{}{c}:s{}", o.stay, o.max_share), Some(o))
        })
        .collect()
}
