// A rigid motion moves points within one frame; a pose places one frame in
// another. They share numbers, not meaning: only Pose::from_motion bridges.
use hassenpflug::pose::RigidMotion;
use hassenpflug::{Column, Pose};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let step = RigidMotion::<S>::from_translation(Column::new(1.0, 0.0, 0.0));
    let _x_sr: Pose<S, R> = step;
}
