//! Finite differences with error bounds, and the report of the worst
//! error against its tolerance: what the tests of section 3 measure
//! derivatives against.
//!
//! A finite-difference tolerance is the sum of a rounding term,
//! (Σ|c_k| / d) · δ / h^m for a stencil with coefficients c_k / (d h^m)
//! applied to values with absolute error δ, and the stencil's truncation
//! term C h^p · max|f^(p+m)|; the higher derivative is bounded by
//! estimating it over the whole time range with a coarse finite difference
//! and doubling it (see [`derivative_bound`]).

#![allow(dead_code)]

use std::array::from_fn;
use std::cell::Cell;

// ---------------------------------------------------------------------------

/// Step of the first-derivative stencil. A power of two: for the sample times
/// (multiples of 1/64) every t ± k h is exact, so the only error in the
/// samples is that of the function values.
pub const H1: f64 = 1.0 / 1024.0;

/// Step of the second-derivative stencil (6th order, see [`d2`]). Larger than
/// [`H1`] because rounding enters as δ / h².
pub const H2: f64 = 1.0 / 64.0;

/// Sample times: multiples of 1/64, so that t ± 3 H2 and t ± 2 H1 are exact.
pub const TIMES: [f64; 8] = [-0.5, 0.0, 0.375, 1.0, 1.625, 2.25, 3.125, 3.75];

/// The 4th-order central first difference
/// f'(t) ≈ [f(t−2h) − 8f(t−h) + 8f(t+h) − f(t+2h)] / (12h),
/// with truncation error h⁴/30 · f⁽⁵⁾(ξ) and rounding error
/// (1 + 8 + 8 + 1)/12 · δ/h = 1.5 δ/h for samples with absolute error δ.
pub fn d1<const N: usize>(f: &impl Fn(f64) -> [f64; N], t: f64) -> [f64; N] {
    let h = H1;
    let (m2, m1, p1, p2) = (f(t - 2.0 * h), f(t - h), f(t + h), f(t + 2.0 * h));
    from_fn(|i| (m2[i] - 8.0 * m1[i] + 8.0 * p1[i] - p2[i]) / (12.0 * h))
}

/// The error bound of [`d1`]: 1.5 δ/h + h⁴/30 · M5.
pub fn d1_bound(delta: f64, m5: f64) -> f64 {
    1.5 * delta / H1 + H1.powi(4) / 30.0 * m5
}

/// The 6th-order central second difference
/// f''(t) ≈ [2f₋₃ − 27f₋₂ + 270f₋₁ − 490f₀ + 270f₁ − 27f₂ + 2f₃] / (180h²),
/// with truncation error h⁶/560 · f⁽⁸⁾(ξ) and rounding error
/// 1088/180 · δ/h².
pub fn d2<const N: usize>(f: &impl Fn(f64) -> [f64; N], t: f64) -> [f64; N] {
    const C: [f64; 7] = [2.0, -27.0, 270.0, -490.0, 270.0, -27.0, 2.0];
    let h = H2;
    let samples: [[f64; N]; 7] = from_fn(|k| f(t + (k as f64 - 3.0) * h));
    from_fn(|i| {
        let sum: f64 = (0..7).map(|k| C[k] * samples[k][i]).sum();
        sum / (180.0 * h * h)
    })
}

/// The error bound of [`d2`]: (1088/180) δ/h² + h⁶/560 · M8.
pub fn d2_bound(delta: f64, m8: f64) -> f64 {
    1088.0 / 180.0 * delta / (H2 * H2) + H2.powi(6) / 560.0 * m8
}

pub fn binomial(n: u32, k: u32) -> f64 {
    (0..k).fold(1.0, |c, i| c * f64::from(n - i) / f64::from(i + 1))
}

/// The n-th central difference Σ (−1)^k C(n,k) f(t + (n/2 − k) H) / Hⁿ,
/// which is f⁽ⁿ⁾(t) + O(H²).
pub fn nth_difference<const N: usize>(
    f: &impl Fn(f64) -> [f64; N],
    t: f64,
    n: u32,
    step: f64,
) -> [f64; N] {
    let mut sum = [0.0; N];
    for k in 0..=n {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        let value = f(t + (f64::from(n) / 2.0 - f64::from(k)) * step);
        for (s, v) in sum.iter_mut().zip(value) {
            *s += sign * binomial(n, k) * v;
        }
    }
    sum.map(|s| s / step.powi(n as i32))
}

/// A bound on max |f⁽ⁿ⁾| over the time range [−1, 4] (which holds all the
/// stencils): twice the largest n-th central difference with step 1/8 on a
/// grid of spacing 1/32. Its own rounding, 2ⁿ δ 8ⁿ, is below 10⁻⁴ for n ≤ 8
/// and δ ≤ 10⁻¹³; the factor 2 covers its O(H²) error and the variation of
/// f⁽ⁿ⁾ between grid points.
pub fn derivative_bound<const N: usize>(f: &impl Fn(f64) -> [f64; N], n: u32) -> f64 {
    (0..=160)
        .map(|i| -1.0 + f64::from(i) / 32.0)
        .flat_map(|t| nth_difference(f, t, n, 0.125))
        .fold(0.0, |m: f64, x| m.max(x.abs()))
        * 2.0
}

pub fn max_abs<const N: usize>(a: [f64; N], b: [f64; N]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0, |m: f64, (x, y)| m.max((x - y).abs()))
}

pub fn max_norm<const N: usize>(a: [f64; N]) -> f64 {
    a.iter().fold(0.0, |m: f64, x| m.max(x.abs()))
}

pub fn flat(rows: [[f64; 3]; 3]) -> [f64; 9] {
    from_fn(|k| rows[k / 3][k % 3])
}

pub fn unflat(x: [f64; 9]) -> [[f64; 3]; 3] {
    from_fn(|i| from_fn(|j| x[3 * i + j]))
}

/// The worst ratio error / tolerance of a group of checks, for the report.
pub struct Worst {
    name: &'static str,
    error: Cell<f64>,
    ratio: Cell<f64>,
}

impl Worst {
    pub fn new(name: &'static str) -> Self {
        Self {
            name,
            error: Cell::new(0.0),
            ratio: Cell::new(0.0),
        }
    }

    /// Asserts `error ≤ tolerance` and records it.
    #[track_caller]
    pub fn check(&self, what: &str, error: f64, tolerance: f64) {
        assert!(
            error <= tolerance,
            "{}: {what}: error {error:e} > tolerance {tolerance:e}",
            self.name
        );
        self.error.set(self.error.get().max(error));
        self.ratio.set(self.ratio.get().max(error / tolerance));
    }
}

impl Drop for Worst {
    fn drop(&mut self) {
        if !std::thread::panicking() {
            println!(
                "{:<44} largest error {:9.2e}, largest error/tolerance {:.3}",
                self.name,
                self.error.get(),
                self.ratio.get()
            );
        }
    }
}
