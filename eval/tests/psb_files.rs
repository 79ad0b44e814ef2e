//! The mesh adapter's readers on the Princeton benchmark's own files, when
//! the data is present (see `bfg_eval::data`); otherwise each test prints why
//! and passes. The files are found through `bfg_eval::psb::dataset::Dataset`,
//! the one reader of the benchmark's layout.

use std::io;
use std::path::Path;

use bfg_eval::psb::dataset::Dataset;
use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::write::{read_seg, write_seg};

/// The vertex and face counts of an OFF file's header (the first two
/// numbers after `OFF`, comments skipped), read without the mesh reader.
fn off_header_counts(path: &Path) -> (usize, usize) {
    let text = std::fs::read_to_string(path).unwrap();
    let counts: Vec<usize> = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or_default().trim())
        .filter(|l| !l.is_empty())
        .flat_map(|l| {
            l.trim_start_matches("OFF")
                .split_whitespace()
                .map(String::from)
                .collect::<Vec<_>>()
        })
        .take(2)
        .map(|t| t.parse().unwrap())
        .collect();
    (counts[0], counts[1])
}

/// The first model: the vertex and face counts of its OFF header.
#[test]
fn model_1_matches_its_header() {
    let Some(root) = bfg_eval::data::psb_or_skip("model_1_matches_its_header") else {
        return;
    };
    let path = Dataset::open(&root).unwrap().mesh_path(1);
    let (vertices, faces) = off_header_counts(&path);
    let m = read_mesh(&path, &ReadOptions::default()).unwrap();
    assert_eq!(m.vertex_count(), vertices);
    assert!(m.face_count() >= faces);
}

/// The human segmentations of meshes 1–10 (all 380 meshes with
/// `BFG_PSB_ALL=1`) read with the face count from the OFF header, and
/// round-trip through the writer.
#[test]
fn human_segmentations_read_and_round_trip() {
    let Some(root) = bfg_eval::data::psb_or_skip("human_segmentations_read_and_round_trip") else {
        return;
    };
    let data = Dataset::open(&root).unwrap();
    let all = std::env::var_os("BFG_PSB_ALL").is_some();
    let mut files = 0;
    for m in data.meshes.iter().filter(|m| all || m.id <= 10) {
        let (_, faces) = off_header_counts(&data.mesh_path(m.id));
        for path in data.human_paths(m.id).unwrap() {
            let f = std::fs::File::open(&path).unwrap();
            let labels = read_seg(io::BufReader::new(f), &path, Some(faces))
                .unwrap_or_else(|e| panic!("{e}"));
            let mut out = Vec::new();
            write_seg(&mut out, &labels).unwrap();
            assert_eq!(read_seg(&out[..], &path, Some(faces)).unwrap(), labels);
            files += 1;
        }
    }
    eprintln!("read {files} PSB .seg files");
    assert!(files > 0);
}
