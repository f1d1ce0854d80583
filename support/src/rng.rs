//! SplitMix64, the one reproducible generator of the tests: every test
//! that draws its cases from a seed draws them from here, so the same seed
//! gives the same numbers in every file (and the figures the tests print
//! and the data committed from them stay as they are).
//!
//! The float methods differ in how they make a float of the 64 bits, and
//! each is kept because some test's numbers depend on it:
//! [`next_f64`](SplitMix64::next_f64) and [`uniform`](SplitMix64::uniform)
//! use the top 53 bits as `k / 2^53` (in `[0, 1)`);
//! [`signed`](SplitMix64::signed) is `2 k / 2^53 − 1` (in `[−1, 1)`);
//! [`open_unit`](SplitMix64::open_unit) is `(k + ½) / 2^53` (in `(0, 1)`,
//! never 0, for the logarithm of [`gaussian`](SplitMix64::gaussian)).

use crate::double_double::pow2;

/// SplitMix64 (Steele, Lea, Flood 2014): tiny, seedable, reproducible.
#[derive(Clone, Debug)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1) with 53 random bits: `k / 2^53`.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * pow2(-53)
    }

    /// Uniform in [lo, hi): `lo + (hi − lo) · next_f64()`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }

    /// Uniform in [−1, 1): `next_f64() · 2 − 1` (the same bits as
    /// `uniform(-1.0, 1.0)`, written as the files that use it wrote it).
    pub fn signed(&mut self) -> f64 {
        self.next_f64() * 2.0 - 1.0
    }

    /// Uniform in (0, 1), never 0 or 1: `(k + ½) / 2^53`.
    pub fn open_unit(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) * pow2(-53)
    }

    /// A standard normal number (Box–Muller's cosine branch, two
    /// [`open_unit`](Self::open_unit) draws).
    pub fn gaussian(&mut self) -> f64 {
        (-2.0 * self.open_unit().ln()).sqrt() * (core::f64::consts::TAU * self.open_unit()).cos()
    }

    /// Integer in [0, n) (modulo bias is irrelevant here).
    pub fn below(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }

    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len() as u64) as usize]
    }
}
