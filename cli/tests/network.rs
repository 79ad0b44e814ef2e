//! `bfg network` end to end on small files written here, and on the shared
//! networks when present.

use std::path::{Path, PathBuf};
use std::process::Command;

fn bfg() -> Command {
    Command::new(env!("CARGO_BIN_EXE_bfg"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("bfg-net-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Two 4-cycles joined by a path of four inner vertices (12 vertices, 13 edges).
fn write_input(dir: &Path) -> PathBuf {
    let mut t = String::from("# test\n");
    for (a, b) in [
        ("a", "b"),
        ("b", "c"),
        ("c", "d"),
        ("d", "a"),
        ("d", "p1"),
        ("p1", "p2"),
        ("p2", "p3"),
        ("p3", "p4"),
        ("p4", "w"),
        ("w", "x"),
        ("x", "y"),
        ("y", "z"),
        ("z", "w"),
    ] {
        t.push_str(&format!("{a} {b}\n"));
    }
    let p = dir.join("g.txt");
    std::fs::write(&p, t).unwrap();
    p
}

#[test]
fn network_writes_every_output() {
    let d = tmp("all");
    let input = write_input(&d);
    let out = d.join("out");
    let o = bfg()
        .arg("network")
        .arg(&input)
        .arg("-o")
        .arg(&out)
        .arg("--labels")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let labels = std::fs::read_to_string(out.join("labels.csv")).unwrap();
    let mut lines = labels.lines();
    assert_eq!(lines.next(), Some("vertex,front,segment,site"));
    let ids: Vec<&str> = lines.map(|l| l.split(',').next().unwrap()).collect();
    assert_eq!(ids.len(), 12);
    assert_eq!(&ids[..3], &["a", "b", "c"]); // the input's own ids, first appearance
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("diagnostics.json")).unwrap())
            .unwrap();
    assert_eq!(j["vertices"], 12);
    assert_eq!(j["edges"], 13);
    assert!(j["modularity"]["sites"].is_number());
    assert!(j["warning"].is_null());
    let g = std::fs::read_to_string(out.join("summary.graphml")).unwrap();
    for k in [
        "attr.name=\"size\"",
        "attr.name=\"kind\"",
        "attr.name=\"level\"",
        "attr.name=\"weight\"",
    ] {
        assert!(g.contains(k), "{k}");
    }
    // The written GraphML reads back; the labelled input has the three labels.
    let lab = std::fs::read_to_string(out.join("labelled.graphml")).unwrap();
    assert!(lab.contains("attr.name=\"bfg_site\"") && lab.contains("<node id=\"a\">"));
    assert!(std::fs::read_to_string(out.join("summary.svg"))
        .unwrap()
        .contains("<circle"));
    // Byte-identical on a second run.
    let out2 = d.join("out2");
    assert!(bfg()
        .arg("network")
        .arg(&input)
        .arg("-o")
        .arg(&out2)
        .status()
        .unwrap()
        .success());
    for f in [
        "labels.csv",
        "summary.graphml",
        "segments.graphml",
        "fronts.graphml",
        "summary.svg",
    ] {
        assert_eq!(
            std::fs::read(out.join(f)).unwrap(),
            std::fs::read(out2.join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn network_sweep_and_sites() {
    let d = tmp("sweep");
    let input = write_input(&d);
    let o = bfg()
        .arg("network")
        .arg(&input)
        .arg("-o")
        .arg(d.join("s"))
        .arg("--sweep")
        .output()
        .unwrap();
    assert!(o.status.success());
    let sw = std::fs::read_to_string(d.join("s/sweep.csv")).unwrap();
    assert!(sw.starts_with("beta,sites,q\n2,"));
    let o = bfg()
        .arg("network")
        .arg(&input)
        .arg("-o")
        .arg(d.join("k"))
        .args(["--sites", "1"])
        .output()
        .unwrap();
    assert!(o.status.success());
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("k/diagnostics.json")).unwrap())
            .unwrap();
    assert_eq!(j["site_rule"]["target_sites"], 1);
    // --beta and --sweep exclude each other.
    assert!(!bfg()
        .arg("network")
        .arg(&input)
        .arg("-o")
        .arg(d.join("x"))
        .args(["--beta", "3", "--sweep"])
        .status()
        .unwrap()
        .success());
}

#[test]
fn network_bad_input_names_file_and_line() {
    let d = tmp("bad");
    let p = d.join("bad.graphml");
    std::fs::write(
        &p,
        "<graphml><graph>\n<node id=\"a\"/>\n<edge source=\"a\" target=\"b\"/></graph></graphml>",
    )
    .unwrap();
    let o = bfg()
        .arg("network")
        .arg(&p)
        .arg("-o")
        .arg(d.join("o"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("bad.graphml: line 3") && e.contains("dangling"),
        "{e}"
    );
}

#[test]
fn network_small_world_warns() {
    let base =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/data/networks/karate.graphml");
    if !base.is_file() {
        eprintln!("skipped (cli network karate): no ../shared/data/networks");
        return;
    }
    let d = tmp("karate");
    let o = bfg()
        .arg("network")
        .arg(&base)
        .arg("-o")
        .arg(d.join("o"))
        .output()
        .unwrap();
    assert!(o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("warning:") && e.contains("Leiden"), "{e}");
    let labels = std::fs::read_to_string(d.join("o/labels.csv")).unwrap();
    assert_eq!(labels.lines().count(), 35);
}
