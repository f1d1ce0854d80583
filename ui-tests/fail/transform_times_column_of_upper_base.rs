// E^s_r · x̄^s: the lower index r of E^s_r must meet a column in base r.
use hassenpflug::{Column, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let e_sr = Transform::<S, R>::identity();
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let _x = e_sr * x_s;
}
