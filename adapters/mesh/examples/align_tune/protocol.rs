//! The benchmark protocol as the tuning example applies it: the random
//! stream, rigid motions, noise, the loaded cases and the landmark error.

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

use bfg::SplitMix64;
use bfg_mesh::align::{transform_mesh, Transform};
use bfg_mesh::{read_mesh, ReadOptions, TriMesh};
use rayon::prelude::*;

pub const CLASSES: [&str; 9] = [
    "Human",
    "Ant",
    "Octopus",
    "Hand",
    "Armadillo",
    "Fourleg",
    "Airplane",
    "Chair",
    "Bird",
];

/// The benchmark's random stream: uniforms and Box–Muller normals in pairs.
struct Rng {
    r: SplitMix64,
    spare: Option<f64>,
}

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng {
            r: SplitMix64::new(seed),
            spare: None,
        }
    }
    fn uniform(&mut self) -> f64 {
        (self.r.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    fn normal(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        let r = (-2.0 * u1.ln()).sqrt();
        let a = 2.0 * std::f64::consts::PI * u2;
        self.spare = Some(r * a.sin());
        r * a.cos()
    }
}

/// The protocol's random rigid transform for (condition, role, mesh).
pub fn rigid(condition: u64, role: u64, mesh: u64, diag: f64) -> Transform {
    let mut g = Rng::new(0x5EED_0000_0000_0000 ^ (condition << 40) ^ (role << 32) ^ mesh);
    let q = [g.normal(), g.normal(), g.normal(), g.normal()];
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let [w, x, y, z] = q.map(|v| v / n);
    let r = [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ];
    let t = [0, 1, 2].map(|_| (2.0 * g.uniform() - 1.0) * diag);
    Transform::from_parts(r, t)
}

/// The protocol's noise: every vertex moved by a random unit vector × diag/100.
pub fn noisy(mesh: &TriMesh, id: u64) -> TriMesh {
    let diag = mesh.bounding_box_diagonal();
    let mut g = Rng::new(0x0A15_E000_0000_0000 ^ id);
    let pos: Vec<[f64; 3]> = mesh
        .positions()
        .iter()
        .map(|p| loop {
            let v = [g.normal(), g.normal(), g.normal()];
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if n >= 1e-12 {
                break [0, 1, 2].map(|k| p[k] + v[k] / n * diag / 100.0);
            }
        })
        .collect();
    TriMesh::new(pos, mesh.triangles().to_vec()).expect("noise keeps coordinates finite")
}

pub struct Case {
    pub id: u64,
    pub class: usize,
    pub diag: f64,
    pub landmarks: Vec<u32>,
    /// X0(mesh), as the source.
    pub source: TriMesh,
    /// X1(noisy mesh) (X1(mesh) under condition i), as the target.
    pub target: TriMesh,
    pub x0: Transform,
    pub x1: Transform,
    pub original: TriMesh,
}

/// Whether landmark errors use the noisy target's landmark positions.
pub static NOISY_LANDMARKS: AtomicBool = AtomicBool::new(true);

/// Landmark error (Eq. 7.5) of aligning case `p` onto case `q` with `a`.
///
/// The target's landmarks are taken on the noisy target (`lm=noisy`, the
/// default, as the benchmark reads the protocol) or noise-free (`lm=clean`,
/// as the tuning tables in docs/alignment.md were measured).
pub fn landmark_error(p: &Case, q: &Case, a: &Transform) -> f64 {
    let k = p.landmarks.len().min(q.landmarks.len());
    let noisy = NOISY_LANDMARKS.load(Ordering::Relaxed);
    let mut s = 0.0;
    for i in 0..k {
        let x = a.apply(p.x0.apply(p.original.positions()[p.landmarks[i] as usize]));
        let y = if noisy {
            q.target.positions()[q.landmarks[i] as usize]
        } else {
            q.x1.apply(q.original.positions()[q.landmarks[i] as usize])
        };
        s += ((x[0] - y[0]).powi(2) + (x[1] - y[1]).powi(2) + (x[2] - y[2]).powi(2)).sqrt();
    }
    s / k.max(1) as f64 / q.diag
}

/// The meshes of `classes` with landmarks, `ids` even, odd or all, posed for `condition`.
pub fn load(dir: &Path, classes: &[String], ids: &str, condition: u64) -> Vec<Case> {
    let csv = std::fs::read_to_string(dir.join("classes.csv")).expect("classes.csv");
    let mut list: Vec<(u64, usize)> = Vec::new();
    for line in csv.lines().skip(1) {
        let Some((id, class)) = line.split_once(',') else {
            continue;
        };
        let id: u64 = id.trim().parse().expect("id");
        let keep = match ids {
            "even" => id.is_multiple_of(2),
            "odd" => !id.is_multiple_of(2),
            _ => true,
        };
        if let Some(c) = classes.iter().position(|c| c == class.trim()) {
            if keep {
                list.push((id, c));
            }
        }
    }
    list.par_iter()
        .filter_map(|&(id, class)| {
            let lm = std::fs::read_to_string(dir.join(format!("landmarks/{id}.vts"))).ok()?;
            let landmarks: Vec<u32> = lm
                .lines()
                .filter_map(|l| l.split_whitespace().next()?.parse().ok())
                .collect();
            let mesh =
                read_mesh(&dir.join(format!("off/{id}.off")), &ReadOptions::default()).ok()?;
            let diag = mesh.bounding_box_diagonal();
            let x0 = rigid(condition, 0, id, diag);
            let x1 = rigid(condition, 1, id, diag);
            let target = if condition == 1 {
                transform_mesh(&mesh, &x1)
            } else {
                transform_mesh(&noisy(&mesh, id), &x1)
            };
            Some(Case {
                id,
                class,
                diag,
                landmarks,
                source: transform_mesh(&mesh, &x0),
                target,
                x0,
                x1,
                original: mesh,
            })
        })
        .collect()
}
