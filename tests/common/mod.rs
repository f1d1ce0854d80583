//! Shared helpers for the integration tests: `mod common;` in a test file.
//!
//! - [`double_double`]: the `Dd` double-double type (~32 digits).
//! - [`reference`]: high-precision reference rotations (Rodrigues, exp map,
//!   quaternions) computed in `Dd`, and deterministic case generators,
//!   validated against mpmath by `tests/reference_check.rs`.
//! - [`strategies`]: the proptest strategies the test files share.
//! - [`scalar`]: one test body for `f32` and `f64`.
//! - [`finite_difference`]: derivatives with error bounds.
//! - [`contracts`]: the documented contracts of the fallible entry points,
//!   shared by the fuzz targets and `tests/contracts.rs`.

pub mod contracts;
pub mod double_double;
pub mod finite_difference;
pub mod reference;
pub mod scalar;
pub mod strategies;
pub mod worst;
