//! Renders segmented meshes with their curve-skeletons to PNG:
//!
//! ```text
//! cargo run --release -p bfg-render --example render_figure [-- [--yaw DEG] [--pitch DEG] [--up x|y|z] [--size N] [MESH_FILE ...]]
//! ```
//!
//! The view defaults to [`View::default`] (yaw 35°, pitch 20°, +z up).
//! Without files it segments the built-in articulated figure
//! (`shapes::figure(N)`, N = 20 000 by default: about 2N faces) on its vertices and writes `out/figure.png`.
//! Each MESH_FILE (OFF, OBJ, PLY, STL) is segmented on its faces (fan dual
//! graph) and written to `out/<file stem>.png`. Skeleton nodes are coloured by
//! kind: cap red, junction green, lone purple (pipe nodes get no dot).

use std::path::Path;

use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::{DualKind, TriMesh};
use bfg_render::{render_segmented, Image, Up, View};

/// Segments `mesh` on `domain`, renders it with its skeleton and a caption,
/// and writes `out`.
fn picture(
    mesh: &TriMesh,
    domain: Domain,
    name: &str,
    out: &Path,
    view: &View,
) -> Result<(), Box<dyn std::error::Error>> {
    let opts = AnalyseOptions {
        domain,
        ..AnalyseOptions::default()
    };
    let a = analyse(mesh, &opts);
    let faces = a.face_labels(mesh, domain);
    let start = std::time::Instant::now();
    let mut img: Image = render_segmented(mesh, &faces, &a.skeleton, view);
    let secs = start.elapsed().as_secs_f64();
    let caption = format!(
        "{name}: {} segments, {} skeleton nodes",
        a.segmentation.segment_count(),
        a.skeleton.node_count()
    );
    img.draw_text(8, 8, &caption, [0, 0, 0], 2);
    img.write_png(bfg_mesh::write::create(out)?)?;
    println!(
        "{}: {} faces, {caption}, {:?} tip/junction/body, analysis {:.0} ms, render {:.0} ms",
        out.display(),
        mesh.face_count(),
        a.segmentation.kind_counts(),
        a.seconds * 1e3,
        secs * 1e3
    );
    let mut sizes = vec![0usize; a.segmentation.segment_count()];
    for &l in &faces {
        if let Some(n) = sizes.get_mut(l as usize) {
            *n += 1;
        }
    }
    for (l, (n, kind)) in sizes.iter().zip(&a.segmentation.kinds).enumerate() {
        let c = bfg_mesh::write::segment_color(l as u32);
        println!(
            "  segment {l:2} {:8} {n:7} faces  colour {c:?}",
            kind.name()
        );
    }
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = Path::new("out");
    std::fs::create_dir_all(dir)?;
    let mut view = View::default();
    let mut files = Vec::new();
    let mut size = 20_000;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = |name: &str| args.next().ok_or(format!("{name} needs a value"));
        match arg.as_str() {
            "--yaw" => view.yaw = value("--yaw")?.parse::<f64>()?.to_radians(),
            "--pitch" => view.pitch = value("--pitch")?.parse::<f64>()?.to_radians(),
            "--up" => {
                view.up = match value("--up")?.as_str() {
                    "x" => Up::X,
                    "y" => Up::Y,
                    "z" => Up::Z,
                    other => return Err(format!("--up takes x, y or z, not {other:?}").into()),
                }
            }
            "--size" => size = value("--size")?.parse()?,
            _ => files.push(arg),
        }
    }
    if files.is_empty() {
        let mesh = bfg_mesh::shapes::figure(size);
        picture(
            &mesh,
            Domain::Vertices,
            "figure",
            &dir.join("figure.png"),
            &view,
        )?;
    }
    for f in &files {
        let path = Path::new(f);
        let mesh = read_mesh(path, &ReadOptions::default())?;
        let stem = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("mesh")
            .to_string();
        let out = dir.join(format!("{stem}.png"));
        picture(&mesh, Domain::Faces(DualKind::Fan), &stem, &out, &view)?;
    }
    Ok(())
}
