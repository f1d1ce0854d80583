// ω̄_qr^s + ω̄_rs^r is meaningless: even chained, angular velocities add only in one base.
use hassenpflug::kinematics::AngularVelocity;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

fn main() {
    let w_qr_in_s = AngularVelocity::<S, Q, R>::new(0.0, 0.0, 1.0);
    let w_rs_in_r = AngularVelocity::<R, R, S>::new(0.5, 0.0, 0.0);
    let _w = w_qr_in_s + w_rs_in_r;
}
