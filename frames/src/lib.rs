//! A catalogue of conventional bases for [`hassenpflug`], each with its axis
//! convention written down, so that mixing them up is a compile error.
//!
//! This is the start of the catalogue: the local-level and body bases below.
//! Their exact relations, Earth-fixed and inertial bases, and sites follow.

#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

hassenpflug::frame! {
    /// Local level, North-East-Down: ē_1 points to true north, ē_2 east,
    /// ē_3 down along the ellipsoid normal.
    pub Ned = "ned";
    /// Local level, East-North-Up: ē_1 east, ē_2 north, ē_3 up along the
    /// ellipsoid normal.
    pub Enu = "enu";
    /// Body, Forward-Right-Down (aerospace): ē_1 forward along the body's
    /// longitudinal axis, ē_2 to the right wing, ē_3 down.
    pub Frd = "frd";
    /// Body, Forward-Left-Up (ROS REP 103): ē_1 forward, ē_2 left, ē_3 up.
    pub Flu = "flu";
}
