// R̄ turns vectors about no point in particular: rotating a position needs a pose (about which origin?).
use hassenpflug::{Point, Rotation};

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let r = Rotation::<S>::identity();
    let p = Point::<S>::new(1.0, 2.0, 3.0);
    let _wrong = r * p;
}
