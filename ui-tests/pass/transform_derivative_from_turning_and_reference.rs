// Ė^s_r = ω̃^s_s·E^s_r (3.9) = E^s_r·ω̃^r_r (3.10), and (3.13) gives ω̄^r and ω̄^s back.
use hassenpflug::kinematics::{AngularVelocity, TensorRate, Order1};
use hassenpflug::{Column, Rotation, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let e_sr = Transform::<S, R>::from_rotation(
        Rotation::try_from_axis_angle(Column::new(1.0, 2.0, 2.0) / 3.0, 0.8).expect("a unit axis"),
    );
    let w_r = AngularVelocity::<R, R, S>::new(0.3, -0.2, 0.9); // ω̄^r
    let w_s: AngularVelocity<S, R, S> = e_sr * w_r; // ω̄^s = E^s_r·ω̄^r

    let from_reference: TensorRate<S, R, Order1> = e_sr.derivative_from_reference(w_s); // (3.9)
    let from_turning: TensorRate<S, R, Order1> = e_sr.derivative_from_turning(w_r); // (3.10)
    let a = from_reference.to_rows();
    let b = from_turning.to_rows();
    for i in 0..3 {
        for j in 0..3 {
            assert!((a[i][j] - b[i][j]).abs() < 1e-15);
        }
    }

    // (3.13): ω̃^r_r = E^r_s·Ė^s_r and ω̃^s_s = Ė^s_r·E^r_s
    let w_r_back: AngularVelocity<R, R, S> = e_sr.angular_velocity_in_turning(from_turning);
    let w_s_back: AngularVelocity<S, R, S> = e_sr.angular_velocity_in_reference(from_turning);
    assert!((w_r_back.to_column() - w_r.to_column()).norm() < 1e-15);
    assert!((w_s_back.to_column() - w_s.to_column()).norm() < 1e-15);
}
