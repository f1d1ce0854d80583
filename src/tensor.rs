//! Second-rank tensors X^a_b: dyads (1.6), cross-product tensors (1.8),
//! inertia tensors, and the mixed-base tensors of section 3.

use core::fmt;
use core::ops::Index;

use crate::impls::{tagged, vector_space};
use crate::kernel::matrix::{self, M3};
use crate::notation::{display_by_notation, write_columns_as_rows, Notation};
use crate::notation::{write_latex_columns, write_latex_lower, write_latex_upper};
use crate::{Column, Frame, Row, Scalar};

/// A second-rank tensor X^a_b: maps a `Column<B>` to a `Column<A>`.
///
/// The upper index a is the base of its columns, the lower index b the base
/// of its rows. Products contract adjacent indices:
/// `Tensor<A, B> * Tensor<B, C> = Tensor<A, C>`, and a tensor changes base by
/// transformations on either side, `E^r_s · X^s_s · E^s_r = X^r_r`.
///
/// ```
/// use hassenpflug::{Column, Tensor};
/// hassenpflug::frame! { pub S = "s"; }
/// let x = Column::<S>::new(1.0, 2.0, 3.0);
/// // (1.9): x̃ · x̃ = x̄ · x̲ − x² I
/// let lhs = x.tilde() * x.tilde();
/// let rhs = x * x.transpose() - Tensor::identity() * x.norm_squared();
/// assert_eq!(lhs, rhs);
/// ```
pub struct Tensor<A, B, T = f64> {
    /// The columns: `columns[j][i]` is X_{i+1, j+1}.
    pub(crate) columns: M3<T>,
    pub(crate) tags: crate::frame::Tags<(A, B)>,
}

tagged!(Tensor<A, B>, columns: M3<T>);
vector_space!(Tensor<A, B>, columns);
display_by_notation!(Tensor<A, B>);

impl<A, B, T: Copy> Tensor<A, B, T> {
    /// The tensor with the given rows: `rows[i][j]` is the element X_{i+1, j+1}.
    #[must_use]
    #[inline]
    pub const fn from_rows(rows: [[T; 3]; 3]) -> Self {
        Self::from_data(matrix::from_rows(rows))
    }

    /// The rows `[[X11, X12, X13], [X21, ..], [X31, ..]]`.
    #[must_use]
    #[inline]
    pub fn to_rows(self) -> [[T; 3]; 3] {
        matrix::to_rows(self.columns)
    }

    /// The same elements tagged X^c_d: an explicit escape hatch, as for
    /// [`Column::retag`].
    #[must_use]
    #[inline]
    pub fn retag<C, D>(self) -> Tensor<C, D, T> {
        Tensor::from_data(self.columns)
    }
}

impl<A, B, T: Scalar> Tensor<A, B, T> {
    /// The zero tensor.
    #[must_use]
    pub fn zero() -> Self {
        Self::from_data(matrix::filled(T::zero()))
    }

    /// The tensor whose columns are x̄_1^a, x̄_2^a, x̄_3^a.
    #[must_use]
    pub fn from_columns(columns: [Column<A, T>; 3]) -> Self {
        let [x1, x2, x3] = columns;
        Self::from_data([x1.components, x2.components, x3.components])
    }

    /// Column `j` (0, 1 or 2), a column in base a.
    ///
    /// # Panics
    /// If `j > 2`, like slice indexing.
    #[must_use]
    pub fn column(self, j: usize) -> Column<A, T> {
        Column::from_data(self.columns[j])
    }

    /// Row `i` (0, 1 or 2), a row in base b.
    ///
    /// # Panics
    /// If `i > 2`, like slice indexing.
    #[must_use]
    pub fn row(self, i: usize) -> Row<B, T> {
        Row::from_data(matrix::row(&self.columns, i))
    }

    /// The transpose [X^a_b]ᵀ = X^b_a: the indices swap.
    #[must_use]
    #[inline]
    pub fn transpose(self) -> Tensor<B, A, T> {
        Tensor::from_data(matrix::transpose(self.columns))
    }

    /// The determinant.
    #[must_use]
    #[inline]
    pub fn determinant(self) -> T {
        matrix::det(&self.columns)
    }

    /// The inverse [X^a_b]⁻¹, a tensor from base a to base b, at any scale
    /// and for rows of any scales (10⁻¹¹⁰ · I gives 10¹¹⁰ · I,
    /// diag(10⁻¹⁶⁰, 10⁻¹⁶⁰, 1) gives diag(10¹⁶⁰, 10¹⁶⁰, 1)): adj X / det X
    /// where its elements are well inside the range, else the inverse of X
    /// with each row divided by its largest element, X = D·X′ and
    /// X⁻¹ = X′⁻¹·D⁻¹. `None` if an element is NaN or infinite, if the
    /// tensor is singular (a row is zero, or det X′ is zero or subnormal),
    /// or if the inverse is beyond the range.
    /// A nearly singular tensor gets an inverse with huge elements: compare
    /// the determinant with the elements' size first if that matters.
    #[must_use]
    pub fn try_inverse(self) -> Option<Tensor<B, A, T>> {
        // A match, not `Option::map`: that would be instantiated for every
        // pair of tags.
        #[allow(clippy::manual_map)]
        match matrix::try_inverse(&self.columns) {
            Some(inverse) => Some(Tensor::from_data(inverse)),
            None => None,
        }
    }

    /// True when every element is finite.
    #[must_use]
    pub fn is_finite(self) -> bool {
        matrix::is_finite(&self.columns)
    }
}

impl<A, T: Scalar> Tensor<A, A, T> {
    /// The identity I (1.10).
    #[must_use]
    #[inline]
    pub fn identity() -> Self {
        Self::from_data(matrix::identity())
    }

    /// The trace X11 + X22 + X33.
    #[must_use]
    pub fn trace(self) -> T {
        matrix::trace(&self.columns)
    }

    /// The power Xⁿ (X⁰ = I), by repeated squaring.
    #[must_use]
    pub fn powi(self, n: u32) -> Self {
        Self::from_data(matrix::powi(&self.columns, n))
    }

    /// The symmetric part ½(X + Xᵀ).
    #[must_use]
    pub fn symmetric_part(self) -> Self {
        Self::from_data(matrix::symmetric_part(&self.columns))
    }

    /// The skew-symmetric part ½(X − Xᵀ).
    #[must_use]
    pub fn skew_part(self) -> Self {
        Self::from_data(matrix::skew_part(&self.columns))
    }

    /// The axial column x̄ of the skew-symmetric part: the inverse of
    /// [`Column::tilde`], so that `x.tilde().axial() == x`.
    #[must_use]
    pub fn axial(self) -> Column<A, T> {
        Column::from_data(matrix::axial(&self.columns))
    }
}

impl<A, B, T> Index<(usize, usize)> for Tensor<A, B, T> {
    type Output = T;
    /// The element X_{i+1, j+1}.
    #[inline]
    fn index(&self, (i, j): (usize, usize)) -> &T {
        &self.columns[j][i]
    }
}

impl<A: Frame, B: Frame, T: fmt::Display> Notation for Tensor<A, B, T> {
    const SYMBOL: &'static str = "X";
    fn fmt_named(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{symbol}^{}_{} = ", A::NAME, B::NAME)?;
        write_columns_as_rows(f, &self.columns)
    }

    const LATEX_SYMBOL: &'static str = "X";
    /// `\underline{\overline{X}}^{a}_{b} = \begin{bmatrix} .. \end{bmatrix}`
    fn fmt_latex(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\\underline{{\\overline{{{symbol}}}}}")?;
        write_latex_upper(f, A::NAME)?;
        write_latex_lower(f, B::NAME)?;
        write_latex_columns(f, &self.columns)
    }
}
