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
use core::fmt;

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

/// J2000.0 as a Julian date, 2 451 545.0 (2000-01-01 12:00).
const J2000_JD: f64 = 2_451_545.0;

/// The zero point of the modified Julian date: MJD = JD − 2 400 000.5.
const MJD_ZERO: f64 = 2_400_000.5;

/// How far from J2000.0 a time may lie, in days: 10⁶, about ±2738 years.
const DAYS_LIMIT: f64 = 1.0e6;

/// Why a number does not make a [`DaysSinceJ2000`] or a [`JulianDate`].
///
/// ```
/// use hassenpflug_frames::earth::{DaysSinceJ2000, TimeError};
/// // A Julian date where days since J2000 are expected.
/// let e = DaysSinceJ2000::try_new(2_460_000.5).unwrap_err();
/// assert_eq!(e, TimeError::OutOfRange { days: 2_460_000.5, limit: 1.0e6 });
/// assert!(e.to_string().contains("JulianDate"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum TimeError {
    /// A day count, a Julian date or one of its parts is NaN or infinite.
    NotFinite {
        /// The offending number.
        value: f64,
    },
    /// The time lies more than `limit` = 10⁶ days (about 2738 years) from
    /// J2000.0, beyond the span the IERS 2010 model is meant for.
    OutOfRange {
        /// The time, in days since J2000.0 (for a Julian date, JD −
        /// 2 451 545).
        days: f64,
        /// The largest |days| accepted, 10⁶.
        limit: f64,
    },
}

impl fmt::Display for TimeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::NotFinite { value } => {
                write!(f, "not a time: {value} is NaN or infinite")
            }
            Self::OutOfRange { days, limit } => {
                write!(
                    f,
                    "not a time for the IERS 2010 model: {days} days from J2000.0 \
                     is beyond ±{limit} days (about ±2738 years)"
                )?;
                if days > DAYS_LIMIT && days < 1.0e7 {
                    write!(
                        f,
                        "; {days} looks like a Julian date: build a `JulianDate` from it \
                         and convert it with `to_days_since_j2000`"
                    )?;
                }
                Ok(())
            }
        }
    }
}

impl core::error::Error for TimeError {}

/// A UT1 time as days since J2000.0, D_U = JD(UT1) − 2 451 545.0: the
/// argument of [`rotation_angle`], within ±10⁶ days (about ±2738 years)
/// of J2000.0, beyond which the IERS 2010 model is not meant to be used.
///
/// The check makes a Julian date passed by mistake (2 460 000.5 for
/// 2023-02-25 00:00) an error rather than a wrong angle; build a
/// [`JulianDate`] from a Julian date, and convert it.
///
/// ```
/// use hassenpflug_frames::earth::{rotation_angle, DaysSinceJ2000, TimeError};
/// // 2026-06-21 12:00 UT1, 9668 days after J2000.0.
/// let t = DaysSinceJ2000::try_new(9_668.0)?;
/// assert_eq!(t.days(), 9_668.0);
/// let theta = rotation_angle(t);
/// assert!((0.0..core::f64::consts::TAU).contains(&theta));
/// // The same date as a Julian date is refused.
/// assert!(matches!(
///     DaysSinceJ2000::try_new(2_461_213.0),
///     Err(TimeError::OutOfRange { .. })
/// ));
/// # Ok::<(), TimeError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd)]
pub struct DaysSinceJ2000(f64);

impl DaysSinceJ2000 {
    /// The time `days` = JD(UT1) − 2 451 545.0 UT1 days after J2000.0
    /// (before it if negative).
    ///
    /// # Errors
    /// [`TimeError::NotFinite`] if `days` is NaN or infinite, and
    /// [`TimeError::OutOfRange`] if |`days`| > 10⁶ (±10⁶ itself is
    /// accepted): a Julian date passed by mistake lands here.
    ///
    /// ```
    /// use hassenpflug_frames::earth::{DaysSinceJ2000, TimeError};
    /// assert_eq!(DaysSinceJ2000::try_new(-1.25)?.days(), -1.25);
    /// assert_eq!(
    ///     DaysSinceJ2000::try_new(f64::NAN).unwrap_err().to_string(),
    ///     "not a time: NaN is NaN or infinite"
    /// );
    /// # Ok::<(), TimeError>(())
    /// ```
    pub fn try_new(days: f64) -> Result<Self, TimeError> {
        if !days.is_finite() {
            return Err(TimeError::NotFinite { value: days });
        }
        if Float::abs(days) > DAYS_LIMIT {
            return Err(TimeError::OutOfRange {
                days,
                limit: DAYS_LIMIT,
            });
        }
        Ok(Self(days))
    }

    /// D_U, the UT1 days since J2000.0: finite, within ±10⁶.
    #[must_use]
    #[inline]
    pub fn days(self) -> f64 {
        self.0
    }
}

impl From<JulianDate> for DaysSinceJ2000 {
    /// [`JulianDate::to_days_since_j2000`].
    #[inline]
    fn from(jd: JulianDate) -> Self {
        jd.to_days_since_j2000()
    }
}

/// A UT1 Julian date in two parts, JD = `day` + `fraction`, as SOFA takes
/// it, within 10⁶ days (about 2738 years) of J2000.0, JD 2 451 545.0.
///
/// One `f64` near JD 2.46 × 10⁶ resolves 4.7 × 10⁻¹⁰ days (40 µs); two
/// parts keep the resolution of the smaller, so that
/// [`to_days_since_j2000`](Self::to_days_since_j2000) is exact to its own
/// last bit. Any split works; the usual ones are the Julian date and 0
/// ([`try_new`](Self::try_new)), the MJD zero point 2 400 000.5 and the MJD
/// ([`try_from_modified`](Self::try_from_modified)), J2000.0 and the days since,
/// or the date at 0 h and the time of day.
///
/// `==` compares the parts: the same date split two ways is not `==`;
/// compare the [`to_days_since_j2000`](Self::to_days_since_j2000) of both.
///
/// ```
/// use hassenpflug_frames::earth::{rotation_angle, JulianDate, TimeError};
/// // 2023-02-25 02:57:46.7 UT1: the date at 0 h, and the time of day.
/// let jd = JulianDate::try_from_parts(2_460_000.5, 0.123_456_789)?;
/// assert_eq!(jd.to_days_since_j2000().days(), 8_455.5 + 0.123_456_789);
/// let theta = rotation_angle(jd.into());
/// # let _ = theta;
/// # Ok::<(), TimeError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JulianDate {
    day: f64,
    fraction: f64,
}

impl JulianDate {
    /// J2000.0, JD 2 451 545.0 (2000-01-01 12:00), as (2 451 545.0, 0.0).
    pub const J2000: Self = Self {
        day: J2000_JD,
        fraction: 0.0,
    };

    /// The Julian date `jd`, as the parts (`jd`, 0).
    ///
    /// # Errors
    /// [`TimeError::NotFinite`] if `jd` is NaN or infinite, and
    /// [`TimeError::OutOfRange`] (with `days` = `jd` − 2 451 545) if `jd`
    /// lies outside [2 451 545 − 10⁶, 2 451 545 + 10⁶].
    ///
    /// ```
    /// use hassenpflug_frames::earth::{JulianDate, TimeError};
    /// let jd = JulianDate::try_new(2_460_000.5)?;
    /// assert_eq!(jd.parts(), (2_460_000.5, 0.0));
    /// assert_eq!(jd.to_days_since_j2000().days(), 8_455.5);
    /// // An MJD where a Julian date is expected: 2.39 × 10⁶ days before J2000.
    /// assert!(matches!(JulianDate::try_new(60_000.5), Err(TimeError::OutOfRange { .. })));
    /// # Ok::<(), TimeError>(())
    /// ```
    pub fn try_new(jd: f64) -> Result<Self, TimeError> {
        Self::try_from_parts(jd, 0.0)
    }

    /// The Julian date `day` + `fraction`, kept in its two parts.
    ///
    /// # Errors
    /// [`TimeError::NotFinite`] if a part is NaN or infinite (`value` is
    /// `day` if it is, else `fraction`), and [`TimeError::OutOfRange`] if
    /// the date lies more than 10⁶ days from J2000.0: if either the day
    /// count (`day` − 2 451 545) + `fraction` or the Julian date `day` +
    /// `fraction` − 2 451 545, each as `f64` computes it, exceeds 10⁶ in
    /// magnitude (`days` is the first that does). The two differ only for
    /// a split into two large parts that cancel (|`day`| ≫ 10⁷), whose
    /// day count carries the rounding of `day` − 2 451 545.
    ///
    /// ```
    /// use hassenpflug_frames::earth::{JulianDate, TimeError};
    /// // SOFA's "J2000 method": J2000.0 and the days since.
    /// let jd = JulianDate::try_from_parts(2_451_545.0, -1_421.3)?;
    /// assert_eq!(jd.to_days_since_j2000().days(), -1_421.3);
    /// assert!(matches!(
    ///     JulianDate::try_from_parts(2_451_545.0, f64::INFINITY),
    ///     Err(TimeError::NotFinite { .. })
    /// ));
    /// # Ok::<(), TimeError>(())
    /// ```
    pub fn try_from_parts(day: f64, fraction: f64) -> Result<Self, TimeError> {
        for value in [day, fraction] {
            if !value.is_finite() {
                return Err(TimeError::NotFinite { value });
            }
        }
        let jd = Self { day, fraction };
        for days in [jd.days(), (day + fraction) - J2000_JD] {
            if Float::abs(days) > DAYS_LIMIT {
                return Err(TimeError::OutOfRange {
                    days,
                    limit: DAYS_LIMIT,
                });
            }
        }
        Ok(jd)
    }

    /// The Julian date of the modified Julian date `mjd` = JD − 2 400 000.5,
    /// kept exactly as the parts (2 400 000.5, `mjd`).
    ///
    /// # Errors
    /// As [`try_from_parts`](Self::try_from_parts): [`TimeError::NotFinite`] if
    /// `mjd` is NaN or infinite, [`TimeError::OutOfRange`] if |`mjd` −
    /// 51 544.5| > 10⁶.
    ///
    /// ```
    /// use hassenpflug_frames::earth::{JulianDate, TimeError};
    /// let j2000 = JulianDate::try_from_modified(51_544.5)?;
    /// assert_eq!(j2000.parts(), (2_400_000.5, 51_544.5));
    /// assert_eq!(j2000.to_days_since_j2000().days(), 0.0);
    /// # Ok::<(), TimeError>(())
    /// ```
    pub fn try_from_modified(mjd: f64) -> Result<Self, TimeError> {
        Self::try_from_parts(MJD_ZERO, mjd)
    }

    /// The two parts (day, fraction), as given: JD = day + fraction.
    #[must_use]
    #[inline]
    pub fn parts(self) -> (f64, f64) {
        (self.day, self.fraction)
    }

    /// JD = day + fraction as one `f64`, rounded: near the present, to
    /// 4.7 × 10⁻¹⁰ days (40 µs).
    ///
    /// ```
    /// use hassenpflug_frames::earth::JulianDate;
    /// assert_eq!(JulianDate::J2000.to_f64(), 2_451_545.0);
    /// ```
    #[must_use]
    #[inline]
    pub fn to_f64(self) -> f64 {
        self.day + self.fraction
    }

    /// D_U = JD − 2 451 545.0, the UT1 days since J2000.0, computed as
    /// (day − 2 451 545.0) + fraction.
    ///
    /// For the usual splits the result is the exact D_U rounded once,
    /// correct to its last bit: 8455.623456789 from (2 460 000.5,
    /// 0.123456789), where the one `f64` 2 460 000.623456789 gives a day
    /// count 99 of its units in the last place (1.8 × 10⁻¹⁰ days) off.
    ///
    /// ```
    /// use hassenpflug_frames::earth::{DaysSinceJ2000, JulianDate, TimeError};
    /// // SOFA's t_era00 date, JD(UT1) = 2 400 000.5 + 54 388.0.
    /// let t = JulianDate::try_from_parts(2_400_000.5, 54_388.0)?.to_days_since_j2000();
    /// assert_eq!(t, DaysSinceJ2000::try_new(2_843.5)?);
    /// # Ok::<(), TimeError>(())
    /// ```
    #[must_use]
    #[inline]
    pub fn to_days_since_j2000(self) -> DaysSinceJ2000 {
        DaysSinceJ2000(self.days())
    }

    /// (day − 2 451 545.0) + fraction, unchecked.
    #[inline]
    fn days(self) -> f64 {
        // The subtraction first, because it is exact for any day part near
        // J2000: by Sterbenz's lemma, day − 2 451 545 is exact for any day
        // in [2 451 545 / 2, 2 · 2 451 545] (JD 1 225 772.5 to 4 903 090:
        // every date of the range, the MJD zero point 2 400 000.5, J2000.0),
        // and also for 0 and any whole or half day within 2⁵² days of
        // J2000 (the difference is a multiple of 1/2 below 2⁵³ halves).
        // The only rounding is then that of adding the fraction: the exact
        // D_U rounded once. Adding first would round day + fraction to the
        // last place of 2.45 × 10⁶, 4.7 × 10⁻¹⁰ days, before subtracting.
        (self.day - J2000_JD) + self.fraction
    }
}

/// The Earth rotation angle θ (radians, in [0, 2π)) at the UT1 time `t`,
/// D_U = JD(UT1) − 2 451 545.0 days since J2000.0 ([`DaysSinceJ2000`];
/// from a Julian date, [`JulianDate::to_days_since_j2000`]).
///
/// θ = 2π (0.779 057 273 264 0 + 1.002 737 811 911 354 48 · D_U)
/// (IERS Conventions 2010, eq. 5.15), evaluated as SOFA's `iauEra00` does:
/// the whole days, which are whole turns but for the 0.0027… excess, are
/// split off first. An `f64` day count near the present resolves about
/// 0.2 µs of time, 10⁻¹¹ rad of angle; a Julian date as one `f64` only
/// 40 µs, which is why [`JulianDate`] keeps two parts.
///
/// UT1 differs from UTC by less than 0.9 s (IERS Bulletin A gives
/// UT1 − UTC); using UTC instead turns the Earth by up to 6.6 × 10⁻⁵ rad,
/// 400 m at the equator. `t` is finite and within ±10⁶ days of J2000.0 by
/// construction, so θ is always finite; a Julian date where the day count
/// is expected is a compile error (or, through [`DaysSinceJ2000::try_new`],
/// a [`TimeError::OutOfRange`]).
///
/// ```
/// use hassenpflug_frames::earth::{rotation_angle, JulianDate};
/// // The SOFA test case t_era00: JD(UT1) = 2400000.5 + 54388.0.
/// let t = JulianDate::try_from_parts(2_400_000.5, 54_388.0)?.to_days_since_j2000();
/// let theta = rotation_angle(t);
/// assert!((theta - 0.402_283_724_002_815_8).abs() < 1e-12);
/// # Ok::<(), hassenpflug_frames::earth::TimeError>(())
/// ```
#[must_use]
pub fn rotation_angle(t: DaysSinceJ2000) -> f64 {
    let ut1_days = t.days();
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
