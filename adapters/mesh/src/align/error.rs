//! The errors of the alignment module.

use std::fmt;

/// Why an alignment input was refused. Every entry point of
/// [`crate::align`] reports bad input through this type and never panics.
#[derive(Clone, Debug, PartialEq)]
pub enum AlignError {
    /// The mesh has no vertices.
    EmptyMesh,
    /// The mesh has vertices but no triangles, so it has no surface to sample.
    NoFaces,
    /// Every triangle of the mesh has zero area.
    ZeroArea,
    /// A point or transform entry given to [`crate::align::kabsch`] (or a
    /// result computed from it) is NaN or infinite.
    NonFinite,
    /// [`crate::align::kabsch`] was given no point pairs.
    TooFewPoints,
    /// [`crate::align::kabsch`] was given point lists of different lengths.
    LengthMismatch {
        /// Number of source points.
        source: usize,
        /// Number of target points.
        target: usize,
    },
    /// An option is out of its range; the text names it.
    InvalidOptions(String),
}

impl fmt::Display for AlignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AlignError::EmptyMesh => write!(f, "the mesh has no vertices"),
            AlignError::NoFaces => write!(f, "the mesh has no faces"),
            AlignError::ZeroArea => write!(f, "every face of the mesh has zero area"),
            AlignError::NonFinite => write!(f, "a coordinate is NaN or infinite"),
            AlignError::TooFewPoints => write!(f, "no point pairs to fit"),
            AlignError::LengthMismatch { source, target } => {
                write!(f, "{source} source points but {target} target points")
            }
            AlignError::InvalidOptions(what) => write!(f, "invalid alignment option: {what}"),
        }
    }
}

impl std::error::Error for AlignError {}
