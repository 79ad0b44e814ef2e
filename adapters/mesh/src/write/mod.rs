//! Writers: segmented meshes (PLY with colours, OBJ with groups and an MTL
//! file), curve-skeletons (PLY with edges, OBJ with lines, SWC), per-face
//! segment files (`.seg`, the Princeton benchmark's format) and JSON
//! summaries.
//!
//! The writers take plain data (a [`TriMesh`], label slices, a
//! [`SkeletonData`] of slices with [`bfg::FrontKind`] node kinds), so they
//! do not depend on the core's segmentation or skeleton types. Every writer takes any `impl Write`
//! (`&mut File`, `&mut Vec<u8>`…), buffers internally and flushes at the end;
//! [`create`] opens a file with an error that names it.
//!
//! Output bytes are deterministic: no hash-map iteration, no timestamps, and
//! numbers are printed with Rust's shortest round-trip formatting (`f32` in
//! PLY, `f64` in OBJ and SWC). Mismatched inputs (a label slice of the wrong
//! length, an edge to a missing node) are reported as
//! [`std::io::ErrorKind::InvalidInput`] errors before anything is written.
//!
//! Labels are `u32` segment ids; `u32::MAX` means unlabelled (mid grey,
//! written as `-1` where a signed integer is stored).
//!
//! Which viewer shows what: MeshLab shows PLY vertex and face colours, PLY
//! edges and OBJ materials; Blender shows PLY vertex colours (not face
//! colours), OBJ materials (`usemtl` with the MTL file) and OBJ/PLY edges. So
//! for Blender write face segmentations as OBJ + MTL, or as PLY with
//! [`Labels::PerVertex`].

mod checks;
mod obj;
mod palette;
mod ply;
mod seg;
mod skeleton;

pub use obj::{write_mtl, write_obj, write_obj_segmented};
pub use palette::{segment_color, UNLABELLED_COLOR};
pub use ply::{write_ply, write_ply_segmented, write_ply_with, Labels, PlyOptions};
pub use seg::{read_seg, write_seg};
pub use skeleton::{
    kind_code, kind_color, swc_type, write_skeleton_obj, write_skeleton_ply, write_swc,
    SkeletonData,
};

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::Path;

use crate::{MeshError, MeshErrorKind, TriMesh};

/// Face labels from vertex labels: each face takes the label held by at least
/// two of its three corners; when all three differ, the smallest
/// (docs/segmentation.md#corner-majority). `u32::MAX` (unlabelled) counts like any label, so a face with
/// two unlabelled corners is unlabelled, and one with three different corner
/// labels takes a real label over `u32::MAX`. Cost O(F).
///
/// # Panics
/// If `vertex_labels.len()` differs from `mesh.vertex_count()`.
///
/// ```
/// use bfg_mesh::{write::face_labels_from_vertex_labels, TriMesh};
/// let m = TriMesh::new(
///     vec![[0.0; 3]; 4],
///     vec![[0, 1, 2], [1, 2, 3]],
/// ).unwrap();
/// assert_eq!(face_labels_from_vertex_labels(&m, &[5, 5, 7, 2]), vec![5, 2]);
/// ```
pub fn face_labels_from_vertex_labels(mesh: &TriMesh, vertex_labels: &[u32]) -> Vec<u32> {
    assert_eq!(
        vertex_labels.len(),
        mesh.vertex_count(),
        "face_labels_from_vertex_labels: one label per vertex expected"
    );
    mesh.triangles()
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| vertex_labels[i as usize]);
            if a == b || a == c {
                a
            } else if b == c {
                b
            } else {
                a.min(b).min(c)
            }
        })
        .collect()
}

/// Writes `value` as pretty-printed JSON (two-space indent) followed by a
/// newline. Object keys come out sorted, because this crate keeps
/// `serde_json`'s default `BTreeMap`-backed maps (the `preserve_order`
/// feature is not enabled), so the bytes depend only on the value. Cost
/// O(size of the value).
///
/// # Errors
/// Any I/O error of `w`.
///
/// ```
/// let v = serde_json::json!({"segments": 3, "mesh": "1.off"});
/// let mut out = Vec::new();
/// bfg_mesh::write::write_json_summary(&mut out, &v).unwrap();
/// assert_eq!(
///     String::from_utf8(out).unwrap(),
///     "{\n  \"mesh\": \"1.off\",\n  \"segments\": 3\n}\n"
/// );
/// ```
pub fn write_json_summary(w: impl Write, value: &serde_json::Value) -> io::Result<()> {
    let mut w = BufWriter::new(w);
    serde_json::to_writer_pretty(&mut w, value)?;
    w.write_all(b"\n")?;
    w.flush()
}

/// Creates (or truncates) the file at `path` for writing, buffered.
/// Remember to `flush` the writer (the writers of this module do) — a
/// `BufWriter` dropped unflushed loses its error.
///
/// # Errors
/// A [`MeshError`] of kind [`MeshErrorKind::Io`] naming `path`, without a
/// location, with the I/O error as its source, e.g. when the directory does
/// not exist.
///
/// ```
/// let dir = std::env::temp_dir();
/// let path = dir.join("bfg_mesh_create_doctest.seg");
/// let mut w = bfg_mesh::write::create(&path).unwrap();
/// bfg_mesh::write::write_seg(&mut w, &[0, 1]).unwrap();
/// drop(w);
/// assert_eq!(std::fs::read_to_string(&path).unwrap(), "0\n1\n");
/// std::fs::remove_file(&path).unwrap();
///
/// let bad = dir.join("no such dir").join("x.ply");
/// let err = bfg_mesh::write::create(&bad).unwrap_err();
/// assert!(err.to_string().contains("cannot create"));
/// ```
pub fn create(path: &Path) -> Result<BufWriter<File>, MeshError> {
    match File::create(path) {
        Ok(f) => Ok(BufWriter::new(f)),
        Err(e) => Err(MeshError::new(
            MeshErrorKind::Io,
            None,
            format!("cannot create the file: {e}"),
        )
        .with_source(e)
        .with_path(path)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_triangles() -> TriMesh {
        TriMesh::new(vec![[0.0; 3]; 4], vec![[0, 1, 2], [0, 2, 3]]).unwrap()
    }

    #[test]
    fn majority_vote() {
        let m = TriMesh::new(
            vec![[0.0; 3]; 6],
            vec![
                [0, 1, 2], // 3 3 3 -> 3
                [0, 1, 3], // 3 3 9 -> 3
                [3, 0, 1], // 9 3 3 -> 3 (b == c)
                [0, 3, 4], // 3 9 9 -> 9 (majority beats smaller)
                [0, 3, 5], // 3 9 1 -> 1 (tie -> smallest)
                [5, 4, 3], // 1 9 9 -> 9
            ],
        )
        .unwrap();
        let v = [3, 3, 3, 9, 9, 1];
        assert_eq!(
            face_labels_from_vertex_labels(&m, &v),
            vec![3, 3, 3, 9, 1, 9]
        );
    }

    #[test]
    fn majority_vote_unlabelled() {
        let m = two_triangles();
        let u = u32::MAX;
        // face 0: 4 u u -> u; face 1: 4 u 7 -> 4 (tie: smallest).
        assert_eq!(
            face_labels_from_vertex_labels(&m, &[4, u, u, 7]),
            vec![u, 4]
        );
    }

    #[test]
    #[should_panic(expected = "one label per vertex")]
    fn majority_vote_length_mismatch_panics() {
        face_labels_from_vertex_labels(&two_triangles(), &[0, 1]);
    }

    #[test]
    fn json_keys_sorted_regardless_of_insertion_order() {
        let mut map = serde_json::Map::new();
        map.insert("zeta".into(), 1.into());
        map.insert("alpha".into(), serde_json::json!([1.5, null]));
        map.insert("mid".into(), serde_json::json!({"b": true, "a": "x"}));
        let mut out = Vec::new();
        write_json_summary(&mut out, &serde_json::Value::Object(map)).unwrap();
        let expected = "{\n  \"alpha\": [\n    1.5,\n    null\n  ],\n  \"mid\": {\n    \"a\": \"x\",\n    \"b\": true\n  },\n  \"zeta\": 1\n}\n";
        assert_eq!(String::from_utf8(out).unwrap(), expected);
    }

    #[test]
    fn create_names_the_path() {
        let bad = std::env::temp_dir()
            .join("bfg-mesh-no-such-dir-7f3a")
            .join("out.ply");
        let err = create(&bad).unwrap_err();
        assert_eq!(err.path(), Some(bad.as_path()));
        assert_eq!((err.kind(), err.location()), (MeshErrorKind::Io, None));
        assert!(std::error::Error::source(&err).is_some());
        assert!(err.to_string().starts_with(&bad.display().to_string()));
    }
}
