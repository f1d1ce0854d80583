// (2.3) builds R^s_s from an axis ā^s: an axis in another base does not make a rotation in s.
use hassenpflug::{Column, Rotation};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let axis_r = Column::<R>::new(0.0, 0.0, 1.0);
    let _rotation = Rotation::<S>::try_from_axis_angle(axis_r, 1.0);
}
