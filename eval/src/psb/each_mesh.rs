//! One analysis on every mesh of the benchmark: the loading loop the
//! skeleton examples (`skeleton_parts`, `skeleton_junctions`) share. Each
//! mesh is read, its genus taken, and the caller's analysis run on it, in
//! parallel across meshes; the rows come back in the dataset's order
//! whatever the thread count.

use bfg_mesh::read::{read_mesh, ReadOptions};
use bfg_mesh::TriMesh;
use rayon::prelude::*;

use crate::psb::dataset::{Dataset, MeshEntry};
use crate::psb::error::BenchError;

/// One mesh's result from [`map_meshes`].
#[derive(Clone, Debug, PartialEq)]
pub struct MeshRow<T> {
    /// The mesh id (the `N` of `off/N.off`).
    pub id: u32,
    /// The mesh's class.
    pub class: String,
    /// The genus of the mesh as read (`MeshReport::genus_total`: `None`
    /// when a component's genus is not known, e.g. an open or
    /// non-manifold one).
    pub genus: Option<u32>,
    /// What the analysis returned.
    pub value: T,
}

/// Reads every mesh of `data` ([`Dataset::mesh_path`], default
/// [`ReadOptions`]), takes its genus and runs `analysis` on it, in parallel
/// (rayon) across meshes. Returns the rows of the meshes that were read and
/// analysed, in `data.meshes` order, and one error for each mesh that was
/// not: the reader's error (it names the file and the line or byte) or the
/// analysis's, prefixed with the mesh id. One bad mesh does not stop the
/// others. Cost: one read and one `O(V + F)` genus count per mesh, plus the
/// analysis; memory of one mesh per thread at a time, plus the rows.
///
/// ```
/// use bfg_eval::psb::dataset::Dataset;
/// use bfg_eval::psb::each_mesh::map_meshes;
/// if let Some(root) = bfg_eval::data::psb_or_skip("map_meshes doctest") {
///     let mut data = Dataset::open(&root).unwrap();
///     data.limit_per_class(1);
///     let (rows, errors) = map_meshes(&data, |_, mesh| Ok(mesh.face_count()));
///     assert!(errors.is_empty());
///     assert_eq!(rows.len(), data.meshes.len());
/// }
/// ```
pub fn map_meshes<T, F>(data: &Dataset, analysis: F) -> (Vec<MeshRow<T>>, Vec<BenchError>)
where
    T: Send,
    F: Fn(&MeshEntry, &TriMesh) -> Result<T, BenchError> + Sync,
{
    let all: Vec<Result<MeshRow<T>, BenchError>> = data
        .meshes
        .par_iter()
        .map(|e| {
            let mesh = read_mesh(&data.mesh_path(e.id), &ReadOptions::default())
                .map_err(|err| BenchError::new(err.to_string()))?;
            let genus = bfg_mesh::report::report(&mesh).genus_total();
            let value = analysis(e, &mesh)
                .map_err(|err| BenchError::new(format!("mesh {}: {err}", e.id)))?;
            Ok(MeshRow {
                id: e.id,
                class: e.class.clone(),
                genus,
                value,
            })
        })
        .collect();
    let mut rows = Vec::with_capacity(all.len());
    let mut errors = Vec::new();
    for r in all {
        match r {
            Ok(row) => rows.push(row),
            Err(e) => errors.push(e),
        }
    }
    (rows, errors)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TETRA: &str =
        "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

    #[test]
    fn rows_in_dataset_order_and_bad_meshes_reported() {
        let root = std::env::temp_dir().join(format!("bfg_each_mesh_{}", std::process::id()));
        let off = root.join("off");
        std::fs::create_dir_all(&off).unwrap();
        std::fs::write(
            root.join("classes.csv"),
            "id,class\n1,Ant\n2,Ant\n3,Cup\n4,Cup\n",
        )
        .unwrap();
        std::fs::write(off.join("1.off"), TETRA).unwrap();
        std::fs::write(off.join("2.off"), "OFF\n4 1 0\n0 0 0\n").unwrap();
        std::fs::write(off.join("3.off"), TETRA).unwrap();
        std::fs::write(off.join("4.off"), TETRA).unwrap();
        let data = Dataset::open(&root).unwrap();
        let (rows, errors) = map_meshes(&data, |e, mesh| {
            if e.id == 4 {
                Err(BenchError::new("too coarse".into()))
            } else {
                Ok(mesh.face_count())
            }
        });
        std::fs::remove_dir_all(&root).unwrap();
        let got: Vec<(u32, &str, Option<u32>, usize)> = rows
            .iter()
            .map(|r| (r.id, r.class.as_str(), r.genus, r.value))
            .collect();
        // The closed tetrahedron has genus 0 and four faces.
        assert_eq!(got, vec![(1, "Ant", Some(0), 4), (3, "Cup", Some(0), 4)]);
        assert_eq!(errors.len(), 2);
        assert!(errors[0].to_string().contains("2.off"), "{}", errors[0]);
        assert_eq!(errors[1].to_string(), "mesh 4: too coarse");
    }
}
