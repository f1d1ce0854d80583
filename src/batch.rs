//! Batches: one transformation or rotation applied to many columns at once,
//! x̄^s_i = E^s_r · x̄^r_i (1.13) and x̄_{R,i}^s = R̄ · x̄^s_i (1.19) for
//! i = 1 … n, and many columns brought to unit length at once
//! ([`Column::try_normalize_slice`]).
//!
//! Two layouts:
//!
//! - **Slices of columns** (`&[Column<R>]`, an array of structures): what a
//!   program already holds. [`Transform::apply_to_slice`] and the others
//!   below give, element for element, the same bits as `e * x` in a loop.
//! - **[`Columns<A, N>`]**, a structure of arrays: the N first elements in
//!   one array, the second in another, the third in a third, so that the
//!   compiler turns each row of E^s_r · x̄^r into whole-register
//!   multiply-adds, four columns at a time with AVX2 for `f64`.
//!   [`Transform::apply_to_columns`] is the fast path for large batches of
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
use core::marker::PhantomData;

use crate::frame::Tags;
use crate::mat3;
use crate::{Column, EulerParameters, NormalizeError, Rotation, Scalar, Transform};

/// Panics with the two lengths unless they are equal, as
/// `copy_from_slice` does.
#[inline]
#[track_caller]
fn same_length(input: usize, output: usize) {
    assert!(
        input == output,
        "batch: {input} input columns but room for {output} results"
    );
}

/// `m · x` for every column of a slice, by the crate's own kernel
/// (the arithmetic of `*`, in the same order): the shared body of the
/// slice functions below.
#[inline(always)]
fn mul_vec_slice<A, B, T: Scalar>(
    columns: &[[T; 3]; 3],
    input: &[Column<A, T>],
    output: &mut [Column<B, T>],
) {
    for (x, y) in input.iter().zip(output.iter_mut()) {
        *y = Column::from_array(mat3::vec_mul(x.as_array(), columns));
    }
}

/// Eᵀ · x̄ for every column, E given by its columns: the dot products of x̄
/// with the columns.
#[inline(always)]
fn transpose_mul_vec_slice<A, B, T: Scalar>(
    columns: &[[T; 3]; 3],
    input: &[Column<A, T>],
    output: &mut [Column<B, T>],
) {
    for (x, y) in input.iter().zip(output.iter_mut()) {
        *y = Column::from_array(mat3::mul_vec(columns, x.as_array()));
    }
}

impl<S, R, T: Scalar> Transform<S, R, T> {
    /// x̄^s_i = E^s_r · x̄^r_i (1.13) for every column of `input`, written to
    /// the same place in `output`. Each result has the same bits as
    /// `self * input[i]`.
    ///
    /// # Panics
    /// If the two slices differ in length.
    #[inline]
    #[track_caller]
    pub fn apply_to_slice(&self, input: &[Column<R, T>], output: &mut [Column<S, T>]) {
        same_length(input.len(), output.len());
        mul_vec_slice(&self.columns, input, output);
    }

    /// x̄^r_i = E^r_s · x̄^s_i = [E^s_r]ᵀ · x̄^s_i (1.15) for every column of
    /// `input`: the inverse transformation, without forming it first. Each
    /// result has the same bits as `self.transpose() * input[i]`.
    ///
    /// # Panics
    /// If the two slices differ in length.
    #[inline]
    #[track_caller]
    pub fn transpose_apply_to_slice(&self, input: &[Column<S, T>], output: &mut [Column<R, T>]) {
        same_length(input.len(), output.len());
        transpose_mul_vec_slice(&self.columns, input, output);
    }

    /// x̄^s_i = E^s_r · x̄^r_i (1.13) for the N columns of a structure of
    /// arrays: the form that the compiler vectorises, four `f64` columns
    /// per AVX2 instruction. Each result has the same bits as
    /// `self * input.column(i)`.
    #[inline]
    pub fn apply_to_columns<const N: usize>(
        &self,
        input: &Columns<R, N, T>,
        output: &mut Columns<S, N, T>,
    ) {
        soa_mul_vec(&crate::mat3::transposed(self.columns), input, output);
    }

    /// As [`apply_to_columns`](Self::apply_to_columns), with each row's
    /// dot product formed by fused multiply-adds, E_i1 x1 + E_i2 x2 + E_i3 x3
    /// rounded twice instead of five times, where the build has them
    /// (`std` and the `fma` target feature, for example
    /// `-C target-cpu=x86-64-v3`): about a quarter faster, and at least as
    /// accurate, but not the bits of `self * x`. Without FMA it is
    /// `apply_to_columns`.
    #[inline]
    pub fn apply_to_columns_fused<const N: usize>(
        &self,
        input: &Columns<R, N, T>,
        output: &mut Columns<S, N, T>,
    ) {
        soa_mul_vec_fused(&crate::mat3::transposed(self.columns), input, output);
    }
}

impl<S, T: Scalar> Rotation<S, T> {
    /// x̄_{R,i}^s = R̄ · x̄^s_i (1.19) for every column of `input`, written to
    /// the same place in `output`. Each result has the same bits as
    /// `self * input[i]`.
    ///
    /// # Panics
    /// If the two slices differ in length.
    #[inline]
    #[track_caller]
    pub fn apply_to_slice(&self, input: &[Column<S, T>], output: &mut [Column<S, T>]) {
        same_length(input.len(), output.len());
        mul_vec_slice(&self.columns, input, output);
    }

    /// x̄^s_i ← R̄ · x̄^s_i (1.19): every column of the slice rotated where
    /// it lies.
    #[inline]
    pub fn apply_in_place(&self, columns: &mut [Column<S, T>]) {
        let m = &self.columns;
        for x in columns {
            *x = Column::from_array(mat3::vec_mul(x.as_array(), m));
        }
    }

    /// x̄_{R,i}^s = R̄ · x̄^s_i (1.19) for the N columns of a structure of
    /// arrays, as [`Transform::apply_to_columns`].
    #[inline]
    pub fn apply_to_columns<const N: usize>(
        &self,
        input: &Columns<S, N, T>,
        output: &mut Columns<S, N, T>,
    ) {
        soa_mul_vec(&crate::mat3::transposed(self.columns), input, output);
    }

    /// As [`apply_to_columns`](Self::apply_to_columns), by fused
    /// multiply-adds where the build has them, as
    /// [`Transform::apply_to_columns_fused`]: not the bits of `self * x`.
    #[inline]
    pub fn apply_to_columns_fused<const N: usize>(
        &self,
        input: &Columns<S, N, T>,
        output: &mut Columns<S, N, T>,
    ) {
        soa_mul_vec_fused(&crate::mat3::transposed(self.columns), input, output);
    }
}

impl<S, R, T: Scalar> EulerParameters<S, R, T> {
    /// x̄^s_i = E^s_r · x̄^r_i for every column of `input`, with E^s_r formed
    /// once from the parameters by (4.3) and then applied as a matrix: 15
    /// flops per column instead of the 30 of [`rotate`](Self::rotate).
    /// The results agree with `self.rotate(input[i])` to a few ε, not bit
    /// for bit.
    ///
    /// # Panics
    /// If the two slices differ in length.
    #[inline]
    #[track_caller]
    pub fn rotate_slice(&self, input: &[Column<R, T>], output: &mut [Column<S, T>]) {
        self.to_transform().apply_to_slice(input, output);
    }
}

impl<A, T: Scalar> Column<A, T> {
    /// The unit column x̄_i / ‖x̄_i‖ of every column of `input`, written to
    /// the same place in `output`. A column that
    /// [`try_normalize`](Column::try_normalize) accepts gets the same bits
    /// as from it. A column that it refuses (zero, or with a NaN or
    /// infinite element) is copied unchanged, and the error names the
    /// first one and counts them, so nothing is lost.
    ///
    /// It works in two passes. The first divides every column by its norm
    /// in a loop without branches, which the compiler vectorises, and
    /// notes in one flag whether every sum of squares was well inside the
    /// range. Only if one was not does a second pass redo those columns
    /// the way `try_normalize` does, rescaling. A loop of `try_normalize`
    /// does not vectorise, because of that branch: this is about 1.5 times
    /// faster (`benches/README.md`).
    ///
    /// ```
    /// use hassenpflug::{batch::NormalizeSliceError, Column, NormalizeError};
    /// hassenpflug::frame! { pub S; }
    /// let x = [
    ///     Column::<S>::new(3.0, 4.0, 0.0),
    ///     Column::zero(),
    ///     Column::new(0.0, 1e-300, 0.0),
    /// ];
    /// let mut unit = [Column::zero(); 3];
    /// let result = Column::try_normalize_slice(&x, &mut unit);
    /// assert_eq!(
    ///     result,
    ///     Err(NormalizeSliceError { index: 1, error: NormalizeError::Zero, refused: 1 })
    /// );
    /// assert_eq!(unit[0].to_array(), [0.6, 0.8, 0.0]);
    /// assert_eq!(unit[1], x[1]);
    /// assert_eq!(unit[2].to_array(), [0.0, 1.0, 0.0]);
    /// ```
    ///
    /// # Errors
    /// [`NormalizeSliceError`] if any column cannot be normalised; every
    /// other column is normalised all the same.
    ///
    /// # Panics
    /// If the two slices differ in length.
    #[track_caller]
    pub fn try_normalize_slice(
        input: &[Self],
        output: &mut [Self],
    ) -> Result<(), NormalizeSliceError> {
        same_length(input.len(), output.len());
        let mut all_well_scaled = true;
        for (x, y) in input.iter().zip(output.iter_mut()) {
            let n2 = mat3::dot(&x.components, &x.components);
            all_well_scaled &= mat3::well_scaled_branch_free(n2);
            *y = Self::from_array(crate::impls::vector::div(x.components, n2.sqrt()));
        }
        if all_well_scaled {
            return Ok(());
        }
        let mut refused: Option<NormalizeSliceError> = None;
        for (index, (x, y)) in input.iter().zip(output.iter_mut()).enumerate() {
            if mat3::well_scaled(mat3::dot(&x.components, &x.components)) {
                continue;
            }
            match x.try_normalize() {
                Ok(unit) => *y = unit,
                Err(error) => {
                    *y = *x;
                    refused
                        .get_or_insert(NormalizeSliceError {
                            index,
                            error,
                            refused: 0,
                        })
                        .refused += 1;
                }
            }
        }
        refused.map_or(Ok(()), Err)
    }
}

/// Why [`Column::try_normalize_slice`] could not normalise every column.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct NormalizeSliceError {
    /// The first column that could not be normalised.
    pub index: usize,
    /// Why not.
    pub error: NormalizeError,
    /// How many columns could not be normalised, the first included. Each
    /// of them was copied to the output unchanged.
    pub refused: usize,
}

impl fmt::Display for NormalizeSliceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "column {} of the batch: {} ({} column{} not normalised)",
            self.index,
            self.error,
            self.refused,
            if self.refused == 1 { "" } else { "s" }
        )
    }
}

impl core::error::Error for NormalizeSliceError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        Some(&self.error)
    }
}

/// `m · x` for each of the N columns of a structure of arrays: each
/// column's three elements are read once and its three results written
/// once, and each result is the row's dot product in the order of
/// `mat3::mul_vec`; the loop has no shuffles, so the vectoriser runs it
/// four columns to an AVX2 register.
#[inline(always)]
fn soa_mul_vec<A, B, const N: usize, T: Scalar>(
    m: &[[T; 3]; 3],
    input: &Columns<A, N, T>,
    output: &mut Columns<B, N, T>,
) {
    let (x, y, z) = (&input.x, &input.y, &input.z);
    let (ox, oy, oz) = (&mut output.x, &mut output.y, &mut output.z);
    let row = |r: &[T; 3], i: usize| r[0] * x[i] + r[1] * y[i] + r[2] * z[i];
    for i in 0..N {
        ox[i] = row(&m[0], i);
        oy[i] = row(&m[1], i);
        oz[i] = row(&m[2], i);
    }
}

/// As `soa_mul_vec`, by fused multiply-adds where the build has them.
#[inline(always)]
fn soa_mul_vec_fused<A, B, const N: usize, T: Scalar>(
    m: &[[T; 3]; 3],
    input: &Columns<A, N, T>,
    output: &mut Columns<B, N, T>,
) {
    #[cfg(all(feature = "std", target_feature = "fma"))]
    {
        let (x, y, z) = (&input.x, &input.y, &input.z);
        let (ox, oy, oz) = (&mut output.x, &mut output.y, &mut output.z);
        let row = |r: &[T; 3], i: usize| r[2].mul_add(z[i], r[1].mul_add(y[i], r[0] * x[i]));
        for i in 0..N {
            ox[i] = row(&m[0], i);
            oy[i] = row(&m[1], i);
            oz[i] = row(&m[2], i);
        }
    }
    #[cfg(not(all(feature = "std", target_feature = "fma")))]
    soa_mul_vec(m, input, output);
}

/// N columns x̄^a_1 … x̄^a_N of one base a, stored as a structure of arrays:
/// the first elements of all N columns in one array, the second in another,
/// the third in a third.
///
/// The layout that lets [`Transform::apply_to_columns`] run at the speed of
/// the floating-point units. It is `3 · N · size_of::<T>()` bytes (rounded
/// up to 64), held by value: for large N put it in a `Box`, or process a
/// long stream in chunks of a few hundred columns, which also keeps it in
/// the L1 cache. It is aligned to a cache line, so that for N a multiple
/// of 8 (`f64`) no vector load straddles two lines: unaligned, the AVX2
/// loop of 256 columns measured 16 % slower.
#[repr(C, align(64))]
pub struct Columns<A, const N: usize, T = f64> {
    x: [T; N],
    y: [T; N],
    z: [T; N],
    base: Tags<A>,
}

impl<A, const N: usize, T: Copy> Clone for Columns<A, N, T> {
    #[inline]
    fn clone(&self) -> Self {
        *self
    }
}

impl<A, const N: usize, T: Copy> Copy for Columns<A, N, T> {}

impl<A, const N: usize, T: PartialEq> PartialEq for Columns<A, N, T> {
    fn eq(&self, other: &Self) -> bool {
        self.x == other.x && self.y == other.y && self.z == other.z
    }
}

impl<A, const N: usize, T: fmt::Debug> fmt::Debug for Columns<A, N, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Columns<{}, {N}>", crate::frame::short_type_name::<A>())?;
        f.debug_struct("")
            .field("x", &self.x)
            .field("y", &self.y)
            .field("z", &self.z)
            .finish()
    }
}

impl<A, const N: usize, T> Columns<A, N, T> {
    /// The columns whose first, second and third elements are `x`, `y` and
    /// `z`: column i is `[x[i], y[i], z[i]]ᵀ` in base a.
    #[must_use]
    #[inline]
    pub const fn from_arrays(x: [T; N], y: [T; N], z: [T; N]) -> Self {
        Self {
            x,
            y,
            z,
            base: PhantomData,
        }
    }

    /// The first elements of the N columns.
    #[must_use]
    #[inline]
    pub const fn x(&self) -> &[T; N] {
        &self.x
    }

    /// The second elements of the N columns.
    #[must_use]
    #[inline]
    pub const fn y(&self) -> &[T; N] {
        &self.y
    }

    /// The third elements of the N columns.
    #[must_use]
    #[inline]
    pub const fn z(&self) -> &[T; N] {
        &self.z
    }

    /// The three arrays `(x, y, z)`, to fill or change in place; the base
    /// stays a.
    #[inline]
    pub fn arrays_mut(&mut self) -> (&mut [T; N], &mut [T; N], &mut [T; N]) {
        (&mut self.x, &mut self.y, &mut self.z)
    }

    /// The three arrays `(x, y, z)`, by value.
    #[must_use]
    #[inline]
    pub fn into_arrays(self) -> ([T; N], [T; N], [T; N]) {
        (self.x, self.y, self.z)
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
        Column::new(self.x[i], self.y[i], self.z[i])
    }

    /// Puts `column` in place `i` (from 0).
    ///
    /// # Panics
    /// If `i >= N`, like array indexing.
    #[inline]
    pub fn set_column(&mut self, i: usize, column: Column<A, T>) {
        let [x, y, z] = column.to_array();
        (self.x[i], self.y[i], self.z[i]) = (x, y, z);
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

    fn transform() -> Transform<S, R> {
        let q = EulerParameters::<S, R>::normalize([0.9, 0.1, -0.3, 0.2]).unwrap();
        q.to_transform()
    }

    fn columns<A, const N: usize>() -> [Column<A>; N] {
        core::array::from_fn(|i| {
            let t = i as f64;
            Column::new(t.sin(), (0.7 * t).cos(), 0.1 * t - 1.0)
        })
    }

    #[test]
    fn slices_give_the_bits_of_the_single_product() {
        let e = transform();
        let x: [Column<R>; 37] = columns();
        let mut y = [Column::<S>::zero(); 37];
        e.apply_to_slice(&x, &mut y);
        assert_eq!(y, x.map(|x| e * x));

        let mut back = [Column::<R>::zero(); 37];
        e.transpose_apply_to_slice(&y, &mut back);
        assert_eq!(back, y.map(|y| e.transpose() * y));

        let r = e.to_rotation();
        let mut rotated = [Column::<S>::zero(); 37];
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
        let x: [Column<R>; 37] = columns();
        let soa = Columns::from_columns(&x);
        assert_eq!(soa.to_columns(), x);
        let mut out = Columns::<S, 37>::zero();
        e.apply_to_columns(&soa, &mut out);
        assert_eq!(out.to_columns(), x.map(|x| e * x));

        let mut fused = Columns::<S, 37>::zero();
        e.apply_to_columns_fused(&soa, &mut fused);
        for (i, x) in x.iter().enumerate() {
            let exact = e * *x;
            assert!((fused.column(i) - exact).norm() <= 4.0 * f64::EPSILON * x.norm());
        }

        let r = e.to_rotation();
        let xs = Columns::<S, 37>::from_columns(&x.map(Column::retag));
        let mut rotated = Columns::zero();
        r.apply_to_columns(&xs, &mut rotated);
        assert_eq!(rotated.to_columns(), xs.to_columns().map(|x| r * x));

        // R̄ = E^s_r as a rotation of base s: the same matrix, so the same
        // fused bits as the transformation's.
        let mut rotated_fused = Columns::<S, 37>::zero();
        r.apply_to_columns_fused(&xs, &mut rotated_fused);
        assert_eq!(rotated_fused, fused);
    }

    #[test]
    fn euler_parameters_agree_with_rotate() {
        let q = EulerParameters::<S, R>::normalize([0.9, 0.1, -0.3, 0.2]).unwrap();
        let x: [Column<R>; 16] = columns();
        let mut y = [Column::<S>::zero(); 16];
        q.rotate_slice(&x, &mut y);
        for (x, y) in x.iter().zip(&y) {
            assert!((q.rotate(*x) - *y).norm() < 8.0 * f64::EPSILON * x.norm());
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
        let e = transform();
        let mut out = [Column::<S>::zero(); 3];
        e.apply_to_slice(&[Column::zero(); 2], &mut out);
    }
}
