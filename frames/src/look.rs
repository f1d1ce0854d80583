//! Azimuth, elevation and range of a point in any frame whose look axes
//! are stated: a site's local level, a body, a camera, a gimbal, a radar
//! on a ship.
//!
//! A frame states three of its axes ([`LookAxes`]): **ahead** (azimuth
//! and elevation 0), **right** (azimuth +90°) and **up** (elevation
//! +90°), each a signed axis of the frame. With a, r, u the point's
//! components along them, azimuth α (from ahead, towards right, in
//! [0, 2π)), elevation β (towards up, in [−π/2, π/2]) and range ρ are
//!
//! <div class="math">
//! \alpha = \operatorname{atan2}(r, a), \quad
//! \beta = \operatorname{atan2}\left(u, \sqrt{a^2 + r^2}\right), \quad
//! \rho = \lVert\overline{x}\rVert;
//! </div>
//!
//! <div class="math">
//! (a, r, u) = \rho\,(\cos\beta\cos\alpha,\ \cos\beta\sin\alpha,\ \sin\beta).
//! </div>
//!
//! | frame | ahead | right | up | so the azimuth is |
//! |---|---|---|---|---|
//! | [`Enu<S>`](crate::Enu) | ē₂ (north) | ē₁ (east) | ē₃ | from north towards east |
//! | [`Ned<S>`](crate::Ned) | ē₁ (north) | ē₂ (east) | −ē₃ | from north towards east |
//! | [`Frd<B>`](crate::Frd) | ē₁ (forward) | ē₂ (right) | −ē₃ | from the nose towards the right wing |
//! | [`Flu<B>`](crate::Flu) | ē₁ (forward) | −ē₂ (right) | ē₃ | from forward towards the right |
//! | [`Optical<B>`](crate::Optical) | ē₃ (optical axis) | ē₁ (image right) | −ē₂ (image up) | from the optical axis towards image right |
//!
//! A frame of your own states its axes by implementing [`LookAxes`]; the
//! three must be three different axes with (ahead, right, −up)
//! right-handed, as north, east and down are, which is checked when a look
//! in that frame is first compiled. Azimuth, elevation and range are
//! tagged with the frame they are in: a gimbal's look is not the site's.
//!
//! ```
//! use hassenpflug::Point;
//! use hassenpflug_frames::{AzElRange, Frd};
//! hassenpflug_frames::body! { pub Ship = "ship"; }
//! // A contact 1 km ahead, 1 km to starboard and 100 m above the radar.
//! let contact = Point::<Frd<Ship>>::new(1000.0, 1000.0, -100.0);
//! let look = AzElRange::try_from_point(contact)?;
//! assert!((look.azimuth().to_degrees() - 45.0).abs() < 1e-12);
//! assert!(look.elevation() > 0.0);
//! assert!((look.to_point() - contact).norm() < 1e-12);
//! assert_eq!(format!("{look:.1}"), "az 45.0°, el 4.0°, range 1417.7 m in frd(ship)");
//! # Ok::<(), hassenpflug_frames::AzElRangeError>(())
//! ```

use core::f64::consts::{FRAC_PI_2, TAU};
use core::fmt;
use core::marker::PhantomData;

use hassenpflug::{Column, Frame, Point};
use num_traits::Float;

use crate::body::{Body, Flu, Frd, Optical};
use crate::local::{Enu, Ned, Site};

/// A signed axis of a frame: ē₁, ē₂, ē₃ or their opposites.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Along {
    /// ē₁.
    E1,
    /// ē₂.
    E2,
    /// ē₃.
    E3,
    /// −ē₁.
    MinusE1,
    /// −ē₂.
    MinusE2,
    /// −ē₃.
    MinusE3,
}

impl Along {
    /// The component, from 0.
    const fn index(self) -> usize {
        match self {
            Self::E1 | Self::MinusE1 => 0,
            Self::E2 | Self::MinusE2 => 1,
            Self::E3 | Self::MinusE3 => 2,
        }
    }

    /// +1 or −1, exact: a product with it only flips the sign.
    const fn sign(self) -> f64 {
        match self {
            Self::E1 | Self::E2 | Self::E3 => 1.0,
            _ => -1.0,
        }
    }

    /// The component of `x` along this axis.
    fn of(self, x: [f64; 3]) -> f64 {
        self.sign() * x[self.index()]
    }
}

/// Whether ahead, right and up are three axes with (ahead, right, −up)
/// right-handed: the permutation's parity times the signs.
const fn well_formed(ahead: Along, right: Along, up: Along) -> bool {
    let (a, r, u) = (ahead.index(), right.index(), up.index());
    if a == r || r == u || a == u {
        return false;
    }
    // An even permutation of (0, 1, 2) is a cyclic shift.
    let even = (a + 1) % 3 == r;
    let parity = if even { 1.0 } else { -1.0 };
    parity * ahead.sign() * right.sign() * -up.sign() > 0.0
}

/// A frame's look axes: which signed axis is ahead (azimuth 0), which is
/// right (azimuth +90°, clockwise from ahead seen from above) and which is
/// up (elevation +90°). The [module](self) lists the crate's frames.
///
/// ```
/// use hassenpflug_frames::look::{Along, LookAxes};
/// hassenpflug::frame! {
///     /// A turret: ē₁ along the barrel, ē₂ up, ē₃ to the right.
///     pub Turret = "turret";
/// }
/// impl LookAxes for Turret {
///     const AHEAD: Along = Along::E1;
///     const RIGHT: Along = Along::E3;
///     const UP: Along = Along::E2;
/// }
/// let look = hassenpflug_frames::AzElRange::try_from_point(
///     hassenpflug::Point::<Turret>::new(1.0, 0.0, 1.0))?;
/// assert!((look.azimuth().to_degrees() - 45.0).abs() < 1e-12);
/// # Ok::<(), hassenpflug_frames::AzElRangeError>(())
/// ```
///
/// Axes that are not three different ones, or not right-handed with
/// −up, do not compile where a look in the frame is formed:
///
/// ```compile_fail,E0080
/// use hassenpflug_frames::look::{Along, LookAxes};
/// hassenpflug::frame! { pub Bad = "bad"; }
/// impl LookAxes for Bad {
///     const AHEAD: Along = Along::E1;
///     const RIGHT: Along = Along::E2;
///     const UP: Along = Along::E3; // (ē₁, ē₂, −ē₃) is left-handed
/// }
/// let _ = hassenpflug_frames::AzElRange::try_from_point(hassenpflug::Point::<Bad>::new(1.0, 0.0, 0.0));
/// ```
pub trait LookAxes: Frame {
    /// The direction of azimuth 0 and elevation 0.
    const AHEAD: Along;
    /// The direction of azimuth +90° at elevation 0.
    const RIGHT: Along;
    /// The direction of elevation +90°.
    const UP: Along;
    /// Evaluated by every look in the frame: fails to compile for axes
    /// that are not well formed.
    #[doc(hidden)]
    const WELL_FORMED: () = assert!(
        well_formed(Self::AHEAD, Self::RIGHT, Self::UP),
        "LookAxes: ahead, right and up must be three different axes with (ahead, right, -up) right-handed"
    );
}

impl<S: Site> LookAxes for Enu<S> {
    const AHEAD: Along = Along::E2;
    const RIGHT: Along = Along::E1;
    const UP: Along = Along::E3;
}

impl<S: Site> LookAxes for Ned<S> {
    const AHEAD: Along = Along::E1;
    const RIGHT: Along = Along::E2;
    const UP: Along = Along::MinusE3;
}

impl<B: Body> LookAxes for Frd<B> {
    const AHEAD: Along = Along::E1;
    const RIGHT: Along = Along::E2;
    const UP: Along = Along::MinusE3;
}

impl<B: Body> LookAxes for Flu<B> {
    const AHEAD: Along = Along::E1;
    const RIGHT: Along = Along::MinusE2;
    const UP: Along = Along::E3;
}

impl<B: Body> LookAxes for Optical<B> {
    const AHEAD: Along = Along::E3;
    const RIGHT: Along = Along::E1;
    const UP: Along = Along::MinusE2;
}

/// Azimuth α, elevation β and range ρ of a point in frame `F`, by `F`'s
/// [`LookAxes`] (the [module](self) has the equations): α clockwise from
/// ahead seen from above, radians; β towards up, radians; ρ in the
/// frame's unit of length (metres for the crate's frames).
///
/// Azimuth, elevation and range → point → back: each angle within 4 ε
/// (relative to max(|angle|, 1); measured 1.0 ε) and the range within
/// 4 ε relative (1.82 ε), over 10⁵ cases with the zenith and the horizon
/// (`frames/tests/sites.rs`), wherever the point's elements are normal
/// numbers. At any range, each element keeps up to 2⁻¹⁰⁷⁴ of absolute
/// rounding, so the bounds are 4 ε + 4 · 2⁻¹⁰⁷⁴/(ρ cos β) for the
/// azimuth, 4 ε + 4 · 2⁻¹⁰⁷⁴/ρ for the elevation and 4 ερ + 4 · 2⁻¹⁰⁷⁴
/// for the range: at ρ = 10⁻³¹⁵ m the azimuth comes back 1.2 · 10⁷ ε off
/// (`az_el_range_round_trips_at_every_scale`, ranges from 10⁻³²³ to
/// 1.6 · 10³⁰⁸ m). Within 4 ε of the largest finite number, the point's
/// norm can round past it, and `try_from_point` answers
/// [`AzElRangeError::Range`] with infinity.
///
/// | method | result |
/// |---|---|
/// | [`try_new`](Self::try_new), [`try_from_degrees`](Self::try_from_degrees) | from the three numbers |
/// | [`try_from_point`](Self::try_from_point), [`to_point`](Self::to_point) | ↔ the point x̄^f |
/// | [`direction`](Self::direction) | the unit line of sight |
/// | [`azimuth`](Self::azimuth), [`elevation`](Self::elevation), [`range`](Self::range) | the numbers |
/// | `From<AzElRange<Ned<S>>>` for `AzElRange<Enu<S>>`, and back | the same look in the site's other base |
///
/// ```
/// use core::f64::consts::FRAC_PI_4;
/// use hassenpflug::Point;
/// use hassenpflug_frames::{AzElRange, Enu};
/// hassenpflug_frames::site! { pub Pad = "pad"; }
/// // 100 m east and 100 m up: azimuth 90°, elevation 45°, range 100√2 m.
/// let look = AzElRange::try_from_point(Point::<Enu<Pad>>::new(100.0, 0.0, 100.0))?;
/// assert!((look.azimuth() - 2.0 * FRAC_PI_4).abs() <= 4.0 * f64::EPSILON);
/// assert!((look.elevation() - FRAC_PI_4).abs() <= 4.0 * f64::EPSILON);
/// assert!((look.range() - 100.0 * 2f64.sqrt()).abs() <= 1e-13);
/// # Ok::<(), hassenpflug_frames::AzElRangeError>(())
/// ```
pub struct AzElRange<F> {
    azimuth: f64,
    elevation: f64,
    range: f64,
    frame: PhantomData<fn() -> F>,
}

impl<F> Clone for AzElRange<F> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<F> Copy for AzElRange<F> {}

impl<F> PartialEq for AzElRange<F> {
    fn eq(&self, other: &Self) -> bool {
        (self.azimuth, self.elevation, self.range) == (other.azimuth, other.elevation, other.range)
    }
}

impl<F: Frame> fmt::Debug for AzElRange<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("AzElRange")
            .field("frame", &F::NAME)
            .field("azimuth", &self.azimuth)
            .field("elevation", &self.elevation)
            .field("range", &self.range)
            .finish()
    }
}

/// Prints `az 45°, el 10°, range 1200 m in enu(tower)`; the formatter's
/// precision applies to the degrees and the metres.
impl<F: Frame> fmt::Display for AzElRange<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("az ")?;
        fmt::Display::fmt(&self.azimuth.to_degrees(), f)?;
        f.write_str("°, el ")?;
        fmt::Display::fmt(&self.elevation.to_degrees(), f)?;
        f.write_str("°, range ")?;
        fmt::Display::fmt(&self.range, f)?;
        write!(f, " m in {}", F::NAME)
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
    /// The range is NaN, negative or infinite (for a point, its distance
    /// overflows).
    Range(f64),
    /// The point's element `index` (from 0, in its frame's order) is NaN
    /// or infinite.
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

impl<F> AzElRange<F> {
    /// The azimuth α, radians: clockwise from ahead, seen from above.
    /// [`try_from_point`](Self::try_from_point) gives it in [0, 2π).
    #[must_use]
    pub fn azimuth(&self) -> f64 {
        self.azimuth
    }

    /// The elevation β towards up, radians, in [−π/2, π/2].
    #[must_use]
    pub fn elevation(&self) -> f64 {
        self.elevation
    }

    /// The range ρ, ≥ 0.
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
            frame: PhantomData,
        })
    }

    /// As [`try_new`](Self::try_new), in degrees, degrees and the range's
    /// unit.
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

    /// The azimuth, elevation and range in degrees, degrees and the range's
    /// unit.
    #[must_use]
    pub fn to_degrees(&self) -> [f64; 3] {
        [
            self.azimuth.to_degrees(),
            self.elevation.to_degrees(),
            self.range,
        ]
    }
}

impl<F: LookAxes> AzElRange<F> {
    /// Azimuth, elevation and range of the point `p` of frame `F`:
    /// α = atan2(r, a) in [0, 2π), β = atan2(u, √(a² + r²)), ρ = ‖x̄‖, with
    /// a, r, u its components ahead, right and up.
    ///
    /// Straight up or down (a = r = 0) the azimuth is 0, and at the origin
    /// (ρ = 0) the elevation is 0 too: any angle names that point, and
    /// [`to_point`](Self::to_point) gives it back.
    ///
    /// # Errors
    /// [`AzElRangeError::NotFinite`] for a NaN or infinite element (its
    /// index in `F`'s order); [`AzElRangeError::Range`] if the distance
    /// overflows (elements beyond about 10³⁰⁸).
    pub fn try_from_point(p: Point<F>) -> Result<Self, AzElRangeError> {
        let () = F::WELL_FORMED;
        let x = p.to_array();
        if let Some(index) = x.iter().position(|v| !v.is_finite()) {
            return Err(AzElRangeError::NotFinite { index });
        }
        let range = p.to_column().norm();
        if !range.is_finite() {
            return Err(AzElRangeError::Range(range));
        }
        let (ahead, right, up) = (F::AHEAD.of(x), F::RIGHT.of(x), F::UP.of(x));
        let horizontal = Float::hypot(ahead, right);
        let azimuth = Float::atan2(right, ahead);
        // atan2 gives (−π, π]; a negative azimuth moved up by 2π can round
        // to 2π itself, which is ahead again.
        let azimuth = if azimuth < 0.0 {
            azimuth + TAU
        } else {
            azimuth
        };
        let azimuth = if azimuth >= TAU { 0.0 } else { azimuth };
        Ok(Self {
            azimuth: azimuth + 0.0,
            elevation: Float::atan2(up, horizontal),
            range,
            frame: PhantomData,
        })
    }

    /// x̄^f with (a, r, u) = ρ (cos β cos α, cos β sin α, sin β) along
    /// ahead, right and up.
    #[must_use]
    pub fn to_point(&self) -> Point<F> {
        Point::from_array(self.along_axes(self.range))
    }

    /// The unit line of sight in `F`, (cos β cos α, cos β sin α, sin β)
    /// along ahead, right and up.
    #[must_use]
    pub fn direction(&self) -> Column<F> {
        Column::from_array(self.along_axes(1.0))
    }

    /// ρ (cos β cos α, cos β sin α, sin β) along ahead, right and up, as
    /// `F`'s components.
    fn along_axes(&self, range: f64) -> [f64; 3] {
        let () = F::WELL_FORMED;
        let (sa, ca) = Float::sin_cos(self.azimuth);
        let (se, ce) = Float::sin_cos(self.elevation);
        let horizontal = range * ce;
        let mut x = [0.0; 3];
        for (axis, value) in [
            (F::AHEAD, horizontal * ca),
            (F::RIGHT, horizontal * sa),
            (F::UP, range * se),
        ] {
            x[axis.index()] = axis.sign() * value;
        }
        x
    }
}

impl<F> AzElRange<F> {
    /// The same numbers tagged with frame g: only for two frames whose look
    /// axes are the same directions (a site's NED and ENU).
    fn same_look<G>(self) -> AzElRange<G> {
        AzElRange {
            azimuth: self.azimuth,
            elevation: self.elevation,
            range: self.range,
            frame: PhantomData,
        }
    }
}

/// The same look in the site's NED base: the numbers are the same.
impl<S: Site> From<AzElRange<Enu<S>>> for AzElRange<Ned<S>> {
    fn from(look: AzElRange<Enu<S>>) -> Self {
        look.same_look()
    }
}

/// The same look in the site's ENU base: the numbers are the same.
impl<S: Site> From<AzElRange<Ned<S>>> for AzElRange<Enu<S>> {
    fn from(look: AzElRange<Ned<S>>) -> Self {
        look.same_look()
    }
}
