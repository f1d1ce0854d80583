//! Transformation matrices E^s_r: section 1.2 of the paper, (1.11)–(1.15).

use core::fmt;

use crate::impls::tagged_common;
use crate::mat3::{self, M3};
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
    pub(crate) bases: crate::frame::Tags<(S, R)>,
}

tagged_common!(Transform<S, R>, columns, matrix);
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
        Self::from_data(mat3::identity())
    }

    /// E^s_r = [ē_{r1}^s ē_{r2}^s ē_{r3}^s] (1.14): the transformation whose
    /// columns are the unit vectors of base r expressed in base s.
    ///
    /// # Errors
    /// As [`try_from_rows`](Self::try_from_rows).
    pub fn try_from_columns(columns: [Column<S, T>; 3]) -> Result<Self, RotationMatrixError<T>> {
        let [x1, x2, x3] = columns;
        Self::try_from_rows(mat3::transposed([
            x1.components,
            x2.components,
            x3.components,
        ]))
    }

    /// The transpose [E^s_r]ᵀ = E^r_s (1.15), which is the inverse.
    #[must_use]
    #[inline]
    pub fn transpose(self) -> Transform<R, S, T> {
        Transform::from_data(mat3::transpose(&self.columns))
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
        Column::from_array(self.columns[j])
    }

    /// Row `i` (0, 1 or 2): the unit vector e̲_r^{s,i+1} of base s,
    /// expressed in base r (1.14).
    ///
    /// # Panics
    /// If `i > 2`.
    #[must_use]
    pub fn row(self, i: usize) -> Row<R, T> {
        let c = self.columns;
        Row::new(c[0][i], c[1][i], c[2][i])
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
