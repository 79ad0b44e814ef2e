//! Table 6.2's junction-front consistency (J±1) of the product's final BFG
//! under several distillation rules of the final BFG, on the Princeton
//! benchmark, without the rest of `psb-bench` (docs/skeleton.md#part-consistency).
//!
//! ```text
//! cargo run --release -p bfg-eval --example skeleton_junctions -- sigma relative:0.1 [--per-mesh] [--trace ID]
//! ```
//!
//! Seeds as the product does (`SeedOptions::refined()`: primer, geodesic
//! caps τ = 0.2, core tips) on the primal mesh graph; each argument that
//! parses as a [`bfg::DistillRule`] is one final distillation. Prints per
//! class and for ALL and the two halves (A = Airplane, Armadillo, Bird,
//! Chair, Fish, Glasses, Human, Octopus, Table, Vase — the even classes in
//! name order, as `res_research` has them; B = the other nine) J±1 and C±1
//! (as `eval/src/psb/skeleton_tables.rs` computes them), the mean
//! junction-front count, and the BFG's loops = genus. `--per-mesh` lists
//! every mesh's junctions, caps and rounds under each rule; `--trace ID`
//! prints mesh ID's distillation trace under each rule. `--full` runs the
//! whole analysis (`bfg_mesh::analyse`, the default options with the rule's
//! distillation) instead of the BFG alone, and adds R±1 (junction regions),
//! skeleton loops with loop bridges and Table 6.1's % inside, as
//! `bfg psb-bench` measures them (about 4× slower). Env `LIMIT` = meshes
//! per class; `LEVELS` the final BFG's levels (`bfg::LevelRule`, D89).
//! Meshes are read by `bfg_eval::psb::each_mesh::map_meshes`: one that
//! cannot be read is named on stderr and left out. Without the data the
//! example says so and exits.

use bfg::{auto_bfg, Analysis, DistillRule, SeedOptions};
use bfg_eval::inside::InsideTester;
use bfg_eval::psb::dataset::Dataset;
use bfg_eval::psb::each_mesh::map_meshes;
use bfg_eval::psb::skeleton_measures::{inside_count, BfgCounts};
use bfg_eval::psb::skeleton_tables::part_table;
use bfg_eval::psb::skeleton_tables::{halves, inside_table};
use bfg_mesh::analyse::{analyse, AnalyseOptions};

/// One mesh's figures under every rule.
struct PerRule {
    /// Per rule: counts.
    counts: Vec<BfgCounts>,
    /// Per rule, with `--full`: (samples, inside) of Table 6.1.
    inside: Vec<(usize, usize)>,
    /// Per rule: the analysis, kept only for `--trace`.
    traced: Vec<Analysis>,
}

fn counts(a: &Analysis) -> BfgCounts {
    let k = a.bfg.kind_counts();
    BfgCounts {
        fronts: a.bfg.front_count(),
        junctions: k[3],
        caps: k[1],
        distill_rounds: a.distill_rounds,
        loops: a.bfg.loops(),
        bfg_loops: a.bfg.loops(),
        junction_regions: 0,
    }
}

fn main() {
    let Some(root) = bfg_eval::data::psb_or_skip("skeleton_junctions") else {
        return;
    };
    let args: Vec<String> = std::env::args().skip(1).collect();
    let per_mesh = args.iter().any(|a| a == "--per-mesh");
    let full = args.iter().any(|a| a == "--full");
    let trace: Option<u32> = args
        .iter()
        .position(|a| a == "--trace")
        .and_then(|i| args.get(i + 1))
        .map(|s| s.parse().expect("--trace takes a mesh id"));
    let mut rules: Vec<DistillRule> = args.iter().filter_map(|a| a.parse().ok()).collect();
    if rules.is_empty() {
        rules.push(DistillRule::Sigma);
    }
    let mut data = Dataset::open(&root).unwrap_or_else(|e| panic!("{e}"));
    if let Ok(n) = std::env::var("LIMIT") {
        data.limit_per_class(n.parse().expect("LIMIT is a number"));
    }
    let classes = data.classes();
    // Env LEVELS: the final BFG's levels (bfg::LevelRule; `hops` by default).
    let levels: bfg::LevelRule = std::env::var("LEVELS").map_or(Default::default(), |t| {
        t.parse().unwrap_or_else(|e| panic!("LEVELS: {e}"))
    });
    let (rows, errors) = map_meshes(&data, |e, mesh| {
        let g = mesh.graph();
        let mut counts_v = Vec::new();
        let mut inside = Vec::new();
        let mut traced = Vec::new();
        let tester = full.then(|| InsideTester::new(mesh));
        for &rule in &rules {
            let opts = SeedOptions {
                distill: rule,
                levels,
                ..SeedOptions::refined()
            };
            let a = if let Some(tester) = &tester {
                let m = analyse(
                    mesh,
                    &AnalyseOptions {
                        seeding: opts,
                        ..AnalyseOptions::default()
                    },
                );
                counts_v.push(BfgCounts::of(&m));
                let (n, i, _) = inside_count(
                    tester,
                    m.skeleton.positions(),
                    m.skeleton.edges(),
                    mesh.bounding_box_diagonal(),
                );
                inside.push((n, i));
                m.analysis
            } else {
                let a = auto_bfg(&g, mesh.positions(), &opts);
                counts_v.push(counts(&a));
                a
            };
            if trace == Some(e.id) {
                traced.push(a);
            }
        }
        Ok(PerRule {
            counts: counts_v,
            inside,
            traced,
        })
    });
    for e in &errors {
        eprintln!("skipped: {e}");
    }
    let half_a = |c: &str| classes.iter().position(|x| x == c).unwrap_or(0) % 2 == 0;
    for (k, rule) in rules.iter().enumerate() {
        let per: Vec<(&str, BfgCounts)> = rows
            .iter()
            .map(|r| (r.class.as_str(), r.value.counts[k]))
            .collect();
        let t = part_table(&per);
        println!("\n## final distillation {}\n", rule.name());
        let ins = if full {
            inside_table(
                &rows
                    .iter()
                    .map(|r| (r.class.as_str(), r.value.inside[k]))
                    .collect::<Vec<_>>(),
            )
        } else {
            Vec::new()
        };
        println!("| class | half | Avg_J | J±1 | Avg_C | C±1 | Avg_R | R±1 | rounds | % inside |");
        println!("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
        for (i, r) in t.iter().enumerate() {
            let h = if r.class == "ALL" {
                ""
            } else if half_a(&r.class) {
                "A"
            } else {
                "B"
            };
            // Regions and the inside test need the skeleton (--full).
            let (avg_r, r_pm1, pct) = match ins.get(i) {
                Some(x) => (
                    format!("{:.2}", r.avg_r),
                    format!("{:.1}", r.r_pm1),
                    format!("{:.2}", x.pct_inside),
                ),
                None => ("–".into(), "–".into(), "–".into()),
            };
            println!(
                "| {} | {h} | {:.2} | {:.1} | {:.2} | {:.1} | {avg_r} | {r_pm1} | {:.2} | {pct} |",
                r.class, r.avg_j, r.j_pm1, r.avg_c, r.c_pm1, r.rounds
            );
        }
        let (ha, hb) = halves(&t);
        let known = rows.iter().filter(|r| r.genus.is_some()).count();
        let agree = |f: fn(&BfgCounts) -> usize| {
            rows.iter()
                .filter(|r| r.genus == Some(f(&r.value.counts[k]) as u32))
                .count()
        };
        let all = &t[t.len() - 1];
        println!(
            "\n{}: J±1 A {:.1} B {:.1} ALL {:.1}; C±1 A {:.1} B {:.1} ALL {:.1}; BFG loops = genus {}/{known}",
            rule.name(),
            ha.j_pm1,
            hb.j_pm1,
            all.j_pm1,
            ha.c_pm1,
            hb.c_pm1,
            all.c_pm1,
            agree(|c| c.bfg_loops),
        );
        if full {
            println!(
                "{}: R±1 A {:.1} B {:.1} ALL {:.1}; skeleton loops = genus {}/{known}; % inside ALL {:.2}",
                rule.name(),
                ha.r_pm1,
                hb.r_pm1,
                all.r_pm1,
                agree(|c| c.loops),
                ins[ins.len() - 1].pct_inside
            );
        }
    }
    if per_mesh {
        println!("\nid class | per rule: junctions caps rounds");
        for r in &rows {
            let cells: Vec<String> = r
                .value
                .counts
                .iter()
                .map(|c| format!("{} {} {}", c.junctions, c.caps, c.distill_rounds))
                .collect();
            println!("{} {} | {}", r.id, r.class, cells.join(" | "));
        }
    }
    for r in rows.iter().filter(|r| !r.value.traced.is_empty()) {
        for (rule, a) in rules.iter().zip(&r.value.traced) {
            println!("\ntrace of mesh {} under {}:", r.id, rule.name());
            for t in &a.trace {
                let kept: Vec<u32> = t
                    .lengths
                    .iter()
                    .zip(&t.trimmed)
                    .filter(|(_, &c)| !c)
                    .map(|(&l, _)| l)
                    .collect();
                let cut: Vec<u32> = t
                    .lengths
                    .iter()
                    .zip(&t.trimmed)
                    .filter(|(_, &c)| c)
                    .map(|(&l, _)| l)
                    .collect();
                println!(
                    "  round {} group {}: threshold {:.2}; kept {kept:?}; trimmed {cut:?}",
                    t.round, t.group, t.sigma
                );
            }
        }
    }
}
