// ẋ^r + ω̃^r_r·x̄^r (3.12) needs the position in r, the base of ẋ^r and ω̄^r, not x̄^s.
use hassenpflug::kinematics::{AngularVelocity, Velocity};
use hassenpflug::Column;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_s = Column::<S>::new(1.0, 0.0, 0.0);
    let xdot_r = Velocity::<R, R>::zero();
    let w_r = AngularVelocity::<R, R, S>::new(0.0, 0.0, 2.0);
    let _v = xdot_r.transport(x_s, w_r);
}
