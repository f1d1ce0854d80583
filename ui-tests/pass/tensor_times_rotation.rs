// Tensor<A, B> * Rotation<B> = Tensor<A, B>: X^r_s · R^s_s = Y^r_s.
use hassenpflug::{Rotation, Tensor};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let rot_s = Rotation::<S>::try_from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
        .expect("a quarter turn is a rotation matrix");
    let x_rs = Tensor::<R, S>::from_rows([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]);
    let y_rs: Tensor<R, S> = x_rs * rot_s;
    assert_eq!(
        y_rs.to_rows(),
        [[0.0, -1.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 3.0]]
    );
}
