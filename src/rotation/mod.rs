//! Rotations R̄ = R^s_s that move vectors: section 1.3 of the paper,
//! (1.16)–(1.22), and the general rotations of section 2: the Rodrigues
//! formula and its inverse ([`axis_angle`](Rotation::axis_angle)), the
//! exponential map, multiple rotations (2.13)–(2.19) by composition, and
//! infinitesimal rotations (2.20)–(2.24).

pub(crate) mod axis_angle;
pub(crate) mod exponential;
mod interpolation;

pub use axis_angle::AxisAngleError;

use core::fmt;

use crate::batch::Columns;
use crate::impls::tagged;
use crate::kernel::matrix::{self, M3};
use crate::notation::{display_by_notation, write_columns_as_rows, Notation};
use crate::notation::{write_latex_columns, write_latex_lower, write_latex_upper};
use crate::orthonormal::rotation_matrix_api;
use crate::{Column, Frame, Scalar, Tensor, Transform};

/// An active rotation R̄ = R^s_s (1.18), expressed in base s: it moves a
/// vector, x̄_R^s = R̄ · x̄^s (1.19), and leaves the base where it is.
///
/// A rotation composes with rotations of its own base, R̄ = R̄₂ · R̄₁ (2.16):
/// first R̄₁, then R̄₂. Its transpose is its inverse (1.22). It changes base
/// like any tensor, R^r_r = E^r_s · R^s_s · E^s_r (1.20), see
/// [`expressed_in`](Self::expressed_in).
///
/// ```
/// use hassenpflug::{Column, Rotation};
/// hassenpflug::frame! { pub S = "s"; }
/// // A quarter turn about ē_3.
/// let r = Rotation::<S>::try_from_rows([
///     [0.0, -1.0, 0.0],
///     [1.0, 0.0, 0.0],
///     [0.0, 0.0, 1.0],
/// ])?;
/// assert_eq!(r * Column::e1(), Column::e2());
/// assert_eq!(r.transpose() * r, Rotation::identity());
/// # Ok::<(), hassenpflug::RotationMatrixError<f64>>(())
/// ```
pub struct Rotation<S, T = f64> {
    /// The columns: `columns[j][i]` is R_{i+1, j+1}.
    pub(crate) columns: M3<T>,
    pub(crate) tags: crate::frame::Tags<S>,
}

tagged!(Rotation<S>, columns: M3<T>);
display_by_notation!(Rotation<S>);
rotation_matrix_api!(Rotation<S>, "R̄ = R^s_s");

impl<S, T: Scalar> Rotation<S, T> {
    /// The identity rotation R̄ = I.
    #[must_use]
    #[inline]
    pub fn identity() -> Self {
        Self::from_data(matrix::identity())
    }

    /// The inverse rotation [R̄]ᵀ = [R̄]⁻¹ (1.22).
    #[must_use]
    #[inline]
    pub fn transpose(self) -> Self {
        Self::from_data(matrix::transpose(self.columns))
    }

    /// The inverse rotation [R̄]⁻¹ = [R̄]ᵀ (1.22).
    #[must_use]
    #[inline]
    pub fn inverse(self) -> Self {
        self.transpose()
    }

    /// The same numbers as a general tensor X^s_s.
    #[must_use]
    #[inline]
    pub fn to_tensor(self) -> Tensor<S, S, T> {
        Tensor::from_data(self.columns)
    }

    /// The rotation expressed in base r: R^r_r = E^r_s · R^s_s · E^s_r (1.20).
    #[must_use]
    pub fn expressed_in<R>(self, e_rs: Transform<R, S, T>) -> Rotation<R, T> {
        Rotation::from_data(matrix::change_base(&e_rs.columns, &self.columns))
    }

    /// R^r_r = R^s_s (1.20): the same rotation, tagged with the base r that it
    /// turns s into. Only then are the numbers the same in both bases; for any
    /// other base use [`expressed_in`](Self::expressed_in).
    #[must_use]
    #[inline]
    pub fn in_rotated_base<R>(self) -> Rotation<R, T> {
        Rotation::from_data(self.columns)
    }
}

/// Batches, as [`crate::batch`] describes.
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
        crate::batch::same_length(input.len(), output.len());
        crate::batch::mul_vec_slice(&self.columns, input, output);
    }

    /// x̄^s_i ← R̄ · x̄^s_i (1.19): every column of the slice rotated where
    /// it lies.
    #[inline]
    pub fn apply_in_place(&self, columns: &mut [Column<S, T>]) {
        let m = &self.columns;
        for x in columns {
            *x = Column::from_data(crate::kernel::matrix::mul_vec(m, &x.components));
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
        crate::kernel::batch::mul_vec(&self.columns, &input.data, &mut output.data);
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
        crate::kernel::batch::mul_vec_fused(&self.columns, &input.data, &mut output.data);
    }
}

impl<S, T: Scalar> Default for Rotation<S, T> {
    /// The identity rotation.
    fn default() -> Self {
        Self::identity()
    }
}

impl<S: Frame, T: fmt::Display> Notation for Rotation<S, T> {
    const SYMBOL: &'static str = "R";
    fn fmt_named(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{symbol}^{}_{} = ", S::NAME, S::NAME)?;
        write_columns_as_rows(f, &self.columns)
    }

    const LATEX_SYMBOL: &'static str = "R";
    /// `\underline{\overline{R}}^{s}_{s} = \begin{bmatrix} .. \end{bmatrix}`
    fn fmt_latex(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\\underline{{\\overline{{{symbol}}}}}")?;
        write_latex_upper(f, S::NAME)?;
        write_latex_lower(f, S::NAME)?;
        write_latex_columns(f, &self.columns)
    }
}
