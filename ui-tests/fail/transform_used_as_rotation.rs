// E^s_r renames components, R̄ moves vectors: no implicit conversion (use to_rotation).
use hassenpflug::{Column, Rotation, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn turn(rotation: Rotation<S>, x: Column<S>) -> Column<S> {
    rotation * x
}

fn main() {
    let e_sr = Transform::<S, R>::identity();
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let _moved = turn(e_sr, x_s);
}
