// E^s_r · E^s_r: the inner indices r and s do not cancel (only E^s_r · E^r_q does).
use hassenpflug::Transform;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let e_sr = Transform::<S, R>::identity();
    let _e = e_sr * e_sr;
}
