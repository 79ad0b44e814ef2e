//! The benchmark's meshes with landmarks: the Princeton [`Dataset`] (its
//! `classes.csv` and `off/N.off`) plus `landmarks/N.vts`, whose first column
//! on each line is a 0-based vertex id (the other columns are ignored).
//! Meshes without a landmark file are left out, and so are classes left
//! without meshes (Vase); naming such a class with `--classes` is an error.

use std::path::{Path, PathBuf};

use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::TriMesh;

use crate::psb::dataset::{Dataset, MeshEntry};
use crate::psb::BenchError;

/// `root/landmarks/N.vts` (whether or not it exists). O(1).
///
/// ```
/// let p = bfg_eval::align_bench::dataset::landmarks_path(std::path::Path::new("psb"), 7);
/// assert_eq!(p, std::path::Path::new("psb/landmarks/7.vts"));
/// ```
pub fn landmarks_path(root: &Path, id: u32) -> PathBuf {
    root.join("landmarks").join(format!("{id}.vts"))
}

/// Parses a landmark file: per non-blank line, a 0-based vertex id first
/// (below `vertices`), then anything. `path` names the file in errors.
///
/// # Errors
/// A line whose first field is not a non-negative integer, an id not below
/// `vertices` (each naming the 1-based line), or no landmark at all.
///
/// ```
/// use std::path::Path;
/// let p = Path::new("7.vts");
/// let ids = bfg_eval::align_bench::dataset::parse_vts("  12 0.1 0.2 0.3\n\n3 1 1 1\n", p, 20).unwrap();
/// assert_eq!(ids, vec![12, 3]);
/// let e = bfg_eval::align_bench::dataset::parse_vts("12 0 0 0\n20 0 0 0\n", p, 20).unwrap_err();
/// assert_eq!(e.to_string(), "7.vts:line 2: vertex id 20 is not below the mesh's 20 vertices, found `20 0 0 0`");
/// ```
pub fn parse_vts(text: &str, path: &Path, vertices: usize) -> Result<Vec<u32>, BenchError> {
    let mut ids = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        let Some(first) = line.split_whitespace().next() else {
            continue;
        };
        let bad = |what: String| {
            BenchError::new(format!(
                "{}:line {}: {what}, found `{line}`",
                path.display(),
                i + 1
            ))
        };
        let id: u32 = first
            .parse()
            .map_err(|_| bad("expected a 0-based vertex id first".into()))?;
        if id as usize >= vertices {
            return Err(bad(format!(
                "vertex id {id} is not below the mesh's {vertices} vertices"
            )));
        }
        ids.push(id);
    }
    if ids.is_empty() {
        return Err(BenchError::new(format!(
            "{}: no landmark in the file",
            path.display()
        )));
    }
    Ok(ids)
}

/// The meshes of the alignment benchmark: those of the Princeton dataset
/// that have a landmark file.
#[derive(Clone, Debug)]
pub struct AlignDataset {
    /// The benchmark folder.
    pub root: PathBuf,
    /// The meshes with landmarks, sorted by id.
    pub meshes: Vec<MeshEntry>,
    /// Classes of `classes.csv` (after `--classes`) without any landmark
    /// file, sorted.
    pub without_landmarks: Vec<String>,
}

impl AlignDataset {
    /// Reads `root/classes.csv`, keeps `classes` (all if `None`), drops the
    /// meshes without `landmarks/N.vts`, then keeps the first `limit`
    /// meshes (by id) of each class. Cost: one `stat` per mesh.
    ///
    /// # Errors
    /// A missing or malformed `classes.csv`, an unknown class, or a class
    /// named in `classes` that has no landmarks.
    pub fn open(
        root: &Path,
        classes: Option<&[String]>,
        limit: Option<usize>,
    ) -> Result<AlignDataset, BenchError> {
        let mut data = Dataset::open(root)?;
        if let Some(c) = classes {
            data.retain_classes(c)?;
        }
        let all = data.classes();
        data.meshes.retain(|m| landmarks_path(root, m.id).is_file());
        let with = data.classes();
        let without_landmarks: Vec<String> =
            all.into_iter().filter(|c| !with.contains(c)).collect();
        if let Some(named) = classes.and_then(|c| without_landmarks.iter().find(|w| c.contains(w)))
        {
            return Err(BenchError::new(format!(
                "class `{named}` has no landmarks in {}",
                root.join("landmarks").display()
            )));
        }
        if let Some(n) = limit {
            data.limit_per_class(n);
        }
        Ok(AlignDataset {
            root: root.to_path_buf(),
            meshes: data.meshes,
            without_landmarks,
        })
    }

    /// The distinct classes, sorted (byte order). O(m log m).
    pub fn classes(&self) -> Vec<String> {
        let mut c: Vec<String> = self.meshes.iter().map(|m| m.class.clone()).collect();
        c.sort();
        c.dedup();
        c
    }

    /// Reads mesh `id` (`off/N.off`, default options).
    ///
    /// # Errors
    /// An unreadable or malformed mesh file (its path and line).
    pub fn read_mesh(&self, id: u32) -> Result<TriMesh, BenchError> {
        let path = self.root.join("off").join(format!("{id}.off"));
        Ok(read_mesh(&path, &ReadOptions::default())?)
    }

    /// The landmark vertex ids of mesh `id`, which has `vertices` vertices
    /// (see [`parse_vts`]).
    ///
    /// # Errors
    /// An unreadable file, or one that [`parse_vts`] rejects.
    pub fn read_landmarks(&self, id: u32, vertices: usize) -> Result<Vec<u32>, BenchError> {
        let path = landmarks_path(&self.root, id);
        let text = std::fs::read_to_string(&path)
            .map_err(|e| BenchError::new(format!("{}: cannot read: {e}", path.display())))?;
        parse_vts(&text, &path, vertices)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vts_errors_name_file_and_line() {
        let p = Path::new("landmarks/3.vts");
        let e = parse_vts("1 0 0 0\nx 0 0 0\n", p, 5).unwrap_err();
        assert_eq!(
            e.to_string(),
            "landmarks/3.vts:line 2: expected a 0-based vertex id first, found `x 0 0 0`"
        );
        let e = parse_vts("\n-1 0 0 0\n", p, 5).unwrap_err();
        assert!(e.to_string().starts_with("landmarks/3.vts:line 2:"), "{e}");
        let e = parse_vts("\n \n", p, 5).unwrap_err();
        assert_eq!(e.to_string(), "landmarks/3.vts: no landmark in the file");
        assert_eq!(parse_vts("4\r\n0 9\n", p, 5).unwrap(), vec![4, 0]);
    }

    #[test]
    fn meshes_without_landmarks_are_left_out() {
        let root = std::env::temp_dir().join(format!("bfg_align_ds_{}", std::process::id()));
        std::fs::create_dir_all(root.join("landmarks")).unwrap();
        std::fs::write(
            root.join("classes.csv"),
            "id,class\n1,Ant\n2,Ant\n3,Ant\n4,Vase\n",
        )
        .unwrap();
        for id in [1, 3] {
            std::fs::write(landmarks_path(&root, id), "0 0 0 0\n").unwrap();
        }
        let d = AlignDataset::open(&root, None, None).unwrap();
        let ids: Vec<u32> = d.meshes.iter().map(|m| m.id).collect();
        assert_eq!(ids, vec![1, 3]);
        assert_eq!(d.without_landmarks, vec!["Vase".to_string()]);
        assert_eq!(d.classes(), vec!["Ant".to_string()]);
        let d = AlignDataset::open(&root, None, Some(1)).unwrap();
        assert_eq!(d.meshes.len(), 1);
        let e = AlignDataset::open(&root, Some(&["Vase".into()]), None).unwrap_err();
        assert!(
            e.to_string().contains("class `Vase` has no landmarks"),
            "{e}"
        );
        assert!(AlignDataset::open(&root, Some(&["Cup".into()]), None).is_err());
        assert_eq!(d.read_landmarks(1, 1).unwrap(), vec![0]);
        let e = d.read_landmarks(2, 1).unwrap_err();
        assert!(e.to_string().contains("2.vts: cannot read"), "{e}");
        std::fs::remove_dir_all(&root).unwrap();
    }
}
