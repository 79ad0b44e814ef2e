//! Reference figures printed beside ours: where the peers stand on this
//! protocol, as measured when issue 11 was filed (Open3D 0.20, the nine
//! headline classes, condition (iii) over the 190 unordered pairs of each
//! class, both directions; conditions (i) and (ii) measured earlier).
//! Constant data. A fresh run of `benches/peers/open3d_align.py` gives the
//! same methods per case; pass its `cases.csv` with `--peers` to put them
//! into the tables and curves.

/// One reference figure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference {
    /// What was measured.
    pub method: &'static str,
    /// Condition name (`i`, `ii`, `iii`).
    pub condition: &'static str,
    /// Mean normalised landmark error.
    pub mean: f64,
}

const fn r(method: &'static str, condition: &'static str, mean: f64) -> Reference {
    Reference {
        method,
        condition,
        mean,
    }
}

/// The issue's figures (its section "Where the peers stand").
pub const ISSUE_REFERENCES: [Reference; 10] = [
    r("landmark Kabsch (oracle lower bound)", "iii", 0.096),
    r("Open3D FPFH + RANSAC + ICP (best peer)", "iii", 0.168),
    r("principal axes + ICP", "iii", 0.187),
    r("Open3D FGR + ICP", "iii", 0.201),
    r("ICP from the initial pose", "iii", 0.319),
    r("best peer per class", "iii", 0.161),
    r("Open3D RANSAC + ICP, PCA + ICP", "i", 0.0026),
    r("landmark Kabsch (oracle)", "ii", 0.0093),
    r("Open3D RANSAC + ICP", "ii", 0.0101),
    r(
        "the dissertation's pipeline, literal (first 20 pairs a class, one direction)",
        "iii",
        0.257,
    ),
];
