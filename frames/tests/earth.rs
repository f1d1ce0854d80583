//! The Earth's rotation: the Earth rotation angle against SOFA's test value,
//! E^eci_ecef, and the angular velocity ω̄_{ecef,eci}^ecef consistent with
//! the derivative of E^eci_ecef (3.10) and with the transport theorem (3.12).

use core::f64::consts::TAU;

use hassenpflug::kinematics::{AngularVelocity, TimeStep, Velocity};
use hassenpflug::{Column, Tensor, Transform};
use hassenpflug_frames::earth::{self, wgs84, Ecef, Eci, EARTH_ROTATION};

/// max |a_ij − b_ij|.
fn max_difference<A, B>(a: Tensor<A, B>, b: Tensor<A, B>) -> f64 {
    let (a, b) = (a.to_rows(), b.to_rows());
    (0..9)
        .map(|k| (a[k / 3][k % 3] - b[k / 3][k % 3]).abs())
        .fold(0.0, f64::max)
}

#[test]
fn rotation_angle_matches_sofa() {
    // SOFA t_sofa_c.c, t_era00: iauEra00(2400000.5, 54388.0) =
    // 0.4022837240028158102 rad, checked there to 1e-12.
    let theta = earth::rotation_angle(2_400_000.5 + 54_388.0 - 2_451_545.0);
    assert!((theta - 0.402_283_724_002_815_8).abs() < 1e-12, "{theta}");
    // At J2000.0 (UT1), θ = 2π · 0.7790572732640.
    assert!((earth::rotation_angle(0.0) - TAU * 0.779_057_273_264_0).abs() < 1e-15);
    // It stays in [0, 2π), before J2000 as well.
    for days in [-36_525.5, -1.25, -1e-9, 0.0, 0.5, 9_500.75, 73_050.0] {
        let theta = earth::rotation_angle(days);
        assert!((0.0..TAU).contains(&theta), "{days}: {theta}");
    }
}

#[test]
fn rotation_angle_turns_at_the_earth_rate() {
    // One UT1 day turns the Earth 1.00273781191135448 times.
    let d0 = 9_000.0;
    let dt = 1.0 / 86_400.0; // a second
    let mut step = earth::rotation_angle(d0 + dt) - earth::rotation_angle(d0);
    if step < 0.0 {
        step += TAU;
    }
    let rate = step / 1.0;
    // 7.292115146706979e-5 rad/s; the f64 day count resolves ~1e-11 rad.
    assert!((rate - 7.292_115_146_706_979e-5).abs() < 1e-10, "{rate:e}");
    assert!((rate - wgs84::ANGULAR_VELOCITY).abs() < 2e-10, "{rate:e}");
}

#[test]
fn eci_from_ecef_turns_about_the_pole() {
    let e = earth::eci_from_ecef(0.0);
    assert_eq!(e, Transform::identity());
    let theta = 1.234;
    let e = earth::eci_from_ecef(theta);
    assert!(e.orthonormality_error() <= 2.0 * f64::EPSILON);
    // The pole is common; ECEF's ē_1 is at θ in ECI's equator.
    assert_eq!(e * Column::<Ecef>::e3(), Column::<Eci>::e3());
    let x = e * Column::<Ecef>::e1();
    assert!((x - Column::new(theta.cos(), theta.sin(), 0.0)).norm() < 1e-16);
    let round = earth::ecef_from_eci(theta) * e;
    let identity: Transform<Ecef, Ecef> = Transform::identity();
    assert!(max_difference(round.to_tensor(), identity.to_tensor()) < 1e-15);
}

#[test]
fn earth_rotation_is_the_rate_of_eci_from_ecef() {
    // Ė^eci_ecef = E^eci_ecef · ω̃^ecef_ecef (3.10), with ω of ECEF relative
    // to ECI in ECEF: the sign and the pairing of the bases.
    let w = wgs84::ANGULAR_VELOCITY;
    let t = 1_000.0;
    let h = 1.0;
    let e = |t: f64| earth::eci_from_ecef(w * t);
    let rate = e(t).derivative_from_turning(EARTH_ROTATION).to_tensor();
    let fd = (e(t + h).to_tensor() - e(t - h).to_tensor()) * (1.0 / (2.0 * h));
    assert!(max_difference(rate, fd) < 1e-13, "{rate} vs {fd}");
    // And back: (3.13) recovers ω.
    let back: AngularVelocity<Ecef, Ecef, Eci> =
        e(t).angular_velocity_in_turning(e(t).derivative_from_turning(EARTH_ROTATION));
    assert!(
        (back.to_column() - EARTH_ROTATION.to_column()).norm()
            < 4.0 * f64::EPSILON * wgs84::ANGULAR_VELOCITY
    );
}

#[test]
fn a_point_fixed_on_the_earth_moves_east_in_eci() {
    // The transport theorem against a central difference of x̄^eci(t).
    let w = wgs84::ANGULAR_VELOCITY;
    let x_ecef = Column::<Ecef>::new(4_000e3, 3_000e3, 4_000e3);
    let t = 300.0;
    let x_eci = |t: f64| earth::eci_from_ecef(w * t) * x_ecef;
    let taken_in_eci: Velocity<Ecef, Eci> =
        Velocity::<Ecef, Ecef>::zero().transport(x_ecef, EARTH_ROTATION);
    let v: Velocity<Eci, Eci> = earth::eci_from_ecef(w * t) * taken_in_eci;
    let h = 0.5;
    let fd: Velocity<Eci, Eci> = (x_eci(t + h) - x_eci(t - h)) / TimeStep(2.0 * h);
    assert!((v - fd).norm() < 1e-6, "{v} vs {fd}");
    // |v| = ω ρ, ρ the distance from the axis: 5000 km × ω = 364.6 m/s.
    assert!((v.norm() - w * 5_000e3).abs() < 1e-9);
}

/// ERA_RATE is the derivative of rotation_angle, and differs from WGS 84's
/// ω by 1.467 × 10⁻¹² rad/s (1.27 × 10⁻⁷ rad a day), as the docs say.
#[test]
fn era_rate_is_the_rate_of_the_rotation_angle() {
    use hassenpflug_frames::earth::{rotation_angle, wgs84, EARTH_ROTATION_ERA, ERA_RATE};
    // Over one UT1 day from a whole day, the angle advances by 2π·0.00273…
    // modulo whole turns: the rate times 86 400 s, less one turn.
    let (t0, t1) = (9000.0, 9001.0);
    let mut advance = rotation_angle(t1) - rotation_angle(t0);
    if advance < 0.0 {
        advance += core::f64::consts::TAU;
    }
    let per_day = ERA_RATE * 86_400.0 - core::f64::consts::TAU;
    assert!(
        (advance - per_day).abs() < 1e-11,
        "{advance} against {per_day}"
    );
    let gap = ERA_RATE - wgs84::ANGULAR_VELOCITY;
    assert!((gap - 1.467e-12).abs() < 1e-15, "{gap:e}");
    assert!((gap * 86_400.0 - 1.27e-7).abs() < 1e-9);
    assert_eq!(EARTH_ROTATION_ERA.to_array(), [0.0, 0.0, ERA_RATE]);
}
