//! A catalogue of conventional bases for [`hassenpflug`], each with its axis
//! convention written down, their exact relations, and the Earth: so that a
//! NED/ENU or FRD/FLU mix-up, or the north of one airfield used at another,
//! is a compile error.
//!
//! | base | ē_1, ē_2, ē_3 | symbol |
//! |---|---|---|
//! | [`Ned<S>`](Ned) | north, east, down at site `S` | `ned`, `ned(site)` |
//! | [`Enu<S>`](Enu) | east, north, up at site `S` | `enu`, `enu(site)` |
//! | [`Frd`] | forward, right, down (aircraft body) | `frd` |
//! | [`Flu`] | forward, left, up (ROS body, ISO 8855 vehicle) | `flu` |
//! | [`Optical`] | image right, image down, optical axis (camera) | `optical` |
//! | [`Ecef`] | WGS 84 Earth-centred, Earth-fixed | `ecef` |
//! | [`Eci`] | ECEF turned back by the Earth rotation angle | `eci` |
//!
//! The relations:
//!
//! - exact constants between conventions, named as the notation reads:
//!   [`Ned::FROM_ENU`] is E^ned_enu, [`Frd::FROM_FLU`] is E^frd_flu, and
//!   [`Enu::FROM_NED`], [`Flu::FROM_FRD`], [`Flu::FROM_OPTICAL`],
//!   [`Optical::FROM_FLU`], [`Frd::FROM_OPTICAL`], [`Optical::FROM_FRD`];
//! - the local level at a point: [`Geodetic::ecef_from_ned`],
//!   [`Geodetic::ecef_from_enu`] and their transposes;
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
//! use hassenpflug::Column;
//! use hassenpflug_frames::{Ecef, Geodetic, Ned};
//! hassenpflug_frames::site! {
//!     /// The airfield.
//!     pub Airfield = "airfield";
//! }
//! let airfield = Geodetic::from_degrees(52.0, 4.5, 0.0)?;
//! let wind_ned = Column::<Ned<Airfield>>::new(-5.0, 0.0, 0.0); // from the north
//! let wind_ecef: Column<Ecef> = airfield.ecef_from_ned() * wind_ned;
//! assert!((wind_ecef.norm() - 5.0).abs() < 1e-14);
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

/// The README's example, run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

pub mod body;
mod dd;
pub mod earth;
mod geodetic;
pub mod local;

pub use body::{Flu, Frd, Optical};
pub use earth::{Ecef, Eci};
pub use geodetic::{Geodetic, GeodeticError};
pub use local::{Enu, Here, Ned, Site};
