// Tensor<A, B> * Tensor<B, C> = Tensor<A, C>: X^s_r · Y^r_q = Z^s_q.
use hassenpflug::Tensor;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

fn main() {
    let x_sr = Tensor::<S, R>::from_rows([[1.0, 2.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let y_rq = Tensor::<R, Q>::from_rows([[1.0, 0.0, 0.0], [3.0, 1.0, 0.0], [0.0, 0.0, 2.0]]);
    let z_sq: Tensor<S, Q> = x_sr * y_rq;
    assert_eq!(
        z_sq.to_rows(),
        [[7.0, 2.0, 0.0], [3.0, 1.0, 0.0], [0.0, 0.0, 2.0]]
    );
    // [X^s_r · Y^r_q]ᵀ = Y^q_r · X^r_s
    let z_qs: Tensor<Q, S> = y_rq.transpose() * x_sr.transpose();
    assert_eq!(z_qs, z_sq.transpose());
}
