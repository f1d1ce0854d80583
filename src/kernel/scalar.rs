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
