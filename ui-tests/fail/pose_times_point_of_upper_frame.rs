// The pose of r in s takes points of r: a point of s does not contract with it.
use hassenpflug::{Point, Pose};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_sr = Pose::<S, R>::identity();
    let p_s = Point::<S>::new(1.0, 2.0, 3.0);
    let _wrong = x_sr * p_s;
}
