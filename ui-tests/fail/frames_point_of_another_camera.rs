// Two cameras on one rig: a point seen by the left camera is not a point
// in the right camera's optical base.
use hassenpflug::Point;
use hassenpflug_frames::Optical;

hassenpflug_frames::body! {
    pub LeftCamera = "left";
    pub RightCamera = "right";
}

fn depth(p: Point<Optical<RightCamera>>) -> f64 {
    p.to_array()[2]
}

fn main() {
    let seen = Point::<Optical<LeftCamera>>::new(0.1, -0.2, 4.0);
    let _z = depth(seen);
}
