//! `serde` for every value type (feature `serde`): each is a record that
//! names its bases by [`Frame::NAME`] beside its numbers, and loads only
//! into the type whose bases have those names, checked as the type's
//! checked constructor checks.
//!
//! | type | record |
//! |---|---|
//! | `Column<A>` | `{"base": "a", "column": [x1, x2, x3]}` |
//! | `Row<A>` | `{"base": "a", "row": [x1, x2, x3]}` |
//! | `Tensor<A, B>` | `{"upper": "a", "lower": "b", "rows": [[…], […], […]]}` |
//! | `Transform<S, R>` (E^s_r) | `{"to": "s", "from": "r", "rows": [[…], […], […]]}` |
//! | `Rotation<S>` | `{"base": "s", "rotation": [[…], […], […]]}` |
//! | `EulerParameters<S, R>` | `{"to": "s", "from": "r", "order": "scalar-first", "q": [q0, q1, q2, q3]}` |
//! | `Point<A>` | `{"frame": "a", "point": [r1, r2, r3]}` |
//! | `Pose<S, R>` (X^s_r) | `{"to": "s", "from": "r", "rows": [[E₁₁, E₁₂, E₁₃, o₁], …]}`: [E^s_r \| r̄^s_{O_r}] |
//! | `RigidMotion<S>` | `{"base": "s", "rows": [[R̄₁₁, R̄₁₂, R̄₁₃, t₁], …]}` |
//! | `AngularVelocity<E, R, S>` | `{"in": "e", "of": "r", "relative_to": "s", "omega": […]}` |
//! | `AngularAcceleration<E, R, S>` | `{"in": "e", "of": "r", "relative_to": "s", "omega_rate": […]}` |
//! | `Twist<E, R, S>` | `{"in": "e", "of": "r", "relative_to": "s", "twist": [ω₁, ω₂, ω₃, v₁, v₂, v₃]}` |
//! | `JointRate<P, C>` | `{"parent": "p", "child": "c", "rate": q̇}` |
//! | `Joint<P, C>` | `{"parent": "p", "child": "c", "joint": ["revolute", [a₁, a₂, a₃], [[E₁₁, E₁₂, E₁₃, o₁], …]]}` (or `"prismatic"`): the kind, the axis in c and the home pose, checked by `Joint::try_revolute` or `try_prismatic` |
//! | `SpatialAcceleration<E, R, S>` | `{"in": "e", "of": "r", "relative_to": "s", "spatial_acceleration": [ω̇₁, …, a₃]}` |
//! | `Derivative<A, W, N>` | `{"base": "a", "taken_in": "w", "order": n, "components": […]}` |
//! | `TensorRate<A, B, N>` | `{"upper": "a", "lower": "b", "order": n, "rows": […]}` |
//! | `EulerParametersRate<S, R>` | `{"to": "s", "from": "r", "order": "scalar-first", "q_rate": [q̇0, …]}` |
//! | `AxisAngleMotion<S, R>` | `{"to": "s", "from": "r", "axis_angle_rates": [[a₁, a₂, a₃], ϑ, [ȧ₁, ȧ₂, ȧ₃], ϑ̇]}` |
//! | `EulerAngles<S, R>` | `{"to": "s", "from": "r", "euler_angles": ["intrinsic z-y-x", [α, β, γ]]}` |
//!
//! What loading checks, and refuses with an error that says what and by
//! how much:
//!
//! - **the names**: every base name against the target type's
//!   ([`Frame::NAME`]); a file written for `Transform<Ned, Frd>` does not
//!   load as `Transform<Enu, Frd>`, and the error names both. The names
//!   are what is checked: two bases with the same symbol are one base to
//!   a file;
//! - **the content**, as the checked constructors do: a transformation, a
//!   rotation and a pose's or a motion's matrix by
//!   [`Transform::try_from_rows`] (orthonormal and proper within its
//!   tolerance), Euler parameters by
//!   [`EulerParameters::try_from_wxyz`] (unit norm within its tolerance)
//!   and their order by name, so that a scalar-last (JPL, ROS) file is
//!   refused, not misread;
//! - **finiteness**: every number of every type. JSON cannot hold NaN or
//!   an infinity, and no checked constructor accepts one, so saving a value
//!   with a NaN or infinite element is an error too, in every format:
//!   nothing is written that could not be read back.
//!
//! What is saved is loaded bit for bit, **with `serde_json`'s
//! `float_roundtrip` feature** (`serde_json = { version = "1", features =
//! ["float_roundtrip"] }`): without it serde_json's parser may read the
//! last digit of an `f64` one ulp off, and a saved rotation comes back a
//! few ε from what was saved. Euler parameters within the tolerance are
//! kept as they are, not renormalised.
//!
//! ## Repairing a record written with too few digits
//!
//! A file whose rotation was written with a dozen decimals is a
//! rotation only to about 10⁻¹², far outside the checks' 128 ε, and is
//! refused; so is one written with four. Loading it as [`Repaired<X>`]
//! instead is the opt-in repair: the same record, the same names checked,
//! then the matrix replaced by its nearest rotation
//! ([`Transform::try_orthonormalize`]) or the parameters divided by their
//! norm, with the amount repaired kept beside the value
//! ([`Repaired::deviation`]: max |E·Eᵀ − I|, or |q·q − 1|). Above
//! [`REPAIR_LIMIT`], 10⁻⁴, it still refuses: that is a wrong matrix, not
//! a rounded one.
//!
//! ```
//! # #[cfg(feature = "serde")] {
//! use hassenpflug::serde_impls::Repaired;
//! use hassenpflug::Transform;
//! hassenpflug::frame! { pub Ned = "ned"; pub Frd = "frd"; }
//! // A rotation about ē_3 by 0.3 rad, written with twelve decimals.
//! let text = r#"{"to":"ned","from":"frd","rows":[[0.955336489126,-0.295520206661,0],
//!     [0.295520206661,0.955336489126,0],[0,0,1]]}"#;
//! assert!(serde_json::from_str::<Transform<Ned, Frd>>(text).is_err());
//! let loaded: Repaired<Transform<Ned, Frd>> = serde_json::from_str(text).unwrap();
//! assert!(loaded.deviation() > 1e-13 && loaded.deviation() < 1e-11);
//! let e: Transform<Ned, Frd> = loaded.into_value();
//! assert!(e.orthonormality_error() < 4.0 * f64::EPSILON);
//! # }
//! ```
//!
//! ```
//! # #[cfg(feature = "serde")] {
//! use hassenpflug::{Rotation, Transform};
//! hassenpflug::frame! { pub Ned = "ned"; pub Frd = "frd"; pub Enu = "enu"; }
//! let e: Transform<Ned, Frd> = Transform::from_rotation(Rotation::about_e3(0.3));
//! let text = serde_json::to_string(&e).unwrap();
//! assert!(text.starts_with(r#"{"to":"ned","from":"frd","rows":[["#));
//! let back: Transform<Ned, Frd> = serde_json::from_str(&text).unwrap();
//! assert_eq!(back, e);
//! let wrong = serde_json::from_str::<Transform<Enu, Frd>>(&text).unwrap_err();
//! assert!(wrong.to_string().contains(r#"the record's "to" is "ned", this type's is "enu""#));
//! # }
//! ```

use core::fmt;
use core::marker::PhantomData;

use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::ser::{self, SerializeStruct, Serializer};
use serde::{Deserialize, Serialize};

use crate::kernel::scalar::lit;

use crate::kinematics::{
    AngularAcceleration, AngularVelocity, Derivative, Order, SpatialAcceleration, TensorRate, Twist,
};
use crate::pose::RigidMotion;
use crate::{
    Column, EulerParameters, EulerParametersRate, Frame, Point, Pose, Rotation, Row, Scalar,
    Tensor, Transform,
};

/// A record's fixed fields: each key with the value the target type
/// expects there (a base's name, the order of the parameters, a
/// derivative's order). With [`save`] and [`load`], the way a crate that
/// defines its own tagged types (as `hassenpflug-frames` does) writes
/// records like this crate's: the fixed fields first, checked on loading
/// and named in the error, then the data.
///
/// ```
/// use hassenpflug::serde_impls::{load, save, Expected};
/// use serde::{Deserialize, Deserializer, Serialize, Serializer};
///
/// /// A wind velocity in some base, saved as `{"base": "ned", "wind": [..]}`.
/// #[derive(Debug, PartialEq)]
/// struct Wind([f64; 3]);
/// const FIELDS: &[(&str, Expected)] = &[("base", Expected::Name("ned"))];
/// impl Serialize for Wind {
///     fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
///         let finite = self.0.iter().all(|x| x.is_finite());
///         save(s, "Wind", FIELDS, "wind", &self.0, finite)
///     }
/// }
/// impl<'de> Deserialize<'de> for Wind {
///     fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
///         load(d, "Wind", FIELDS, &["base", "wind"]).map(Wind)
///     }
/// }
/// let text = serde_json::to_string(&Wind([1.0, -2.0, 0.5])).unwrap();
/// assert_eq!(text, r#"{"base":"ned","wind":[1.0,-2.0,0.5]}"#);
/// assert_eq!(serde_json::from_str::<Wind>(&text).unwrap(), Wind([1.0, -2.0, 0.5]));
/// let wrong = serde_json::from_str::<Wind>(r#"{"base":"enu","wind":[0,0,0]}"#);
/// assert!(wrong.unwrap_err().to_string().contains(r#""base" is "enu""#));
/// assert!(serde_json::to_string(&Wind([f64::NAN, 0.0, 0.0])).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Expected {
    /// A name: the field holds this string (a base's [`Frame::NAME`]).
    Name(&'static str),
    /// A count: the field holds this unsigned integer (a derivative's order).
    Count(u64),
}

/// Writes the record `{key₁: value₁, …, data_key: data}`: each fixed
/// field of `fields` with its expected value, then the data.
///
/// # Errors
/// The serializer's error if `finite` is false (the caller says whether
/// every number of `data` is finite: a NaN or an infinity is never
/// written, as no checked constructor would load it back), or if the
/// serializer fails. [`Expected`] has an example.
pub fn save<S: Serializer, D: Serialize>(
    serializer: S,
    type_name: &'static str,
    fields: &[(&'static str, Expected)],
    data_key: &'static str,
    data: &D,
    finite: bool,
) -> Result<S::Ok, S::Error> {
    if !finite {
        return Err(ser::Error::custom(format_args!(
            "{type_name}: a NaN or infinite element cannot be saved (JSON cannot hold it, and \
             no checked constructor would load it back)"
        )));
    }
    let mut record = serializer.serialize_struct(type_name, fields.len() + 1)?;
    for (key, expected) in fields {
        match *expected {
            Expected::Name(name) => record.serialize_field(key, name)?,
            Expected::Count(n) => record.serialize_field(key, &n)?,
        }
    }
    record.serialize_field(data_key, data)?;
    record.end()
}

/// Reads one fixed field and checks it against the target type's value.
struct FixedField {
    type_name: &'static str,
    key: &'static str,
    expected: Expected,
}

impl<'de> DeserializeSeed<'de> for FixedField {
    type Value = ();

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<(), D::Error> {
        match self.expected {
            Expected::Name(_) => deserializer.deserialize_str(self),
            Expected::Count(_) => deserializer.deserialize_u64(self),
        }
    }
}

impl Visitor<'_> for FixedField {
    type Value = ();

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.expected {
            Expected::Name(name) => write!(f, "the name \"{name}\" for \"{}\"", self.key),
            Expected::Count(n) => write!(f, "the number {n} for \"{}\"", self.key),
        }
    }

    fn visit_str<E: de::Error>(self, found: &str) -> Result<(), E> {
        match self.expected {
            Expected::Name(name) if name == found => Ok(()),
            Expected::Name(name) => Err(E::custom(format_args!(
                "{}: the record's \"{}\" is \"{found}\", this type's is \"{name}\"",
                self.type_name, self.key
            ))),
            Expected::Count(_) => Err(E::invalid_type(de::Unexpected::Str(found), &self)),
        }
    }

    fn visit_u64<E: de::Error>(self, found: u64) -> Result<(), E> {
        match self.expected {
            Expected::Count(n) if n == found => Ok(()),
            Expected::Count(n) => Err(E::custom(format_args!(
                "{}: the record's \"{}\" is {found}, this type's is {n}",
                self.type_name, self.key
            ))),
            Expected::Name(_) => Err(E::invalid_type(de::Unexpected::Unsigned(found), &self)),
        }
    }
}

/// The field key a map record names, as an index into the record's keys.
struct Key<'a> {
    keys: &'a [&'static str],
}

impl<'de> DeserializeSeed<'de> for Key<'_> {
    type Value = usize;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<usize, D::Error> {
        deserializer.deserialize_identifier(self)
    }
}

impl Visitor<'_> for Key<'_> {
    type Value = usize;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "one of the keys {:?}", self.keys)
    }

    fn visit_str<E: de::Error>(self, key: &str) -> Result<usize, E> {
        self.keys
            .iter()
            .position(|k| *k == key)
            .ok_or_else(|| E::unknown_field(key, &[]))
    }

    fn visit_u64<E: de::Error>(self, index: u64) -> Result<usize, E> {
        usize::try_from(index)
            .ok()
            .filter(|i| *i < self.keys.len())
            .ok_or_else(|| E::invalid_value(de::Unexpected::Unsigned(index), &self))
    }
}

/// Reads a record of fixed fields and one data field, in order (a binary
/// format's sequence) or by key (JSON's map, any order, each key once).
struct Record<'a, D> {
    type_name: &'static str,
    fields: &'a [(&'static str, Expected)],
    keys: &'a [&'static str],
    data: PhantomData<D>,
}

impl<'de, D: Deserialize<'de>> Visitor<'de> for Record<'_, D> {
    type Value = D;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "a {} record with the keys {:?}",
            self.type_name, self.keys
        )
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<D, A::Error> {
        for (i, (key, expected)) in self.fields.iter().enumerate() {
            let field = FixedField {
                type_name: self.type_name,
                key,
                expected: *expected,
            };
            seq.next_element_seed(field)?
                .ok_or_else(|| de::Error::invalid_length(i, &self))?;
        }
        seq.next_element()?
            .ok_or_else(|| de::Error::invalid_length(self.fields.len(), &self))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<D, A::Error> {
        let n = self.fields.len();
        let mut seen = [false; 8];
        let mut data = None;
        while let Some(index) = map.next_key_seed(Key { keys: self.keys })? {
            if seen[index] {
                return Err(de::Error::duplicate_field(self.keys[index]));
            }
            seen[index] = true;
            if index < n {
                let (key, expected) = self.fields[index];
                map.next_value_seed(FixedField {
                    type_name: self.type_name,
                    key,
                    expected,
                })?;
            } else {
                data = Some(map.next_value()?);
            }
        }
        if let Some(missing) = (0..=n).find(|i| !seen[*i]) {
            return Err(de::Error::missing_field(self.keys[missing]));
        }
        data.ok_or_else(|| de::Error::missing_field(self.keys[n]))
    }
}

/// Reads the record `{key₁: value₁, …, data_key: data}` (the keys are
/// `keys`, the fixed fields' in the order of `fields`, the data's last)
/// and returns the data, every fixed field checked. The caller checks the
/// data's content, as its type's checked constructor does.
///
/// # Errors
/// The deserializer's error naming `type_name` and the field: a fixed
/// field whose value is not the expected one (both values named), an
/// unknown, repeated or missing field, or data that does not parse.
/// [`Expected`] has an example.
pub fn load<'de, De: Deserializer<'de>, D: Deserialize<'de>>(
    deserializer: De,
    type_name: &'static str,
    fields: &[(&'static str, Expected)],
    keys: &'static [&'static str],
) -> Result<D, De::Error> {
    deserializer.deserialize_struct(
        type_name,
        keys,
        Record {
            type_name,
            fields,
            keys,
            data: PhantomData,
        },
    )
}

fn all_finite<T: Scalar>(x: &[T]) -> bool {
    x.iter().all(|v| v.is_finite())
}

fn refuse_non_finite<E: de::Error>(type_name: &'static str) -> E {
    E::custom(format_args!(
        "{type_name}: an element is NaN or infinite (binary formats can hold one; no checked \
         constructor accepts it)"
    ))
}

/// `serde` for a type whose record is fixed fields and one array of
/// numbers, from its parts:
/// `name, [generics], fields, keys, data key, data type, to data, from data`.
macro_rules! record {
    (
        $name:literal, $ty:ident < $($tag:ident : $bound:path),* >,
        fields: [$(($key:literal, $expected:expr)),*],
        data: $data_key:literal as $data:ty,
        save: |$s:ident| $to:expr,
        load: |$d:ident| $from:expr $(,)?
    ) => {
        impl<$($tag: $bound,)* T: Scalar + Serialize> Serialize for $ty<$($tag,)* T> {
            fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
                let $s = *self;
                let data: $data = $to;
                let finite = all_finite(Flat::<T>::flat(&data));
                save(serializer, $name, &[$(($key, $expected)),*], $data_key, &data, finite)
            }
        }

        impl<'de, $($tag: $bound,)* T> Deserialize<'de> for $ty<$($tag,)* T>
        where
            T: Scalar + Deserialize<'de> + fmt::Display + fmt::LowerExp,
        {
            fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
                const KEYS: &[&str] = &[$($key,)* $data_key];
                let $d: $data = load(deserializer, $name, &[$(($key, $expected)),*], KEYS)?;
                if !all_finite(Flat::<T>::flat(&$d)) {
                    return Err(refuse_non_finite($name));
                }
                $from
            }
        }
    };
}

/// The numbers of a record's data, in one slice.
trait Flat<T> {
    fn flat(&self) -> &[T];
}

impl<T, const N: usize> Flat<T> for [T; N] {
    fn flat(&self) -> &[T] {
        self
    }
}

impl<T, const N: usize, const M: usize> Flat<T> for [[T; N]; M] {
    fn flat(&self) -> &[T] {
        self.as_flattened()
    }
}

fn name<F: Frame>() -> Expected {
    Expected::Name(F::NAME)
}

fn order<N: Order>() -> Expected {
    Expected::Count(<N::Count as typenum::Unsigned>::U64)
}

fn rows_3x4<T: Copy>(e: [[T; 3]; 3], o: [T; 3]) -> [[T; 4]; 3] {
    core::array::from_fn(|i| [e[i][0], e[i][1], e[i][2], o[i]])
}

fn split_3x4<T: Copy>(rows: [[T; 4]; 3]) -> ([[T; 3]; 3], [T; 3]) {
    (
        rows.map(|r| [r[0], r[1], r[2]]),
        [rows[0][3], rows[1][3], rows[2][3]],
    )
}

/// A checked constructor's error, as the deserialiser's, with the type.
fn refused<E: de::Error>(type_name: &'static str, error: impl fmt::Display) -> E {
    E::custom(format_args!("{type_name}: {error}"))
}

/// A matrix's refusal; where it is only not orthonormal, with the way to
/// load it repaired.
fn refused_matrix<E: de::Error, T: fmt::Display + fmt::LowerExp>(
    type_name: &'static str,
    error: crate::RotationMatrixError<T>,
) -> E {
    match error {
        crate::RotationMatrixError::NotOrthonormal { .. } => E::custom(format_args!(
            "{type_name}: {error}; or load it as `serde_impls::Repaired<{type_name}<..>>`, which \
             repairs a matrix up to {REPAIR_LIMIT:e} from orthonormal and says by how much"
        )),
        error => refused(type_name, error),
    }
}

record! {
    "Column", Column<A: Frame>,
    fields: [("base", name::<A>())],
    data: "column" as [T; 3],
    save: |x| x.to_array(),
    load: |d| Ok(Column::from_array(d)),
}

record! {
    "Row", Row<A: Frame>,
    fields: [("base", name::<A>())],
    data: "row" as [T; 3],
    save: |x| x.to_array(),
    load: |d| Ok(Row::from_array(d)),
}

record! {
    "Point", Point<A: Frame>,
    fields: [("frame", name::<A>())],
    data: "point" as [T; 3],
    save: |x| x.to_array(),
    load: |d| Ok(Point::from_array(d)),
}

record! {
    "Tensor", Tensor<A: Frame, B: Frame>,
    fields: [("upper", name::<A>()), ("lower", name::<B>())],
    data: "rows" as [[T; 3]; 3],
    save: |x| x.to_rows(),
    load: |d| Ok(Tensor::from_rows(d)),
}

record! {
    "Transform", Transform<S: Frame, R: Frame>,
    fields: [("to", name::<S>()), ("from", name::<R>())],
    data: "rows" as [[T; 3]; 3],
    save: |x| x.to_rows(),
    load: |d| Transform::try_from_rows(d).map_err(|e| refused_matrix("Transform", e)),
}

record! {
    "Rotation", Rotation<S: Frame>,
    fields: [("base", name::<S>())],
    data: "rotation" as [[T; 3]; 3],
    save: |x| x.to_rows(),
    load: |d| Rotation::try_from_rows(d).map_err(|e| refused_matrix("Rotation", e)),
}

record! {
    "EulerParameters", EulerParameters<S: Frame, R: Frame>,
    fields: [("to", name::<S>()), ("from", name::<R>()), ("order", Expected::Name("scalar-first"))],
    data: "q" as [T; 4],
    save: |x| x.to_wxyz(),
    // Checked as `try_from_wxyz` checks, and kept bit for bit.
    load: |d| EulerParameters::<S, R, T>::try_from_wxyz(d)
        .map(|_| EulerParameters::from_wxyz_unchecked(d))
        .map_err(|e| refused("EulerParameters", e)),
}

record! {
    "Pose", Pose<S: Frame, R: Frame>,
    fields: [("to", name::<S>()), ("from", name::<R>())],
    data: "rows" as [[T; 4]; 3],
    save: |x| rows_3x4(x.transform().to_rows(), x.origin().to_array()),
    load: |d| {
        let (e, o) = split_3x4(d);
        Transform::try_from_rows(e)
            .map(|e| Pose::new(e, Point::from_array(o)))
            .map_err(|e| refused_matrix("Pose", e))
    },
}

record! {
    "RigidMotion", RigidMotion<S: Frame>,
    fields: [("base", name::<S>())],
    data: "rows" as [[T; 4]; 3],
    save: |x| rows_3x4(x.rotation().to_rows(), x.translation().to_array()),
    load: |d| {
        let (r, t) = split_3x4(d);
        Rotation::try_from_rows(r)
            .map(|r| RigidMotion::new(r, Column::from_array(t)))
            .map_err(|e| refused("RigidMotion", e))
    },
}

record! {
    "AngularVelocity", AngularVelocity<E: Frame, R: Frame, S: Frame>,
    fields: [("in", name::<E>()), ("of", name::<R>()), ("relative_to", name::<S>())],
    data: "omega" as [T; 3],
    save: |x| x.to_array(),
    load: |d| Ok(AngularVelocity::from_array(d)),
}

record! {
    "Twist", Twist<E: Frame, R: Frame, S: Frame>,
    fields: [("in", name::<E>()), ("of", name::<R>()), ("relative_to", name::<S>())],
    data: "twist" as [T; 6],
    save: |x| x.to_array(),
    load: |d| Ok(Twist::from_data(d)),
}

record! {
    "SpatialAcceleration", SpatialAcceleration<E: Frame, R: Frame, S: Frame>,
    fields: [("in", name::<E>()), ("of", name::<R>()), ("relative_to", name::<S>())],
    data: "spatial_acceleration" as [T; 6],
    save: |x| x.to_array(),
    load: |d| Ok(SpatialAcceleration::from_data(d)),
}

record! {
    "AngularAcceleration", AngularAcceleration<E: Frame, R: Frame, S: Frame>,
    fields: [("in", name::<E>()), ("of", name::<R>()), ("relative_to", name::<S>())],
    data: "omega_rate" as [T; 3],
    save: |x| x.to_array(),
    load: |d| Ok(AngularAcceleration::from_array(d)),
}

record! {
    "Derivative", Derivative<A: Frame, W: Frame, N: Order>,
    fields: [("base", name::<A>()), ("taken_in", name::<W>()), ("order", order::<N>())],
    data: "components" as [T; 3],
    save: |x| x.to_array(),
    load: |d| Ok(Derivative::from_array(d)),
}

record! {
    "TensorRate", TensorRate<A: Frame, B: Frame, N: Order>,
    fields: [("upper", name::<A>()), ("lower", name::<B>()), ("order", order::<N>())],
    data: "rows" as [[T; 3]; 3],
    save: |x| x.to_rows(),
    load: |d| Ok(TensorRate::from_rows(d)),
}

record! {
    "EulerParametersRate", EulerParametersRate<S: Frame, R: Frame>,
    fields: [("to", name::<S>()), ("from", name::<R>()), ("order", Expected::Name("scalar-first"))],
    data: "q_rate" as [T; 4],
    save: |x| x.to_wxyz(),
    load: |d| Ok(EulerParametersRate::from_wxyz(d)),
}

/// `{"to": "s", "from": "r", "axis_angle_rates": [[a₁, a₂, a₃], ϑ, [ȧ₁, ȧ₂, ȧ₃], ϑ̇]}`,
/// checked by [`AxisAngleMotion::try_new`](crate::kinematics::AxisAngleMotion::try_new).
impl<S: Frame, R: Frame, T: Scalar + Serialize> Serialize
    for crate::kinematics::AxisAngleMotion<S, R, T>
{
    fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
        let (axis, angle) = (self.axis().to_array(), self.angle());
        let (rate, angle_rate) = (self.axis_rate().to_array(), self.angle_rate());
        let finite =
            all_finite(&axis) && all_finite(&rate) && angle.is_finite() && angle_rate.is_finite();
        let fields = [("to", name::<S>()), ("from", name::<R>())];
        let data = (axis, angle, rate, angle_rate);
        save(
            serializer,
            "AxisAngleMotion",
            &fields,
            "axis_angle_rates",
            &data,
            finite,
        )
    }
}

impl<'de, S: Frame, R: Frame, T: Scalar + Deserialize<'de>> Deserialize<'de>
    for crate::kinematics::AxisAngleMotion<S, R, T>
{
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        let fields = [("to", name::<S>()), ("from", name::<R>())];
        let (axis, angle, rate, angle_rate): ([T; 3], T, [T; 3], T) = load(
            deserializer,
            "AxisAngleMotion",
            &fields,
            &["to", "from", "axis_angle_rates"],
        )?;
        let checked = crate::kinematics::AxisAngleMotion::<S, R, T>::try_new(
            Column::from_array(axis),
            angle,
            Derivative::from_array(rate),
            angle_rate,
        )
        .map_err(|e| refused("AxisAngleMotion", e))?;
        // `try_new` normalises ā and takes ȧ's part along it off; a record it
        // changes by no more than rounding (one this crate saved) keeps
        // its bits.
        let tolerance = T::epsilon() * lit(4.0);
        let near = |a: [T; 3], b: [T; 3]| {
            (0..3).all(|i| (a[i] - b[i]).abs() <= tolerance * (T::one() + b[i].abs()))
        };
        if near(checked.axis().to_array(), axis) && near(checked.axis_rate().to_array(), rate) {
            Ok(crate::kinematics::AxisAngleMotion::from_data(
                crate::kernel::kinematics::AxisAngleState {
                    axis,
                    angle,
                    axis_rate: rate,
                    angle_rate,
                },
            ))
        } else {
            Ok(checked)
        }
    }
}

/// A [`Sequence`](crate::euler_angles::Sequence) is its name,
/// `"intrinsic z-y-x"`: read back by the same words.
impl Serialize for crate::euler_angles::Sequence {
    fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
        serializer.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for crate::euler_angles::Sequence {
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        struct Name;
        impl Visitor<'_> for Name {
            type Value = crate::euler_angles::Sequence;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a sequence such as \"intrinsic z-y-x\"")
            }
            fn visit_str<E: de::Error>(self, text: &str) -> Result<Self::Value, E> {
                crate::euler_angles::Sequence::ALL
                    .into_iter()
                    .find(|s| {
                        let mut buffer = [0u8; 16];
                        let mut w = Writer { buffer: &mut buffer, len: 0 };
                        fmt::write(&mut w, format_args!("{s}")).is_ok() && w.text() == text
                    })
                    .ok_or_else(|| {
                        E::custom(format_args!(
                            "not a sequence: \"{text}\" (write \"intrinsic z-y-x\", \"extrinsic x-y-z\", …)"
                        ))
                    })
            }
        }
        deserializer.deserialize_str(Name)
    }
}

/// A sequence's name, written without allocating.
struct Writer<'a> {
    buffer: &'a mut [u8; 16],
    len: usize,
}

impl Writer<'_> {
    fn text(&self) -> &str {
        core::str::from_utf8(&self.buffer[..self.len]).unwrap_or("")
    }
}

impl fmt::Write for Writer<'_> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let end = self.len + s.len();
        if end > self.buffer.len() {
            return Err(fmt::Error);
        }
        self.buffer[self.len..end].copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

/// `{"to": "s", "from": "r", "euler_angles": ["intrinsic z-y-x", [α, β, γ]]}`.
impl<S: Frame, R: Frame, T: Scalar + Serialize> Serialize
    for crate::euler_angles::EulerAngles<S, R, T>
{
    fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
        let angles = self.angles();
        let fields = [("to", name::<S>()), ("from", name::<R>())];
        let data = (self.sequence(), angles);
        save(
            serializer,
            "EulerAngles",
            &fields,
            "euler_angles",
            &data,
            all_finite(&angles),
        )
    }
}

impl<'de, S: Frame, R: Frame, T: Scalar + Deserialize<'de>> Deserialize<'de>
    for crate::euler_angles::EulerAngles<S, R, T>
{
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        let fields = [("to", name::<S>()), ("from", name::<R>())];
        let (sequence, angles): (crate::euler_angles::Sequence, [T; 3]) = load(
            deserializer,
            "EulerAngles",
            &fields,
            &["to", "from", "euler_angles"],
        )?;
        crate::euler_angles::EulerAngles::try_new(sequence, angles)
            .map_err(|e| refused("EulerAngles", e))
    }
}

/// The largest deviation a [`Repaired`] load repairs: max |E·Eᵀ − I| of a
/// matrix, |q·q − 1| of Euler parameters. Four decimals leave about
/// 10⁻⁴; beyond this a record is refused as not a rotation at all.
pub const REPAIR_LIMIT: f64 = 1e-4;

/// A value loaded by repairing its record: a matrix replaced by its
/// nearest rotation (the polar factor, [`Transform::try_orthonormalize`]),
/// Euler parameters divided by their norm, and how far the record was
/// from valid, [`deviation`](Self::deviation). For files written with
/// fewer digits than the checks need; the record is the plain type's
/// (module docs), its names checked the same way. Loading only: save the
/// value itself.
///
/// Implemented for `Transform<S, R, T>`, `Rotation<S, T>`,
/// `EulerParameters<S, R, T>` and `Pose<S, R, T>` (whose matrix is
/// repaired and origin kept).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Repaired<X, T = f64> {
    value: X,
    deviation: T,
}

impl<X: Copy, T: Copy> Repaired<X, T> {
    /// The repaired value.
    #[must_use]
    pub fn value(&self) -> X {
        self.value
    }

    /// The repaired value, taken out.
    #[must_use]
    pub fn into_value(self) -> X {
        self.value
    }

    /// How far the record was from valid: max |E·Eᵀ − I| of its matrix as
    /// written, or |q·q − 1| of its parameters (0 for a record the plain
    /// type would load, up to rounding).
    #[must_use]
    pub fn deviation(&self) -> T {
        self.deviation
    }
}

/// The repair of a matrix as written: its nearest rotation and
/// max |E·Eᵀ − I|, or the refusal beyond [`REPAIR_LIMIT`].
fn repair_rows<T: Scalar + fmt::Display + fmt::LowerExp, E: de::Error>(
    type_name: &'static str,
    rows: [[T; 3]; 3],
) -> Result<([[T; 3]; 3], T), E> {
    let as_written = crate::kernel::matrix::from_rows(rows);
    let deviation = crate::kernel::orthonormal::orthonormality_error(&as_written).max(
        crate::kernel::orthonormal::orthonormality_error(&crate::kernel::matrix::transpose(
            as_written,
        )),
    );
    let limit: T = lit(REPAIR_LIMIT);
    if crate::kernel::orthonormal::not_within(deviation, limit) {
        return Err(E::custom(format_args!(
            "{type_name}: rows {deviation:e} from orthonormal (max |E·Eᵀ − I|), beyond the \
             repair limit {limit:e}: not a rounded rotation"
        )));
    }
    match crate::kernel::orthonormal::nearest_rotation(
        &as_written,
        crate::kernel::scalar::default_tolerance(),
    ) {
        Ok(q) => Ok((crate::kernel::matrix::to_rows(q), deviation)),
        Err(e) => Err(refused(type_name, e)),
    }
}

/// `impl Deserialize for Repaired<$ty>`: the plain record, then the repair.
macro_rules! repaired {
    (
        $name:literal, $ty:ident < $($tag:ident : $bound:path),* >,
        fields: [$(($key:literal, $expected:expr)),*],
        data: $data_key:literal as $data:ty,
        repair: |$d:ident| $repair:expr $(,)?
    ) => {
        impl<'de, $($tag: $bound,)* T> Deserialize<'de> for Repaired<$ty<$($tag,)* T>, T>
        where
            T: Scalar + Deserialize<'de> + fmt::Display + fmt::LowerExp,
        {
            fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
                const KEYS: &[&str] = &[$($key,)* $data_key];
                let $d: $data = load(deserializer, $name, &[$(($key, $expected)),*], KEYS)?;
                if !all_finite(Flat::<T>::flat(&$d)) {
                    return Err(refuse_non_finite($name));
                }
                let (value, deviation) = $repair;
                Ok(Repaired { value, deviation })
            }
        }
    };
}

repaired! {
    "Transform", Transform<S: Frame, R: Frame>,
    fields: [("to", name::<S>()), ("from", name::<R>())],
    data: "rows" as [[T; 3]; 3],
    repair: |d| {
        let (rows, deviation) = repair_rows("Transform", d)?;
        (Transform::from_rows_unchecked(rows), deviation)
    },
}

repaired! {
    "Rotation", Rotation<S: Frame>,
    fields: [("base", name::<S>())],
    data: "rotation" as [[T; 3]; 3],
    repair: |d| {
        let (rows, deviation) = repair_rows("Rotation", d)?;
        (Rotation::from_rows_unchecked(rows), deviation)
    },
}

repaired! {
    "Pose", Pose<S: Frame, R: Frame>,
    fields: [("to", name::<S>()), ("from", name::<R>())],
    data: "rows" as [[T; 4]; 3],
    repair: |d| {
        let (e, o) = split_3x4(d);
        let (rows, deviation) = repair_rows("Pose", e)?;
        (Pose::new(Transform::from_rows_unchecked(rows), Point::from_array(o)), deviation)
    },
}

repaired! {
    "EulerParameters", EulerParameters<S: Frame, R: Frame>,
    fields: [("to", name::<S>()), ("from", name::<R>()), ("order", Expected::Name("scalar-first"))],
    data: "q" as [T; 4],
    repair: |d| {
        let norm_squared = crate::kernel::quaternion::dot4(&d, &d);
        let deviation = (norm_squared - T::one()).abs();
        let limit: T = lit(REPAIR_LIMIT);
        if crate::kernel::orthonormal::not_within(deviation, limit) {
            return Err(de::Error::custom(format_args!(
                "EulerParameters: q·q is {norm_squared}, {deviation:e} from 1, beyond the \
                 repair limit {limit:e}: not rounded Euler parameters"
            )));
        }
        let q = EulerParameters::try_normalize_wxyz(d).map_err(|e| refused("EulerParameters", e))?;
        (q, deviation)
    },
}

impl<P: Frame, C: Frame, T: Scalar + Serialize> Serialize
    for crate::kinematics::JointRate<P, C, T>
{
    fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
        let fields = [("parent", name::<P>()), ("child", name::<C>())];
        let rate = self.value();
        save(
            serializer,
            "JointRate",
            &fields,
            "rate",
            &rate,
            rate.is_finite(),
        )
    }
}

impl<'de, P: Frame, C: Frame, T> Deserialize<'de> for crate::kinematics::JointRate<P, C, T>
where
    T: Scalar + Deserialize<'de>,
{
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        let fields = [("parent", name::<P>()), ("child", name::<C>())];
        let rate: T = load(
            deserializer,
            "JointRate",
            &fields,
            &["parent", "child", "rate"],
        )?;
        if !rate.is_finite() {
            return Err(refuse_non_finite("JointRate"));
        }
        Ok(Self::new(rate))
    }
}

/// A joint's kind as its record writes it.
fn joint_kind_name(kind: crate::kinematics::JointKind) -> &'static str {
    match kind {
        crate::kinematics::JointKind::Revolute => "revolute",
        crate::kinematics::JointKind::Prismatic => "prismatic",
    }
}

impl<P: Frame, C: Frame, T: Scalar + Serialize> Serialize for crate::kinematics::Joint<P, C, T> {
    fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
        let fields = [("parent", name::<P>()), ("child", name::<C>())];
        let home = self.home();
        let rows = rows_3x4(home.transform().to_rows(), home.origin().to_array());
        let axis = self.axis().to_array();
        let finite = all_finite(&axis) && all_finite(rows.as_flattened());
        let data = (joint_kind_name(self.kind()), axis, rows);
        save(serializer, "Joint", &fields, "joint", &data, finite)
    }
}

impl<'de, P: Frame, C: Frame, T> Deserialize<'de> for crate::kinematics::Joint<P, C, T>
where
    T: Scalar + Deserialize<'de> + fmt::Display + fmt::LowerExp,
{
    fn deserialize<De: Deserializer<'de>>(deserializer: De) -> Result<Self, De::Error> {
        use crate::kinematics::Joint;
        let fields = [("parent", name::<P>()), ("child", name::<C>())];
        let (kind, axis, rows): (alloc_free::Kind, [T; 3], [[T; 4]; 3]) = load(
            deserializer,
            "Joint",
            &fields,
            &["parent", "child", "joint"],
        )?;
        if !all_finite(&axis) || !all_finite(rows.as_flattened()) {
            return Err(refuse_non_finite("Joint"));
        }
        let (e, o) = split_3x4(rows);
        let e = Transform::try_from_rows(e).map_err(|e| refused_matrix("Joint", e))?;
        let home = Pose::new(e, Point::from_array(o));
        let axis = Column::from_array(axis);
        match kind {
            alloc_free::Kind::Revolute => Joint::try_revolute(home, axis),
            alloc_free::Kind::Prismatic => Joint::try_prismatic(home, axis),
        }
        .map_err(|e| refused("Joint", e))
    }
}

/// The joint's kind read without allocating (`no_std`): one of two names.
mod alloc_free {
    use core::fmt;
    use serde::de::{self, Deserialize, Deserializer, Visitor};

    pub(super) enum Kind {
        Revolute,
        Prismatic,
    }

    impl<'de> Deserialize<'de> for Kind {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            struct Names;
            impl Visitor<'_> for Names {
                type Value = Kind;
                fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                    f.write_str("\"revolute\" or \"prismatic\"")
                }
                fn visit_str<E: de::Error>(self, v: &str) -> Result<Kind, E> {
                    match v {
                        "revolute" => Ok(Kind::Revolute),
                        "prismatic" => Ok(Kind::Prismatic),
                        other => Err(E::unknown_variant(other, &["revolute", "prismatic"])),
                    }
                }
            }
            deserializer.deserialize_str(Names)
        }
    }
}
