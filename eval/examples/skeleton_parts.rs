//! Junction regions and skeleton loops on the Princeton benchmark, at the
//! original resolution and on the 4× midpoint-subdivided copy of every mesh
//! (docs/skeleton.md#junction-regions, #loop-bridges).
//!
//! ```text
//! cargo run --release -p bfg-eval --example skeleton_parts [-- --per-mesh]
//! ```
//!
//! Prints, for junction regions at several factors, `R±1` (the share of a
//! class's meshes whose region count is within 1 of the class mean, averaged
//! over classes) on each half of the classes (A = Airplane, Armadillo,
//! Bird, Chair, Fish, Glasses, Human, Octopus, Table, Vase; B = the other
//! nine) and the mean count; then the same for junction fronts (Table 6.2's
//! J±1), loops = genus with and without loop bridges, and how many meshes
//! keep their counts at 4×. AutoBFG, primal mesh graph, default options.
//! Meshes are read by `bfg_eval::psb::each_mesh::map_meshes`: one that
//! cannot be read is named on stderr and left out. Without the data the
//! example says so and exits.

use bfg::FrontKind;
use bfg_eval::psb::dataset::Dataset;
use bfg_eval::psb::each_mesh::{map_meshes, MeshRow};
use bfg_eval::psb::BenchError;
use bfg_mesh::analyse::{analyse, AnalyseOptions};

const A: [&str; 10] = [
    "Airplane",
    "Armadillo",
    "Bird",
    "Chair",
    "Fish",
    "Glasses",
    "Human",
    "Octopus",
    "Table",
    "Vase",
];
const FACTORS: [f64; 6] = [0.25, 0.5, 1.0, 1.5, 2.0, 3.0];

/// Per resolution: junction fronts, regions per factor, BFG loops,
/// skeleton loops (with bridges).
#[derive(Clone, Debug)]
struct Counts {
    junctions: usize,
    regions: Vec<usize>,
    bfg_loops: usize,
    loops: usize,
}

fn counts(mesh: &bfg_mesh::TriMesh) -> Counts {
    let a = analyse(mesh, &AnalyseOptions::default());
    Counts {
        junctions: a
            .analysis
            .bfg
            .kinds()
            .iter()
            .filter(|k| **k == FrontKind::Junction)
            .count(),
        regions: FACTORS
            .iter()
            .map(|&f| a.skeleton.junction_regions(f).0)
            .collect(),
        bfg_loops: a.analysis.bfg.loops(),
        loops: a.skeleton.loops(),
    }
}

/// `(R±1 on half A, on half B, mean count on A, on B)` of a per-mesh count.
fn halves(rows: &[(String, usize)]) -> (f64, f64, f64, f64) {
    let mut classes: Vec<&str> = rows.iter().map(|r| r.0.as_str()).collect();
    classes.sort();
    classes.dedup();
    let (mut pa, mut pb, mut ma, mut mb, mut na, mut nb) = (0.0, 0.0, 0.0, 0.0, 0, 0);
    for c in classes {
        let v: Vec<f64> = rows
            .iter()
            .filter(|r| r.0 == c)
            .map(|r| r.1 as f64)
            .collect();
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let pm1 =
            100.0 * v.iter().filter(|x| (*x - mean).abs() <= 1.0).count() as f64 / v.len() as f64;
        if A.contains(&c) {
            (pa, ma, na) = (pa + pm1, ma + mean, na + 1);
        } else {
            (pb, mb, nb) = (pb + pm1, mb + mean, nb + 1);
        }
    }
    let (na, nb) = (na.max(1) as f64, nb.max(1) as f64);
    (pa / na, pb / nb, ma / na, mb / nb)
}

fn main() {
    let Some(root) = bfg_eval::data::psb_or_skip("skeleton_parts") else {
        return;
    };
    let per_mesh = std::env::args().any(|a| a == "--per-mesh");
    let data = Dataset::open(&root).unwrap_or_else(|e| panic!("{e}"));
    // Per mesh: the counts at the original and at 4×.
    type Row = MeshRow<(Counts, Counts)>;
    let (rows, errors) = map_meshes(&data, |_, mesh| {
        let fine = bfg_mesh::resample::subdivide_midpoint(mesh)
            .map_err(|err| BenchError::new(err.to_string()))?
            .mesh;
        Ok((counts(mesh), counts(&fine)))
    });
    for e in &errors {
        eprintln!("skipped: {e}");
    }
    if per_mesh {
        println!("id class genus | junctions regions(f=1) bfg_loops loops | same at 4x");
        for r in &rows {
            let (c, f) = &r.value;
            println!(
                "{} {} {:?} | {} {} {} {} | {} {} {} {}",
                r.id,
                r.class,
                r.genus,
                c.junctions,
                c.regions[2],
                c.bfg_loops,
                c.loops,
                f.junctions,
                f.regions[2],
                f.bfg_loops,
                f.loops
            );
        }
    }
    println!(
        "{} meshes; A = {}; B = the other classes\n",
        rows.len(),
        A.join(", ")
    );
    println!("| count | ±1 A | ±1 B | mean A | mean B | ±1 A at 4x | ±1 B at 4x | same at 4x | within 1 at 4x |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    let line = |name: String, pick: &dyn Fn(&Counts) -> usize| {
        let orig: Vec<(String, usize)> = rows
            .iter()
            .map(|r| (r.class.clone(), pick(&r.value.0)))
            .collect();
        let fine: Vec<(String, usize)> = rows
            .iter()
            .map(|r| (r.class.clone(), pick(&r.value.1)))
            .collect();
        let (a, b, ma, mb) = halves(&orig);
        let (fa, fb, _, _) = halves(&fine);
        let same = rows
            .iter()
            .filter(|r| pick(&r.value.0) == pick(&r.value.1))
            .count();
        let near = rows
            .iter()
            .filter(|r| pick(&r.value.0).abs_diff(pick(&r.value.1)) <= 1)
            .count();
        println!("| {name} | {a:.1} | {b:.1} | {ma:.2} | {mb:.2} | {fa:.1} | {fb:.1} | {same} | {near} |");
    };
    line("junction fronts (J)".into(), &|c| c.junctions);
    for (k, f) in FACTORS.iter().enumerate() {
        line(format!("regions, factor {f}"), &|c| c.regions[k]);
    }
    let known: Vec<&Row> = rows.iter().filter(|r| r.genus.is_some()).collect();
    let agree = |pick: &dyn Fn(&Row) -> usize| {
        known
            .iter()
            .filter(|r| r.genus == Some(pick(r) as u32))
            .count()
    };
    println!(
        "\nloops = genus ({} meshes of known genus): BFG {} (4x {}), skeleton with loop bridges {} (4x {})",
        known.len(),
        agree(&|r| r.value.0.bfg_loops),
        agree(&|r| r.value.1.bfg_loops),
        agree(&|r| r.value.0.loops),
        agree(&|r| r.value.1.loops)
    );
    let misses: Vec<u32> = known
        .iter()
        .filter(|r| r.genus != Some(r.value.0.loops as u32))
        .map(|r| r.id)
        .collect();
    println!("skeleton misses: {misses:?}");
}
