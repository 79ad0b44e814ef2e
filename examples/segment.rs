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
//! `figure.skeleton.obj`, `figure.swc`, `figure.json` and `figure.png` (a
//! picture of the segmentation and skeleton). OUT_DIR defaults to `out/`.

use std::path::PathBuf;

use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
use bfg_mesh::write::{self, Labels, SkeletonData};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let size: usize = match args.next() {
        Some(s) => s
            .parse()
            .map_err(|_| format!("SIZE must be a number, got {s:?}"))?,
        None => 20_000,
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
    let faces = a.face_labels(&mesh, Domain::Vertices);
    let sk = SkeletonData {
        positions: a.skeleton.positions(),
        edges: a.skeleton.edges(),
        kinds: Some(a.skeleton.kinds()),
        radii: Some(a.skeleton.radii()),
    };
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
    let view = bfg_render::View::default();
    let mut img = bfg_render::render_segmented(&mesh, &faces, &a.skeleton, &view);
    let caption = format!(
        "{} segments, {} skeleton nodes",
        a.segmentation.segment_count(),
        a.skeleton.node_count()
    );
    img.draw_text(8, 8, &caption, [0, 0, 0], 2);

    save(&dir.join("figure.ply"), |w| {
        write::write_ply_segmented(w, &mesh, Labels::PerVertex(labels))
    })?;
    save(&dir.join("figure.obj"), |w| {
        write::write_obj_segmented(w, &mesh, Some(&faces), Some("figure.mtl"))
    })?;
    save(&dir.join("figure.mtl"), |w| write::write_mtl(w, &faces))?;
    save(&dir.join("figure.skeleton.ply"), |w| {
        write::write_skeleton_ply(w, &sk)
    })?;
    save(&dir.join("figure.skeleton.obj"), |w| {
        write::write_skeleton_obj(w, &sk)
    })?;
    save(&dir.join("figure.swc"), |w| write::write_swc(w, &sk))?;
    save(&dir.join("figure.json"), |w| {
        write::write_json_summary(w, &summary)
    })?;
    save(&dir.join("figure.png"), |w| img.write_png(w))?;
    println!(
        "wrote {}/figure.{{ply,skeleton.ply,obj,mtl,skeleton.obj,swc,json,png}}",
        dir.display()
    );
    Ok(())
}

/// Creates `path`, writes it with `f` and flushes, so no error is lost.
fn save(
    path: &std::path::Path,
    f: impl FnOnce(&mut std::io::BufWriter<std::fs::File>) -> std::io::Result<()>,
) -> Result<(), Box<dyn std::error::Error>> {
    use std::io::Write;
    let mut w = write::create(path)?;
    f(&mut w)
        .and_then(|()| w.flush())
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(())
}
