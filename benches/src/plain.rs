//! The inputs, as plain numbers, the same for every implementation: the i-th
//! column, rotation matrix, unit quaternion and angle, and the fixed data.

use hassenpflug::{Column, EulerParameters, Rotation};

hassenpflug::frame! { P = "p"; }

/// The i-th column: elements of order 1, never zero.
#[must_use]
pub fn v3(i: usize) -> [f64; 3] {
    let t = i as f64;
    [
        1.3 * (0.37 * t + 0.1).sin() + 0.05,
        0.9 * (0.61 * t + 1.2).cos() - 0.02,
        0.7 * (0.23 * t + 2.0).sin() + 0.3,
    ]
}

/// The i-th angle, in (−π, π).
#[must_use]
pub fn angle(i: usize) -> f64 {
    2.9 * (0.71 * i as f64 + 0.4).sin()
}

/// The i-th rotation matrix, rows, by the library's Rodrigues formula.
#[must_use]
pub fn rot(i: usize) -> [[f64; 3]; 3] {
    Rotation::<P>::try_from_axis_angle(Column::from_array(v3(i + 7919)), angle(i))
        .expect("a non-zero axis")
        .to_rows()
}

/// The i-th unit quaternion [q0, q1, q2, q3], scalar first, q0 ≥ 0.
#[must_use]
pub fn quat(i: usize) -> [f64; 4] {
    EulerParameters::<P, P>::try_from_axis_angle(Column::from_array(v3(i + 104_729)), angle(i + 3))
        .expect("a non-zero axis")
        .to_wxyz()
}

/// The fixed column of dot and cross.
#[must_use]
pub fn b() -> [f64; 3] {
    v3(100_003)
}

/// The fixed matrices: E^s_r, and the chain E^s_a, E^a_b, E^b_r.
#[must_use]
pub fn e(k: usize) -> [[f64; 3]; 3] {
    rot(200_003 + k)
}

/// The fixed quaternion.
#[must_use]
pub fn q() -> [f64; 4] {
    quat(300_007)
}

/// The time and the time step of the integrators.
pub const T: f64 = 0.25;
/// The time step of the integrators.
pub const DT: f64 = 0.01;

/// ω̄^r(t) of the integrators, as plain numbers: smooth, cheap, and not
/// constant, so that the three samples differ.
#[inline(always)]
#[must_use]
pub fn omega(t: f64) -> [f64; 3] {
    [0.3, -0.2 + 0.5 * t, 0.1 * t]
}
