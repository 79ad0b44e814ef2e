//! The JSON summaries `bfg info --json` and `bfg segment` write.

use std::path::Path;

use bfg::SegmentMethod;
use bfg_mesh::analyse::{AnalyseOptions, Domain, MeshAnalysis, Method};
use bfg_mesh::report::MeshReport;
use serde_json::{json, Value};

/// The mesh report as JSON.
pub fn report_json(path: &Path, r: &MeshReport) -> Value {
    json!({
        "input": path.display().to_string(),
        "vertices": r.vertices,
        "faces": r.faces,
        "edges": r.edges,
        "components": r.components,
        "genus": r.genus_total(),
        "genus_per_component": r.genus,
        "boundary_edges": r.boundary_edges,
        "non_manifold_edges": r.non_manifold_edges,
        "isolated_vertices": r.isolated_vertices,
        "degenerate_faces": r.degenerate_faces,
        "duplicate_positions": r.duplicate_positions,
    })
}

/// The summary of one `bfg segment` run. `timing` is the seconds of
/// reading the mesh and of the face labels (with `--faces`: the vertex
/// labels carried to faces and the boundary snap, 0 without `--faces`);
/// `None` with `--no-timing`, which writes every timing as 0 (then the
/// output is byte-identical across runs). `seconds` is the analysis',
/// [`MeshAnalysis::seconds`]; `labels_seconds` is not part of it.
pub fn analysis_json(
    path: &Path,
    r: &MeshReport,
    opts: &AnalyseOptions,
    a: &MeshAnalysis,
    timing: Option<(f64, f64)>,
) -> Value {
    let b = &a.analysis.bfg;
    let [lone, caps, pipes, junctions] = b.kind_counts();
    let [tip_parts, junction_parts, body_parts] = a.segmentation.kind_counts();
    let mut v = json!({
        "input": path.display().to_string(),
        "vertices": r.vertices,
        "faces": r.faces,
        "components": r.components,
        "genus": r.genus_total(),
        "boundary_edges": r.boundary_edges,
        "non_manifold_edges": r.non_manifold_edges,
        "domain": match opts.domain {
            Domain::Vertices => "vertices".to_string(),
            Domain::Faces(k) => format!("faces ({} dual)", k.name()),
        },
        "method": opts.method.name(),
        "seed": match opts.method { Method::Topo(s) => Some(s), Method::Auto => None },
        "tips": opts.seeding.tips.name(),
        "segmentation": opts.segment.name(),
        "absorb_junctions": opts.segment == SegmentMethod::AbsorbJunctions,
        "fronts": b.front_count(),
        "junctions": junctions,
        "caps": caps,
        "pipes": pipes,
        "lone": lone,
        "bfg_loops": b.loops(),
        "distill_rounds": a.analysis.distill_rounds,
        "final_is_primer": a.analysis.components.iter().map(|c| c.final_is_primer).collect::<Vec<_>>(),
        "primer_seeds": a.analysis.components.iter().map(|c| c.primer_seed).collect::<Vec<_>>(),
        "segments": a.segmentation.segment_count(),
        "segment_kinds": { "tip": tip_parts, "junction": junction_parts, "body": body_parts },
        "skeleton_nodes": a.skeleton.node_count(),
        "skeleton_edges": a.skeleton.edges().len(),
        "skeleton_loops": a.skeleton.loops(),
    });
    // `seconds` is always present (other programs read it); with
    // `--no-timing` both timings are 0 so the file is byte-identical.
    let (seconds, rs, ls) = match timing {
        Some((rs, ls)) => (a.seconds, rs, ls),
        None => (0.0, 0.0, 0.0),
    };
    v["seconds"] = json!(seconds);
    v["read_seconds"] = json!(rs);
    v["labels_seconds"] = json!(ls);
    v
}
