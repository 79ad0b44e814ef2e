//! The dissertation's published skeleton figures (docs/benchmark.md#dissertation-figures):
//! per class, Table 6.1 % inside, Tables 6.2 and 6.3 J±1 and C±1, Table 4.1
//! rounds, printed beside ours in `skeleton.md` and the `table*.csv` files.
//! Constant data; the look-ups cost O(classes) and never fail (a class the
//! dissertation lacks is `None`).

/// One class of the dissertation's figures (docs/benchmark.md#dissertation-figures).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dissertation {
    /// Class name.
    pub class: &'static str,
    /// Table 6.1: % inside.
    pub inside: f64,
    /// Table 6.2 (AutoBFG): J±1 %.
    pub auto_j: f64,
    /// Table 6.2: C±1 %.
    pub auto_c: f64,
    /// Table 6.3 (TopoBFG): J±1 %.
    pub topo_j: f64,
    /// Table 6.3: C±1 %.
    pub topo_c: f64,
    /// Table 4.1: mean distillation rounds.
    pub rounds: f64,
}

const fn d(
    class: &'static str,
    inside: f64,
    auto_j: f64,
    auto_c: f64,
    topo_j: f64,
    topo_c: f64,
    rounds: f64,
) -> Dissertation {
    Dissertation {
        class,
        inside,
        auto_j,
        auto_c,
        topo_j,
        topo_c,
        rounds,
    }
}

/// The dissertation's figures per class, copied from its Tables 4.1 and 6.1–6.3 (docs/benchmark.md#dissertation-figures).
pub const DISSERTATION: [Dissertation; 19] = [
    d("Airplane", 98.66, 90.0, 50.0, 85.0, 60.0, 1.1),
    d("Ant", 97.5, 95.0, 90.0, 95.0, 95.0, 2.25),
    d("Armadillo", 98.18, 90.0, 100.0, 95.0, 90.0, 2.9),
    d("Bearing", 93.37, 85.0, 85.0, 85.0, 95.0, 1.5),
    d("Bird", 91.6, 85.0, 60.0, 90.0, 55.0, 1.9),
    d("Bust", 90.27, 95.0, 95.0, 100.0, 100.0, 1.65),
    d("Chair", 95.5, 55.0, 90.0, 70.0, 90.0, 2.5),
    d("Cup", 39.58, 90.0, 100.0, 90.0, 100.0, 1.7),
    d("Fish", 97.71, 95.0, 90.0, 90.0, 90.0, 1.8),
    d("Fourleg", 96.85, 75.0, 80.0, 95.0, 95.0, 2.3),
    d("Glasses", 97.64, 95.0, 90.0, 90.0, 85.0, 1.4),
    d("Hand", 97.59, 80.0, 95.0, 85.0, 90.0, 2.6),
    d("Human", 97.0, 95.0, 90.0, 95.0, 100.0, 2.55),
    d("Mech", 85.21, 100.0, 100.0, 100.0, 100.0, 1.15),
    d("Octopus", 96.19, 65.0, 90.0, 80.0, 95.0, 2.0),
    d("Plier", 98.08, 95.0, 90.0, 95.0, 90.0, 1.6),
    d("Table", 87.83, 85.0, 65.0, 85.0, 45.0, 1.85),
    d("Teddy", 95.84, 75.0, 30.0, 55.0, 40.0, 1.9),
    d("Vase", 93.68, 90.0, 85.0, 60.0, 95.0, 2.1),
];

/// The dissertation's row of `class`, if it has one. O(classes).
///
/// ```
/// use bfg_eval::psb::dissertation::dissertation;
/// assert_eq!(dissertation("Ant").map(|d| d.rounds), Some(2.25));
/// assert!(dissertation("Spaceship").is_none());
/// ```
pub fn dissertation(class: &str) -> Option<&'static Dissertation> {
    DISSERTATION.iter().find(|d| d.class == class)
}

/// The dissertation's `ALL` figure of column `f`: the mean over its 19
/// classes (the benchmark's rule, like our `ALL` rows).
///
/// ```
/// use bfg_eval::psb::dissertation::dissertation_mean;
/// assert!((dissertation_mean(|d| d.rounds) - 1.934).abs() < 1e-3);
/// ```
pub fn dissertation_mean(f: fn(&Dissertation) -> f64) -> f64 {
    DISSERTATION.iter().map(f).sum::<f64>() / DISSERTATION.len() as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reference_is_complete() {
        assert_eq!(DISSERTATION.len(), 19);
        assert_eq!(dissertation("Cup").unwrap().inside, 39.58);
        let m = dissertation_mean(|d| d.rounds);
        assert!((m - 36.75 / 19.0).abs() < 1e-12, "{m}"); // docs/benchmark.md#dissertation-figures: 1.93
    }
}
