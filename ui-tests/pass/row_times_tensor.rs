// Row<A> * Tensor<A, B> = Row<B>: x̲_s · X^s_r = y̲_r.
use hassenpflug::{Row, Tensor};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_s = Row::<S>::new(1.0, 0.0, -1.0);
    let y_sr = Tensor::<S, R>::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 10.0]]);
    let z_r: Row<R> = x_s * y_sr;
    assert_eq!(z_r, Row::new(-6.0, -6.0, -7.0));
    // [x̲_s · X^s_r]ᵀ = X^r_s · x̄^s
    assert_eq!(z_r.transpose(), y_sr.transpose() * x_s.transpose());
}
