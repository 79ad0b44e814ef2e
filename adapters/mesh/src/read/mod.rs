//! Mesh readers: OFF, OBJ, PLY and STL into a [`TriMesh`].
//!
//! [`read_mesh`] picks the reader from the file extension; the per-format
//! functions ([`read_off`], [`read_obj`], [`read_ply`], [`read_stl`]) read from
//! any [`BufRead`](std::io::BufRead) and know no path: their errors name the line or byte, and
//! [`read_mesh`] adds the path (callers that open files themselves can do the
//! same with [`MeshError::with_path`]).
//!
//! Every reader guarantees the [`TriMesh`] invariants (indices in range,
//! finite coordinates), fan-triangulates polygons `(v0, v1, v2, v3, …)` into
//! `(v0, v1, v2), (v0, v2, v3), …`, keeps the file's vertex order, and returns
//! a [`MeshError`] — its [`kind`](MeshError::kind), the line (text formats)
//! or byte offset (binary formats) and what was expected — for any malformed
//! input, instead of panicking. Counts from file headers are never trusted for allocation:
//! capacities taken from headers are capped at 2^16 elements, so a header
//! claiming 10^12 vertices fails quickly with "file ends after N of
//! 1000000000000 vertices" instead of allocating.

use std::fs::File;
use std::io::BufReader;
use std::path::Path;

use crate::{MeshError, MeshErrorKind, TriMesh};

pub(crate) mod assemble;
mod block;
mod lex;
mod obj;
mod off;
mod ply;
mod stl;
mod weld;

pub use obj::read_obj;
pub use off::read_off;
pub use ply::read_ply;
pub use stl::read_stl;
pub use weld::weld;

/// Options of [`read_mesh`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ReadOptions {
    /// Merge vertices with bit-identical positions (see [`weld`]).
    /// Default `false`: OFF, OBJ and PLY keep the file's vertices as they are.
    /// STL is always welded, whatever this says, because STL stores every
    /// triangle with its own three corners and has no shared vertices.
    pub weld: bool,
}

/// The extensions [`read_mesh`] understands, lower case, without the dot.
pub const SUPPORTED_EXTENSIONS: [&str; 4] = ["off", "obj", "ply", "stl"];

/// Reads the mesh at `path`, choosing the reader from the extension
/// (`.off`, `.obj`, `.ply`, `.stl`, case-insensitive), then welds it if
/// `opts.weld` is set.
///
/// Cost: one pass over the file, O(V + F) time and memory (plus
/// O(V log V) when welding).
///
/// # Errors
/// A [`MeshError`] naming `path`: of kind [`MeshErrorKind::Io`] if the file
/// cannot be opened or read, [`MeshErrorKind::UnsupportedFormat`] if its
/// extension is not one of the supported ones (the message lists them), or
/// the kind the format reader reports for malformed contents.
///
/// ```
/// use bfg_mesh::read::{read_mesh, ReadOptions};
/// let path = std::env::temp_dir().join("bfg_mesh_doctest_read_mesh.off");
/// std::fs::write(&path, "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n").unwrap();
/// let mesh = read_mesh(&path, &ReadOptions::default()).unwrap();
/// assert_eq!(mesh.triangles(), [[0, 1, 2], [0, 2, 3]]);
/// let err = read_mesh(Path::new("shape.xyz"), &ReadOptions::default()).unwrap_err();
/// assert_eq!(err.kind(), bfg_mesh::MeshErrorKind::UnsupportedFormat);
/// assert!(err.to_string().starts_with("shape.xyz: "));
/// assert!(err.to_string().contains(".off, .obj, .ply, .stl"));
/// # use std::path::Path;
/// # std::fs::remove_file(&path).ok();
/// ```
pub fn read_mesh(path: &Path, opts: &ReadOptions) -> Result<TriMesh, MeshError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .unwrap_or_default();
    if !SUPPORTED_EXTENSIONS.contains(&ext.as_str()) {
        let found = if ext.is_empty() {
            "no extension".to_string()
        } else {
            format!("extension '.{ext}'")
        };
        return Err(MeshError::new(
            MeshErrorKind::UnsupportedFormat,
            None,
            format!("cannot read a mesh from a file with {found}: expected one of .off, .obj, .ply, .stl"),
        )
        .with_path(path));
    }
    let file = File::open(path).map_err(|e| MeshError::io(e).with_path(path))?;
    let reader = BufReader::with_capacity(1 << 16, file);
    let mesh = match ext.as_str() {
        "off" => read_off(reader),
        "obj" => read_obj(reader),
        "ply" => read_ply(reader),
        _ => read_stl(reader),
    }
    .map_err(|e| e.with_path(path))?;
    // STL is welded by its reader already.
    Ok(if opts.weld && ext != "stl" {
        weld(&mesh).0
    } else {
        mesh
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_extension_lists_supported_ones() {
        let e = read_mesh(Path::new("x/mesh.3ds"), &ReadOptions::default()).unwrap_err();
        assert_eq!(e.location(), None);
        assert_eq!(e.kind(), MeshErrorKind::UnsupportedFormat);
        assert_eq!(e.path(), Some(Path::new("x/mesh.3ds")));
        assert!(e.message().contains("'.3ds'"), "{e}");
        assert!(e.message().contains(".off, .obj, .ply, .stl"), "{e}");
        let e = read_mesh(Path::new("x/mesh"), &ReadOptions::default()).unwrap_err();
        assert!(e.message().contains("no extension"), "{e}");
    }

    #[test]
    fn extension_is_case_insensitive_and_weld_applies() {
        let dir = std::env::temp_dir().join(format!("bfg_mesh_read_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("Two.OFF");
        // Two triangles whose shared edge is stored twice.
        std::fs::write(
            &p,
            "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 3 5 4\n",
        )
        .unwrap();
        let raw = read_mesh(&p, &ReadOptions::default()).unwrap();
        assert_eq!(raw.vertex_count(), 6);
        let welded = read_mesh(&p, &ReadOptions { weld: true }).unwrap();
        assert_eq!(welded.vertex_count(), 4);
        assert_eq!(welded.triangles(), [[0, 1, 2], [1, 3, 2]]);
        let e = read_mesh(&dir.join("missing.ply"), &ReadOptions::default()).unwrap_err();
        assert_eq!(e.kind(), MeshErrorKind::Io);
        assert!(std::error::Error::source(&e).is_some());
        // Errors of the format readers get the path, once.
        let bad = dir.join("bad.obj");
        std::fs::write(&bad, "v 0 0 0\nf 1 2 3\n").unwrap();
        let e = read_mesh(&bad, &ReadOptions::default()).unwrap_err();
        assert_eq!(e.path(), Some(bad.as_path()));
        assert_eq!(
            e.to_string(),
            format!(
                "{}:line 2: face 0: vertex index 3 is out of range (the file has 1 vertices)",
                bad.display()
            )
        );
        let bad = dir.join("bad.stl");
        std::fs::write(&bad, "").unwrap();
        let e = read_mesh(&bad, &ReadOptions::default()).unwrap_err();
        assert_eq!(
            (e.kind(), e.path()),
            (MeshErrorKind::Empty, Some(bad.as_path()))
        );
        std::fs::remove_dir_all(&dir).ok();
    }

    mod fuzz {
        use super::*;
        use proptest::prelude::*;

        fn all_readers(bytes: &[u8]) {
            for r in [read_off, read_obj, read_ply, read_stl] {
                if let Ok(m) = r(bytes) {
                    // Whatever is accepted keeps the TriMesh invariants.
                    let n = m.vertex_count();
                    assert!(m.triangles().iter().flatten().all(|&i| (i as usize) < n));
                    assert!(m.positions().iter().flatten().all(|c| c.is_finite()));
                }
            }
        }

        fn valid_files() -> Vec<Vec<u8>> {
            let off = b"OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 3 2 1\n".to_vec();
            let ascii = b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n".to_vec();
            let mut bin = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n".to_vec();
            for c in [0f32, 0., 0., 1., 0., 0., 0., 1., 0.] {
                bin.extend(c.to_le_bytes());
            }
            bin.push(3);
            for i in [0i32, 1, 2] {
                bin.extend(i.to_le_bytes());
            }
            let obj = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf -3 -2 -1\n".to_vec();
            vec![off, ascii, bin, obj]
        }

        #[test]
        fn valid_files_are_valid() {
            let f = valid_files();
            assert_eq!(read_off(&f[0][..]).unwrap().face_count(), 3);
            assert_eq!(read_ply(&f[1][..]).unwrap().face_count(), 1);
            assert_eq!(read_ply(&f[2][..]).unwrap().face_count(), 1);
            assert_eq!(read_obj(&f[3][..]).unwrap().face_count(), 2);
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(400))]

            #[test]
            fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..600)) {
                all_readers(&bytes);
            }

            #[test]
            fn mutated_files_never_panic(
                which in 0usize..4,
                edits in proptest::collection::vec((any::<usize>(), any::<u8>(), 0u8..3), 1..8),
                cut in any::<usize>(),
            ) {
                let mut b = valid_files()[which].clone();
                for (at, byte, kind) in edits {
                    let at = at % (b.len() + 1);
                    match kind {
                        0 if at < b.len() => b[at] = byte,
                        1 => b.insert(at, byte),
                        _ if at < b.len() => { b.remove(at); }
                        _ => {}
                    }
                }
                all_readers(&b);
                let cut = cut % (b.len() + 1);
                all_readers(&b[..cut]);
            }
        }
    }
}
