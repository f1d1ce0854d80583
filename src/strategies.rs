//! Strategies for your own property tests (feature `proptest`): rotations
//! uniform on SO(3), transformations, Euler parameters, columns, points,
//! poses, angular velocities, twists, spatial accelerations and joints,
//! each in the bases you name.
//!
//! A uniform rotation is Shoemake's: from u₁, u₂, u₃ uniform in [0, 1),
//!
//! <div class="math">
//! q = \left(\sqrt{1-u_1}\,\sin 2\pi u_2,\ \sqrt{1-u_1}\,\cos 2\pi u_2,\ \sqrt{u_1}\,\sin 2\pi u_3,\ \sqrt{u_1}\,\cos 2\pi u_3\right)
//! </div>
//!
//! is uniform on the unit sphere S³, so q and −q, and their rotation
//! E(q), are uniform (Haar) on SO(3) (K. Shoemake, "Uniform random
//! rotations", Graphics Gems III, 1992). Its angle ϑ then has the density
//! (1 − cos ϑ)/π on [0, π]: most random rotations are large.
//!
//! ```
//! use hassenpflug::strategies;
//! use hassenpflug::{Column, Transform};
//! use proptest::prelude::*;
//! use proptest::test_runner::TestRunner;
//! hassenpflug::frame! { pub Ned = "ned"; pub Frd = "frd"; }
//!
//! // In a test of yours: a transformation keeps lengths.
//! let pairs = (strategies::transform::<Ned, Frd>(), strategies::column::<Frd>(1e3));
//! TestRunner::default()
//!     .run(&pairs, |(e, x)| {
//!         let y: Column<Ned> = e * x;
//!         prop_assert!((y.norm() - x.norm()).abs() <= 4.0 * f64::EPSILON * x.norm());
//!         Ok(())
//!     })
//!     .unwrap();
//! ```
//!
//! The values are `f64`; every strategy is a `proptest` `Strategy`, so
//! `prop_map` gives any other form (`f32`, a filter, a product).

use core::f64::consts::TAU;

use proptest::prelude::*;

use crate::kinematics::{
    Acceleration, AngularAcceleration, AngularVelocity, Joint, SpatialAcceleration, Twist, Velocity,
};
use crate::pose::RigidMotion;
use crate::{Column, EulerParameters, Frame, Point, Pose, Rotation, Transform};

/// Euler parameters E^s_r uniform on the unit sphere S³ (Shoemake), so
/// that their rotation is uniform on SO(3); q0 takes both signs.
pub fn euler_parameters<S: Frame, R: Frame>() -> impl Strategy<Value = EulerParameters<S, R>> {
    (0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64).prop_map(|(u1, u2, u3)| {
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        let (s2, c2) = (TAU * u2).sin_cos();
        let (s3, c3) = (TAU * u3).sin_cos();
        let q = [a * s2, a * c2, b * s3, b * c3];
        // Unit to rounding; normalised here, so that the parameters pass
        // every check (never zero: one of a and b is at least 1/√2).
        EulerParameters::try_normalize_wxyz(q).unwrap_or_default()
    })
}

/// A rotation R̄ in base s, uniform on SO(3).
pub fn rotation<S: Frame>() -> impl Strategy<Value = Rotation<S>> {
    euler_parameters::<S, S>().prop_map(|q| q.to_transform().to_rotation())
}

/// A transformation E^s_r, uniform on SO(3).
pub fn transform<S: Frame, R: Frame>() -> impl Strategy<Value = Transform<S, R>> {
    euler_parameters::<S, R>().prop_map(|q| q.to_transform())
}

/// A column x̄^a with each element uniform in [−scale, scale].
pub fn column<A: Frame>(scale: f64) -> impl Strategy<Value = Column<A>> {
    let scale = scale.abs();
    prop::array::uniform3(-scale..=scale).prop_map(Column::from_array)
}

/// A point r̄^a with each element uniform in [−scale, scale].
pub fn point<A: Frame>(scale: f64) -> impl Strategy<Value = Point<A>> {
    column::<A>(scale).prop_map(Point::from_column)
}

/// A pose X^s_r: a uniform rotation, and the origin of r as [`point()`]`(scale)`.
pub fn pose<S: Frame, R: Frame>(scale: f64) -> impl Strategy<Value = Pose<S, R>> {
    (transform::<S, R>(), point::<S>(scale)).prop_map(|(e, o)| Pose::new(e, o))
}

/// A rigid motion within base s: a uniform rotation and a translation as
/// [`column()`]`(scale)`.
pub fn rigid_motion<S: Frame>(scale: f64) -> impl Strategy<Value = RigidMotion<S>> {
    (rotation::<S>(), column::<S>(scale)).prop_map(|(r, t)| RigidMotion::new(r, t))
}

/// A twist of r relative to s in e: ω̄ with each element in [−`max_omega`,
/// `max_omega`] rad per unit time and v̄ with each in [−`max_speed`,
/// `max_speed`].
pub fn twist<E: Frame, R: Frame, S: Frame>(
    max_omega: f64,
    max_speed: f64,
) -> impl Strategy<Value = Twist<E, R, S>> {
    let (w, v) = (max_omega.abs(), max_speed.abs());
    (prop::array::uniform3(-w..=w), prop::array::uniform3(-v..=v))
        .prop_map(|(w, v)| Twist::new(AngularVelocity::from_array(w), Velocity::from_array(v)))
}

/// A spatial acceleration of r relative to s in e: ω̄̇ with each element in
/// [−`max_angular`, `max_angular`] and ā with each in [−`max_linear`,
/// `max_linear`].
pub fn spatial_acceleration<E: Frame, R: Frame, S: Frame>(
    max_angular: f64,
    max_linear: f64,
) -> impl Strategy<Value = SpatialAcceleration<E, R, S>> {
    let (w, a) = (max_angular.abs(), max_linear.abs());
    (prop::array::uniform3(-w..=w), prop::array::uniform3(-a..=a)).prop_map(|(w, a)| {
        SpatialAcceleration::new(
            AngularAcceleration::from_array(w),
            Acceleration::from_array(a),
        )
    })
}

/// A joint between p and c: revolute or prismatic, at a home pose from
/// [`pose`] (origin within `scale`), about a uniformly random unit axis.
pub fn joint<P: Frame, C: Frame>(scale: f64) -> impl Strategy<Value = Joint<P, C>> {
    (pose::<P, C>(scale), rotation::<C>(), any::<bool>()).prop_map(|(home, turn, revolute)| {
        let axis = turn * Column::e3();
        if revolute {
            Joint::try_revolute(home, axis)
        } else {
            Joint::try_prismatic(home, axis)
        }
        .expect("a unit axis")
    })
}

/// An angular velocity ω̄ of r relative to s, expressed in e, each element
/// uniform in [−max, max] rad/s.
pub fn angular_velocity<E: Frame, R: Frame, S: Frame>(
    max: f64,
) -> impl Strategy<Value = AngularVelocity<E, R, S>> {
    let max = max.abs();
    prop::array::uniform3(-max..=max).prop_map(AngularVelocity::from_array)
}
