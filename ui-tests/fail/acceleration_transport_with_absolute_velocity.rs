// The Coriolis term 2ω̄×ẋ uses the apparent velocity ẋ^r (taken in r), not the velocity taken in s.
use hassenpflug::kinematics::{Acceleration, AngularAcceleration, AngularVelocity, Velocity};
use hassenpflug::Column;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_r = Column::<R>::new(1.0, 0.0, 0.0);
    let v_taken_in_s = Velocity::<R, S>::new(0.0, 2.0, 0.0);
    let w_r = AngularVelocity::<R, R, S>::new(0.0, 0.0, 2.0);
    let wdot_r = AngularAcceleration::<R, R, S>::zero();
    let a_r = Acceleration::<R, R>::zero();
    let _a = a_r.transport(x_r, v_taken_in_s, w_r, wdot_r);
}
