// q_sr ⊗ q_sr: like E^s_r · E^s_r, the inner indices r and s do not meet.
use hassenpflug::EulerParameters;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let q_sr = EulerParameters::<S, R>::identity();
    let _q = q_sr * q_sr;
}
