// A rigid motion of frame s moves points of s only: a point of r must be
// measured in s first, by the pose of r in s.
use hassenpflug::pose::RigidMotion;
use hassenpflug::{Column, Point};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let step = RigidMotion::<S>::from_translation(Column::new(1.0, 0.0, 0.0));
    let p_r = Point::<R>::new(1.0, 2.0, 3.0);
    let _moved = step * p_r;
}
