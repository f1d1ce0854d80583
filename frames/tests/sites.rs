//! Sites with their origins: a site's local level as a pose in ECEF,
//! positions seen from it, and azimuth, elevation and range.
//!
//! - Round trips ECEF → NED/ENU → ECEF and NED/ENU → ECEF → NED/ENU within
//!   1 nm, at random sites and at the poles, on the equator and on the
//!   antimeridian, for points up to 100 km away and 1000 km up.
//! - Azimuth, elevation and range → ENU → back within 4 ε in each angle
//!   (relative to max(|angle|, 1)) and 4 ε in range, the zenith and the
//!   horizon included; ECEF → az/el/range → ECEF within 1 nm.
//! - Against independent constructions: closed-form cases where the
//!   answer is exact, the ellipsoid's normal from its gradient, and the
//!   site's pose against `Geodetic::to_ecef` of the site and of the
//!   points straight above it.

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};

use hassenpflug::{Column, Point};
use hassenpflug_frames::earth::wgs84::{SEMI_MAJOR_AXIS as A, SEMI_MINOR_AXIS as B};
use hassenpflug_frames::{
    AzElRange, AzElRangeError, Ecef, Enu, FixedSite, Geodetic, LocalLevel, Ned,
};
use hassenpflug_test_support::SplitMix64;

const EPS: f64 = f64::EPSILON;
const NM: f64 = 1e-9;

hassenpflug_frames::site! {
    /// A site known at run time (its coordinates change per case).
    pub Roving = "roving";
    /// A fixed site.
    pub Tower = "tower" at (52.0, 4.5, 10.0);
}

/// The special sites, then random ones: latitude, longitude (degrees),
/// height (metres).
fn sites(n: usize) -> Vec<(f64, f64, f64)> {
    let mut out = vec![
        (90.0, 0.0, 0.0),
        (-90.0, 37.0, 100.0),
        (0.0, 0.0, 0.0),
        (0.0, 180.0, 0.0),
        (0.0, -180.0, 50.0),
        (45.0, 179.999_999, 10.0),
        (-45.0, -179.999_999, 10.0),
        (89.999_999, -120.0, 3000.0),
    ];
    let mut rng = SplitMix64::new(0x5173_5eed);
    while out.len() < n {
        out.push((
            rng.uniform(-90.0, 90.0),
            rng.uniform(-180.0, 180.0),
            rng.uniform(-100.0, 9000.0),
        ));
    }
    out
}

fn level(lat: f64, lon: f64, h: f64) -> LocalLevel<Roving> {
    LocalLevel::assume_at(Geodetic::try_from_degrees(lat, lon, h).unwrap())
}

/// A local offset: up to 100 km across, from 1 km down to 1000 km up
/// (NED), with a few at the extremes of direction. Every point stays
/// within 2²³ m (8388 km) of the Earth's centre, where half a unit in the
/// last place of an ECEF element is 0.47 nm: beyond, it is 0.93 nm, and
/// three of them are more than 1 nm.
fn offsets(rng: &mut SplitMix64, n: usize) -> Vec<[f64; 3]> {
    let mut out = vec![
        [0.0, 0.0, 0.0],
        [0.0, 0.0, -1000.0],
        [0.0, 0.0, -1.0e6],
        [1.0e5, 0.0, 0.0],
        [0.0, -1.0e5, 0.0],
        [1e-9, 1e-9, 1e-9],
    ];
    while out.len() < n {
        let scale = 10f64.powf(rng.uniform(-3.0, 5.0));
        out.push([
            rng.uniform(-1.0, 1.0) * scale,
            rng.uniform(-1.0, 1.0) * scale,
            rng.uniform(-1.0, 0.01) * scale.min(1.0e6),
        ]);
    }
    out
}

#[test]
fn local_positions_round_trip_within_a_nanometre() {
    let mut rng = SplitMix64::new(0x00c0_ffee);
    let (mut worst_ecef, mut worst_local, mut worst_pose) = (0.0f64, 0.0f64, 0.0f64);
    for (lat, lon, h) in sites(200) {
        let site = level(lat, lon, h);
        for d in offsets(&mut rng, 50) {
            // NED → ECEF → NED, and the same through ENU.
            let ned = Point::<Ned<Roving>>::from_array(d);
            let p = site.ecef_of_ned(ned);
            let back = site.ned_of(p);
            worst_local = worst_local.max((back - ned).norm());
            let enu = Point::<Enu<Roving>>::new(d[1], d[0], -d[2]);
            let back = site.enu_of(site.ecef_of_enu(enu));
            worst_local = worst_local.max((back - enu).norm());
            // The pose says the same as the methods: to the last bit one
            // way; the other way the inverse pose subtracts Eᵀō after the
            // product, where `to_ned` subtracts ō first.
            assert_eq!(site.pose_ned() * ned, p);
            assert_eq!(site.pose_enu() * enu, site.ecef_of_enu(enu));
            let by_pose = site.pose_ned().inverse() * p;
            worst_pose = worst_pose.max((by_pose - site.ned_of(p)).norm());
            // ECEF → NED → ECEF.
            let q = Point::<Ecef>::from_array(p.to_array());
            let again = site.ecef_of_ned(site.ned_of(q));
            worst_ecef = worst_ecef.max((again - q).norm());
        }
    }
    println!(
        "local positions: ECEF → NED → ECEF {:.3} nm, NED → ECEF → NED {:.3} nm, inverse pose against to_ned {:.3} nm",
        worst_ecef / NM,
        worst_local / NM,
        worst_pose / NM
    );
    assert!(worst_ecef <= NM, "ECEF round trip {worst_ecef:e} m");
    assert!(worst_local <= NM, "local round trip {worst_local:e} m");
    // The inverse pose forms Eᵀr̄ and −Eᵀō, each 6·10⁶ m and each rounded
    // by up to γ₃ Σ|E||r̄| ≈ 2 nm, and subtracts them: up to about 4.3 nm.
    // `to_ned` subtracts first and keeps the digits (the 0.04 nm above).
    assert!(worst_pose <= 5.0 * NM, "inverse pose {worst_pose:e} m");
}

/// |a − b| relative to max(|b|, 1), in ε, for angles; a and b may differ
/// by a whole turn (an azimuth just below 2π against one just above 0).
fn angle_error(a: f64, b: f64) -> f64 {
    let d = (a - b).abs();
    let d = d.min((d - TAU).abs());
    d / b.abs().max(1.0) / EPS
}

#[test]
fn az_el_range_round_trips() {
    let mut rng = SplitMix64::new(0xa2e1);
    let (mut az_worst, mut el_worst, mut range_worst) = (0.0f64, 0.0f64, 0.0f64);
    let mut cases: Vec<(f64, f64, f64)> = vec![
        (0.0, FRAC_PI_2, 1000.0),   // the zenith
        (1.0, -FRAC_PI_2, 1000.0),  // the nadir (azimuth lost: checked below)
        (0.3, 0.0, 5.0e4),          // the horizon
        (TAU - 1e-15, 1e-300, 1.0), // just west of north, on the horizon
        (PI, 1e-12, 3.0e7),
        (FRAC_PI_4, FRAC_PI_4, 1e-300),
    ];
    while cases.len() < 100_000 {
        cases.push((
            rng.uniform(0.0, TAU),
            rng.uniform(-FRAC_PI_2, FRAC_PI_2),
            10f64.powf(rng.uniform(-3.0, 8.0)),
        ));
    }
    for (az, el, range) in cases {
        let look = AzElRange::<Enu<Roving>>::try_new(az, el, range).unwrap();
        let back = AzElRange::try_from_point(look.to_point()).unwrap();
        let back_ned = AzElRange::<Ned<Roving>>::try_from_point(
            AzElRange::<Ned<Roving>>::from(look).to_point(),
        )
        .unwrap();
        assert_eq!(back, AzElRange::from(back_ned), "ENU and NED give the same");
        range_worst = range_worst.max((back.range() - range).abs() / range / EPS);
        el_worst = el_worst.max(angle_error(back.elevation(), el));
        // cos ε of the f64 nearest ±π/2 is 6·10⁻¹⁷, not 0: the azimuth
        // survives even there.
        az_worst = az_worst.max(angle_error(back.azimuth(), az));
    }
    println!("az/el/range → ENU → back: azimuth {az_worst:.2} ε, elevation {el_worst:.2} ε, range {range_worst:.2} ε");
    assert!(az_worst <= 4.0, "azimuth {az_worst} ε");
    assert!(el_worst <= 4.0, "elevation {el_worst} ε");
    assert!(range_worst <= 4.0, "range {range_worst} ε");
}

/// The round trip at every scale: where `to_enu` gives subnormal
/// elements, each keeps an absolute rounding of up to 2⁻¹⁰⁷⁴ m, which
/// costs the azimuth up to that over ρ cos β and the elevation up to that
/// over ρ; the bound the docs state, 4 ε + 4 · 2⁻¹⁰⁷⁴/(ρ cos β) and
/// 4 ε + 4 · 2⁻¹⁰⁷⁴/ρ, holds from the smallest ranges to the largest, and
/// the first term alone does not (issue 29's case, ρ = 10⁻³¹⁵ m).
#[test]
fn az_el_range_round_trips_at_every_scale() {
    let tiny = f64::from_bits(1);
    let mut rng = SplitMix64::new(0x29a2);
    let mut beyond_4_eps = 0;
    let mut cases = vec![(1.0, 0.5, 1e-315)];
    while cases.len() < 100_000 {
        cases.push((
            rng.uniform(0.0, TAU),
            rng.uniform(-1.5, 1.5),
            10f64.powf(rng.uniform(-323.0, 308.2)),
        ));
    }
    for (az, el, range) in cases {
        let look = AzElRange::<Enu<Roving>>::try_new(az, el, range).unwrap();
        let back = AzElRange::try_from_point(look.to_point()).unwrap();
        let horizontal = range * el.cos();
        let d_az = (back.azimuth() - az).abs();
        let d_az = d_az.min((d_az - TAU).abs());
        let az_bound = 4.0 * EPS * az.max(1.0) + 4.0 * tiny / horizontal;
        let el_bound = 4.0 * EPS + 4.0 * tiny / range;
        assert!(
            d_az <= az_bound,
            "{az} {el} {range:e}: azimuth off by {d_az:e} > {az_bound:e}"
        );
        let d_el = (back.elevation() - el).abs();
        assert!(
            d_el <= el_bound,
            "{az} {el} {range:e}: elevation off by {d_el:e} > {el_bound:e}"
        );
        let d_range = (back.range() - range).abs();
        assert!(
            d_range <= 4.0 * EPS * range + 4.0 * tiny,
            "{az} {el} {range:e}: range off by {d_range:e}"
        );
        if d_az > 4.0 * EPS * az.max(1.0) || d_el > 4.0 * EPS {
            beyond_4_eps += 1;
        }
    }
    let look = AzElRange::<Enu<Roving>>::try_new(1.0, 0.5, 1e-315).unwrap();
    let back = AzElRange::try_from_point(look.to_point()).unwrap();
    let off = (back.azimuth() - 1.0).abs() / EPS;
    println!("ρ = 1e-315: azimuth {off:.3e} ε off; {beyond_4_eps} of 10⁵ cases beyond 4 ε");
    assert!(off > 1e6, "the subnormal term is needed: {off} ε");
    assert!(beyond_4_eps > 100);
}

#[test]
fn az_el_range_from_ecef_and_back_within_a_nanometre() {
    let mut rng = SplitMix64::new(0xec3f);
    let mut worst = 0.0f64;
    for (lat, lon, h) in sites(100) {
        let site = level(lat, lon, h);
        for d in offsets(&mut rng, 50) {
            let p = site.ecef_of_ned(Point::from_array(d));
            let look = site.try_look_at(p).unwrap();
            assert!((0.0..TAU).contains(&look.azimuth()), "{look:?}");
            assert!(
                (-FRAC_PI_2..=FRAC_PI_2).contains(&look.elevation()),
                "{look:?}"
            );
            worst = worst.max((site.point_at(look) - p).norm());
        }
    }
    println!("ECEF → az/el/range → ECEF: {:.3} nm", worst / NM);
    assert!(worst <= NM, "{worst:e} m");
}

/// At 0° N, 0° E on the ellipsoid the NED axes are exact (sin 0 = 0,
/// cos 0 = 1): north is +z, east +y, down −x, and the site is (a, 0, 0).
/// Points placed along them have exactly known azimuth, elevation and
/// range.
#[test]
fn closed_form_cases_at_the_origin_of_longitude() {
    let site = level(0.0, 0.0, 0.0);
    assert_eq!(site.origin().to_array(), [A, 0.0, 0.0]);
    let at = |x: f64, y: f64, z: f64| site.try_look_at(Point::new(A + x, y, z)).unwrap();
    let zenith = at(1000.0, 0.0, 0.0);
    assert_eq!(
        (zenith.azimuth(), zenith.elevation(), zenith.range()),
        (0.0, FRAC_PI_2, 1000.0)
    );
    let east = at(0.0, 1000.0, 0.0);
    assert_eq!(
        (east.azimuth(), east.elevation(), east.range()),
        (FRAC_PI_2, 0.0, 1000.0)
    );
    let north_east = at(0.0, 1000.0, 1000.0);
    assert_eq!(north_east.azimuth(), FRAC_PI_4);
    assert_eq!(north_east.elevation(), 0.0);
    assert_eq!(north_east.range(), 1000.0 * 2f64.sqrt());
    let south_up = at(1000.0, 0.0, -1000.0);
    assert_eq!(south_up.azimuth(), PI);
    assert_eq!(south_up.elevation(), FRAC_PI_4);
    let west = at(0.0, -3.0, 0.0);
    assert_eq!(west.azimuth(), 3.0 * FRAC_PI_2);
    // 3-4-5 below the horizon: elevation −atan(3/4), range 5.
    let below = at(-3.0, 0.0, 4.0);
    assert_eq!(below.range(), 5.0);
    assert!((below.elevation() + (0.75f64).atan()).abs() <= EPS);
    assert_eq!(below.azimuth(), 0.0);
    // And the site itself: range 0, both angles 0 by convention.
    let here = site.try_look_at(site.origin()).unwrap();
    assert_eq!(
        (here.azimuth(), here.elevation(), here.range()),
        (0.0, 0.0, 0.0)
    );
    assert_eq!(site.point_at(here), site.origin());
}

/// Azimuth and elevation against a construction that shares nothing with
/// the local level's matrix: up is the normal of x²/a² + y²/a² + z²/b² = 1
/// (its gradient), east is ē_3 × up normalised, north is up × east; then
/// ε = asin(d̂ · up), α = atan2(d̂ · east, d̂ · north).
#[test]
fn azimuth_and_elevation_against_the_ellipsoid_normal() {
    let mut rng = SplitMix64::new(0x0002_a11e);
    let (mut az_worst, mut el_worst) = (0.0f64, 0.0f64);
    for (lat, lon, _) in sites(300).into_iter().filter(|s| s.0.abs() < 89.0) {
        let site = level(lat, lon, 0.0);
        let [x, y, z] = site.origin().to_array();
        let up = Column::<Ecef>::new(x / (A * A), y / (A * A), z / (B * B));
        let up = up / up.norm();
        let east = Column::<Ecef>::new(0.0, 0.0, 1.0).cross(up);
        let east = east / east.norm();
        let north = up.cross(east);
        for _ in 0..20 {
            let d = Column::<Ecef>::new(
                rng.uniform(-1e5, 1e5),
                rng.uniform(-1e5, 1e5),
                rng.uniform(-1e5, 1e5),
            );
            let p = site.origin() + d;
            let look = site.try_look_at(p).unwrap();
            let unit = (p - site.origin()) / (p - site.origin()).norm();
            let el = unit.dot(up).asin();
            let az = unit.dot(east).atan2(unit.dot(north)).rem_euclid(TAU);
            // asin is ill-conditioned near ±π/2; the draws stay far from it.
            el_worst = el_worst.max((look.elevation() - el).abs() / EPS);
            az_worst = az_worst.max(angle_error(look.azimuth(), az));
        }
    }
    println!("against the normal: azimuth {az_worst:.2} ε, elevation {el_worst:.2} ε");
    // Two constructions, each a few ε from the truth: 16 ε between them.
    assert!(
        az_worst <= 16.0 && el_worst <= 16.0,
        "{az_worst} ε, {el_worst} ε"
    );
}

/// The site's pose takes the NED origin to the site's own ECEF position,
/// exactly, and a point Δh straight up (−Δh along down, the ellipsoid's
/// normal) to the geodetic point at height h + Δh: within 3 nm, which is
/// `to_ecef`'s own rounding on both sides (up to about two units in the
/// last place of an element, 0.47 nm each; measured 1.86 nm).
#[test]
fn the_pose_of_a_site_against_to_ecef() {
    let mut worst = 0.0f64;
    for (lat, lon, h) in sites(300) {
        let g = Geodetic::try_from_degrees(lat, lon, h).unwrap();
        let site = LocalLevel::<Roving>::assume_at(g);
        assert_eq!(site.pose_ned() * Point::origin(), g.to_ecef());
        assert_eq!(site.pose_enu() * Point::origin(), g.to_ecef());
        assert_eq!(site.origin(), g.to_ecef());
        for dh in [1.0, 1000.0, 1.0e5] {
            let above = Geodetic::try_new(g.latitude(), g.longitude(), h + dh)
                .unwrap()
                .to_ecef();
            let by_pose = site.pose_ned() * Point::new(0.0, 0.0, -dh);
            let by_enu = site.ecef_of_enu(Point::new(0.0, 0.0, dh));
            worst = worst
                .max((by_pose - above).norm())
                .max((by_enu - above).norm());
        }
    }
    println!("the pose straight up against to_ecef: {:.3} nm", worst / NM);
    assert!(worst <= 3.0 * NM, "{worst:e} m");
}

#[test]
fn a_fixed_site_is_its_constants() {
    assert_eq!(
        Tower::POSITION,
        Geodetic::try_from_degrees(52.0, 4.5, 10.0).unwrap()
    );
    let tower = LocalLevel::<Tower>::fixed();
    assert_eq!(tower.geodetic(), Tower::POSITION);
    assert_eq!(tower.origin(), Tower::POSITION.to_ecef());
    // The same axes as a run-time site bound to the same coordinates.
    assert_eq!(
        tower.ecef_from_ned().to_rows(),
        LocalLevel::<Roving>::assume_at(Tower::POSITION)
            .ecef_from_ned()
            .to_rows()
    );
    let text = format!("{tower:?}");
    assert!(text.contains("tower"), "{text}");
}

#[test]
fn bad_input_is_refused_with_the_amounts() {
    use AzElRangeError::*;
    let nan = f64::NAN;
    assert!(
        matches!(AzElRange::<Enu<Roving>>::try_new(nan, 0.0, 1.0), Err(Azimuth(x)) if x.is_nan())
    );
    assert_eq!(
        AzElRange::<Enu<Roving>>::try_new(f64::INFINITY, 0.0, 1.0),
        Err(Azimuth(f64::INFINITY))
    );
    assert_eq!(
        AzElRange::<Enu<Roving>>::try_new(0.0, 1.6, 1.0),
        Err(Elevation(1.6))
    );
    assert!(
        matches!(AzElRange::<Enu<Roving>>::try_new(0.0, nan, 1.0), Err(Elevation(x)) if x.is_nan())
    );
    assert_eq!(
        AzElRange::<Enu<Roving>>::try_new(0.0, 0.0, -1.0),
        Err(Range(-1.0))
    );
    assert_eq!(
        AzElRange::<Enu<Roving>>::try_new(0.0, 0.0, f64::INFINITY),
        Err(Range(f64::INFINITY))
    );
    assert!(AzElRange::<Enu<Roving>>::try_new(0.0, FRAC_PI_2, 0.0).is_ok());
    assert!(AzElRange::<Enu<Roving>>::try_new(-7.0, -FRAC_PI_2, -0.0).is_ok());
    assert!(AzElRange::<Enu<Roving>>::try_from_degrees(45.0, 90.0, 1.0).is_ok());
    assert_eq!(
        AzElRange::<Enu<Roving>>::try_from_degrees(45.0, 90.0, 1.0)
            .unwrap()
            .elevation(),
        FRAC_PI_2
    );
    // A local position with NaN, named by its own index, NED or ENU.
    assert_eq!(
        AzElRange::try_from_point(Point::<Enu<Roving>>::new(0.0, nan, 0.0)),
        Err(NotFinite { index: 1 })
    );
    assert_eq!(
        AzElRange::try_from_point(Point::<Ned<Roving>>::new(0.0, nan, 0.0)),
        Err(NotFinite { index: 1 })
    );
    assert_eq!(
        AzElRange::try_from_point(Point::<Ned<Roving>>::new(nan, 0.0, 0.0)),
        Err(NotFinite { index: 0 })
    );
    // A distance that overflows.
    let far = Point::<Enu<Roving>>::new(f64::MAX, f64::MAX, 0.0);
    assert_eq!(AzElRange::try_from_point(far), Err(Range(f64::INFINITY)));
    // Through a site: an ECEF NaN.
    let site = level(10.0, 20.0, 0.0);
    assert!(matches!(
        site.try_look_at(Point::new(nan, 0.0, 0.0)),
        Err(NotFinite { .. })
    ));
    // Messages carry the amounts; the error is an Error.
    assert!(Elevation(1.6).to_string().contains("1.6"));
    assert!(Range(-1.0).to_string().contains("-1"));
    let boxed: Box<dyn std::error::Error> = Box::new(Azimuth(nan));
    assert!(boxed.to_string().contains("azimuth"));
}

#[test]
fn az_el_range_prints_in_degrees_with_its_site() {
    let look = AzElRange::<Enu<Tower>>::try_from_degrees(45.0, 10.0, 1200.0).unwrap();
    assert_eq!(
        format!("{look:.1}"),
        "az 45.0°, el 10.0°, range 1200.0 m in enu(tower)"
    );
}
