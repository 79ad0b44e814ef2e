//! The benchmark's cases: which mesh instance is aligned to which, for each
//! condition (docs/benchmark.md#alignment-benchmark).
//!
//! - (i) identical: per mesh `M`, `X0(M)` onto `X1(M)`;
//! - (ii) identical with noise: per mesh, `X0(M)` onto `X1(noisy M)`;
//! - (iii) same class: per class, the self-pairs `X0(M_P)` onto
//!   `X1(noisy M_P)` and, for each unordered pair `P < Q`, both directions
//!   `X0(M_P)` onto `X1(noisy M_Q)` and `X0(M_Q)` onto `X1(noisy M_P)`,
//!   whose errors Eq. 7.6 averages into one value — 20 + 190 values for a
//!   class of 20.
//!
//! Each case is one value of the performance curve. Enumeration is
//! deterministic: condition, then class (byte order), then `p`, then `q`.

use crate::psb::dataset::MeshEntry;

/// A benchmark condition (SPEC §7.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Condition {
    /// (i): `X0(M)` onto `X1(M)`.
    Identical,
    /// (ii): `X0(M)` onto `X1(noisy M)`.
    Noisy,
    /// (iii): `X0(M_P)` onto `X1(noisy M_Q)`, `P` and `Q` of one class.
    SameClass,
}

impl Condition {
    /// All three, in order.
    pub const ALL: [Condition; 3] = [Condition::Identical, Condition::Noisy, Condition::SameClass];

    /// `c` of the seed formula: 1, 2, 3.
    pub fn number(self) -> u8 {
        match self {
            Condition::Identical => 1,
            Condition::Noisy => 2,
            Condition::SameClass => 3,
        }
    }

    /// The name in the tables: `i`, `ii`, `iii`.
    ///
    /// ```
    /// use bfg_eval::align_bench::cases::Condition;
    /// assert_eq!(Condition::SameClass.name(), "iii");
    /// assert_eq!(Condition::from_name("ii"), Some(Condition::Noisy));
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Condition::Identical => "i",
            Condition::Noisy => "ii",
            Condition::SameClass => "iii",
        }
    }

    /// The condition named `name` ([`Condition::name`]).
    pub fn from_name(name: &str) -> Option<Condition> {
        Condition::ALL.into_iter().find(|c| c.name() == name)
    }

    /// Whether the target carries the vertex noise.
    pub fn noisy_target(self) -> bool {
        self != Condition::Identical
    }
}

/// One value of a performance curve: mesh `p` aligned onto mesh `q` under
/// `condition` and, when `p ≠ q`, also `q` onto `p` (Eq. 7.6).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    /// The condition.
    pub condition: Condition,
    /// The class of both meshes.
    pub class: String,
    /// The first mesh (the source of the first direction).
    pub p: u32,
    /// The second mesh, `p` itself for a self-pair; `p < q` otherwise.
    pub q: u32,
}

impl Case {
    /// The directions `(source, target)` aligned for this case: one for a
    /// self-pair, both for `p ≠ q`.
    ///
    /// ```
    /// use bfg_eval::align_bench::cases::{Case, Condition};
    /// let c = Case { condition: Condition::SameClass, class: "Ant".into(), p: 81, q: 82 };
    /// assert_eq!(c.directions(), vec![(81, 82), (82, 81)]);
    /// ```
    pub fn directions(&self) -> Vec<(u32, u32)> {
        if self.p == self.q {
            vec![(self.p, self.p)]
        } else {
            vec![(self.p, self.q), (self.q, self.p)]
        }
    }

    /// Whether both meshes have odd ids (held out from the defaults' tuning,
    /// which used even ids only).
    pub fn odd(&self) -> bool {
        self.p % 2 == 1 && self.q % 2 == 1
    }
}

/// Every case of `meshes` (sorted by id), in the order of the module docs:
/// per class of `n` meshes, `n` cases for (i), `n` for (ii), and
/// `n + n(n − 1)/2` for (iii). O(Σ n²).
///
/// ```
/// use bfg_eval::align_bench::cases::{cases, Condition};
/// use bfg_eval::psb::dataset::MeshEntry;
/// let e = |id, c: &str| MeshEntry { id, class: c.into() };
/// let all = cases(&[e(1, "A"), e(2, "A"), e(3, "A"), e(9, "B")]);
/// let iii = all.iter().filter(|c| c.condition == Condition::SameClass).count();
/// assert_eq!(all.len(), 4 + 4 + iii);
/// assert_eq!(iii, 3 + 3 + 1); // A: 3 self-pairs + 3 pairs; B: 1 self-pair
/// ```
pub fn cases(meshes: &[MeshEntry]) -> Vec<Case> {
    let mut classes: Vec<&str> = meshes.iter().map(|m| m.class.as_str()).collect();
    classes.sort_unstable();
    classes.dedup();
    let mut out = Vec::new();
    for condition in Condition::ALL {
        for class in &classes {
            let ids: Vec<u32> = meshes
                .iter()
                .filter(|m| m.class == *class)
                .map(|m| m.id)
                .collect();
            let case = |p, q| Case {
                condition,
                class: class.to_string(),
                p,
                q,
            };
            for (i, &p) in ids.iter().enumerate() {
                out.push(case(p, p));
                if condition == Condition::SameClass {
                    for &q in &ids[i + 1..] {
                        out.push(case(p, q));
                    }
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_class_of_twenty_gives_210_values_in_iii() {
        let meshes: Vec<MeshEntry> = (81..101)
            .map(|id| MeshEntry {
                id,
                class: "Ant".into(),
            })
            .collect();
        let all = cases(&meshes);
        let n = |c: Condition| all.iter().filter(|x| x.condition == c).count();
        assert_eq!(
            (
                n(Condition::Identical),
                n(Condition::Noisy),
                n(Condition::SameClass)
            ),
            (20, 20, 210)
        );
        let iii: Vec<&Case> = all
            .iter()
            .filter(|x| x.condition == Condition::SameClass)
            .collect();
        assert_eq!(iii.iter().filter(|c| c.p == c.q).count(), 20);
        assert!(iii.iter().all(|c| c.p <= c.q));
        let directions: usize = iii.iter().map(|c| c.directions().len()).sum();
        assert_eq!(directions, 20 + 2 * 190);
        // Odd ids 81, 83, …, 99: 10 self-pairs and 45 pairs.
        assert_eq!(iii.iter().filter(|c| c.odd()).count(), 55);
        assert_eq!((iii[0].p, iii[0].q, iii[1].q), (81, 81, 82));
    }
}
