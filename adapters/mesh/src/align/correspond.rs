//! Algorithm 5: feature correspondences by greedy matching of Eq. 7.4
//! distances, ranked by dRMS (Eq. 7.3) (docs/alignment.md#correspondence).

use super::types::FeatureKind;

/// One candidate correspondence.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Hypothesis {
    /// (source feature, target feature), by source feature.
    pub pairs: Vec<(u32, u32)>,
    pub drms: f64,
}

/// The feature side of one mesh as Algorithm 5 reads it.
pub(crate) struct Side<'a> {
    pub kinds: &'a [FeatureKind],
    /// Row-major n × n Eq. 7.4 distances.
    pub dist: &'a [f64],
}

impl Side<'_> {
    fn n(&self) -> usize {
        self.kinds.len()
    }
    fn d(&self, i: usize, j: usize) -> f64 {
        self.dist[i * self.n() + j]
    }
}

/// Algorithm 5 over every same-kind anchor pair `(v_P, v_Q)`, in order of
/// `v_P` then `v_Q`: the anchor, then for every other source feature `l`
/// (ascending) the target feature `m ≠ v_Q` of `l`'s kind minimising
/// `|dist_P(v_P, l) − dist_Q(v_Q, m)|` (ties: smallest `m`), if any. A
/// target feature may be used twice. The `keep` sets of lowest dRMS are
/// returned, distinct, lowest first (ties: first in anchor order).
///
/// Cost O(n_P² n_Q² ) for the matching and the dRMS of every anchor pair.
pub(crate) fn hypotheses(p: &Side, q: &Side, keep: usize) -> Vec<Hypothesis> {
    let mut all: Vec<Hypothesis> = Vec::new();
    for a in 0..p.n() {
        for b in 0..q.n() {
            if p.kinds[a] != q.kinds[b] {
                continue;
            }
            let pairs = greedy(p, q, a, b);
            let drms = drms(p, q, &pairs);
            all.push(Hypothesis { pairs, drms });
        }
    }
    // Stable: equal dRMS keep anchor order.
    all.sort_by(|x, y| x.drms.total_cmp(&y.drms));
    let mut out: Vec<Hypothesis> = Vec::new();
    for h in all {
        if out.len() >= keep {
            break;
        }
        if !out.iter().any(|o| o.pairs == h.pairs) {
            out.push(h);
        }
    }
    out
}

/// The correspondence grown from the anchor `(a, b)` (Algorithm 5's inner loop).
pub(crate) fn greedy(p: &Side, q: &Side, a: usize, b: usize) -> Vec<(u32, u32)> {
    let mut pairs = Vec::with_capacity(p.n());
    for l in 0..p.n() {
        if l == a {
            pairs.push((a as u32, b as u32));
            continue;
        }
        let want = p.d(a, l);
        let mut best: Option<(f64, usize)> = None;
        for m in 0..q.n() {
            if m == b || q.kinds[m] != p.kinds[l] {
                continue;
            }
            let diff = (want - q.d(b, m)).abs();
            if best.is_none_or(|(bd, _)| diff.total_cmp(&bd).is_lt()) {
                best = Some((diff, m));
            }
        }
        if let Some((_, m)) = best {
            pairs.push((l as u32, m as u32));
        }
    }
    pairs
}

/// Eq. 7.3: `dRMS² = (1/n²) Σ_k Σ_l (dist_P(a_k, a_l) − dist_Q(b_k, b_l))²`.
pub(crate) fn drms(p: &Side, q: &Side, pairs: &[(u32, u32)]) -> f64 {
    let n = pairs.len();
    if n == 0 {
        return 0.0;
    }
    let mut s = 0.0;
    for &(ak, bk) in pairs {
        for &(al, bl) in pairs {
            let e = p.d(ak as usize, al as usize) - q.d(bk as usize, bl as usize);
            s += e * e;
        }
    }
    (s / (n * n) as f64).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use FeatureKind::{Cap, Junction};

    #[test]
    fn identical_sides_match_themselves_first() {
        // Junction 0 with caps 1, 2, 3 at distances 1, 2, 3.
        let kinds = [Junction, Cap, Cap, Cap];
        #[rustfmt::skip]
        let d = [
            0.0, 1.0, 2.0, 3.0,
            1.0, 0.0, 3.0, 4.0,
            2.0, 3.0, 0.0, 5.0,
            3.0, 4.0, 5.0, 0.0,
        ];
        let s = Side {
            kinds: &kinds,
            dist: &d,
        };
        let h = hypotheses(&s, &s, 3);
        assert_eq!(h[0].pairs, vec![(0, 0), (1, 1), (2, 2), (3, 3)]);
        assert_eq!(h[0].drms, 0.0);
        assert!(h[1].drms > 0.0);
        // Distinct sets only.
        assert_ne!(h[1].pairs, h[2].pairs);
    }

    #[test]
    fn ties_go_to_the_smallest_target_id() {
        // Caps 1 and 2 of Q are both at distance 2 from the junction: cap 1
        // of P (distance 2) takes target 1, the smaller id, and so does cap 2
        // (a target may be used twice).
        let kp = [Junction, Cap, Cap];
        let dp = [0.0, 2.0, 2.0, 2.0, 0.0, 4.0, 2.0, 4.0, 0.0];
        let p = Side {
            kinds: &kp,
            dist: &dp,
        };
        let pairs = greedy(&p, &p, 0, 0);
        assert_eq!(pairs, vec![(0, 0), (1, 1), (2, 1)]);
        // dRMS by hand: the pairs' distance matrices differ in entries
        // (1,2) and (2,1) by 4 − 0, and agree elsewhere: sqrt(2·16/9).
        assert!((drms(&p, &p, &pairs) - (32.0f64 / 9.0).sqrt()).abs() < 1e-15);
        // Over all anchors the identity (from anchor (1, 1)) wins with 0.
        let h = hypotheses(&p, &p, 1);
        assert_eq!(h[0].pairs, vec![(0, 0), (1, 1), (2, 2)]);
    }

    #[test]
    fn equal_drms_keeps_anchor_order() {
        // Two caps only, symmetric: anchors (0,0) and (0,1) give {(0,0),(1,1)}
        // and {(0,1),(1,0)}, both dRMS 0; the first anchor wins.
        let k = [Cap, Cap];
        let d = [0.0, 1.0, 1.0, 0.0];
        let s = Side {
            kinds: &k,
            dist: &d,
        };
        let h = hypotheses(&s, &s, 1);
        assert_eq!(h.len(), 1);
        assert_eq!(h[0].pairs, vec![(0, 0), (1, 1)]);
    }

    #[test]
    fn no_same_kind_anchor_gives_nothing() {
        let p = Side {
            kinds: &[Cap],
            dist: &[0.0],
        };
        let q = Side {
            kinds: &[Junction],
            dist: &[0.0],
        };
        assert!(hypotheses(&p, &q, 5).is_empty());
    }
}
