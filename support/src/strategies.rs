//! proptest strategies shared by the test files: columns of every scale,
//! axes and angles (tiny, near π, exact cases), random rotations,
//! transformations and Euler parameters in chosen bases.

#![allow(dead_code)]

use core::f64::consts::{FRAC_PI_2, PI};

use hassenpflug::kinematics::AngularVelocity;
use hassenpflug::{Column, EulerParameters, Rotation, Transform};
use proptest::prelude::*;

/// A mantissa in [-1, 1] times 10^e, e in [-8, 8].
pub fn wide() -> impl Strategy<Value = f64> {
    (-1.0..=1.0f64, -8..=8i32).prop_map(|(m, e)| m * 10f64.powi(e))
}

/// Columns of base `A`: O(1); three elements of one common scale
/// 10^[-8, 8]; and each element in its own decade.
pub fn column<A: hassenpflug::Frame>() -> impl Strategy<Value = Column<A>> {
    prop_oneof![
        prop::array::uniform3(-1.0..=1.0f64).prop_map(Column::from_array),
        (prop::array::uniform3(-1.0..=1.0f64), -8..=8i32)
            .prop_map(|(m, e)| Column::from_array(m.map(|x| x * 10f64.powi(e)))),
        prop::array::uniform3(wide()).prop_map(Column::from_array),
    ]
}

/// A unit column: any column of [`column()`] that is not zero, normalised.
pub fn unit_column<A: hassenpflug::Frame>() -> impl Strategy<Value = Column<A>> {
    column::<A>().prop_filter_map("zero column", |x| x.try_normalize().ok())
}

/// An axis in base `A`, elements in (−1, 1), not too short (|a|² > 10⁻⁶).
pub fn axis<A: hassenpflug::Frame>() -> impl Strategy<Value = Column<A>> {
    prop::array::uniform3(-1.0..1.0_f64)
        .prop_filter("non-zero", |a| a.iter().map(|x| x * x).sum::<f64>() > 1e-6)
        .prop_map(Column::from_array)
}

/// An angle: anywhere in (−10, 10), in [0, π), within 10⁻¹⁶…10⁻¹ of π,
/// tiny (10⁻³⁰⁰…1), and exactly 0, π/2 and π.
pub fn angle() -> impl Strategy<Value = f64> {
    prop_oneof![
        -10.0..10.0_f64,
        (0.0..PI),
        (-16..-1_i32).prop_map(|k| PI - 10f64.powi(k)),
        (-300..0_i32).prop_map(|k| 10f64.powi(k)),
        Just(0.0),
        Just(FRAC_PI_2),
        Just(PI),
    ]
}

/// A rotation R̄ in base `A` from [`axis`] and [`angle`].
pub fn rotation_by_axis_angle<A: hassenpflug::Frame>() -> impl Strategy<Value = Rotation<A>> {
    (axis::<A>(), angle())
        .prop_map(|(a, t)| Rotation::try_from_axis_angle(a, t).expect("valid input"))
}

/// Canonical Euler parameters of E^a_b, from (4.2) with [`axis`] and
/// [`angle`].
pub fn euler_parameters<A: hassenpflug::Frame, B: hassenpflug::Frame>(
) -> impl Strategy<Value = EulerParameters<A, B>> {
    (axis::<A>(), angle())
        .prop_map(|(a, t)| EulerParameters::try_from_axis_angle(a, t).expect("valid input"))
}

/// A random quaternion, not too short to normalise accurately (|q|² ≥ 0.01).
pub fn quaternion() -> impl Strategy<Value = [f64; 4]> {
    prop::array::uniform4(-1.0..=1.0f64).prop_filter("|q| < 0.1", |q| {
        q.iter().map(|c| c * c).sum::<f64>() >= 0.01
    })
}

pub use crate::contracts::quaternion_rows;

/// The rows of a random rotation.
pub fn rotation_rows() -> impl Strategy<Value = [[f64; 3]; 3]> {
    quaternion().prop_map(quaternion_rows)
}

/// A random transformation E^a_b.
pub fn transform<A: hassenpflug::Frame, B: hassenpflug::Frame>(
) -> impl Strategy<Value = Transform<A, B>> {
    rotation_rows().prop_map(|rows| Transform::try_from_rows(rows).expect("a rotation"))
}

/// A random rotation R̄ in base a.
pub fn rotation<A: hassenpflug::Frame>() -> impl Strategy<Value = Rotation<A>> {
    rotation_rows().prop_map(|rows| Rotation::try_from_rows(rows).expect("a rotation"))
}

/// An angular velocity ω̄ of r relative to s in e, elements in (−10, 10).
pub fn omega<E: hassenpflug::Frame, R: hassenpflug::Frame, S: hassenpflug::Frame>(
) -> impl Strategy<Value = AngularVelocity<E, R, S>> {
    prop::array::uniform3(-10.0..10.0_f64).prop_map(AngularVelocity::from_array)
}
