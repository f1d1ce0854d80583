// (3.12) from ẋ^r needs ω of r relative to s; ω of s relative to r is its negative.
use hassenpflug::kinematics::{AngularVelocity, Velocity};
use hassenpflug::Column;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_r = Column::<R>::new(1.0, 0.0, 0.0);
    let xdot_r = Velocity::<R, R>::zero();
    let w_sr = AngularVelocity::<R, S, R>::new(0.0, 0.0, 2.0);
    let _v: Velocity<R, S> = xdot_r.transport(x_r, w_sr);
}
