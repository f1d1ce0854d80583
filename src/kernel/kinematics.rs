//! Rotation kinematics on plain arrays: the transport theorem (3.12) and
//! the rates of an axis and an angle (3.14)–(3.21).

use super::error::{AxisAngleError, AxisRateError};
use super::matrix::{self, M3};
use super::scalar::{lit, Scalar};
use super::vector::{self, unit_axis, V3};

/// ẋ_s = ẋ_r + ω̄ × x̄ (3.12), every vector in one base.
#[inline]
#[must_use]
pub fn transport_velocity<T: Scalar>(velocity: V3<T>, position: &V3<T>, omega: &V3<T>) -> V3<T> {
    vector::add(velocity, vector::cross(omega, position))
}

/// ẍ_s = ẍ_r + 2 ω̄ × ẋ_r + ω̄̇ × x̄ + ω̄ × (ω̄ × x̄): (3.12) applied twice.
#[inline]
#[must_use]
pub fn transport_acceleration<T: Scalar>(
    acceleration: V3<T>,
    position: &V3<T>,
    velocity: &V3<T>,
    omega: &V3<T>,
    omega_dot: &V3<T>,
) -> V3<T> {
    let two = T::one() + T::one();
    let coriolis = vector::scale(vector::cross(omega, velocity), two);
    let euler = vector::cross(omega_dot, position);
    let centripetal = vector::cross(omega, &vector::cross(omega, position));
    vector::add(
        vector::add(vector::add(acceleration, coriolis), euler),
        centripetal,
    )
}

/// The threshold of (3.20): |sin(ϑ/2)| must be at least √ε.
#[inline]
#[must_use]
pub fn axis_rate_threshold<T: Scalar>() -> T {
    T::epsilon().sqrt()
}

/// cot(ϑ/2), or the singularity.
fn half_cot<T: Scalar>(angle: T) -> Result<T, AxisRateError<T>> {
    let (sin, cos) = (angle * lit(0.5)).sin_cos();
    let threshold = axis_rate_threshold::<T>();
    if sin.abs() < threshold {
        return Err(AxisRateError::Singular { angle, threshold });
    }
    Ok(cos / sin)
}

/// K = ½[sign · ã − cot(ϑ/2) ã·ã] (3.20): `sign` +1 gives K_r, for ω̄ in
/// the turning base; −1 gives K_s, for ω̄ in the reference base.
///
/// # Errors
/// [`AxisRateError::AxisAngle`] for a zero or non-finite axis or a
/// non-finite angle, then [`AxisRateError::Singular`].
pub fn axis_rate_tensor<T: Scalar>(
    axis: V3<T>,
    angle: T,
    sign: T,
) -> Result<M3<T>, AxisRateError<T>> {
    let a = unit_axis(axis, angle)?;
    let cot = half_cot(angle)?;
    let tilde = matrix::tilde(&a);
    let signed = if sign < T::zero() {
        matrix::neg(tilde)
    } else {
        tilde
    };
    Ok(matrix::scale(
        matrix::sub(signed, matrix::scale(matrix::mul(&tilde, &tilde), cot)),
        lit::<T>(0.5),
    ))
}

/// ȧ − ā(ā · ȧ) for a unit ā, twice: the first pass leaves ε·|ȧ| along ā,
/// the second removes it.
fn perpendicular_part<T: Scalar>(rate: V3<T>, axis: &V3<T>) -> V3<T> {
    let once = vector::sub(rate, vector::scale(*axis, vector::dot(axis, &rate)));
    vector::sub(once, vector::scale(*axis, vector::dot(axis, &once)))
}

/// An axis, an angle and their rates: the state of (3.16)–(3.20).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisAngleState<T> {
    /// The unit axis ā.
    pub axis: V3<T>,
    /// The angle ϑ.
    pub angle: T,
    /// ȧ, perpendicular to ā.
    pub axis_rate: V3<T>,
    /// ϑ̇.
    pub angle_rate: T,
}

/// The state with the axis normalised and the axis rate's part along ā
/// removed (a unit axis can only turn, the premise of (3.14)).
///
/// # Errors
/// A zero or non-finite axis, a non-finite angle, or a non-finite rate
/// ([`AxisAngleError::NonFiniteRate`], also for an axis rate whose part
/// across ā overflows).
pub fn axis_angle_state<T: Scalar>(
    axis: V3<T>,
    angle: T,
    axis_rate: V3<T>,
    angle_rate: T,
) -> Result<AxisAngleState<T>, AxisAngleError> {
    let axis = unit_axis(axis, angle)?;
    if !angle_rate.is_finite() || !vector::is_finite(&axis_rate) {
        return Err(AxisAngleError::NonFiniteRate);
    }
    let mut perpendicular = perpendicular_part(axis_rate, &axis);
    if !vector::is_finite(&perpendicular) {
        // ā·ȧ overflowed (ȧ near the largest finite numbers): the same
        // on ȧ scaled to a largest element of 1, scaled back.
        let scale = vector::largest_abs(&axis_rate);
        perpendicular = vector::scale(
            perpendicular_part(vector::div(axis_rate, scale), &axis),
            scale,
        );
        if !vector::is_finite(&perpendicular) {
            return Err(AxisAngleError::NonFiniteRate);
        }
    }
    Ok(AxisAngleState {
        axis,
        angle,
        axis_rate: perpendicular,
        angle_rate,
    })
}

/// The state at (ā, ϑ) with angular velocity ω̄: ϑ̇ = a̲ · ω̄ (3.18) and
/// ȧ = K · ω̄ (3.20), K as [`axis_rate_tensor`] with `sign`.
///
/// # Errors
/// [`AxisRateError::NonFiniteAngularVelocity`], then those of
/// `axis_rate_tensor` and [`axis_angle_state`].
pub fn axis_angle_state_from_omega<T: Scalar>(
    axis: V3<T>,
    angle: T,
    omega: V3<T>,
    sign: T,
) -> Result<AxisAngleState<T>, AxisRateError<T>> {
    if !vector::is_finite(&omega) {
        return Err(AxisRateError::NonFiniteAngularVelocity);
    }
    let k = axis_rate_tensor(axis, angle, sign)?;
    let a = unit_axis(axis, angle)?;
    let angle_rate = vector::dot(&a, &omega);
    Ok(axis_angle_state(
        a,
        angle,
        matrix::mul_vec(&k, &omega),
        angle_rate,
    )?)
}

/// ω̄ = ϑ̇ā + sin ϑ ȧ + sign · 2 sin²(ϑ/2) ã·ȧ (3.16): `sign` −1 gives ω̄ in
/// the turning base r, +1 in the reference base s.
#[must_use]
pub fn angular_velocity<T: Scalar>(state: &AxisAngleState<T>, sign: T) -> V3<T> {
    let half_sin = (state.angle * lit(0.5)).sin();
    let common = vector::add(
        vector::scale(state.axis, state.angle_rate),
        vector::scale(state.axis_rate, state.angle.sin()),
    );
    let turning = vector::scale(
        vector::cross(&state.axis, &state.axis_rate),
        lit::<T>(2.0) * half_sin * half_sin,
    );
    if sign < T::zero() {
        vector::sub(common, turning)
    } else {
        vector::add(common, turning)
    }
}
