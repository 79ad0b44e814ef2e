//! A picture sheet of the Princeton segmentation benchmark: one tile per
//! class (its first mesh, or the N-th with `--pick N`), segmented on faces
//! (fan dual graph) by AutoBFG, with the skeleton on top and the class name,
//! mesh id and segment count as a caption:
//!
//! ```text
//! BFG_PSB=/path/to/psb cargo run --release -p bfg-mesh --example psb_gallery [-- --pick N --tile PX]
//! ```
//!
//! Writes `out/psb_gallery.png`. The data folder is `$BFG_PSB`, else
//! `../shared/data/psb`, else `target/psb`; without one the example says so
//! and exits.

use std::path::{Path, PathBuf};

use bfg::FrontKind;
use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::render::{face_colors_from_labels, render, Image, SkeletonOverlay, View};
use bfg_mesh::DualKind;

fn data_dir() -> Option<PathBuf> {
    let candidates = [
        std::env::var_os("BFG_PSB").map(PathBuf::from),
        Some(PathBuf::from("../shared/data/psb")),
        Some(PathBuf::from("target/psb")),
    ];
    candidates
        .into_iter()
        .flatten()
        .find(|d| d.join("classes.csv").is_file())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut pick = 0usize;
    let mut tile = 320u32;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let v = args.next().ok_or(format!("{a} needs a value"))?;
        match a.as_str() {
            "--pick" => pick = v.parse()?,
            "--tile" => tile = v.parse()?,
            _ => return Err(format!("unknown argument {a:?}").into()),
        }
    }
    let Some(dir) = data_dir() else {
        println!("no benchmark data: set BFG_PSB to the folder holding classes.csv");
        return Ok(());
    };
    // classes.csv: `id,class`, ids grouped by class in file order.
    let csv = std::fs::read_to_string(dir.join("classes.csv"))?;
    let mut classes: Vec<(String, Vec<u32>)> = Vec::new();
    for line in csv.lines().skip(1) {
        let Some((id, class)) = line.split_once(',') else {
            continue;
        };
        let id: u32 = id.trim().parse()?;
        match classes.last_mut() {
            Some((c, ids)) if c == class.trim() => ids.push(id),
            _ => classes.push((class.trim().to_string(), vec![id])),
        }
    }
    let cols = 5u32;
    let rows = (classes.len() as u32).div_ceil(cols);
    let mut sheet = Image::new(cols * tile, rows * tile, [255, 255, 255]);
    let view = View {
        width: tile,
        height: tile,
        line_width: 1.5,
        margin: 0.08,
        ..View::default()
    };
    let domain = Domain::Faces(DualKind::Fan);
    let opts = AnalyseOptions {
        domain,
        ..AnalyseOptions::default()
    };
    for (i, (class, ids)) in classes.iter().enumerate() {
        let id = ids[pick.min(ids.len() - 1)];
        let path: PathBuf = dir.join("off").join(format!("{id}.off"));
        let mesh = read_mesh(Path::new(&path), &ReadOptions::default())?;
        let a = analyse(&mesh, &opts);
        let colors = face_colors_from_labels(&a.face_labels(&mesh, domain));
        let kinds = &a.skeleton.kinds;
        let node_colors: Vec<[u8; 3]> = kinds
            .iter()
            .map(|&k| bfg_mesh::write::kind_color(k as u8))
            .collect();
        let node_radii: Vec<f64> = kinds
            .iter()
            .map(|&k| if k == FrontKind::Pipe { 0.0 } else { 3.0 })
            .collect();
        let sk = SkeletonOverlay {
            positions: &a.skeleton.positions,
            edges: &a.skeleton.edges,
            node_colors: Some(&node_colors),
            node_radii: Some(&node_radii),
        };
        let mut img = render(&mesh, &colors, Some(&sk), &view);
        let [tips, junctions, bodies] = a.segmentation.kind_counts();
        let caption = format!("{class} {id}: {} seg", a.segmentation.segment_count());
        img.draw_text(6, 6, &caption, [0, 0, 0], 2);
        // A thin frame between tiles.
        img.fill_rect(0, 0, tile, 1, [200; 3]);
        img.fill_rect(0, 0, 1, tile, [200; 3]);
        let (x, y) = ((i as u32 % cols) * tile, (i as u32 / cols) * tile);
        sheet.blit(&img, i64::from(x), i64::from(y));
        println!(
            "{class:10} {id:3}: {:6} faces, {:2} segments ({tips} tip, {junctions} junction, {bodies} body), {:3} skeleton nodes, {} loops",
            mesh.face_count(),
            a.segmentation.segment_count(),
            a.skeleton.node_count(),
            a.skeleton.loops()
        );
    }
    std::fs::create_dir_all("out")?;
    let out = Path::new("out/psb_gallery.png");
    sheet.write_png(bfg_mesh::write::create(out)?)?;
    println!("wrote {}", out.display());
    Ok(())
}
