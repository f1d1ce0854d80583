//! Points and poses against the 4×4 homogeneous matrices computed here,
//! independently: composition, inverse, the action on points and vectors,
//! the homogeneous round trip, the checked constructor's errors, and
//! interpolation.

use hassenpflug_test_support as common;

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};

use common::strategies::{column, transform};
use hassenpflug::{Column, Point, Pose, PoseError, Rotation, RotationMatrixError, Transform};
use proptest::prelude::*;

hassenpflug::frame! { S = "s"; R = "r"; Q = "q"; }

const EPS: f64 = f64::EPSILON;

type H = [[f64; 4]; 4];

/// The 4×4 product, Σ_k a_ik b_kj.
fn mul(a: H, b: H) -> H {
    core::array::from_fn(|i| core::array::from_fn(|j| (0..4).map(|k| a[i][k] * b[k][j]).sum()))
}

fn apply(h: H, v: [f64; 4]) -> [f64; 4] {
    core::array::from_fn(|i| (0..4).map(|k| h[i][k] * v[k]).sum())
}

/// The largest difference in the rotation block and in the translation.
fn block_differences(a: H, b: H) -> (f64, f64) {
    let rotation = (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .fold(0.0f64, |w, (i, j)| w.max((a[i][j] - b[i][j]).abs()));
    let translation = (0..3).fold(0.0f64, |w, i| w.max((a[i][3] - b[i][3]).abs()));
    (rotation, translation)
}

fn pose<A: hassenpflug::Frame, B: hassenpflug::Frame>() -> impl Strategy<Value = Pose<A, B>> {
    (transform::<A, B>(), column::<A>()).prop_map(|(e, o)| Pose::new(e, Point::from_column(o)))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// X₁ · X₂ is the product of the homogeneous matrices: within 4 ε in
    /// the rotation block and 4 ε (1 + ‖t‖) in the translation.
    #[test]
    fn composition_is_the_homogeneous_product(a in pose::<S, R>(), b in pose::<R, Q>()) {
        let c: Pose<S, Q> = a * b;
        let exact = mul(a.to_homogeneous(), b.to_homogeneous());
        let (dr, dt) = block_differences(c.to_homogeneous(), exact);
        let t = (0..3).map(|i| exact[i][3].powi(2)).sum::<f64>().sqrt();
        prop_assert!(dr <= 4.0 * EPS, "{} ε", dr / EPS);
        prop_assert!(dt <= 4.0 * EPS * (1.0 + t), "{} ε", dt / EPS);
        prop_assert_eq!(c.to_homogeneous()[3], [0.0, 0.0, 0.0, 1.0]);
    }

    /// X · X⁻¹ and X⁻¹ · X are the identity, by the homogeneous product and
    /// by the crate's, within the same bounds beyond E's own distance from
    /// orthonormal (E Eᵀ − I, a few ε for a rotation rounded to f64).
    #[test]
    fn the_inverse_undoes_the_pose(a in pose::<S, R>()) {
        let t = a.origin().to_column().norm();
        let drift = a.transform().orthonormality_error();
        for product in [
            mul(a.to_homogeneous(), a.inverse().to_homogeneous()),
            mul(a.inverse().to_homogeneous(), a.to_homogeneous()),
            (a * a.inverse()).to_homogeneous(),
            (a.inverse() * a).to_homogeneous(),
        ] {
            let (dr, dt) = block_differences(product, Pose::<S, S>::identity().to_homogeneous());
            prop_assert!(dr <= 4.0 * EPS + drift, "{} ε", dr / EPS);
            prop_assert!(dt <= 4.0 * EPS * (1.0 + t) + drift * t, "{} ε", dt / EPS);
        }
    }

    /// A point is [r̄; 1] and a vector [x̄; 0] to the homogeneous matrix.
    #[test]
    fn points_move_and_vectors_turn(a in pose::<S, R>(), p in column::<R>()) {
        let h = a.to_homogeneous();
        let [x, y, z] = p.to_array();
        let moved = apply(h, [x, y, z, 1.0]);
        let turned = apply(h, [x, y, z, 0.0]);
        let scale = (1.0 + p.norm()) * (1.0 + a.origin().to_column().norm());
        let got = (a * Point::from_column(p)).to_array();
        let v = (a * p).to_array();
        for i in 0..3 {
            prop_assert!((got[i] - moved[i]).abs() <= 4.0 * EPS * scale);
            prop_assert!((v[i] - turned[i]).abs() <= 4.0 * EPS * (1.0 + p.norm()));
        }
        prop_assert_eq!(moved[3], 1.0);
        prop_assert_eq!(turned[3], 0.0);
    }

    /// The homogeneous round trip is exact.
    #[test]
    fn the_homogeneous_round_trip_is_exact(a in pose::<S, R>()) {
        prop_assert_eq!(Pose::<S, R>::try_from_homogeneous(a.to_homogeneous()), Ok(a));
    }
}

#[test]
fn try_from_homogeneous_says_what_is_wrong() {
    let good = Pose::<S, R>::from_translation(Point::new(1.0, 2.0, 3.0)).to_homogeneous();
    let mut bottom = good;
    bottom[3] = [0.0, 0.0, 1e-3, 1.0];
    assert_eq!(
        Pose::<S, R>::try_from_homogeneous(bottom),
        Err(PoseError::BottomRow { deviation: 1e-3 })
    );
    let mut nan = good;
    nan[1][3] = f64::NAN;
    assert_eq!(
        Pose::<S, R>::try_from_homogeneous(nan),
        Err(PoseError::NotFinite { row: 1, column: 3 })
    );
    let mut sheared = good;
    sheared[0][1] = 0.1;
    let error = Pose::<S, R>::try_from_homogeneous(sheared).unwrap_err();
    assert!(matches!(
        error,
        PoseError::Rotation(RotationMatrixError::NotOrthonormal { .. })
    ));
    assert!(std::error::Error::source(&error).is_some());
    assert!(error.to_string().contains("3×3 block"));
    // The cause is the source's to print, not the message's too.
    let cause = std::error::Error::source(&error).unwrap().to_string();
    assert!(
        !error.to_string().contains(&cause),
        "{error} repeats {cause}"
    );
    let mut reflected = good;
    reflected[2][2] = -1.0;
    assert!(matches!(
        Pose::<S, R>::try_from_homogeneous(reflected),
        Err(PoseError::Rotation(RotationMatrixError::NotProper { .. }))
    ));
}

#[test]
fn interpolation_is_exact_at_its_ends_and_right_at_its_middle() {
    let a = Pose::<S, R>::identity();
    let b = Pose::<S, R>::new(
        Transform::from_rotation(Rotation::about_e3(FRAC_PI_2)),
        Point::new(2.0, 0.0, 0.0),
    );
    assert_eq!(a.interpolate(b, 0.0), a);
    assert_eq!(a.interpolate(b, 1.0), b);
    let middle = a.interpolate(b, 0.5);
    let quarter = Rotation::<S>::about_e3(FRAC_PI_4);
    assert!(middle.transform().to_rotation().angle_to(quarter) <= 2.0 * EPS);
    assert_eq!(middle.origin(), Point::new(1.0, 0.0, 0.0));
    assert!((a.angle_to(b) - FRAC_PI_2).abs() <= 2.0 * EPS);
    assert_eq!(a.distance(b), 2.0);
}

#[test]
fn points_and_displacements() {
    let (p, q) = (
        Point::<S>::new(1.0, 2.0, 3.0),
        Point::<S>::new(4.0, 6.0, 3.0),
    );
    let d: Column<S> = q - p;
    assert_eq!(d.to_array(), [3.0, 4.0, 0.0]);
    assert_eq!(p + d, q);
    assert_eq!(q - d, p);
    assert_eq!(p.distance(q), 5.0);
    assert_eq!(Point::<S>::origin() + p.to_column(), p);
    assert_eq!(format!("{p}"), "r̄^s = [1, 2, 3]");
    assert_eq!(format!("{p:?}"), "Point<s>([1.0, 2.0, 3.0])");
    let x = Pose::<S, R>::from_translation(Point::new(1.0, 2.0, 3.0));
    assert_eq!(
        format!("{x}"),
        "X^s_r = [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3]]"
    );
}

/// The active motion and the passive pose have the same numbers where
/// frame r is frame s moved by the motion: X^s_r r̄^r = D r̄^s for the same
/// components, and the conversion is the identity on the numbers.
#[test]
fn a_motion_and_the_pose_it_makes_have_the_same_numbers() {
    use hassenpflug::RigidMotion;
    let turn = RigidMotion::<S>::from_rotation(Rotation::about_e1(0.7));
    let step = RigidMotion::<S>::from_translation(Column::new(1.0, -2.0, 0.5));
    let d = step * turn;
    let x: Pose<S, R> = Pose::from_motion(d);
    let p = [0.3, 0.4, -1.2];
    assert_eq!(
        (x * Point::<R>::from_array(p)).to_array(),
        (d * Point::<S>::from_array(p)).to_array()
    );
    assert_eq!(x.to_motion(), d);
    assert_eq!(
        x.to_homogeneous(),
        Pose::<S, R>::from_motion(d).to_homogeneous()
    );
    // Right to left: first the turn about s's origin, then the step.
    let moved = d * Point::<S>::new(0.0, 1.0, 0.0);
    let (s, c) = 0.7f64.sin_cos();
    assert_eq!(moved.to_array(), [1.0, c - 2.0, s + 0.5]);
    // And undone.
    assert!((d.inverse() * moved - Point::new(0.0, 1.0, 0.0)).norm() <= 4.0 * EPS);
}
