// E^s_r = R̄ (1.21) in numbers only: the active/passive bridge is an explicit call, never implicit.
use hassenpflug::{Column, Rotation, Tensor, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let rot_s = Rotation::<S>::try_from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
        .expect("a quarter turn is a rotation matrix");
    let e_sr: Transform<S, R> = Transform::from_rotation(rot_s);
    let back: Rotation<S> = e_sr.to_rotation();
    assert_eq!(back, rot_s);

    // R̄ · ē_1^s and E^s_r · ē_1^r have the same numbers.
    let moved: Column<S> = rot_s * Column::e1();
    let renamed: Column<S> = e_sr * Column::<R>::e1();
    assert_eq!(moved, renamed);

    // R^r_r = R^s_s (1.20): an explicit re-tagging.
    let rot_r: Rotation<R> = rot_s.in_rotated_base();
    assert_eq!(rot_r.to_rows(), rot_s.to_rows());

    // The general tensors behind them.
    let x_sr: Tensor<S, R> = e_sr.to_tensor();
    let x_ss: Tensor<S, S> = rot_s.to_tensor();
    assert_eq!(x_sr.to_rows(), x_ss.to_rows());
}
