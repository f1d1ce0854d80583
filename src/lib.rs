//! # hassenpflug
//!
//! The Hassenpflug matrix tensor notation, as types. A column x̄^a knows its
//! base a; a transformation E^s_r knows it maps base r to base s. A product
//! compiles only where the notation's adjacent indices cancel, and its type is
//! the one the notation gives: `E^s_r · E^r_q` is `E^s_q`, and `E^s_r · x̄^s`
//! is a compile error that names the bases.
//!
//! <div class="math">
//! \overline{x}^{s} = \underline{\overline{E}}^{s}_{r}\cdot\overline{x}^{r}
//! \qquad
//! \underline{\overline{E}}^{s}_{r}\cdot\underline{\overline{E}}^{r}_{q} = \underline{\overline{E}}^{s}_{q}
//! \qquad
//! \dot{\overline{x}}^{s} = \underline{\overline{E}}^{s}_{r}\cdot\left[\dot{\overline{x}}^{r} + \underline{\overline{\tilde{\omega}}}^{r}_{r}\cdot\overline{x}^{r}\right]
//! </div>
//!
//! (The equations are typeset by KaTeX: the copy shipped in `docs/src/katex`,
//! with no network access, when the docs are built by `docs/build.sh`, and
//! the same version from jsDelivr on docs.rs, by `docs/rustdoc-header.html`.)
//!
//! ```
//! use hassenpflug::{Column, Transform};
//! hassenpflug::frame! {
//!     /// The stationary base.
//!     pub S = "s";
//!     /// The rotating base.
//!     pub R = "r";
//! }
//! let e_sr = Transform::<S, R>::try_from_rows([
//!     [0.0, -1.0, 0.0],
//!     [1.0, 0.0, 0.0],
//!     [0.0, 0.0, 1.0],
//! ])?;
//! let x_r = Column::<R>::new(1.0, 2.0, 3.0);
//! let x_s = e_sr * x_r; // x̄^s = E^s_r · x̄^r (1.13)
//! assert_eq!(format!("{x_s}"), "x̄^s = [-2, 1, 3]");
//! # Ok::<(), hassenpflug::RotationMatrixError<f64>>(())
//! ```
//!
//! ```compile_fail,E0277
//! # use hassenpflug::{Column, Transform};
//! # hassenpflug::frame! { pub S; pub R; }
//! let e_sr = Transform::<S, R>::identity();
//! let x_s = Column::<S>::new(1.0, 2.0, 3.0);
//! let wrong = e_sr * x_s; // E^s_r · x̄^s: the indices do not cancel
//! ```
//!
//! ## The notation and the types
//!
//! The equation numbers are those of D.N.J. Els, *The Hassenpflug Matrix
//! Tensor Notation* (2009), after W.C. Hassenpflug (1993, 1995).
//!
//! | notation | type | meaning |
//! |---|---|---|
//! | x̄^a (1.2) | [`Column<A>`] | the elements of a vector in base a |
//! | x̲_a (1.3) | [`Row<A>`] | the same elements as a row |
//! | X^a_b | [`Tensor<A, B>`] | a second-rank tensor: a dyad (1.6), x̃ (1.8), an inertia tensor |
//! | E^s_r (1.13) | [`Transform<S, R>`] | maps `Column<R>` to `Column<S>`; orthonormal, det +1 |
//! | R̄ = R^s_s (1.18) | [`Rotation<S>`] | moves vectors within base s |
//! | ẋ^r, E^s_r·ẋ^r, ẋ^s (3.5), (3.12) | [`Velocity<R, R>`](kinematics::Velocity), `Velocity<S, R>`, `Velocity<S, S>` | a derivative taken in one base, expressed in another |
//! | ω̄^r, ω̄^s (3.6), (3.16) | [`AngularVelocity<R, R, S>`](kinematics::AngularVelocity), `AngularVelocity<S, R, S>` | ω of r relative to s |
//! | Ė^s_r, ω̃^r_r, ω̃^s_s (3.9)–(3.13) | [`TensorRate<S, R, Order1>`](kinematics::TensorRate), `TensorRate<R, R, Order1>`, `TensorRate<S, S, Order1>` | tensors of rate order 1 |
//! | (q0, q̄) (4.2) | [`EulerParameters<S, R>`] | the unit quaternion of E^s_r |
//! | r̄^a, a point's position from O_a | [`Point<A>`] | `Point - Point` is a `Column` |
//! | (E^s_r, r̄^s_{O_r}) | [`Pose<S, R>`] | the placement of frame r in frame s: maps `Point<R>` to `Point<S>` |
//!
//! The modules follow the paper: [`vector`], [`tensor`], [`transform`] and
//! [`rotation`] for sections 1 and 2, [`kinematics`] for section 3,
//! [`euler_parameters`] and [`propagation`] for section 4, and [`notation`] for
//! printing. The book in `docs/` reads the paper section by section beside
//! this code.
//!
//! `*` is the notation's `·`, defined exactly where the indices contract:
//! `E^s_r · x̄^r` is a `Column<S>`, `E^s_r · E^r_q` a `Transform<S, Q>`, and
//! `E^s_r · x̄^s` does not compile. Every product, kinematic ones included,
//! is in one table: [`product`].
//!
//! ## Conventions
//!
//! - **One order of base parameters**: the base a quantity is expressed in
//!   comes first, as the upper index does in the notation, and the other
//!   bases follow in the order the notation reads them. `Column<A>` is x̄^a;
//!   `Transform<S, R>` is E^s_r and maps `Column<R>` to `Column<S>`;
//!   `Tensor<A, B>` is X^a_b; `Derivative<A, W, N>` is expressed in a and
//!   taken in w; `AngularVelocity<E, R, S>` is ω of r relative to s,
//!   expressed in e (ω̄^r is `AngularVelocity<R, R, S>`, ω̄^s
//!   `AngularVelocity<S, R, S>`); `EulerParameters<S, R>` are those of
//!   E^s_r.
//! - **One vocabulary** for the bases of a motion: of "r relative to s", r
//!   is the *turning* base and s the *reference* base (the body and the
//!   space of the robotics literature). A method whose name ends in
//!   `_turning` or `_reference` takes or gives ω̄ expressed in that base:
//!   [`Transform::derivative_from_turning`] is Ė^s_r = E^s_r ω̃^r_r (3.10),
//!   [`Transform::derivative_from_reference`] is Ė^s_r = ω̃^s_s E^s_r (3.9).
//!   A derivative is *taken in* one base and *expressed in* another.
//! - **Right-handed Cartesian bases**, orthonormal; transformations and
//!   rotations have determinant +1.
//! - **Active versus passive**: a [`Rotation`] moves a vector within one base;
//!   a [`Transform`] renames the components of a fixed vector from one base
//!   to another. Where a base r is base s turned by R̄ their numbers coincide,
//!   E^s_r = R̄ (1.21); the conversion is explicit
//!   ([`Transform::from_rotation`], [`Transform::to_rotation`]).
//! - **Composition reads right to left**, as matrix products do:
//!   R̄₂ · R̄₁ applies R̄₁ first (2.16); E^s_r · E^r_q maps q to s.
//! - **Angles** are in radians; rotations are counter-clockwise (right-hand
//!   rule) about their axis.
//! - **Elements** are indexed from 0 in Rust (`x[0]` is x1, `m[(0, 2)]` is
//!   E13), from 1 in the notation and in the docs.
//! - **Matrices are read and written by rows** (`from_rows`, `to_rows`,
//!   `m[(i, j)]`) **and stored by columns**, as glam and nalgebra store
//!   them, so that E · x̄ = x1 ē1 + x2 ē2 + x3 ē3 is a sum of scaled columns.
//! - **Scalars**: `f64` by default, `f32` or any [`num_traits::Float`].
//! - **Tolerances** are stated in multiples of the scalar's ε
//!   ([`TOLERANCE_IN_EPSILON`]).
//! - **Escape hatches** are named: `retag` changes tags without arithmetic,
//!   `from_rows_unchecked` skips the rotation check.
//! - **Bad input** gives an error value, never a panic (the documented
//!   exceptions are indexing out of range and slices of unequal length);
//!   the infallible numerical functions give NaN for NaN input, and
//!   `is_finite` tells. The error enums are `#[non_exhaustive]`: match them
//!   with a `_` arm, so that a later release may add a case.
//!
//! ## What the types cannot check
//!
//! The compiler checks that bases chain; it cannot check that they are the
//! bases you mean. It takes your word that
//!
//! - the numbers you give `Column::<S>::new` are components in s (a sensor
//!   reading in its own axes is a column of the sensor's base);
//! - two bases declared by [`frame!`] are different physical bases, and one
//!   base is one: two types for the same base need a transformation of
//!   identity between them, one type for two bases hides every mix-up;
//! - a matrix given to `from_rows_unchecked`, parameters given to
//!   `from_wxyz_unchecked`, and anything re-tagged by `retag`, are what
//!   their new types say;
//! - angles are in radians (the constructors whose names say `degrees`
//!   take degrees) and every [`TimeStep`](kinematics::TimeStep) and rate
//!   in one unit of time;
//! - a position is a [`Point`] and a vector a [`Column`]: a pose moves a
//!   point and only turns a column, so a position kept in a `Column`
//!   compiles through a [`Pose`] and loses its translation;
//! - ω̄ is that of the bases its type names: an angular velocity read from
//!   a gyroscope is ω of the body relative to inertial space, in the body,
//!   `AngularVelocity<B, B, I>`, whatever base you integrate in.
//!
//! The book's page "Common mistakes, and what catches them"
//! (`docs/src/common-mistakes.md`) has each of these with the check to add.
//!
//! ## Features
//!
//! `std` (default) or `libm`: one of them supplies the floating-point
//! functions, and `--no-default-features --features libm` builds for `no_std`.
//! The two libraries' `sin`, `cos`, `atan2` and the like differ in the last
//! bit here and there, so a result can differ between the two builds by an
//! ulp or two; every documented bound holds in both, and where one differs
//! the docs give both (CI runs the numerical tests in each). With both
//! features, `std` is used.

#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![warn(clippy::must_use_candidate)]

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!(
    "hassenpflug needs the `std` feature or the `libm` feature for its floating-point functions"
);

#[cfg(feature = "std")]
extern crate std;

pub mod batch;
pub mod euler_angles;
pub mod euler_parameters;
pub mod frame;
mod impls;
#[cfg(any(feature = "mint", feature = "nalgebra", feature = "glam"))]
pub mod interop;
#[cfg(hassenpflug_internals)]
#[doc(hidden)]
pub mod kernel;
#[cfg(not(hassenpflug_internals))]
mod kernel;
pub mod kinematics;
pub mod notation;
pub mod orthonormal;
pub mod point;
pub mod pose;
pub mod product;
pub mod propagation;
pub mod rotation;
pub mod scalar;
#[cfg(feature = "serde")]
pub mod serde_impls;
#[cfg(feature = "proptest")]
pub mod strategies;
pub mod tensor;
pub mod transform;
pub mod vector;
pub mod wahba;

pub use euler_parameters::{EulerParameters, EulerParametersError, EulerParametersRate};
pub use frame::Frame;
pub use notation::{Latex, Named, Notation};
pub use orthonormal::{RotationMatrixError, TOLERANCE_IN_EPSILON};
pub use point::Point;
pub use pose::{Pose, PoseError, RigidMotion};
pub use rotation::{AxisAngleError, Rotation};
pub use scalar::Scalar;
pub use tensor::Tensor;
pub use transform::Transform;
pub use vector::{Column, NormalizeError, Row};
