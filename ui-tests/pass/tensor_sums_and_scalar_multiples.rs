// Tensors with the same indices form a vector space: X^s_r + Y^s_r, X^s_r − Y^s_r, k X^s_r.
use hassenpflug::Tensor;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_sr = Tensor::<S, R>::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    let y_sr = Tensor::<S, R>::from_rows([[1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [1.0, 1.0, 1.0]]);

    let sum: Tensor<S, R> = x_sr + y_sr;
    assert_eq!(
        sum.to_rows(),
        [[2.0, 3.0, 4.0], [5.0, 6.0, 7.0], [8.0, 9.0, 10.0]]
    );
    let difference: Tensor<S, R> = x_sr - y_sr;
    assert_eq!(
        difference.to_rows(),
        [[0.0, 1.0, 2.0], [3.0, 4.0, 5.0], [6.0, 7.0, 8.0]]
    );
    let negated: Tensor<S, R> = -y_sr;
    assert_eq!(negated, y_sr * -1.0);
    let scaled: Tensor<S, R> = 2.0 * y_sr;
    assert_eq!(scaled, y_sr + y_sr);
    let divided: Tensor<S, R> = scaled / 2.0;
    assert_eq!(divided, y_sr);

    let mut z_sr = x_sr;
    z_sr += y_sr;
    z_sr -= x_sr;
    z_sr *= 3.0;
    z_sr /= 3.0;
    assert_eq!(z_sr, y_sr);

    let total: Tensor<S, R> = [x_sr, y_sr].into_iter().sum();
    assert_eq!(total, sum);
    assert_eq!(Tensor::<S, R>::default(), Tensor::zero());
}
