// r̄^s + x̄^r: a displacement moves a point only in the point's own base.
use hassenpflug::{Column, Point};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let p_s = Point::<S>::new(1.0, 2.0, 3.0);
    let d_r = Column::<R>::new(1.0, 0.0, 0.0);
    let _wrong = p_s + d_r;
}
