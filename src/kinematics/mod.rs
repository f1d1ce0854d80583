//! Rotation kinematics: section 3 of the paper, (3.1)–(3.21).
//!
//! Three things the compiler checks here that no untyped library can:
//!
//! - **Which base a derivative was taken in.** ẋ^r (the apparent velocity,
//!   the derivative of the components in r) and ẋ^s (the derivative taken in
//!   s) are different types, [`Velocity<R, R>`] and [`Velocity<S, S>`];
//!   E^s_r · ẋ^r is a third, [`Velocity<S, R>`]. The transport theorem
//!   (3.12), [`Derivative::transport`], is the only bridge.
//! - **The order of a derivative.** Positions, velocities and accelerations
//!   do not add; a [`TimeStep`] lowers the order (v · Δt is a displacement)
//!   and raises it when it divides. The order is a marker type, [`Order1`]
//!   for a velocity, with [`typenum`] arithmetic behind it.
//! - **Which base turns relative to which.** [`AngularVelocity<E, R, S>`] is
//!   ω of r relative to s, in base e; ω_qs = ω_qr + ω_rs only when the bases
//!   chain.
//!
//! Users who do no kinematics see none of this: [`Column`](crate::Column)
//! has no order and no second base.

mod angular_velocity;
mod axis_angle_rates;
mod derivative;
mod joint;
mod order;
mod twist;

pub use angular_velocity::{AngularAcceleration, AngularVelocity};
pub use axis_angle_rates::{
    axis_rate_threshold, try_axis_rate_tensor_reference, try_axis_rate_tensor_turning,
    AxisAngleMotion, AxisRateError,
};
pub use derivative::{Acceleration, Derivative, TensorRate, TimeStep, Velocity};
pub use joint::{Jacobian, Joint, JointKind, JointRate};
pub use order::{
    Counted, Lower, Lowered, Order, Order0, Order1, Order2, Order3, Order4, Raise, Raised,
};
pub use twist::{PoseRate, Screw, SpatialAcceleration, Twist, TwistError};
