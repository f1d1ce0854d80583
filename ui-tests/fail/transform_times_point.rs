// E^s_r alone does not move a point between frames: their origins differ. Only a pose does.
use hassenpflug::{Point, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let e_sr = Transform::<S, R>::identity();
    let p_r = Point::<R>::new(1.0, 2.0, 3.0);
    let _p_s = e_sr * p_r;
}
