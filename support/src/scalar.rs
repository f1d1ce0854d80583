//! One test body for `f32` and `f64` (glam's pattern): [`for_f32_and_f64!`](crate::for_f32_and_f64)
//! writes its body twice, in modules `in_f32` and `in_f64`, with `T` the scalar;
//! [`TestScalar`] gives the body ε, a range of scales that does not
//! overflow or underflow in `T`, and the conversions to and from `f64` the
//! measurements are made in.

#![allow(dead_code)]

use hassenpflug::{Column, Scalar, Tensor};
use proptest::prelude::*;

/// A scalar the numerical tests run for.
pub trait TestScalar: Scalar + PartialOrd {
    /// The machine epsilon of `Self`, as `f64`.
    const EPS: f64;
    /// Columns are drawn at scales 10^[−DECADES, DECADES]: for `f64` the
    /// shared strategies' 8; for `f32` 2, so that the twelfth powers of
    /// `tests/vectors.rs` stay between `f32`'s smallest normal number and
    /// its largest.
    const DECADES: i32;
    /// The largest j for which 2^±j times a number in [−1, 1] stays
    /// within the range of `Self` (normal or subnormal).
    const MAX_BINARY_EXP: i32;
    /// The largest decade d for which 10^±d stays within the normal range.
    const MAX_DECADE: i32;
    /// The smallest positive subnormal number of `Self`, as `f64`.
    const TINY: f64;
    /// The exponent of the largest power of two that is finite in `Self`.
    const MAX_BINARY_EXP_FINITE: i32;
    /// x rounded to `Self`.
    fn of(x: f64) -> Self;
    /// Exactly, as `f64`.
    fn f64(self) -> f64;
}

impl TestScalar for f64 {
    const EPS: f64 = f64::EPSILON;
    const DECADES: i32 = 8;
    const MAX_BINARY_EXP: i32 = 1000;
    const MAX_DECADE: i32 = 300;
    const TINY: f64 = f64::from_bits(1);
    const MAX_BINARY_EXP_FINITE: i32 = f64::MAX_EXP - 1;
    fn of(x: f64) -> Self {
        x
    }
    fn f64(self) -> f64 {
        self
    }
}

impl TestScalar for f32 {
    const EPS: f64 = f32::EPSILON as f64;
    const DECADES: i32 = 2;
    const MAX_BINARY_EXP: i32 = 120;
    const MAX_DECADE: i32 = 36;
    const TINY: f64 = f32::from_bits(1) as f64;
    const MAX_BINARY_EXP_FINITE: i32 = f32::MAX_EXP - 1;
    fn of(x: f64) -> Self {
        x as f32
    }
    fn f64(self) -> f64 {
        f64::from(self)
    }
}

/// The shared strategies' columns, rounded to `T`: O(1); three elements
/// of one common scale 10^[−D, D]; each element in its own decade.
pub fn column_of<A: hassenpflug::Frame, T: TestScalar>() -> impl Strategy<Value = Column<A, T>> {
    let d = T::DECADES;
    let round = |m: [f64; 3]| Column::from_array(m.map(T::of));
    prop_oneof![
        prop::array::uniform3(-1.0..=1.0f64).prop_map(round),
        (prop::array::uniform3(-1.0..=1.0f64), -d..=d)
            .prop_map(move |(m, e)| round(m.map(|x| x * 10f64.powi(e)))),
        prop::array::uniform3((-1.0..=1.0f64, -d..=d).prop_map(|(m, e)| m * 10f64.powi(e)))
            .prop_map(round),
    ]
}

/// A unit column in `T`: any non-zero column of [`column_of`], normalised.
pub fn unit_column_of<A: hassenpflug::Frame, T: TestScalar>() -> impl Strategy<Value = Column<A, T>>
{
    column_of::<A, T>().prop_filter_map("zero column", |x| x.try_normalize().ok())
}

/// max |aᵢ − bᵢ|, in `f64` (exact for both scalars).
pub fn column_distance<A, T: TestScalar>(a: Column<A, T>, b: Column<A, T>) -> f64 {
    let (a, b) = (a.to_array(), b.to_array());
    (0..3).fold(0.0, |m, i| m.max((a[i].f64() - b[i].f64()).abs()))
}

/// max |Aᵢⱼ − Bᵢⱼ|, in `f64`.
pub fn tensor_distance<A, B, T: TestScalar>(a: Tensor<A, B, T>, b: Tensor<A, B, T>) -> f64 {
    let (a, b) = (a.to_rows(), b.to_rows());
    (0..9).fold(0.0, |m, k| {
        let (i, j) = (k / 3, k % 3);
        m.max((a[i][j].f64() - b[i][j].f64()).abs())
    })
}

/// `for_f32_and_f64! { name; body }` writes `mod name` holding the body
/// twice, as `mod in_f32` and `mod in_f64`, each with `type T` its scalar
/// and the file's items in scope: tests named `name::in_f32::…`.
#[macro_export]
macro_rules! for_f32_and_f64 {
    ($name:ident; $($body:tt)*) => {
        mod $name {
            #[allow(unused_imports)]
            use super::*;
            mod in_f32 {
                #[allow(unused_imports)]
                use super::*;
                type T = f32;
                $($body)*
            }
            mod in_f64 {
                #[allow(unused_imports)]
                use super::*;
                type T = f64;
                $($body)*
            }
        }
    };
}
