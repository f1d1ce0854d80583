//! Attitude propagation: section 4 of the paper. The angular velocity does
//! not integrate to an attitude (the note after (3.8)); these integrators
//! solve the kinematic equations instead, from ω̄^r(t) given as a closure.
//!
//! | method | solves | order | cost per step | stays a rotation by |
//! |---|---|---|---|---|
//! | [`direct_step`] | Ė^s_r = E^s_r ω̃^r (3.10) by classical RK4 | 4 | 3 ω, 4 evaluations of E ω̃, one polar step | re-orthonormalising every step |
//! | [`euler_parameters_rk4_step`] | (4.13) by classical RK4 | 4 | 3 ω, 4 evaluations of (4.13) | renormalising (4.6) every step |
//! | [`exponential_step`] | E_{n+1} = E_n e^{Δt ω̃(t + Δt/2)} | 2; exact for constant ω | 1 ω, one exp, one product, one polar step | construction, and a polar step against rounding |
//! | [`rkmk4_step`] | (3.10) by Runge–Kutta–Munthe-Kaas | 4 | 3 ω, 3 dexp⁻¹, one exp, one product, one polar step | construction, and a polar step against rounding |
//!
//! "3 ω" counts the evaluations of the closure: RK4 and RKMK4 sample ω at
//! t, t + Δt/2 (once, shared by the two midpoint stages) and t + Δt.
//!
//! A product of rotations is a rotation only up to rounding, and with a
//! steady ω that rounding has the same sign every step: without repair the
//! exponential and RKMK4 steps drifted 2.6 × 10⁵ ε from orthonormal in 10⁶
//! steps. Each step therefore ends with one Newton step of the polar
//! decomposition, E ← ½(E + E⁻ᵀ), which removes the drift to first order
//! and changes a rotation by nothing more than rounding.
//! Orders and drift are measured in `tests/integration.rs` and by
//! `cargo run --release --example attitude`.

use crate::kernel::propagation as kernel;
use crate::kinematics::{AngularVelocity, TimeStep};
use crate::{EulerParameters, Scalar, Transform};

/// One step of Ė^s_r = E^s_r · ω̃^r_r (3.10) by classical RK4 on the nine
/// elements, then back onto the rotations by one Newton step of the polar
/// decomposition, E ← ½(E + E⁻ᵀ): the paper's direct integration with
/// "frequent normalization".
///
/// Order 4. The repair is first order in the drift it removes, which after
/// one RK4 step is already at the level of the truncation error. One
/// Newton step leaves about the square of the drift. When that is not
/// rounding, as after a long step (‖ω̄‖Δt = 0.5 with a constant ω̄ left
/// 10⁻⁸; 0.1 with an ω̄ that grows by half over the step, 833 ε), which the
/// determinant of the result shows, the iteration runs to convergence: the
/// result is a rotation, max |E·Eᵀ − I| at most about 16 ε by that test
/// and 4 ε measured at every step length (`tests/integration.rs`). A NaN or
/// infinite ω̄ or Δt gives a NaN matrix, and so may an ω̄ beyond √MAX
/// (10¹⁵⁴ in `f64`, 1.8 · 10¹⁹ in `f32`), whose products with E overflow
/// whatever Δt: never a finite matrix that is no rotation.
#[must_use]
pub fn direct_step<S, R, T: Scalar>(
    e: Transform<S, R, T>,
    t: T,
    dt: TimeStep<T>,
    omega: impl Fn(T) -> AngularVelocity<R, R, S, T>,
) -> Transform<S, R, T> {
    kernel::direct_step(
        &e.columns,
        t,
        dt.0,
        |t| omega(t).components,
        Transform::from_data,
    )
}

/// One step of the Euler parameters' equation (4.13),
/// q̇ = ½ [0, −ω̲_r; ω̄^r, −ω̃^r] q, by classical RK4, then renormalised to
/// (4.6), keeping the sign.
///
/// Order 4. A NaN or infinite ω̄ or Δt gives NaN parameters
/// ([`EulerParameters::is_finite`] is false), and so may an ω̄ beyond √MAX.
#[must_use]
pub fn euler_parameters_rk4_step<S, R, T: Scalar>(
    q: EulerParameters<S, R, T>,
    t: T,
    dt: TimeStep<T>,
    omega: impl Fn(T) -> AngularVelocity<R, R, S, T>,
) -> EulerParameters<S, R, T> {
    EulerParameters::from_data(kernel::euler_parameters_rk4_step(&q.q, t, dt.0, |t| {
        omega(t).components
    }))
}

/// One step of the exponential map, E_{n+1} = E_n · e^{Δt ω̃^r(t + Δt/2)}:
/// exact when ω̄^r is constant over the step, and of order 2 (the midpoint
/// rule on the rotation group) when it varies. As [`direct_step`], NaN for
/// a NaN or infinite ω̄ or Δt, or an ω̄Δt whose length overflows.
#[must_use]
pub fn exponential_step<S, R, T: Scalar>(
    e: Transform<S, R, T>,
    t: T,
    dt: TimeStep<T>,
    omega: impl Fn(T) -> AngularVelocity<R, R, S, T>,
) -> Transform<S, R, T> {
    Transform::from_data(kernel::exponential_step(&e.columns, t, dt.0, |t| {
        omega(t).components
    }))
}

/// One step of the Runge–Kutta–Munthe-Kaas method of order 4 (Munthe-Kaas
/// 1998, "Runge–Kutta methods on Lie groups", BIT 38) on Ė = E ω̃^r: the
/// classical RK4 tableau applied to the rotation vector ū of the step,
/// E_{n+1} = E_n e^{ũ}, so the attitude is a rotation by construction.
///
/// Order 4 for any smooth ω̄^r(t). NaN as [`exponential_step`].
#[must_use]
pub fn rkmk4_step<S, R, T: Scalar>(
    e: Transform<S, R, T>,
    t: T,
    dt: TimeStep<T>,
    omega: impl Fn(T) -> AngularVelocity<R, R, S, T>,
) -> Transform<S, R, T> {
    Transform::from_data(kernel::rkmk4_step(&e.columns, t, dt.0, |t| {
        omega(t).components
    }))
}
