//! Attitude propagation on plain arrays: four one-step integrators of the
//! kinematic equations, from ω̄ in the turning base as a function of time.
//!
//! Ė^s_r = E^s_r ω̃^r_r (3.10) reads E by rows, (E ω̃)ᵢ = eᵢ × ω̄, so
//! [`direct_step`] works on the rows of its matrix and returns the columns.

use super::matrix::{self, M3};
use super::orthonormal::{self, inverse_transpose, newton_average};
use super::quaternion::{self, Q4};
use super::rotation;
use super::scalar::{default_tolerance, lit, Scalar};
use super::vector::{self, V3};

/// ω̄ at the three nodes of a step, t, t + Δt/2 and t + Δt: the samples
/// RK4 and RKMK4 share.
#[inline]
fn samples<T: Scalar>(omega: &impl Fn(T) -> V3<T>, t: T, h: T) -> [V3<T>; 3] {
    let half = lit::<T>(0.5);
    [omega(t), omega(t + h * half), omega(t + h)]
}

/// E · ω̃, the right-hand side of (3.10), as the rows of E crossed with ω̄:
/// the product with the zeros of ω̃ left out, 27 flops instead of 45.
#[inline]
fn matrix_rate<T: Scalar>(rows: &M3<T>, w: &V3<T>) -> M3<T> {
    [
        vector::cross(&rows[0], w),
        vector::cross(&rows[1], w),
        vector::cross(&rows[2], w),
    ]
}

/// One step of Ė = E ω̃ (3.10) by classical RK4 on the nine elements of E
/// (given and returned by columns), then one Newton step of the polar
/// decomposition, E ← ½(E + E⁻ᵀ), and the iteration to convergence when
/// the determinant shows that one step was not enough.
///
/// `wrap` makes the caller's value of the result's columns on each of the
/// two ways out, so that neither result is merged with the other through
/// memory (`benches/README.md`, "What changed", item 19).
#[inline]
#[must_use]
pub fn direct_step<T: Scalar, X>(
    e: &M3<T>,
    t: T,
    h: T,
    omega: impl Fn(T) -> V3<T>,
    wrap: impl Fn(M3<T>) -> X,
) -> X {
    let half = lit::<T>(0.5);
    let [w0, w_mid, w1] = samples(&omega, t, h);
    let y = matrix::to_rows(*e);
    let add = |a: &M3<T>, b: &M3<T>, k: T| matrix::zip(*a, *b, |x, y| x + k * y);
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
    let det = vector::dot(&polished[0], &vector::cross(&polished[1], &polished[2]));
    if (det - T::one()).abs() <= lit::<T>(8.0) * T::epsilon() {
        // Returned from here, not merged with the other way's matrix: the
        // fast path's result never goes through memory (see `wrap`).
        return wrap(matrix::from_rows(polished));
    }
    far_from_the_rotations(polished, wrap)
}

/// The nearest rotation to RK4's matrix (given by rows) when one Newton
/// step is not enough: the iteration continued to convergence (every
/// Newton iterate has the same polar factor). NaN where there is none.
#[cold]
#[inline(never)]
fn far_from_the_rotations<T: Scalar, X>(polished_rows: M3<T>, wrap: impl Fn(M3<T>) -> X) -> X {
    wrap(
        match orthonormal::nearest_rotation(&matrix::from_rows(polished_rows), default_tolerance())
        {
            Ok(q) => q,
            Err(_) => [[T::nan(); 3]; 3],
        },
    )
}

/// One step of (4.13) with ω̄ in the turning base by classical RK4, then
/// renormalised to (4.6), keeping the sign; NaN if that fails.
#[inline]
#[must_use]
pub fn euler_parameters_rk4_step<T: Scalar>(
    q: &Q4<T>,
    t: T,
    h: T,
    omega: impl Fn(T) -> V3<T>,
) -> Q4<T> {
    let half = lit::<T>(0.5);
    let (w0, w_mid, w1) = (omega(t), omega(t + h * half), omega(t + h));
    let y = *q;
    let f = |y: Q4<T>, w: V3<T>| quaternion::rate(&y, &w, -T::one());
    let add = |a: Q4<T>, b: Q4<T>, k: T| -> Q4<T> { core::array::from_fn(|i| a[i] + k * b[i]) };
    let k1 = f(y, w0);
    let k2 = f(add(y, k1, h * half), w_mid);
    let k3 = f(add(y, k2, h * half), w_mid);
    let k4 = f(add(y, k3, h), w1);
    let sixth = h / lit(6.0);
    let next: Q4<T> =
        core::array::from_fn(|i| y[i] + sixth * (k1[i] + (k2[i] + k3[i]) * lit(2.0) + k4[i]));
    // NaN or infinite ω̄ or Δt, or an update that overflowed: NaN, as the
    // matrix steps give, never the old attitude, which would pass for a
    // body at rest.
    quaternion::normalize(next).unwrap_or([T::nan(); 4])
}

/// E_{n+1} = E_n · e^{Δt ω̃(t + Δt/2)}.
#[inline]
#[must_use]
pub fn exponential_step<T: Scalar>(e: &M3<T>, t: T, h: T, omega: impl Fn(T) -> V3<T>) -> M3<T> {
    let w = omega(t + h * lit(0.5));
    right_multiply_by_exp(e, vector::scale(w, h))
}

/// E · e^{ũ}, with the rounding of the product polished off by one polar
/// step.
#[inline(always)]
fn right_multiply_by_exp<T: Scalar>(e: &M3<T>, u: V3<T>) -> M3<T> {
    orthonormal::polar_step(&matrix::mul(e, &rotation::exp(u)))
}

/// dexp⁻¹ for the right-trivialised equation Ė = E ω̃: with E(τ) = E_n e^{ũ(τ)},
/// u̇ = dexp⁻¹_{−u}(ω) = ω + ½ u × ω + (1/12) u × (u × ω) + O(|u|⁴), which is
/// as far as a fourth-order method needs.
#[inline]
fn dexp_inverse<T: Scalar>(u: &V3<T>, w: &V3<T>) -> V3<T> {
    let uxw = vector::cross(u, w);
    let uxuxw = vector::cross(u, &uxw);
    core::array::from_fn(|i| w[i] + lit::<T>(0.5) * uxw[i] + uxuxw[i] / lit(12.0))
}

/// One step of the Runge–Kutta–Munthe-Kaas method of order 4 (Munthe-Kaas
/// 1998, "Runge–Kutta methods on Lie groups", BIT 38) on Ė = E ω̃.
#[inline]
#[must_use]
pub fn rkmk4_step<T: Scalar>(e: &M3<T>, t: T, h: T, omega: impl Fn(T) -> V3<T>) -> M3<T> {
    let half = lit::<T>(0.5);
    let [w0, w_mid, w1] = samples(&omega, t, h);
    let scale = |v: &V3<T>, k: T| v.map(|x| x * k);
    let k1 = w0;
    let k2 = dexp_inverse(&scale(&k1, h * half), &w_mid);
    let k3 = dexp_inverse(&scale(&k2, h * half), &w_mid);
    let k4 = dexp_inverse(&scale(&k3, h), &w1);
    let sixth = h / lit(6.0);
    let u: V3<T> = core::array::from_fn(|i| sixth * (k1[i] + (k2[i] + k3[i]) * lit(2.0) + k4[i]));
    right_multiply_by_exp(e, u)
}
