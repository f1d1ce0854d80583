// Ė^s_r = ω̃^s_s·E^s_r (3.9) needs ω̄^s, the angular velocity in s; ω̄^r belongs in (3.10).
use hassenpflug::kinematics::AngularVelocity;
use hassenpflug::Transform;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let e_sr = Transform::<S, R>::identity();
    let w_r = AngularVelocity::<R, R, S>::new(0.0, 0.0, 1.0);
    let _e_dot = e_sr.derivative_from_reference(w_r);
}
