//! Geodetic coordinates on the WGS 84 ellipsoid, their conversion to and from
//! ECEF, and the local-level bases at a point.

use core::f64::consts::FRAC_PI_2;
use core::fmt;

use hassenpflug::Point;
use num_traits::Float;

use crate::dd::Dd;
use crate::earth::wgs84::{ECCENTRICITY_SQUARED as E2, SEMI_MAJOR_AXIS as A};
use crate::earth::Ecef;

/// e² − `E2`: the rest of the exact WGS 84 e² = f(2 − f) with
/// 1/f = 298.257223563 (mpmath), below the `f64` constant's last place. It
/// moves the height by up to 2 pm.
const E2_LO: f64 = 5.351_096_905_123_051e-19;
/// 1 − e² = (1 − f)².
const E2M: f64 = 1.0 - E2;
/// e⁴.
const E4: f64 = E2 * E2;
/// a e²: the largest distance of a normal's foot on the axis from the
/// centre, about 42.7 km.
const A_E2: f64 = A * E2;
/// Beyond 2a/ε from the centre the geodetic and geocentric latitudes agree
/// to within 10⁻¹⁸ rad, and the closed form's squares would overflow far
/// later: past it the latitude is geocentric (after Karney).
const MAX_RADIUS: f64 = 2.0 * A / f64::EPSILON;

/// A point given by geodetic latitude φ, longitude λ (radians) and
/// ellipsoidal height h (metres) on the WGS 84 ellipsoid.
///
/// - φ ∈ [−π/2, π/2]: the angle between the ellipsoid's normal at the point
///   and the equatorial plane, positive north;
/// - λ: the angle east of the reference meridian (any finite value; the
///   conversions from ECEF give λ ∈ [−π, π]);
/// - h: the distance along the normal from the ellipsoid, positive outside.
///
/// The fields are checked on construction ([`try_new`](Self::try_new)), so every
/// `Geodetic` converts to a finite ECEF column.
///
/// ```
/// use hassenpflug_frames::Geodetic;
/// let mont_blanc = Geodetic::try_from_degrees(45.832_622, 6.865_169, 4_808.7)?;
/// let x = mont_blanc.to_ecef();
/// let back = Geodetic::try_from_ecef(x)?;
/// assert!((back.latitude() - mont_blanc.latitude()).abs() < 1e-15);
/// assert!((back.height() - mont_blanc.height()).abs() < 1e-8);
/// assert!(Geodetic::try_new(2.0, 0.0, 0.0).is_err()); // |φ| > π/2
/// # Ok::<(), hassenpflug_frames::GeodeticError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geodetic {
    latitude: f64,
    longitude: f64,
    height: f64,
}

/// Why coordinates do not make a [`Geodetic`] point.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum GeodeticError {
    /// The latitude (radians) is NaN or |φ| > π/2.
    Latitude(f64),
    /// The longitude (radians) is NaN or infinite.
    Longitude(f64),
    /// The height (metres) is NaN or infinite.
    Height(f64),
    /// The ECEF element `index` (from 0) is NaN or infinite.
    EcefNotFinite {
        /// The index of the first offending element.
        index: usize,
    },
}

impl fmt::Display for GeodeticError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Latitude(x) => write!(
                f,
                "not a geodetic latitude: {x} rad is NaN or outside [−π/2, π/2]"
            ),
            Self::Longitude(x) => write!(f, "not a longitude: {x} rad is not finite"),
            Self::Height(x) => write!(f, "not a height: {x} m is not finite"),
            Self::EcefNotFinite { index } => {
                write!(
                    f,
                    "not an ECEF position: element {index} is NaN or infinite"
                )
            }
        }
    }
}

impl core::error::Error for GeodeticError {}

impl Geodetic {
    /// The point at `latitude` and `longitude` (radians) and `height`
    /// (metres above the ellipsoid).
    ///
    /// # Errors
    /// [`GeodeticError::Latitude`] if the latitude is NaN or |φ| > π/2 (the
    /// `f64` nearest π/2 is accepted), [`GeodeticError::Longitude`] or
    /// [`GeodeticError::Height`] if they are NaN or infinite.
    pub const fn try_new(
        latitude: f64,
        longitude: f64,
        height: f64,
    ) -> Result<Self, GeodeticError> {
        // Written with comparisons, not a range's `contains`, to be a
        // `const fn` (a fixed site's position is checked at compile time).
        if !(latitude >= -FRAC_PI_2 && latitude <= FRAC_PI_2) {
            return Err(GeodeticError::Latitude(latitude));
        }
        if !longitude.is_finite() {
            return Err(GeodeticError::Longitude(longitude));
        }
        if !height.is_finite() {
            return Err(GeodeticError::Height(height));
        }
        Ok(Self {
            latitude,
            longitude,
            height,
        })
    }

    /// The point at `latitude` and `longitude` in degrees and `height` in
    /// metres.
    ///
    /// # Errors
    /// As [`try_new`](Self::try_new); ±90° is accepted.
    pub const fn try_from_degrees(
        latitude: f64,
        longitude: f64,
        height: f64,
    ) -> Result<Self, GeodeticError> {
        // ±90° is the pole, whichever way `to_radians` rounds it (today to
        // the f64 nearest π/2).
        let phi = if latitude.abs() == 90.0 {
            FRAC_PI_2.copysign(latitude)
        } else {
            latitude.to_radians()
        };
        Self::try_new(phi, longitude.to_radians(), height)
    }

    /// The geodetic latitude φ, radians, in [−π/2, π/2].
    #[must_use]
    #[inline]
    pub const fn latitude(&self) -> f64 {
        self.latitude
    }

    /// The longitude λ, radians.
    #[must_use]
    #[inline]
    pub const fn longitude(&self) -> f64 {
        self.longitude
    }

    /// The ellipsoidal height h, metres.
    #[must_use]
    #[inline]
    pub const fn height(&self) -> f64 {
        self.height
    }

    /// r̄^ecef: the point's position in ECEF, metres, from the Earth's
    /// centre,
    ///
    /// r̄^ecef = ((N + h) cos φ cos λ, (N + h) cos φ sin λ, (N (1 − e²) + h) sin φ),
    ///
    /// with N = a / √(1 − e² sin² φ) the radius of curvature in the prime
    /// vertical. Each element is within a few units in the last place. A
    /// [`Point`], not a column: a transformation alone does not take it
    /// to a site's NED; the site's [`LocalLevel`](crate::LocalLevel) does.
    #[must_use]
    pub fn to_ecef(&self) -> Point<Ecef> {
        let (sp, cp) = Float::sin_cos(self.latitude);
        let (sl, cl) = Float::sin_cos(self.longitude);
        let n = A / Float::sqrt(1.0 - E2 * sp * sp);
        let r = (n + self.height) * cp;
        Point::new(r * cl, r * sl, (n * E2M + self.height) * sp)
    }

    /// The geodetic coordinates of the point at the ECEF position `x`
    /// (metres).
    ///
    /// The method is the closed form of H. Vermeille, "An analytical method
    /// to transform geocentric into geodetic coordinates", J. Geodesy 85,
    /// 105–117 (2011), with the care of C.F.F. Karney, "Geodesics on an
    /// ellipsoid of revolution", arXiv:1102.1215, appendix B (as in
    /// GeographicLib's `Geocentric`): it is defined for every finite point,
    /// the Earth's centre and the polar axis included, and is accurate to
    /// a few nanometres. One Newton step on the normal condition,
    /// with the residual in double-double arithmetic, then corrects the
    /// latitude, and the height is evaluated in double-double arithmetic
    /// (it is stationary in the latitude, so the `f64` direction suffices).
    ///
    /// Accuracy, measured against mpmath at 60 digits on 1263 points
    /// (`frames/tests/geodetic_reference.rs`: the poles, the equator, the
    /// antimeridian, the polar axis, random points, and the worst cases
    /// found; heights from −10 km to 10⁷ m): the height is within 0.93 nm of
    /// the exact value up to 10⁷ m (half a unit in the last place of
    /// 10⁷ m); the latitude within one unit in its last place with `std`
    /// (measured 0.98, 2.17 × 10⁻¹⁶ rad, at (471946.89, −3331922.08,
    /// −5461919.77) m) and within 1.25 with `libm`, whose atan2 rounds a
    /// little worse (measured 1.19); the longitude within one unit in its
    /// last place with either (measured 0.50; 0.95 on `libm`).
    ///
    /// Points within about 43 km of the centre, inside the evolute of the
    /// meridian ellipse, have more than one normal through them; the one to
    /// the nearest point of the ellipsoid is returned (the centre itself
    /// gives φ = π/2, h = −b). On the polar axis the longitude is 0.
    ///
    /// # Errors
    /// [`GeodeticError::EcefNotFinite`] for a NaN or infinite element, and
    /// [`GeodeticError::Height`] for a point so far out (beyond 10³⁰⁸ m)
    /// that its height overflows.
    pub fn try_from_ecef(x: Point<Ecef>) -> Result<Self, GeodeticError> {
        let [x, y, z] = x.to_array();
        if let Some(index) = [x, y, z].iter().position(|v| !v.is_finite()) {
            return Err(GeodeticError::EcefNotFinite { index });
        }
        let longitude = if x == 0.0 && y == 0.0 {
            0.0
        } else {
            Float::atan2(y, x)
        };
        // Halved so that nothing overflows for any finite input.
        let r_half = Float::hypot(x / 2.0, y / 2.0);
        let d_half = Float::hypot(r_half, z / 2.0);
        let (latitude, height) = if d_half > MAX_RADIUS / 2.0 {
            far_away(r_half, z / 2.0, d_half)
        } else {
            let (c0, s0) = closed_form(2.0 * r_half, z);
            refined(x, y, z, c0, s0)
        };
        Self::try_new(latitude, longitude, height)
    }
}

/// Prints `φ = 45.832622°, λ = 6.865169°, h = 4808.7 m`; the formatter's
/// precision applies to the degrees and to the metres.
impl fmt::Display for Geodetic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("φ = ")?;
        fmt::Display::fmt(&self.latitude.to_degrees(), f)?;
        f.write_str("°, λ = ")?;
        fmt::Display::fmt(&self.longitude.to_degrees(), f)?;
        f.write_str("°, h = ")?;
        fmt::Display::fmt(&self.height, f)?;
        f.write_str(" m")
    }
}

/// Latitude and height of a point further than 2a/ε from the centre, from
/// its halved distance from the axis, halved z and halved distance: the
/// latitude is the geocentric one.
fn far_away(r_half: f64, z_half: f64, d_half: f64) -> (f64, f64) {
    let (c, s) = (r_half / d_half, z_half / d_half);
    let w = Float::sqrt(c * c + E2M * s * s);
    let height = 2.0 * (r_half * c + z_half * s) - A * w;
    (Float::atan2(s, c), height)
}

/// The direction (cos φ, sin φ) of the normal through the point at
/// distance `r` ≥ 0 from the axis and height `z` above the equatorial plane:
/// Vermeille's closed form with Karney's changes (arXiv:1102.1215, appendix
/// B). Accurate to a few ε; defined for every finite (r, z) with
/// √(r² + z²) ≤ 2a/ε.
fn closed_form(r: f64, z: f64) -> (f64, f64) {
    let p = (r / A) * (r / A);
    let q = E2M * (z / A) * (z / A);
    let rr = (p + q - E4) / 6.0;
    if E4 * q < f64::MIN_POSITIVE && rr <= 0.0 {
        // In the equatorial plane inside the evolute (k = 0 in the general
        // formulas): the limit z → 0. Also for a z so small that e⁴q is
        // subnormal (|z| below about 10⁻¹⁴⁵ m): the general formulas divide
        // e⁴q by 2|u| below, which would keep none of its digits, and the
        // limit is within |z| of the answer.
        let zz = Float::sqrt((E4 - p) / E2M);
        let xx = Float::sqrt(p);
        let hh = Float::hypot(zz, xx);
        let s = if z < 0.0 { -zz / hh } else { zz / hh };
        return (xx / hh, s);
    }
    // Vermeille's s and t, multiplied through by r³ and r so that r = 0
    // divides nothing.
    let ss = E4 * p * q / 4.0; // r³ s
    let r2 = rr * rr;
    let r3 = rr * r2;
    let disc = ss * (2.0 * r3 + ss);
    let mut u = rr;
    if disc >= 0.0 {
        // The sign of the root that maximises |t³| avoids cancellation;
        // u does not depend on it.
        let mut t3 = ss + r3;
        t3 += if t3 < 0.0 {
            -Float::sqrt(disc)
        } else {
            Float::sqrt(disc)
        };
        let t = Float::cbrt(t3); // r t
        u += t + if t == 0.0 { 0.0 } else { r2 / t };
    } else {
        // Three real roots (r < 0): the one that avoids cancellation.
        let angle = Float::atan2(Float::sqrt(-disc), -(ss + r3));
        u += 2.0 * rr * Float::cos(angle / 3.0);
    }
    let v = Float::sqrt(u * u + E4 * q); // > 0
                                         // u + v > 0, without cancellation when u < 0.
    let uv = if u < 0.0 { E4 * q / (v - u) } else { u + v };
    let w = Float::max(0.0, E2 * (uv - q) / (2.0 * v));
    let k = uv / (Float::sqrt(uv + w * w) + w); // > 0
    let (zk, rk) = (z / k, r / (k + E2));
    let hh = Float::hypot(zk, rk);
    (rk / hh, zk / hh)
}

/// Latitude and height of (x, y, z) from the normal's direction
/// (c0, s0) ≈ (cos φ, sin φ): one Newton step on the normal condition
///
/// F(φ) = ρ sin φ − z cos φ − a e² sin φ cos φ / W = 0, W = √(1 − e² sin² φ),
///
/// (ρ the distance from the axis) with F in double-double arithmetic, and
/// the height h = ρ cos φ + z sin φ − a W in double-double arithmetic.
fn refined(x: f64, y: f64, z: f64, c0: f64, s0: f64) -> (f64, f64) {
    let rho = Dd::product(x, x).add(Dd::product(y, y)).sqrt();
    // (c0, s0) is a unit vector to within an ε or so; F and F' are
    // homogeneous of degree one in it, so their ratio does not care.
    let norm2 = Dd::product(c0, c0).add(Dd::product(s0, s0));
    let s0s0 = Dd::product(s0, s0);
    let w2 = norm2
        .sub(s0s0.mul_f64(E2))
        .sub(Dd::from_f64(s0s0.hi * E2_LO));
    let w = Float::sqrt(w2.to_f64());
    let f = rho.mul_f64(s0).sub(Dd::product(z, c0)).to_f64() - A_E2 * s0 * c0 / w;
    let rho_f = rho.to_f64();
    let f_prime = rho_f * c0 + z * s0
        - A_E2 * ((c0 * c0 - s0 * s0) / w + E2 * s0 * s0 * c0 * c0 / (w * w * w));
    let phi0 = Float::atan2(s0, c0);
    let delta = -f / f_prime;
    // Outside the evolute F' ≈ M + h > 0 and δ is a few ε; inside it (within
    // ~43 km of the centre) the closed form's root is kept as it is.
    let latitude = if f_prime > 0.0 && Float::abs(delta) < 1e-9 {
        (phi0 + delta).clamp(-FRAC_PI_2, FRAC_PI_2)
    } else {
        phi0
    };
    let numerator = rho
        .mul_f64(c0)
        .add(Dd::product(z, s0))
        .sub(w2.sqrt().mul_f64(A));
    let height = numerator.div(norm2.sqrt()).to_f64();
    (latitude, height)
}
