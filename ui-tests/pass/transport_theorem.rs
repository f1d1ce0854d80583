// (3.12) end to end: ẋ^s = E^s_r·[ẋ^r + ω̃^r_r·x̄^r], checked against d/dt of x̄^s = E^s_r·x̄^r (3.11).
use hassenpflug::kinematics::{
    Acceleration, AngularAcceleration, AngularVelocity, TimeStep, Velocity,
};
use hassenpflug::{Column, Rotation, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

const RATE: f64 = 0.7; // r turns about ē_3 of s at RATE rad/s

fn e_sr(t: f64) -> Transform<S, R> {
    Transform::from_rotation(Rotation::about_e3(RATE * t))
}

// A point sliding outwards along ē_1 of r at 0.5 per second.
fn x_r(t: f64) -> Column<R> {
    Column::new(1.0 + 0.5 * t, 0.0, 0.0)
}

fn x_s(t: f64) -> Column<S> {
    e_sr(t) * x_r(t)
}

fn main() {
    let t = 0.4;
    let h = 1e-4;
    let w_r = AngularVelocity::<R, R, S>::new(0.0, 0.0, RATE);
    let apparent = Velocity::<R, R>::new(0.5, 0.0, 0.0); // ẋ^r

    // (3.12): the bracket is the velocity taken in s, expressed in r.
    let taken_in_s: Velocity<R, S> = apparent.transport(x_r(t), w_r);
    let v_s: Velocity<S, S> = e_sr(t) * taken_in_s;

    // The same from the positions in s, by a central difference.
    let fd: Velocity<S, S> = (x_s(t + h) - x_s(t - h)) / TimeStep(2.0 * h);
    let err = (v_s - fd).norm();
    assert!(err < 1e-7, "velocity error {err}");

    // The acceleration version: apparent, Coriolis and centripetal terms.
    let a_r = Acceleration::<R, R>::zero();
    let wdot_r = AngularAcceleration::<R, R, S>::zero();
    let a_s: Acceleration<S, S> = e_sr(t) * a_r.transport(x_r(t), apparent, w_r, wdot_r);
    let fd2 = (x_s(t + h) - x_s(t) * 2.0 + x_s(t - h))
        .to_array()
        .map(|x| x / (h * h));
    let a = a_s.to_array();
    for i in 0..3 {
        assert!((a[i] - fd2[i]).abs() < 1e-5, "acceleration error in {i}");
    }
}
