//! The parameters of the refined segmentation ([`RefineOptions`]) and the
//! unit its front counts are read in ([`WindowScale`]); the algorithm is in
//! `refine.rs`.

use super::front_measure::FrontMeasure;

/// Parameters of [`SegmentMethod::Refined`](crate::SegmentMethod::Refined)
/// (the four steps are in the module documentation of `segment/refine.rs`,
/// summarised at [`crate::segment`]). The defaults
/// ([`RefineOptions::trimmed_bodies`]: decision D34's
/// [`RefineOptions::front_size`] with the limb units of D69/D70, the
/// thin bridges of D96, the trimmed branches of D100, the limb rests of
/// D101, the branching pieces of D102 and the trimmed bodies of D103) count the windows in units of each
/// chain's median front size ([`WindowScale::FrontSize`]`(14)`), so that the
/// same surface meshed finer or coarser is cut in (nearly) the same places,
/// with `tip_jump` 1.7 and the thick-tip rule off; these
/// were chosen on half the Princeton benchmark's classes and reported on
/// the other half (docs/segmentation.md#window-scale). `split_ratio` is
/// 1.3 with the bridges (decision D98, both halves' choice) and 1.4 in the
/// earlier defaults (decision D44).
/// [`RefineOptions::counted`] is the refinement of decision D13 as it was
/// tuned before (windows counted in fronts, on the whole benchmark). A NaN
/// ratio or fraction turns its step off (no tip cut, no thick-tip join, no
/// split, no merging); a negative `min_fraction` is 0.
///
/// ```
/// use bfg::{segment, Bfg, Csr, RefineOptions, SegmentMethod};
/// // A path of 12 vertices seeded at vertex 0: one tip part with fronts of
/// // constant size, so refinement finds nothing to cut.
/// let g = Csr::from_edges(12, (0..11).map(|i| (i, i + 1))).unwrap();
/// let b = Bfg::new(&g, &[0]).unwrap().distill().bfg;
/// let keep_all = RefineOptions { min_fraction: 0.0, ..RefineOptions::default() };
/// let s = segment(&g, &b, &SegmentMethod::Refined(keep_all));
/// assert_eq!(s.segment_count(), 1);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefineOptions {
    /// Growth factor that ends a tip part (default 1.7). `f64::INFINITY`
    /// turns the tip cut off.
    pub tip_jump: f64,
    /// Fronts a tip part keeps at least, counted from its cap (default 12,
    /// in the unit of `scale`).
    pub tip_min_fronts: usize,
    /// Fronts before a candidate cut whose median is the limb's size
    /// (default 6).
    pub behind: usize,
    /// Fronts from a candidate cut whose median is compared (default 3).
    pub ahead: usize,
    /// A tip part whose last `behind` fronts (before its cut) have a median
    /// size of at least this share of its anchor junction's core size is as
    /// thick as the body it meets (the nose of a fuselage, not a limb) and
    /// joins that body whole (default `f64::INFINITY`: off; 0.5 in
    /// [`RefineOptions::counted`]).
    pub thick_tip: f64,
    /// Size ratio that splits a non-tip chain (default 1.3, decision D98;
    /// 1.4 in [`RefineOptions::limb_units`], [`RefineOptions::front_size`]
    /// and [`RefineOptions::counted`]).
    /// `f64::INFINITY` turns chain splitting off.
    pub split_ratio: f64,
    /// Thin bridges (decision D96, docs/segmentation.md#thin-bridges): a
    /// chain between junctions whose median core size is at most this
    /// share of the smaller of its two junctions' cores — a cup's handle,
    /// a chair's rung, a lamp's arm: a thin part that joins the body at
    /// both ends — becomes a `Body` segment of its own instead of joining
    /// the body it bridges (its chain split still applies). A ratio of
    /// sizes, so it does not change with the resolution. Default 0.5
    /// ([`RefineOptions::bridges`]); 0 in [`RefineOptions::limb_units`],
    /// [`RefineOptions::front_size`] and [`RefineOptions::counted`]. NaN or
    /// ≤ 0 is off.
    pub bridge_ratio: f64,
    /// Trimmed branches (decision D100, docs/segmentation.md#trimmed-branches):
    /// the vertices a front absorbed from the cap segments distillation
    /// trimmed off it (SPEC §3) fall into connected pieces, one per trimmed
    /// branch — a short limb, an ear, or a flat patch where fronts met on a
    /// plate. A piece whose elongation `π · span² / size` is at least this
    /// value becomes a `Tip` segment of its own instead of taking its
    /// front's segment (`span`: the BFS levels it covers, `size`: its
    /// vertex count; with ring-shaped fronts of `c` vertices, about `c / π`
    /// edges across, it is the piece's length over its diameter: a ratio of
    /// two lengths in edges, the same on a finer mesh). Pieces below
    /// `min_fraction` merge back in step 4 as any small segment. Default
    /// 0.9 ([`RefineOptions::trimmed`]); `f64::INFINITY` (NaN) is off, as in
    /// every other preset.
    pub trimmed_elongation: f64,
    /// Branching trimmed pieces (decision D102,
    /// docs/segmentation.md#branching-pieces): a trimmed piece (see
    /// `trimmed_elongation`) that is not elongated enough — several short
    /// limbs that distillation trimmed off one front, joined where they
    /// leave it — is cut at its first branching, the smallest distance
    /// (in BFS levels from the front) at which the piece's vertices beyond
    /// it fall into two connected parts of at least `min_fraction` each;
    /// each such part is judged by the same elongation and, if it is not
    /// elongated, cut again at its own first branching. What no branch
    /// takes stays with its front. Reads the graph and the BFG only.
    /// Default `true` ([`RefineOptions::branching`]); `false` in every
    /// other preset; without trimmed branches it does nothing.
    pub trimmed_split: bool,
    /// Trimmed bodies (decision D103, docs/segmentation.md#trimmed-bodies):
    /// on a BFG component without junctions (one that distilled to a path
    /// or a cycle), a front whose absorbed vertices that no trimmed branch
    /// took hold at least this share of the reached vertices — the body of
    /// a teddy or a bird whose limbs distillation trimmed, with the limbs
    /// no branch rule recovered — is a `Body` segment of its own, with its
    /// core, and cuts its chain on both sides. A share of the vertices, so
    /// it does not change with the resolution of a uniformly meshed
    /// surface. Reads the graph and the BFG only. `f64::INFINITY` (NaN) is
    /// off, as in every other preset; 0 or less makes every
    /// front of such a component that absorbed a vertex a segment.
    pub trimmed_body: f64,
    /// Limb rests (decision D101, docs/segmentation.md#limb-rests): the
    /// fronts of a tip chain after its tip cut — between the part the cut
    /// ended (a hand, a finger) and the junction the chain meets — join
    /// that junction's body unless they are at least this many fronts long,
    /// in the unit of `scale` converted with *their own* median front size
    /// (under [`WindowScale::FrontSize`]`(r)`: `limb_rest · m / r` fronts
    /// for a rest of median size `m`, a length in units of its own girth,
    /// the same on a finer mesh); then they are a `Tip` segment of their
    /// own (the arm whose hand the cut ended). Default 6
    /// ([`RefineOptions::limb_rests`]); `f64::INFINITY` (NaN) is off, as in
    /// every other preset; 0 or less makes every rest of at least one
    /// front a segment.
    pub limb_rest: f64,
    /// Fallback cut of a *junction-free* chain (a cap-to-cap path or a
    /// cycle, decision D43): when no boundary of it reaches `split_ratio`,
    /// it is cut once at its strongest boundary if that reaches this ratio
    /// (default `f64::INFINITY`: off; NaN or ≤ 1 is off too).
    pub free_split_ratio: f64,
    /// Window on each side of a candidate split (default 4).
    pub split_window: usize,
    /// Shortest piece a split leaves, in fronts (default 4).
    pub split_min_fronts: usize,
    /// Segments below this share of the reached vertices are merged into a
    /// neighbour (default 0.015; 0 keeps every segment).
    pub min_fraction: f64,
    /// The unit of the five front counts above (`tip_min_fronts`, `behind`,
    /// `ahead`, `split_window`, `split_min_fronts`): fronts, or a share of
    /// the BFG's depth ([`WindowScale`]).
    pub scale: WindowScale,
    /// Limb units (decision D69, docs/segmentation.md#limb-units): a chain
    /// between two junctions whose far side — the chain, the junction at
    /// its end and everything beyond (tips, loops, smaller units) — holds
    /// at most this share of its component's vertices, no more than lies
    /// beyond the other end, is cut like a tip chain from the far junction
    /// towards the trunk, and the far side up to the cut becomes one tip
    /// part (a hand with its fingers and forearm). Found from the leaves
    /// towards the trunk, so nested limbs work. NaN or ≤ 0 is off (default
    /// 0.25, [`RefineOptions::limb_units`]; 0 in
    /// [`RefineOptions::front_size`] and [`RefineOptions::counted`]).
    pub limb_share: f64,
    /// With limb units on: each unit's far side is one part whole — its
    /// tip chains (fingers) and the units nested in it join it however
    /// large they are (default `false`: they stay parts of their own when
    /// they hold at least `min_fraction` of the vertices).
    pub limb_whole: bool,
    /// What the size of a front is: its core count, or its perimeter read
    /// from positions ([`FrontMeasure`]; default `Core`). Only the size
    /// profile along a chain uses it; the windows of `scale` are always
    /// converted with core counts.
    pub measure: FrontMeasure,
}

/// The unit in which [`RefineOptions`] counts fronts along a chain
/// (docs/segmentation.md#window-scale).
///
/// A mesh meshed twice as finely has BFS levels about half as thick, so a
/// limb crosses about twice as many fronts: a rule that counts fronts
/// (`Fronts`) cuts a finer mesh differently. `Depth` counts in shares of
/// the BFG's *depth* `D` (its deepest front level + 1, the number of BFS
/// levels) instead, so the cut moves with the mesh. Both read only the BFG.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WindowScale {
    /// Every count is a number of fronts, as given (the rule of decision
    /// D13; `RefineOptions::counted`).
    Fronts,
    /// Every count `w` is read as `w` fronts *of a BFG with this depth*:
    /// on a BFG of depth `D` it becomes `max(1, round(w · D / reference))`
    /// fronts. A non-finite or non-positive reference is `Fronts`.
    Depth(f64),
    /// Every count `w` is read as `w` fronts *of a chain whose fronts have
    /// this median core size*: on a chain whose median front size is `m` it
    /// becomes `max(1, round(w · m / reference))` fronts. A limb's length
    /// in fronts and its fronts' size both grow in proportion as the mesh
    /// gets finer, so their ratio is a property of the shape (how many
    /// "girths" long it is). Per chain; the tip cut and the chain split use
    /// their chain's own median. A non-finite or non-positive reference is
    /// `Fronts`.
    FrontSize(f64),
}

impl Default for RefineOptions {
    /// [`RefineOptions::trimmed_bodies`]: [`RefineOptions::front_size`]
    /// (decision D34) with limb units on (`limb_share` 0.25, decision D70),
    /// thin bridges (`bridge_ratio` 0.5, decision D96), `split_ratio` 1.3
    /// (decision D98), trimmed branches (`trimmed_elongation` 0.9,
    /// decision D100), limb rests (`limb_rest` 6, decision D101),
    /// branching trimmed pieces (`trimmed_split`, decision D102) and
    /// trimmed bodies (`trimmed_body` 0.18, decision D103).
    fn default() -> Self {
        RefineOptions::trimmed_bodies()
    }
}

impl RefineOptions {
    /// The default, decision D34, under its own name (so that it stays
    /// reproducible if the default changes): windows in units of the
    /// chain's front size ([`WindowScale::FrontSize`]`(14)`), `tip_jump`
    /// 1.7, thick tips off, `split_ratio` 1.4.
    pub fn front_size() -> RefineOptions {
        RefineOptions {
            tip_jump: 1.7,
            tip_min_fronts: 12,
            thick_tip: f64::INFINITY,
            behind: 6,
            ahead: 3,
            split_ratio: 1.4,
            bridge_ratio: 0.0,
            trimmed_elongation: f64::INFINITY,
            trimmed_split: false,
            trimmed_body: f64::INFINITY,
            limb_rest: f64::INFINITY,
            free_split_ratio: f64::INFINITY,
            split_window: 4,
            split_min_fronts: 4,
            min_fraction: 0.015,
            limb_share: 0.0,
            limb_whole: false,
            scale: WindowScale::FrontSize(14.0),
            measure: FrontMeasure::Core,
        }
    }

    /// The default before decision D96 (decisions D69, D70):
    /// [`RefineOptions::front_size`] with limb units at `limb_share` 0.25,
    /// chosen on half the Princeton benchmark's classes and reported on the
    /// other half (docs/segmentation.md#limb-units).
    ///
    /// ```
    /// use bfg::RefineOptions;
    /// let o = RefineOptions::limb_units();
    /// let d = RefineOptions::default();
    /// assert_eq!(RefineOptions { bridge_ratio: 0.0, split_ratio: 1.4, trimmed_elongation: f64::INFINITY, trimmed_split: false, trimmed_body: f64::INFINITY, limb_rest: f64::INFINITY, ..d }, o);
    /// assert_eq!(RefineOptions { limb_share: 0.0, ..o }, RefineOptions::front_size());
    /// ```
    pub fn limb_units() -> RefineOptions {
        RefineOptions {
            limb_share: 0.25,
            ..RefineOptions::front_size()
        }
    }

    /// The default before decision D100 (decisions D96, D98): [`RefineOptions::limb_units`] with
    /// thin bridges at `bridge_ratio` 0.5 — a chain between two junctions
    /// whose median front is at most half the smaller junction's core is a
    /// segment of its own (a cup's handle, a chair's rung) — and chains
    /// split at a size ratio of 1.3 instead of 1.4. The ratio was chosen on
    /// half B of the Princeton benchmark's classes and reported on half A,
    /// the split ratio chosen on both halves
    /// (docs/segmentation.md#thin-bridges).
    ///
    /// ```
    /// use bfg::RefineOptions;
    /// let o = RefineOptions::bridges();
    /// assert_eq!(RefineOptions::trimmed(), RefineOptions { trimmed_elongation: 0.9, ..o });
    /// assert_eq!((o.bridge_ratio, o.split_ratio, o.limb_share), (0.5, 1.3, 0.25));
    /// ```
    pub fn bridges() -> RefineOptions {
        RefineOptions {
            bridge_ratio: 0.5,
            split_ratio: 1.3,
            ..RefineOptions::limb_units()
        }
    }

    /// The default before decision D101 (decision D100): [`RefineOptions::bridges`] with trimmed
    /// branches at `trimmed_elongation` 0.9 — a limb that distillation
    /// trimmed as a short cap segment (a teddy's arm on a BFG that distilled
    /// to a path) is a segment again when it is about as long as it is
    /// wide. Both halves of the Princeton benchmark's classes chose 0.9, each
    /// reported on the other (docs/segmentation.md#trimmed-branches).
    ///
    /// ```
    /// use bfg::RefineOptions;
    /// let o = RefineOptions::trimmed();
    /// assert_eq!(RefineOptions { limb_rest: f64::INFINITY, trimmed_split: false, trimmed_body: f64::INFINITY, ..RefineOptions::default() }, o);
    /// assert_eq!(RefineOptions { trimmed_elongation: f64::INFINITY, ..o }, RefineOptions::bridges());
    /// ```
    pub fn trimmed() -> RefineOptions {
        RefineOptions {
            trimmed_elongation: 0.9,
            ..RefineOptions::bridges()
        }
    }

    /// The default before decision D102 (decision D101): [`RefineOptions::trimmed`] with limb
    /// rests at `limb_rest` 6 — the fronts of a tip chain between its tip
    /// cut and the junction it meets stay a segment of their own, instead of
    /// joining the body, when they are at least 6 fronts of a chain whose
    /// fronts have 14 core vertices long (about 1.3 of their own diameters):
    /// an arm whose hand or finger the cut ended. Chosen on half A of the
    /// Princeton benchmark's classes and reported on half B
    /// (docs/segmentation.md#limb-rests).
    ///
    /// ```
    /// use bfg::RefineOptions;
    /// let o = RefineOptions::limb_rests();
    /// assert_eq!(o, RefineOptions { trimmed_split: false, trimmed_body: f64::INFINITY, ..RefineOptions::default() });
    /// assert_eq!(RefineOptions { limb_rest: f64::INFINITY, ..o }, RefineOptions::trimmed());
    /// ```
    pub fn limb_rests() -> RefineOptions {
        RefineOptions {
            limb_rest: 6.0,
            ..RefineOptions::trimmed()
        }
    }

    /// The default before decision D103 (decision D102): [`RefineOptions::limb_rests`] with
    /// branching trimmed pieces — a trimmed piece that is not elongated
    /// (a teddy's legs and tail, trimmed off one front and joined
    /// where they leave it) is cut at its first branching, and each branch
    /// is judged by the same elongation, 0.9. Measured on both halves of
    /// the Princeton benchmark's classes, each reported on the other
    /// (docs/segmentation.md#branching-pieces).
    ///
    /// ```
    /// use bfg::RefineOptions;
    /// let o = RefineOptions::branching();
    /// assert_eq!(o, RefineOptions { trimmed_body: f64::INFINITY, ..RefineOptions::default() });
    /// assert_eq!(RefineOptions { trimmed_split: false, ..o }, RefineOptions::limb_rests());
    /// ```
    pub fn branching() -> RefineOptions {
        RefineOptions {
            trimmed_split: true,
            ..RefineOptions::limb_rests()
        }
    }

    /// The default (decision D103): [`RefineOptions::branching`] with
    /// trimmed bodies at `trimmed_body` 0.18 — on a BFG component without
    /// junctions (distilled to a path: a bird from wing tip to wing tip, a
    /// teddy from foot to nose), a front whose absorbed vertices that no
    /// trimmed branch took hold at least 18% of the reached vertices is the
    /// body, a segment of its own that cuts the path on both sides. Chosen
    /// on half A of the Princeton benchmark's classes and reported on
    /// half B (docs/segmentation.md#trimmed-bodies).
    ///
    /// ```
    /// use bfg::RefineOptions;
    /// let o = RefineOptions::trimmed_bodies();
    /// assert_eq!(o, RefineOptions::default());
    /// assert_eq!(RefineOptions { trimmed_body: f64::INFINITY, ..o }, RefineOptions::branching());
    /// ```
    pub fn trimmed_bodies() -> RefineOptions {
        RefineOptions {
            trimmed_body: 0.18,
            ..RefineOptions::branching()
        }
    }

    /// The refinement measured on geodesic levels (decision D90,
    /// docs/segmentation.md#geodesic-levels; with
    /// [`SeedOptions::geodesic_levels`](crate::SeedOptions::geodesic_levels)):
    /// [`RefineOptions::limb_units`] with the [`FrontMeasure::Area`]
    /// measure, windows in units of 7 levels of girth
    /// ([`WindowScale::FrontSize`]`(7)`) and `tip_jump` 2.0, chosen on half
    /// A of the Princeton benchmark's classes together with the 10 bands
    /// and reported on half B. An option, not the default.
    ///
    /// ```
    /// use bfg::{FrontMeasure, RefineOptions};
    /// let o = RefineOptions::geodesic_levels();
    /// assert_eq!((o.measure, o.tip_jump), (FrontMeasure::Area, 2.0));
    /// ```
    pub fn geodesic_levels() -> RefineOptions {
        RefineOptions {
            tip_jump: 2.0,
            scale: WindowScale::FrontSize(7.0),
            measure: FrontMeasure::Area,
            ..RefineOptions::limb_units()
        }
    }

    /// The refinement of decision D13 as it was tuned (on the whole
    /// benchmark): every window counted in fronts
    /// ([`WindowScale::Fronts`]). Kept so that comparisons with it stay
    /// reproducible; its segmentation changes with the mesh resolution.
    pub fn counted() -> RefineOptions {
        // The same counts as the default; another growth factor, the
        // thick-tip rule on, and the counts read in fronts.
        RefineOptions {
            tip_jump: 1.5,
            thick_tip: 0.5,
            scale: WindowScale::Fronts,
            ..RefineOptions::front_size()
        }
    }

    /// These options with every front count converted to fronts of a BFG
    /// of depth `depth` (see [`WindowScale`]); `scale` becomes `Fronts`.
    /// O(1).
    ///
    /// ```
    /// use bfg::{RefineOptions, WindowScale};
    /// let o = RefineOptions { scale: WindowScale::Depth(50.0), ..RefineOptions::counted() };
    /// let at100 = o.in_fronts(100);
    /// assert_eq!((at100.tip_min_fronts, at100.behind, at100.ahead), (24, 12, 6));
    /// assert_eq!(o.in_fronts(5).ahead, 1); // never below 1
    /// ```
    pub fn in_fronts(&self, depth: usize) -> RefineOptions {
        match self.scale {
            WindowScale::Depth(r) if r.is_finite() && r > 0.0 => self.times(depth as f64 / r),
            WindowScale::FrontSize(_) => *self,
            _ => RefineOptions {
                scale: WindowScale::Fronts,
                ..*self
            },
        }
    }

    /// For a chain whose median front size is `m`: the counts in fronts
    /// under [`WindowScale::FrontSize`] (otherwise unchanged). O(1).
    pub(crate) fn for_chain(&self, m: f64) -> RefineOptions {
        match self.scale {
            WindowScale::FrontSize(r) if r.is_finite() && r > 0.0 => self.times(m / r),
            WindowScale::FrontSize(_) => RefineOptions {
                scale: WindowScale::Fronts,
                ..*self
            },
            _ => *self,
        }
    }

    /// Every front count times `k` (rounded, at least 1), in fronts.
    fn times(&self, k: f64) -> RefineOptions {
        let w = |n: usize| ((n as f64 * k).round() as usize).max(1);
        RefineOptions {
            tip_min_fronts: w(self.tip_min_fronts),
            behind: w(self.behind),
            ahead: w(self.ahead),
            split_window: w(self.split_window),
            split_min_fronts: w(self.split_min_fronts),
            limb_rest: self.limb_rest * k,
            scale: WindowScale::Fronts,
            ..*self
        }
    }
}
