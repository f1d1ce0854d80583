//! Geodetic ↔ ECEF: round trips over a dense grid (the poles, the equator,
//! the antimeridian, −10 km to 10⁷ m), the awkward points (the centre, the
//! polar axis, inside the evolute, far away), and bad input.
//!
//! The accuracy of each direction against an independent reference is in
//! `geodetic_reference.rs`; a round trip adds the rounding of `to_ecef`
//! (a few units in the last place of |x̄|, up to ~4 nm at 10⁷ m) to that of
//! `from_ecef`, so the round-trip bounds here are stated in units of
//! ε · |x̄|. The worst errors are printed (`-- --nocapture`).

use core::f64::consts::{FRAC_PI_2, PI};

use hassenpflug::Point;
use hassenpflug_frames::earth::wgs84::{SEMI_MAJOR_AXIS as A, SEMI_MINOR_AXIS as B};
use hassenpflug_frames::{Ecef, Geodetic, GeodeticError};

fn ecef(x: f64, y: f64, z: f64) -> Point<Ecef> {
    Point::new(x, y, z)
}

/// Latitudes in degrees: every degree, and ever closer to the poles and the
/// equator.
fn latitudes() -> Vec<f64> {
    let mut out: Vec<f64> = (-90..=90).map(f64::from).collect();
    for k in 1..=10 {
        let d = 10f64.powi(-k);
        out.extend([90.0 - d, -90.0 + d, d, -d]);
    }
    out
}

/// Longitudes in degrees: every 5°, and either side of the antimeridian
/// and of the reference meridian.
fn longitudes() -> Vec<f64> {
    let mut out: Vec<f64> = (-36..=36).map(|k| f64::from(k) * 5.0).collect();
    out.extend([
        180.0 - 1e-9,
        -180.0 + 1e-9,
        1e-9,
        -1e-9,
        179.999_999,
        -179.999_999,
    ]);
    out
}

const HEIGHTS: [f64; 15] = [
    -10_000.0, -1_000.0, -1.0, -1e-6, 0.0, 1e-6, 1.0, 100.0, 1_000.0, 10_000.0, 1e5, 1e6, 3e6,
    8.4e6, 1e7,
];

#[test]
fn round_trips_over_a_dense_grid() {
    let (mut n, mut worst_lat, mut worst_h, mut worst_h_rel) = (0usize, 0.0f64, 0.0f64, 0.0f64);
    let (mut worst_horizontal_rel, mut worst_position, mut worst_position_rel) =
        (0.0f64, 0.0f64, 0.0f64);
    let mut worst_at = String::new();
    for lat in latitudes() {
        for lon in longitudes() {
            for h in HEIGHTS {
                let g = Geodetic::try_from_degrees(lat, lon, h).unwrap();
                let x = g.to_ecef();
                let back = Geodetic::try_from_ecef(x).unwrap();
                let x_back = back.to_ecef();
                let scale = f64::EPSILON * x.to_column().norm();
                n += 1;

                let d_lat = (back.latitude() - g.latitude()).abs();
                let d_h = (back.height() - g.height()).abs();
                // The east-west distance: λ is arbitrary at the poles, and
                // ±π name the same meridian.
                let mut d_lon = back.longitude() - g.longitude();
                if d_lon.abs() > PI {
                    d_lon -= 2.0 * PI * d_lon.signum();
                }
                let horizontal = (x.to_column().norm() * d_lat)
                    .hypot(x.to_column().norm() * g.latitude().cos() * d_lon);
                let position = (x_back - x).norm();

                worst_lat = worst_lat.max(d_lat);
                worst_h = worst_h.max(d_h);
                worst_h_rel = worst_h_rel.max(d_h / scale);
                worst_horizontal_rel = worst_horizontal_rel.max(horizontal / scale);
                if position > worst_position {
                    worst_position = position;
                    worst_at = format!("{lat}°, {lon}°, {h} m");
                }
                worst_position_rel = worst_position_rel.max(position / scale);
            }
        }
    }
    eprintln!("geodetic → ECEF → geodetic → ECEF over {n} points:");
    eprintln!("  latitude  {worst_lat:.3e} rad");
    eprintln!(
        "  height    {:.3} nm = {worst_h_rel:.2} ε·|x̄|",
        worst_h * 1e9
    );
    eprintln!("  horizontal {worst_horizontal_rel:.2} ε·|x̄|");
    eprintln!(
        "  ECEF position {:.3} nm = {worst_position_rel:.2} ε·|x̄| (at {worst_at})",
        worst_position * 1e9
    );
    assert!(n > 100_000);
    assert!(worst_lat <= 1e-14, "latitude {worst_lat:e} rad");
    // to_ecef rounds each element to within ~1 ε·|x̄| (measured 0.8 against
    // mpmath), from_ecef is correctly rounded in h and within an ulp in φ.
    assert!(worst_h_rel <= 4.0, "height {worst_h_rel} ε·|x̄|");
    assert!(
        worst_horizontal_rel <= 4.0,
        "horizontal {worst_horizontal_rel} ε·|x̄|"
    );
    assert!(
        worst_position_rel <= 6.0,
        "position {worst_position_rel} ε·|x̄|"
    );
}

#[test]
fn the_centre_of_the_earth_is_below_the_poles() {
    let g = Geodetic::try_from_ecef(ecef(0.0, 0.0, 0.0)).unwrap();
    assert_eq!(g.latitude(), FRAC_PI_2);
    assert_eq!(g.longitude(), 0.0);
    assert!((g.height() + B).abs() < 1e-9, "h = {}", g.height());
}

#[test]
fn the_polar_axis_gives_the_poles() {
    for z in [1e-300, 1.0, 1e3, B - 1e4, B, B + 1.0, B + 1e7, 1e15] {
        for sign in [1.0, -1.0] {
            let g = Geodetic::try_from_ecef(ecef(0.0, 0.0, sign * z)).unwrap();
            let at = format!("z = {}", sign * z);
            assert!(g.latitude().is_finite() && g.height().is_finite(), "{at}");
            assert_eq!(g.longitude(), 0.0, "{at}");
            if z > 50_000.0 {
                // Outside the evolute: the pole, at height |z| − b.
                assert_eq!(g.latitude(), sign * FRAC_PI_2, "{at}");
                assert!(
                    (g.height() - (z - B)).abs() <= 1e-9_f64.max(z * 2e-16),
                    "{at}"
                );
            }
        }
    }
    // Near the axis, a nanometre off it.
    let g = Geodetic::try_from_ecef(ecef(1e-9, -1e-9, B + 100.0)).unwrap();
    assert!((g.latitude() - FRAC_PI_2).abs() < 1e-15);
    assert!((g.height() - 100.0).abs() < 1e-9);
}

#[test]
fn points_near_the_centre_have_a_finite_nearest_normal() {
    // Inside the evolute of the meridian ellipse (|ρ| < a e² ≈ 42.7 km in
    // the equatorial plane) several normals pass through a point; the one
    // to the nearest surface point is returned, and it converts back.
    for (x, y, z) in [
        (1.0, 0.0, 0.0),
        (-30_000.0, 10_000.0, 0.0),
        (0.0, 42_000.0, -0.0),
        (40_000.0, 0.0, 1.0),
        (1e-300, 0.0, -1e-300),
        (5e-324, 5e-324, 5e-324),
        (20_000.0, 20_000.0, -20_000.0),
        (42_697.0, 0.0, 0.0),
        (50_000.0, 0.0, 10.0),
    ] {
        let p = ecef(x, y, z);
        let g = Geodetic::try_from_ecef(p).unwrap();
        let at = format!("({x}, {y}, {z}) → {g}");
        assert!(g.latitude().is_finite() && g.height().is_finite(), "{at}");
        // The nearest point of the ellipsoid is at least b − |p| and at most
        // b + |p| away, and the geodetic point converts back to p.
        assert!(
            -g.height() <= B + p.to_column().norm()
                && -g.height() >= B - p.to_column().norm() - 1e-6,
            "{at}"
        );
        let back = g.to_ecef();
        assert!((back - p).norm() < 1e-8, "{at}: back {back}");
    }
}

#[test]
fn far_points_have_the_geocentric_latitude() {
    for d in [1e12, 1e20, 1e23, 1e100, 1e300, f64::MAX / 2.0] {
        for (c, s) in [(1.0, 0.0), (0.6, 0.8), (0.0, -1.0)] {
            let g = Geodetic::try_from_ecef(ecef(d * c, 0.0, d * s)).unwrap();
            let geocentric = f64::atan2(s, c);
            let at = format!("d = {d:e}, latitude {geocentric}: {g}");
            // The geodetic latitude is the geocentric one up to ~a e²/d.
            assert!(
                (g.latitude() - geocentric).abs() <= 4.3e4 / d + 1e-16,
                "{at}"
            );
            assert!((g.height() - d).abs() <= A + d * 1e-15, "{at}");
        }
    }
    // Every element at the largest finite value: the height overflows.
    let m = f64::MAX;
    assert_eq!(
        Geodetic::try_from_ecef(ecef(m, m, m)),
        Err(GeodeticError::Height(f64::INFINITY))
    );
}

#[test]
fn the_antimeridian_from_both_sides() {
    let east = Geodetic::try_from_degrees(10.0, 180.0, 0.0)
        .unwrap()
        .to_ecef();
    let west = Geodetic::try_from_degrees(10.0, -180.0, 0.0)
        .unwrap()
        .to_ecef();
    let ge = Geodetic::try_from_ecef(east).unwrap();
    let gw = Geodetic::try_from_ecef(west).unwrap();
    assert_eq!(ge.longitude(), PI);
    assert_eq!(gw.longitude(), -PI);
    assert_eq!(ge.latitude(), gw.latitude());
    // Exactly on it: y = 0, x < 0.
    let g = Geodetic::try_from_ecef(ecef(-A, 0.0, 0.0)).unwrap();
    assert_eq!((g.latitude(), g.longitude(), g.height()), (0.0, PI, 0.0));
}

#[test]
fn exact_values_on_the_axes() {
    // On the equator and at the poles the answer is known exactly.
    let cases = [
        (ecef(A, 0.0, 0.0), (0.0, 0.0, 0.0)),
        (ecef(0.0, A + 1e7, 0.0), (0.0, FRAC_PI_2, 1e7)),
        (ecef(0.0, -(A - 1e4), 0.0), (0.0, -FRAC_PI_2, -1e4)),
        (ecef(0.0, 0.0, B), (FRAC_PI_2, 0.0, 0.0)),
        (ecef(0.0, 0.0, -B), (-FRAC_PI_2, 0.0, 0.0)),
    ];
    for (p, (lat, lon, h)) in cases {
        let g = Geodetic::try_from_ecef(p).unwrap();
        assert_eq!(g.latitude(), lat, "{p}");
        assert_eq!(g.longitude(), lon, "{p}");
        assert!((g.height() - h).abs() < 1e-9, "{p}: {}", g.height());
    }
}

#[test]
fn bad_input_is_an_error() {
    assert!(
        matches!(Geodetic::try_new(f64::NAN, 0.0, 0.0), Err(GeodeticError::Latitude(x)) if x.is_nan())
    );
    let above = f64::from_bits(FRAC_PI_2.to_bits() + 1);
    assert_eq!(
        Geodetic::try_new(above, 0.0, 0.0),
        Err(GeodeticError::Latitude(above))
    );
    assert_eq!(
        Geodetic::try_new(-above, 0.0, 0.0),
        Err(GeodeticError::Latitude(-above))
    );
    assert!(Geodetic::try_new(FRAC_PI_2, 0.0, 0.0).is_ok());
    assert!(Geodetic::try_new(-FRAC_PI_2, 0.0, 0.0).is_ok());
    assert_eq!(
        Geodetic::try_new(0.0, f64::INFINITY, 0.0),
        Err(GeodeticError::Longitude(f64::INFINITY))
    );
    assert!(matches!(
        Geodetic::try_new(0.0, f64::NAN, 0.0),
        Err(GeodeticError::Longitude(_))
    ));
    assert_eq!(
        Geodetic::try_new(0.0, 0.0, f64::NEG_INFINITY),
        Err(GeodeticError::Height(f64::NEG_INFINITY))
    );
    assert!(matches!(
        Geodetic::try_new(0.0, 0.0, f64::NAN),
        Err(GeodeticError::Height(_))
    ));
    assert!(Geodetic::try_from_degrees(90.0, 0.0, 0.0).is_ok());
    assert!(Geodetic::try_from_degrees(-90.0, 0.0, 0.0).is_ok());
    assert!(Geodetic::try_from_degrees(90.000_001, 0.0, 0.0).is_err());
    for index in 0..3 {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut v = [1.0, 2.0, 3.0];
            v[index] = bad;
            assert_eq!(
                Geodetic::try_from_ecef(Point::from_array(v)),
                Err(GeodeticError::EcefNotFinite { index })
            );
        }
    }
    let message = Geodetic::try_new(2.0, 0.0, 0.0).unwrap_err().to_string();
    assert!(message.contains("latitude"), "{message}");
}

#[test]
fn display_prints_degrees_and_metres() {
    let g = Geodetic::try_from_degrees(45.5, -73.25, 120.0).unwrap();
    assert_eq!(
        format!("{g:.3}"),
        "φ = 45.500°, λ = -73.250°, h = 120.000 m"
    );
}
