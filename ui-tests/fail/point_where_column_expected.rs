// A point is not a vector: a position cannot be crossed, dotted or normalised as one.
use hassenpflug::{Column, Point};

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let axis = Column::<S>::new(0.0, 0.0, 1.0);
    let p = Point::<S>::new(1.0, 2.0, 3.0);
    let _wrong = axis.cross(p);
}
