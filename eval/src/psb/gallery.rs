//! The gallery: one segmented mesh with its skeleton per class, tiled into
//! one PNG (for the README), in the style of the dissertation's figures.

use std::path::Path;

use bfg_mesh::analyse::{analyse, AnalyseOptions};
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_render::{render_segmented, Image, View};

use crate::psb::dataset::Dataset;
use crate::psb::error::BenchError;

/// Renders the first mesh of every class of `data` (the lowest id) segmented
/// with `options`, in rows of 5 tiles of `tile × tile` pixels, each with a
/// caption (class, id, segment count) under a title naming `method`, and
/// writes the PNG to `out`.
///
/// Cost: one analysis and one render per class (about a second for the 19
/// classes). A mesh that cannot be read leaves its tile blank with the error
/// in the caption.
///
/// # Errors
/// When `out` cannot be written, or `tile` is 0 (an empty picture).
pub fn write_gallery(
    data: &Dataset,
    options: &AnalyseOptions,
    method: &str,
    tile: u32,
    out: &Path,
) -> Result<(), BenchError> {
    let classes = data.classes();
    let cols = 5u32;
    let rows = (classes.len() as u32).div_ceil(cols).max(1);
    let header = 28;
    let mut sheet = Image::new(cols * tile, rows * tile + header, [255, 255, 255]);
    sheet.draw_text(
        6,
        6,
        &format!("Princeton benchmark, {method}"),
        [0, 0, 0],
        2,
    );
    let view = View {
        width: tile,
        height: tile,
        line_width: 1.5,
        margin: 0.08,
        ..View::default()
    };
    for (i, class) in classes.iter().enumerate() {
        let Some(entry) = data.meshes.iter().find(|m| &m.class == class) else {
            continue;
        };
        let mut img = Image::new(tile, tile, [255, 255, 255]);
        let caption = match read_mesh(&data.mesh_path(entry.id), &ReadOptions::default()) {
            Ok(mesh) => {
                let a = analyse(&mesh, options);
                let faces = a.face_labels(&mesh, options.domain);
                img = render_segmented(&mesh, &faces, &a.skeleton, &view);
                format!(
                    "{class} {}: {} seg",
                    entry.id,
                    a.segmentation.segment_count()
                )
            }
            Err(e) => format!("{class} {}: {e}", entry.id),
        };
        img.draw_text(6, 6, &caption, [0, 0, 0], 2);
        img.fill_rect(0, 0, tile, 1, [200; 3]);
        img.fill_rect(0, 0, 1, tile, [200; 3]);
        let (x, y) = ((i as u32 % cols) * tile, (i as u32 / cols) * tile + header);
        sheet.blit(&img, i64::from(x), i64::from(y));
    }
    let mut bytes = Vec::new();
    sheet
        .write_png(&mut bytes)
        .and_then(|()| std::fs::write(out, &bytes))
        .map_err(|e| BenchError::new(format!("{}: cannot write: {e}", out.display())))
}
