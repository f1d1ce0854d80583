// R̄ moves vectors, E^s_r renames components: no implicit conversion (use Transform::from_rotation).
use hassenpflug::{Column, Rotation, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn to_s(e_sr: Transform<S, R>, x_r: Column<R>) -> Column<S> {
    e_sr * x_r
}

fn main() {
    let rot_s = Rotation::<S>::identity();
    let x_r = Column::<R>::new(1.0, 2.0, 3.0);
    let _x_s = to_s(rot_s, x_r);
}
