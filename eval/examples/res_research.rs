//! Research harness for resolution-independent refinement (issue 13): runs
//! AutoBFG once per PSB mesh on the original, its midpoint subdivision and
//! a ¼-faces simplification (env `COARSE`: `uniform`, the default, or
//! `meshopt`; [`bfg_mesh::resample::coarsen`]), caches the graphs and BFGs, then scores each
//! segmentation configuration given on the command line (1 − RI only, the
//! benchmark's per-class-mean rule) on the original faces, with the
//! between-resolution 1 − RI, on all classes and on the two class halves.
//!
//! ```sh
//! cargo run --release -p bfg-eval --example res_research -- literal counted "depth=60" "depth=60,tip_jump=1.6"
//! ```
//! Keys: `depth` (WindowScale::Depth reference; absent = Fronts), `tip_jump`,
//! `tip_min`, `behind`, `ahead`, `thick`, `split_ratio`, `split_window`,
//! `split_min`, `min_fraction`. `literal` is the literal segmentation,
//! `counted` RefineOptions::counted(). Env `LIMIT` = meshes per class.

use bfg::{auto_bfg, segment, Bfg, Csr, RefineOptions, SeedOptions, SegmentMethod, WindowScale};
use bfg_eval::metrics::one_minus_rand_index;
use bfg_eval::psb::dataset::Dataset;
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::resample::{
    coarsen, majority_to_parent, nearest_faces, subdivide_midpoint, Simplifier,
};
use bfg_mesh::write::face_labels_from_vertex_labels;
use bfg_mesh::TriMesh;
use rayon::prelude::*;

struct Res {
    mesh: TriMesh,
    graph: Csr,
    bfg: Bfg,
}

struct Item {
    class: String,
    humans: Vec<Vec<u32>>,
    orig: Res,
    fine: Res,
    parent: Vec<u32>,
    simp: Res,
    /// original face → simplified face
    near: Vec<u32>,
}

fn res(mesh: TriMesh) -> Res {
    let graph = mesh.graph();
    let bfg = auto_bfg(&graph, mesh.positions(), &SeedOptions::default()).bfg;
    Res { mesh, graph, bfg }
}

fn parse(spec: &str) -> SegmentMethod {
    match spec {
        "literal" => return SegmentMethod::Literal,
        "counted" => return SegmentMethod::Refined(RefineOptions::counted()),
        "default" => return SegmentMethod::refined(),
        _ => {}
    }
    let mut o = RefineOptions::counted();
    for kv in spec.split(',') {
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
            "split_window" => o.split_window = f as usize,
            "split_min" => o.split_min_fronts = f as usize,
            "min_fraction" => o.min_fraction = f,
            _ => panic!("unknown key {k}"),
        }
    }
    SegmentMethod::Refined(o)
}

fn labels(r: &Res, m: &SegmentMethod) -> Vec<u32> {
    let s = segment(&r.graph, &r.bfg, m);
    face_labels_from_vertex_labels(&r.mesh, &s.labels)
}

fn human_ri(l: &[u32], humans: &[Vec<u32>]) -> f64 {
    humans
        .iter()
        .map(|h| one_minus_rand_index(l, h))
        .sum::<f64>()
        / humans.len() as f64
}

fn f5(a: &[f64; 5]) -> String {
    a.iter()
        .map(|x| format!("{x:.3}"))
        .collect::<Vec<_>>()
        .join(" ")
}

fn main() {
    let root = bfg_eval::data::locate_psb(None).expect("PSB data");
    let mut data = Dataset::open(&root).expect("dataset");
    if let Ok(n) = std::env::var("LIMIT") {
        data.limit_per_class(n.parse().unwrap());
    }
    let classes = data.classes();
    let coarse = match std::env::var("COARSE").as_deref() {
        Ok("meshopt") => Simplifier::Meshopt,
        Ok("uniform") | Err(_) => Simplifier::Uniform,
        Ok(other) => panic!("COARSE={other}: expected uniform or meshopt"),
    };
    eprintln!("¼ copy by {}", coarse.name());
    let t = std::time::Instant::now();
    let items: Vec<Item> = data
        .meshes
        .par_iter()
        .map(|e| {
            let mesh = read_mesh(&data.mesh_path(e.id), &ReadOptions::default()).unwrap();
            let humans = data.read_humans(e.id, mesh.face_count()).unwrap();
            let sub = subdivide_midpoint(&mesh).unwrap();
            let simp = coarsen(&mesh, mesh.face_count() / 4, coarse);
            let near = nearest_faces(&simp, &mesh);
            Item {
                class: e.class.clone(),
                humans,
                parent: sub.parent,
                fine: res(sub.mesh),
                near,
                simp: res(simp),
                orig: res(mesh),
            }
        })
        .collect();
    let ok = items
        .iter()
        .filter(|i| {
            let (a, b) = (
                bfg_mesh::report::report(&i.orig.mesh),
                bfg_mesh::report::report(&i.simp.mesh),
            );
            b.is_closed_manifold() && a.genus == b.genus
        })
        .count();
    eprintln!(
        "simplified copies closed manifold of the original genus: {ok} of {}",
        items.len()
    );
    eprintln!(
        "prepared {} meshes in {:.1} s",
        items.len(),
        t.elapsed().as_secs_f64()
    );
    let depth = |b: &Bfg| {
        (0..b.front_count())
            .map(|f| b.front_level(f) + 1)
            .max()
            .unwrap_or(0)
    };
    let mut d: Vec<[u32; 3]> = items
        .iter()
        .map(|i| [depth(&i.orig.bfg), depth(&i.fine.bfg), depth(&i.simp.bfg)])
        .collect();
    d.sort_unstable();
    eprintln!(
        "depth (orig, fine, simp) at the median original: {:?}",
        d[d.len() / 2]
    );
    let half = |c: &str| classes.iter().position(|x| x == c).unwrap() % 2;
    println!("config | ALL: ri_o ri_f ri_s res_f res_s | A (even-position classes) the same | B (odd) the same");
    for spec in std::env::args().skip(1) {
        let m = parse(&spec);
        // per mesh: [ri_o, ri_f, ri_s, res_f, res_s]
        let per: Vec<[f64; 5]> = items
            .par_iter()
            .map(|it| {
                let lo = labels(&it.orig, &m);
                let lf = majority_to_parent(&labels(&it.fine, &m), &it.parent, lo.len());
                let ls_c = labels(&it.simp, &m);
                let ls: Vec<u32> = it.near.iter().map(|&g| ls_c[g as usize]).collect();
                [
                    human_ri(&lo, &it.humans),
                    human_ri(&lf, &it.humans),
                    human_ri(&ls, &it.humans),
                    one_minus_rand_index(&lo, &lf),
                    one_minus_rand_index(&lo, &ls),
                ]
            })
            .collect();
        let agg = |keep: &dyn Fn(&str) -> bool| {
            let mut sum = [0.0; 5];
            let mut nc = 0.0;
            for c in classes.iter().filter(|c| keep(c)) {
                let rows: Vec<&[f64; 5]> = items
                    .iter()
                    .zip(&per)
                    .filter(|(it, _)| &it.class == c)
                    .map(|(_, p)| p)
                    .collect();
                if rows.is_empty() {
                    continue;
                }
                nc += 1.0;
                for k in 0..5 {
                    sum[k] += rows.iter().map(|r| r[k]).sum::<f64>() / rows.len() as f64;
                }
            }
            sum.map(|s| s / nc)
        };
        let a = agg(&|_| true);
        let e = agg(&|c| half(c) == 0);
        let o = agg(&|c| half(c) == 1);
        if std::env::var("PERCLASS").is_ok() {
            for c in &classes {
                let r = agg(&|x| x == c);
                println!(
                    "  {c}: {:.3} {:.3} {:.3} {:.3} {:.3}",
                    r[0], r[1], r[2], r[3], r[4]
                );
            }
        }
        println!("{spec} | {} | A {} | B {}", f5(&a), f5(&e), f5(&o));
    }
}
