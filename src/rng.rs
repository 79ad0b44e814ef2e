//! SplitMix64, the generator fixed for TopoBFG's random seeds (docs/algorithms.md#splitmix64).

/// The standard SplitMix64 generator (Steele, Lea & Flood 2014), so that
/// TopoBFG's draws agree with any other implementation of the rule in docs/algorithms.md#topobfg.
///
/// ```
/// let mut r = bfg::SplitMix64::new(0);
/// assert_eq!(r.next_u64(), 0xE220A8397B1DCDAF);
/// ```
#[derive(Clone, Debug)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator seeded with `seed` (any value, 0 included). O(1).
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    /// The next 64-bit output; the sequence has period 2⁶⁴. O(1).
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}
