//! `bfg align-bench` end to end: help, a bad data folder, and (when the
//! benchmark data is present) a tiny run.

use std::process::Command;

fn bfg() -> Command {
    Command::new(env!("CARGO_BIN_EXE_bfg"))
}

#[test]
fn help_and_a_bad_data_folder() {
    let out = bfg().args(["align-bench", "--help"]).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("Usage:") && text.contains("--peers"),
        "{text}"
    );
    let out = bfg()
        .args(["align-bench", "--data", "/no/such/psb", "-o"])
        .arg(std::env::temp_dir().join("bfg_align_cli_bad"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("/no/such/psb") && err.contains("no classes.csv"),
        "{err}"
    );
}

#[test]
fn one_mesh_of_bird() {
    let Some(data) = bfg_eval::data::psb_or_skip("align_bench cli") else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("bfg_align_cli_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = bfg()
        .arg("align-bench")
        .arg("--data")
        .arg(&data)
        .args(["--classes", "Bird", "--limit", "1", "-j", "1", "-o"])
        .arg(&dir)
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        text.contains("Alignment benchmark: 1 meshes (0 failed), 1 classes, 3 cases"),
        "{text}"
    );
    assert!(dir.join("errors.md").is_file() && dir.join("curves/iii-Bird.svg").is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}
