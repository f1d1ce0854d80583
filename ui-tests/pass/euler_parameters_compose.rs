// q_sr ⊗ q_rq = q_sq, the conjugate is q_rs, and rotate takes a column in r.
use hassenpflug::{Column, EulerParameters};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

fn main() {
    let q_sr = EulerParameters::<S, R>::try_from_axis_angle(Column::e3(), 0.5).unwrap();
    let q_rq = EulerParameters::<R, Q>::identity();
    let q_sq: EulerParameters<S, Q> = q_sr * q_rq;
    let q_rs: EulerParameters<R, S> = q_sr.conjugate();
    let x_s: Column<S> = q_sq.rotate(Column::<Q>::e1());
    let back: Column<R> = q_rs.rotate(x_s);
    assert!((back - Column::e1()).norm() < 4.0 * f64::EPSILON);
}
