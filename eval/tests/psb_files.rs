//! The mesh adapter's readers on the Princeton benchmark's own files, when
//! the data is present (see `bfg_eval::data`); otherwise each test prints why
//! and passes.

use std::io;

use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::write::{read_seg, write_seg};

/// The first model: the vertex and face counts of its OFF header.
#[test]
fn model_1_matches_its_header() {
    let Some(root) = bfg_eval::data::psb_or_skip("model_1_matches_its_header") else {
        return;
    };
    let path = root.join("off/1.off");
    let text = std::fs::read_to_string(&path).unwrap();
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
    let m = read_mesh(&path, &ReadOptions::default()).unwrap();
    assert_eq!(m.vertex_count(), counts[0]);
    assert!(m.face_count() >= counts[1]);
}

/// The human segmentations of meshes 1–10 (all 380 meshes with
/// `BFG_PSB_ALL=1`) read with the face count from the OFF header, and
/// round-trip through the writer.
#[test]
fn human_segmentations_read_and_round_trip() {
    let Some(root) = bfg_eval::data::psb_or_skip("human_segmentations_read_and_round_trip") else {
        return;
    };
    let mut files = 0;
    for dir in std::fs::read_dir(root.join("seg")).unwrap() {
        let dir = dir.unwrap().path();
        let id = dir.file_name().unwrap().to_str().unwrap().to_string();
        let small = id.parse::<u32>().is_ok_and(|i| i <= 10);
        if !small && std::env::var_os("BFG_PSB_ALL").is_none() {
            continue;
        }
        let off = std::fs::read_to_string(root.join("off").join(format!("{id}.off"))).unwrap();
        let counts = off.lines().nth(1).unwrap();
        let faces: usize = counts.split_whitespace().nth(1).unwrap().parse().unwrap();
        for seg in std::fs::read_dir(&dir).unwrap() {
            let path = seg.unwrap().path();
            let f = std::fs::File::open(&path).unwrap();
            let labels = read_seg(io::BufReader::new(f), Some(faces))
                .unwrap_or_else(|e| panic!("{}", e.with_path(&path)));
            let mut out = Vec::new();
            write_seg(&mut out, &labels).unwrap();
            assert_eq!(read_seg(&out[..], Some(faces)).unwrap(), labels);
            files += 1;
        }
    }
    eprintln!("read {files} PSB .seg files");
    assert!(files > 0);
}
