//! Every deserialiser of `hassenpflug` and `hassenpflug-frames` (feature
//! `serde`) on arbitrary bytes, as JSON and as postcard: never a panic;
//! whatever loads passes the type's checked constructor (a transformation
//! or a rotation orthonormal within the default tolerance, Euler
//! parameters unit within it, every number finite) and saves again, to
//! the same value. Run by `fuzz/fuzz_targets/deserialize.rs` and, on the
//! committed corpus and random bytes, by `frames/tests/serde.rs`.

#![allow(dead_code)]

use core::fmt::Debug;

use hassenpflug::kinematics::{AngularAcceleration, AngularVelocity, Order1, TensorRate, Velocity};
use hassenpflug::pose::RigidMotion;
use hassenpflug::{Column, EulerParameters, Point, Pose, Rotation, Row, Tensor, Transform};
use hassenpflug_frames::earth::{DaysSinceJ2000, JulianDate};
use hassenpflug_frames::{AzElRange, Geodetic};
use serde::de::DeserializeOwned;
use serde::Serialize;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

hassenpflug_frames::site! {
    pub Site = "site";
}

/// Loads `data` as a `V` both ways; whatever loads must pass `check` and
/// come back from saving as the same value.
fn each<V: Serialize + DeserializeOwned + PartialEq + Debug>(data: &[u8], check: fn(&V) -> bool) {
    if let Ok(v) = serde_json::from_slice::<V>(data) {
        assert!(check(&v), "JSON loaded {v:?}");
        let again: V = serde_json::from_str(&serde_json::to_string(&v).unwrap()).unwrap();
        assert_eq!(again, v);
    }
    if let Ok(v) = postcard::from_bytes::<V>(data) {
        assert!(check(&v), "postcard loaded {v:?}");
        let again: V = postcard::from_bytes(&postcard::to_stdvec(&v).unwrap()).unwrap();
        assert_eq!(again, v);
    }
}

fn finite(x: &[f64]) -> bool {
    x.iter().all(|v| v.is_finite())
}

fn rotation_rows(rows: [[f64; 3]; 3]) -> bool {
    Transform::<S, R>::try_from_rows(rows).is_ok()
}

/// Every deserialiser on `data`.
pub fn check(data: &[u8]) {
    each::<Column<S>>(data, |x| finite(&x.to_array()));
    each::<Row<S>>(data, |x| finite(&x.to_array()));
    each::<Point<S>>(data, |x| finite(&x.to_array()));
    each::<Tensor<S, R>>(data, |x| finite(x.to_rows().as_flattened()));
    each::<Transform<S, R>>(data, |e| rotation_rows(e.to_rows()));
    each::<Rotation<S>>(data, |r| rotation_rows(r.to_rows()));
    each::<EulerParameters<S, R>>(data, |q| {
        EulerParameters::<S, R>::try_from_wxyz(q.to_wxyz()).is_ok()
    });
    each::<Pose<S, R>>(data, |x| {
        rotation_rows(x.transform().to_rows()) && x.is_finite()
    });
    each::<RigidMotion<S>>(data, |m| {
        rotation_rows(m.rotation().to_rows()) && finite(&m.translation().to_array())
    });
    each::<AngularVelocity<S, R, S>>(data, |w| finite(&w.to_array()));
    each::<AngularAcceleration<S, R, S>>(data, |w| finite(&w.to_array()));
    each::<Velocity<S, R>>(data, |v| finite(&v.to_array()));
    each::<hassenpflug::kinematics::Twist<S, R, S>>(data, |x| finite(&x.to_array()));
    each::<hassenpflug::kinematics::SpatialAcceleration<S, R, S>>(data, |x| finite(&x.to_array()));
    each::<hassenpflug::kinematics::JointRate<S, R>>(data, |x| x.value().is_finite());
    each::<hassenpflug::kinematics::Joint<S, R>>(data, |j| {
        (j.axis().norm() - 1.0).abs() <= 4.0 * f64::EPSILON
            && rotation_rows(j.home().transform().to_rows())
    });
    each::<TensorRate<S, R, Order1>>(data, |x| finite(x.to_rows().as_flattened()));
    each::<Geodetic>(data, |g| {
        Geodetic::try_new(g.latitude(), g.longitude(), g.height()).is_ok()
    });
    each::<AzElRange<hassenpflug_frames::Enu<Site>>>(data, |a| {
        AzElRange::<hassenpflug_frames::Enu<Site>>::try_new(a.azimuth(), a.elevation(), a.range())
            .is_ok()
    });
    repaired(data);
    each::<DaysSinceJ2000>(data, |t| DaysSinceJ2000::try_new(t.days()).is_ok());
    each::<JulianDate>(data, |j| {
        let (day, fraction) = j.parts();
        JulianDate::try_from_parts(day, fraction).is_ok()
    });
}

/// The repairing loads: whatever loads is a rotation (or unit parameters)
/// whose record was within the repair limit, loads plainly once saved,
/// and a record the plain type loads comes back repaired within 4 ε of it.
fn repaired(data: &[u8]) {
    use hassenpflug::serde_impls::{Repaired, REPAIR_LIMIT};
    let loaded = serde_json::from_slice::<Repaired<Transform<S, R>>>(data);
    if let Ok(r) = &loaded {
        assert!(r.deviation() <= REPAIR_LIMIT, "{r:?}");
        let e = r.value();
        assert!(rotation_rows(e.to_rows()) && e.orthonormality_error() <= 4.0 * f64::EPSILON);
        let again: Transform<S, R> =
            serde_json::from_str(&serde_json::to_string(&e).unwrap()).unwrap();
        assert_eq!(again, e);
    }
    if let Ok(plain) = serde_json::from_slice::<Transform<S, R>>(data) {
        let e = loaded
            .expect("a record the plain load takes is repaired too")
            .value();
        let rows = (e.to_rows(), plain.to_rows());
        let apart = (0..9).fold(0.0f64, |w, n| {
            w.max((rows.0[n / 3][n % 3] - rows.1[n / 3][n % 3]).abs())
        });
        assert!(
            apart <= 4.0 * f64::EPSILON + plain.orthonormality_error(),
            "{apart:e}"
        );
    }
    if let Ok(q) = serde_json::from_slice::<Repaired<EulerParameters<S, R>>>(data) {
        assert!(
            q.deviation() <= REPAIR_LIMIT && q.value().norm_error() <= 4.0 * f64::EPSILON,
            "{q:?}"
        );
    }
    if let Ok(p) = serde_json::from_slice::<Repaired<Pose<S, R>>>(data) {
        assert!(rotation_rows(p.value().transform().to_rows()) && p.value().is_finite());
    }
}
