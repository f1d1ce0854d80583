//! A catalogue of conventional bases for [`hassenpflug`], each with its axis
//! convention written down, their exact relations, and the Earth: so that a
//! NED/ENU or FRD/FLU mix-up, the north of one airfield used at another, or
//! one camera's axes used for another's, is a compile error.
//!
//! | base | ē_1, ē_2, ē_3 | symbol |
//! |---|---|---|
//! | [`Ned<S>`](Ned) | north, east, down at site `S` | `ned`, `ned(site)` |
//! | [`Enu<S>`](Enu) | east, north, up at site `S` | `enu`, `enu(site)` |
//! | [`Frd<B>`](Frd) | forward, right, down of body `B` (aircraft) | `frd(body)` |
//! | [`Flu<B>`](Flu) | forward, left, up of body `B` (ROS, ISO 8855 vehicle) | `flu(body)` |
//! | [`Optical<B>`](Optical) | image right, image down, optical axis of camera `B` | `optical(body)` |
//! | [`Ecef`] | WGS 84 Earth-centred, Earth-fixed | `ecef` |
//! | [`Eci`] | ECEF turned back by the Earth rotation angle | `eci` |
//!
//! The relations:
//!
//! - exact constants between conventions, named as the notation reads:
//!   [`Ned::FROM_ENU`] is E^ned_enu, [`Frd::FROM_FLU`] is E^frd_flu, and
//!   [`Enu::FROM_NED`], [`Flu::FROM_FRD`], [`Flu::FROM_OPTICAL`],
//!   [`Optical::FROM_FLU`], [`Frd::FROM_OPTICAL`], [`Optical::FROM_FRD`],
//!   each between the bases of one site or one body;
//! - azimuth, elevation and range ([`AzElRange<F>`](AzElRange)) in any
//!   frame that states its look axes ([`LookAxes`]): a site's local level,
//!   a body, a camera, or a frame of your own;
//! - bodies ([`body!`]): each vehicle, camera or sensor owns its FRD, FLU
//!   and optical bases, so one aircraft's FRD velocity is not another's
//!   and one camera's point is not another camera's;
//! - sites with their origins ([`site`](mod@site)): a site's [`LocalLevel`] gives
//!   its NED and ENU frames as poses in ECEF, X^ecef_ned, the NED or ENU
//!   position of an ECEF point seen from the site and back, and azimuth,
//!   elevation and range; a site's coordinates are
//!   constants of its type ([`FixedSite`]) or bound at run time by a named
//!   escape hatch, and there is no default site;
//! - [`Geodetic`] ↔ ECEF on the WGS 84 ellipsoid: the height within 0.93 nm
//!   up to 10⁷ m (correctly rounded at 1199 of 1263 reference points, the
//!   others less than 10⁻²⁵ m further off), the latitude and the longitude
//!   within a unit in their last place (the latitude within 1.25 with
//!   `libm`, whose atan2 rounds a little worse);
//! - the Earth's rotation: [`earth::EARTH_ROTATION`], the angular velocity of
//!   ECEF relative to ECI, and [`earth::eci_from_ecef`] at an Earth rotation
//!   angle from [`earth::rotation_angle`].
//!
//! ```
//! use hassenpflug::{Column, Point};
//! use hassenpflug_frames::{Ecef, Geodetic, LocalLevel, Ned};
//! hassenpflug_frames::site! {
//!     /// The airfield, at 52° N, 4.5° E, on the ellipsoid.
//!     pub Airfield = "airfield" at (52.0, 4.5, 0.0);
//! }
//! let airfield = LocalLevel::<Airfield>::fixed();
//! // A vector turns: the wind, from the north.
//! let wind = Column::<Ned<Airfield>>::new(-5.0, 0.0, 0.0);
//! let wind_ecef: Column<Ecef> = airfield.ecef_from_ned() * wind;
//! assert!((wind_ecef.norm() - 5.0).abs() < 1e-14);
//! // A point moves too: 1 km north and 100 m up of the airfield.
//! let p = Point::<Ned<Airfield>>::new(1000.0, 0.0, -100.0);
//! let p_ecef: Point<Ecef> = airfield.ecef_of_ned(p);
//! let where_it_is = Geodetic::try_from_ecef(p_ecef)?;
//! assert!((where_it_is.height() - 100.08).abs() < 0.01); // the Earth curves away
//! assert!((airfield.ned_of(p_ecef) - p).norm() < 1e-9);
//! # Ok::<(), hassenpflug_frames::GeodeticError>(())
//! ```
//!
//! ## Features
//!
//! `std` (default) or `libm`, forwarded to `hassenpflug`:
//! `--no-default-features --features libm` builds for `no_std`.

#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![warn(clippy::must_use_candidate)]

/// `Frame`, and the traits `frame!` derives, for an uninhabited base that
/// is generic over its owner, a site or a body (derives would demand them
/// of the owner).
macro_rules! owned_base {
    ($base:ident, $owner:ident, $name:ident) => {
        impl<S: $owner> hassenpflug::Frame for $base<S> {
            const NAME: &'static str = S::$name;
        }

        impl<S> $base<S> {
            fn never(&self) -> ! {
                match *self {
                    Self::Never(never, _) => match never {},
                }
            }
        }

        impl<S> core::fmt::Debug for $base<S> {
            fn fmt(&self, _: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                self.never()
            }
        }

        impl<S> Clone for $base<S> {
            fn clone(&self) -> Self {
                *self
            }
        }

        impl<S> Copy for $base<S> {}

        impl<S> PartialEq for $base<S> {
            fn eq(&self, _: &Self) -> bool {
                self.never()
            }
        }

        impl<S> Eq for $base<S> {}

        impl<S> PartialOrd for $base<S> {
            fn partial_cmp(&self, other: &Self) -> Option<core::cmp::Ordering> {
                Some(self.cmp(other))
            }
        }

        impl<S> Ord for $base<S> {
            fn cmp(&self, _: &Self) -> core::cmp::Ordering {
                self.never()
            }
        }

        impl<S> core::hash::Hash for $base<S> {
            fn hash<H: core::hash::Hasher>(&self, _: &mut H) {
                self.never()
            }
        }
    };
}

pub(crate) use owned_base;

/// The README's example, run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

pub mod body;
mod dd;
pub mod earth;
mod geodetic;
pub mod local;
pub mod look;
#[cfg(feature = "serde")]
pub mod serde_impls;
pub mod site;

pub use body::{Body, Flu, Frd, Optical};
pub use earth::{Ecef, Eci};
pub use geodetic::{Geodetic, GeodeticError};
pub use local::{Enu, Ned, RunTimeSite, Site};
pub use look::{AzElRange, AzElRangeError, LookAxes};
pub use site::{FixedSite, LocalLevel};
