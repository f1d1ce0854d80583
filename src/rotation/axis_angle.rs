//! The general rotation about an axis: the Rodrigues formula (2.1)–(2.5),
//! (2.9), and its inverse, axis and angle from the matrix (2.10)–(2.12).

pub use crate::kernel::error::AxisAngleError;
use crate::kernel::matrix;
use crate::kernel::rotation;
use crate::{Column, Rotation, Scalar};

impl<S, T: Scalar> Rotation<S, T> {
    /// The rotation through `angle` about `axis` (2.3), by the Rodrigues
    /// formula R̄ = I + sin ϑ ã + (1 − cos ϑ) ã·ã with ā the unit axis.
    ///
    /// <div class="math">
    /// \underline{\overline{R}} = \underline{\overline{I}} + \sin\vartheta\,\underline{\overline{\tilde{a}}} + (1-\cos\vartheta)\,\underline{\overline{\tilde{a}}}\cdot\underline{\overline{\tilde{a}}}
    /// </div>
    ///
    /// The axis need not be unit: any non-zero finite column is normalised.
    /// The angle is in radians, counter-clockwise about the axis (right-hand
    /// rule); any finite angle is accepted. 1 − cos ϑ is computed as
    /// 2 sin²(ϑ/2), so tiny angles lose nothing to cancellation. Every
    /// element is within 4 ε of the exact rotation at the given angle
    /// (`tests/rotations.rs` measures it against a double-double reference,
    /// angles up to ±10⁶ included: 2.84 ε). Its transpose (2.4) is
    /// the rotation through −ϑ.
    ///
    /// # Errors
    /// [`AxisAngleError::ZeroAxis`], [`AxisAngleError::NonFiniteAxis`] or
    /// [`AxisAngleError::NonFiniteAngle`].
    ///
    /// ```
    /// use hassenpflug::{Column, Rotation};
    /// hassenpflug::frame! { pub S = "s"; }
    /// let quarter = Rotation::<S>::try_from_axis_angle(Column::e3(), core::f64::consts::FRAC_PI_2)?;
    /// let x = quarter * Column::e1();
    /// assert!((x - Column::e2()).norm() < 2.0 * f64::EPSILON);
    /// # Ok::<(), hassenpflug::rotation::AxisAngleError>(())
    /// ```
    #[inline]
    pub fn try_from_axis_angle(axis: Column<S, T>, angle: T) -> Result<Self, AxisAngleError> {
        match rotation::from_axis_angle(axis.components, angle) {
            Ok(columns) => Ok(Self::from_data(columns)),
            Err(e) => Err(e),
        }
    }

    /// As [`try_from_axis_angle`](Self::try_from_axis_angle), the angle in
    /// degrees (converted once, x · π/180).
    ///
    /// # Errors
    /// As `try_from_axis_angle`.
    ///
    /// ```
    /// use hassenpflug::{Column, Rotation};
    /// hassenpflug::frame! { pub S = "s"; }
    /// let quarter = Rotation::<S>::try_from_axis_angle_degrees(Column::e3(), 90.0)?;
    /// assert_eq!(quarter, Rotation::try_from_axis_angle(Column::e3(), core::f64::consts::FRAC_PI_2)?);
    /// # Ok::<(), hassenpflug::rotation::AxisAngleError>(())
    /// ```
    #[inline]
    pub fn try_from_axis_angle_degrees(
        axis: Column<S, T>,
        degrees: T,
    ) -> Result<Self, AxisAngleError> {
        Self::try_from_axis_angle(axis, degrees.to_radians())
    }

    /// The rotation through `angle` about ē_1 of the base.
    ///
    /// A NaN or infinite angle gives a matrix of NaN.
    #[must_use]
    pub fn about_e1(angle: T) -> Self {
        Self::from_data(matrix::about_e1(angle))
    }

    /// The rotation through `angle` about ē_2 of the base.
    ///
    /// A NaN or infinite angle gives a matrix of NaN.
    #[must_use]
    pub fn about_e2(angle: T) -> Self {
        Self::from_data(matrix::about_e2(angle))
    }

    /// The rotation through `angle` about ē_3 of the base.
    ///
    /// A NaN or infinite angle gives a matrix of NaN.
    #[must_use]
    pub fn about_e3(angle: T) -> Self {
        Self::from_data(matrix::about_e3(angle))
    }

    /// The unit axis ā and the angle ϑ ∈ [0, π] of the rotation: the inverse
    /// of [`try_from_axis_angle`](Self::try_from_axis_angle), (2.10)–(2.12).
    ///
    /// (2.10) and (2.11) alone fail where the paper warns: arccos of the
    /// trace loses half the digits near 0 and π, and 2 sin ϑ ā vanishes at π.
    /// This takes the Euler parameters by the parameter selection of
    /// (4.8)–(4.11) (a column whose 4q_i² is at least 1, found by Day's two
    /// comparisons), and then ϑ = 2 atan2(‖q̄‖, q0). The q0 column, the skew
    /// part (2.11), is chosen when E33 > 0 and E11 + E22 ≥ 0: for every angle
    /// below 90°, for some axes up to 120°, for none from 120° on. Otherwise
    /// a column of the symmetric part (the eigenvector of eigenvalue 1,
    /// (2.12)) is used: possibly beyond 90° (100° about ē_1 takes the q1
    /// column), always from 120° on. The angle is within 8 ε relative of the
    /// exact one everywhere, tiny angles and π included; at exactly π the
    /// axis is right up to its sign, which no matrix can tell.
    ///
    /// For the identity the angle is 0 and the axis is ē_1.
    ///
    /// ```
    /// use hassenpflug::{Column, Rotation};
    /// use core::f64::consts::PI;
    /// hassenpflug::frame! { pub S = "s"; }
    /// let axis = Column::<S>::new(1.0, -1.0, 0.0);
    /// let half_turn = Rotation::try_from_axis_angle(axis, PI)?;
    /// let (a, angle) = half_turn.axis_angle();
    /// assert_eq!(angle, PI);
    /// assert!(a.cross(axis).norm() < 4.0 * f64::EPSILON); // ±(1, −1, 0)/√2
    /// # Ok::<(), hassenpflug::rotation::AxisAngleError>(())
    /// ```
    #[must_use]
    pub fn axis_angle(self) -> (Column<S, T>, T) {
        let (axis, angle) = rotation::axis_angle(&self.columns);
        (Column::from_data(axis), angle)
    }

    /// The angle ϑ ∈ [0, π] of the rotation, as [`axis_angle`](Self::axis_angle).
    #[must_use]
    pub fn angle(self) -> T {
        rotation::axis_angle(&self.columns).1
    }
}
