// Rotation<A> * Tensor<A, B> = Tensor<A, B>: R^s_s · X^s_r = Y^s_r.
use hassenpflug::{Rotation, Tensor};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let rot_s = Rotation::<S>::try_from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
        .expect("a quarter turn is a rotation matrix");
    let x_sr = Tensor::<S, R>::from_rows([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]);
    let y_sr: Tensor<S, R> = rot_s * x_sr;
    assert_eq!(
        y_sr.to_rows(),
        [[0.0, -2.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 3.0]]
    );
}
