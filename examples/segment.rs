//! Segments and skeletonises the built-in articulated figure and writes what
//! a person opens in MeshLab or Blender:
//!
//! ```text
//! cargo run --release --example segment [-- SIZE [OUT_DIR]]
//! ```
//!
//! writes `OUT_DIR/figure.ply` (vertices coloured by segment, with an integer
//! `segment` property), `figure.skeleton.ply` (skeleton nodes and edges),
//! `figure.obj` + `figure.mtl` (one group per segment, for Blender),
//! `figure.skeleton.obj`, `figure.swc` and `figure.json`. OUT_DIR defaults to
//! `out/`.

use std::path::PathBuf;

use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
use bfg_mesh::write::{self, Labels, SkeletonData};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let size: usize = match args.next() {
        Some(s) => s
            .parse()
            .map_err(|_| format!("SIZE must be a number, got {s:?}"))?,
        None => 24,
    };
    let dir = PathBuf::from(args.next().unwrap_or_else(|| "out".into()));
    std::fs::create_dir_all(&dir)?;

    let mesh = bfg_mesh::shapes::figure(size);
    let report = bfg_mesh::report::report(&mesh);
    println!("figure(size {size}): {report}");

    let opts = AnalyseOptions::default();
    let a = analyse(&mesh, &opts);
    let b = &a.analysis.bfg;
    let [_, caps, pipes, junctions] = b.kind_counts();
    println!(
        "BFG: {} fronts ({caps} caps, {pipes} pipes, {junctions} junctions), {} distillation rounds, {:.2} ms",
        b.front_count(),
        a.analysis.distill_rounds,
        a.seconds * 1e3
    );
    println!(
        "segments: {} ({:?} tip/junction/body); skeleton: {} nodes, {} loops",
        a.segmentation.segment_count(),
        a.segmentation.kind_counts(),
        a.skeleton.node_count(),
        a.skeleton.loops()
    );

    let labels = &a.segmentation.labels;
    let mut w = write::create(&dir.join("figure.ply"))?;
    write::write_ply_segmented(&mut w, &mesh, Labels::PerVertex(labels))?;
    let faces = a.face_labels(&mesh, Domain::Vertices);
    let mut w = write::create(&dir.join("figure.obj"))?;
    write::write_obj_segmented(&mut w, &mesh, Some(&faces), Some("figure.mtl"))?;
    let mut w = write::create(&dir.join("figure.mtl"))?;
    write::write_mtl(&mut w, &faces)?;

    let kinds: Vec<u8> = a.skeleton.kinds.iter().map(|&k| k as u8).collect();
    let sk = SkeletonData {
        positions: &a.skeleton.positions,
        edges: &a.skeleton.edges,
        kinds: Some(&kinds),
        radii: Some(&a.skeleton.radii),
    };
    write::write_skeleton_ply(&mut write::create(&dir.join("figure.skeleton.ply"))?, &sk)?;
    write::write_skeleton_obj(&mut write::create(&dir.join("figure.skeleton.obj"))?, &sk)?;
    write::write_swc(&mut write::create(&dir.join("figure.swc"))?, &sk)?;
    let summary = serde_json::json!({
        "vertices": report.vertices,
        "faces": report.faces,
        "genus": report.genus_total(),
        "fronts": b.front_count(),
        "caps": caps,
        "pipes": pipes,
        "junctions": junctions,
        "segments": a.segmentation.segment_count(),
        "distill_rounds": a.analysis.distill_rounds,
        "skeleton_loops": a.skeleton.loops(),
    });
    write::write_json_summary(&mut write::create(&dir.join("figure.json"))?, &summary)?;
    println!(
        "wrote {}/figure.{{ply,skeleton.ply,obj,mtl,skeleton.obj,swc,json}}",
        dir.display()
    );
    Ok(())
}
