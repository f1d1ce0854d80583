//! Saving and loading with checked frames (feature `serde`): every value
//! type round trips bit for bit through JSON (serde_json with
//! `float_roundtrip`) and a binary format (postcard); a record for other
//! bases, a matrix that is not a rotation, parameters that are not unit or
//! are in another order, and NaN are refused, each with its error.
//!
//! Run with `cargo test --features serde --test serde`.
#![cfg(feature = "serde")]

use hassenpflug_test_support as common;

use common::SplitMix64;
use core::fmt::Debug;

use hassenpflug::euler_angles::{EulerAngles, Sequence};
use hassenpflug::kinematics::{
    AngularAcceleration, AngularVelocity, AxisAngleMotion, Order2, TensorRate, Velocity,
};
use hassenpflug::pose::RigidMotion;
use hassenpflug::{
    Column, EulerParameters, EulerParametersRate, Point, Pose, Rotation, Row, Tensor, Transform,
};
use serde::de::DeserializeOwned;
use serde::Serialize;

hassenpflug::frame! {
    pub Ned = "ned";
    pub Frd = "frd";
    pub Enu = "enu";
}

/// The shared SplitMix64 (`hassenpflug_test_support`), with this file's
/// draws (`rng.0` for its own).
struct Rng(SplitMix64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(SplitMix64::new(seed))
    }

    /// Any finite f64: random bits, redrawn while not finite.
    fn any(&mut self) -> f64 {
        loop {
            let x = f64::from_bits(self.0.next_u64());
            if x.is_finite() {
                return x;
            }
        }
    }

    fn column(&mut self) -> [f64; 3] {
        [self.any(), self.any(), self.any()]
    }

    fn rotation(&mut self) -> Rotation<Ned> {
        let q = EulerParameters::<Ned, Ned>::try_normalize_wxyz([
            self.0.signed(),
            self.0.signed(),
            self.0.signed(),
            self.0.signed(),
        ])
        .unwrap();
        Rotation::from_rows_unchecked(q.to_transform().to_rows())
    }
}

/// The bits of a value, as its Debug text (which prints every digit and
/// the sign of zero).
fn bits<V: Debug>(v: &V) -> String {
    format!("{v:?}")
}

/// JSON and postcard, there and back, bit for bit.
fn round_trip<V: Serialize + DeserializeOwned + Debug + PartialEq>(v: V) {
    let text = serde_json::to_string(&v).unwrap();
    let back: V = serde_json::from_str(&text).unwrap();
    assert_eq!(bits(&back), bits(&v), "JSON: {text}");
    let bytes = postcard::to_stdvec(&v).unwrap();
    let back: V = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(bits(&back), bits(&v), "postcard");
}

#[test]
fn every_type_round_trips_bit_for_bit() {
    let mut rng = Rng::new(0x5e5d_e5e5);
    for _ in 0..2000 {
        let r = rng.rotation();
        let e: Transform<Ned, Frd> = Transform::from_rotation(r);
        let q = EulerParameters::<Ned, Frd>::from_transform(e);
        round_trip(Column::<Ned>::from_array(rng.column()));
        round_trip(Row::<Ned>::from_array(rng.column()));
        round_trip(Point::<Ned>::from_array(rng.column()));
        round_trip(Tensor::<Ned, Frd>::from_rows([
            rng.column(),
            rng.column(),
            rng.column(),
        ]));
        round_trip(e);
        round_trip(r);
        round_trip(q);
        round_trip(Pose::new(e, Point::<Ned>::from_array(rng.column())));
        round_trip(RigidMotion::new(r, Column::from_array(rng.column())));
        round_trip(AngularVelocity::<Frd, Frd, Ned>::from_array(rng.column()));
        round_trip(AngularAcceleration::<Ned, Frd, Ned>::from_array(
            rng.column(),
        ));
        round_trip(Velocity::<Ned, Frd>::from_array(rng.column()));
        round_trip(hassenpflug::kinematics::Twist::<Frd, Frd, Ned>::new(
            AngularVelocity::from_array(rng.column()),
            Velocity::from_array(rng.column()),
        ));
        round_trip(
            hassenpflug::kinematics::SpatialAcceleration::<Frd, Frd, Ned>::new(
                AngularAcceleration::from_array(rng.column()),
                hassenpflug::kinematics::Acceleration::from_array(rng.column()),
            ),
        );
        round_trip(TensorRate::<Ned, Frd, Order2>::from_rows([
            rng.column(),
            rng.column(),
            rng.column(),
        ]));
        round_trip(EulerParametersRate::<Ned, Frd>::from_wxyz([
            rng.any(),
            rng.any(),
            rng.any(),
            rng.any(),
        ]));
        let axis = Column::<Ned>::new(rng.0.signed(), rng.0.signed(), 0.5);
        let motion = AxisAngleMotion::<Ned, Frd>::try_new(
            axis,
            rng.0.signed() * 3.0,
            Velocity::new(rng.0.signed(), rng.0.signed(), rng.0.signed()),
            rng.0.signed(),
        );
        round_trip(motion.unwrap());
        let sequence = Sequence::ALL[(rng.0.next_u64() % 24) as usize];
        round_trip(EulerAngles::<Ned, Frd>::from_transform(e, sequence));
    }
    // f32 too, and the signed zero and the subnormals.
    round_trip(Column::<Ned, f32>::new(0.1, -0.0, f32::from_bits(1)));
    round_trip(Column::<Ned>::new(-0.0, 5e-324, f64::MAX));
    round_trip(Transform::<Ned, Frd, f32>::identity());
}

#[test]
fn the_records_name_their_bases() {
    let e = Transform::<Ned, Frd>::identity();
    assert_eq!(
        serde_json::to_string(&e).unwrap(),
        r#"{"to":"ned","from":"frd","rows":[[1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,0.0,1.0]]}"#
    );
    let q = EulerParameters::<Ned, Frd>::identity();
    assert_eq!(
        serde_json::to_string(&q).unwrap(),
        r#"{"to":"ned","from":"frd","order":"scalar-first","q":[1.0,0.0,0.0,0.0]}"#
    );
    let w = AngularVelocity::<Frd, Frd, Ned>::new(0.0, 0.0, 0.5);
    assert_eq!(
        serde_json::to_string(&w).unwrap(),
        r#"{"in":"frd","of":"frd","relative_to":"ned","omega":[0.0,0.0,0.5]}"#
    );
    let v = Velocity::<Ned, Frd>::new(1.0, 2.0, 3.0);
    assert_eq!(
        serde_json::to_string(&v).unwrap(),
        r#"{"base":"ned","taken_in":"frd","order":1,"components":[1.0,2.0,3.0]}"#
    );
    let x = Pose::<Ned, Frd>::new(e, Point::new(10.0, 0.0, -5.0));
    assert_eq!(
        serde_json::to_string(&x).unwrap(),
        r#"{"to":"ned","from":"frd","rows":[[1.0,0.0,0.0,10.0],[0.0,1.0,0.0,0.0],[0.0,0.0,1.0,-5.0]]}"#
    );
    // The keys in any order, and spaces, as a person writes them.
    let by_hand = r#"{ "rows": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "from": "frd", "to": "ned" }"#;
    assert_eq!(
        serde_json::from_str::<Transform<Ned, Frd>>(by_hand).unwrap(),
        e
    );
}

fn refused<V: DeserializeOwned + Debug>(json: &str) -> String {
    serde_json::from_str::<V>(json).unwrap_err().to_string()
}

#[test]
fn a_record_for_other_bases_is_refused_naming_both() {
    let text = serde_json::to_string(&Transform::<Ned, Frd>::identity()).unwrap();
    let e = refused::<Transform<Enu, Frd>>(&text);
    assert!(
        e.contains(r#"Transform: the record's "to" is "ned", this type's is "enu""#),
        "{e}"
    );
    let e = refused::<Transform<Ned, Enu>>(&text);
    assert!(
        e.contains(r#""from" is "frd", this type's is "enu""#),
        "{e}"
    );
    // A transformation's record is not a tensor's, nor a rotation's.
    assert!(refused::<Tensor<Ned, Frd>>(&text).contains("unknown field"));
    assert!(refused::<Rotation<Ned>>(&text).contains("unknown field"));
    // Binary too: the names are in the bytes.
    let bytes = postcard::to_stdvec(&Column::<Ned>::new(1.0, 2.0, 3.0)).unwrap();
    let e = postcard::from_bytes::<Column<Enu>>(&bytes).unwrap_err();
    assert!(matches!(e, postcard::Error::SerdeDeCustom), "{e:?}");
    // A derivative of another order, and an angular velocity of other bases.
    let v = serde_json::to_string(&Velocity::<Ned, Frd>::zero()).unwrap();
    let e = refused::<hassenpflug::kinematics::Acceleration<Ned, Frd>>(&v);
    assert!(
        e.contains(r#"the record's "order" is 1, this type's is 2"#),
        "{e}"
    );
    let w = serde_json::to_string(&AngularVelocity::<Frd, Frd, Ned>::zero()).unwrap();
    let e = refused::<AngularVelocity<Frd, Frd, Enu>>(&w);
    assert!(
        e.contains(r#""relative_to" is "ned", this type's is "enu""#),
        "{e}"
    );
}

#[test]
fn a_matrix_that_is_not_a_rotation_is_refused_with_the_hint() {
    // A rotation about ē_3 by 0.3 rad, written with four decimals.
    let rounded =
        r#"{"to":"ned","from":"frd","rows":[[0.9553,-0.2955,0],[0.2955,0.9553,0],[0,0,1]]}"#;
    let e = refused::<Transform<Ned, Frd>>(rounded);
    assert!(e.contains("rows not orthonormal"), "{e}");
    assert!(e.contains("orthonormalize"), "{e}");
    // The repair the message names gives a rotation within 10⁻⁴ of it.
    let rows = [
        [0.9553, -0.2955, 0.0],
        [0.2955, 0.9553, 0.0],
        [0.0, 0.0, 1.0],
    ];
    let repaired = Transform::<Ned, Frd>::try_orthonormalize(rows).unwrap();
    assert!((repaired[(0, 1)] + 0.2955).abs() < 1e-4);
    // A reflection, in a rotation's and in a pose's record.
    let e = refused::<Rotation<Ned>>(r#"{"base":"ned","rotation":[[1,0,0],[0,1,0],[0,0,-1]]}"#);
    assert!(e.contains("determinant -1"), "{e}");
    let e = refused::<Pose<Ned, Frd>>(
        r#"{"to":"ned","from":"frd","rows":[[2,0,0,1],[0,1,0,0],[0,0,1,0]]}"#,
    );
    assert!(e.starts_with("Pose: not a rotation matrix"), "{e}");
}

#[test]
fn euler_parameters_not_unit_or_in_another_order_are_refused() {
    // sguaba's example: [0.1, 0.2, 0.3, 0.4] would shrink a 1 m vector to 0.797 m.
    let e = refused::<EulerParameters<Ned, Frd>>(
        r#"{"to":"ned","from":"frd","order":"scalar-first","q":[0.1,0.2,0.3,0.4]}"#,
    );
    assert!(
        e.contains("not Euler parameters: q0² + q̲·q̄ − 1 = -7e-1"),
        "{e}"
    );
    assert!(e.contains("normalize"), "{e}");
    // A scalar-last (JPL, ROS) record is refused by its order, not misread.
    let e = refused::<EulerParameters<Ned, Frd>>(
        r#"{"to":"ned","from":"frd","order":"scalar-last","q":[0.0,0.0,0.0,1.0]}"#,
    );
    assert!(
        e.contains(r#""order" is "scalar-last", this type's is "scalar-first""#),
        "{e}"
    );
    // And one with no order at all.
    let e =
        refused::<EulerParameters<Ned, Frd>>(r#"{"to":"ned","from":"frd","q":[1.0,0.0,0.0,0.0]}"#);
    assert!(e.contains("missing field `order`"), "{e}");
    // Parameters that are unit within the tolerance keep their bits.
    let nearly = [1.0 + 8.0 * f64::EPSILON, 0.0, 0.0, 0.0];
    let q = EulerParameters::<Ned, Frd>::from_wxyz_unchecked(nearly);
    let back: EulerParameters<Ned, Frd> =
        serde_json::from_str(&serde_json::to_string(&q).unwrap()).unwrap();
    assert_eq!(back.to_wxyz(), nearly);
}

#[test]
fn nan_is_neither_saved_nor_loaded() {
    let nan = Column::<Ned>::new(1.0, f64::NAN, 0.0);
    let e = serde_json::to_string(&nan).unwrap_err().to_string();
    assert!(
        e.contains("Column: a NaN or infinite element cannot be saved"),
        "{e}"
    );
    assert!(postcard::to_stdvec(&nan).is_err());
    assert!(serde_json::to_string(&Point::<Ned>::new(f64::INFINITY, 0.0, 0.0)).is_err());
    // JSON's null is not a number.
    assert!(refused::<Column<Ned>>(r#"{"base":"ned","column":[1,null,0]}"#).contains("null"));
    // A binary record can hold a NaN: it is refused on loading.
    let mut bytes = postcard::to_stdvec(&Column::<Ned>::new(1.0, 2.0, 3.0)).unwrap();
    let two = 2.0f64.to_le_bytes();
    let at = bytes.windows(8).position(|w| w == two).unwrap();
    bytes[at..at + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    assert!(postcard::from_bytes::<Column<Ned>>(&bytes).is_err());
    let mut bytes = postcard::to_stdvec(&Transform::<Ned, Frd>::identity()).unwrap();
    let one = 1.0f64.to_le_bytes();
    let at = bytes.windows(8).position(|w| w == one).unwrap();
    bytes[at..at + 8].copy_from_slice(&f64::INFINITY.to_le_bytes());
    assert!(postcard::from_bytes::<Transform<Ned, Frd>>(&bytes).is_err());
}

#[test]
fn malformed_records_are_errors_not_panics() {
    for text in [
        "",
        "{}",
        "[]",
        r#"{"to":"ned"}"#,
        r#"{"to":"ned","from":"frd","rows":[[1,0,0],[0,1,0]]}"#,
        r#"{"to":"ned","from":"frd","rows":[[1,0,0],[0,1,0],[0,0,1]],"to":"ned"}"#,
        r#"{"to":1,"from":"frd","rows":[[1,0,0],[0,1,0],[0,0,1]]}"#,
        r#"{"to":"ned","from":"frd","rows":[[1,0,0],[0,1,0],[0,0,1]],"extra":0}"#,
        r#"["ned","frd",[[1,0,0],[0,1,0],[0,0,1]]]"#,
    ] {
        let result = serde_json::from_str::<Transform<Ned, Frd>>(text);
        if text.starts_with("[\"") {
            // A sequence in the record's order is the same record.
            assert!(result.is_ok(), "{text}: {result:?}");
        } else {
            assert!(result.is_err(), "{text}");
        }
    }
    for n in 0..40 {
        let bytes: Vec<u8> = (0..n).map(|i| (i * 37 + 11) as u8).collect();
        let _ = postcard::from_bytes::<Pose<Ned, Frd>>(&bytes);
        let _ = postcard::from_bytes::<EulerParameters<Ned, Frd>>(&bytes);
    }
}

#[test]
fn euler_angles_name_their_sequence() {
    let a = EulerAngles::<Ned, Frd>::try_yaw_pitch_roll(0.5, 0.25, -0.125).unwrap();
    let text = serde_json::to_string(&a).unwrap();
    assert_eq!(
        text,
        r#"{"to":"ned","from":"frd","euler_angles":["intrinsic z-y-x",[0.5,0.25,-0.125]]}"#
    );
    let e = refused::<EulerAngles<Ned, Frd>>(&text.replace("intrinsic z-y-x", "intrinsic z-z-x"));
    assert!(e.contains(r#"not a sequence: "intrinsic z-z-x""#), "{e}");
    let e = refused::<EulerAngles<Enu, Frd>>(&text);
    assert!(e.contains(r#""to" is "ned", this type's is "enu""#), "{e}");
    let nan = r#"{"to":"ned","from":"frd","euler_angles":["intrinsic z-y-x",[0.5,null,0]]}"#;
    assert!(serde_json::from_str::<EulerAngles<Ned, Frd>>(nan).is_err());
}

/// The opt-in repairing load (issue 30): a rotation written with twelve
/// decimals is refused by the plain load, whose error names the repair;
/// as `Repaired` it loads, says how far it was (max |E·Eᵀ − I|, measured
/// here independently), is within 10⁻¹¹ of the rotation it was written
/// from (the decimals' own rounding), and round-trips within 4 ε of the
/// repaired value. A matrix 10⁻³ from orthonormal is still refused.
#[test]
fn a_rounded_rotation_loads_repaired() {
    use hassenpflug::serde_impls::{Repaired, REPAIR_LIMIT};
    let truth = Transform::<Ned, Frd>::from_rotation(Rotation::about_e3(0.3));
    let twelve = |x: f64| (x * 1e12).round() / 1e12;
    let rows = truth.to_rows().map(|r| r.map(twelve));
    let text = format!(r#"{{"to":"ned","from":"frd","rows":{rows:?}}}"#);
    let plain = refused::<Transform<Ned, Frd>>(&text);
    assert!(plain.contains("Repaired<Transform"), "{plain}");
    let loaded: Repaired<Transform<Ned, Frd>> = serde_json::from_str(&text).unwrap();
    let gram = |i: usize, j: usize| (0..3).map(|k| rows[i][k] * rows[j][k]).sum::<f64>();
    let deviation = (0..9)
        .map(|n| (gram(n / 3, n % 3) - f64::from(u8::from(n / 3 == n % 3))).abs())
        .fold(0.0, f64::max);
    assert!(
        (loaded.deviation() - deviation).abs() <= 4.0 * f64::EPSILON,
        "{} against {deviation:e}",
        loaded.deviation()
    );
    assert!(deviation > 1e-14 && deviation < 1e-11, "{deviation:e}");
    let e = loaded.into_value();
    assert!(e.orthonormality_error() <= 4.0 * f64::EPSILON);
    let from_truth = e.to_rotation().angle_to(truth.to_rotation());
    assert!(from_truth < 1e-11, "{from_truth:e}");
    let again: Transform<Ned, Frd> =
        serde_json::from_str(&serde_json::to_string(&e).unwrap()).unwrap();
    let apart = (0..9).fold(0.0f64, |w, n| {
        w.max((again.to_rows()[n / 3][n % 3] - e.to_rows()[n / 3][n % 3]).abs())
    });
    assert!(apart <= 4.0 * f64::EPSILON, "{apart:e}");

    // 10⁻³ from orthonormal: not a rounded rotation.
    let mut off = truth.to_rows();
    off[0][0] += 1e-3;
    let text = format!(r#"{{"to":"ned","from":"frd","rows":{off:?}}}"#);
    let e = refused::<Repaired<Transform<Ned, Frd>>>(&text);
    assert!(e.contains("beyond the repair limit"), "{e}");
    const { assert!(REPAIR_LIMIT < 1e-3) };
    // The names are checked as in the plain load; a reflection is refused.
    let text = format!(r#"{{"to":"enu","from":"frd","rows":{rows:?}}}"#);
    assert!(refused::<Repaired<Transform<Ned, Frd>>>(&text).contains(r#""to" is "enu""#));
    let mirror = r#"{"base":"ned","rotation":[[1,0,0],[0,1,0],[0,0,-1]]}"#;
    assert!(refused::<Repaired<Rotation<Ned>>>(mirror).contains("determinant"));
    // A pose keeps its origin; Euler parameters are divided by their norm.
    let pose = format!(
        r#"{{"to":"ned","from":"frd","rows":[[{}, {}, {}, 10.5],[{}, {}, {}, -2],[{}, {}, {}, 3]]}}"#,
        rows[0][0],
        rows[0][1],
        rows[0][2],
        rows[1][0],
        rows[1][1],
        rows[1][2],
        rows[2][0],
        rows[2][1],
        rows[2][2]
    );
    let p: Repaired<Pose<Ned, Frd>> = serde_json::from_str(&pose).unwrap();
    assert_eq!(p.value().origin().to_array(), [10.5, -2.0, 3.0]);
    assert_eq!(p.value().transform(), e_of(&text_of_rows(rows)));
    let q = r#"{"to":"ned","from":"frd","order":"scalar-first","q":[0.988771077936,0,0,0.149438132474]}"#;
    assert!(serde_json::from_str::<EulerParameters<Ned, Frd>>(q).is_err());
    let q: Repaired<EulerParameters<Ned, Frd>> = serde_json::from_str(q).unwrap();
    assert!(q.deviation() > 0.0 && q.deviation() < 1e-11);
    assert!(q.value().norm_error() <= 2.0 * f64::EPSILON);
    let far = r#"{"to":"ned","from":"frd","order":"scalar-first","q":[0.99,0,0,0.149438132474]}"#;
    assert!(refused::<Repaired<EulerParameters<Ned, Frd>>>(far).contains("repair limit"));
}

fn text_of_rows(rows: [[f64; 3]; 3]) -> String {
    format!(r#"{{"to":"ned","from":"frd","rows":{rows:?}}}"#)
}

fn e_of(text: &str) -> Transform<Ned, Frd> {
    serde_json::from_str::<hassenpflug::serde_impls::Repaired<Transform<Ned, Frd>>>(text)
        .unwrap()
        .into_value()
}

/// The two `serde` blocks of the book's page of common mistakes
/// (`docs/src/common-mistakes.md`, which the book's doctests cannot run:
/// they leave the `serde` feature off), as they are written there.
#[test]
fn the_common_mistakes_pages_serde_blocks() -> Result<(), serde_json::Error> {
    use hassenpflug::serde_impls::Repaired;
    hassenpflug::frame! { pub Imu = "imu"; pub Camera = "camera"; pub World = "world"; pub Robot = "robot"; }
    let file = r#"{"to":"imu","from":"camera","rows":[[0.955336489126,-0.295520206661,0],
              [0.295520206661,0.955336489126,0],[0,0,1]]}"#;
    let plain = serde_json::from_str::<Transform<Imu, Camera>>(file).unwrap_err();
    assert!(plain.to_string().contains("Repaired"));
    let loaded: Repaired<Transform<Imu, Camera>> = serde_json::from_str(file)?;
    assert!(loaded.deviation() < 1e-11);
    let e_imu_camera = loaded.into_value();
    assert!(e_imu_camera.orthonormality_error() < 4.0 * f64::EPSILON);

    let pose = Pose::<World, Robot>::new(
        Transform::from_rotation(Rotation::about_e3(0.7)),
        Point::new(1.25, -3.5, 0.1),
    );
    let text = serde_json::to_string(&pose)?;
    let back: Pose<World, Robot> = serde_json::from_str(&text)?;
    assert_eq!(back, pose);
    Ok(())
}

/// A twist's record names its three bases, and another twist's does not
/// load: of r relative to s is not of s relative to r.
#[test]
fn a_twist_names_its_bases() {
    use hassenpflug::kinematics::Twist;
    let x = Twist::<Frd, Frd, Ned>::new(
        AngularVelocity::new(0.0, 0.0, 1.0),
        Velocity::new(1.0, 2.0, 3.0),
    );
    let text = serde_json::to_string(&x).unwrap();
    assert_eq!(
        text,
        r#"{"in":"frd","of":"frd","relative_to":"ned","twist":[0.0,0.0,1.0,1.0,2.0,3.0]}"#
    );
    let e = refused::<Twist<Frd, Ned, Frd>>(&text);
    assert!(e.contains(r#""of" is "frd", this type's is "ned""#), "{e}");
    let seven = refused::<Twist<Frd, Frd, Ned>>(&text.replace("3.0]", "3.0,4.0]"));
    assert!(
        seven.contains("trailing") || seven.contains("length") || seven.contains("6"),
        "{seven}"
    );
}

/// A joint and a joint rate round-trip and name their frames; a joint's
/// record with a zero axis or an unknown kind is refused, as its checked
/// constructor refuses it.
#[test]
fn joints_and_their_rates() {
    use hassenpflug::kinematics::{Joint, JointRate};
    let home = Pose::<Ned, Frd>::new(
        Transform::from_rotation(Rotation::about_e3(0.3)),
        Point::new(0.5, 0.0, -0.25),
    );
    for joint in [
        Joint::try_revolute(home, hassenpflug::Column::new(0.0, 0.0, 2.0)).unwrap(),
        Joint::try_prismatic(home, hassenpflug::Column::new(1.0, 1.0, 0.0)).unwrap(),
    ] {
        let text = serde_json::to_string(&joint).unwrap();
        assert!(
            text.starts_with(r#"{"parent":"ned","child":"frd","joint":["#),
            "{text}"
        );
        let back: Joint<Ned, Frd> = serde_json::from_str(&text).unwrap();
        assert_eq!(back, joint);
        assert!(refused::<Joint<Enu, Frd>>(&text).contains(r#""parent" is "ned""#));
    }
    let zero = r#"{"parent":"ned","child":"frd","joint":["revolute",[0,0,0],[[1,0,0,0],[0,1,0,0],[0,0,1,0]]]}"#;
    assert!(
        refused::<Joint<Ned, Frd>>(zero).contains("Joint"),
        "{}",
        refused::<Joint<Ned, Frd>>(zero)
    );
    let screw = zero.replace("revolute\",[0,0,0]", "helical\",[0,0,1]");
    assert!(refused::<Joint<Ned, Frd>>(&screw).contains("helical"));
    let rate = JointRate::<Ned, Frd>::new(0.75);
    let text = serde_json::to_string(&rate).unwrap();
    assert_eq!(text, r#"{"parent":"ned","child":"frd","rate":0.75}"#);
    assert_eq!(
        serde_json::from_str::<JointRate<Ned, Frd>>(&text).unwrap(),
        rate
    );
    assert!(refused::<JointRate<Frd, Ned>>(&text).contains(r#""parent" is "ned""#));
}
