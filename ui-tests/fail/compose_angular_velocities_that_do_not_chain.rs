// ω_qr + ω_qs is meaningless: angular velocities add only when they chain, ω_qs = ω_qr + ω_rs.
use hassenpflug::kinematics::AngularVelocity;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

fn main() {
    let w_qr = AngularVelocity::<S, Q, R>::new(0.0, 0.0, 1.0);
    let w_qs = AngularVelocity::<S, Q, S>::new(0.5, 0.0, 0.0);
    let _w = w_qr + w_qs;
}
