// Transposing swaps the indices: [x̄^s]ᵀ = x̲_s, [X^s_r]ᵀ = X^r_s, [E^s_r]ᵀ = E^r_s (1.15), [R̄]ᵀ = R̄⁻¹.
use hassenpflug::{Column, Rotation, Row, Tensor, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let row: Row<S> = x_s.transpose();
    let column: Column<S> = row.transpose();
    assert_eq!(column, x_s);

    let x_sr = Tensor::<S, R>::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    let x_rs: Tensor<R, S> = x_sr.transpose();
    assert_eq!(
        x_rs.to_rows(),
        [[1.0, 4.0, 7.0], [2.0, 5.0, 8.0], [3.0, 6.0, 9.0]]
    );

    let e_sr =
        Transform::<S, R>::try_from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
            .expect("a quarter turn is a rotation matrix");
    let e_rs: Transform<R, S> = e_sr.transpose();
    let also_e_rs: Transform<R, S> = e_sr.inverse();
    assert_eq!(e_rs, also_e_rs);

    let rot_s = e_sr.to_rotation();
    let undo: Rotation<S> = rot_s.transpose();
    assert_eq!(undo * rot_s, Rotation::identity());
}
