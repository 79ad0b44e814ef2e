//! Running the benchmark, class by class (so that only one class's prepared
//! meshes are held at a time):
//!
//! 1. per mesh (in parallel): read it and its landmarks, take its
//!    bounding-box diagonal, and draw its noisy positions once;
//! 2. per mesh instance — `X0_c(M)` and `X1_c(M)` for (i), `X0_c(M)` and
//!    `X1_c(noisy M)` for (ii) and (iii) — and preparation (in parallel):
//!    build the transformed mesh and call `Prepared::new` once, timed;
//! 3. per case and method (in parallel): align each direction, score it
//!    with Eq. 7.5 and the case with Eq. 7.6, timed.
//!
//! Times are the wall seconds of each job on its worker thread (the
//! thread-CPU clock of `psb::clock` ticks in 4 ms steps on some kernels,
//! too coarse for millisecond alignments); with no more workers than
//! cores they equal the CPU time up to contention.
//!
//! Every job's result depends on its inputs only and results are collected
//! in job order, so the figures are identical for any thread count (the
//! timings are not). A failed alignment (an `AlignError` or a panic) is
//! scored with the identity transform, what its caller is left with, and
//! counted; a mesh that cannot be read or prepared fails its cases (NaN,
//! counted) and is listed.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::Instant;

use bfg_mesh::align::{align, icp, kabsch, principal_axes_align, Prepared, Transform};
use bfg_mesh::TriMesh;
use rayon::prelude::*;

use crate::align_bench::cases::{cases, Case, Condition};
use crate::align_bench::dataset::AlignDataset;
use crate::align_bench::methods::{Plan, Runner};
use crate::align_bench::protocol::{
    add_noise, apply, landmark_error, pair_error, random_rigid, Matrix, Role,
};
use crate::align_bench::results::{CaseOutcome, Direction, MeshInfo, Results, Timing};
use crate::psb::dataset::MeshEntry;
use crate::psb::BenchError;

/// What the run reports while it works (from worker threads).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Progress<'a> {
    /// The run starts: this many units of work (mesh instances prepared
    /// plus directions aligned).
    Started {
        /// Units of work in all.
        units: usize,
    },
    /// Units done.
    Advanced {
        /// How many.
        units: usize,
    },
    /// A mesh failed (it is left out; its cases count as failures).
    MeshFailed {
        /// Mesh id.
        id: u32,
        /// Why.
        error: &'a str,
    },
}

/// One mesh, read.
struct MeshData {
    info: MeshInfo,
    mesh: TriMesh,
    landmarks: Vec<u32>,
    noisy: Vec<[f64; 3]>,
}

/// One prepared instance: the preparation per kind and the landmark
/// positions as the aligner sees them.
struct Instance {
    prepared: Vec<Option<Prepared>>,
    landmarks: Vec<[f64; 3]>,
}

fn panic_message(p: Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".into())
}

fn read_one(data: &AlignDataset, entry: &MeshEntry) -> Result<MeshData, BenchError> {
    let mesh = data.read_mesh(entry.id)?;
    let landmarks = data.read_landmarks(entry.id, mesh.vertex_count())?;
    let diagonal = mesh.bounding_box_diagonal();
    let noisy = add_noise(mesh.positions(), entry.id, diagonal);
    Ok(MeshData {
        info: MeshInfo {
            id: entry.id,
            class: entry.class.clone(),
            vertices: mesh.vertex_count(),
            landmarks: landmarks.len(),
            diagonal,
            junctions: Vec::new(),
            caps: Vec::new(),
        },
        mesh,
        landmarks,
        noisy,
    })
}

/// The transform `X` of an instance and the positions it is applied to.
fn instance_geometry(m: &MeshData, condition: Condition, role: Role) -> (Matrix, &[[f64; 3]]) {
    let x = random_rigid(condition.number(), role, m.info.id, m.info.diagonal);
    let base: &[[f64; 3]] = if role == Role::Target && condition.noisy_target() {
        &m.noisy
    } else {
        m.mesh.positions()
    };
    (x, base)
}

/// The landmark positions of an instance.
fn instance_landmarks(m: &MeshData, condition: Condition, role: Role) -> Vec<[f64; 3]> {
    let (x, base) = instance_geometry(m, condition, role);
    m.landmarks
        .iter()
        .map(|&v| apply(&x, base[v as usize]))
        .collect()
}

/// Prepares one instance with one preparation's options. O(analysis).
fn prepare(
    m: &MeshData,
    condition: Condition,
    role: Role,
    options: &bfg_mesh::align::AlignOptions,
) -> (Result<Prepared, String>, f64) {
    let (x, base) = instance_geometry(m, condition, role);
    let positions: Vec<[f64; 3]> = base.iter().map(|p| apply(&x, *p)).collect();
    let clock = Instant::now();
    let r = catch_unwind(AssertUnwindSafe(|| {
        let mesh =
            TriMesh::new(positions, m.mesh.triangles().to_vec()).map_err(|e| e.to_string())?;
        Prepared::new(&mesh, options).map_err(|e| e.to_string())
    }));
    let seconds = clock.elapsed().as_secs_f64();
    let r = match r {
        Ok(r) => r,
        Err(p) => Err(format!("panicked: {}", panic_message(p))),
    };
    (r, seconds)
}

/// The index of an instance within a mesh: condition × role.
fn slot(condition: Condition, role: Role) -> usize {
    let c = condition.number() as usize - 1;
    2 * c + usize::from(role == Role::Target)
}

/// Aligns one direction with one method: the error, the path, and the
/// seconds spent.
fn align_direction(
    plan: &Plan,
    method: usize,
    source: &Instance,
    target: &Instance,
    target_diagonal: f64,
) -> (Direction, f64) {
    let m = &plan.methods[method];
    let identity = Transform::identity();
    if source.landmarks.len() != target.landmarks.len() {
        return (
            Direction {
                error: f64::NAN,
                path: "failed".into(),
                reflection: false,
                failure: Some(format!(
                    "{} source landmarks, {} target landmarks",
                    source.landmarks.len(),
                    target.landmarks.len()
                )),
            },
            0.0,
        );
    }
    let clock = Instant::now();
    let outcome = catch_unwind(AssertUnwindSafe(
        || -> Result<(Transform, String, bool), String> {
            fn prepared(i: &Instance, k: Option<usize>) -> Result<&Prepared, String> {
                let k = k.expect("every method but the oracle has a preparation");
                i.prepared[k]
                    .as_ref()
                    .ok_or_else(|| "the mesh was not prepared".to_string())
            }
            let k = m.preparation;
            match &m.runner {
                Runner::Oracle => {
                    let (t, refl) = kabsch(&source.landmarks, &target.landmarks, false)
                        .map_err(|e| e.to_string())?;
                    Ok((t, "oracle".into(), refl))
                }
                Runner::Align(o) => {
                    let a = align(prepared(source, k)?, prepared(target, k)?, o)
                        .map_err(|e| e.to_string())?;
                    Ok((
                        a.transform,
                        a.path.name().to_string(),
                        a.reflection_repaired,
                    ))
                }
                Runner::Icp(o) => {
                    let a = icp(prepared(source, k)?, prepared(target, k)?, &identity, o);
                    Ok((a.transform, "icp".into(), a.reflection_repaired))
                }
                Runner::PrincipalAxes(o) => {
                    let a = principal_axes_align(prepared(source, k)?, prepared(target, k)?, o);
                    Ok((a.transform, "pca-icp".into(), a.reflection_repaired))
                }
            }
        },
    ));
    let seconds = clock.elapsed().as_secs_f64();
    let outcome = match outcome {
        Ok(r) => r,
        Err(p) => Err(format!("panicked: {}", panic_message(p))),
    };
    let direction = match outcome {
        Ok((t, path, reflection)) => Direction {
            error: landmark_error(&t.0, &source.landmarks, &target.landmarks, target_diagonal),
            path,
            reflection,
            failure: None,
        },
        Err(e) => Direction {
            error: landmark_error(
                &identity.0,
                &source.landmarks,
                &target.landmarks,
                target_diagonal,
            ),
            path: "failed".into(),
            reflection: false,
            failure: Some(e),
        },
    };
    (direction, seconds)
}

/// Runs `plan` on every case of `data` on the current rayon pool (see the
/// module docs). Cost: per mesh 6 instances × the preparations' analyses;
/// per class of `n` meshes, `n + n + n²` directions per method.
pub fn run_cases(
    data: &AlignDataset,
    plan: &Plan,
    progress: &(dyn Fn(Progress<'_>) + Sync),
) -> Results {
    let all_cases = cases(&data.meshes);
    let n_prep = plan.preparations.len();
    let directions: usize = all_cases.iter().map(|c| c.directions().len()).sum();
    progress(Progress::Started {
        units: data.meshes.len() * 6 * n_prep + directions * plan.methods.len(),
    });
    let mut results = Results {
        cases: all_cases.clone(),
        methods: plan.methods.iter().map(|m| m.info.clone()).collect(),
        outcomes: vec![vec![CaseOutcome::missing(); all_cases.len()]; plan.methods.len()],
        analysis: plan
            .preparations
            .iter()
            .map(|p| Timing {
                name: p.name.clone(),
                seconds: Vec::new(),
            })
            .collect(),
        align: plan
            .methods
            .iter()
            .map(|m| Timing {
                name: m.info.name.clone(),
                seconds: Vec::new(),
            })
            .collect(),
        failed_meshes: Vec::new(),
        meshes: Vec::new(),
        preparations: plan.preparations.iter().map(|p| p.name.clone()).collect(),
    };
    let slots = [
        (Condition::Identical, Role::Source),
        (Condition::Identical, Role::Target),
        (Condition::Noisy, Role::Source),
        (Condition::Noisy, Role::Target),
        (Condition::SameClass, Role::Source),
        (Condition::SameClass, Role::Target),
    ];
    for class in data.classes() {
        let entries: Vec<&MeshEntry> = data.meshes.iter().filter(|m| m.class == class).collect();
        // 1. Read.
        let read: Vec<Result<MeshData, String>> = entries
            .par_iter()
            .with_max_len(1)
            .map(|e| read_one(data, e).map_err(|x| x.to_string()))
            .collect();
        let mut meshes: Vec<MeshData> = Vec::new();
        for (e, r) in entries.iter().zip(read) {
            match r {
                Ok(m) => meshes.push(m),
                Err(msg) => {
                    progress(Progress::MeshFailed {
                        id: e.id,
                        error: &msg,
                    });
                    progress(Progress::Advanced { units: 6 * n_prep });
                    results.failed_meshes.push((e.id, msg));
                }
            }
        }
        // 2. Prepare every instance once per preparation.
        let jobs: Vec<(usize, usize, usize)> = (0..meshes.len())
            .flat_map(|i| (0..slots.len()).flat_map(move |s| (0..n_prep).map(move |k| (i, s, k))))
            .collect();
        let prepared: Vec<(Result<Prepared, String>, f64)> = jobs
            .par_iter()
            .with_max_len(1)
            .map(|&(i, s, k)| {
                let (c, role) = slots[s];
                let r = prepare(&meshes[i], c, role, &plan.preparations[k].options);
                progress(Progress::Advanced { units: 1 });
                r
            })
            .collect();
        let mut instances: Vec<Vec<Instance>> = meshes
            .iter()
            .map(|m| {
                slots
                    .iter()
                    .map(|&(c, role)| Instance {
                        prepared: Vec::new(),
                        landmarks: instance_landmarks(m, c, role),
                    })
                    .collect()
            })
            .collect();
        let mut bad: Vec<Option<String>> = vec![None; meshes.len()];
        for (&(i, s, k), (r, seconds)) in jobs.iter().zip(prepared) {
            results.analysis[k].seconds.push(seconds);
            let inst = &mut instances[i][s];
            match r {
                Ok(p) => {
                    if s == 0 {
                        let f = p.features();
                        use bfg_mesh::align::FeatureKind as K;
                        meshes[i]
                            .info
                            .junctions
                            .push(f.iter().filter(|x| x.kind == K::Junction).count());
                        meshes[i]
                            .info
                            .caps
                            .push(f.iter().filter(|x| x.kind == K::Cap).count());
                    }
                    inst.prepared.push(Some(p));
                }
                Err(e) => {
                    if s == 0 {
                        meshes[i].info.junctions.push(0);
                        meshes[i].info.caps.push(0);
                    }
                    bad[i].get_or_insert_with(|| {
                        format!("preparation {}: {e}", plan.preparations[k].name)
                    });
                    inst.prepared.push(None);
                }
            }
        }
        for (m, b) in meshes.iter().zip(&bad) {
            if let Some(e) = b {
                progress(Progress::MeshFailed {
                    id: m.info.id,
                    error: e,
                });
                results.failed_meshes.push((m.info.id, e.clone()));
            }
        }
        let index_of = |id: u32| meshes.iter().position(|m| m.info.id == id);
        // 3. Align every direction of every case with every method.
        let class_cases: Vec<usize> = (0..all_cases.len())
            .filter(|&c| all_cases[c].class == class)
            .collect();
        let jobs: Vec<(usize, usize)> = class_cases
            .iter()
            .flat_map(|&c| (0..plan.methods.len()).map(move |m| (c, m)))
            .collect();
        let done: Vec<(CaseOutcome, Vec<f64>)> = jobs
            .par_iter()
            .with_max_len(1)
            .map(|&(c, m)| {
                let case: &Case = &all_cases[c];
                let s = slot(case.condition, Role::Source);
                let t = slot(case.condition, Role::Target);
                let mut dirs = Vec::new();
                let mut secs = Vec::new();
                for (p, q) in case.directions() {
                    let d = match (index_of(p), index_of(q)) {
                        (Some(i), Some(j)) => {
                            let (d, sec) = align_direction(
                                plan,
                                m,
                                &instances[i][s],
                                &instances[j][t],
                                meshes[j].info.diagonal,
                            );
                            secs.push(sec);
                            d
                        }
                        _ => Direction {
                            error: f64::NAN,
                            path: "failed".into(),
                            reflection: false,
                            failure: Some("a mesh of the case could not be read".into()),
                        },
                    };
                    dirs.push(d);
                }
                progress(Progress::Advanced { units: dirs.len() });
                let value = match dirs.as_slice() {
                    [a] => a.error,
                    [a, b] => pair_error(a.error, b.error),
                    _ => f64::NAN,
                };
                (
                    CaseOutcome {
                        value,
                        directions: dirs,
                    },
                    secs,
                )
            })
            .collect();
        for (&(c, m), (outcome, secs)) in jobs.iter().zip(done) {
            results.outcomes[m][c] = outcome;
            results.align[m].seconds.extend(secs);
        }
        results.meshes.extend(meshes.into_iter().map(|m| m.info));
    }
    results.meshes.sort_by_key(|m| m.id);
    results.failed_meshes.sort();
    results
}
