//! `Geodetic::to_ecef` and `Geodetic::try_from_ecef` against an independent
//! reference: `tests/data/geodetic_reference.txt`, computed with mpmath at 60
//! digits by `tests/data/generate_geodetic_reference.py` (the WGS 84
//! ellipsoid with 1/f = 298.257223563 exact; the inverse by Newton's method
//! in mpmath, each solution checked by converting it forward to 10⁻⁴⁰ m).
//!
//! The points: latitudes −90°, −89.9999999°, −89.5°, −60°, −45°, −30°,
//! −10⁻⁷°, 0, and their mirror images; longitudes ±180°, ±179.9999999°,
//! −90°, 0, 45°; heights −10 km, 0, 1 m, 1 km, 100 km, 1000 km, 5000 km,
//! 8400 km, 10⁷ m (945 points); the polar axis at those heights (16); 300
//! random points. The worst errors are printed (`-- --nocapture`).
//!
//! "Position error" is the distance between the point given and the exact
//! point at the returned (φ, λ, h). It has a floor no `f64` result can go
//! below: the rounding of φ and λ to `f64` alone moves the point by up to
//! half a unit in their last place times the radius, 1.8 nm in latitude and
//! 3.6 nm in longitude (near λ = ±π) at 10⁷ m. So the test reports it beside
//! that floor, and checks the height (the position along the normal) to 0.93 nm
//! and the angles to a unit in their last place (the latitude to 1.25 on
//! `libm`).

use hassenpflug::Point;
use hassenpflug_frames::earth::wgs84::{ECCENTRICITY_SQUARED as E2, SEMI_MAJOR_AXIS as A};
use hassenpflug_frames::{Ecef, Geodetic};

const DATA: &str = include_str!("data/geodetic_reference.txt");

/// Parses a hexadecimal float as Python's `float.hex()` writes it
/// (`-0x1.921fb54442d18p+1`, `0x0.0p+0`), exactly, for normal numbers.
fn parse_hex(s: &str) -> f64 {
    let (negative, rest) = match s.strip_prefix('-') {
        Some(r) => (true, r),
        None => (false, s),
    };
    let rest = rest.strip_prefix("0x").expect("hex float");
    let (mantissa, exponent) = rest.split_once('p').expect("exponent");
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits = format!("{int}{frac}");
    let m = u64::from_str_radix(&digits, 16).expect("hex digits");
    let e: i32 = exponent.parse::<i32>().expect("exponent") - 4 * frac.len() as i32;
    let mut x = m as f64; // exact: at most 53 bits
    let (mut e, step) = (e, if e < 0 { 0.5 } else { 2.0 });
    while e != 0 {
        x *= step; // exact while normal
        e -= e.signum();
    }
    if negative {
        -x
    } else {
        x
    }
}

/// A reference value: hi (the nearest f64) and lo (the rest).
#[derive(Debug, Clone, Copy)]
struct Exact {
    hi: f64,
    lo: f64,
}

impl Exact {
    /// computed − exact, to within 10⁻⁷ of a unit in hi's last place.
    fn error(self, computed: f64) -> f64 {
        (computed - self.hi) - self.lo
    }
}

struct Case {
    /// The geodetic input of the forward conversion and its exact ECEF
    /// position, for `G` records.
    forward: Option<([f64; 3], [Exact; 3])>,
    /// The f64 ECEF input of the inverse.
    point: [f64; 3],
    /// Its exact latitude, longitude and height.
    geodetic: [Exact; 3],
}

fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    for line in DATA
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
    {
        let f: Vec<&str> = line.split_whitespace().collect();
        let exact = |i: usize| Exact {
            hi: f[i].parse().expect("hi"),
            lo: f[i + 1].parse().expect("lo"),
        };
        match f[0] {
            "G" => {
                let input = [parse_hex(f[1]), parse_hex(f[2]), parse_hex(f[3])];
                let ecef = [exact(4), exact(6), exact(8)];
                out.push(Case {
                    forward: Some((input, ecef)),
                    point: ecef.map(|e| e.hi),
                    geodetic: [exact(10), exact(12), exact(14)],
                });
            }
            "I" => out.push(Case {
                forward: None,
                point: [parse_hex(f[1]), parse_hex(f[2]), parse_hex(f[3])],
                geodetic: [exact(4), exact(6), exact(8)],
            }),
            other => panic!("unknown record {other}"),
        }
    }
    out
}

/// One unit in the last place of x.
fn ulp(x: f64) -> f64 {
    let x = x.abs();
    f64::from_bits(x.to_bits() + 1) - x
}

/// The worst value of a measure, and where it was.
#[derive(Default)]
struct Worst {
    value: f64,
    at: String,
}

impl Worst {
    fn update(&mut self, value: f64, at: impl FnOnce() -> String) {
        if value > self.value {
            self.value = value;
            self.at = at();
        }
    }
}

#[test]
fn to_ecef_matches_the_reference() {
    let mut worst_nm = Worst::default();
    let mut worst_relative = Worst::default();
    let mut n = 0;
    for case in cases() {
        let Some(([lat, lon, h], exact)) = case.forward else {
            continue;
        };
        n += 1;
        let x = Geodetic::try_new(lat, lon, h).unwrap().to_ecef().to_array();
        let norm = exact.iter().map(|e| e.hi * e.hi).sum::<f64>().sqrt();
        for i in 0..3 {
            let err = exact[i].error(x[i]).abs();
            let at = || format!("lat {lat:e} lon {lon:e} h {h:e}, element {i}");
            worst_nm.update(err * 1e9, at);
            worst_relative.update(err / (f64::EPSILON * norm), at);
        }
    }
    eprintln!(
        "to_ecef over {n} points: worst error {:.3} nm ({}), {:.2} ε·|x̄| ({})",
        worst_nm.value, worst_nm.at, worst_relative.value, worst_relative.at
    );
    // A few units in the last place of the largest element.
    assert!(
        worst_relative.value < 4.0,
        "to_ecef: {:.2} ε",
        worst_relative.value
    );
}

#[test]
fn from_ecef_matches_the_reference() {
    let mut lat = Worst::default();
    let mut lat_ulps = Worst::default();
    let mut lon_ulps = Worst::default();
    let mut height = Worst::default();
    let mut height_excess = Worst::default();
    let mut heights_rounded = 0;
    let mut position = Worst::default();
    let mut floor = Worst::default();
    let mut excess = Worst::default();
    let cases = cases();
    for case in &cases {
        let [x, y, z] = case.point;
        let g = Geodetic::try_from_ecef(Point::<Ecef>::new(x, y, z)).unwrap();
        let [phi, lambda, h] = case.geodetic;
        let at = || format!("x̄ = ({x:e}, {y:e}, {z:e}), h {:.6e}", h.hi);
        let d_phi = phi.error(g.latitude());
        let mut d_lambda = lambda.error(g.longitude());
        if d_lambda.abs() > 1.0 {
            // Both sides of the antimeridian name the same meridian.
            d_lambda -= 2.0 * core::f64::consts::PI * d_lambda.signum();
        }
        let d_h = h.error(g.height());
        // The radii of curvature along the meridian and the parallel.
        let s = phi.hi.sin();
        let w = (1.0 - E2 * s * s).sqrt();
        let meridian = A * (1.0 - E2) / (w * w * w) + h.hi;
        let parallel = (A / w + h.hi) * phi.hi.cos();
        let distance = |dp: f64, dl: f64, dh: f64| {
            ((meridian * dp).powi(2) + (parallel * dl).powi(2) + dh * dh).sqrt()
        };
        let e = distance(d_phi, d_lambda, d_h);
        // The position error of the exact result rounded to f64: −lo.
        let f = distance(phi.lo, lambda.lo, h.lo);
        lat.update(d_phi.abs(), at);
        lat_ulps.update(d_phi.abs() / ulp(phi.hi), at);
        lon_ulps.update(d_lambda.abs() / ulp(lambda.hi), at);
        height.update(d_h.abs() * 1e9, at);
        if g.height() == h.hi {
            heights_rounded += 1;
        }
        height_excess.update((d_h.abs() - h.lo.abs()) * 1e12, at);
        position.update(e * 1e9, at);
        floor.update(f * 1e9, at);
        excess.update((e - f) * 1e9, at);
    }
    eprintln!("from_ecef over {} points:", cases.len());
    eprintln!(
        "  latitude error  {:.3e} rad = {:.2} ulp ({})",
        lat.value, lat_ulps.value, lat_ulps.at
    );
    eprintln!(
        "  longitude error {:.2} ulp ({})",
        lon_ulps.value, lon_ulps.at
    );
    eprintln!("  height error    {:.3} nm ({})", height.value, height.at);
    eprintln!(
        "  heights correctly rounded: {heights_rounded} of {}; the others within {:.3} pm of it ({})",
        cases.len(),
        height_excess.value,
        height_excess.at
    );
    eprintln!(
        "  position error  {:.3} nm ({})",
        position.value, position.at
    );
    eprintln!(
        "  floor (the exact result rounded to f64) {:.3} nm ({})",
        floor.value, floor.at
    );
    eprintln!(
        "  position error beyond its floor {:.3} nm ({})",
        excess.value, excess.at
    );
    assert!(lat.value <= 1e-14, "latitude error {:e} rad", lat.value);
    // The bounds the docs state: one ulp each with std (measured 0.98 and
    // 0.50); the libm crate's atan2 rounds a little worse (1.19 and 0.95).
    let latitude_bound = if cfg!(feature = "std") { 1.0 } else { 1.25 };
    assert!(
        lat_ulps.value <= latitude_bound,
        "latitude error {} ulp",
        lat_ulps.value
    );
    assert!(
        lon_ulps.value <= 1.0,
        "longitude error {} ulp",
        lon_ulps.value
    );
    // The docs: within 0.93 nm, half a unit in the last place of 10⁷ m.
    assert!(height.value <= 0.93, "height error {} nm", height.value);
}
