//! Wavefront OBJ writer, with one group (and material) per segment, and the
//! companion MTL file.

use std::io::{self, Write};

use super::checks::{buffered, check_len, invalid_input};
use super::palette::segment_color;
use crate::TriMesh;

/// Writes `mesh` as OBJ without groups: `v x y z` lines then 1-based
/// `f a b c` lines. See [`write_obj_segmented`].
///
/// ```
/// let m = bfg_mesh::TriMesh::new(
///     vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
///     vec![[0, 1, 2]],
/// ).unwrap();
/// let mut out = Vec::new();
/// bfg_mesh::write::write_obj(&mut out, &m).unwrap();
/// assert_eq!(
///     String::from_utf8(out).unwrap(),
///     "# written by bfg-mesh\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
/// );
/// ```
pub fn write_obj(w: impl Write, mesh: &TriMesh) -> io::Result<()> {
    write_obj_segmented(w, mesh, None, None)
}

/// Writes `mesh` as OBJ, grouping faces by segment.
///
/// Output: a `# written by bfg-mesh` comment; `mtllib <mtllib>` if given;
/// all `v x y z` lines (`f64`, shortest round-trip formatting, never in
/// exponent notation); then, with `face_labels`, for each distinct label in
/// increasing order a `g segment_<k>` line (`g segment_unlabelled` for
/// `u32::MAX`, which sorts last), a `usemtl seg_<k>` line (`seg_unlabelled`)
/// when `mtllib` is given, and the segment's faces as 1-based `f a b c`
/// lines in their original order. Without labels, the faces follow the
/// vertices in order. Write the materials with [`write_mtl`] (the caller
/// names the file, usually `<stem>.mtl`, and passes that name here); MeshLab
/// and Blender then colour the segments by [`segment_color`]. Names with
/// spaces are read as several files by some programs; avoid them.
///
/// Cost O(V + F log F) time (a stable sort of face indices by label), O(F)
/// extra memory.
///
/// # Errors
/// `InvalidInput`, before anything is written, if `face_labels` does not have
/// one entry per face or `mtllib` contains a line break. Otherwise any I/O
/// error of `w`.
///
/// ```
/// use bfg_mesh::write::write_obj_segmented;
/// let m = bfg_mesh::TriMesh::new(
///     vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]],
///     vec![[0, 1, 2], [1, 3, 2]],
/// ).unwrap();
/// let mut out = Vec::new();
/// write_obj_segmented(&mut out, &m, Some(&[4, 1]), Some("m.mtl")).unwrap();
/// let text = String::from_utf8(out).unwrap();
/// assert!(text.ends_with("g segment_1\nusemtl seg_1\nf 2 4 3\ng segment_4\nusemtl seg_4\nf 1 2 3\n"));
/// ```
pub fn write_obj_segmented(
    w: impl Write,
    mesh: &TriMesh,
    face_labels: Option<&[u32]>,
    mtllib: Option<&str>,
) -> io::Result<()> {
    if let Some(l) = face_labels {
        check_len("face", l, mesh.face_count())?;
    }
    if let Some(name) = mtllib {
        if name.contains(['\n', '\r']) {
            return Err(invalid_input(format!(
                "the mtllib name {name:?} contains a line break"
            )));
        }
    }
    let mut w = buffered(w);
    w.write_all(b"# written by bfg-mesh\n")?;
    if let Some(name) = mtllib {
        writeln!(w, "mtllib {name}")?;
    }
    for [x, y, z] in mesh.positions() {
        writeln!(w, "v {x} {y} {z}")?;
    }
    let face = |w: &mut dyn Write, t: &[u32; 3]| -> io::Result<()> {
        writeln!(w, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1)
    };
    match face_labels {
        None => {
            for t in mesh.triangles() {
                face(&mut w, t)?;
            }
        }
        Some(labels) => {
            let mut order: Vec<u32> = (0..mesh.face_count() as u32).collect();
            order.sort_by_key(|&f| labels[f as usize]);
            let mut current = None;
            for &f in &order {
                let l = labels[f as usize];
                if current != Some(l) {
                    current = Some(l);
                    writeln!(w, "g segment_{}", Name(l))?;
                    if mtllib.is_some() {
                        writeln!(w, "usemtl seg_{}", Name(l))?;
                    }
                }
                face(&mut w, &mesh.triangles()[f as usize])?;
            }
        }
    }
    w.flush()
}

/// Writes an MTL file with one material `seg_<k>` per distinct label of
/// `labels` (any order, duplicates allowed; pass the face labels), in
/// increasing order, `seg_unlabelled` (grey) for `u32::MAX`. Each material is
/// a flat, non-shiny [`segment_color`]:
///
/// ```text
/// newmtl seg_0
/// Ka 0 0 0
/// Kd 0.901961 0.098039 0.294118
/// Ks 0 0 0
/// d 1
/// illum 1
/// ```
///
/// `Kd` components are `channel / 255` with six decimals. Cost
/// O(n log n) for `n` labels (a sort), O(n) extra memory.
///
/// # Errors
/// Any I/O error of `w`.
///
/// ```
/// let mut out = Vec::new();
/// bfg_mesh::write::write_mtl(&mut out, &[1, 1, 0]).unwrap();
/// let text = String::from_utf8(out).unwrap();
/// assert!(text.contains("newmtl seg_0\n"));
/// assert!(text.contains("newmtl seg_1\n"));
/// ```
pub fn write_mtl(w: impl Write, labels: &[u32]) -> io::Result<()> {
    let mut distinct = labels.to_vec();
    distinct.sort_unstable();
    distinct.dedup();
    let mut w = buffered(w);
    w.write_all(b"# segment colours, written by bfg-mesh\n")?;
    for &l in &distinct {
        let [r, g, b] = segment_color(l).map(|c| f64::from(c) / 255.0);
        writeln!(
            w,
            "\nnewmtl seg_{}\nKa 0 0 0\nKd {r:.6} {g:.6} {b:.6}\nKs 0 0 0\nd 1\nillum 1",
            Name(l)
        )?;
    }
    w.flush()
}

/// A label as used in group and material names.
struct Name(u32);

impl std::fmt::Display for Name {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.0 == u32::MAX {
            f.write_str("unlabelled")
        } else {
            write!(f, "{}", self.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_triangles() -> TriMesh {
        TriMesh::new(
            vec![
                [0.0, 0.0, 0.0],
                [1.5, 0.0, 0.0],
                [1.5, 1.0, 0.0],
                [0.0, 1.0, -0.125],
            ],
            vec![[0, 1, 2], [0, 2, 3]],
        )
        .unwrap()
    }

    fn text(labels: Option<&[u32]>, mtllib: Option<&str>) -> String {
        let mut out = Vec::new();
        write_obj_segmented(&mut out, &two_triangles(), labels, mtllib).unwrap();
        String::from_utf8(out).unwrap()
    }

    const VERTS: &str = "v 0 0 0\nv 1.5 0 0\nv 1.5 1 0\nv 0 1 -0.125\n";

    #[test]
    fn plain_exact() {
        let expected = format!("# written by bfg-mesh\n{VERTS}f 1 2 3\nf 1 3 4\n");
        assert_eq!(text(None, None), expected);
        let mut out = Vec::new();
        write_obj(&mut out, &two_triangles()).unwrap();
        assert_eq!(String::from_utf8(out).unwrap(), expected);
    }

    #[test]
    fn segmented_exact_without_materials() {
        let expected =
            format!("# written by bfg-mesh\n{VERTS}g segment_0\nf 1 3 4\ng segment_2\nf 1 2 3\n");
        assert_eq!(text(Some(&[2, 0]), None), expected);
    }

    #[test]
    fn segmented_exact_with_materials_and_unlabelled() {
        let expected = format!(
            "# written by bfg-mesh\nmtllib two.mtl\n{VERTS}\
             g segment_7\nusemtl seg_7\nf 1 3 4\n\
             g segment_unlabelled\nusemtl seg_unlabelled\nf 1 2 3\n"
        );
        assert_eq!(text(Some(&[u32::MAX, 7]), Some("two.mtl")), expected);
    }

    #[test]
    fn same_label_one_group_in_face_order() {
        let expected = format!("# written by bfg-mesh\n{VERTS}g segment_3\nf 1 2 3\nf 1 3 4\n");
        assert_eq!(text(Some(&[3, 3]), None), expected);
    }

    #[test]
    fn mtl_exact() {
        let mut out = Vec::new();
        write_mtl(&mut out, &[u32::MAX, 1, 0, 1]).unwrap();
        let expected = "# segment colours, written by bfg-mesh\n\
            \nnewmtl seg_0\nKa 0 0 0\nKd 0.901961 0.098039 0.294118\nKs 0 0 0\nd 1\nillum 1\n\
            \nnewmtl seg_1\nKa 0 0 0\nKd 0.235294 0.705882 0.294118\nKs 0 0 0\nd 1\nillum 1\n\
            \nnewmtl seg_unlabelled\nKa 0 0 0\nKd 0.501961 0.501961 0.501961\nKs 0 0 0\nd 1\n\
            illum 1\n";
        assert_eq!(String::from_utf8(out).unwrap(), expected);
    }

    #[test]
    fn reads_back_with_tobj() {
        let dir = std::env::temp_dir().join(format!("bfg-mesh-obj-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let obj = dir.join("two.obj");
        let labels = [5, 2];
        let mut f = std::fs::File::create(&obj).unwrap();
        write_obj_segmented(&mut f, &two_triangles(), Some(&labels), Some("two.mtl")).unwrap();
        let mut f = std::fs::File::create(dir.join("two.mtl")).unwrap();
        write_mtl(&mut f, &labels).unwrap();
        let (models, mats) = tobj::load_obj(&obj, &tobj::LoadOptions::default()).unwrap();
        let mats = mats.unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(models.len(), 2);
        assert_eq!(models[0].name, "segment_2");
        assert_eq!(models[1].name, "segment_5");
        let m0 = &mats[models[0].mesh.material_id.unwrap()];
        assert_eq!(m0.name, "seg_2");
        let kd = m0.diffuse.unwrap();
        assert!((kd[0] - 1.0).abs() < 1e-6 && (kd[2] - 25.0 / 255.0).abs() < 1e-6);
        assert_eq!(models[0].mesh.indices, vec![0, 1, 2]);
    }

    #[test]
    fn errors() {
        let mut out = Vec::new();
        let e =
            write_obj_segmented(&mut out, &two_triangles(), Some(&[1, 2, 3]), None).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::InvalidInput);
        assert_eq!(
            e.to_string(),
            "expected 2 face labels (one per face), got 3"
        );
        let e = write_obj_segmented(&mut out, &two_triangles(), None, Some("a\nb")).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::InvalidInput);
        assert!(out.is_empty());
    }
}
