//! Shared helpers for the integration tests: `mod common;` in a test file.
//!
//! - [`double_double`]: the `Dd` double-double type (~32 digits).
//! - [`reference`]: high-precision reference rotations (Rodrigues, exp map,
//!   quaternions) computed in `Dd`, and deterministic case generators.
//!
//! Both are validated against mpmath by `tests/reference_check.rs`.

pub mod double_double;
pub mod finite_difference;
pub mod reference;
pub mod strategies;
pub mod worst;
