// Transform<A, B> * Column<B> = Column<A>: E^s_r · x̄^r = x̄^s (1.13).
use hassenpflug::{Column, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    // r is s turned a quarter turn about the third axis.
    let e_sr =
        Transform::<S, R>::try_from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
            .expect("a quarter turn is a rotation matrix");
    let x_r = Column::<R>::new(1.0, 2.0, 3.0);
    let x_s: Column<S> = e_sr * x_r;
    assert_eq!(x_s, Column::new(-2.0, 1.0, 3.0));
    // and back: E^r_s · x̄^s = x̄^r (1.15)
    let back: Column<R> = e_sr.transpose() * x_s;
    assert_eq!(back, x_r);
}
