//! Local-level bases, [`Ned`] and [`Enu`], and the [`Site`]s they belong to.
//!
//! A local-level base is tied to a point on the Earth: north at one airfield
//! is not north at another, so the NED bases of two sites are different
//! bases. `Ned<S>` is the NED base of site `S`, declared with
//! [`site!`](crate::site!). There is no default site: a program with one
//! site names it too, so that two parts of a program cannot share a site
//! by leaving the parameter out. Mixing sites is a compile error that
//! names both: "expected `Column<Ned<Tower>>`, found
//! `Column<Ned<Airfield>>`". Where a site is, and the conversions between
//! its bases and ECEF, are its [`LocalLevel`](crate::LocalLevel).
//!
//! ```
//! use hassenpflug::Column;
//! use hassenpflug_frames::{Enu, Ned};
//! hassenpflug_frames::site! {
//!     /// The airfield.
//!     pub Airfield = "airfield";
//! }
//! let v = Column::<Ned<Airfield>>::new(10.0, 0.0, -1.0);
//! let v_enu: Column<Enu<Airfield>> = Enu::FROM_NED * v;
//! assert_eq!(v_enu.to_array(), [0.0, 10.0, 1.0]);
//! assert_eq!(format!("{v}"), "x̄^ned(airfield) = [10, 0, -1]");
//! ```
//!
//! ```compile_fail,E0308
//! # use hassenpflug::Column;
//! # use hassenpflug_frames::Ned;
//! # hassenpflug_frames::site! { pub Airfield = "airfield"; pub Tower = "tower"; }
//! let there = Column::<Ned<Airfield>>::new(5.0, 5.0, 0.0);
//! let here: Column<Ned<Tower>> = there; // north at the airfield is not north here
//! ```
//!
//! The exact constants belong to every site: `Ned::FROM_ENU` takes its site
//! from the product it is in. Named on its own, write
//! `Ned::<Airfield>::FROM_ENU`; a bare `let e = Ned::FROM_ENU;` is "type
//! annotations needed".

use core::convert::Infallible;
use core::marker::PhantomData;

use hassenpflug::Transform;

/// A place on the Earth that owns local-level bases: `Ned<S>` and `Enu<S>`
/// are the NED and ENU bases of site `S`.
///
/// A site is a marker type, like a base; declare sites with
/// [`site!`](crate::site!), which also writes the symbols below. Where a
/// site is, is bound to it in its [`LocalLevel`](crate::LocalLevel): from
/// constants of its type for a [`FixedSite`](crate::FixedSite), or by the
/// named escape hatch [`LocalLevel::assume_at`](crate::LocalLevel::assume_at)
/// for a site known at run time. A site that moves (a ship's local level)
/// is still one site, rebound at each fix (the [`site`](mod@crate::site)
/// module says what the types cannot check).
pub trait Site: 'static {
    /// The site's symbol, e.g. `"airfield"`.
    const NAME: &'static str;
    /// The symbol of the site's NED base, e.g. `"ned(airfield)"`:
    /// [`Frame::NAME`](hassenpflug::Frame::NAME) of `Ned<Self>`.
    const NED_NAME: &'static str;
    /// The symbol of the site's ENU base, e.g. `"enu(airfield)"`.
    const ENU_NAME: &'static str;
    /// Where its coordinates come from: [`Constant`] for a
    /// [`FixedSite`](crate::FixedSite), [`RunTime`] for a [`RunTimeSite`].
    type Coordinates;
}

/// Declares sites: uninhabited types that implement [`Site`], and with
/// coordinates, [`FixedSite`](crate::FixedSite).
///
/// Each entry is `visibility Name = "symbol";` or `visibility Name;` (the
/// symbol then defaults to the type's name), optionally followed by
/// `at (latitude°, longitude°, height m)` before the `;`: a fixed site,
/// whose coordinates are checked when the crate compiles (a latitude
/// beyond ±90° or a coordinate that is not finite does not compile). The
/// symbol must be a string literal. The site's bases print as
/// `ned(symbol)` and `enu(symbol)`.
///
/// ```
/// use hassenpflug::Frame;
/// use hassenpflug_frames::{FixedSite, Ned, Site};
/// hassenpflug_frames::site! {
///     /// The airfield, where it is.
///     pub Airfield = "airfield" at (52.0, 4.5, -4.0);
///     /// The control tower (symbol "Tower"), known at run time.
///     pub Tower;
/// }
/// assert_eq!(Airfield::NAME, "airfield");
/// assert_eq!(<Ned<Airfield>>::NAME, "ned(airfield)");
/// assert_eq!(<Ned<Tower>>::NAME, "ned(Tower)");
/// assert_eq!(Airfield::POSITION.height(), -4.0);
/// ```
///
/// ```compile_fail,E0080
/// hassenpflug_frames::site! { pub Nowhere = "nowhere" at (91.0, 0.0, 0.0); }
/// ```
#[macro_export]
macro_rules! site {
    () => {};
    (@fixed $name:ident ($lat:expr, $lon:expr, $h:expr)) => {
        impl $crate::FixedSite for $name {
            const POSITION: $crate::Geodetic = match $crate::Geodetic::try_from_degrees($lat, $lon, $h) {
                ::core::result::Result::Ok(position) => position,
                ::core::result::Result::Err(_) => ::core::panic!(::core::concat!(
                    "site ", ::core::stringify!($name),
                    ": not a position (latitude within ±90°, every coordinate finite)"
                )),
            };
        }
        // Evaluated where the site is declared, so that a bad position
        // fails to compile there, used or not.
        const _: $crate::Geodetic = <$name as $crate::FixedSite>::POSITION;
    };
    (@declare [$($attrs:tt)*] $vis:vis $name:ident = $symbol:literal, $coordinates:ident) => {
        $($attrs)*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
        $vis enum $name {}
        impl $crate::Site for $name {
            const NAME: &'static str = $symbol;
            const NED_NAME: &'static str = ::core::concat!("ned(", $symbol, ")");
            const ENU_NAME: &'static str = ::core::concat!("enu(", $symbol, ")");
            type Coordinates = $crate::local::$coordinates;
        }
    };
    (@declare [$($attrs:tt)*] $vis:vis $name:ident, $coordinates:ident) => {
        $($attrs)*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
        $vis enum $name {}
        impl $crate::Site for $name {
            const NAME: &'static str = ::core::stringify!($name);
            const NED_NAME: &'static str = ::core::concat!("ned(", ::core::stringify!($name), ")");
            const ENU_NAME: &'static str = ::core::concat!("enu(", ::core::stringify!($name), ")");
            type Coordinates = $crate::local::$coordinates;
        }
    };
    (@run_time $name:ident) => {
        impl $crate::RunTimeSite for $name {}
    };
    ($(#[$attr:meta])* $vis:vis $name:ident = $symbol:literal at ($lat:expr, $lon:expr, $h:expr $(,)?); $($rest:tt)*) => {
        $crate::site! { @declare [$(#[$attr])*] $vis $name = $symbol, Constant }
        $crate::site! { @fixed $name ($lat, $lon, $h) }
        $crate::site! { $($rest)* }
    };
    ($(#[$attr:meta])* $vis:vis $name:ident at ($lat:expr, $lon:expr, $h:expr $(,)?); $($rest:tt)*) => {
        $crate::site! { @declare [$(#[$attr])*] $vis $name, Constant }
        $crate::site! { @fixed $name ($lat, $lon, $h) }
        $crate::site! { $($rest)* }
    };
    ($(#[$attr:meta])* $vis:vis $name:ident = $symbol:literal; $($rest:tt)*) => {
        $crate::site! { @declare [$(#[$attr])*] $vis $name = $symbol, RunTime }
        $crate::site! { @run_time $name }
        $crate::site! { $($rest)* }
    };
    ($(#[$attr:meta])* $vis:vis $name:ident; $($rest:tt)*) => {
        $crate::site! { @declare [$(#[$attr])*] $vis $name, RunTime }
        $crate::site! { @run_time $name }
        $crate::site! { $($rest)* }
    };
}

/// The [`Site::Coordinates`] of a site declared with its coordinates: they
/// are constants of its type ([`FixedSite`](crate::FixedSite)), and its
/// local level is [`LocalLevel::fixed`](crate::LocalLevel::fixed), never
/// bound elsewhere.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Constant {}

/// The [`Site::Coordinates`] of a site declared without coordinates: its
/// position is known at run time ([`RunTimeSite`]) and bound to it by
/// [`LocalLevel::assume_at`](crate::LocalLevel::assume_at).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum RunTime {}

/// A site whose coordinates are known only at run time (read from a file,
/// or a ship's, which move): the only sites
/// [`LocalLevel::assume_at`](crate::LocalLevel::assume_at) binds.
/// [`site!`](crate::site!) implements it for a site declared without
/// `at (..)`. A site is this or a [`FixedSite`](crate::FixedSite), never
/// both: the two traits ask for different [`Site::Coordinates`].
#[diagnostic::on_unimplemented(
    message = "`{Self}` is a fixed site: its coordinates are constants of its type and cannot be rebound",
    label = "declared `at (..)` in `site!`",
    note = "use `LocalLevel::<{Self}>::fixed()`; a site known only at run time is declared without `at (..)`"
)]
pub trait RunTimeSite: Site<Coordinates = RunTime> {}

/// Local level, North-East-Down, at site `S`:
///
/// - ē_1 north: along the meridian, towards the north pole, in the plane
///   tangent to the WGS 84 ellipsoid;
/// - ē_2 east;
/// - ē_3 down: along the inward normal of the ellipsoid (geodetic, not
///   geocentric, down; not the plumb line either, which differs by the
///   deflection of the vertical, up to about 1′).
///
/// The base of aircraft navigation: a body's [`Frd`](crate::Frd) coincides
/// with it at zero yaw, pitch and roll. Its relation to ECEF is
/// [`LocalLevel::ecef_from_ned`](crate::LocalLevel::ecef_from_ned).
pub enum Ned<S> {
    #[doc(hidden)]
    Never(Infallible, PhantomData<fn() -> S>),
}

/// Local level, East-North-Up, at site `S`:
///
/// - ē_1 east;
/// - ē_2 north;
/// - ē_3 up: along the outward normal of the WGS 84 ellipsoid.
///
/// The base of surveying, of ROS (REP 103 "map"/"odom" frames) and of most
/// ground robotics: a body's [`Flu`](crate::Flu) coincides with it when the
/// body is level and faces east. Its relation to ECEF is
/// [`LocalLevel::ecef_from_enu`](crate::LocalLevel::ecef_from_enu).
pub enum Enu<S> {
    #[doc(hidden)]
    Never(Infallible, PhantomData<fn() -> S>),
}

crate::owned_base!(Ned, Site, NED_NAME);
crate::owned_base!(Enu, Site, ENU_NAME);

/// The signed permutation that swaps the first two axes and reverses the
/// third: E^ned_enu and E^enu_ned alike.
const SWAP_12_FLIP_3: [[f64; 3]; 3] = [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]];

impl<S: Site> Ned<S> {
    /// E^ned_enu: ENU components to NED components at the same site, exact.
    ///
    /// ```text
    /// [ 0  1  0 ]   north = north
    /// [ 1  0  0 ]   east  = east
    /// [ 0  0 −1 ]   down  = −up
    /// ```
    ///
    /// It is its own inverse and transpose, [`Enu::FROM_NED`].
    pub const FROM_ENU: Transform<Ned<S>, Enu<S>> = Transform::from_rows_unchecked(SWAP_12_FLIP_3);
}

impl<S: Site> Enu<S> {
    /// E^enu_ned: NED components to ENU components at the same site, exact.
    ///
    /// ```text
    /// [ 0  1  0 ]   east  = east
    /// [ 1  0  0 ]   north = north
    /// [ 0  0 −1 ]   up    = −down
    /// ```
    pub const FROM_NED: Transform<Enu<S>, Ned<S>> = Transform::from_rows_unchecked(SWAP_12_FLIP_3);
}
