// E^s_r · x̄^r is x̄^s (1.13), not x̄^r: a product has the type the notation gives.
use hassenpflug::{Column, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let e_sr = Transform::<S, R>::identity();
    let x_r = Column::<R>::new(1.0, 2.0, 3.0);
    let _y: Column<R> = e_sr * x_r;
}
