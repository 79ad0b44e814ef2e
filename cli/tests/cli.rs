//! The `bfg` binary end to end: outputs, JSON keys, errors that name the
//! file without stopping the batch, and byte-identical outputs whatever the
//! thread count.

mod common;
use common::{bfg, scratch, write_off};

use std::path::{Path, PathBuf};

fn inputs(dir: &Path) -> (PathBuf, PathBuf, PathBuf) {
    let off = dir.join("figure.off");
    write_off(&off, &bfg_mesh::shapes::figure(4_000));
    let ply = dir.join("torus.ply");
    let mut f = std::fs::File::create(&ply).unwrap();
    bfg_mesh::write::write_ply(&mut f, &bfg_mesh::shapes::torus(48, 16, 3.0, 1.0)).unwrap();
    let bad = dir.join("broken.off");
    std::fs::write(&bad, "OFF\n4 2 0\n0 0 0\n1 0 0\n").unwrap();
    (off, ply, bad)
}

#[test]
fn help_on_every_command() {
    for args in [
        vec!["--help"],
        vec!["info", "--help"],
        vec!["segment", "--help"],
        vec!["skeleton", "--help"],
        vec!["align", "--help"],
        vec!["align-batch", "--help"],
    ] {
        let out = bfg().args(&args).output().unwrap();
        assert!(out.status.success(), "{args:?}");
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(text.contains("Usage:"), "{args:?}: {text}");
    }
}

#[test]
fn segment_writes_every_output_and_reports_bad_files() {
    let dir = scratch("segment");
    let (off, ply, bad) = inputs(&dir);
    let out_dir = dir.join("out");
    let out = bfg()
        .arg("segment")
        .args([&off, &bad, &ply])
        .arg("-o")
        .arg(&out_dir)
        .arg("--faces")
        .output()
        .unwrap();
    // One bad input: non-zero exit, an error naming it, the others written.
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("broken.off"), "{err}");
    assert!(err.contains("1 of 3 inputs failed"), "{err}");
    for stem in ["figure", "torus"] {
        for ext in ["ply", "skeleton.ply", "json", "seg"] {
            let p = out_dir.join(format!("{stem}.{ext}"));
            assert!(p.is_file(), "{} missing", p.display());
        }
    }
    assert!(!out_dir.join("broken.json").exists());
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("torus.json")).unwrap())
            .unwrap();
    for key in [
        "vertices",
        "faces",
        "components",
        "genus",
        "fronts",
        "junctions",
        "caps",
        "pipes",
        "segments",
        "distill_rounds",
        "seconds",
    ] {
        assert!(json.get(key).is_some(), "key {key} missing");
    }
    assert_eq!(json["genus"], 1);
    assert_eq!(json["faces"], 48 * 16 * 2);
    assert_eq!(json["segmentation"], "refined"); // the default
    assert_eq!(json["absorb_junctions"], false);
    let seg = std::fs::read_to_string(out_dir.join("torus.seg")).unwrap();
    assert_eq!(seg.lines().count(), 48 * 16 * 2);
    // The segmented PLY reads back as the same mesh.
    let back = bfg_mesh::read_mesh(&out_dir.join("figure.ply"), &Default::default()).unwrap();
    assert_eq!(
        back.face_count(),
        bfg_mesh::shapes::figure(4_000).face_count()
    );
}

#[test]
fn outputs_do_not_depend_on_the_thread_count() {
    let dir = scratch("threads");
    let (off, ply, _) = inputs(&dir);
    let mut runs = Vec::new();
    for jobs in ["1", "2"] {
        let o = dir.join(format!("out{jobs}"));
        let st = bfg()
            .args(["segment", "--no-timing", "-j", jobs, "-o"])
            .arg(&o)
            .args([&off, &ply])
            .status()
            .unwrap();
        assert!(st.success());
        runs.push(o);
    }
    for name in [
        "figure.ply",
        "figure.labels",
        "figure.skeleton.ply",
        "figure.json",
        "torus.ply",
        "torus.json",
    ] {
        let a = std::fs::read(runs[0].join(name)).unwrap();
        let b = std::fs::read(runs[1].join(name)).unwrap();
        assert!(a == b, "{name} differs between -j 1 and -j 2");
    }
}

#[test]
fn info_and_skeleton() {
    let dir = scratch("info");
    let (off, ply, bad) = inputs(&dir);
    let out = bfg().args(["info", "--json"]).arg(&ply).output().unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["genus"], 1);
    let out = bfg().arg("info").arg(&bad).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("broken.off") && err.contains("line"), "{err}");

    for ext in ["ply", "obj", "swc"] {
        let o = dir.join(format!("skel.{ext}"));
        let st = bfg()
            .arg("skeleton")
            .arg(&off)
            .arg("-o")
            .arg(&o)
            .status()
            .unwrap();
        assert!(st.success());
        assert!(std::fs::metadata(&o).unwrap().len() > 100);
    }
    let out = bfg()
        .arg("skeleton")
        .arg(&off)
        .arg("-o")
        .arg(dir.join("skel.xyz"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(!dir.join("skel.xyz").exists());
}

/// The refinement flags of decisions D42–D44: accepted together, the
/// perimeter measure gives a segmentation of every vertex, and they
/// conflict with the literal segmentation.
#[test]
fn refine_flags_front_measure_and_fallback() {
    let dir = scratch("refine-flags");
    let mesh = dir.join("figure.off");
    write_off(&mesh, &bfg_mesh::shapes::figure(3_000));
    for extra in [
        vec!["--front-measure", "perimeter", "--free-split-ratio", "1.2"],
        vec!["--split-ratio", "1.3"],
    ] {
        let out = dir.join(extra[0].trim_start_matches('-'));
        let s = bfg()
            .arg("segment")
            .arg(&mesh)
            .arg("-o")
            .arg(&out)
            .args(&extra)
            .output()
            .unwrap();
        assert!(s.status.success(), "{}", String::from_utf8_lossy(&s.stderr));
        let json = std::fs::read_to_string(out.join("figure.json")).unwrap();
        assert!(json.contains("\"segments\""), "{json}");
    }
    let s = bfg()
        .arg("segment")
        .arg(&mesh)
        .args(["-o", "x", "--literal", "--front-measure", "perimeter"])
        .output()
        .unwrap();
    assert!(!s.status.success());
}

/// `--cap-rule` (decisions D61/D62): the default is `geodesic:0.2`, so
/// giving it changes nothing; `sigma` is SPEC §4's seeding, the default
/// under `--literal`; a malformed rule is refused naming the forms.
#[test]
fn cap_rule_flag() {
    let dir = scratch("cap-rule");
    let mesh = dir.join("figure.off");
    write_off(&mesh, &bfg_mesh::shapes::figure(3_000));
    let seg = |name: &str, extra: &[&str]| {
        let out = dir.join(name);
        let s = bfg()
            .arg("segment")
            .arg(&mesh)
            .arg("-o")
            .arg(&out)
            .arg("--no-timing")
            .args(extra)
            .output()
            .unwrap();
        assert!(s.status.success(), "{}", String::from_utf8_lossy(&s.stderr));
        std::fs::read(out.join("figure.json")).unwrap()
    };
    assert_eq!(
        seg("default", &[]),
        seg("geodesic", &["--cap-rule", "geodesic:0.2"])
    );
    assert_eq!(
        seg("literal", &["--literal"]),
        seg("literal-sigma", &["--literal", "--cap-rule", "sigma"])
    );
    seg("persist", &["--cap-rule", "persist:0.15"]);
    let s = bfg()
        .arg("segment")
        .arg(&mesh)
        .args(["-o", "x", "--cap-rule", "geodesic"])
        .output()
        .unwrap();
    assert!(!s.status.success());
    assert!(String::from_utf8_lossy(&s.stderr).contains("geodesic:T"));
}

/// `--faces` writes the library's snapped labels by default (decision
/// D95), as `--snap` does; `--no-snap` the corner majority as it is,
/// `--snap-width` another band; `--snap` with `--no-snap` is refused.
#[test]
fn faces_are_snapped_by_default() {
    use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
    let dir = scratch("snap-flags");
    let mesh_path = dir.join("figure.off");
    let mesh = bfg_mesh::shapes::figure(3_000);
    write_off(&mesh_path, &mesh);
    let mesh = bfg_mesh::read_mesh(&mesh_path, &Default::default()).unwrap();
    let seg = |extra: &[&str]| -> Vec<u32> {
        let out = dir.join(format!("out{}", extra.join("")));
        let s = bfg()
            .arg("segment")
            .arg(&mesh_path)
            .arg("-o")
            .arg(&out)
            .arg("--faces")
            .args(extra)
            .output()
            .unwrap();
        assert!(s.status.success(), "{}", String::from_utf8_lossy(&s.stderr));
        std::fs::read_to_string(out.join("figure.seg"))
            .unwrap()
            .lines()
            .map(|l| l.trim().parse().unwrap())
            .collect()
    };
    let lib = |snap| {
        let o = AnalyseOptions {
            snap,
            ..AnalyseOptions::default()
        };
        analyse(&mesh, &o).face_labels(&mesh, Domain::Vertices)
    };
    let wide = bfg_mesh::snap::SnapOptions {
        width: 1.0,
        ..Default::default()
    };
    // Snapped by default (D95); --no-snap keeps the segmentation's cut.
    assert_eq!(seg(&[]), lib(Some(Default::default())));
    assert_eq!(seg(&["--snap"]), lib(Some(Default::default())));
    assert_eq!(seg(&["--no-snap"]), lib(None));
    assert_ne!(seg(&["--no-snap"]), seg(&[]));
    assert_eq!(seg(&["--snap-width", "1"]), lib(Some(wide)));
    let s = bfg()
        .arg("segment")
        .arg(&mesh_path)
        .args(["-o", "y", "--snap", "--no-snap"])
        .output()
        .unwrap();
    assert!(!s.status.success());
}
