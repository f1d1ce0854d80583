//! What the tests of `hassenpflug` and `hassenpflug-frames`, the fuzz
//! targets and the benchmarks' accuracy test share (`publish = false`: a
//! dev-dependency only, never in a package). A test file names it
//! `use hassenpflug_test_support as common;`.
//!
//! - [`SplitMix64`] ([`rng`]): the one seeded generator of the tests.
//! - [`double_double`]: the `Dd` double-double type (~32 digits).
//! - [`dd_algebra`]: reference linear algebra in `Dd`: the polar factor,
//!   a symmetric 4×4 eigensolver, Davenport's q-method.
//! - [`reference`](mod@reference): high-precision reference rotations (Rodrigues, exp map,
//!   quaternions) computed in `Dd`, and deterministic case generators,
//!   validated against mpmath by `tests/reference_check.rs`.
//! - [`strategies`]: the proptest strategies the test files share.
//! - [`scalar`]: one test body for `f32` and `f64` ([`for_f32_and_f64!`]).
//! - [`finite_difference`]: derivatives with error bounds.
//! - [`worst`]: the worst error over a set of accuracy cases.
//! - [`contracts`]: the documented contracts of the fallible entry points,
//!   shared by the fuzz targets and `tests/contracts.rs`.
//! - `deserialize` (feature `serde`): every deserialiser on arbitrary
//!   bytes, for `frames/tests/serde.rs` and the fuzz target.
//! - `interop_check` (features `mint`, `nalgebra` and `glam`): the
//!   conversions on arbitrary bytes, for `tests/interop.rs` and the fuzz
//!   target.
//!
//! It asks nothing of `hassenpflug` but `libm`, so the tests that run on
//! libm alone (`--no-default-features --features libm`) stay without
//! `std` in the library; each feature here turns on the library's feature
//! of the same name, and the packages under test turn on this crate's
//! features with their own (`serde = [..., "hassenpflug-test-support/serde"]`).

pub mod contracts;
pub mod dd_algebra;
#[cfg(feature = "serde")]
pub mod deserialize;
pub mod double_double;
pub mod finite_difference;
#[cfg(all(feature = "mint", feature = "nalgebra", feature = "glam"))]
pub mod interop_check;
pub mod reference;
pub mod rng;
pub mod scalar;
pub mod strategies;
pub mod worst;

pub use rng::SplitMix64;
