// Tensor<A, B> * Column<B> = Column<A>: X^s_r · x̄^r = ȳ^s.
use hassenpflug::{Column, Tensor};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_sr = Tensor::<S, R>::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 10.0]]);
    let u_r = Column::<R>::new(1.0, 0.0, -1.0);
    let y_s: Column<S> = x_sr * u_r;
    assert_eq!(y_s, Column::new(-2.0, -2.0, -3.0));
}
