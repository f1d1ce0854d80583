//! The Earth: the Earth-fixed base [`Ecef`], the inertial base [`Eci`], the
//! WGS 84 constants and the Earth's rotation between them.
//!
//! ```
//! use hassenpflug::Column;
//! use hassenpflug_frames::earth::{self, Ecef, Eci};
//! // At an Earth rotation angle of 90°, ē_1 of ECEF points along ē_2 of ECI.
//! let e_eci_ecef = earth::eci_from_ecef(core::f64::consts::FRAC_PI_2);
//! let x_eci: Column<Eci> = e_eci_ecef * Column::<Ecef>::new(1.0, 0.0, 0.0);
//! assert!((x_eci - Column::new(0.0, 1.0, 0.0)).norm() < 1e-16);
//! ```

use core::f64::consts::TAU;

use hassenpflug::kinematics::AngularVelocity;
use hassenpflug::Transform;
use num_traits::Float;

hassenpflug::frame! {
    /// Earth-centred, Earth-fixed (ECEF), as WGS 84 realises it (its recent
    /// realisations agree with the ITRF at the centimetre level).
    ///
    /// - origin: the Earth's centre of mass;
    /// - ē_3: the IERS Reference Pole, close to the mean rotation axis
    ///   ("north");
    /// - ē_1: the intersection of the equator with the IERS reference
    ///   meridian (longitude 0, near Greenwich);
    /// - ē_2 = ē_3 × ē_1: longitude 90° east.
    ///
    /// The reference ellipsoid is [`wgs84`](crate::earth::wgs84); convert to
    /// and from latitude, longitude and height with
    /// [`Geodetic`](crate::Geodetic).
    pub Ecef = "ecef";

    /// Earth-centred inertial (ECI), as this crate realises it: the base
    /// that differs from [`Ecef`] only by the Earth rotation angle θ about
    /// their common ē_3, E^eci_ecef = R̄(θ ē_3) ([`eci_from_ecef`]).
    ///
    /// In IERS terms (Conventions 2010, chapter 5) that is the Celestial
    /// Intermediate Reference System (CIRS), with polar motion neglected:
    /// ē_3 is taken to be ECEF's ē_3 and ē_1 the Celestial Intermediate
    /// Origin. What it leaves out, and what that costs:
    ///
    /// - **Polar motion** (the terrestrial pole versus the rotation axis):
    ///   up to about 0.5″ (15 m on the Earth's surface).
    /// - **Precession and nutation** (the rotation axis versus the GCRS, the
    ///   ICRF-aligned base that J2000 / EME2000 approximate to 23 mas): the
    ///   pole of this base drifts from the GCRS pole by about 20″ a year
    ///   since J2000 (the 50.3″ a year of precession in longitude, times
    ///   sin 23.4°: the CIP's X ≈ 2004.19″ per century), 0.14° by 2026,
    ///   which is 16 km at the Earth's surface (each arcsecond is 31 m
    ///   there and 0.2 km at geostationary distance), plus nutation with an
    ///   amplitude of up to 17.2″ in
    ///   longitude (6.8″ in the pole's X) and 9.2″ in obliquity, mainly
    ///   with the 18.6-year period.
    /// - **Against an equinox-based "ECI of date"** (TOD, TEME, from GMST):
    ///   ē_3 is the same pole of date, but ē_1 differs by the
    ///   equation of the origins, 46.1″ a year since J2000 plus the equation
    ///   of the equinoxes (up to about 16″).
    ///
    /// So it is inertial to the accuracy of the Earth's rotation rate, good
    /// for a transport theorem (the Coriolis and centripetal terms of
    /// [`EARTH_ROTATION`] are exact in it) and for short-term propagation;
    /// pointing at the stars or comparing with an ephemeris wants the full
    /// IERS transformation (SOFA, ERFA).
    pub Eci = "eci";
}

/// The WGS 84 reference ellipsoid and the Earth's rotation rate (NIMA
/// TR8350.2, 3rd edition, and NGA.STND.0036 1.0.0).
pub mod wgs84 {
    /// a: the semi-major axis (equatorial radius), 6 378 137 m, exact.
    pub const SEMI_MAJOR_AXIS: f64 = 6_378_137.0;
    /// 1/f = 298.257223563, exact by definition.
    pub const INVERSE_FLATTENING: f64 = 298.257_223_563;
    /// f = 1/298.257223563 (rounded to `f64`).
    pub const FLATTENING: f64 = 1.0 / INVERSE_FLATTENING;
    /// b = a(1 − f): the semi-minor axis (polar radius), 6 356 752.3142 m.
    pub const SEMI_MINOR_AXIS: f64 = SEMI_MAJOR_AXIS * (1.0 - FLATTENING);
    /// e² = f(2 − f): the first eccentricity squared, 0.006 694 379 990 14.
    pub const ECCENTRICITY_SQUARED: f64 = FLATTENING * (2.0 - FLATTENING);
    /// ω = 7.292115 × 10⁻⁵ rad/s: the Earth's nominal mean angular
    /// velocity (WGS 84), as a rate. The typed vector is
    /// [`EARTH_ROTATION`](crate::earth::EARTH_ROTATION).
    ///
    /// The rate of the Earth rotation angle ([`rotation_angle`](crate::earth::rotation_angle))
    /// is [`ERA_RATE`](crate::earth::ERA_RATE), 7.292115146706979 × 10⁻⁵ rad/s
    /// (IERS 2010); the difference, 1.467 × 10⁻¹² rad/s, is 1.27 × 10⁻⁷ rad
    /// a day, 0.81 m a day at the equator. The true rate varies with the
    /// length of day by a few parts in 10⁸.
    pub const ANGULAR_VELOCITY: f64 = 7.292_115e-5;
}

/// ω̄_{ecef,eci}^ecef: the angular velocity of ECEF relative to ECI,
/// expressed in ECEF, (0, 0, 7.292115 × 10⁻⁵) rad/s.
///
/// It is the ω of the transport theorem between the two bases: the velocity
/// taken in ECI is the velocity taken in ECEF plus ω × x̄.
///
/// ```
/// use hassenpflug::Column;
/// use hassenpflug::kinematics::Velocity;
/// use hassenpflug_frames::earth::{Ecef, Eci, EARTH_ROTATION};
/// // A point at rest on the equator moves at ω·a ≈ 465 m/s eastwards.
/// let x = Column::<Ecef>::new(6_378_137.0, 0.0, 0.0);
/// let v: Velocity<Ecef, Eci> = Velocity::<Ecef, Ecef>::zero().transport(x, EARTH_ROTATION);
/// assert!((v.to_array()[1] - 465.101).abs() < 1e-3);
/// ```
///
/// Which ω to use: this one, WGS 84's defining constant, wherever WGS 84
/// products are (the navigation equations of a GNSS receiver, normal
/// gravity, the GPS interface specification); [`EARTH_ROTATION_ERA`], the
/// rate of [`rotation_angle`], wherever the angle θ(t) is used too, so
/// that ω is the derivative of the θ that turns ECEF in ECI: with this
/// one the two drift apart by 1.27 × 10⁻⁷ rad a day.
pub const EARTH_ROTATION: AngularVelocity<Ecef, Ecef, Eci> =
    AngularVelocity::new(0.0, 0.0, wgs84::ANGULAR_VELOCITY);

/// The rate of the Earth rotation angle, dθ/dt of [`rotation_angle`]:
/// 2π × 1.002 737 811 911 354 48 rad per UT1 day (IERS Conventions 2010,
/// eq. 5.15), 7.292115146706979 × 10⁻⁵ rad/s.
pub const ERA_RATE: f64 = 7.292_115_146_706_979e-5;

/// ω̄_{ecef,eci}^ecef at the rate of the Earth rotation angle,
/// (0, 0, [`ERA_RATE`]): the ω consistent with [`rotation_angle`] and
/// [`eci_from_ecef`]. See [`EARTH_ROTATION`] for which to use.
pub const EARTH_ROTATION_ERA: AngularVelocity<Ecef, Ecef, Eci> =
    AngularVelocity::new(0.0, 0.0, ERA_RATE);

/// The Earth rotation angle θ (radians, in [0, 2π)) from UT1 days since
/// J2000: `ut1_days` = JD(UT1) − 2 451 545.0.
///
/// θ = 2π (0.779 057 273 264 0 + 1.002 737 811 911 354 48 · D_U)
/// (IERS Conventions 2010, eq. 5.15), evaluated as SOFA's `iauEra00` does:
/// the whole days, which are whole turns but for the 0.0027… excess, are
/// split off first. An `f64` day count near the present resolves about
/// 0.2 µs of time, 10⁻¹¹ rad of angle.
///
/// UT1 differs from UTC by less than 0.9 s (IERS Bulletin A gives
/// UT1 − UTC); using UTC instead turns the Earth by up to 6.6 × 10⁻⁵ rad,
/// 400 m at the equator. A NaN or infinite time gives NaN.
///
/// ```
/// use hassenpflug_frames::earth::rotation_angle;
/// // The SOFA test case t_era00: JD(UT1) = 2400000.5 + 54388.0.
/// let theta = rotation_angle(2_400_000.5 + 54_388.0 - 2_451_545.0);
/// assert!((theta - 0.402_283_724_002_815_8).abs() < 1e-12);
/// ```
#[must_use]
pub fn rotation_angle(ut1_days: f64) -> f64 {
    let fraction = ut1_days - Float::floor(ut1_days);
    let turns = fraction + 0.779_057_273_264_0 + 0.002_737_811_911_354_48 * ut1_days;
    let turns = turns - Float::floor(turns);
    TAU * turns
}

/// E^eci_ecef at the Earth rotation angle `theta` (radians): ECEF is ECI
/// turned through θ about ē_3, so E^eci_ecef = R̄(θ ē_3) =
///
/// ```text
/// [ cos θ  −sin θ  0 ]
/// [ sin θ   cos θ  0 ]
/// [   0       0    1 ]
/// ```
///
/// (the IERS R₃(−θ)). See [`Eci`] for what it approximates; θ comes from
/// [`rotation_angle`]. A NaN or infinite θ gives a NaN matrix
/// ([`Transform::is_finite`] is false).
#[must_use]
pub fn eci_from_ecef(theta: f64) -> Transform<Eci, Ecef> {
    let (s, c) = Float::sin_cos(theta);
    Transform::from_rows_unchecked([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
}

/// E^ecef_eci = [E^eci_ecef]ᵀ at the Earth rotation angle `theta`.
#[must_use]
pub fn ecef_from_eci(theta: f64) -> Transform<Ecef, Eci> {
    eci_from_ecef(theta).transpose()
}
