//! Sites with their origins: the local level of a site `S` as a pose in
//! ECEF, positions seen from the site, and azimuth, elevation and range.
//!
//! A site's NED frame has its origin O_S at the site and its base
//! [`Ned<S>`]; as a pose in ECEF it is X^ecef_ned = (E^ecef_ned, r̄^ecef_{O_S}),
//! and a point P has the NED position
//!
//! <div class="math">
//! \overline{r}^{ned}_{P} = \underline{\overline{E}}^{ned}_{ecef}\cdot\left(\overline{r}^{ecef}_{P} - \overline{r}^{ecef}_{O_S}\right),
//! \qquad
//! \overline{r}^{ecef}_{P} = \underline{\overline{E}}^{ecef}_{ned}\cdot\overline{r}^{ned}_{P} + \overline{r}^{ecef}_{O_S}.
//! </div>
//!
//! The origin is what a bare E^ned_ecef leaves out: rotating an ECEF
//! position into NED without subtracting r̄^ecef_{O_S} gives the position
//! from the Earth's centre in the site's axes, thousands of kilometres
//! off. Here an ECEF position is a [`Point<Ecef>`], and a
//! [`Transform`] does not take a point (only a [`Pose`] does), so that
//! mistake does not compile.
//!
//! Azimuth α (from north, towards east, in [0, 2π)), elevation β (above
//! the local horizontal, in [−π/2, π/2]) and range ρ of a point with ENU
//! position (e, n, u):
//!
//! <div class="math">
//! \alpha = \operatorname{atan2}(e, n), \quad
//! \beta = \operatorname{atan2}\left(u, \sqrt{e^2 + n^2}\right), \quad
//! \rho = \sqrt{e^2 + n^2 + u^2};
//! </div>
//!
//! <div class="math">
//! (e, n, u) = \rho\,(\cos\beta \sin\alpha,\ \cos\beta\cos\alpha,\ \sin\beta).
//! </div>
//!
//! ## Sites that cannot be confused
//!
//! A site is a type ([`site!`](crate::site!)); where it is, is data. That
//! data is bound to the site's type in one of two ways, and nowhere else:
//!
//! - **A fixed site** declares its coordinates with its type,
//!   `site! { pub Tower = "tower" at (52.0, 4.5, 0.0); }` (degrees,
//!   degrees, metres; checked when the crate compiles). Its local level,
//!   [`LocalLevel::fixed`], comes from those constants and no others:
//!   another site's coordinates cannot reach it, and `assume_at` does not
//!   compile for it (`ui-tests/fail/frames_fixed_site_rebound.rs`).
//! - **A site known at run time** (read from a file, or a ship whose
//!   local level moves with it) is bound to its coordinates by
//!   [`LocalLevel::assume_at`], the escape hatch (for a [`RunTimeSite`],
//!   one declared without `at (..)`), named so that every
//!   place that does it can be found. A moving site is still one site:
//!   rebuild its local level from each new fix with `assume_at`.
//!
//! Every conversion between ECEF and a site's NED or ENU goes through
//! its [`LocalLevel<S>`], which carries the coordinates; there is no
//! default site, so two parts of a program cannot share one by leaving
//! the parameter out.
//!
//! What the types cannot check: that `assume_at` is given the
//! coordinates of the site it names; that two fixes of a moving site are
//! used at their own instants (a `Column<Ned<Ship>>` from the fix at t₁
//! is accepted by the local level of the fix at t₂); and that a fixed
//! site's constants are right.
//!
//! ```
//! use hassenpflug::Point;
//! use hassenpflug_frames::{Ecef, Geodetic, LocalLevel, Ned};
//! hassenpflug_frames::site! {
//!     /// The tower, fixed where it stands.
//!     pub Tower = "tower" at (52.0, 4.5, 10.0);
//! }
//! let tower = LocalLevel::<Tower>::fixed();
//! let aircraft: Point<Ecef> = Geodetic::try_from_degrees(52.01, 4.51, 300.0)?.to_ecef();
//! let seen: Point<Ned<Tower>> = tower.ned_of(aircraft);
//! let [north, east, down] = seen.to_array();
//! assert!((north - 1113.0).abs() < 1.0 && (east - 686.0).abs() < 1.0 && down < -280.0);
//! let look = tower.try_look_at(aircraft)?;
//! assert!((look.azimuth().to_degrees() - 31.6).abs() < 0.1); // north-north-east
//! assert!((tower.point_at(look) - aircraft).norm() < 1e-8);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use core::f64::consts::{FRAC_PI_2, TAU};
use core::fmt;
use core::marker::PhantomData;

use hassenpflug::{Column, Point, Pose, Transform};
use num_traits::Float;

use crate::earth::Ecef;
use crate::geodetic::Geodetic;
use crate::local::{Enu, Ned, RunTimeSite, Site};

/// A site whose coordinates are constants of its type: declare one with
/// [`site!`](crate::site!)`{ pub Tower = "tower" at (lat°, lon°, h m); }`.
///
/// Its [`POSITION`](Self::POSITION) is a checked [`Geodetic`] (the macro
/// checks it when the crate compiles), so every fixed site has a local
/// level, [`LocalLevel::fixed`].
pub trait FixedSite: Site<Coordinates = crate::local::Constant> {
    /// Where the site is: its latitude, longitude and height.
    const POSITION: Geodetic;
}

/// The local level of site `S`: its coordinates, its origin O_S in ECEF
/// and its NED axes, E^ecef_ned. Everything between ECEF and `Ned<S>` or
/// `Enu<S>` is a method here.
///
/// | method | result |
/// |---|---|
/// | [`fixed`](Self::fixed) | the local level of a [`FixedSite`] |
/// | [`assume_at`](Self::assume_at) | the local level of a run-time site (the escape hatch) |
/// | [`geodetic`](Self::geodetic), [`origin`](Self::origin) | the site's coordinates, r̄^ecef_{O_S} |
/// | [`ecef_from_ned`](Self::ecef_from_ned), [`ned_from_ecef`](Self::ned_from_ecef) | E^ecef_ned, E^ned_ecef (for vectors) |
/// | [`ecef_from_enu`](Self::ecef_from_enu), [`enu_from_ecef`](Self::enu_from_ecef) | E^ecef_enu, E^enu_ecef |
/// | [`pose_ned`](Self::pose_ned), [`pose_enu`](Self::pose_enu) | X^ecef_ned, X^ecef_enu (for points) |
/// | [`ned_of`](Self::ned_of), [`ecef_of_ned`](Self::ecef_of_ned) | r̄^ned_P ↔ r̄^ecef_P |
/// | [`enu_of`](Self::enu_of), [`ecef_of_enu`](Self::ecef_of_enu) | r̄^enu_P ↔ r̄^ecef_P |
/// | [`try_look_at`](Self::try_look_at), [`point_at`](Self::point_at) | azimuth, elevation and range ↔ r̄^ecef_P |
///
/// Accuracy (`frames/tests/sites.rs`: 200 sites, both poles and the
/// antimeridian among them, 50 points each up to 100 km across and 1000 km
/// up; 100 sites for the azimuth round trip): NED or ENU → ECEF → back
/// within 1 nm (measured 0.84 nm: the rounding of the ECEF elements, half
/// a unit in their last place, 0.47 nm each, is all that is left); ECEF →
/// NED → ECEF within 1 nm (0.04 nm); ECEF → azimuth, elevation and range
/// → ECEF within 1 nm (0.07 nm). Prefer [`ned_of`](Self::ned_of) to
/// `pose_ned().inverse() *`: the inverse pose subtracts two products of
/// 6·10⁶ m, each rounded by up to about 2 nm, and is within 5 nm
/// (measured 2.2 nm).
pub struct LocalLevel<S> {
    geodetic: Geodetic,
    origin: Point<Ecef>,
    ecef_from_ned: Transform<Ecef, Ned<S>>,
}

impl<S> Clone for LocalLevel<S> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<S> Copy for LocalLevel<S> {}

impl<S> PartialEq for LocalLevel<S> {
    fn eq(&self, other: &Self) -> bool {
        self.geodetic == other.geodetic
    }
}

impl<S: Site> fmt::Debug for LocalLevel<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("LocalLevel")
            .field("site", &S::NAME)
            .field("geodetic", &self.geodetic)
            .finish()
    }
}

impl<S: FixedSite> LocalLevel<S> {
    /// The local level of the fixed site `S`, at its [`FixedSite::POSITION`].
    #[must_use]
    pub fn fixed() -> Self {
        Self::build(S::POSITION)
    }
}

impl<S: RunTimeSite> LocalLevel<S> {
    /// The local level of site `S` at `position`: the escape hatch that
    /// binds a site known at run time to its coordinates. You promise that
    /// `position` is where `S` is (for a moving site, where it is now);
    /// the types cannot check it. A [`FixedSite`] has
    /// [`fixed`](Self::fixed) instead.
    #[must_use]
    pub fn assume_at(position: Geodetic) -> Self {
        Self::build(position)
    }
}

impl<S: Site> LocalLevel<S> {
    fn build(geodetic: Geodetic) -> Self {
        let (sp, cp) = Float::sin_cos(geodetic.latitude());
        let (sl, cl) = Float::sin_cos(geodetic.longitude());
        Self {
            geodetic,
            origin: geodetic.to_ecef(),
            ecef_from_ned: Transform::from_rows_unchecked([
                [-sp * cl, -sl, -cp * cl],
                [-sp * sl, cl, -cp * sl],
                [cp, 0.0, -sp],
            ]),
        }
    }

    /// The site's latitude, longitude and height.
    #[must_use]
    pub fn geodetic(&self) -> Geodetic {
        self.geodetic
    }

    /// r̄^ecef_{O_S}: the site's origin in ECEF, [`Geodetic::to_ecef`] of
    /// its coordinates.
    #[must_use]
    pub fn origin(&self) -> Point<Ecef> {
        self.origin
    }

    /// E^ecef_ned: the NED axes of the site in ECEF, for vectors (a
    /// velocity, a direction). Its columns are north, east and down:
    ///
    /// ```text
    /// [ −sin φ cos λ   −sin λ   −cos φ cos λ ]
    /// [ −sin φ sin λ    cos λ   −cos φ sin λ ]
    /// [  cos φ            0     −sin φ       ]
    /// ```
    ///
    /// ```
    /// use hassenpflug::Column;
    /// use hassenpflug_frames::{Ecef, LocalLevel, Ned};
    /// hassenpflug_frames::site! { pub Gulf = "gulf" at (0.0, 0.0, 0.0); }
    /// let down: Column<Ecef> = LocalLevel::<Gulf>::fixed().ecef_from_ned()
    ///     * Column::<Ned<Gulf>>::new(0.0, 0.0, 1.0);
    /// assert_eq!(down.to_array(), [-1.0, 0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn ecef_from_ned(&self) -> Transform<Ecef, Ned<S>> {
        self.ecef_from_ned
    }

    /// E^ned_ecef = [E^ecef_ned]ᵀ.
    #[must_use]
    pub fn ned_from_ecef(&self) -> Transform<Ned<S>, Ecef> {
        self.ecef_from_ned.transpose()
    }

    /// E^ecef_enu = E^ecef_ned · E^ned_enu: columns east, north and up,
    ///
    /// ```text
    /// [ −sin λ   −sin φ cos λ   cos φ cos λ ]
    /// [  cos λ   −sin φ sin λ   cos φ sin λ ]
    /// [    0        cos φ         sin φ     ]
    /// ```
    ///
    /// (exact: E^ned_enu permutes columns and changes a sign).
    #[must_use]
    pub fn ecef_from_enu(&self) -> Transform<Ecef, Enu<S>> {
        self.ecef_from_ned * Ned::FROM_ENU
    }

    /// E^enu_ecef = [E^ecef_enu]ᵀ.
    #[must_use]
    pub fn enu_from_ecef(&self) -> Transform<Enu<S>, Ecef> {
        self.ecef_from_enu().transpose()
    }

    /// X^ecef_ned = (E^ecef_ned, r̄^ecef_{O_S}): the site's NED frame as a
    /// pose in ECEF, for points; `pose_ned() * r̄^ned_P` is r̄^ecef_P.
    #[must_use]
    pub fn pose_ned(&self) -> Pose<Ecef, Ned<S>> {
        Pose::new(self.ecef_from_ned, self.origin)
    }

    /// X^ecef_enu = (E^ecef_enu, r̄^ecef_{O_S}).
    #[must_use]
    pub fn pose_enu(&self) -> Pose<Ecef, Enu<S>> {
        Pose::new(self.ecef_from_enu(), self.origin)
    }

    /// r̄^ned_P = E^ned_ecef · (r̄^ecef_P − r̄^ecef_{O_S}): where the point is,
    /// seen from the site. The difference is formed first, so a point near
    /// the site keeps the digits of its ECEF coordinates (each within half
    /// a unit in its last place, 0.47 nm at the Earth's radius). NaN in,
    /// NaN out.
    #[must_use]
    pub fn ned_of(&self, p: Point<Ecef>) -> Point<Ned<S>> {
        Point::from_column(self.ned_from_ecef() * (p - self.origin))
    }

    /// r̄^ecef_P = E^ecef_ned · r̄^ned_P + r̄^ecef_{O_S}.
    #[must_use]
    pub fn ecef_of_ned(&self, p: Point<Ned<S>>) -> Point<Ecef> {
        self.origin + self.ecef_from_ned * p.to_column()
    }

    /// r̄^enu_P = E^enu_ecef · (r̄^ecef_P − r̄^ecef_{O_S}).
    #[must_use]
    pub fn enu_of(&self, p: Point<Ecef>) -> Point<Enu<S>> {
        Point::from_column(self.enu_from_ecef() * (p - self.origin))
    }

    /// r̄^ecef_P = E^ecef_enu · r̄^enu_P + r̄^ecef_{O_S}.
    #[must_use]
    pub fn ecef_of_enu(&self, p: Point<Enu<S>>) -> Point<Ecef> {
        self.origin + self.ecef_from_enu() * p.to_column()
    }

    /// Azimuth, elevation and range of the point `p` from the site:
    /// [`AzElRange::try_from_enu`] of [`enu_of`](Self::enu_of)`(p)`.
    ///
    /// # Errors
    /// As [`AzElRange::try_from_enu`]: a NaN or infinite ECEF element, or a
    /// range that overflows.
    pub fn try_look_at(&self, p: Point<Ecef>) -> Result<AzElRange<S>, AzElRangeError> {
        AzElRange::try_from_enu(self.enu_of(p))
    }

    /// The ECEF position of the point at `look` from the site:
    /// [`ecef_of_enu`](Self::ecef_of_enu) of [`AzElRange::to_enu`].
    #[must_use]
    pub fn point_at(&self, look: AzElRange<S>) -> Point<Ecef> {
        self.ecef_of_enu(look.to_enu())
    }
}

/// Azimuth α, elevation β and range ρ of a point from site `S`, in its
/// local level (see the [module](self) for the equations): α clockwise
/// from north seen from above, radians; β above the horizontal, radians;
/// ρ metres.
///
/// Azimuth, elevation and range → ENU → back: each angle within 4 ε
/// (relative to max(|angle|, 1); measured 1.0 ε) and the range within
/// 4 ε relative (1.82 ε), over 10⁵ cases with the zenith and the horizon
/// (`frames/tests/sites.rs`), wherever the ENU elements are normal
/// numbers. At any range, each element keeps up to 2⁻¹⁰⁷⁴ m of absolute
/// rounding, so the bounds are 4 ε + 4 · 2⁻¹⁰⁷⁴/(ρ cos β) for the
/// azimuth, 4 ε + 4 · 2⁻¹⁰⁷⁴/ρ for the elevation and 4 ερ + 4 · 2⁻¹⁰⁷⁴
/// for the range: at ρ = 10⁻³¹⁵ m the azimuth comes back 1.2 · 10⁷ ε off
/// (`az_el_range_round_trips_at_every_scale`, ranges from 10⁻³²³ to
/// 1.6 · 10³⁰⁸ m). Within 4 ε of the largest finite number, the ENU
/// point's norm can round past it, and `try_from_enu` answers
/// [`AzElRangeError::Range`] with infinity.
///
/// ```
/// use core::f64::consts::FRAC_PI_4;
/// use hassenpflug::Point;
/// use hassenpflug_frames::site::AzElRange;
/// use hassenpflug_frames::Enu;
/// hassenpflug_frames::site! { pub Pad = "pad"; }
/// // 100 m east and 100 m up: azimuth 90°, elevation 45°, range 100√2 m.
/// let look = AzElRange::try_from_enu(Point::<Enu<Pad>>::new(100.0, 0.0, 100.0))?;
/// assert!((look.azimuth() - 2.0 * FRAC_PI_4).abs() <= 4.0 * f64::EPSILON);
/// assert!((look.elevation() - FRAC_PI_4).abs() <= 4.0 * f64::EPSILON);
/// assert!((look.range() - 100.0 * 2f64.sqrt()).abs() <= 1e-13);
/// # Ok::<(), hassenpflug_frames::site::AzElRangeError>(())
/// ```
pub struct AzElRange<S> {
    azimuth: f64,
    elevation: f64,
    range: f64,
    site: PhantomData<fn() -> S>,
}

impl<S> Clone for AzElRange<S> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<S> Copy for AzElRange<S> {}

impl<S> PartialEq for AzElRange<S> {
    fn eq(&self, other: &Self) -> bool {
        (self.azimuth, self.elevation, self.range) == (other.azimuth, other.elevation, other.range)
    }
}

impl<S: Site> fmt::Debug for AzElRange<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("AzElRange")
            .field("site", &S::NAME)
            .field("azimuth", &self.azimuth)
            .field("elevation", &self.elevation)
            .field("range", &self.range)
            .finish()
    }
}

/// Prints `az 45°, el 10°, range 1200 m from tower`; the formatter's
/// precision applies to the degrees and the metres.
impl<S: Site> fmt::Display for AzElRange<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("az ")?;
        fmt::Display::fmt(&self.azimuth.to_degrees(), f)?;
        f.write_str("°, el ")?;
        fmt::Display::fmt(&self.elevation.to_degrees(), f)?;
        f.write_str("°, range ")?;
        fmt::Display::fmt(&self.range, f)?;
        write!(f, " m from {}", S::NAME)
    }
}

/// Why numbers are not an azimuth, elevation and range, or a point has
/// none.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum AzElRangeError {
    /// The azimuth (radians) is NaN or infinite.
    Azimuth(f64),
    /// The elevation (radians) is NaN or outside [−π/2, π/2].
    Elevation(f64),
    /// The range (metres) is NaN, negative or infinite (for a point, its
    /// distance overflows).
    Range(f64),
    /// The local position's element `index` (from 0) is NaN or infinite.
    NotFinite {
        /// The first offending element.
        index: usize,
    },
}

impl fmt::Display for AzElRangeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Azimuth(x) => write!(f, "not an azimuth: {x} rad is not finite"),
            Self::Elevation(x) => write!(
                f,
                "not an elevation: {x} rad is NaN or outside [−π/2, π/2]"
            ),
            Self::Range(x) => write!(f, "not a range: {x} m is NaN, negative or infinite"),
            Self::NotFinite { index } => write!(
                f,
                "no azimuth, elevation and range: element {index} of the position is NaN or infinite"
            ),
        }
    }
}

impl core::error::Error for AzElRangeError {}

impl<S> AzElRange<S> {
    /// The azimuth α, radians: clockwise from north, seen from above.
    /// [`try_from_enu`](Self::try_from_enu) gives it in [0, 2π).
    #[must_use]
    pub fn azimuth(&self) -> f64 {
        self.azimuth
    }

    /// The elevation β above the local horizontal, radians, in [−π/2, π/2].
    #[must_use]
    pub fn elevation(&self) -> f64 {
        self.elevation
    }

    /// The range ρ, metres, ≥ 0.
    #[must_use]
    pub fn range(&self) -> f64 {
        self.range
    }

    /// Azimuth, elevation and range as given.
    ///
    /// # Errors
    /// [`AzElRangeError::Azimuth`] for a NaN or infinite azimuth (any
    /// finite one is kept as it is), [`AzElRangeError::Elevation`] outside
    /// [−π/2, π/2] (the `f64` nearest π/2 is accepted),
    /// [`AzElRangeError::Range`] for a NaN, negative or infinite range.
    pub fn try_new(azimuth: f64, elevation: f64, range: f64) -> Result<Self, AzElRangeError> {
        if !azimuth.is_finite() {
            return Err(AzElRangeError::Azimuth(azimuth));
        }
        if !(-FRAC_PI_2..=FRAC_PI_2).contains(&elevation) {
            return Err(AzElRangeError::Elevation(elevation));
        }
        if !(range >= 0.0 && range.is_finite()) {
            return Err(AzElRangeError::Range(range));
        }
        Ok(Self {
            azimuth,
            elevation,
            range,
            site: PhantomData,
        })
    }

    /// As [`try_new`](Self::try_new), in degrees, degrees and metres.
    ///
    /// # Errors
    /// As [`try_new`](Self::try_new); ±90° of elevation is accepted.
    pub fn try_from_degrees(
        azimuth: f64,
        elevation: f64,
        range: f64,
    ) -> Result<Self, AzElRangeError> {
        let el = if Float::abs(elevation) == 90.0 {
            Float::copysign(FRAC_PI_2, elevation)
        } else {
            elevation.to_radians()
        };
        Self::try_new(azimuth.to_radians(), el, range)
    }

    /// Azimuth, elevation and range of the ENU position `p`:
    /// α = atan2(e, n) in [0, 2π), β = atan2(u, √(e² + n²)), ρ = ‖r̄^enu‖.
    ///
    /// Straight up or down (e = n = 0) the azimuth is 0, and at the site
    /// itself (ρ = 0) the elevation is 0 too: any angle names that point,
    /// and [`to_enu`](Self::to_enu) gives it back.
    ///
    /// # Errors
    /// [`AzElRangeError::NotFinite`] for a NaN or infinite element;
    /// [`AzElRangeError::Range`] if the distance overflows (elements
    /// beyond about 10³⁰⁸ m).
    pub fn try_from_enu(p: Point<Enu<S>>) -> Result<Self, AzElRangeError> {
        let [e, n, u] = p.to_array();
        if let Some(index) = [e, n, u].iter().position(|x| !x.is_finite()) {
            return Err(AzElRangeError::NotFinite { index });
        }
        let range = p.to_column().norm();
        if !range.is_finite() {
            return Err(AzElRangeError::Range(range));
        }
        let horizontal = Float::hypot(e, n);
        let azimuth = Float::atan2(e, n);
        // atan2 gives (−π, π]; a negative azimuth moved up by 2π can round
        // to 2π itself, which is north again.
        let azimuth = if azimuth < 0.0 {
            azimuth + TAU
        } else {
            azimuth
        };
        let azimuth = if azimuth >= TAU { 0.0 } else { azimuth };
        Ok(Self {
            azimuth: azimuth + 0.0,
            elevation: Float::atan2(u, horizontal),
            range,
            site: PhantomData,
        })
    }

    /// Azimuth, elevation and range of the NED position `p`: as
    /// [`try_from_enu`](Self::try_from_enu) of (e, n, u) = (r̄₂, r̄₁, −r̄₃).
    ///
    /// # Errors
    /// As [`try_from_enu`](Self::try_from_enu), the index that of the NED element.
    pub fn try_from_ned(p: Point<Ned<S>>) -> Result<Self, AzElRangeError> {
        let [n, e, d] = p.to_array();
        Self::try_from_enu(Point::new(e, n, -d)).map_err(|error| match error {
            AzElRangeError::NotFinite { index } => AzElRangeError::NotFinite {
                index: [1, 0, 2][index],
            },
            other => other,
        })
    }

    /// r̄^enu = ρ (cos β sin α, cos β cos α, sin β).
    #[must_use]
    pub fn to_enu(&self) -> Point<Enu<S>> {
        let (sa, ca) = Float::sin_cos(self.azimuth);
        let (se, ce) = Float::sin_cos(self.elevation);
        let horizontal = self.range * ce;
        Point::new(horizontal * sa, horizontal * ca, self.range * se)
    }

    /// r̄^ned = ρ (cos β cos α, cos β sin α, −sin β).
    #[must_use]
    pub fn to_ned(&self) -> Point<Ned<S>> {
        let [e, n, u] = self.to_enu().to_array();
        Point::new(n, e, -u)
    }

    /// The unit line of sight in ENU, (cos β sin α, cos β cos α, sin β).
    #[must_use]
    pub fn direction_enu(&self) -> Column<Enu<S>> {
        let (sa, ca) = Float::sin_cos(self.azimuth);
        let (se, ce) = Float::sin_cos(self.elevation);
        Column::new(ce * sa, ce * ca, se)
    }
}
