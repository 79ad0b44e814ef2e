//! How per-mesh figures become per-class figures and one overall figure,
//! `ALL`: the aggregation rule, kept apart from the metrics.
//!
//! The Princeton benchmark (docs/benchmark.md#aggregation) aggregates in three levels:
//!
//! 1. per mesh, the mean over its human segmentations — that is the
//!    metrics' part, [`MeshEvaluator::evaluate`];
//! 2. per class, the mean over its meshes;
//! 3. `ALL`, the mean of the class means, so that every class weighs the
//!    same whatever its size.
//!
//! Levels 2 and 3 are an [`Aggregation`]: [`Aggregation::BENCHMARK`] is the
//! benchmark's rule (the one `bfg psb-bench` uses, so its figures compare
//! with the published ones); [`Aggregation::MeanOverMeshes`] weighs every
//! mesh the same instead. Both give the same class means; only `ALL`
//! differs, and only when the classes differ in size.
//!
//! Any [`Mean`] value aggregates: [`Scores`] (the Cut Discrepancy averaged
//! over the meshes where it is defined) and plain `f64` (e.g. segment counts).
//!
//! ```
//! use bfg_eval::aggregation::Aggregation;
//! let per_mesh = [("Ant", 1.0), ("Ant", 3.0), ("Cup", 8.0)];
//! let bench = Aggregation::BENCHMARK.aggregate(&per_mesh);
//! assert_eq!((bench.classes[0].mean, bench.classes[1].mean), (2.0, 8.0));
//! assert_eq!(bench.all, 5.0); // (2 + 8) / 2
//! let meshes = Aggregation::MeanOverMeshes.aggregate(&per_mesh);
//! assert_eq!(meshes.all, 4.0); // (1 + 3 + 8) / 3
//! ```
//!
//! [`MeshEvaluator::evaluate`]: crate::metrics::MeshEvaluator::evaluate

use crate::metrics::Scores;

/// A value with a mean, as [`Aggregation`] needs.
pub trait Mean: Copy {
    /// The mean of `values`. Called with at least one value by
    /// [`Aggregation::aggregate`]; for an empty slice the implementations
    /// here give NaN (and a `None` Cut Discrepancy).
    fn mean(values: &[Self]) -> Self;
}

impl Mean for f64 {
    /// `Σ values / n`, summed in order. O(n).
    fn mean(values: &[f64]) -> f64 {
        values.iter().sum::<f64>() / values.len() as f64
    }
}

impl Mean for Scores {
    /// [`Scores::mean`]: field by field, the Cut Discrepancy over the
    /// values where it is defined. O(n).
    fn mean(values: &[Scores]) -> Scores {
        Scores::mean(values)
    }
}

/// How per-mesh values are combined: per class the mean over its meshes
/// (always), and `ALL` by the chosen rule.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Aggregation {
    /// `ALL` is the mean of the class means: every class weighs the same.
    /// The Princeton benchmark's rule ([`Aggregation::BENCHMARK`]).
    #[default]
    MeanOfClassMeans,
    /// `ALL` is the mean over all meshes: every mesh weighs the same, so a
    /// large class weighs more.
    MeanOverMeshes,
}

impl Aggregation {
    /// The Princeton benchmark's rule: `ALL` is the mean of the class means.
    pub const BENCHMARK: Aggregation = Aggregation::MeanOfClassMeans;

    /// The rule in words, for table captions: `per class the mean over its
    /// meshes, ALL the mean of the class means` (or `… the mean over all
    /// meshes`).
    ///
    /// ```
    /// use bfg_eval::aggregation::Aggregation;
    /// assert!(Aggregation::BENCHMARK.rule().ends_with("ALL the mean of the class means"));
    /// ```
    pub fn rule(self) -> &'static str {
        match self {
            Aggregation::MeanOfClassMeans => {
                "per class the mean over its meshes, ALL the mean of the class means"
            }
            Aggregation::MeanOverMeshes => {
                "per class the mean over its meshes, ALL the mean over all meshes"
            }
        }
    }

    /// Aggregates per-mesh values `(class, value)`: one [`ClassMean`] per
    /// class, sorted by class name (byte order), each the [`Mean`] of its
    /// meshes' values in input order; then `ALL` by this rule.
    ///
    /// Cost O(m log m) for `m` meshes. No mesh gives no class and an `ALL`
    /// of `T::mean(&[])` (NaN for `f64` and [`Scores`]).
    ///
    /// ```
    /// use bfg_eval::aggregation::Aggregation;
    /// use bfg_eval::metrics::Scores;
    /// let s = |hd| Scores { cd: None, hd, rm: 0.0, rf: 0.0, ri: 0.0, gce: 0.0, lce: 0.0 };
    /// let agg = Aggregation::BENCHMARK.aggregate(&[("Cup", s(0.2)), ("Ant", s(0.4)), ("Ant", s(0.6))]);
    /// assert_eq!(agg.classes[0].class, "Ant");
    /// assert!((agg.all.hd - 0.35).abs() < 1e-12); // (0.5 + 0.2) / 2
    /// assert_eq!(agg.all.cd, None);
    /// ```
    pub fn aggregate<S: AsRef<str>, T: Mean>(self, per_mesh: &[(S, T)]) -> Aggregate<T> {
        let classes: Vec<ClassMean<T>> = by_class(per_mesh)
            .into_iter()
            .map(|(class, values)| ClassMean {
                class: class.to_string(),
                meshes: values.len(),
                mean: T::mean(&values),
            })
            .collect();
        let all = match self {
            Aggregation::MeanOfClassMeans => {
                T::mean(&classes.iter().map(|c| c.mean).collect::<Vec<_>>())
            }
            Aggregation::MeanOverMeshes => {
                T::mean(&per_mesh.iter().map(|(_, v)| *v).collect::<Vec<_>>())
            }
        };
        Aggregate {
            rule: self,
            classes,
            all,
        }
    }
}

/// The mean of one class's meshes.
#[derive(Clone, Debug, PartialEq)]
pub struct ClassMean<T = Scores> {
    /// The class name.
    pub class: String,
    /// Number of meshes in the class.
    pub meshes: usize,
    /// The [`Mean`] of the class's per-mesh values.
    pub mean: T,
}

/// Per-class means and `ALL`, from [`Aggregation::aggregate`].
#[derive(Clone, Debug, PartialEq)]
pub struct Aggregate<T = Scores> {
    /// The rule `all` was formed by.
    pub rule: Aggregation,
    /// One entry per class, sorted by class name (byte order).
    pub classes: Vec<ClassMean<T>>,
    /// The overall figure, by `rule`.
    pub all: T,
}

/// Groups per-mesh values `(class, value)` by class: the classes sorted by
/// name (byte order), each with its values in input order. Cost O(m log m).
///
/// ```
/// let g = bfg_eval::aggregation::by_class(&[("B", 1), ("A", 2), ("B", 3)]);
/// assert_eq!(g, vec![("A", vec![2]), ("B", vec![1, 3])]);
/// ```
pub fn by_class<S: AsRef<str>, T: Copy>(per_mesh: &[(S, T)]) -> Vec<(&str, Vec<T>)> {
    let mut order: Vec<usize> = (0..per_mesh.len()).collect();
    order.sort_by(|&a, &b| per_mesh[a].0.as_ref().cmp(per_mesh[b].0.as_ref()));
    let mut out: Vec<(&str, Vec<T>)> = Vec::new();
    for i in order {
        let (class, value) = (per_mesh[i].0.as_ref(), per_mesh[i].1);
        match out.last_mut() {
            Some((c, v)) if *c == class => v.push(value),
            _ => out.push((class, vec![value])),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(cd: Option<f64>, hd: f64) -> Scores {
        Scores {
            cd,
            hd,
            rm: hd,
            rf: 0.0,
            ri: 0.0,
            gce: 0.0,
            lce: 0.0,
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    fn per_mesh() -> Vec<(&'static str, Scores)> {
        vec![
            ("B", s(Some(1.0), 0.1)),
            ("A", s(None, 0.2)),
            ("B", s(None, 0.3)),
            ("A", s(Some(3.0), 0.4)),
            ("B", s(Some(2.0), 0.5)),
            ("C", s(None, 0.9)),
        ]
    }

    #[test]
    fn the_benchmark_takes_the_mean_of_class_means() {
        let agg = Aggregation::BENCHMARK.aggregate(&per_mesh());
        assert_eq!(agg.rule, Aggregation::MeanOfClassMeans);
        let names: Vec<&str> = agg.classes.iter().map(|c| c.class.as_str()).collect();
        assert_eq!(names, ["A", "B", "C"]);
        assert_eq!(agg.classes[1].meshes, 3);
        // Class CD: A 3 (one defined), B 1.5, C undefined; ALL = (3 + 1.5) / 2.
        assert_eq!(agg.classes[0].mean.cd, Some(3.0));
        assert_eq!(agg.classes[1].mean.cd, Some(1.5));
        assert_eq!(agg.classes[2].mean.cd, None);
        assert_eq!(agg.all.cd, Some(2.25));
        // HD: A 0.3, B 0.3, C 0.9 → 0.5 (not the mesh mean 0.4).
        assert!(close(agg.all.hd, 0.5));
    }

    #[test]
    fn mean_over_meshes_weighs_every_mesh_the_same() {
        let bench = Aggregation::BENCHMARK.aggregate(&per_mesh());
        let agg = Aggregation::MeanOverMeshes.aggregate(&per_mesh());
        assert_eq!(agg.rule, Aggregation::MeanOverMeshes);
        // The same classes; ALL over the six meshes: HD 2.4 / 6, CD over
        // the three defined, (1 + 3 + 2) / 3.
        assert_eq!(agg.classes, bench.classes);
        assert!(close(agg.all.hd, 0.4));
        assert_eq!(agg.all.cd, Some(2.0));
        // Equal class sizes: both rules agree.
        let even = [("A", 1.0), ("B", 2.0), ("A", 3.0), ("B", 6.0)];
        assert_eq!(
            Aggregation::MeanOverMeshes.aggregate(&even).all,
            Aggregation::BENCHMARK.aggregate(&even).all
        );
    }

    #[test]
    fn no_mesh_gives_no_class_and_nan() {
        let no_scores: [(&str, Scores); 0] = [];
        let agg = Aggregation::BENCHMARK.aggregate(&no_scores);
        assert!(agg.classes.is_empty());
        assert!(agg.all.hd.is_nan() && agg.all.cd.is_none());
        let none: [(&str, f64); 0] = [];
        assert!(Aggregation::MeanOverMeshes.aggregate(&none).all.is_nan());
        assert_eq!(Aggregation::default(), Aggregation::BENCHMARK);
    }
}
