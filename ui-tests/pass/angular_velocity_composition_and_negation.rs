// ω_qs = ω_qr + ω_rs, ω_qr = ω_qs − ω_rs, −ω_rs = ω_sr, and E^r_s·ω̄^s = ω̄^r.
use hassenpflug::kinematics::AngularVelocity;
use hassenpflug::{Rotation, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

fn main() {
    let w_qr = AngularVelocity::<S, Q, R>::new(0.0, 0.0, 1.0); // q turns in r
    let w_rs = AngularVelocity::<S, R, S>::new(0.5, 0.0, 0.0); // r turns in s
    let w_qs: AngularVelocity<S, Q, S> = w_qr + w_rs;
    assert_eq!(w_qs.to_array(), [0.5, 0.0, 1.0]);

    let back: AngularVelocity<S, Q, R> = w_qs - w_rs;
    assert_eq!(back, w_qr);

    let w_sr: AngularVelocity<S, S, R> = -w_rs;
    assert_eq!(w_sr.to_array(), [-0.5, 0.0, 0.0]);
    // ω_rs + ω_sr = ω_rr: a base does not turn relative to itself
    let w_rr: AngularVelocity<S, R, R> = w_rs + w_sr;
    assert_eq!(w_rr, AngularVelocity::zero());

    // change of the expressed base, then composition in the new base
    let e_rs = Transform::<S, R>::from_rotation(Rotation::about_e3(1.0)).transpose();
    let w_qr_in_r: AngularVelocity<R, Q, R> = e_rs * w_qr;
    let w_rs_in_r: AngularVelocity<R, R, S> = e_rs * w_rs;
    let w_qs_in_r: AngularVelocity<R, Q, S> = w_qr_in_r + w_rs_in_r;
    let direct: AngularVelocity<R, Q, S> = e_rs * w_qs;
    assert!((w_qs_in_r.to_column() - direct.to_column()).norm() < 1e-15);
}
