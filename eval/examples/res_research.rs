//! Research harness for resolution-independent refinement (issue 13): runs
//! AutoBFG once per PSB mesh on the original, its midpoint subdivision and
//! a ¼-faces simplification (env `QDIV=k` for 1/k of the faces; env `COARSE`: `uniform`, the default, or
//! `meshopt`; [`bfg_mesh::resample::coarsen`]), caches the graphs and BFGs, then scores each
//! segmentation configuration given on the command line with the
//! benchmark's seven metrics (`bfg_eval::metrics`, the per-class-mean rule)
//! on the original faces at each resolution, with the between-resolution
//! 1 − RI, on all classes and on the two class halves.
//!
//! ```sh
//! cargo run --release -p bfg-eval --example res_research -- literal counted "depth=60" "depth=60,tip_jump=1.6"
//! ```
//! Keys: `depth` (WindowScale::Depth reference; absent = Fronts), `tip_jump`,
//! `tip_min`, `behind`, `ahead`, `thick`, `split_ratio`, `split_window`,
//! `split_min`, `min_fraction`, `free_split` (free_split_ratio), `perimeter`
//! (1: FrontMeasure::Perimeter), `area` (1: FrontMeasure::Area, D90), `limb` (limb_share, D69; 0 = off), `limb_whole` (1: limb_whole). `literal` is the literal segmentation,
//! `counted` RefineOptions::counted(), `front_size` RefineOptions::front_size()
//! (the default of D34), `default` RefineOptions::default(); inside a list,
//! `default`, `counted` or `front_size` first sets the base the keys change
//! (otherwise the base is counted()). Env `LIMIT` = meshes per class;
//! `PERCLASS` prints every class; `PERMESH=N` the N meshes whose 4×
//! segmentation differs most, with their literal part counts; `STRUCT` splits
//! the 4×-vs-original difference by whether the literal structure (tip and
//! junction counts) is the same at both resolutions; `TIPS` picks AutoBFG's
//! tip rule, `LEVELS` the final BFG's levels (`bfg::LevelRule`: `hops`,
//! `geodesic:K`, D89); `CENTRE=1` seeds one vertex per primer cap (nearest the cap's
//! centroid) and `CENTRE=deepest` only the deepest cap's (experiments).
//! `SNAP=w[:stay[:c]],…` (`c`: `SnapOptions::curvature`) scores every configuration once per listed boundary
//! snap ([`bfg_mesh::snap`], band half-width `w` in boundary radii, `0` or
//! `off` = no snap; default `off`) applied to the face labels at every
//! resolution; `SNAPSELF=1` adds the column `self4`, the snap's own
//! 4×-vs-original difference on the same labels (see [`self4`]). `DUMP=FILE` writes a per-mesh CSV of every row.
//!
//! The ¼-copy diagnosis (D80, docs/segmentation.md#where-the-quarter-copy-difference-comes-from):
//! every row also has the floor columns `rt`, `slab`, `band`, `band4`,
//! `gband`, the flag `sameq` and the edge-length spread `cv` (see
//! [`NAMES`]); `SEEDXFER=1` fills `resx`, the ¼ difference when the ¼
//! copy's BFG is seeded at the original's seeds; `AT=q` points `PERMESH`
//! and `STRUCT` at the ¼ copy instead of the 4×; `NORM=T` (D81, not
//! adopted) segments, at every resolution, a near-uniform simplification
//! to `T` faces of each copy with more faces, the labels carried back by
//! nearest face centroid.

use bfg::{auto_bfg, segment, Bfg, Csr, RefineOptions, SeedOptions, SegmentMethod, WindowScale};
use bfg_eval::metrics::{one_minus_rand_index, MeshEvaluator, Scores};
use bfg_eval::psb::dataset::Dataset;
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::resample::{
    coarsen, majority_to_parent, nearest_faces, subdivide_midpoint, Simplifier,
};
use bfg_mesh::snap::{snap_boundaries, SnapOptions};
use bfg_mesh::write::face_labels_from_vertex_labels;
use bfg_mesh::TriMesh;
use rayon::prelude::*;

struct Res {
    /// The mesh segmented: the input, or with `NORM=T` its near-uniform
    /// simplification to `T` faces when it has more.
    mesh: TriMesh,
    /// The mesh labels are reported on.
    input: TriMesh,
    /// With `NORM`: input face → nearest face of `mesh`.
    map: Option<Vec<u32>>,
    graph: Csr,
    bfg: Bfg,
    /// AutoBFG's final seeds.
    seeds: Vec<u32>,
}

struct Item {
    id: u32,
    class: String,
    humans: Vec<Vec<u32>>,
    eval: MeshEvaluator,
    orig: Res,
    fine: Res,
    parent: Vec<u32>,
    simp: Res,
    /// original face → simplified face
    near: Vec<u32>,
    /// simplified face → original face (the round trip of `FLOOR`)
    back: Vec<u32>,
    /// Env `SEEDXFER`: the ¼ copy's BFG seeded at the original's final
    /// seeds (each moved to the nearest ¼-copy vertex), σ-distilled.
    xfer: Option<Res>,
}

fn res(input: TriMesh) -> Res {
    // Env NORM=T: segment a near-uniform simplification to T faces.
    let norm: Option<usize> = std::env::var("NORM").ok().map(|t| t.parse().unwrap());
    let (mesh, map) = match norm {
        Some(t) if input.face_count() > t => {
            let w = coarsen(&input, t, Simplifier::Uniform);
            let map = nearest_faces(&w, &input);
            (w, Some(map))
        }
        _ => (input.clone(), None),
    };
    let graph = mesh.graph();
    // Env TIPS (core, vert, deepest) picks AutoBFG's tip rule.
    let tips = std::env::var("TIPS").map_or(Default::default(), |t| t.parse().unwrap());
    // Env SEEDRULE picks AutoBFG's cap rule (bfg::CapRule's names).
    let caps = std::env::var("SEEDRULE").map_or(Default::default(), |t| t.parse().unwrap());
    // Env FINALRULE picks the final BFG's distillation (bfg::DistillRule).
    let distill = std::env::var("FINALRULE").map_or(Default::default(), |t| t.parse().unwrap());
    // Env LEVELS picks the final BFG's levels (bfg::LevelRule: hops, geodesic:K).
    let levels = std::env::var("LEVELS").map_or(Default::default(), |t| t.parse().unwrap());
    let opts = SeedOptions {
        tips,
        caps,
        distill,
        levels,
    };
    let a = auto_bfg(&graph, mesh.positions(), &opts);
    let mut bfg = a.bfg;
    if std::env::var("CENTRE").is_ok() {
        bfg = centre_seeds(&graph, mesh.positions()).unwrap_or(bfg);
    }
    Res {
        mesh,
        input,
        map,
        graph,
        bfg,
        seeds: a.final_seeds,
    }
}

/// Face labels of `r.mesh` carried to `r.input`.
fn back(r: &Res, l: Vec<u32>) -> Vec<u32> {
    match &r.map {
        Some(m) => m.iter().map(|&g| l[g as usize]).collect(),
        None => l,
    }
}

/// `SEEDXFER`: the coarse copy's BFG seeded at `from`'s seeds moved to the
/// nearest vertex of `to` (brute force: seeds are few).
fn transferred(from: &Res, to: &TriMesh) -> Res {
    let p = to.positions();
    let mut seeds: Vec<u32> = from
        .seeds
        .iter()
        .map(|&s| {
            let q = from.mesh.positions()[s as usize];
            let d = |v: usize| (0..3).map(|k| (p[v][k] - q[k]).powi(2)).sum::<f64>();
            (0..p.len())
                .min_by(|&a, &b| d(a).total_cmp(&d(b)).then(a.cmp(&b)))
                .unwrap() as u32
        })
        .collect();
    seeds.sort_unstable();
    seeds.dedup();
    let graph = to.graph();
    let s: Vec<usize> = seeds.iter().map(|&v| v as usize).collect();
    let bfg = Bfg::new(&graph, &s).unwrap().distill().bfg;
    Res {
        mesh: to.clone(),
        input: to.clone(),
        map: None,
        graph,
        bfg,
        seeds,
    }
}

/// `FLOOR`: face labels by four equal slabs along the longest side of the
/// original's bounding box (`lo`, `hi` its corners), read at face centroids.
fn slabs(m: &TriMesh, lo: [f64; 3], hi: [f64; 3]) -> Vec<u32> {
    let k = (0..3)
        .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
        .unwrap();
    m.face_centroids()
        .iter()
        .map(|c| (((c[k] - lo[k]) / (hi[k] - lo[k]) * 4.0).floor() as i64).clamp(0, 3) as u32)
        .collect()
}

/// `band`: face labels by five equal bands of BFS level (of the BFS depth)
/// from the vertex nearest `centre`, and that vertex's position.
fn bands(r: &Res, centre: [f64; 3]) -> (Vec<u32>, [f64; 3]) {
    bands_by(r, centre, false)
}

/// [`bands`] by BFS level (`geodesic` false) or Dijkstra distance.
fn bands_by(r: &Res, centre: [f64; 3], geodesic: bool) -> (Vec<u32>, [f64; 3]) {
    let p = r.mesh.positions();
    let d = |v: usize| (0..3).map(|k| (p[v][k] - centre[k]).powi(2)).sum::<f64>();
    let s = (0..p.len())
        .min_by(|&a, &b| d(a).total_cmp(&d(b)).then(a.cmp(&b)))
        .unwrap();
    let dist: Vec<f64> = if geodesic {
        dijkstra(&r.graph, s, p)
    } else {
        let b = Bfg::new(&r.graph, &[s]).unwrap();
        b.levels()
            .iter()
            .map(|&l| {
                if l == u32::MAX {
                    f64::INFINITY
                } else {
                    l as f64 + 0.5
                }
            })
            .collect()
    };
    let far = dist
        .iter()
        .copied()
        .filter(|d| d.is_finite())
        .fold(0.0, f64::max);
    let far = if geodesic { far } else { far + 0.5 };
    let vl: Vec<u32> = dist
        .iter()
        .map(|&d| {
            if d.is_finite() {
                ((d * 5.0 / far) as u32).min(4)
            } else {
                5
            }
        })
        .collect();
    (back(r, face_labels_from_vertex_labels(&r.mesh, &vl)), p[s])
}

/// `cv`: standard deviation over mean of the graph's edge lengths.
fn edge_cv(r: &Res) -> f64 {
    let p = r.input.positions();
    let g = r.input.graph();
    let (mut n, mut s, mut s2) = (0.0, 0.0, 0.0);
    for u in 0..p.len() {
        for &v in g.neighbors_slice(u) {
            if (v as usize) > u {
                let l = (0..3)
                    .map(|k| (p[u][k] - p[v as usize][k]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                n += 1.0;
                s += l;
                s2 += l * l;
            }
        }
    }
    let m = s / n;
    (s2 / n - m * m).max(0.0).sqrt() / m
}

/// Dijkstra distance from `s` with Euclidean edge lengths (`gband`).
fn dijkstra(g: &Csr, s: usize, p: &[[f64; 3]]) -> Vec<f64> {
    use std::cmp::Reverse;
    let mut d = vec![f64::INFINITY; p.len()];
    let mut h = std::collections::BinaryHeap::new();
    d[s] = 0.0;
    h.push(Reverse((0u64, s as u32)));
    while let Some(Reverse((b, u))) = h.pop() {
        let u = u as usize;
        if f64::from_bits(b) > d[u] {
            continue;
        }
        for &v in g.neighbors_slice(u) {
            let v = v as usize;
            let l = (0..3)
                .map(|k| (p[u][k] - p[v][k]).powi(2))
                .sum::<f64>()
                .sqrt();
            if d[u] + l < d[v] {
                d[v] = d[u] + l;
                h.push(Reverse((d[v].to_bits(), v as u32)));
            }
        }
    }
    d
}

fn bbox(m: &TriMesh) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in m.positions() {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

/// Experiment: AutoBFG with one final seed per primer cap, the cap core's
/// vertex nearest the core's centroid. None when the graph is not connected.
fn centre_seeds(g: &Csr, p: &[[f64; 3]]) -> Option<Bfg> {
    let nearest = |vs: &mut dyn Iterator<Item = usize>| {
        let vs: Vec<usize> = vs.collect();
        let mut c = [0.0; 3];
        for &v in &vs {
            for k in 0..3 {
                c[k] += p[v][k] / vs.len() as f64;
            }
        }
        let d = |v: usize| (0..3).map(|k| (p[v][k] - c[k]).powi(2)).sum::<f64>();
        vs.iter()
            .copied()
            .min_by(|&a, &b| d(a).total_cmp(&d(b)).then(a.cmp(&b)))
            .unwrap()
    };
    let s = nearest(&mut (0..p.len()));
    let primer = Bfg::new(g, &[s]).ok()?.distill().bfg;
    if !primer.unreached().is_empty() {
        return None;
    }
    let one = std::env::var("CENTRE").unwrap() == "deepest";
    let deepest = (0..primer.front_count())
        .filter(|&f| primer.kind(f) == bfg::FrontKind::Cap)
        .max_by_key(|&f| (primer.front_level(f), std::cmp::Reverse(f)));
    let seeds: Vec<usize> = (0..primer.front_count())
        .filter(|&f| primer.kind(f) == bfg::FrontKind::Cap && (!one || Some(f) == deepest))
        .map(|f| nearest(&mut primer.core(f).iter().map(|&v| v as usize)))
        .filter(|&v| v != s)
        .collect();
    if seeds.is_empty() {
        return None;
    }
    Some(Bfg::new(g, &seeds).ok()?.distill().bfg)
}

fn parse(spec: &str) -> SegmentMethod {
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

fn labels(r: &Res, m: &SegmentMethod, snap: Option<&SnapOptions>) -> Vec<u32> {
    let s = bfg::segment_with_geometry(&r.graph, &r.bfg, r.mesh.positions(), m);
    let l = face_labels_from_vertex_labels(&r.mesh, &s.labels);
    back(
        r,
        match snap {
            Some(o) => snap_boundaries(&r.mesh, &l, o),
            None => l,
        },
    )
}

/// `SNAPSELF=1`: the snap's own resolution dependence, 1 − RI between the
/// snapped original (`lo`) and the unsnapped original's labels carried to
/// the 4× faces, snapped there and carried back (NaN without the env or a
/// snap). Zero when the snap makes the same cut of the same labels at both
/// resolutions, whatever the BFG does.
fn self4(it: &Item, m: &SegmentMethod, snap: Option<&SnapOptions>, lo: &[u32]) -> f64 {
    let (Some(o), true) = (snap, std::env::var("SNAPSELF").is_ok()) else {
        return f64::NAN;
    };
    let raw = labels(&it.orig, m, None);
    let lifted: Vec<u32> = it.parent.iter().map(|&f| raw[f as usize]).collect();
    let fine = snap_boundaries(&it.fine.mesh, &lifted, o);
    one_minus_rand_index(lo, &majority_to_parent(&fine, &it.parent, lo.len()))
}

/// `SNAP=w[:stay],…`: the snap settings to score (None = unsnapped).
fn snaps() -> Vec<(String, Option<SnapOptions>)> {
    let v = std::env::var("SNAP").unwrap_or_else(|_| "off".into());
    v.split(',')
        .map(|x| {
            let mut parts = x.split(':');
            let w = parts.next().unwrap_or("off");
            let stay = parts.next().unwrap_or("");
            let curvature = parts.next() == Some("c");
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
            let c = if curvature { ":c" } else { "" };
            (format!(" snap={w}:{}{c}", o.stay), Some(o))
        })
        .collect()
}

/// Per mesh: the seven metrics at the original (CD as NaN when undefined),
/// 1 − RI, GCE, LCE of the 4× and ¼ copies, the two between-resolution
/// 1 − RI, the segment count at the original, and three `FLOOR`/`SEEDXFER`
/// figures: `rt` 1 − RI between the original's labels and their round trip
/// to the ¼ copy and back (nearest centroids both ways), `slab` the ¼
/// difference of four geometric slabs, `resx` the ¼ difference when the ¼
/// copy is seeded at the original's seeds (NaN without `SEEDXFER`), `band`
/// the ¼ difference of five bands of BFS levels from the vertex nearest the
/// bounding-box centre (a segmentation as coarse as the BFS metric), and
/// `sameq` 1 when the literal tip and junction counts agree at 1× and ¼,
/// `band4` the 4× difference of those bands, `gband` the ¼ difference of
/// five bands of geodesic (Dijkstra, Euclidean edge lengths) distance from
/// the same point, `cv` the coefficient of variation of the original's edge
/// lengths (0 for a perfectly uniform mesh), and `self4` the snap's own
/// 4×-vs-original difference (`SNAPSELF`).
const NAMES: [&str; 25] = [
    "CD", "HD", "Rm", "Rf", "RI", "GCE", "LCE", "RI4", "GCE4", "LCE4", "RIq", "GCEq", "LCEq",
    "res4", "resq", "segs", "rt", "slab", "resx", "band", "sameq", "band4", "gband", "cv", "self4",
];
const W: usize = NAMES.len();
type Row = [f64; W];

fn segs(l: &[u32]) -> f64 {
    let mut v = l.to_vec();
    v.sort_unstable();
    v.dedup();
    v.len() as f64
}

fn fmt(a: &Row) -> String {
    a.iter()
        .map(|x| format!("{x:.3}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The benchmark's rule: mean over each class's meshes (CD over the meshes
/// where it is defined), then over the classes.
fn aggregate(items: &[Item], per: &[Row], classes: &[String], keep: &dyn Fn(&str) -> bool) -> Row {
    let mut sum = [0.0; W];
    let mut nc = [0.0; W];
    for c in classes.iter().filter(|c| keep(c)) {
        for k in 0..W {
            let v: Vec<f64> = items
                .iter()
                .zip(per)
                .filter(|(it, p)| &it.class == c && !p[k].is_nan())
                .map(|(_, p)| p[k])
                .collect();
            if !v.is_empty() {
                sum[k] += v.iter().sum::<f64>() / v.len() as f64;
                nc[k] += 1.0;
            }
        }
    }
    std::array::from_fn(|k| sum[k] / nc[k])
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
    // Env QDIV: the coarse copy has 1/QDIV of the faces (default 4).
    let qdiv: usize = std::env::var("QDIV").map_or(4, |q| q.parse().unwrap());
    eprintln!("1/{qdiv} copy by {}", coarse.name());
    let t = std::time::Instant::now();
    let items: Vec<Item> = data
        .meshes
        .par_iter()
        .map(|e| {
            let mesh = read_mesh(&data.mesh_path(e.id), &ReadOptions::default()).unwrap();
            let humans = data.read_humans(e.id, mesh.face_count()).unwrap();
            let sub = subdivide_midpoint(&mesh).unwrap();
            let simp = coarsen(&mesh, mesh.face_count() / qdiv, coarse);
            let near = nearest_faces(&simp, &mesh);
            let back = nearest_faces(&mesh, &simp);
            let orig = res(mesh);
            let eval = MeshEvaluator::with_humans(&orig.input, &humans);
            let xfer = std::env::var("SEEDXFER")
                .is_ok()
                .then(|| transferred(&orig, &simp));
            Item {
                id: e.id,
                class: e.class.clone(),
                humans,
                parent: sub.parent,
                fine: res(sub.mesh),
                near,
                back,
                xfer,
                simp: res(simp),
                eval,
                orig,
            }
        })
        .collect();
    let ok = items
        .iter()
        .filter(|i| {
            let (a, b) = (
                bfg_mesh::report::report(&i.orig.input),
                bfg_mesh::report::report(&i.simp.input),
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
    println!("columns: {}", NAMES.join(" "));
    let mut dump = std::env::var("DUMP")
        .ok()
        .map(|p| std::io::BufWriter::new(std::fs::File::create(p).expect("DUMP file")));
    if let Some(d) = dump.as_mut() {
        use std::io::Write;
        writeln!(d, "config,id,class,{}", NAMES.join(",")).unwrap();
    }
    let snaps = snaps();
    for (spec, (snap_name, snap)) in std::env::args()
        .skip(1)
        .flat_map(|a| snaps.iter().map(move |s| (a.clone(), s.clone())))
    {
        let m = parse(&spec);
        let snap = snap.as_ref();
        let per: Vec<Row> = items
            .par_iter()
            .map(|it| {
                let lo = labels(&it.orig, &m, snap);
                let lf = majority_to_parent(&labels(&it.fine, &m, snap), &it.parent, lo.len());
                let ls_c = labels(&it.simp, &m, snap);
                let ls: Vec<u32> = it.near.iter().map(|&g| ls_c[g as usize]).collect();
                let rt: Vec<u32> = it
                    .near
                    .iter()
                    .map(|&g| lo[it.back[g as usize] as usize])
                    .collect();
                let (blo, bhi) = bbox(&it.orig.input);
                let sl_o = slabs(&it.orig.input, blo, bhi);
                let sl_c = slabs(&it.simp.input, blo, bhi);
                let sl_q: Vec<u32> = it.near.iter().map(|&g| sl_c[g as usize]).collect();
                let resx = it.xfer.as_ref().map_or(f64::NAN, |x| {
                    let lx = labels(x, &m, snap);
                    let lx: Vec<u32> = it.near.iter().map(|&g| lx[g as usize]).collect();
                    one_minus_rand_index(&lo, &lx)
                });
                let centre: [f64; 3] = std::array::from_fn(|k| (blo[k] + bhi[k]) / 2.0);
                let (band_o, at) = bands(&it.orig, centre);
                let (band_c, _) = bands(&it.simp, at);
                let band_q: Vec<u32> = it.near.iter().map(|&g| band_c[g as usize]).collect();
                let (band_f, _) = bands(&it.fine, at);
                let band_f = majority_to_parent(&band_f, &it.parent, lo.len());
                let (gband_o, _) = bands_by(&it.orig, at, true);
                let (gband_c, _) = bands_by(&it.simp, at, true);
                let gband_q: Vec<u32> = it.near.iter().map(|&g| gband_c[g as usize]).collect();
                let kc = |r: &Res| {
                    let c = segment(&r.graph, &r.bfg, &SegmentMethod::Literal).kind_counts();
                    [c[0], c[1]]
                };
                let sameq = if kc(&it.orig) == kc(&it.simp) {
                    1.0
                } else {
                    0.0
                };
                let so: Scores = it.eval.evaluate(&lo, &it.humans);
                let sf = it.eval.evaluate(&lf, &it.humans);
                let ss = it.eval.evaluate(&ls, &it.humans);
                [
                    so.cd.unwrap_or(f64::NAN),
                    so.hd,
                    so.rm,
                    so.rf,
                    so.ri,
                    so.gce,
                    so.lce,
                    sf.ri,
                    sf.gce,
                    sf.lce,
                    ss.ri,
                    ss.gce,
                    ss.lce,
                    one_minus_rand_index(&lo, &lf),
                    one_minus_rand_index(&lo, &ls),
                    segs(&lo),
                    one_minus_rand_index(&lo, &rt),
                    one_minus_rand_index(&sl_o, &sl_q),
                    resx,
                    one_minus_rand_index(&band_o, &band_q),
                    sameq,
                    one_minus_rand_index(&band_o, &band_f),
                    one_minus_rand_index(&gband_o, &gband_q),
                    edge_cv(&it.orig),
                    self4(it, &m, snap, &lo),
                ]
            })
            .collect();
        let spec = format!("{spec}{snap_name}");
        if let Some(d) = dump.as_mut() {
            use std::io::Write;
            for (it, p) in items.iter().zip(&per) {
                let v: Vec<String> = p.iter().map(|x| format!("{x:.5}")).collect();
                writeln!(d, "\"{spec}\",{},{},{}", it.id, it.class, v.join(",")).unwrap();
            }
        }
        let agg = |keep: &dyn Fn(&str) -> bool| aggregate(&items, &per, &classes, keep);
        // Env AT=q: PERMESH and STRUCT look at the ¼ copy instead of the 4×.
        let quarter = std::env::var("AT").as_deref() == Ok("q");
        let col = if quarter { 14 } else { 13 };
        fn pick(it: &Item, quarter: bool) -> &Res {
            if quarter {
                &it.simp
            } else {
                &it.fine
            }
        }
        let other = |it| pick(it, quarter);
        if let Ok(n) = std::env::var("PERMESH") {
            // The meshes whose 4× segmentation differs most, with the
            // literal part counts [tip, junction, body] at both resolutions
            // and the segment counts of this configuration.
            let mut order: Vec<usize> = (0..items.len()).collect();
            order.sort_by(|&x, &y| per[y][col].total_cmp(&per[x][col]));
            for &x in order.iter().take(n.parse().unwrap()) {
                let it = &items[x];
                let lit =
                    |r: &Res| segment(&r.graph, &r.bfg, &SegmentMethod::Literal).kind_counts();
                let cnt = |r: &Res| segment(&r.graph, &r.bfg, &m).segment_count();
                println!(
                    "  mesh {} {}: res {:.3} ri_o {:.3} ri_c {:.3} literal {:?} -> {:?} segments {} -> {} seeds {} -> {}",
                    it.id,
                    it.class,
                    per[x][col],
                    per[x][4],
                    per[x][if col == 13 { 7 } else { 10 }],
                    lit(&it.orig),
                    lit(other(it)),
                    cnt(&it.orig),
                    cnt(other(it)),
                    it.orig.seeds.len(),
                    other(it).seeds.len()
                );
            }
        }
        if std::env::var("STRUCT").is_ok() {
            // res_f split by whether the literal structure (tip and junction
            // counts) is the same at both resolutions.
            let same: Vec<bool> = items
                .par_iter()
                .map(|it| {
                    let k = |r: &Res| {
                        let c = segment(&r.graph, &r.bfg, &SegmentMethod::Literal).kind_counts();
                        [c[0], c[1]]
                    };
                    k(&it.orig) == k(other(it))
                })
                .collect();
            let part = |want: bool| {
                let v: Vec<f64> = per
                    .iter()
                    .zip(&same)
                    .filter(|(_, &s)| s == want)
                    .map(|(p, _)| p[col])
                    .collect();
                (
                    v.len(),
                    v.iter().sum::<f64>() / v.len().max(1) as f64,
                    v.iter().sum::<f64>() / per.len() as f64,
                )
            };
            let jf: Vec<bool> = items
                .par_iter()
                .map(|it| {
                    let j = |r: &Res| {
                        segment(&r.graph, &r.bfg, &SegmentMethod::Literal).kind_counts()[1] == 0
                    };
                    j(&it.orig) != j(other(it))
                })
                .collect();
            let jsum: f64 = per
                .iter()
                .zip(&jf)
                .filter(|(_, &x)| x)
                .map(|(p, _)| p[col])
                .sum();
            println!(
                "  junction-free at one resolution only: {} meshes, share of mesh mean res_f {:.3}; mesh mean {:.3}",
                jf.iter().filter(|&&x| x).count(),
                jsum / per.len() as f64,
                per.iter().map(|p| p[col]).sum::<f64>() / per.len() as f64
            );
            let (ns, ms, cs) = part(true);
            let (nd, md, cd) = part(false);
            println!(
                "  same literal tips+junctions: {ns} meshes, mean res_f {ms:.3} (share of mesh mean {cs:.3}); different: {nd}, {md:.3} ({cd:.3})"
            );
        }
        let a = agg(&|_| true);
        let e = agg(&|c| half(c) == 0);
        let o = agg(&|c| half(c) == 1);
        println!(
            "{spec}\n  ALL {}\n  A   {}\n  B   {}",
            fmt(&a),
            fmt(&e),
            fmt(&o)
        );
        if std::env::var("PERCLASS").is_ok() {
            for c in &classes {
                println!("  {c}: {}", fmt(&agg(&|x| x == c)));
            }
        }
    }
}
