// E^s_r turns a twist expressed in r; one expressed in s is not.
use hassenpflug::kinematics::Twist;
use hassenpflug::Transform;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let e_sr = Transform::<S, R>::identity();
    let spatial = Twist::<S, R, S>::zero();
    let _ = e_sr * spatial;
}
