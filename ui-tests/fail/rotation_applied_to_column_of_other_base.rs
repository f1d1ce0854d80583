// R^s_s · x̄^r: a rotation expressed in base s moves only columns expressed in s.
use hassenpflug::{Column, Rotation};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let rot_s = Rotation::<S>::identity();
    let x_r = Column::<R>::new(1.0, 2.0, 3.0);
    let _moved = rot_s * x_r;
}
