//! Batches: one transformation or rotation applied to many columns at once,
//! x̄^s_i = E^s_r · x̄^r_i (1.13) and x̄_{R,i}^s = R̄ · x̄^s_i (1.19) for
//! i = 1 … n, and many columns brought to unit length at once
//! ([`Column::try_normalize_slice`]).
//!
//! Two layouts:
//!
//! - **Slices of columns** (`&[Column<R>]`, an array of structures): what a
//!   program already holds. [`Transform::apply_to_slice`](crate::Transform::apply_to_slice) and the others
//!   below give, element for element, the same bits as `e * x` in a loop.
//! - **[`Columns<A, N>`]**, a structure of arrays: the N first elements in
//!   one array, the second in another, the third in a third, so that the
//!   compiler turns each row of E^s_r · x̄^r into whole-register
//!   multiply-adds, four columns at a time with AVX2 for `f64`.
//!   [`Transform::apply_to_columns`](crate::Transform::apply_to_columns) is the fast path for large batches of
//!   one transformation; `benches/README.md` has the figures.
//!
//! ```
//! use hassenpflug::{batch::Columns, Column, Transform};
//! hassenpflug::frame! { pub S = "s"; pub R = "r"; }
//! let e_sr = Transform::<S, R>::try_from_rows([
//!     [0.0, -1.0, 0.0],
//!     [1.0, 0.0, 0.0],
//!     [0.0, 0.0, 1.0],
//! ])?;
//! let x_r = [Column::<R>::new(1.0, 2.0, 3.0), Column::new(4.0, 5.0, 6.0)];
//!
//! let mut x_s = [Column::<S>::zero(); 2];
//! e_sr.apply_to_slice(&x_r, &mut x_s);
//! assert_eq!(x_s, x_r.map(|x| e_sr * x));
//!
//! let soa = Columns::<R, 2>::from_columns(&x_r);
//! let mut out = Columns::<S, 2>::zero();
//! e_sr.apply_to_columns(&soa, &mut out);
//! assert_eq!(out.column(1), e_sr * x_r[1]);
//! # Ok::<(), hassenpflug::RotationMatrixError<f64>>(())
//! ```
//!
//! The tags work as everywhere else: a batch of `Column<S>` given to
//! `Transform<S, R>::apply_to_slice` does not compile.
//!
//! ```compile_fail,E0308
//! # use hassenpflug::{Column, Transform};
//! # hassenpflug::frame! { pub S; pub R; }
//! let e_sr = Transform::<S, R>::identity();
//! let x_s = [Column::<S>::zero(); 4];
//! let mut out = [Column::<S>::zero(); 4];
//! e_sr.apply_to_slice(&x_s, &mut out); // E^s_r · x̄^s: the indices do not cancel
//! ```

use core::fmt;

use crate::frame::Tags;
use crate::impls::{tagged, Data};
use crate::kernel::batch::Soa;
pub use crate::kernel::error::NormalizeSliceError;
use crate::kernel::matrix::{self, M3};
use crate::{Column, Frame, Scalar};
#[cfg(test)]
use crate::{EulerParameters, Transform};

/// Panics with the two lengths unless they are equal, as
/// `copy_from_slice` does.
#[inline]
#[track_caller]
pub(crate) fn same_length(input: usize, output: usize) {
    assert!(
        input == output,
        "batch: {input} input columns but room for {output} results"
    );
}

/// `M · x̄` for every column of a slice, by the kernel of `*` (the same
/// arithmetic in the same order): the shared body of the slice methods.
#[inline(always)]
pub(crate) fn mul_vec_slice<A, B, T: Scalar>(
    m: &M3<T>,
    input: &[Column<A, T>],
    output: &mut [Column<B, T>],
) {
    for (x, y) in input.iter().zip(output.iter_mut()) {
        *y = Column::from_data(matrix::mul_vec(m, &x.components));
    }
}

/// `Mᵀ · x̄` for every column: the dot products of x̄ with M's columns.
#[inline(always)]
pub(crate) fn transpose_mul_vec_slice<A, B, T: Scalar>(
    m: &M3<T>,
    input: &[Column<A, T>],
    output: &mut [Column<B, T>],
) {
    for (x, y) in input.iter().zip(output.iter_mut()) {
        *y = Column::from_data(matrix::transpose_mul_vec(m, &x.components));
    }
}

/// N columns x̄^a_1 … x̄^a_N of one base a, stored as a structure of arrays:
/// the first elements of all N columns in one array, the second in another,
/// the third in a third.
///
/// The layout that lets [`Transform::apply_to_columns`](crate::Transform::apply_to_columns) run at the speed of
/// the floating-point units. It is `3 · N · size_of::<T>()` bytes (rounded
/// up to 64), held by value: for large N put it in a `Box`, or process a
/// long stream in chunks of a few hundred columns, which also keeps it in
/// the L1 cache. It is aligned to a cache line, so that for N a multiple
/// of 8 (`f64`) no vector load straddles two lines: unaligned, the AVX2
/// loop of 256 columns measured 16 % slower.
#[repr(C, align(64))]
pub struct Columns<A, const N: usize, T = f64> {
    pub(crate) data: Soa<T, N>,
    tags: Tags<A>,
}

impl<T: fmt::Debug, const N: usize> Data<T> for Soa<T, N> {
    fn fmt_data(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

tagged!(@generic Columns [A, const N: usize] [A, N], data: Soa<T, N>);

impl<A: Frame, const N: usize, T: fmt::Debug> fmt::Debug for Columns<A, N, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Columns<{}, {N}>(", A::NAME)?;
        fmt::Debug::fmt(&self.data, f)?;
        f.write_str(")")
    }
}

impl<A, const N: usize, T> Columns<A, N, T> {
    /// The columns whose first, second and third elements are `x`, `y` and
    /// `z`: column i is `[x[i], y[i], z[i]]ᵀ` in base a.
    #[must_use]
    #[inline]
    pub const fn from_arrays(x: [T; N], y: [T; N], z: [T; N]) -> Self {
        Self::from_data(Soa { x, y, z })
    }

    /// The first elements of the N columns.
    #[must_use]
    #[inline]
    pub const fn x(&self) -> &[T; N] {
        &self.data.x
    }

    /// The second elements of the N columns.
    #[must_use]
    #[inline]
    pub const fn y(&self) -> &[T; N] {
        &self.data.y
    }

    /// The third elements of the N columns.
    #[must_use]
    #[inline]
    pub const fn z(&self) -> &[T; N] {
        &self.data.z
    }

    /// The three arrays `(x, y, z)`, to fill or change in place; the base
    /// stays a.
    #[inline]
    pub fn arrays_mut(&mut self) -> (&mut [T; N], &mut [T; N], &mut [T; N]) {
        (&mut self.data.x, &mut self.data.y, &mut self.data.z)
    }

    /// The three arrays `(x, y, z)`, by value.
    #[must_use]
    #[inline]
    pub fn into_arrays(self) -> ([T; N], [T; N], [T; N]) {
        (self.data.x, self.data.y, self.data.z)
    }
}

impl<A, const N: usize, T: Scalar> Columns<A, N, T> {
    /// N zero columns.
    #[must_use]
    #[inline]
    pub fn zero() -> Self {
        Self::from_arrays([T::zero(); N], [T::zero(); N], [T::zero(); N])
    }

    /// The structure of arrays holding `columns`, in order.
    #[must_use]
    #[inline]
    pub fn from_columns(columns: &[Column<A, T>; N]) -> Self {
        Self::from_arrays(
            core::array::from_fn(|i| columns[i][0]),
            core::array::from_fn(|i| columns[i][1]),
            core::array::from_fn(|i| columns[i][2]),
        )
    }

    /// The N columns as an array of columns.
    #[must_use]
    #[inline]
    pub fn to_columns(&self) -> [Column<A, T>; N] {
        core::array::from_fn(|i| self.column(i))
    }

    /// Column `i` (from 0), x̄^a_{i+1}.
    ///
    /// # Panics
    /// If `i >= N`, like array indexing.
    #[must_use]
    #[inline]
    pub fn column(&self, i: usize) -> Column<A, T> {
        Column::new(self.data.x[i], self.data.y[i], self.data.z[i])
    }

    /// Puts `column` in place `i` (from 0).
    ///
    /// # Panics
    /// If `i >= N`, like array indexing.
    #[inline]
    pub fn set_column(&mut self, i: usize, column: Column<A, T>) {
        let [x, y, z] = column.to_array();
        (self.data.x[i], self.data.y[i], self.data.z[i]) = (x, y, z);
    }
}

impl<A, const N: usize, T: Scalar> Default for Columns<A, N, T> {
    /// N zero columns.
    fn default() -> Self {
        Self::zero()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    crate::frame! { S = "s"; R = "r"; }

    /// One body for `f32` and `f64` (glam's pattern): `T` is the scalar.
    macro_rules! for_f32_and_f64 {
        ($($body:tt)*) => {
            mod in_f32 {
                use super::*;
                type T = f32;
                $($body)*
            }
            mod in_f64 {
                use super::*;
                type T = f64;
                $($body)*
            }
        };
    }

    for_f32_and_f64! {
        fn transform() -> Transform<S, R, T> {
            let q = EulerParameters::<S, R, T>::try_normalize_wxyz([0.9, 0.1, -0.3, 0.2]).unwrap();
            q.to_transform()
        }

        fn columns<A, const N: usize>() -> [Column<A, T>; N] {
            core::array::from_fn(|i| {
                let t = i as f64;
                Column::new(t.sin() as T, (0.7 * t).cos() as T, (0.1 * t - 1.0) as T)
            })
        }

        #[test]
        fn slices_give_the_bits_of_the_single_product() {
            let e = transform();
            let x: [Column<R, T>; 37] = columns();
            let mut y = [Column::<S, T>::zero(); 37];
            e.apply_to_slice(&x, &mut y);
            assert_eq!(y, x.map(|x| e * x));

            let mut back = [Column::<R, T>::zero(); 37];
            e.transpose_apply_to_slice(&y, &mut back);
            assert_eq!(back, y.map(|y| e.transpose() * y));

            let r = e.to_rotation();
            let mut rotated = [Column::<S, T>::zero(); 37];
            let xs = x.map(Column::retag::<S>);
            r.apply_to_slice(&xs, &mut rotated);
            let mut in_place = xs;
            r.apply_in_place(&mut in_place);
            assert_eq!(rotated, xs.map(|x| r * x));
            assert_eq!(in_place, rotated);
        }

        #[test]
        fn structure_of_arrays_gives_the_bits_of_the_single_product() {
            let e = transform();
            let x: [Column<R, T>; 37] = columns();
            let soa = Columns::from_columns(&x);
            assert_eq!(soa.to_columns(), x);
            let mut out = Columns::<S, 37, T>::zero();
            e.apply_to_columns(&soa, &mut out);
            assert_eq!(out.to_columns(), x.map(|x| e * x));

            // Fused: within γ₃ Σ|E||x| of the exact product, and so within
            // 4 ε ‖x‖ of the plain one (which is within γ₃ Σ|E||x| too).
            let mut fused = Columns::<S, 37, T>::zero();
            e.apply_to_columns_fused(&soa, &mut fused);
            for (i, x) in x.iter().enumerate() {
                let plain = e * *x;
                assert!((fused.column(i) - plain).norm() <= 4.0 * T::EPSILON * x.norm());
            }

            let r = e.to_rotation();
            let xs = Columns::<S, 37, T>::from_columns(&x.map(Column::retag));
            let mut rotated = Columns::zero();
            r.apply_to_columns(&xs, &mut rotated);
            assert_eq!(rotated.to_columns(), xs.to_columns().map(|x| r * x));

            // R̄ = E^s_r as a rotation of base s: the same matrix, so the same
            // fused bits as the transformation's.
            let mut rotated_fused = Columns::<S, 37, T>::zero();
            r.apply_to_columns_fused(&xs, &mut rotated_fused);
            assert_eq!(rotated_fused, fused);
        }

        #[test]
        fn euler_parameters_agree_with_rotate() {
            let q = EulerParameters::<S, R, T>::try_normalize_wxyz([0.9, 0.1, -0.3, 0.2]).unwrap();
            let x: [Column<R, T>; 16] = columns();
            let mut y = [Column::<S, T>::zero(); 16];
            q.rotate_slice(&x, &mut y);
            for (x, y) in x.iter().zip(&y) {
                assert_eq!(q.rotate(*x), *y);
            }
        }
    }

    #[test]
    fn set_and_read_columns() {
        let mut c = Columns::<S, 3>::default();
        c.set_column(1, Column::new(1.0, 2.0, 3.0));
        assert_eq!(c.column(1).to_array(), [1.0, 2.0, 3.0]);
        assert_eq!(c.x(), &[0.0, 1.0, 0.0]);
        let (x, _, z) = c.arrays_mut();
        x[2] = 5.0;
        z[0] = -1.0;
        let (x, y, z) = c.into_arrays();
        assert_eq!(
            (x, y, z),
            ([0.0, 1.0, 5.0], [0.0, 2.0, 0.0], [-1.0, 3.0, 0.0])
        );
    }

    #[test]
    #[should_panic(expected = "batch: 2 input columns but room for 3 results")]
    fn mismatched_lengths_panic() {
        let e = Transform::<S, R>::identity();
        let mut out = [Column::<S>::zero(); 3];
        e.apply_to_slice(&[Column::zero(); 2], &mut out);
    }
}
