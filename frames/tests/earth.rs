//! The Earth's rotation: the Earth rotation angle against SOFA's test value,
//! E^eci_ecef, and the angular velocity ω̄_{ecef,eci}^ecef consistent with
//! the derivative of E^eci_ecef (3.10) and with the transport theorem (3.12).

use core::f64::consts::TAU;

use hassenpflug::kinematics::{AngularVelocity, TimeStep, Velocity};
use hassenpflug::{Column, Tensor, Transform};
use hassenpflug_frames::earth::{
    self, wgs84, DaysSinceJ2000, Ecef, Eci, JulianDate, TimeError, EARTH_ROTATION,
};

/// The checked day count `days` since J2000.0, for times known good.
fn at(days: f64) -> DaysSinceJ2000 {
    DaysSinceJ2000::try_new(days).expect("within 10⁶ days of J2000")
}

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
    let theta = earth::rotation_angle(at(2_400_000.5 + 54_388.0 - 2_451_545.0));
    assert!((theta - 0.402_283_724_002_815_8).abs() < 1e-12, "{theta}");
    // At J2000.0 (UT1), θ = 2π · 0.7790572732640.
    assert!((earth::rotation_angle(at(0.0)) - TAU * 0.779_057_273_264_0).abs() < 1e-15);
    // It stays in [0, 2π), before J2000 as well.
    for days in [-36_525.5, -1.25, -1e-9, 0.0, 0.5, 9_500.75, 73_050.0] {
        let theta = earth::rotation_angle(at(days));
        assert!((0.0..TAU).contains(&theta), "{days}: {theta}");
    }
}

#[test]
fn rotation_angle_turns_at_the_earth_rate() {
    // One UT1 day turns the Earth 1.00273781191135448 times.
    let d0 = 9_000.0;
    let dt = 1.0 / 86_400.0; // a second
    let mut step = earth::rotation_angle(at(d0 + dt)) - earth::rotation_angle(at(d0));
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
    let mut advance = rotation_angle(at(t1)) - rotation_angle(at(t0));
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

/// SOFA's t_era00 case, JD(UT1) = 2400000.5 + 54388.0, through both typed
/// routes: the two-part Julian date and the checked day count.
#[test]
fn rotation_angle_matches_sofa_through_the_typed_times() {
    let sofa = 0.402_283_724_002_815_8;
    let jd = JulianDate::try_from_parts(2_400_000.5, 54_388.0).unwrap();
    assert_eq!(jd.parts(), (2_400_000.5, 54_388.0));
    assert_eq!(jd.to_f64(), 2_454_388.5);
    let t = jd.to_days_since_j2000();
    assert_eq!(t.days(), 2_843.5);
    assert_eq!(DaysSinceJ2000::from(jd), t);
    let direct = DaysSinceJ2000::try_new(2_843.5).unwrap();
    assert_eq!(direct, t);
    for t in [t, direct] {
        let theta = earth::rotation_angle(t);
        // SOFA checks it to 1e-12; the f64 evaluation is within 2 ε·2π.
        assert!((theta - sofa).abs() <= 2.0 * f64::EPSILON * TAU, "{theta}");
    }
    // The same through the MJD and through JulianDate::try_new.
    for jd in [
        JulianDate::try_from_modified(54_388.0).unwrap(),
        JulianDate::try_new(2_454_388.5).unwrap(),
    ] {
        assert_eq!(jd.to_days_since_j2000(), direct);
    }
}

/// A Julian date where the day count is expected is refused with the
/// amounts, and the message points to JulianDate.
#[test]
fn a_julian_date_is_not_a_day_count() {
    for jd in [2_451_545.0, 2_460_000.5, 2_454_388.5] {
        let e = DaysSinceJ2000::try_new(jd).unwrap_err();
        assert_eq!(
            e,
            TimeError::OutOfRange {
                days: jd,
                limit: 1.0e6
            }
        );
        let message = e.to_string();
        assert!(message.contains("JulianDate"), "{message}");
        assert!(message.contains("Julian date"), "{message}");
        assert!(message.contains(&jd.to_string()), "{message}");
        assert!(message.contains("1000000"), "{message}");
    }
    // Out of range but not like a Julian date: no hint.
    for days in [-2_460_000.5, 1.0e7, 1.0e12, -1.000_000_1e6] {
        let e = DaysSinceJ2000::try_new(days).unwrap_err();
        assert_eq!(e, TimeError::OutOfRange { days, limit: 1.0e6 });
        assert!(!e.to_string().contains("JulianDate"), "{e}");
    }
    // The limit itself is in, the next f64 out, either side.
    let limit = 1.0e6_f64;
    assert_eq!(DaysSinceJ2000::try_new(limit).unwrap().days(), limit);
    assert_eq!(DaysSinceJ2000::try_new(-limit).unwrap().days(), -limit);
    let beyond = f64::from_bits(limit.to_bits() + 1);
    assert!(matches!(
        DaysSinceJ2000::try_new(beyond),
        Err(TimeError::OutOfRange { .. })
    ));
    assert!(matches!(
        DaysSinceJ2000::try_new(-beyond),
        Err(TimeError::OutOfRange { .. })
    ));
    // And for Julian dates: 2 451 545 ± 10⁶ are in, just beyond is out,
    // with days = JD − 2 451 545.
    assert!(JulianDate::try_new(1_451_545.0).is_ok());
    assert!(JulianDate::try_new(3_451_545.0).is_ok());
    let late = f64::from_bits(3_451_545.0_f64.to_bits() + 1);
    assert_eq!(
        JulianDate::try_new(late),
        Err(TimeError::OutOfRange {
            days: late - 2_451_545.0,
            limit: 1.0e6
        })
    );
    // An MJD where a Julian date is expected.
    assert_eq!(
        JulianDate::try_new(60_000.5),
        Err(TimeError::OutOfRange {
            days: 60_000.5 - 2_451_545.0,
            limit: 1.0e6
        })
    );
    assert!(matches!(
        JulianDate::try_from_modified(2_460_000.5),
        Err(TimeError::OutOfRange { .. })
    ));
    assert!(matches!(
        JulianDate::try_from_parts(2_460_000.5, 2_460_000.5),
        Err(TimeError::OutOfRange { .. })
    ));
}

#[test]
fn non_finite_times_are_refused() {
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let same = |e: TimeError| match e {
            TimeError::NotFinite { value } => value.to_bits() == x.to_bits(),
            _ => false,
        };
        assert!(same(DaysSinceJ2000::try_new(x).unwrap_err()));
        assert!(same(JulianDate::try_new(x).unwrap_err()));
        assert!(same(JulianDate::try_from_modified(x).unwrap_err()));
        assert!(same(JulianDate::try_from_parts(x, 0.5).unwrap_err()));
        assert!(same(
            JulianDate::try_from_parts(2_451_545.0, x).unwrap_err()
        ));
        let message = DaysSinceJ2000::try_new(x).unwrap_err().to_string();
        assert!(message.contains(&x.to_string()), "{message}");
    }
    // Infinities that would cancel in the sum are refused too.
    assert!(matches!(
        JulianDate::try_from_parts(f64::INFINITY, f64::NEG_INFINITY),
        Err(TimeError::NotFinite { .. })
    ));
}

#[test]
fn the_modified_julian_date_of_j2000_is_j2000() {
    let jd = JulianDate::try_from_modified(51_544.5).unwrap();
    assert_eq!(jd.parts(), (2_400_000.5, 51_544.5));
    assert_eq!(jd.to_f64(), 2_451_545.0);
    let t = jd.to_days_since_j2000();
    assert_eq!(t.days().to_bits(), 0.0_f64.to_bits());
    assert_eq!(t, JulianDate::J2000.to_days_since_j2000());
    assert_eq!(JulianDate::J2000.parts(), (2_451_545.0, 0.0));
    assert_eq!(
        earth::rotation_angle(t),
        earth::rotation_angle(JulianDate::J2000.into())
    );
}

/// The exact value of a sum of `f64`s, in units of 2⁻⁵⁶ days (every part
/// here is a multiple of that, and the sum fits in an i128).
fn exact_units(parts: &[f64]) -> i128 {
    let scale = 2.0_f64.powi(56);
    parts
        .iter()
        .map(|&x| {
            let scaled = x * scale; // exact: a power of two
            assert_eq!(scaled.fract(), 0.0, "{x} is not a multiple of 2⁻⁵⁶");
            scaled as i128
        })
        .sum()
}

/// Two parts keep the day count exact: (2 460 000.5, 0.123456789) gives
/// the exact D_U = 8455.5 + 0.123456789 correctly rounded (0 ulp), where
/// the Julian date as one f64 loses 1.806 × 10⁻¹⁰ days, 99 ulp of the
/// day count (15.6 µs, 1.1 × 10⁻⁹ rad of Earth rotation angle).
#[test]
fn two_parts_keep_the_day_count_exact() {
    let (day, fraction) = (2_460_000.5, 0.123_456_789);
    let two_part = JulianDate::try_from_parts(day, fraction)
        .unwrap()
        .to_days_since_j2000()
        .days();
    // The correctly rounded exact value: 8455.5 is exact, one rounding.
    assert_eq!(two_part.to_bits(), (8_455.5_f64 + 0.123_456_789).to_bits());
    // Checked independently in integers: exact D_U = day − 2451545 + fraction.
    let exact = exact_units(&[day, -2_451_545.0, fraction]);
    let ulp_units = 1_i128 << 17; // ulp(8455.6) = 2⁻³⁹ days = 2¹⁷ units
    let err = exact_units(&[two_part]) - exact;
    assert!(2 * err.abs() <= ulp_units, "{err} units of 2⁻⁵⁶ days");
    // The nearest f64: no neighbour is closer.
    for neighbour in [
        f64::from_bits(two_part.to_bits() - 1),
        f64::from_bits(two_part.to_bits() + 1),
    ] {
        assert!((exact_units(&[neighbour]) - exact).abs() > err.abs());
    }

    // One f64 Julian date first rounds to ulp(2.46e6) = 2⁻³¹ days.
    let single = JulianDate::try_new(day + fraction)
        .unwrap()
        .to_days_since_j2000()
        .days();
    let loss = exact_units(&[single]) - exact;
    let loss_days = loss as f64 / 2.0_f64.powi(56);
    let loss_ulps = (single - two_part) / (2.0_f64.powi(-39));
    // Measured: 1.806e-10 days, 99 ulp of the day count.
    assert_eq!(loss_ulps, 99.0, "{loss_ulps}");
    assert_eq!(loss_days, 1.806_364_086_087_697_3e-10, "{loss_days:e} days");
    // Bounded by half an ulp of the Julian date, 2⁻³² days.
    assert!(loss_days.abs() <= 2.0_f64.powi(-32));
}
