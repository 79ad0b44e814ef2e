//! The result types every segmentation method returns.

/// What a segment (a *part*) is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PartKind {
    /// An appendage. Literal and absorbed segmentations: the part holding
    /// a cap front. Refined: the end of a tip chain beyond its cut, so a
    /// piece of a split chain may hold a cap and still be a body
    /// (docs/segmentation.md#refined-numbering-and-kinds).
    Tip,
    /// A junction front (literal segmentation only).
    Junction,
    /// Any other segment (a trunk between junctions, a lone front, a
    /// junction-free cycle; in the refined segmentation also the bodies that
    /// swallow junctions and the pieces of split chains).
    Body,
}

impl PartKind {
    /// `tip`, `junction` or `body`. O(1).
    ///
    /// ```
    /// assert_eq!(bfg::PartKind::Junction.name(), "junction");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            PartKind::Tip => "tip",
            PartKind::Junction => "junction",
            PartKind::Body => "body",
        }
    }
}

/// A segmentation of a graph's vertices, as [`crate::segment`] returns it.
///
/// Segments are numbered `0..segment_count()`; every label in `labels` and
/// `front_segment` other than [`NONE`](crate::NONE) is below `kinds.len()`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Segmentation {
    /// Segment of every graph vertex; [`NONE`](crate::NONE) for vertices the BFG did not
    /// reach.
    pub labels: Vec<u32>,
    /// Kind of every segment.
    pub kinds: Vec<PartKind>,
    /// Segment of every front of the BFG (the segment of its core vertices;
    /// a refined segmentation's trimmed branches, decision D100, give some
    /// of its absorbed vertices a segment of their own);
    /// [`NONE`](crate::NONE) for a junction front whose vertices were all
    /// absorbed.
    pub front_segment: Vec<u32>,
}

impl Segmentation {
    /// Number of segments. O(1).
    pub fn segment_count(&self) -> usize {
        self.kinds.len()
    }

    /// Number of segments of each kind, as `[tip, junction, body]`. O(k).
    ///
    /// ```
    /// use bfg::{segment, Bfg, Csr, SegmentMethod};
    /// // A star of three 2-vertex arms around vertex 0, seeded at the centre.
    /// let g = Csr::from_edges(7, [(0, 1), (1, 2), (0, 3), (3, 4), (0, 5), (5, 6)]).unwrap();
    /// let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
    /// let s = segment(&g, &b, &SegmentMethod::Literal);
    /// assert_eq!(s.kind_counts(), [3, 1, 0]);
    /// ```
    pub fn kind_counts(&self) -> [usize; 3] {
        let mut c = [0; 3];
        for k in &self.kinds {
            c[match k {
                PartKind::Tip => 0,
                PartKind::Junction => 1,
                PartKind::Body => 2,
            }] += 1;
        }
        c
    }
}
