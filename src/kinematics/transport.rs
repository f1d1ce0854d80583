//! The transport theorem (3.12), and the derivative of a transformation
//! matrix (3.9), (3.10), (3.13).

use super::{Order1, Order2};

use super::{AngularAcceleration, AngularVelocity, Derivative, TensorRate};
use crate::{Column, Scalar, Transform};

impl<E, R, T: Scalar> Derivative<E, R, Order1, T> {
    /// The transport theorem (3.12): the velocity taken in base s from the
    /// velocity taken in base r,
    ///
    /// d/dt|_s x⃗ = d/dt|_r x⃗ + ω⃗_rs × x⃗,
    ///
    /// with every vector expressed in one base e. With e = r it is the
    /// bracket of (3.12), ẋ^r + ω̃^r_r · x̄^r, and `E^s_r *` the result is ẋ^s.
    ///
    /// <div class="math">
    /// \dot{\overline{x}}^{s} = \underline{\overline{E}}^{s}_{r}\cdot\left[\dot{\overline{x}}^{r} + \underline{\overline{\tilde{\omega}}}^{r}_{r}\cdot\overline{x}^{r}\right]
    /// </div>
    ///
    /// ```
    /// use hassenpflug::{Column, Transform};
    /// use hassenpflug::kinematics::{AngularVelocity, Velocity};
    /// hassenpflug::frame! { pub S = "s"; pub R = "r"; }
    /// // A point at rest on a table that turns at 2 rad/s about ē_3.
    /// let x_r = Column::<R>::new(1.0, 0.0, 0.0);
    /// let apparent = Velocity::<R, R>::zero();
    /// let w = AngularVelocity::<R, S, R>::new(0.0, 0.0, 2.0);
    /// let e_sr = Transform::<S, R>::identity();
    /// let absolute: Velocity<S, S> = e_sr * apparent.transport(x_r, w); // ẋ^s (3.12)
    /// assert_eq!(absolute.to_array(), [0.0, 2.0, 0.0]);
    /// ```
    #[must_use]
    pub fn transport<S>(
        self,
        position: Column<E, T>,
        omega: AngularVelocity<R, S, E, T>,
    ) -> Derivative<E, S, Order1, T> {
        Derivative::from_array((self.to_column() + omega.cross(position)).to_array())
    }
}

impl<E, R, T: Scalar> Derivative<E, R, Order2, T> {
    /// The transport theorem applied twice: the acceleration taken in base s
    /// from the motion taken in base r,
    ///
    /// d²x⃗/dt²|_s = d²x⃗/dt²|_r + 2 ω⃗ × dx⃗/dt|_r + ω⃗̇ × x⃗ + ω⃗ × (ω⃗ × x⃗),
    ///
    /// with ω⃗ = ω⃗_rs, and every vector expressed in one base e: the apparent
    /// acceleration plus the Coriolis, Euler and centripetal terms.
    #[must_use]
    pub fn transport<S>(
        self,
        position: Column<E, T>,
        velocity: Derivative<E, R, Order1, T>,
        omega: AngularVelocity<R, S, E, T>,
        omega_dot: AngularAcceleration<R, S, E, T>,
    ) -> Derivative<E, S, Order2, T> {
        let two = T::one() + T::one();
        let coriolis = omega.cross(velocity.to_column()) * two;
        let euler = omega_dot.to_column().cross(position);
        let centripetal = omega.cross(omega.cross(position));
        Derivative::from_array((self.to_column() + coriolis + euler + centripetal).to_array())
    }
}

impl<S, R, T: Scalar> Transform<S, R, T> {
    /// Ė^s_r = ω̃^s_s · E^s_r (3.9), from ω̄^s, the angular velocity of r
    /// relative to s expressed in s.
    #[must_use]
    pub fn derivative_from_spatial(
        self,
        omega: AngularVelocity<R, S, S, T>,
    ) -> TensorRate<S, R, Order1, T> {
        omega.tilde() * self
    }

    /// Ė^s_r = E^s_r · ω̃^r_r (3.10), from ω̄^r, the angular velocity of r
    /// relative to s expressed in r.
    #[must_use]
    pub fn derivative_from_body(
        self,
        omega: AngularVelocity<R, S, R, T>,
    ) -> TensorRate<S, R, Order1, T> {
        self * omega.tilde()
    }

    /// ω̄^r from ω̃^r_r = E^r_s · Ė^s_r (3.13): the angular velocity of r
    /// relative to s, in r. Only the skew-symmetric part of the product is
    /// used, so a rate with a little rounding in it still gives the nearest ω.
    #[must_use]
    pub fn body_angular_velocity(
        self,
        rate: TensorRate<S, R, Order1, T>,
    ) -> AngularVelocity<R, S, R, T> {
        AngularVelocity::from_array((self.transpose() * rate).axial().to_array())
    }

    /// ω̄^s from ω̃^s_s = Ė^s_r · E^r_s (3.13): the angular velocity of r
    /// relative to s, in s.
    #[must_use]
    pub fn spatial_angular_velocity(
        self,
        rate: TensorRate<S, R, Order1, T>,
    ) -> AngularVelocity<R, S, S, T> {
        AngularVelocity::from_array((rate * self.transpose()).axial().to_array())
    }
}
