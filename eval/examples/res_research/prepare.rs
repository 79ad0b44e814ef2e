//! The meshes at three resolutions — the original, its midpoint
//! subdivision (4×) and a coarsened copy — with their graphs and AutoBFGs,
//! made once and kept for every configuration.

use bfg::{auto_bfg, segment, Bfg, Csr, SegmentMethod};
use bfg_eval::metrics::MeshEvaluator;
use bfg_eval::psb::dataset::Dataset;
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::resample::{coarsen, nearest_faces, subdivide_midpoint, Simplifier};
use bfg_mesh::TriMesh;
use rayon::prelude::*;

use crate::config::Config;

/// One resolution of a mesh, segmented.
pub struct Res {
    /// The mesh segmented: the input, or with `NORM=T` its near-uniform
    /// simplification to `T` faces when it has more.
    pub mesh: TriMesh,
    /// The mesh labels are reported on.
    pub input: TriMesh,
    /// With `NORM`: input face → nearest face of `mesh`.
    pub map: Option<Vec<u32>>,
    pub graph: Csr,
    pub bfg: Bfg,
    /// AutoBFG's final seeds.
    pub seeds: Vec<u32>,
}

/// One benchmark mesh at its three resolutions.
pub struct Item {
    pub id: u32,
    pub class: String,
    pub humans: Vec<Vec<u32>>,
    pub eval: MeshEvaluator,
    pub orig: Res,
    pub fine: Res,
    /// 4× face → original face
    pub parent: Vec<u32>,
    pub simp: Res,
    /// original face → simplified face
    pub near: Vec<u32>,
    /// simplified face → original face (the round trip of `FLOOR`)
    pub back: Vec<u32>,
    /// Env `SEEDXFER`: the ¼ copy's BFG seeded at the original's final
    /// seeds (each moved to the nearest ¼-copy vertex), σ-distilled.
    pub xfer: Option<Res>,
}

impl Item {
    /// The copy `PERMESH` and `STRUCT` compare with the original: the ¼
    /// copy with `AT=q`, else the 4×.
    pub fn other(&self, quarter: bool) -> &Res {
        if quarter {
            &self.simp
        } else {
            &self.fine
        }
    }
}

/// The literal segmentation's part counts `[tip, junction, body]`.
pub fn literal_counts(r: &Res) -> [usize; 3] {
    segment(&r.graph, &r.bfg, &SegmentMethod::Literal).kind_counts()
}

/// The literal structure: tip and junction counts.
pub fn literal_structure(r: &Res) -> [usize; 2] {
    let c = literal_counts(r);
    [c[0], c[1]]
}

/// Reads every mesh of `data` and prepares its three resolutions.
pub fn prepare(data: &Dataset, cfg: &Config) -> Vec<Item> {
    data.meshes
        .par_iter()
        .map(|e| {
            let mesh = read_mesh(&data.mesh_path(e.id), &ReadOptions::default()).unwrap();
            let humans = data.read_humans(e.id, mesh.face_count()).unwrap();
            let sub = subdivide_midpoint(&mesh).unwrap();
            let simp = coarsen(&mesh, mesh.face_count() / cfg.qdiv, cfg.coarse);
            let near = nearest_faces(&simp, &mesh);
            let back = nearest_faces(&mesh, &simp);
            let orig = res(mesh, cfg);
            let eval = MeshEvaluator::with_humans(&orig.input, &humans);
            let xfer = cfg.seed_transfer.then(|| transferred(&orig, &simp));
            Item {
                id: e.id,
                class: e.class.clone(),
                humans,
                parent: sub.parent,
                fine: res(sub.mesh, cfg),
                near,
                back,
                xfer,
                simp: res(simp, cfg),
                eval,
                orig,
            }
        })
        .collect()
}

/// Prints to stderr how many coarse copies are closed manifolds of the
/// original's genus.
pub fn summary(items: &[Item]) {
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
}

/// Prints to stderr the BFG depths (original, 4×, coarse) at the median
/// original.
pub fn depths(items: &[Item]) {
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
}

fn res(input: TriMesh, cfg: &Config) -> Res {
    let (mesh, map) = match cfg.norm {
        Some(t) if input.face_count() > t => {
            let w = coarsen(&input, t, Simplifier::Uniform);
            let map = nearest_faces(&w, &input);
            (w, Some(map))
        }
        _ => (input.clone(), None),
    };
    let graph = mesh.graph();
    let a = auto_bfg(&graph, mesh.positions(), &cfg.seeding);
    let mut bfg = a.bfg;
    if let Some(deepest) = cfg.centre {
        bfg = centre_seeds(&graph, mesh.positions(), deepest).unwrap_or(bfg);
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
pub fn back(r: &Res, l: Vec<u32>) -> Vec<u32> {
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

/// Experiment (`CENTRE`): AutoBFG with one final seed per primer cap, the
/// cap core's vertex nearest the core's centroid (only the deepest cap's
/// with `deepest`). None when the graph is not connected.
fn centre_seeds(g: &Csr, p: &[[f64; 3]], deepest: bool) -> Option<Bfg> {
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
    let one = deepest;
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
