//! Conversions to and from mint, nalgebra and glam (features `mint`,
//! `nalgebra`, `glam`): each checked against the peer's own product on
//! random inputs (the same vector through both sides), the transposed
//! matrix trap tried and shown closed, and what is not a rotation refused.
//!
//! Run with `cargo test --features mint,nalgebra,glam --test interop`.
#![cfg(all(feature = "mint", feature = "nalgebra", feature = "glam"))]

use hassenpflug_test_support as common;

use common::SplitMix64;
use hassenpflug::{
    Column, EulerParameters, Point, Pose, PoseError, RotationMatrixError, Transform,
};
use nalgebra as na;

hassenpflug::frame! {
    pub World = "w";
    pub Body = "b";
}

const EPS: f64 = f64::EPSILON;

/// The shared SplitMix64 (`hassenpflug_test_support`), with this file's
/// draws (`rng.0` for its own).
struct Rng(SplitMix64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(SplitMix64::new(seed))
    }

    fn vector(&mut self) -> [f64; 3] {
        [
            self.0.signed() * 100.0,
            self.0.signed() * 100.0,
            self.0.signed() * 100.0,
        ]
    }

    fn quaternion(&mut self) -> [f64; 4] {
        let q = [
            self.0.signed(),
            self.0.signed(),
            self.0.signed(),
            self.0.signed(),
        ];
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        q.map(|x| x / n)
    }
}

fn close(a: [f64; 3], b: [f64; 3], scale: f64) -> bool {
    (0..3).all(|i| (a[i] - b[i]).abs() <= 4.0 * EPS * scale)
}

fn norm(x: [f64; 3]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

#[test]
fn nalgebra_products_agree() {
    let mut rng = Rng::new(0x0a16_eb2a);
    for _ in 0..10_000 {
        let [w, i, j, k] = rng.quaternion();
        let uq = na::UnitQuaternion::new_normalize(na::Quaternion::new(w, i, j, k));
        let m: na::Matrix3<f64> = uq.to_rotation_matrix().into_inner();
        let x = rng.vector();
        let xv = na::Vector3::new(x[0], x[1], x[2]);
        // A matrix.
        let e = Transform::<World, Body>::try_from(m).unwrap();
        let ours: Column<World> = e * Column::<Body>::from(xv);
        let theirs = m * xv;
        assert!(close(
            ours.to_array(),
            [theirs.x, theirs.y, theirs.z],
            norm(x)
        ));
        // And back, element for element.
        assert_eq!(na::Matrix3::from(e), m);
        // A rotation, and a unit quaternion (Hamilton, [i, j, k, w]).
        let e3 = Transform::<World, Body>::try_from(uq.to_rotation_matrix()).unwrap();
        assert_eq!(e3, e);
        let q = EulerParameters::<World, Body>::try_from(uq).unwrap();
        let by_q = q.rotate(Column::from(xv));
        let theirs = uq * xv;
        // Two roundings of one rotation: ours within 2.2 ε ‖x̄‖ of the
        // truth (the accuracy page), nalgebra's q·x·q* form a few ε more.
        let d = (0..3).fold(0.0f64, |m, n| {
            m.max((by_q.to_array()[n] - [theirs.x, theirs.y, theirs.z][n]).abs())
        }) / (EPS * norm(x));
        assert!(d <= 8.0, "{d} ε");
        let back: na::UnitQuaternion<f64> = q.into();
        assert_eq!(back.into_inner().coords, uq.into_inner().coords);
        // A pose: an isometry maps the body's points into the world.
        let t = rng.vector();
        let iso = na::Isometry3::from_parts(na::Translation3::new(t[0], t[1], t[2]), uq);
        let pose = Pose::<World, Body>::try_from(iso).unwrap();
        let p = na::Point3::new(x[0], x[1], x[2]);
        let ours: Point<World> = pose * Point::<Body>::from(p);
        let theirs = iso * p;
        assert!(close(
            ours.to_array(),
            [theirs.x, theirs.y, theirs.z],
            norm(x) + norm(t)
        ));
        let again: na::Isometry3<f64> = pose.into();
        let theirs2 = again * p;
        assert!(close(
            [theirs2.x, theirs2.y, theirs2.z],
            ours.to_array(),
            norm(x) + norm(t)
        ));
    }
}

/// The trap: nalgebra stores by columns, so the array `m.into()` gives is
/// the transpose of what `try_from_rows` reads, and it is a rotation too,
/// so `try_from_rows` cannot notice. Through that array the product is
/// metres off; through the conversion it is the peer's product.
#[test]
fn the_transposed_matrix_trap() {
    let uq = na::UnitQuaternion::from_euler_angles(0.3, -0.4, 1.1);
    let m = uq.to_rotation_matrix().into_inner();
    let x = na::Vector3::new(1.0, 2.0, 3.0);
    let theirs = m * x;
    let raw: [[f64; 3]; 3] = m.into();
    let trapped = Transform::<World, Body>::try_from_rows(raw).unwrap() * Column::<Body>::from(x);
    let off = (trapped - Column::from(theirs)).norm();
    assert!(off > 1.0, "the raw array is the transpose: {off} m off");
    let converted = Transform::<World, Body>::try_from(m).unwrap() * Column::<Body>::from(x);
    assert!((converted - Column::from(theirs)).norm() <= 4.0 * EPS * x.norm());
    // The same with glam, which stores by columns too.
    let g = glam::DMat3::from_quat(glam::DQuat::from_euler(glam::EulerRot::ZYX, 0.3, -0.4, 1.1));
    let gx = glam::DVec3::new(1.0, 2.0, 3.0);
    let converted = Transform::<World, Body>::try_from(g).unwrap() * Column::<Body>::from(gx);
    assert!((converted - Column::from(g * gx)).norm() <= 4.0 * EPS * gx.length());
}

#[test]
fn glam_products_agree() {
    let mut rng = Rng::new(0x0000_91a3);
    for _ in 0..10_000 {
        let [w, i, j, k] = rng.quaternion();
        let gq = glam::DQuat::from_xyzw(i, j, k, w).normalize();
        let m = glam::DMat3::from_quat(gq);
        let x = rng.vector();
        let gx = glam::DVec3::from_array(x);
        let e = Transform::<World, Body>::try_from(m).unwrap();
        assert!(close(
            (e * Column::<Body>::from(gx)).to_array(),
            (m * gx).to_array(),
            norm(x)
        ));
        assert_eq!(glam::DMat3::from(e), m);
        let q = EulerParameters::<World, Body>::try_from(gq).unwrap();
        assert!(close(
            q.rotate(Column::from(gx)).to_array(),
            (gq * gx).to_array(),
            norm(x)
        ));
        assert_eq!(glam::DQuat::from(q), gq);
        let t = glam::DVec3::from_array(rng.vector());
        let affine = glam::DAffine3::from_rotation_translation(gq, t);
        let pose = Pose::<World, Body>::try_from(affine).unwrap();
        let ours = pose * Point::<Body>::from_column(Column::from(gx));
        let theirs = affine.transform_point3(gx);
        assert!(close(
            ours.to_array(),
            theirs.to_array(),
            norm(x) + t.length()
        ));
        let back = glam::DAffine3::from(pose);
        assert!(close(
            back.transform_point3(gx).to_array(),
            theirs.to_array(),
            norm(x) + t.length()
        ));
    }
    // f32: the same conversions.
    let q32 = glam::Quat::from_rotation_z(0.5);
    let e32 = Transform::<World, Body, f32>::try_from(glam::Mat3::from_quat(q32)).unwrap();
    let v = glam::Vec3::new(1.0, 0.0, 0.0);
    let ours = e32 * Column::<Body, f32>::from(v);
    assert!((ours - Column::from(q32 * v)).norm() <= 4.0 * f32::EPSILON);
}

#[test]
fn mint_keeps_its_storage_order_by_name() {
    let uq = na::UnitQuaternion::from_euler_angles(0.2, 0.7, -1.3);
    let e = Transform::<World, Body>::try_from(uq.to_rotation_matrix().into_inner()).unwrap();
    let rows: mint::RowMatrix3<f64> = e.into();
    let columns: mint::ColumnMatrix3<f64> = e.into();
    assert_eq!(rows.x.y, e[(0, 1)]);
    assert_eq!(columns.y.x, e[(0, 1)]);
    assert_eq!(Transform::<World, Body>::try_from(rows).unwrap(), e);
    assert_eq!(Transform::<World, Body>::try_from(columns).unwrap(), e);
    let q = EulerParameters::<World, Body>::from_transform(e);
    let m: mint::Quaternion<f64> = q.into();
    assert_eq!(m.s, q.to_wxyz()[0]);
    assert_eq!(EulerParameters::<World, Body>::try_from(m).unwrap(), q);
    let c = Column::<World>::new(1.0, 2.0, 3.0);
    let v: mint::Vector3<f64> = c.into();
    assert_eq!(Column::<World>::from(v), c);
    let p: mint::Point3<f64> = Point::<World>::new(4.0, 5.0, 6.0).into();
    assert_eq!(Point::<World>::from(p).to_array(), [4.0, 5.0, 6.0]);
}

#[test]
fn what_is_not_a_rotation_is_refused() {
    let sheared = na::Matrix3::new(1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    assert!(matches!(
        Transform::<World, Body>::try_from(sheared),
        Err(RotationMatrixError::NotOrthonormal { .. })
    ));
    let unchecked = na::Rotation3::from_matrix_unchecked(sheared);
    assert!(Transform::<World, Body>::try_from(unchecked).is_err());
    // sguaba's example: a "unit" quaternion that is not one.
    let not_unit = na::UnitQuaternion::new_unchecked(na::Quaternion::new(0.4, 0.1, 0.2, 0.3));
    assert!(EulerParameters::<World, Body>::try_from(not_unit).is_err());
    assert!(
        EulerParameters::<World, Body>::try_from(glam::DQuat::from_xyzw(0.1, 0.2, 0.3, 0.4))
            .is_err()
    );
    let scaled = glam::DAffine3::from_scale(glam::DVec3::splat(2.0));
    assert!(matches!(
        Pose::<World, Body>::try_from(scaled),
        Err(PoseError::Rotation(_))
    ));
    let nan = glam::DAffine3::from_translation(glam::DVec3::new(0.0, f64::NAN, 0.0));
    assert_eq!(
        Pose::<World, Body>::try_from(nan),
        Err(PoseError::NotFinite { row: 1, column: 3 })
    );
}

use common::interop_check;

/// Every `TryFrom` against the checked constructor on random bytes (the
/// fuzz target `interop` runs the same check).
#[test]
fn every_conversion_accepts_what_the_checked_constructor_accepts() {
    let mut rng = Rng::new(0x1e7e_0c0d);
    for len in 0..20_000usize {
        let bytes: Vec<u8> = (0..len % 140)
            .map(|_| (rng.0.next_u64() >> 56) as u8)
            .collect();
        interop_check::check(&bytes);
    }
}
