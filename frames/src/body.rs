//! Body bases, [`Frd`] and [`Flu`], the camera's [`Optical`] base, and the
//! exact transformations between them.
//!
//! Each constant is named after the notation: `Frd::FROM_FLU` is E^frd_flu,
//! which maps `Column<Flu>` to `Column<Frd>`. They are signed permutations,
//! exact in every element, and their products are exact too:
//! `Frd::FROM_FLU * Flu::FROM_OPTICAL == Frd::FROM_OPTICAL`.
//!
//! ```
//! use hassenpflug::Column;
//! use hassenpflug_frames::{Flu, Frd, Optical};
//! // A camera looking forward sees a point 10 m ahead, 2 m to the left.
//! let p_flu = Column::<Flu>::new(10.0, 2.0, 0.0);
//! let p_optical: Column<Optical> = Optical::FROM_FLU * p_flu;
//! assert_eq!(p_optical.to_array(), [-2.0, 0.0, 10.0]); // left of centre, depth 10 m
//! let p_frd: Column<Frd> = Frd::FROM_OPTICAL * p_optical;
//! assert_eq!(p_frd.to_array(), [10.0, -2.0, 0.0]);
//! ```

use hassenpflug::Transform;

hassenpflug::frame! {
    /// Body, Forward-Right-Down (aerospace; ISO 1151, LN 9300):
    ///
    /// - ē_1 forward, along the body's longitudinal axis (the nose);
    /// - ē_2 right (the starboard wing);
    /// - ē_3 down, completing the right-handed base.
    ///
    /// Coincides with [`Ned`](crate::Ned) at zero yaw, pitch and roll.
    pub Frd = "frd";

    /// Body, Forward-Left-Up (ROS REP 103 "base_link", ISO 8855 vehicle
    /// axes):
    ///
    /// - ē_1 forward;
    /// - ē_2 left;
    /// - ē_3 up.
    ///
    /// Coincides with [`Enu`](crate::Enu) when the body faces east, level.
    pub Flu = "flu";

    /// Camera optical base (ROS REP 103 "_optical" frames, OpenCV, the
    /// pinhole model's image coordinates):
    ///
    /// - ē_1 right in the image (increasing pixel column u);
    /// - ē_2 down in the image (increasing pixel row v);
    /// - ē_3 forward, along the optical axis (depth).
    ///
    /// A point at x̄^optical = (x, y, z) with z > 0 images at
    /// (u, v) = (f_x x/z + c_x, f_y y/z + c_y). The camera's body base is
    /// [`Flu`] (REP 103) with ē_1 along the optical axis.
    pub Optical = "optical";
}

/// The rows of a signed permutation matrix.
type Rows = [[f64; 3]; 3];

const FRD_FLU: Rows = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
const FLU_OPTICAL: Rows = [[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]];
const OPTICAL_FLU: Rows = [[0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]];
const FRD_OPTICAL: Rows = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
const OPTICAL_FRD: Rows = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]];

impl Frd {
    /// E^frd_flu: FLU components to FRD components, exact; a half turn
    /// about the forward axis.
    ///
    /// ```text
    /// [ 1  0  0 ]   forward = forward
    /// [ 0 −1  0 ]   right   = −left
    /// [ 0  0 −1 ]   down    = −up
    /// ```
    ///
    /// It is its own inverse, [`Flu::FROM_FRD`].
    pub const FROM_FLU: Transform<Frd, Flu> = Transform::from_rows_unchecked(FRD_FLU);

    /// E^frd_optical: optical components to FRD components, exact;
    /// E^frd_flu · E^flu_optical.
    ///
    /// ```text
    /// [ 0  0  1 ]   forward = optical z
    /// [ 1  0  0 ]   right   = optical x
    /// [ 0  1  0 ]   down    = optical y
    /// ```
    pub const FROM_OPTICAL: Transform<Frd, Optical> = Transform::from_rows_unchecked(FRD_OPTICAL);
}

impl Flu {
    /// E^flu_frd: FRD components to FLU components, exact.
    ///
    /// ```text
    /// [ 1  0  0 ]   forward = forward
    /// [ 0 −1  0 ]   left    = −right
    /// [ 0  0 −1 ]   up      = −down
    /// ```
    pub const FROM_FRD: Transform<Flu, Frd> = Transform::from_rows_unchecked(FRD_FLU);

    /// E^flu_optical: optical components to FLU components, exact. Its
    /// columns are the optical axes in FLU: x right = −ē_2, y down = −ē_3,
    /// z forward = ē_1.
    ///
    /// ```text
    /// [  0  0  1 ]   forward = optical z
    /// [ −1  0  0 ]   left    = −optical x
    /// [  0 −1  0 ]   up      = −optical y
    /// ```
    ///
    /// This is REP 103's `camera_link` → `camera_optical_frame`: yaw −90°,
    /// pitch 0, roll −90° (R̄ = R̄(−90° ē_3) · R̄(−90° ē_1)).
    pub const FROM_OPTICAL: Transform<Flu, Optical> = Transform::from_rows_unchecked(FLU_OPTICAL);
}

impl Optical {
    /// E^optical_flu = [E^flu_optical]ᵀ: FLU components to optical
    /// components, exact.
    ///
    /// ```text
    /// [ 0 −1  0 ]   optical x (right)   = −left
    /// [ 0  0 −1 ]   optical y (down)    = −up
    /// [ 1  0  0 ]   optical z (forward) = forward
    /// ```
    pub const FROM_FLU: Transform<Optical, Flu> = Transform::from_rows_unchecked(OPTICAL_FLU);

    /// E^optical_frd = [E^frd_optical]ᵀ: FRD components to optical
    /// components, exact.
    ///
    /// ```text
    /// [ 0  1  0 ]   optical x (right)   = right
    /// [ 0  0  1 ]   optical y (down)    = down
    /// [ 1  0  0 ]   optical z (forward) = forward
    /// ```
    pub const FROM_FRD: Transform<Optical, Frd> = Transform::from_rows_unchecked(OPTICAL_FRD);
}
