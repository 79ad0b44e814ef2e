//! Hardening of the `bfg` binary (docs/robustness.md): byte-identical
//! outputs for 1, 2 and 8 threads (`-j` and `RAYON_NUM_THREADS`) and across
//! runs for `segment`, `align-batch` and `network`; the `--max-bytes` and
//! `--max-vertices` guards and their messages.

mod common;
use common::{bfg, scratch, write_off};

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

/// Every file under `dir` (not recursive) with its bytes.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(&p).unwrap())
        })
        .collect()
}

/// The thread settings compared: `-j N` and `RAYON_NUM_THREADS=N`, for
/// 1, 2 and 8, and a repeat of the first.
const SETTINGS: [(&str, &str); 7] = [
    ("-j", "1"),
    ("-j", "2"),
    ("-j", "8"),
    ("env", "1"),
    ("env", "2"),
    ("env", "8"),
    ("-j", "1"),
];

fn threaded(mut c: Command, (how, n): (&str, &str)) -> Command {
    if how == "-j" {
        c.args(["-j", n]);
    } else {
        c.env("RAYON_NUM_THREADS", n);
    }
    c
}

#[test]
fn segment_outputs_are_identical_for_1_2_and_8_threads_and_across_runs() {
    let dir = scratch("hard_segment");
    let meshes = [
        ("figure.off", bfg_mesh::shapes::figure(3_000)),
        ("star.off", bfg_mesh::shapes::star(4, 2_000)),
        ("torus.off", bfg_mesh::shapes::torus(40, 12, 3.0, 1.0)),
    ];
    for (name, m) in &meshes {
        write_off(&dir.join(name), m);
    }
    let mut first: Option<BTreeMap<String, Vec<u8>>> = None;
    for (k, s) in SETTINGS.into_iter().enumerate() {
        let out = dir.join(format!("out{k}"));
        let mut c = bfg();
        c.current_dir(&dir)
            .args(["segment", "--no-timing", "-o"])
            .arg(&out)
            .args(meshes.iter().map(|(n, _)| n));
        let o = threaded(c, s).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let got = files(&out);
        assert!(got.len() >= 3 * meshes.len(), "{:?}", got.keys());
        match &first {
            None => first = Some(got),
            Some(f) => assert!(*f == got, "{s:?} differs from -j 1"),
        }
    }
}

#[test]
fn align_batch_output_is_identical_for_1_2_and_8_threads_and_across_runs() {
    let dir = scratch("hard_align_batch");
    let f = bfg_mesh::shapes::figure(2_000);
    let x = bfg_mesh::align::Transform::from_parts(
        [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
        [0.5, 0.0, 0.0],
    );
    write_off(&dir.join("a.off"), &f);
    write_off(&dir.join("b.off"), &bfg_mesh::align::transform_mesh(&f, &x));
    write_off(&dir.join("c.off"), &bfg_mesh::shapes::star(5, 2_000));
    std::fs::write(
        dir.join("pairs.txt"),
        "a.off b.off\nb.off a.off\nc.off a.off\na.off c.off\n",
    )
    .unwrap();
    let mut first: Option<Vec<u8>> = None;
    for (k, s) in SETTINGS.into_iter().enumerate() {
        let name = format!("r{k}.jsonl");
        let mut c = bfg();
        c.current_dir(&dir).args([
            "align-batch",
            "--no-timing",
            "--pairs",
            "pairs.txt",
            "--out",
            &name,
        ]);
        let o = threaded(c, s).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let got = std::fs::read(dir.join(&name)).unwrap();
        assert_eq!(String::from_utf8_lossy(&got).lines().count(), 4);
        match &first {
            None => first = Some(got),
            Some(f) => assert!(*f == got, "{s:?} differs from -j 1"),
        }
    }
}

/// `bfg network` has no `-j`; RAYON_NUM_THREADS sets its pool. With
/// `--no-timing` every output file, diagnostics.json included, is compared
/// byte for byte.
#[test]
fn network_outputs_are_identical_for_1_2_and_8_threads_and_across_runs() {
    let dir = scratch("hard_network");
    // Three cliques of 6 joined in a ring, and a pendant path.
    let mut t = String::new();
    for c in 0..3 {
        for i in 0..6 {
            for j in i + 1..6 {
                t += &format!("{} {}\n", 6 * c + i, 6 * c + j);
            }
        }
        t += &format!("{} {}\n", 6 * c, (6 * c + 7) % 18);
    }
    t += "17 18\n18 19\n19 20\n";
    std::fs::write(dir.join("net.txt"), t).unwrap();
    let mut first: Option<BTreeMap<String, Vec<u8>>> = None;
    for (k, n) in ["1", "2", "8", "1"].into_iter().enumerate() {
        let out = dir.join(format!("out{k}"));
        let o = bfg()
            .current_dir(&dir)
            .env("RAYON_NUM_THREADS", n)
            .args(["network", "net.txt", "--labels", "--no-timing", "-o"])
            .arg(&out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let got = files(&out);
        assert!(got.contains_key("labels.csv"), "{:?}", got.keys());
        let v: serde_json::Value = serde_json::from_slice(&got["diagnostics.json"]).unwrap();
        assert_eq!(v["summary_seconds"], 0.0, "{v}");
        match &first {
            None => first = Some(got),
            Some(f) => assert!(*f == got, "RAYON_NUM_THREADS={n} differs"),
        }
    }
}

#[test]
fn size_guards_refuse_with_a_clear_message_and_the_batch_goes_on() {
    let dir = scratch("hard_limits");
    write_off(&dir.join("small.off"), &bfg_mesh::shapes::tetrahedron());
    write_off(&dir.join("big.off"), &bfg_mesh::shapes::figure(2_000));
    let size = std::fs::metadata(dir.join("big.off")).unwrap().len();
    let o = bfg()
        .current_dir(&dir)
        .args([
            "segment",
            "--max-bytes",
            "1000",
            "-o",
            "out",
            "small.off",
            "big.off",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains(&format!(
            "big.off: the file is {size} bytes, more than --max-bytes 1000; raise the limit to read it"
        )),
        "{err}"
    );
    assert!(dir.join("out/small.ply").exists());
    let o = bfg()
        .current_dir(&dir)
        .args([
            "skeleton",
            "--max-vertices",
            "100",
            "-o",
            "s.ply",
            "big.off",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    let n = bfg_mesh::shapes::figure(2_000).vertex_count();
    assert!(
        err.contains(&format!(
            "big.off: the mesh has {n} vertices, more than --max-vertices 100; raise the limit to analyse it"
        )),
        "{err}"
    );
    assert!(!dir.join("s.ply").exists());
}
