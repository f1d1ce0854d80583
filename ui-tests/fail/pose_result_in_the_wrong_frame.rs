// The pose of r in s maps points of r to points of s, not to points of r.
use hassenpflug::{Point, Pose};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_sr = Pose::<S, R>::identity();
    let p_r = Point::<R>::new(1.0, 2.0, 3.0);
    let _wrong: Point<R> = x_sr * p_r;
}
