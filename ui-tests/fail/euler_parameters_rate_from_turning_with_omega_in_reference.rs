// (4.13) with ω̄ in the turning base, q̇ = ½[0, −ω̲_r; ω̄^r, −ω̃^r]q needs ω̄^r, not ω̄^s.
use hassenpflug::kinematics::AngularVelocity;
use hassenpflug::EulerParameters;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let q_sr = EulerParameters::<S, R>::identity();
    let w_s = AngularVelocity::<S, R, S>::new(0.0, 0.0, 1.0);
    let _rate = q_sr.derivative_from_turning(w_s);
}
