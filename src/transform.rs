//! Transformation matrices E^s_r: section 1.2 of the paper, (1.11)–(1.15).

use core::fmt;

use crate::batch::Columns;
use crate::impls::tagged;
use crate::kernel::matrix::{self, M3};
use crate::kinematics::{AngularVelocity, Order1, TensorRate};
use crate::notation::{display_by_notation, write_columns_as_rows, Notation};
use crate::notation::{write_latex_columns, write_latex_lower, write_latex_upper};
use crate::orthonormal::rotation_matrix_api;
use crate::{Column, Frame, Rotation, RotationMatrixError, Row, Scalar, Tensor};

/// The transformation matrix E^s_r (1.13): renames the components of a vector
/// from base r to base s, x̄^s = E^s_r · x̄^r.
///
/// <div class="math">
/// \overline{x}^{s} = \underline{\overline{E}}^{s}_{r}\cdot\overline{x}^{r}
/// \qquad
/// \underline{\overline{E}}^{s}_{r} = \begin{bmatrix} \overline{e}^{s}_{r1} & \overline{e}^{s}_{r2} & \overline{e}^{s}_{r3} \end{bmatrix}
/// \qquad
/// \left[\underline{\overline{E}}^{s}_{r}\right]^{\mathsf{T}} = \underline{\overline{E}}^{r}_{s}
/// </div>
///
/// Its columns are the unit vectors of base r expressed in s, ē_{ri}^s, and
/// its rows those of s expressed in r (1.14). It is orthonormal with
/// determinant +1, so its transpose is its inverse, [E^s_r]ᵀ = E^r_s (1.15);
/// every constructor but [`from_rows_unchecked`](Self::from_rows_unchecked)
/// checks that.
///
/// Products contract adjacent indices: `E^s_r · E^r_q = E^s_q` compiles,
/// `E^s_r · x̄^s` does not.
///
/// ```
/// use hassenpflug::{Column, Transform};
/// hassenpflug::frame! { pub S = "s"; pub R = "r"; }
/// // r is s turned a quarter turn about the third axis.
/// let e_sr = Transform::<S, R>::try_from_rows([
///     [0.0, -1.0, 0.0],
///     [1.0, 0.0, 0.0],
///     [0.0, 0.0, 1.0],
/// ])?;
/// let x_r = Column::<R>::new(1.0, 0.0, 0.0);
/// let x_s: Column<S> = e_sr * x_r;
/// assert_eq!(x_s.to_array(), [0.0, 1.0, 0.0]);
/// assert_eq!(e_sr.transpose() * x_s, x_r);
/// # Ok::<(), hassenpflug::RotationMatrixError<f64>>(())
/// ```
pub struct Transform<S, R, T = f64> {
    /// The columns: `columns[j][i]` is E_{i+1, j+1}; column j is ē_{r,j+1}^s.
    pub(crate) columns: M3<T>,
    pub(crate) tags: crate::frame::Tags<(S, R)>,
}

tagged!(Transform<S, R>, columns: M3<T>);
display_by_notation!(Transform<S, R>);
rotation_matrix_api!(Transform<S, R>, "E^s_r");

impl<S, R, T: Copy> Transform<S, R, T> {
    /// The same matrix tagged E^p_q: an explicit escape hatch, as for
    /// [`Column::retag`].
    #[must_use]
    #[inline]
    pub fn retag<P, Q>(self) -> Transform<P, Q, T> {
        Transform::from_data(self.columns)
    }
}

impl<S, R, T: Scalar> Transform<S, R, T> {
    /// E^s_r = I: bases r and s coincide.
    #[must_use]
    #[inline]
    pub fn identity() -> Self {
        Self::from_data(matrix::identity())
    }

    /// E^s_r = [ē_{r1}^s ē_{r2}^s ē_{r3}^s] (1.14): the transformation whose
    /// columns are the unit vectors of base r expressed in base s.
    ///
    /// # Errors
    /// As [`try_from_rows`](Self::try_from_rows).
    pub fn try_from_columns(columns: [Column<S, T>; 3]) -> Result<Self, RotationMatrixError<T>> {
        let [x1, x2, x3] = columns;
        Self::try_from_rows(matrix::to_rows([
            x1.components,
            x2.components,
            x3.components,
        ]))
    }

    /// The transpose [E^s_r]ᵀ = E^r_s (1.15), which is the inverse.
    #[must_use]
    #[inline]
    pub fn transpose(self) -> Transform<R, S, T> {
        Transform::from_data(matrix::transpose(self.columns))
    }

    /// The inverse [E^s_r]⁻¹ = [E^s_r]ᵀ = E^r_s (1.15).
    #[must_use]
    #[inline]
    pub fn inverse(self) -> Transform<R, S, T> {
        self.transpose()
    }

    /// Column `j` (0, 1 or 2): the unit vector ē_{r,j+1}^s of base r,
    /// expressed in base s (1.14).
    ///
    /// # Panics
    /// If `j > 2`.
    #[must_use]
    pub fn column(self, j: usize) -> Column<S, T> {
        Column::from_data(self.columns[j])
    }

    /// Row `i` (0, 1 or 2): the unit vector e̲_r^{s,i+1} of base s,
    /// expressed in base r (1.14).
    ///
    /// # Panics
    /// If `i > 2`.
    #[must_use]
    pub fn row(self, i: usize) -> Row<R, T> {
        Row::from_data(matrix::row(&self.columns, i))
    }

    /// The same numbers as a general tensor X^s_r, which adds and scales.
    #[must_use]
    #[inline]
    pub fn to_tensor(self) -> Tensor<S, R, T> {
        Tensor::from_data(self.columns)
    }

    /// E^s_r = R̄ (1.21), (2.5): the transformation from base r to base s,
    /// where r is s turned by the rotation R̄ = R^s_s.
    ///
    /// Active and passive coincide in numbers, not in meaning: `R̄` moves
    /// vectors within s, `E^s_r` renames components from r to s. This is the
    /// only bridge between them, and it is explicit.
    #[must_use]
    #[inline]
    pub fn from_rotation(rotation: Rotation<S, T>) -> Self {
        Self::from_data(rotation.columns)
    }

    /// R̄ = R^s_s = E^s_r (1.21): the rotation that turns base s into base r,
    /// expressed in s. The inverse of [`from_rotation`](Self::from_rotation).
    #[must_use]
    #[inline]
    pub fn to_rotation(self) -> Rotation<S, T> {
        Rotation::from_data(self.columns)
    }
}

/// The derivative of a transformation, (3.9), (3.10), (3.13).
impl<S, R, T: Scalar> Transform<S, R, T> {
    /// Ė^s_r = ω̃^s_s · E^s_r (3.9), from ω̄^s, the angular velocity of r
    /// relative to s expressed in s.
    #[must_use]
    pub fn derivative_from_reference(
        self,
        omega: AngularVelocity<S, R, S, T>,
    ) -> TensorRate<S, R, Order1, T> {
        omega.tilde() * self
    }

    /// Ė^s_r = E^s_r · ω̃^r_r (3.10), from ω̄^r, the angular velocity of r
    /// relative to s expressed in r.
    #[must_use]
    pub fn derivative_from_turning(
        self,
        omega: AngularVelocity<R, R, S, T>,
    ) -> TensorRate<S, R, Order1, T> {
        self * omega.tilde()
    }

    /// ω̄^r from ω̃^r_r = E^r_s · Ė^s_r (3.13): the angular velocity of r
    /// relative to s, in r. Only the skew-symmetric part of the product is
    /// used, so a rate with a little rounding in it still gives the nearest ω.
    #[must_use]
    pub fn angular_velocity_in_turning(
        self,
        rate: TensorRate<S, R, Order1, T>,
    ) -> AngularVelocity<R, R, S, T> {
        AngularVelocity::from_data((self.transpose() * rate).axial().components)
    }

    /// ω̄^s from ω̃^s_s = Ė^s_r · E^r_s (3.13): the angular velocity of r
    /// relative to s, in s.
    #[must_use]
    pub fn angular_velocity_in_reference(
        self,
        rate: TensorRate<S, R, Order1, T>,
    ) -> AngularVelocity<S, R, S, T> {
        AngularVelocity::from_data((rate * self.transpose()).axial().components)
    }
}

/// Batches, as [`crate::batch`] describes.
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
        crate::batch::same_length(input.len(), output.len());
        crate::batch::mul_vec_slice(&self.columns, input, output);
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
        crate::batch::same_length(input.len(), output.len());
        crate::batch::transpose_mul_vec_slice(&self.columns, input, output);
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
        crate::kernel::batch::mul_vec(&self.columns, &input.data, &mut output.data);
    }

    /// As [`apply_to_columns`](Self::apply_to_columns), with each row's
    /// dot product formed by fused multiply-adds, E_i1 x1 + E_i2 x2 + E_i3 x3
    /// rounded three times instead of five, where the build has them
    /// (`std` and the `fma` target feature, for example
    /// `-C target-cpu=x86-64-v3`): about a quarter faster, and at least as
    /// accurate in its bound (each element within γ₃ Σⱼ|E_ij x_j| of the
    /// exact product, as the plain one, with no term rounded more often;
    /// `tests/transformations.rs` measures both), but not the bits of
    /// `self * x`. Without FMA it is `apply_to_columns`.
    #[inline]
    pub fn apply_to_columns_fused<const N: usize>(
        &self,
        input: &Columns<R, N, T>,
        output: &mut Columns<S, N, T>,
    ) {
        crate::kernel::batch::mul_vec_fused(&self.columns, &input.data, &mut output.data);
    }
}

impl<S: Frame, R: Frame, T: fmt::Display> Notation for Transform<S, R, T> {
    const SYMBOL: &'static str = "E";
    fn fmt_named(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{symbol}^{}_{} = ", S::NAME, R::NAME)?;
        write_columns_as_rows(f, &self.columns)
    }

    const LATEX_SYMBOL: &'static str = "E";
    /// `\underline{\overline{E}}^{s}_{r} = \begin{bmatrix} .. \end{bmatrix}`
    fn fmt_latex(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\\underline{{\\overline{{{symbol}}}}}")?;
        write_latex_upper(f, S::NAME)?;
        write_latex_lower(f, R::NAME)?;
        write_latex_columns(f, &self.columns)
    }
}

impl<S, R, T: Scalar> Default for Transform<S, R, T> {
    /// E^s_r = I, as [`Rotation`] and
    /// [`EulerParameters`](crate::EulerParameters) default to the identity.
    fn default() -> Self {
        Self::identity()
    }
}
