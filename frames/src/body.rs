//! Body bases, [`Frd<B>`](Frd) and [`Flu<B>`](Flu), the camera's
//! [`Optical<B>`](Optical), the [`Body`]s they belong to, and the exact
//! transformations between them.
//!
//! A body base is tied to one rigid body: forward on one aircraft is not
//! forward on another, and two cameras on one rig see along two axes.
//! `Frd<B>` is the FRD base of body `B`, declared with
//! [`body!`](crate::body!), as sites are with [`site!`](crate::site!).
//! There is no default body. A camera is a body too: `Flu<C>` is its
//! `camera_link` base (ROS REP 103) and `Optical<C>` its optical base.
//!
//! Each constant is named after the notation and belongs to every body:
//! `Frd::<B>::FROM_FLU` is E^frd(b)_flu(b), which maps `Column<Flu<B>>` to
//! `Column<Frd<B>>`. They are signed permutations, exact in every
//! element, and their products are exact too:
//! `Frd::FROM_FLU * Flu::FROM_OPTICAL == Frd::FROM_OPTICAL` for one body.
//! Between two bodies there is no constant: E^frd(a)_frd(b) is an
//! attitude, data.
//!
//! ```
//! use hassenpflug::Column;
//! use hassenpflug_frames::{Flu, Frd, Optical};
//! hassenpflug_frames::body! {
//!     /// The front camera.
//!     pub Front = "front";
//! }
//! // The camera sees a point 10 m ahead, 2 m to its left.
//! let p_flu = Column::<Flu<Front>>::new(10.0, 2.0, 0.0);
//! let p_optical: Column<Optical<Front>> = Optical::FROM_FLU * p_flu;
//! assert_eq!(p_optical.to_array(), [-2.0, 0.0, 10.0]); // left of centre, depth 10 m
//! let p_frd: Column<Frd<Front>> = Frd::FROM_OPTICAL * p_optical;
//! assert_eq!(p_frd.to_array(), [10.0, -2.0, 0.0]);
//! assert_eq!(format!("{p_optical}"), "x̄^optical(front) = [-2, 0, 10]");
//! ```
//!
//! ```compile_fail,E0308
//! # use hassenpflug::Column;
//! # use hassenpflug_frames::Optical;
//! # hassenpflug_frames::body! { pub Left = "left"; pub Right = "right"; }
//! let seen_by_left = Column::<Optical<Left>>::new(0.1, 0.0, 4.0);
//! let _: Column<Optical<Right>> = seen_by_left; // another camera's axes
//! ```

use core::convert::Infallible;
use core::marker::PhantomData;

use hassenpflug::Transform;

/// A rigid body that owns body bases: `Frd<B>`, `Flu<B>` and `Optical<B>`
/// are the FRD, FLU and camera-optical bases of body `B`.
///
/// A body is a marker type, like a base; declare bodies with
/// [`body!`](crate::body!), which also writes the symbols below. Where a
/// body is and how it is turned is data: a [`Pose`](hassenpflug::Pose) or a
/// [`Transform`] between its bases and another's.
pub trait Body: 'static {
    /// The body's symbol, e.g. `"uav"`.
    const NAME: &'static str;
    /// The symbol of the body's FRD base, e.g. `"frd(uav)"`:
    /// [`Frame::NAME`](hassenpflug::Frame::NAME) of `Frd<Self>`.
    const FRD_NAME: &'static str;
    /// The symbol of the body's FLU base, e.g. `"flu(uav)"`.
    const FLU_NAME: &'static str;
    /// The symbol of the body's optical base, e.g. `"optical(uav)"`.
    const OPTICAL_NAME: &'static str;
}

/// Declares bodies (vehicles, cameras, sensors): uninhabited types that
/// implement [`Body`].
///
/// Each entry is `visibility Name = "symbol";` or `visibility Name;` (the
/// symbol then defaults to the type's name). The symbol must be a string
/// literal. The body's bases print as `frd(symbol)`, `flu(symbol)` and
/// `optical(symbol)`.
///
/// ```
/// use hassenpflug::Frame;
/// use hassenpflug_frames::{Body, Frd, Optical};
/// hassenpflug_frames::body! {
///     /// The lead aircraft.
///     pub Lead = "lead";
///     /// The wingman (symbol "Wingman").
///     pub Wingman;
/// }
/// assert_eq!(Lead::NAME, "lead");
/// assert_eq!(<Frd<Lead>>::NAME, "frd(lead)");
/// assert_eq!(<Optical<Wingman>>::NAME, "optical(Wingman)");
/// ```
#[macro_export]
macro_rules! body {
    () => {};
    (@declare [$($attrs:tt)*] $vis:vis $name:ident, $symbol:expr) => {
        $($attrs)*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
        $vis enum $name {}
        impl $crate::Body for $name {
            const NAME: &'static str = $symbol;
            const FRD_NAME: &'static str = ::core::concat!("frd(", $symbol, ")");
            const FLU_NAME: &'static str = ::core::concat!("flu(", $symbol, ")");
            const OPTICAL_NAME: &'static str = ::core::concat!("optical(", $symbol, ")");
        }
    };
    ($(#[$attr:meta])* $vis:vis $name:ident = $symbol:literal; $($rest:tt)*) => {
        $crate::body! { @declare [$(#[$attr])*] $vis $name, $symbol }
        $crate::body! { $($rest)* }
    };
    ($(#[$attr:meta])* $vis:vis $name:ident; $($rest:tt)*) => {
        $crate::body! { @declare [$(#[$attr])*] $vis $name, ::core::stringify!($name) }
        $crate::body! { $($rest)* }
    };
}

/// Body `B`, Forward-Right-Down (aerospace; ISO 1151, LN 9300):
///
/// - ē_1 forward, along the body's longitudinal axis (the nose);
/// - ē_2 right (the starboard wing);
/// - ē_3 down, completing the right-handed base.
///
/// Coincides with a site's [`Ned`](crate::Ned) at zero yaw, pitch and roll.
pub enum Frd<B> {
    #[doc(hidden)]
    Never(Infallible, PhantomData<fn() -> B>),
}

/// Body `B`, Forward-Left-Up (ROS REP 103 "base_link", ISO 8855 vehicle
/// axes; a camera's "camera_link"):
///
/// - ē_1 forward;
/// - ē_2 left;
/// - ē_3 up.
///
/// Coincides with a site's [`Enu`](crate::Enu) when the body faces east,
/// level.
pub enum Flu<B> {
    #[doc(hidden)]
    Never(Infallible, PhantomData<fn() -> B>),
}

/// Camera `B`'s optical base (ROS REP 103 "_optical" frames, OpenCV, the
/// pinhole model's image coordinates):
///
/// - ē_1 right in the image (increasing pixel column u);
/// - ē_2 down in the image (increasing pixel row v);
/// - ē_3 forward, along the optical axis (depth).
///
/// A point at x̄^optical = (x, y, z) with z > 0 images at
/// (u, v) = (f_x x/z + c_x, f_y y/z + c_y). The camera's body base is
/// [`Flu<B>`](Flu) (REP 103) with ē_1 along the optical axis.
pub enum Optical<B> {
    #[doc(hidden)]
    Never(Infallible, PhantomData<fn() -> B>),
}

crate::owned_base!(Frd, Body, FRD_NAME);
crate::owned_base!(Flu, Body, FLU_NAME);
crate::owned_base!(Optical, Body, OPTICAL_NAME);

/// The rows of a signed permutation matrix.
type Rows = [[f64; 3]; 3];

const FRD_FLU: Rows = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
const FLU_OPTICAL: Rows = [[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]];
const OPTICAL_FLU: Rows = [[0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]];
const FRD_OPTICAL: Rows = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
const OPTICAL_FRD: Rows = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]];

impl<B: Body> Frd<B> {
    /// E^frd_flu of one body: FLU components to FRD components, exact; a
    /// half turn about the forward axis.
    ///
    /// ```text
    /// [ 1  0  0 ]   forward = forward
    /// [ 0 −1  0 ]   right   = −left
    /// [ 0  0 −1 ]   down    = −up
    /// ```
    ///
    /// It is its own inverse, [`Flu::FROM_FRD`].
    pub const FROM_FLU: Transform<Frd<B>, Flu<B>> = Transform::from_rows_unchecked(FRD_FLU);

    /// E^frd_optical of one body: optical components to FRD components,
    /// exact; E^frd_flu · E^flu_optical.
    ///
    /// ```text
    /// [ 0  0  1 ]   forward = optical z
    /// [ 1  0  0 ]   right   = optical x
    /// [ 0  1  0 ]   down    = optical y
    /// ```
    pub const FROM_OPTICAL: Transform<Frd<B>, Optical<B>> =
        Transform::from_rows_unchecked(FRD_OPTICAL);
}

impl<B: Body> Flu<B> {
    /// E^flu_frd of one body: FRD components to FLU components, exact.
    ///
    /// ```text
    /// [ 1  0  0 ]   forward = forward
    /// [ 0 −1  0 ]   left    = −right
    /// [ 0  0 −1 ]   up      = −down
    /// ```
    pub const FROM_FRD: Transform<Flu<B>, Frd<B>> = Transform::from_rows_unchecked(FRD_FLU);

    /// E^flu_optical of one camera: optical components to FLU components,
    /// exact. Its columns are the optical axes in FLU: x right = −ē_2,
    /// y down = −ē_3, z forward = ē_1.
    ///
    /// ```text
    /// [  0  0  1 ]   forward = optical z
    /// [ −1  0  0 ]   left    = −optical x
    /// [  0 −1  0 ]   up      = −optical y
    /// ```
    ///
    /// This is REP 103's `camera_link` → `camera_optical_frame`: yaw −90°,
    /// pitch 0, roll −90° (R̄ = R̄(−90° ē_3) · R̄(−90° ē_1)).
    pub const FROM_OPTICAL: Transform<Flu<B>, Optical<B>> =
        Transform::from_rows_unchecked(FLU_OPTICAL);
}

impl<B: Body> Optical<B> {
    /// E^optical_flu = [E^flu_optical]ᵀ of one camera: FLU components to
    /// optical components, exact.
    ///
    /// ```text
    /// [ 0 −1  0 ]   optical x (right)   = −left
    /// [ 0  0 −1 ]   optical y (down)    = −up
    /// [ 1  0  0 ]   optical z (forward) = forward
    /// ```
    pub const FROM_FLU: Transform<Optical<B>, Flu<B>> = Transform::from_rows_unchecked(OPTICAL_FLU);

    /// E^optical_frd = [E^frd_optical]ᵀ of one camera: FRD components to
    /// optical components, exact.
    ///
    /// ```text
    /// [ 0  1  0 ]   optical x (right)   = right
    /// [ 0  0  1 ]   optical y (down)    = down
    /// [ 1  0  0 ]   optical z (forward) = forward
    /// ```
    pub const FROM_FRD: Transform<Optical<B>, Frd<B>> = Transform::from_rows_unchecked(OPTICAL_FRD);
}
