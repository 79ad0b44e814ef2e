//! Research harness for resolution-independent refinement (issue 13): runs
//! AutoBFG once per PSB mesh on the original, its midpoint subdivision and
//! a ¼-faces simplification (env `QDIV=k` for 1/k of the faces; env `COARSE`: `uniform`, the default, or
//! `meshopt`; [`bfg_mesh::resample::coarsen`]), caches the graphs and BFGs, then scores each
//! segmentation configuration given on the command line with the
//! benchmark's seven metrics (`bfg_eval::metrics`, the per-class-mean rule)
//! on the original faces at each resolution, with the between-resolution
//! 1 − RI, on all classes and on the two class halves.
//!
//! The data folder is found by `bfg_eval::data::locate_psb` (env `BFG_PSB`,
//! then `../shared/data/psb`, then `target/psb`).
//!
//! ```sh
//! cargo run --release -p bfg-eval --example res_research -- literal counted "depth=60" "depth=60,tip_jump=1.6"
//! ```
//! Keys: `depth` (WindowScale::Depth reference; absent = Fronts), `size`
//! (WindowScale::FrontSize reference), `tip_jump`,
//! `tip_min`, `behind`, `ahead`, `thick`, `split_ratio`, `split_window`,
//! `split_min`, `min_fraction`, `free_split` (free_split_ratio), `perimeter`
//! (1: FrontMeasure::Perimeter), `area` (1: FrontMeasure::Area, D90), `limb` (limb_share, D69; 0 = off), `limb_whole` (1: limb_whole), `bridge` (bridge_ratio, D96; 0 = off), `elong` (trimmed_elongation, D100; `inf` = off), `rest` (limb_rest, D101; `inf` = off). `literal` is the literal segmentation,
//! `counted` RefineOptions::counted(), `front_size` RefineOptions::front_size()
//! (the default of D34), `default` RefineOptions::default(); inside a list,
//! `default`, `counted` or `front_size` first sets the base the keys change
//! (otherwise the base is counted()). Env `LIMIT` = meshes per class;
//! `PERCLASS` prints every class; `PERMESH=N` the N meshes whose 4×
//! segmentation differs most, with their literal part counts; `STRUCT` splits
//! the 4×-vs-original difference by whether the literal structure (tip and
//! junction counts) is the same at both resolutions; `TIPS` picks AutoBFG's
//! tip rule (`core`, `vert`, `deepest`), `SEEDRULE` its cap rule
//! (`bfg::CapRule`'s names), `FINALRULE` the final BFG's distillation
//! (`bfg::DistillRule`), `LEVELS` the final BFG's levels (`bfg::LevelRule`: `hops`,
//! `geodesic:K`, D89); `CENTRE=1` seeds one vertex per primer cap (nearest the cap's
//! centroid) and `CENTRE=deepest` only the deepest cap's (experiments).
//! `SNAP=w[:stay[:c][:sX]],…` (`c`: `SnapOptions::curvature`; `sX`: `SnapOptions::max_share` X, D94) scores every configuration once per listed boundary
//! snap ([`bfg_mesh::snap`], band half-width `w` in boundary radii, `0` or
//! `off` = no snap; default `off`) applied to the face labels at every
//! resolution; `SNAPSELF=1` adds the column `self4`, the snap's own
//! 4×-vs-original difference on the same labels (see [`score::self4`]). `DUMP=FILE` writes a per-mesh CSV of every row.
//!
//! The ¼-copy diagnosis (D80, docs/segmentation.md#where-the-quarter-copy-difference-comes-from):
//! every row also has the floor columns `rt`, `slab`, `band`, `band4`,
//! `gband`, the flag `sameq` and the edge-length spread `cv` (see
//! [`score::NAMES`]); `SEEDXFER=1` fills `resx`, the ¼ difference when the ¼
//! copy's BFG is seeded at the original's seeds; `AT=q` points `PERMESH`
//! and `STRUCT` at the ¼ copy instead of the 4×; `NORM=T` (D81, not
//! adopted) segments, at every resolution, a near-uniform simplification
//! to `T` faces of each copy with more faces, the labels carried back by
//! nearest face centroid.
//!
//! Modules: [`config`] (the specs and the environment), [`prepare`] (the
//! three resolutions, made once), [`score`] (one row of figures a mesh and
//! configuration, and their aggregation), [`floor`] (the floor columns),
//! [`diagnose`] (`PERMESH`, `STRUCT`); this file prints.

mod config;
mod diagnose;
mod floor;
mod prepare;
mod score;

use bfg_eval::psb::dataset::Dataset;
use rayon::prelude::*;

use config::{parse, Config};
use score::{aggregate, Row, NAMES};

fn fmt(a: &Row) -> String {
    a.iter()
        .map(|x| format!("{x:.3}"))
        .collect::<Vec<_>>()
        .join(" ")
}

fn main() {
    let cfg = Config::from_env();
    let root = bfg_eval::data::locate_psb(None).expect("PSB data");
    let mut data = Dataset::open(&root).expect("dataset");
    if let Some(n) = cfg.limit {
        data.limit_per_class(n);
    }
    let classes = data.classes();
    eprintln!("1/{} copy by {}", cfg.qdiv, cfg.coarse.name());
    let t = std::time::Instant::now();
    let items = prepare::prepare(&data, &cfg);
    prepare::summary(&items);
    eprintln!(
        "prepared {} meshes in {:.1} s",
        items.len(),
        t.elapsed().as_secs_f64()
    );
    prepare::depths(&items);
    let half = |c: &str| classes.iter().position(|x| x == c).unwrap() % 2;
    println!("columns: {}", NAMES.join(" "));
    let mut dump = cfg
        .dump
        .as_ref()
        .map(|p| std::io::BufWriter::new(std::fs::File::create(p).expect("DUMP file")));
    if let Some(d) = dump.as_mut() {
        use std::io::Write;
        writeln!(d, "config,id,class,{}", NAMES.join(",")).unwrap();
    }
    for (spec, (snap_name, snap)) in std::env::args()
        .skip(1)
        .flat_map(|a| cfg.snaps.iter().map(move |s| (a.clone(), s.clone())))
    {
        let m = parse(&spec);
        let snap = snap.as_ref();
        let per: Vec<Row> = items
            .par_iter()
            .map(|it| score::row(it, &m, snap, cfg.snap_self))
            .collect();
        let spec = format!("{spec}{snap_name}");
        if let Some(d) = dump.as_mut() {
            use std::io::Write;
            for (it, p) in items.iter().zip(&per) {
                let v: Vec<String> = p.iter().map(|x| format!("{x:.5}")).collect();
                writeln!(d, "\"{spec}\",{},{},{}", it.id, it.class, v.join(",")).unwrap();
            }
        }
        if let Some(n) = cfg.per_mesh {
            diagnose::per_mesh(&items, &per, &m, cfg.quarter, n);
        }
        if cfg.structure {
            diagnose::structure(&items, &per, cfg.quarter);
        }
        let agg = |keep: &dyn Fn(&str) -> bool| aggregate(&items, &per, keep);
        let a = agg(&|_| true);
        let e = agg(&|c| half(c) == 0);
        let o = agg(&|c| half(c) == 1);
        println!(
            "{spec}\n  ALL {}\n  A   {}\n  B   {}",
            fmt(&a),
            fmt(&e),
            fmt(&o)
        );
        if cfg.per_class {
            for c in &classes {
                println!("  {c}: {}", fmt(&agg(&|x| x == c)));
            }
        }
    }
}
