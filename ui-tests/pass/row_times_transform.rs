// Row<A> * Transform<A, B> = Row<B>: x̲_s · E^s_r = x̲_r.
use hassenpflug::{Row, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let e_sr =
        Transform::<S, R>::try_from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
            .expect("a quarter turn is a rotation matrix");
    let x_s = Row::<S>::new(1.0, 2.0, 3.0);
    let x_r: Row<R> = x_s * e_sr;
    assert_eq!(x_r, Row::new(2.0, -1.0, 3.0));
    // x̲_r = [E^r_s · x̄^s]ᵀ
    assert_eq!(x_r.transpose(), e_sr.transpose() * x_s.transpose());
}
