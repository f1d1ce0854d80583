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

use core::fmt;

use hassenpflug::{Point, Pose, Transform};
use num_traits::Float;

use crate::earth::Ecef;
use crate::geodetic::Geodetic;
use crate::local::{Enu, Ned, RunTimeSite, Site};
use crate::look::{AzElRange, AzElRangeError};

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

    /// Azimuth, elevation and range of the point `p` from the site, in its
    /// ENU base (azimuth from north towards east, elevation above the
    /// horizontal): [`AzElRange::try_from_point`] of
    /// [`enu_of`](Self::enu_of)`(p)`. `AzElRange<Ned<S>>::from` gives the
    /// same look in NED.
    ///
    /// # Errors
    /// As [`AzElRange::try_from_point`]: a NaN or infinite ECEF element, or a
    /// range that overflows.
    pub fn try_look_at(&self, p: Point<Ecef>) -> Result<AzElRange<Enu<S>>, AzElRangeError> {
        AzElRange::try_from_point(self.enu_of(p))
    }

    /// The ECEF position of the point at `look` from the site:
    /// [`ecef_of_enu`](Self::ecef_of_enu) of [`AzElRange::to_point`].
    #[must_use]
    pub fn point_at(&self, look: AzElRange<Enu<S>>) -> Point<Ecef> {
        self.ecef_of_enu(look.to_point())
    }
}
