//! The scalar field: `f64` by default, `f32`, or any [`num_traits::Float`].

use core::fmt::Debug;
use num_traits::{Float, FloatConst};

/// The element type of every quantity: any [`Float`] with its constants.
///
/// Implemented for every type that qualifies, `f32` and `f64` among them; you
/// never implement it yourself.
pub trait Scalar: Float + FloatConst + Debug + 'static {}

impl<T: Float + FloatConst + Debug + 'static> Scalar for T {}

/// An `f64` constant in the scalar type `T`.
///
/// Exact for `f64`, correctly rounded for `f32`; a type that cannot represent
/// the value gets NaN, which every checked constructor then reports.
#[inline]
#[must_use]
pub fn lit<T: Scalar>(x: f64) -> T {
    T::from(x).unwrap_or_else(T::nan)
}

/// The k with 2ᵏ ≤ |x| < 2ᵏ⁺¹, for a finite non-zero x (subnormals
/// included).
#[inline]
#[must_use]
pub fn exponent<T: Scalar>(x: T) -> i32 {
    let (mantissa, exponent, _) = x.integer_decode();
    let bits = 64 - i32::try_from(mantissa.leading_zeros()).unwrap_or(0);
    i32::from(exponent) + bits - 1
}

/// x · 2ᵏ, exact unless the result leaves the normal range, and then
/// rounded once: one factor 2ᵏ where it is a normal number, else two, each
/// in range for every k between two finite numbers' exponents.
#[inline]
#[must_use]
pub fn times_power_of_two<T: Scalar>(x: T, k: i32) -> T {
    let two = T::one() + T::one();
    let factor = two.powi(k);
    if factor.is_normal() {
        return x * factor;
    }
    x * two.powi(k / 2) * two.powi(k - k / 2)
}

/// The default tolerance of the checks, in multiples of the scalar's ε.
pub const TOLERANCE_IN_EPSILON: u32 = 128;

/// [`TOLERANCE_IN_EPSILON`] · ε in the scalar type `T`.
#[inline]
#[must_use]
pub fn default_tolerance<T: Scalar>() -> T {
    lit::<T>(f64::from(TOLERANCE_IN_EPSILON)) * T::epsilon()
}
