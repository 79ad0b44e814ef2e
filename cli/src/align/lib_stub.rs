//! TEMPORARY stand-in for `bfg_mesh::align` (the contract of
//! /work/align-api.md) until the library lands. Identity alignments only.
#![allow(dead_code)]

use bfg_mesh::TriMesh;

pub use bfg_mesh::analyse::Method;

#[derive(Clone, Debug, PartialEq)]
pub struct AlignOptions {
    pub method: Method,
    pub refine: Refinement,
    pub scale: bool,
    pub hypotheses: usize,
    pub samples: usize,
}
impl Default for AlignOptions {
    fn default() -> Self {
        AlignOptions {
            method: Method::Auto,
            refine: Refinement::PointToPlane,
            scale: false,
            hypotheses: 4,
            samples: 2000,
        }
    }
}
impl AlignOptions {
    pub fn literal() -> AlignOptions {
        AlignOptions {
            hypotheses: 1,
            refine: Refinement::None,
            ..AlignOptions::default()
        }
    }
}
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refinement {
    None,
    PointToPoint,
    PointToPlane,
}
pub struct Prepared {
    diag: f64,
    features: Vec<Feature>,
}
impl Prepared {
    pub fn new(mesh: &TriMesh, _opts: &AlignOptions) -> Result<Prepared, AlignError> {
        if mesh.vertex_count() == 0 {
            return Err(AlignError::EmptyMesh);
        }
        Ok(Prepared {
            diag: mesh.bounding_box_diagonal(),
            features: Vec::new(),
        })
    }
    pub fn features(&self) -> &[Feature] {
        &self.features
    }
    pub fn diagonal(&self) -> f64 {
        self.diag
    }
}
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Feature {
    pub node: u32,
    pub kind: FeatureKind,
    pub position: [f64; 3],
}
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FeatureKind {
    Cap,
    Junction,
    Pipe,
}
pub fn align(
    _source: &Prepared,
    _target: &Prepared,
    _opts: &AlignOptions,
) -> Result<Alignment, AlignError> {
    Ok(Alignment {
        transform: Transform::identity(),
        correspondences: vec![(0, 1)],
        drms: Some(0.0),
        path: AlignPath::Features,
        reflection_repaired: false,
        rmse: Some(0.0),
        inlier_fraction: Some(1.0),
    })
}
#[derive(Clone, Debug, PartialEq)]
pub struct Alignment {
    pub transform: Transform,
    pub correspondences: Vec<(u32, u32)>,
    pub drms: Option<f64>,
    pub path: AlignPath,
    pub reflection_repaired: bool,
    pub rmse: Option<f64>,
    pub inlier_fraction: Option<f64>,
}
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AlignPath {
    Features,
    DegeneratePath,
    Fallback,
}
impl AlignPath {
    pub fn name(self) -> &'static str {
        match self {
            AlignPath::Features => "features",
            AlignPath::DegeneratePath => "degenerate-path",
            AlignPath::Fallback => "fallback",
        }
    }
}
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform(pub [[f64; 4]; 4]);
impl Transform {
    pub fn identity() -> Transform {
        let mut m = [[0.0; 4]; 4];
        for (i, r) in m.iter_mut().enumerate() {
            r[i] = 1.0;
        }
        Transform(m)
    }
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let m = &self.0;
        [0, 1, 2].map(|i| m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3])
    }
    pub fn row_major(&self) -> [f64; 16] {
        let mut o = [0.0; 16];
        for i in 0..16 {
            o[i] = self.0[i / 4][i % 4];
        }
        o
    }
}
#[derive(Clone, Debug, PartialEq)]
pub enum AlignError {
    EmptyMesh,
}
impl std::fmt::Display for AlignError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "empty mesh")
    }
}
impl std::error::Error for AlignError {}
pub fn transform_mesh(mesh: &TriMesh, t: &Transform) -> TriMesh {
    TriMesh::new(
        mesh.positions().iter().map(|&p| t.apply(p)).collect(),
        mesh.triangles().to_vec(),
    )
    .expect("same topology")
}
