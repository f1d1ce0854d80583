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

use crate::kinematics::{AngularVelocity, TimeStep};
use crate::mat3::{self, M3};
use crate::scalar::lit;
use crate::{Column, EulerParameters, Scalar, Transform};

/// ω̄^r at the three nodes of a step, t, t + Δt/2 and t + Δt, as plain
/// arrays: the samples RK4 and RKMK4 share.
#[inline]
fn samples<S, R, T: Scalar>(
    omega: &impl Fn(T) -> AngularVelocity<R, S, R, T>,
    t: T,
    h: T,
) -> [[T; 3]; 3] {
    let half = lit::<T>(0.5);
    [omega(t), omega(t + h * half), omega(t + h)].map(AngularVelocity::to_array)
}

/// E · ω̃: the right-hand side of (3.10), Ė^s_r = E^s_r · ω̃^r_r, as the
/// rows of E crossed with ω̄ ((E ω̃)ᵢ = eᵢ × ω̄): the product with the zeros
/// of ω̃ left out, 27 flops instead of 45.
#[inline]
fn matrix_rate<T: Scalar>(e: &M3<T>, w: &[T; 3]) -> M3<T> {
    [
        mat3::cross(&e[0], w),
        mat3::cross(&e[1], w),
        mat3::cross(&e[2], w),
    ]
}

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
/// infinite ω̄ or Δt gives a NaN matrix.
#[must_use]
pub fn direct_step<S, R, T: Scalar>(
    e: Transform<S, R, T>,
    t: T,
    dt: TimeStep<T>,
    omega: impl Fn(T) -> AngularVelocity<R, S, R, T>,
) -> Transform<S, R, T> {
    let h = dt.0;
    let half = lit::<T>(0.5);
    let [w0, w_mid, w1] = samples(&omega, t, h);
    let y = mat3::transposed(e.columns);
    let add = |a: &M3<T>, b: &M3<T>, k: T| mat3::zip_m(*a, *b, |x, y| x + k * y);
    let k1 = matrix_rate(&y, &w0);
    let k2 = matrix_rate(&add(&y, &k1, h * half), &w_mid);
    let k3 = matrix_rate(&add(&y, &k2, h * half), &w_mid);
    let k4 = matrix_rate(&add(&y, &k3, h), &w1);
    let sixth = h / lit(6.0);
    let next: M3<T> = core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            y[i][j] + sixth * (k1[i][j] + (k2[i][j] + k3[i][j]) * lit(2.0) + k4[i][j])
        })
    });
    let inverse_t = inverse_transpose(&next);
    let polished = newton_average(&next, &inverse_t);
    // With M = U Σ Vᵀ, one Newton step gives U ½(Σ + Σ⁻¹) Vᵀ, whose singular
    // values sᵢ = ½(σᵢ + 1/σᵢ) are all ≥ 1: so |det − 1| ≥ max sᵢ − 1, and
    // det within 8 ε of 1 bounds max |E·Eᵀ − I| ≤ s²_max − 1 by about 16 ε.
    // A reflection (det ≤ −1) fails the test too.
    if (mat3::det(&polished) - T::one()).abs() <= lit::<T>(8.0) * T::epsilon() {
        // Returned from here, not merged with the other way's matrix: the
        // fast path's result never goes through memory (benches/README.md,
        // exponential_step's 65 ns).
        return Transform::from_data(mat3::transposed(polished));
    }
    far_from_the_rotations(polished)
}

/// The nearest rotation to RK4's matrix when one Newton step is not
/// enough, as after a step so long that ‖ω̄‖Δt is not small: the Newton
/// iteration continued from that step's result, `polished`, to convergence
/// (`Transform::orthonormalize`; every Newton iterate has the same polar
/// factor). NaN where there is none: a NaN or infinite matrix, or one that
/// RK4 has turned into a reflection.
#[cold]
#[inline(never)]
fn far_from_the_rotations<S, R, T: Scalar>(polished: M3<T>) -> Transform<S, R, T> {
    let rows = match crate::orthonormal::nearest_rotation(&polished) {
        Ok(q) => q,
        Err(_) => [[T::nan(); 3]; 3],
    };
    Transform::from_data(mat3::transposed(rows))
}

/// One Newton step towards the orthogonal polar factor: ½(M + M⁻ᵀ).
#[inline]
fn polar_step<T: Scalar>(m: &M3<T>) -> M3<T> {
    newton_average(m, &inverse_transpose(m))
}

/// M⁻ᵀ = cofactor(M) · (1 / det M): one division, not nine.
#[inline(always)]
fn inverse_transpose<T: Scalar>(m: &M3<T>) -> M3<T> {
    let c = mat3::cofactor(m);
    // det M expanded along the second column, Σᵢ Mᵢ₂ Cᵢ₂, on the cofactors
    // at hand: any row or column would do; this one vectorises best.
    let det = m[0][1] * c[0][1] + m[1][1] * c[1][1] + m[2][1] * c[2][1];
    let inverse_det = T::one() / det;
    mat3::map_m(c, |c| c * inverse_det)
}

/// ½(M + M⁻ᵀ).
#[inline(always)]
fn newton_average<T: Scalar>(m: &M3<T>, inverse_t: &M3<T>) -> M3<T> {
    mat3::zip_m(*m, *inverse_t, |a, b| lit::<T>(0.5) * (a + b))
}

/// One step of the Euler parameters' equation (4.13),
/// q̇ = ½ [0, −ω̲_r; ω̄^r, −ω̃^r] q, by classical RK4, then renormalised to
/// (4.6), keeping the sign.
///
/// Order 4. A NaN or infinite ω̄ or Δt gives NaN parameters
/// ([`EulerParameters::is_finite`] is false).
#[must_use]
pub fn euler_parameters_rk4_step<S, R, T: Scalar>(
    q: EulerParameters<S, R, T>,
    t: T,
    dt: TimeStep<T>,
    omega: impl Fn(T) -> AngularVelocity<R, S, R, T>,
) -> EulerParameters<S, R, T> {
    let h = dt.0;
    let half = lit::<T>(0.5);
    let (w0, w_mid, w1) = (omega(t), omega(t + h * half), omega(t + h));
    let y = q.to_array();
    let f = |y: [T; 4], w: AngularVelocity<R, S, R, T>| {
        EulerParameters::<S, R, T>::from_array_unchecked(y)
            .derivative_from_body(w)
            .to_array()
    };
    let add = |a: [T; 4], b: [T; 4], k: T| -> [T; 4] { core::array::from_fn(|i| a[i] + k * b[i]) };
    let k1 = f(y, w0);
    let k2 = f(add(y, k1, h * half), w_mid);
    let k3 = f(add(y, k2, h * half), w_mid);
    let k4 = f(add(y, k3, h), w1);
    let sixth = h / lit(6.0);
    let next: [T; 4] =
        core::array::from_fn(|i| y[i] + sixth * (k1[i] + (k2[i] + k3[i]) * lit(2.0) + k4[i]));
    match EulerParameters::normalize(next) {
        Ok(q) => q,
        // NaN or infinite ω̄ or Δt, or an update that overflowed: NaN, as
        // the matrix steps give, never the old attitude, which would pass
        // for a body at rest.
        Err(_) => EulerParameters::from_array_unchecked([T::nan(); 4]),
    }
}

/// One step of the exponential map, E_{n+1} = E_n · e^{Δt ω̃^r(t + Δt/2)}:
/// exact when ω̄^r is constant over the step, and of order 2 (the midpoint
/// rule on the rotation group) when it varies.
#[must_use]
pub fn exponential_step<S, R, T: Scalar>(
    e: Transform<S, R, T>,
    t: T,
    dt: TimeStep<T>,
    omega: impl Fn(T) -> AngularVelocity<R, S, R, T>,
) -> Transform<S, R, T> {
    let w = omega(t + dt.0 * lit(0.5));
    right_multiply_by_exp(e, w * dt)
}

/// E · e^{ũ} for a rotation vector ū in base r, with the rounding of the
/// product polished off by one polar step.
#[inline(always)]
fn right_multiply_by_exp<S, R, T: Scalar>(
    e: Transform<S, R, T>,
    u: Column<R, T>,
) -> Transform<S, R, T> {
    // On the stored columns throughout: (E·S)ᵀ = Sᵀ·Eᵀ, and the polar step
    // commutes with the transpose, ½(M + M⁻ᵀ)ᵀ = ½(Mᵀ + (Mᵀ)⁻ᵀ).
    let step = mat3::transposed(crate::rotation::exponential::exp(u.to_array()));
    Transform::from_data(polar_step(&mat3::mul(&step, &e.columns)))
}

/// dexp⁻¹ for the right-trivialised equation Ė = E ω̃: with E(τ) = E_n e^{ũ(τ)},
/// u̇ = dexp⁻¹_{−u}(ω) = ω + ½ u × ω + (1/12) u × (u × ω) + O(|u|⁴), which is
/// as far as a fourth-order method needs.
#[inline]
fn dexp_inverse<T: Scalar>(u: &[T; 3], w: &[T; 3]) -> [T; 3] {
    let uxw = mat3::cross(u, w);
    let uxuxw = mat3::cross(u, &uxw);
    core::array::from_fn(|i| w[i] + lit::<T>(0.5) * uxw[i] + uxuxw[i] / lit(12.0))
}

/// One step of the Runge–Kutta–Munthe-Kaas method of order 4 (Munthe-Kaas
/// 1998, "Runge–Kutta methods on Lie groups", BIT 38) on Ė = E ω̃^r: the
/// classical RK4 tableau applied to the rotation vector ū of the step,
/// E_{n+1} = E_n e^{ũ}, so the attitude is a rotation by construction.
///
/// Order 4 for any smooth ω̄^r(t).
#[must_use]
pub fn rkmk4_step<S, R, T: Scalar>(
    e: Transform<S, R, T>,
    t: T,
    dt: TimeStep<T>,
    omega: impl Fn(T) -> AngularVelocity<R, S, R, T>,
) -> Transform<S, R, T> {
    let h = dt.0;
    let half = lit::<T>(0.5);
    let [w0, w_mid, w1] = samples(&omega, t, h);
    let scale = |v: &[T; 3], k: T| v.map(|x| x * k);
    let k1 = w0;
    let k2 = dexp_inverse(&scale(&k1, h * half), &w_mid);
    let k3 = dexp_inverse(&scale(&k2, h * half), &w_mid);
    let k4 = dexp_inverse(&scale(&k3, h), &w1);
    let sixth = h / lit(6.0);
    let u: [T; 3] = core::array::from_fn(|i| sixth * (k1[i] + (k2[i] + k3[i]) * lit(2.0) + k4[i]));
    right_multiply_by_exp(e, Column::from_array(u))
}
