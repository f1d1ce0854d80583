// Tensor<A, B> * Transform<B, C> = Tensor<A, C>: X^q_s · E^s_r = X^q_r, a change of lower base.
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
    let x_qs = Tensor::<Q, S>::from_rows([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]);
    let x_qr: Tensor<Q, R> = x_qs * e_sr;
    assert_eq!(
        x_qr.to_rows(),
        [[0.0, -1.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 3.0]]
    );
    // Both sides at once: X^r_r = E^r_s · X^s_s · E^s_r.
    let x_ss = Tensor::<S, S>::from_rows([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]);
    let x_rr: Tensor<R, R> = e_sr.transpose() * x_ss * e_sr;
    assert_eq!(
        x_rr.to_rows(),
        [[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 3.0]]
    );
}
