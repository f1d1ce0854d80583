// A point's acceleration taken in s needs the spatial acceleration of the
// frame it moves in, relative to s; another frame's does not do.
use hassenpflug::kinematics::{Acceleration, SpatialAcceleration, Twist, Velocity};
use hassenpflug::Point;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

fn main() {
    let twist = Twist::<R, R, S>::zero();
    let of_q = SpatialAcceleration::<R, Q, S>::zero();
    let _ = twist.acceleration_of(
        Point::new(1.0, 0.0, 0.0),
        Velocity::zero(),
        Acceleration::zero(),
        of_q,
    );
}
