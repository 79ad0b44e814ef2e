//! The benchmark's files (docs/benchmark.md#data): `classes.csv`, `off/N.off` and the
//! human segmentations `seg/N/N_k.seg`, and where to find the data folder.
//!
//! [`Dataset`] is the one reader of that layout: the benchmark run, the
//! `psb_trivial` example and the data tests all go through it.
//!
//! ```
//! use bfg_eval::psb::dataset::Dataset;
//! // With the data present (see bfg_eval::data); otherwise this says why.
//! if let Some(root) = bfg_eval::data::psb_or_skip("dataset doctest") {
//!     let mut data = Dataset::open(&root).unwrap();
//!     data.limit_per_class(1);
//!     let first = &data.meshes[0];
//!     let mesh = bfg_mesh::read_mesh(&data.mesh_path(first.id), &Default::default()).unwrap();
//!     let humans = data.read_humans(first.id, mesh.face_count()).unwrap();
//!     assert!(humans.iter().all(|h| h.len() == mesh.face_count()));
//! }
//! ```

use std::path::{Path, PathBuf};

use bfg_mesh::write::read_seg;

use crate::psb::error::BenchError;

/// One mesh of the benchmark: its id (the `N` of `off/N.off`) and class.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MeshEntry {
    /// The mesh id.
    pub id: u32,
    /// The class name (`Human`, `Cup`, …).
    pub class: String,
}

/// The benchmark folder and its list of meshes (from `classes.csv`), with
/// the paths of each mesh's files. Opening reads only `classes.csv`; the
/// meshes and segmentations are read on demand.
#[derive(Clone, Debug)]
pub struct Dataset {
    /// The data folder (holds `classes.csv`, `off/`, `seg/`).
    pub root: PathBuf,
    /// The meshes, sorted by id.
    pub meshes: Vec<MeshEntry>,
}

/// Finds the data folder with [`crate::data::locate_psb`]: `explicit` if
/// given, else `$BFG_PSB`, else `../shared/data/psb`, else `target/psb`.
///
/// ```
/// let err = bfg_eval::psb::dataset::find_data(Some(std::path::Path::new("/no/such/psb"))).unwrap_err();
/// assert!(err.to_string().contains("/no/such/psb"));
/// ```
pub fn find_data(explicit: Option<&Path>) -> Result<PathBuf, BenchError> {
    crate::data::locate_psb(explicit).map_err(BenchError::new)
}

/// Parses `classes.csv`: a header line, then `id,class` lines. Blank lines
/// are skipped; the result is sorted by id. `path` names the file in errors.
///
/// # Errors
/// A line without a comma, an id that is not a non-negative integer, an
/// empty class, or a repeated id, each naming the 1-based line.
///
/// ```
/// use std::path::Path;
/// let m = bfg_eval::psb::dataset::parse_classes("id,class\n2,Cup\n1,Ant\n", Path::new("c.csv")).unwrap();
/// assert_eq!((m[0].id, m[0].class.as_str()), (1, "Ant"));
/// assert!(bfg_eval::psb::dataset::parse_classes("id,class\nx,Cup\n", Path::new("c.csv")).is_err());
/// ```
pub fn parse_classes(text: &str, path: &Path) -> Result<Vec<MeshEntry>, BenchError> {
    let mut meshes = Vec::new();
    for (i, line) in text.lines().enumerate().skip(1) {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let bad = |what: &str| {
            BenchError::new(format!(
                "{}:line {}: {what}, found `{line}`",
                path.display(),
                i + 1
            ))
        };
        let (id, class) = line
            .split_once(',')
            .ok_or_else(|| bad("expected `id,class`"))?;
        let id: u32 = id
            .trim()
            .parse()
            .map_err(|_| bad("expected a non-negative integer mesh id"))?;
        let class = class.trim();
        if class.is_empty() {
            return Err(bad("expected a class name after the comma"));
        }
        meshes.push(MeshEntry {
            id,
            class: class.to_string(),
        });
    }
    meshes.sort_by_key(|m| m.id);
    if let Some(w) = meshes.windows(2).find(|w| w[0].id == w[1].id) {
        return Err(BenchError::new(format!(
            "{}: mesh id {} is listed twice",
            path.display(),
            w[0].id
        )));
    }
    Ok(meshes)
}

impl Dataset {
    /// Reads `root/classes.csv`. Cost O(lines).
    ///
    /// # Errors
    /// An unreadable or malformed `classes.csv` (see [`parse_classes`]).
    pub fn open(root: &Path) -> Result<Dataset, BenchError> {
        let path = root.join("classes.csv");
        let text = std::fs::read_to_string(&path)
            .map_err(|e| BenchError::new(format!("{}: cannot read: {e}", path.display())))?;
        Ok(Dataset {
            root: root.to_path_buf(),
            meshes: parse_classes(&text, &path)?,
        })
    }

    /// Keeps only the meshes of `classes` (exact names). Unknown names are
    /// an error, so that a typo does not silently run nothing. Cost
    /// O(meshes · classes).
    ///
    /// # Errors
    /// A name that is no class of the dataset (the message lists the
    /// classes); the dataset is then unchanged.
    pub fn retain_classes(&mut self, classes: &[String]) -> Result<(), BenchError> {
        for c in classes {
            if !self.meshes.iter().any(|m| &m.class == c) {
                return Err(BenchError::new(format!(
                    "no class `{c}` in {} (classes: {})",
                    self.root.join("classes.csv").display(),
                    self.classes().join(", ")
                )));
            }
        }
        self.meshes.retain(|m| classes.contains(&m.class));
        Ok(())
    }

    /// Keeps the first `n` meshes (by id) of each class; `n = 0` keeps
    /// none. Cost O(meshes · classes).
    ///
    /// ```
    /// use bfg_eval::psb::dataset::{Dataset, MeshEntry};
    /// let e = |id, c: &str| MeshEntry { id, class: c.into() };
    /// let mut d = Dataset { root: ".".into(), meshes: vec![e(1, "A"), e(2, "B"), e(3, "A")] };
    /// d.limit_per_class(1);
    /// assert_eq!(d.meshes, vec![e(1, "A"), e(2, "B")]);
    /// ```
    pub fn limit_per_class(&mut self, n: usize) {
        let mut seen: Vec<(String, usize)> = Vec::new();
        self.meshes
            .retain(|m| match seen.iter_mut().find(|(c, _)| *c == m.class) {
                Some((_, k)) => {
                    *k += 1;
                    *k <= n
                }
                None => {
                    seen.push((m.class.clone(), 1));
                    n >= 1
                }
            });
    }

    /// The distinct class names, sorted (byte order). O(m log m).
    pub fn classes(&self) -> Vec<String> {
        let mut c: Vec<String> = self.meshes.iter().map(|m| m.class.clone()).collect();
        c.sort();
        c.dedup();
        c
    }

    /// `root/off/N.off` (whether or not it exists). O(1).
    pub fn mesh_path(&self, id: u32) -> PathBuf {
        self.root.join("off").join(format!("{id}.off"))
    }

    /// The human segmentation files `root/seg/N/N_k.seg` of mesh `id`,
    /// sorted by `k` (numerically). Files not named `N_k.seg` are ignored;
    /// an empty folder gives an empty list. Cost: one directory listing.
    ///
    /// # Errors
    /// A missing or unreadable folder.
    pub fn human_paths(&self, id: u32) -> Result<Vec<PathBuf>, BenchError> {
        let dir = self.root.join("seg").join(id.to_string());
        let entries = std::fs::read_dir(&dir)
            .map_err(|e| BenchError::new(format!("{}: cannot list: {e}", dir.display())))?;
        let prefix = format!("{id}_");
        let mut files: Vec<(u32, PathBuf)> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter_map(|p| {
                if p.extension()? != "seg" {
                    return None;
                }
                let k = p
                    .file_stem()?
                    .to_str()?
                    .strip_prefix(&prefix)?
                    .parse()
                    .ok()?;
                Some((k, p))
            })
            .collect();
        files.sort();
        Ok(files.into_iter().map(|(_, p)| p).collect())
    }

    /// The human segmentations of mesh `id` (one label per face each, for
    /// `faces` faces), in the order of [`Dataset::human_paths`]. Cost
    /// O(faces) per file.
    ///
    /// # Errors
    /// No segmentation at all, or a file that [`read_seg`] rejects (with its
    /// path and line), e.g. one with a wrong number of ids.
    pub fn read_humans(&self, id: u32, faces: usize) -> Result<Vec<Vec<u32>>, BenchError> {
        let paths = self.human_paths(id)?;
        if paths.is_empty() {
            return Err(BenchError::new(format!(
                "{}: no human segmentation {id}_k.seg",
                self.root.join("seg").join(id.to_string()).display()
            )));
        }
        paths
            .iter()
            .map(|p| {
                let f = std::fs::File::open(p)
                    .map_err(|e| BenchError::new(format!("{}: cannot open: {e}", p.display())))?;
                let r = std::io::BufReader::with_capacity(1 << 16, f);
                Ok(read_seg(r, Some(faces)).map_err(|e| e.with_path(p))?)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_parse_sorted_and_checked() {
        let p = Path::new("classes.csv");
        let m = parse_classes("id,class\n\n3, Cup \n1,Ant\r\n", p).unwrap();
        assert_eq!(
            m,
            vec![
                MeshEntry {
                    id: 1,
                    class: "Ant".into()
                },
                MeshEntry {
                    id: 3,
                    class: "Cup".into()
                }
            ]
        );
        let e = parse_classes("id,class\n1,Ant\n1,Cup\n", p).unwrap_err();
        assert_eq!(e.to_string(), "classes.csv: mesh id 1 is listed twice");
        let e = parse_classes("id,class\n1 Ant\n", p).unwrap_err();
        assert_eq!(
            e.to_string(),
            "classes.csv:line 2: expected `id,class`, found `1 Ant`"
        );
        assert!(parse_classes("id,class\n1,\n", p).is_err());
        assert!(parse_classes("id,class\n-1,Ant\n", p).is_err());
    }

    #[test]
    fn humans_are_read_in_numeric_order() {
        let root = std::env::temp_dir().join(format!("bfg_psb_ds_{}", std::process::id()));
        let seg = root.join("seg").join("7");
        std::fs::create_dir_all(&seg).unwrap();
        std::fs::write(root.join("classes.csv"), "id,class\n7,Ant\n").unwrap();
        std::fs::write(seg.join("7_10.seg"), "1\n1\n").unwrap();
        std::fs::write(seg.join("7_2.seg"), "0\n5\n").unwrap();
        std::fs::write(seg.join("notes.txt"), "x").unwrap();
        let d = Dataset::open(&root).unwrap();
        assert_eq!(d.classes(), vec!["Ant".to_string()]);
        let h = d.read_humans(7, 2).unwrap();
        assert_eq!(h, vec![vec![0, 5], vec![1, 1]]);
        let err = d.read_humans(7, 3).unwrap_err().to_string();
        assert!(err.contains("7_10.seg") || err.contains("7_2.seg"), "{err}");
        assert!(d.read_humans(8, 2).is_err());
        let mut d2 = d.clone();
        assert!(d2.retain_classes(&["Cup".into()]).is_err());
        std::fs::remove_dir_all(&root).unwrap();
    }
}
