//! Rotation kinematics in axis and angle: (3.14)–(3.21).

use core::fmt;

use super::Order1;

use super::{AngularVelocity, Derivative};
use crate::scalar::lit;
use crate::{AxisAngleError, Column, NormalizeError, Scalar, Tensor, Transform};

/// The threshold of (3.20): [`AxisAngleMotion::from_body`] and the K tensors
/// refuse an angle with |sin(ϑ/2)| below √ε (1.5 × 10⁻⁸ for `f64`).
///
/// (3.20) has cot(ϑ/2) in it, which is infinite at ϑ = 0, ±2π. Close to
/// those angles the axis itself is ill-determined: read from a matrix it
/// carries an error of about ε / ϑ, so at |sin(ϑ/2)| = √ε half of its digits
/// are gone, and ȧ, which grows like 1/ϑ, is meaningless beyond that.
#[must_use]
pub fn axis_rate_threshold<T: Scalar>() -> T {
    T::epsilon().sqrt()
}

/// Why (3.20) cannot give the rate of the axis.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum AxisRateError<T> {
    /// The angle is within the singularity of (3.20) at ϑ = 0, ±2π:
    /// |sin(ϑ/2)| is below [`axis_rate_threshold`].
    Singular {
        /// The angle given.
        angle: T,
        /// |sin(ϑ/2)| must be at least this.
        threshold: T,
    },
    /// The axis or the angle is not usable.
    AxisAngle(AxisAngleError),
    /// The angular velocity has a NaN or infinite element.
    NonFiniteAngularVelocity,
}

impl<T: fmt::Display + fmt::LowerExp> fmt::Display for AxisRateError<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Singular { angle, threshold } => write!(
                f,
                "(3.20) is singular at angle {angle}: |sin(ϑ/2)| is below {threshold:e}, \
                 so the rate of the axis is undefined"
            ),
            Self::AxisAngle(e) => fmt::Display::fmt(e, f),
            Self::NonFiniteAngularVelocity => {
                f.write_str("the angular velocity has a NaN or infinite element")
            }
        }
    }
}

impl<T: fmt::Debug + fmt::Display + fmt::LowerExp> core::error::Error for AxisRateError<T> {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            Self::AxisAngle(e) => Some(e),
            _ => None,
        }
    }
}

/// A rotation E^s_r = R̄(ϑ, ā) (2.3) with the rates of its angle and axis:
/// the state of the kinematic equations (3.16)–(3.20).
///
/// The axis ā has the same components in s and in r (ā^s = ā^r, the note
/// after (2.5)); it is kept as a `Column<S>` and its rate as ȧ, the
/// derivative of those components.
pub struct AxisAngleMotion<S, R, T = f64> {
    axis: Column<S, T>,
    angle: T,
    axis_rate: Derivative<S, S, Order1, T>,
    angle_rate: T,
    turning: crate::frame::Tags<R>,
}

impl<S, R, T: Copy> Clone for AxisAngleMotion<S, R, T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<S, R, T: Copy> Copy for AxisAngleMotion<S, R, T> {}

impl<S, R, T: PartialEq> PartialEq for AxisAngleMotion<S, R, T> {
    fn eq(&self, other: &Self) -> bool {
        self.axis == other.axis
            && self.angle == other.angle
            && self.axis_rate == other.axis_rate
            && self.angle_rate == other.angle_rate
    }
}

impl<S, R, T: fmt::Debug> fmt::Debug for AxisAngleMotion<S, R, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("AxisAngleMotion")
            .field("axis", &self.axis)
            .field("angle", &self.angle)
            .field("axis_rate", &self.axis_rate)
            .field("angle_rate", &self.angle_rate)
            .finish()
    }
}

fn unit_axis<S, T: Scalar>(axis: Column<S, T>, angle: T) -> Result<Column<S, T>, AxisAngleError> {
    if !angle.is_finite() {
        return Err(AxisAngleError::NonFiniteAngle);
    }
    axis.try_normalize().map_err(|e| match e {
        NormalizeError::Zero => AxisAngleError::ZeroAxis,
        NormalizeError::NotFinite => AxisAngleError::NonFiniteAxis,
    })
}

/// cot(ϑ/2), or the singularity error.
fn half_cot<T: Scalar>(angle: T) -> Result<T, AxisRateError<T>> {
    let (sin, cos) = (angle * lit(0.5)).sin_cos();
    let threshold = axis_rate_threshold::<T>();
    if sin.abs() < threshold {
        return Err(AxisRateError::Singular { angle, threshold });
    }
    Ok(cos / sin)
}

/// K_r = ½[ã − cot(ϑ/2) ã·ã] (3.20): ȧ = K_r · ω̄^r, a mixed-base tensor from
/// base r to the axis's components.
///
/// # Errors
/// [`AxisRateError::Singular`] near ϑ = 0, ±2π (see
/// [`axis_rate_threshold`]); [`AxisRateError::AxisAngle`] for a zero or
/// non-finite axis or angle.
pub fn axis_rate_tensor_body<S, R, T: Scalar>(
    axis: Column<S, T>,
    angle: T,
) -> Result<Tensor<S, R, T>, AxisRateError<T>> {
    let a = unit_axis(axis, angle).map_err(AxisRateError::AxisAngle)?;
    let cot = half_cot(angle)?;
    let tilde = a.tilde();
    Ok(((tilde - tilde * tilde * cot) * lit::<T>(0.5)).retag())
}

/// K_s = ½[−ã − cot(ϑ/2) ã·ã] (3.20): ȧ = K_s · ω̄^s. With K_r it satisfies
/// K_r = K_s · E^s_r (3.21).
///
/// # Errors
/// As [`axis_rate_tensor_body`].
pub fn axis_rate_tensor_spatial<S, T: Scalar>(
    axis: Column<S, T>,
    angle: T,
) -> Result<Tensor<S, S, T>, AxisRateError<T>> {
    let a = unit_axis(axis, angle).map_err(AxisRateError::AxisAngle)?;
    let cot = half_cot(angle)?;
    let tilde = a.tilde();
    Ok((-tilde - tilde * tilde * cot) * lit::<T>(0.5))
}

/// ȧ − ā(ā · ȧ) for a unit ā, twice: the first pass leaves ε·|ȧ| along ā,
/// the second removes it.
fn perpendicular_part<S, T: Scalar>(rate: Column<S, T>, axis: Column<S, T>) -> Column<S, T> {
    let once = rate - axis * axis.dot(rate);
    once - axis * axis.dot(once)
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
    pub fn new(
        axis: Column<S, T>,
        angle: T,
        axis_rate: Derivative<S, S, Order1, T>,
        angle_rate: T,
    ) -> Result<Self, AxisAngleError> {
        let axis = unit_axis(axis, angle)?;
        let rate = axis_rate.to_column();
        if !angle_rate.is_finite() || !rate.is_finite() {
            return Err(AxisAngleError::NonFiniteRate);
        }
        let mut perpendicular = perpendicular_part(rate, axis);
        if !perpendicular.is_finite() {
            // ā·ȧ overflowed (ȧ near the largest finite numbers): the same
            // on ȧ scaled to a largest element of 1, scaled back.
            let scale = crate::mat3::largest_abs(rate.as_array());
            perpendicular = perpendicular_part(rate / scale, axis) * scale;
            if !perpendicular.is_finite() {
                return Err(AxisAngleError::NonFiniteRate);
            }
        }
        Ok(Self {
            axis,
            angle,
            axis_rate: Derivative::of_components(perpendicular),
            angle_rate,
            turning: core::marker::PhantomData,
        })
    }

    /// The motion at (ā, ϑ) with angular velocity ω̄^r: ϑ̇ = a̲ · ω̄^r (3.18)
    /// and ȧ = K_r · ω̄^r (3.20).
    ///
    /// # Errors
    /// [`AxisRateError::Singular`] near ϑ = 0, ±2π, where (3.20) is
    /// singular; [`AxisRateError::AxisAngle`] for bad input.
    pub fn from_body(
        axis: Column<S, T>,
        angle: T,
        omega: AngularVelocity<R, S, R, T>,
    ) -> Result<Self, AxisRateError<T>> {
        let w = omega.to_column();
        if !w.is_finite() {
            return Err(AxisRateError::NonFiniteAngularVelocity);
        }
        let k = axis_rate_tensor_body::<S, R, T>(axis, angle)?;
        let a = unit_axis(axis, angle).map_err(AxisRateError::AxisAngle)?;
        let angle_rate = a.dot(w.retag());
        Self::new(a, angle, Derivative::of_components(k * w), angle_rate)
            .map_err(AxisRateError::AxisAngle)
    }

    /// The motion at (ā, ϑ) with angular velocity ω̄^s: ϑ̇ = a̲ · ω̄^s (3.18)
    /// and ȧ = K_s · ω̄^s (3.20).
    ///
    /// # Errors
    /// As [`from_body`](Self::from_body).
    pub fn from_spatial(
        axis: Column<S, T>,
        angle: T,
        omega: AngularVelocity<R, S, S, T>,
    ) -> Result<Self, AxisRateError<T>> {
        let w = omega.to_column();
        if !w.is_finite() {
            return Err(AxisRateError::NonFiniteAngularVelocity);
        }
        let k = axis_rate_tensor_spatial(axis, angle)?;
        let a = unit_axis(axis, angle).map_err(AxisRateError::AxisAngle)?;
        Self::new(a, angle, Derivative::of_components(k * w), a.dot(w))
            .map_err(AxisRateError::AxisAngle)
    }

    /// The unit axis ā.
    #[must_use]
    pub fn axis(self) -> Column<S, T> {
        self.axis
    }

    /// The angle ϑ.
    #[must_use]
    pub fn angle(self) -> T {
        self.angle
    }

    /// The unit axis in the turning base, ā^r: the same components as ā^s
    /// (the note after (2.5)), for products with columns in r such as (3.18).
    #[must_use]
    pub fn axis_in_turning_base(self) -> Column<R, T> {
        self.axis.retag()
    }

    /// The rate of the axis ȧ, perpendicular to ā.
    #[must_use]
    pub fn axis_rate(self) -> Derivative<S, S, Order1, T> {
        self.axis_rate
    }

    /// The rate of the angle ϑ̇.
    #[must_use]
    pub fn angle_rate(self) -> T {
        self.angle_rate
    }

    /// E^s_r = R̄(ϑ, ā) (2.3), (2.5).
    #[must_use]
    pub fn transform(self) -> Transform<S, R, T> {
        Transform::from_rows_unchecked(crate::rotation::axis_angle::rodrigues(
            self.axis.to_array(),
            self.angle,
        ))
    }

    /// The two parts of (3.16) shared by ω̄^r and ω̄^s: ϑ̇ā + sin ϑ ȧ, and
    /// 2 sin²(ϑ/2) ã·ȧ.
    fn parts(self) -> (Column<S, T>, Column<S, T>) {
        let rate = self.axis_rate.to_column();
        let half_sin = (self.angle * lit(0.5)).sin();
        let common = self.axis * self.angle_rate + rate * self.angle.sin();
        let turning = self.axis.cross(rate) * (lit::<T>(2.0) * half_sin * half_sin);
        (common, turning)
    }

    /// ω̄^r = ϑ̇ā + sin ϑ ȧ − 2 sin²(ϑ/2) ã·ȧ (3.16): the angular velocity of
    /// r relative to s, in r.
    #[must_use]
    pub fn body_angular_velocity(self) -> AngularVelocity<R, S, R, T> {
        let (common, turning) = self.parts();
        AngularVelocity::from_array((common - turning).to_array())
    }

    /// ω̄^s = ϑ̇ā + sin ϑ ȧ + 2 sin²(ϑ/2) ã·ȧ (3.16): the angular velocity of
    /// r relative to s, in s.
    #[must_use]
    pub fn spatial_angular_velocity(self) -> AngularVelocity<R, S, S, T> {
        let (common, turning) = self.parts();
        AngularVelocity::from_array((common + turning).to_array())
    }
}
