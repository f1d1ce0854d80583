//! Twists on plain arrays: the velocity of a point of a moving frame, the
//! shift and composition of twists, and the exponential and logarithm of a
//! twist times a time step (a screw motion).
//!
//! A twist is (ω̄, v̄): the angular velocity of a frame r relative to s and
//! the velocity of r's origin taken in s, both in one base. With u = ω̄ Δt,
//! θ = ‖u‖ and w = v̄ Δt, the motion of a constant twist over Δt is
//!
//! R̄ = e^{ũ},  t̄ = V w,  V = I + B ũ + C ũ²,
//! B = (1 − cos θ)/θ²,  C = (θ − sin θ)/θ³,
//!
//! and its inverse w = V⁻¹ t̄ with V⁻¹ = I − ½ ũ + D ũ²,
//! D = (1 − (θ/2) cot(θ/2))/θ² (Murray, Li and Sastry 1994, "A Mathematical
//! Introduction to Robotic Manipulation", 2.36; Barfoot 2017, "State
//! Estimation for Robotics", 7.1.3). Each coefficient is summed as its
//! series below θ = 1, where the closed form cancels.

use super::rotation;
use super::scalar::{lit, Scalar};
use super::vector::{self, V3};

/// v̄_P = v̄_O + ẋ + ω̄ × x̄: the velocity of a point at x̄ from the frame's
/// origin, moving at ẋ in the frame, when the origin moves at v̄_O and the
/// frame turns at ω̄ (all in one base).
#[must_use]
#[inline]
pub fn point_velocity<T: Scalar>(
    v_origin: &V3<T>,
    omega: &V3<T>,
    x: &V3<T>,
    apparent: &V3<T>,
) -> V3<T> {
    vector::add(
        *v_origin,
        super::kinematics::transport_velocity(*apparent, x, omega),
    )
}

/// [`shift`] of a twist stored as [ω̄, v̄]: the whole twist of q.
#[must_use]
#[inline]
pub fn shift_twist<T: Scalar>(xi: &[T; 6], x: &V3<T>) -> [T; 6] {
    let (omega, v) = ([xi[0], xi[1], xi[2]], [xi[3], xi[4], xi[5]]);
    let v = shift(&omega, &v, x);
    [omega[0], omega[1], omega[2], v[0], v[1], v[2]]
}

/// [`exp`] of a twist stored as [ω̄, v̄].
#[must_use]
#[inline]
pub fn exp_twist<T: Scalar>(xi: &[T; 6], dt: T) -> ([[T; 3]; 3], V3<T>) {
    exp(&[xi[0], xi[1], xi[2]], &[xi[3], xi[4], xi[5]], dt)
}

/// The twist of a frame q whose origin is at x̄ from r's origin, fixed in
/// r: (ω̄, v̄ + ω̄ × x̄), Drake's `Shift`.
#[must_use]
#[inline]
pub fn shift<T: Scalar>(omega: &V3<T>, v: &V3<T>, x: &V3<T>) -> V3<T> {
    vector::add(*v, vector::cross(omega, x))
}

/// ∑ cₖ θ²ᵏ by Horner's rule, from the last coefficient.
fn series<T: Scalar>(coefficients: &[f64], theta_squared: T) -> T {
    coefficients
        .iter()
        .rev()
        .fold(T::zero(), |sum, c| sum * theta_squared + lit::<T>(*c))
}

/// (1 − cos θ)/θ² = ∑ (−1)ᵏ θ²ᵏ/(2k + 2)!.
const B_SERIES: [f64; 9] = [
    1.0 / 2.0,
    -1.0 / 24.0,
    1.0 / 720.0,
    -1.0 / 40320.0,
    1.0 / 3628800.0,
    -1.0 / 479001600.0,
    1.0 / 87178291200.0,
    -1.0 / 20922789888000.0,
    1.0 / 6402373705728000.0,
];

/// (θ − sin θ)/θ³ = ∑ (−1)ᵏ θ²ᵏ/(2k + 3)!.
const C_SERIES: [f64; 9] = [
    1.0 / 6.0,
    -1.0 / 120.0,
    1.0 / 5040.0,
    -1.0 / 362880.0,
    1.0 / 39916800.0,
    -1.0 / 6227020800.0,
    1.0 / 1307674368000.0,
    -1.0 / 355687428096000.0,
    1.0 / 121645100408832000.0,
];

/// (1 − (θ/2) cot(θ/2))/θ² = ∑ −(−1)ⁿ B₂ₙ θ²ⁿ⁻²/(2n)!, n ≥ 1 (B₂ₙ the
/// Bernoulli numbers), rounded from 60 digits.
const D_SERIES: [f64; 12] = [
    0.08333333333333333,
    0.001388888888888889,
    3.306878306878307e-05,
    8.267195767195768e-07,
    2.08767569878681e-08,
    5.284190138687493e-10,
    1.3382536530684679e-11,
    3.3896802963225827e-13,
    8.586062056277845e-15,
    2.174868698558062e-16,
    5.5090028283602295e-18,
    1.3954464685812522e-19,
];

/// B and C of V at the angle θ.
fn v_coefficients<T: Scalar>(theta: T) -> (T, T) {
    if theta < T::one() {
        let t2 = theta * theta;
        return (series(&B_SERIES, t2), series(&C_SERIES, t2));
    }
    let t2 = theta * theta;
    // 1 − cos θ = 2 sin²(θ/2): no cancellation near θ = 0 mod 2π.
    let half = (theta * lit(0.5)).sin();
    (
        (half * half + half * half) / t2,
        (theta - theta.sin()) / (t2 * theta),
    )
}

/// D of V⁻¹ at the angle θ ≤ π (a logarithm's angle).
fn inverse_coefficient<T: Scalar>(theta: T) -> T {
    if theta < T::one() {
        return series(&D_SERIES, theta * theta);
    }
    let half = theta * lit(0.5);
    let (s, c) = half.sin_cos();
    (T::one() - half * c / s) / (theta * theta)
}

/// w + b (â × w) + c (â × (â × w)) for the unit axis â: V w with
/// b = Bθ, c = Cθ², or V⁻¹ w with b = −θ/2, c = Dθ². On the unit axis,
/// not on u = θâ, so that no product overflows where the result does not.
fn along_axis<T: Scalar>(axis: &V3<T>, w: &V3<T>, b: T, c: T) -> V3<T> {
    let aw = vector::cross(axis, w);
    let aaw = vector::cross(axis, &aw);
    core::array::from_fn(|i| w[i] + b * aw[i] + c * aaw[i])
}

/// The unit axis of u and its length θ, or `None` for u = 0.
fn axis_and_angle<T: Scalar>(u: &V3<T>) -> Option<(V3<T>, T)> {
    let theta = vector::norm(u);
    if theta == T::zero() || !theta.is_finite() {
        return None;
    }
    Some((vector::div(*u, theta), theta))
}

/// The screw motion of the constant twist (ω̄, v̄) over Δt, as the
/// rotation (by columns) and translation (R̄, V v̄Δt) with R̄ = e^{(ω̄Δt)~}.
#[must_use]
pub fn exp<T: Scalar>(omega: &V3<T>, v: &V3<T>, dt: T) -> ([[T; 3]; 3], V3<T>) {
    let u = vector::scale(*omega, dt);
    let w = vector::scale(*v, dt);
    let t = match axis_and_angle(&u) {
        Some((axis, theta)) => {
            let (b, c) = v_coefficients(theta);
            along_axis(&axis, &w, b * theta, c * theta * theta)
        }
        None if vector::is_finite(&u) => w,
        None => [T::nan(); 3],
    };
    (rotation::exp(u), t)
}

/// The twist (ω̄, v̄) whose screw motion over Δt is (R̄, t̄): ω̄Δt = log R̄
/// (the angle in [0, π]; at π one of the two half turns) and
/// v̄Δt = V⁻¹ t̄. Divided by Δt at the end.
#[must_use]
pub fn log<T: Scalar>(r: &[[T; 3]; 3], t: &V3<T>, dt: T) -> (V3<T>, V3<T>) {
    let u = rotation::log(r);
    let w = match axis_and_angle(&u) {
        Some((axis, theta)) => {
            let d = inverse_coefficient(theta);
            along_axis(&axis, t, -theta * lit(0.5), d * theta * theta)
        }
        None => *t,
    };
    (vector::div(u, dt), vector::div(w, dt))
}

/// The bracket of two twists (ω̄, v̄) in one base, as the commutator of
/// their 4 × 4 matrices: [ξ₁, ξ₂] = (ω̄₁ × ω̄₂, ω̄₁ × v̄₂ − ω̄₂ × v̄₁).
#[must_use]
pub fn bracket<T: Scalar>(a: &[T; 6], b: &[T; 6]) -> [T; 6] {
    let (wa, va) = ([a[0], a[1], a[2]], [a[3], a[4], a[5]]);
    let (wb, vb) = ([b[0], b[1], b[2]], [b[3], b[4], b[5]]);
    let w = vector::cross(&wa, &wb);
    let v = vector::sub(vector::cross(&wa, &vb), vector::cross(&wb, &va));
    [w[0], w[1], w[2], v[0], v[1], v[2]]
}

/// dexp⁻¹ of the right-multiplied exponential to third order, what a
/// fourth-order Munthe-Kaas step needs: for X(t + τ) = X(t) e^{u(τ)} and
/// Ẋ = X ξ, u̇ = ξ + ½[u, ξ] + (1/12)[u, [u, ξ]] + O(‖u‖⁴).
#[must_use]
pub fn dexp_inverse<T: Scalar>(u: &[T; 6], xi: &[T; 6]) -> [T; 6] {
    let once = bracket(u, xi);
    let twice = bracket(u, &once);
    let (half, twelfth): (T, T) = (lit(0.5), lit(1.0 / 12.0));
    core::array::from_fn(|i| xi[i] + half * once[i] + twelfth * twice[i])
}

/// The fourth-order Munthe-Kaas step (Munthe-Kaas 1999, "High order
/// Runge-Kutta methods on manifolds", Appl. Numer. Math. 29) for
/// Ẋ = X ξ(t): the increment u with X(t + h) = X(t) e^{u}, from the
/// twists at t, t + h/2 and t + h.
#[must_use]
pub fn munthe_kaas_increment<T: Scalar>(xi: [[T; 6]; 3], h: T) -> [T; 6] {
    let half: T = lit(0.5);
    let scale = |x: &[T; 6], k: T| x.map(|v| v * k);
    let k1 = xi[0];
    let k2 = dexp_inverse(&scale(&k1, h * half), &xi[1]);
    let k3 = dexp_inverse(&scale(&k2, h * half), &xi[1]);
    let k4 = dexp_inverse(&scale(&k3, h), &xi[2]);
    let two: T = lit(2.0);
    let sixth = h / lit(6.0);
    core::array::from_fn(|i| sixth * (k1[i] + two * k2[i] + two * k3[i] + k4[i]))
}
