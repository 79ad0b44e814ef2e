//! What a run measured, as plain data: the cases, the methods, every case
//! value and direction, and the timings. The run fills it
//! ([`run`](mod@super::run)), a peers' `cases.csv` can add methods to it
//! ([`peers`](super::peers)), and the tables and charts read it.

use crate::align_bench::cases::{Case, Condition};

/// What kind of method a row is, for the tables' grouping and the targets
/// ("lowest area of all non-oracle methods").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MethodKind {
    /// BFG alignment (AutoBFG or TopoBFG features).
    Bfg,
    /// The landmark Kabsch oracle (a lower bound, not a competitor).
    Oracle,
    /// A classical comparator of our own (ICP, principal axes + ICP).
    Classical,
    /// A peer's figures read from its `cases.csv` (Open3D).
    Peer,
}

impl MethodKind {
    /// `bfg`, `oracle`, `classical`, `peer`.
    pub fn name(self) -> &'static str {
        match self {
            MethodKind::Bfg => "bfg",
            MethodKind::Oracle => "oracle",
            MethodKind::Classical => "classical",
            MethodKind::Peer => "peer",
        }
    }
}

/// A method of the tables.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MethodInfo {
    /// The name in the tables and files (`auto`, `oracle`, …).
    pub name: String,
    /// Its kind.
    pub kind: MethodKind,
    /// One line saying what it is.
    pub about: String,
}

/// One alignment direction of a case: source `p` onto target `q` or back.
#[derive(Clone, Debug, PartialEq)]
pub struct Direction {
    /// Eq. 7.5, normalised by the target's diagonal; for a failed alignment
    /// the error of the identity (what the caller is left with).
    pub error: f64,
    /// How the alignment was found: `features`, `degenerate-path`,
    /// `fallback`, `oracle`, `icp`, `pca-icp`, a peer's name, or `failed`.
    pub path: String,
    /// Whether a reflection was repaired.
    pub reflection: bool,
    /// The error message of a failed alignment.
    pub failure: Option<String>,
}

/// One method on one case: the value (Eq. 7.6 for `p ≠ q`) and its
/// directions; `value` is NaN when the method did not run on the case.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseOutcome {
    /// The case value.
    pub value: f64,
    /// One direction for a self-pair, two (`p → q`, `q → p`) otherwise;
    /// empty when not run.
    pub directions: Vec<Direction>,
}

impl CaseOutcome {
    /// A case the method did not run on.
    pub fn missing() -> CaseOutcome {
        CaseOutcome {
            value: f64::NAN,
            directions: Vec::new(),
        }
    }

    /// Its failed directions. O(1).
    pub fn failures(&self) -> usize {
        self.directions
            .iter()
            .filter(|d| d.failure.is_some())
            .count()
    }
}

/// CPU seconds of one kind of work, one entry per item (a prepared mesh
/// instance, or an aligned direction).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Timing {
    /// The name (a preparation kind or a method).
    pub name: String,
    /// Seconds per item.
    pub seconds: Vec<f64>,
}

/// Everything a run measured.
#[derive(Clone, Debug, Default)]
pub struct Results {
    /// The cases, in [`cases()`](super::cases::cases) order.
    pub cases: Vec<Case>,
    /// The methods, in table order.
    pub methods: Vec<MethodInfo>,
    /// `outcomes[method][case]`.
    pub outcomes: Vec<Vec<CaseOutcome>>,
    /// Analysis time (`Prepared::new`) per preparation kind, one entry per
    /// mesh instance.
    pub analysis: Vec<Timing>,
    /// Alignment time (correspondence + fit + refinement) per method, one
    /// entry per direction.
    pub align: Vec<Timing>,
    /// `(id, message)` of the meshes that could not be read or prepared;
    /// their cases count as failures.
    pub failed_meshes: Vec<(u32, String)>,
    /// The meshes that ran, sorted by id.
    pub meshes: Vec<MeshInfo>,
    /// The names of the preparation kinds, in the order of
    /// [`MeshInfo::junctions`].
    pub preparations: Vec<String>,
}

/// What the tables need to know about one mesh.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshInfo {
    /// Mesh id.
    pub id: u32,
    /// Its class.
    pub class: String,
    /// Vertex count.
    pub vertices: usize,
    /// Landmark count.
    pub landmarks: usize,
    /// Bounding-box diagonal in its original coordinates.
    pub diagonal: f64,
    /// Junction features of its condition-(i) source instance `X0(M)`, per
    /// preparation kind (see [`Results::preparations`]).
    pub junctions: Vec<usize>,
    /// Cap features, likewise.
    pub caps: Vec<usize>,
}

impl Results {
    /// The values of method `m` on the cases matching `keep`, in case order
    /// (NaN where it did not run). O(cases).
    pub fn values(&self, m: usize, keep: impl Fn(&Case) -> bool) -> Vec<f64> {
        self.cases
            .iter()
            .zip(&self.outcomes[m])
            .filter(|(c, _)| keep(c))
            .map(|(_, o)| o.value)
            .collect()
    }

    /// The classes of the cases, sorted. O(cases).
    pub fn classes(&self) -> Vec<String> {
        let mut c: Vec<String> = self.cases.iter().map(|c| c.class.clone()).collect();
        c.sort();
        c.dedup();
        c
    }

    /// The conditions that have at least one case, in order.
    pub fn conditions(&self) -> Vec<Condition> {
        Condition::ALL
            .into_iter()
            .filter(|k| self.cases.iter().any(|c| c.condition == *k))
            .collect()
    }

    /// The index of the method named `name`.
    pub fn method(&self, name: &str) -> Option<usize> {
        self.methods.iter().position(|m| m.name == name)
    }
}

/// The header of `cases.csv`, which the run writes and
/// `benches/peers/open3d_align.py` writes too (read back by
/// [`peers`](super::peers)).
pub const CASES_HEADER: &str =
    "condition,method,class,p,q,value,error_pq,error_qp,path_pq,path_qp,failures";
