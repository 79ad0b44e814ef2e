//! Helpers shared by the `bfg` binary's integration tests.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The `bfg` binary under test.
pub fn bfg() -> Command {
    Command::new(env!("CARGO_BIN_EXE_bfg"))
}

/// An empty scratch folder `name` under Cargo's test temp dir.
pub fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes `mesh` as ASCII OFF (the crate has no OFF writer; tests need one).
pub fn write_off(path: &Path, mesh: &bfg_mesh::TriMesh) {
    let mut s = format!("OFF\n{} {} 0\n", mesh.vertex_count(), mesh.face_count());
    for p in mesh.positions() {
        s += &format!("{} {} {}\n", p[0], p[1], p[2]);
    }
    for t in mesh.triangles() {
        s += &format!("3 {} {} {}\n", t[0], t[1], t[2]);
    }
    std::fs::write(path, s).unwrap();
}
