//! The scalar field: `f64` by default, `f32`, or any [`num_traits::Float`].

pub use crate::kernel::scalar::Scalar;
