// Transform<A, B> * Tensor<B, C> = Tensor<A, C>: E^s_r · X^r_q = X^s_q, a change of upper base.
use hassenpflug::{Tensor, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

fn main() {
    let e_sr =
        Transform::<S, R>::try_from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
            .expect("a quarter turn is a rotation matrix");
    let x_rq = Tensor::<R, Q>::from_rows([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]);
    let x_sq: Tensor<S, Q> = e_sr * x_rq;
    assert_eq!(
        x_sq.to_rows(),
        [[0.0, -2.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 3.0]]
    );
}
