//! Rotation kinematics in axis and angle: (3.14)–(3.21).

use core::fmt;

use super::Order1;

use super::{AngularVelocity, Derivative};
use crate::impls::{tagged, Data};
pub use crate::kernel::error::AxisRateError;
use crate::kernel::kinematics::{self, AxisAngleState};
use crate::kernel::rotation;
use crate::{AxisAngleError, Column, Scalar, Tensor, Transform};

/// The threshold of (3.20): [`AxisAngleMotion::try_from_turning`] and the K tensors
/// refuse an angle with |sin(ϑ/2)| below √ε (1.5 × 10⁻⁸ for `f64`).
///
/// (3.20) has cot(ϑ/2) in it, which is infinite at ϑ = 0, ±2π. Close to
/// those angles the axis itself is ill-determined: read from a matrix it
/// carries an error of about ε / ϑ, so at |sin(ϑ/2)| = √ε half of its digits
/// are gone, and ȧ, which grows like 1/ϑ, is meaningless beyond that.
#[must_use]
pub fn axis_rate_threshold<T: Scalar>() -> T {
    kinematics::axis_rate_threshold()
}

/// A rotation E^s_r = R̄(ϑ, ā) (2.3) with the rates of its angle and axis:
/// the state of the kinematic equations (3.16)–(3.20).
///
/// The axis ā has the same components in s and in r (ā^s = ā^r, the note
/// after (2.5)); it is kept as a `Column<S>` and its rate as ȧ, the
/// derivative of those components.
pub struct AxisAngleMotion<S, R, T = f64> {
    state: AxisAngleState<T>,
    tags: crate::frame::Tags<(S, R)>,
}

impl<T: fmt::Debug> Data<T> for AxisAngleState<T> {
    fn fmt_data(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

tagged!(@no_approx AxisAngleMotion<S, R>, state: AxisAngleState<T>);

/// K_r = ½[ã − cot(ϑ/2) ã·ã] (3.20): ȧ = K_r · ω̄^r, a mixed-base tensor from
/// base r to the axis's components.
///
/// # Errors
/// [`AxisRateError::Singular`] near ϑ = 0, ±2π (see
/// [`axis_rate_threshold`]); [`AxisRateError::AxisAngle`] for a zero or
/// non-finite axis or angle.
pub fn try_axis_rate_tensor_turning<S, R, T: Scalar>(
    axis: Column<S, T>,
    angle: T,
) -> Result<Tensor<S, R, T>, AxisRateError<T>> {
    match kinematics::axis_rate_tensor(axis.components, angle, T::one()) {
        Ok(k) => Ok(Tensor::from_data(k)),
        Err(e) => Err(e),
    }
}

/// K_s = ½[−ã − cot(ϑ/2) ã·ã] (3.20): ȧ = K_s · ω̄^s. With K_r it satisfies
/// K_r = K_s · E^s_r (3.21).
///
/// # Errors
/// As [`try_axis_rate_tensor_turning`].
pub fn try_axis_rate_tensor_reference<S, T: Scalar>(
    axis: Column<S, T>,
    angle: T,
) -> Result<Tensor<S, S, T>, AxisRateError<T>> {
    match kinematics::axis_rate_tensor(axis.components, angle, -T::one()) {
        Ok(k) => Ok(Tensor::from_data(k)),
        Err(e) => Err(e),
    }
}

impl<S, R, T: Scalar> AxisAngleMotion<S, R, T> {
    /// The motion with axis ā (normalised), angle ϑ, axis rate ȧ and angle
    /// rate ϑ̇.
    ///
    /// A unit axis can only turn, so ȧ ⟂ ā (the premise of (3.14)); the
    /// component of `axis_rate` along ā is removed.
    ///
    /// # Errors
    /// A zero or non-finite axis, a non-finite angle, or a non-finite rate
    /// ([`AxisAngleError::NonFiniteRate`], also for an axis rate whose part
    /// across ā overflows).
    pub fn try_new(
        axis: Column<S, T>,
        angle: T,
        axis_rate: Derivative<S, S, Order1, T>,
        angle_rate: T,
    ) -> Result<Self, AxisAngleError> {
        match kinematics::axis_angle_state(axis.components, angle, axis_rate.components, angle_rate)
        {
            Ok(state) => Ok(Self::from_data(state)),
            Err(e) => Err(e),
        }
    }

    /// The motion at (ā, ϑ) with angular velocity ω̄^r: ϑ̇ = a̲ · ω̄^r (3.18)
    /// and ȧ = K_r · ω̄^r (3.20).
    ///
    /// # Errors
    /// [`AxisRateError::Singular`] near ϑ = 0, ±2π, where (3.20) is
    /// singular; [`AxisRateError::AxisAngle`] for bad input.
    pub fn try_from_turning(
        axis: Column<S, T>,
        angle: T,
        omega: AngularVelocity<R, R, S, T>,
    ) -> Result<Self, AxisRateError<T>> {
        Self::from_omega(axis, angle, omega.components, T::one())
    }

    /// The motion at (ā, ϑ) with angular velocity ω̄^s: ϑ̇ = a̲ · ω̄^s (3.18)
    /// and ȧ = K_s · ω̄^s (3.20).
    ///
    /// # Errors
    /// As [`try_from_turning`](Self::try_from_turning).
    pub fn try_from_reference(
        axis: Column<S, T>,
        angle: T,
        omega: AngularVelocity<S, R, S, T>,
    ) -> Result<Self, AxisRateError<T>> {
        Self::from_omega(axis, angle, omega.components, -T::one())
    }

    /// (3.18) and (3.20) with K_r (`sign` +1, ω̄ in r) or K_s (−1, ω̄ in s).
    fn from_omega(
        axis: Column<S, T>,
        angle: T,
        omega: [T; 3],
        sign: T,
    ) -> Result<Self, AxisRateError<T>> {
        match kinematics::axis_angle_state_from_omega(axis.components, angle, omega, sign) {
            Ok(state) => Ok(Self::from_data(state)),
            Err(e) => Err(e),
        }
    }

    /// The unit axis ā.
    #[must_use]
    pub fn axis(self) -> Column<S, T> {
        Column::from_data(self.state.axis)
    }

    /// The angle ϑ.
    #[must_use]
    pub fn angle(self) -> T {
        self.state.angle
    }

    /// The unit axis in the turning base, ā^r: the same components as ā^s
    /// (the note after (2.5)), for products with columns in r such as (3.18).
    #[must_use]
    pub fn axis_in_turning(self) -> Column<R, T> {
        Column::from_data(self.state.axis)
    }

    /// The rate of the axis ȧ, perpendicular to ā.
    #[must_use]
    pub fn axis_rate(self) -> Derivative<S, S, Order1, T> {
        Derivative::from_data(self.state.axis_rate)
    }

    /// The rate of the angle ϑ̇.
    #[must_use]
    pub fn angle_rate(self) -> T {
        self.state.angle_rate
    }

    /// E^s_r = R̄(ϑ, ā) (2.3), (2.5).
    #[must_use]
    pub fn transform(self) -> Transform<S, R, T> {
        Transform::from_data(rotation::rodrigues(self.state.axis, self.state.angle))
    }

    /// ω̄^r = ϑ̇ā + sin ϑ ȧ − 2 sin²(ϑ/2) ã·ȧ (3.16): the angular velocity of
    /// r relative to s, in r.
    #[must_use]
    pub fn angular_velocity_in_turning(self) -> AngularVelocity<R, R, S, T> {
        AngularVelocity::from_data(kinematics::angular_velocity(&self.state, -T::one()))
    }

    /// ω̄^s = ϑ̇ā + sin ϑ ȧ + 2 sin²(ϑ/2) ã·ȧ (3.16): the angular velocity of
    /// r relative to s, in s.
    #[must_use]
    pub fn angular_velocity_in_reference(self) -> AngularVelocity<S, R, S, T> {
        AngularVelocity::from_data(kinematics::angular_velocity(&self.state, T::one()))
    }
}
