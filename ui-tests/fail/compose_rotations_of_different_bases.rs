// R^s_s · R^r_r: rotations compose (2.16) only when expressed in the same base.
use hassenpflug::Rotation;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let rot_s = Rotation::<S>::identity();
    let rot_r = Rotation::<R>::identity();
    let _both = rot_s * rot_r;
}
