//! Columns x̄^a and rows x̲_a: section 1.1 of the paper, (1.2)–(1.9).

use core::fmt;

use crate::batch::NormalizeSliceError;
use crate::impls::{tagged, three_elements, vector_space};
pub use crate::kernel::error::NormalizeError;
use crate::kernel::matrix;
use crate::kernel::vector::{self, V3};
use crate::notation::{display_by_notation, over, write_list, Barred, Notation, UNDERBAR};
use crate::notation::{
    write_latex_column, write_latex_lower, write_latex_matrix, write_latex_upper,
};
use crate::{Frame, Scalar, Tensor};

/// A column vector x̄^a (1.2): the elements of a vector in base a.
///
/// Columns of one base add, subtract and scale; columns of different bases do
/// not mix. `Row<A> * Column<A>` is the scalar product (1.5b), and
/// `Tensor<B, A> * Column<A>` or `Transform<B, A> * Column<A>` gives a
/// `Column<B>`.
///
/// ```
/// use hassenpflug::Column;
/// hassenpflug::frame! { pub S = "s"; }
/// let x = Column::<S>::new(1.0, 2.0, 2.0);
/// assert_eq!(x.norm(), 3.0);
/// assert_eq!(x.transpose() * x, 9.0); // x̲_s · x̄^s
/// ```
pub struct Column<A, T = f64> {
    pub(crate) components: V3<T>,
    pub(crate) tags: crate::frame::Tags<A>,
}

/// A row vector x̲_a = [x̄^a]ᵀ (1.3): the same elements, laid out as a row.
pub struct Row<A, T = f64> {
    pub(crate) components: V3<T>,
    pub(crate) tags: crate::frame::Tags<A>,
}

tagged!(Column<A>, components: [T; 3]);
tagged!(Row<A>, components: [T; 3]);
vector_space!(@no_sums Column<A>, components);

// Written out rather than generated, so that rustc quotes a readable impl when
// columns of different bases are added.
/// x̄^a + ū^a, in one base.
impl<A, T: Scalar> core::ops::Add<Column<A, T>> for Column<A, T> {
    type Output = Column<A, T>;
    #[inline]
    fn add(self, u: Column<A, T>) -> Column<A, T> {
        Column::from_data(vector::add(self.components, u.components))
    }
}

/// x̄^a − ū^a, in one base.
impl<A, T: Scalar> core::ops::Sub<Column<A, T>> for Column<A, T> {
    type Output = Column<A, T>;
    #[inline]
    fn sub(self, u: Column<A, T>) -> Column<A, T> {
        Column::from_data(vector::sub(self.components, u.components))
    }
}
vector_space!(Row<A>, components);
display_by_notation!(Column<A>);
display_by_notation!(Row<A>);

three_elements!(Column<A>, "column x̄^a");
three_elements!(Row<A>, "row x̲_a");

/// The escape hatch of a column and a row.
macro_rules! retag {
    ($ty:ident) => {
        impl<A, T> $ty<A, T> {
            /// The same elements tagged with base `B`: an explicit escape hatch
            /// for when you know better than the types (for example, (1.19)'s
            /// x̄^s = x̄_R^r). Prefer a transformation wherever one exists.
            #[must_use]
            #[inline]
            pub fn retag<B>(self) -> $ty<B, T> {
                $ty::from_data(self.components)
            }
        }
    };
}

retag!(Column);
retag!(Row);

impl<A, T: Scalar> Column<A, T> {
    /// The unit column ē_1 = [1 0 0]ᵀ along the base's first axis.
    #[must_use]
    pub fn e1() -> Self {
        Self::new(T::one(), T::zero(), T::zero())
    }

    /// The unit column ē_2 = [0 1 0]ᵀ along the base's second axis.
    #[must_use]
    pub fn e2() -> Self {
        Self::new(T::zero(), T::one(), T::zero())
    }

    /// The unit column ē_3 = [0 0 1]ᵀ along the base's third axis.
    #[must_use]
    pub fn e3() -> Self {
        Self::new(T::zero(), T::zero(), T::one())
    }

    /// The row x̲_a = [x̄^a]ᵀ (1.3).
    #[must_use]
    #[inline]
    pub fn transpose(self) -> Row<A, T> {
        Row::from_array(self.components)
    }

    /// The scalar product x̄ • ū = x̲ · ū = x1 u1 + x2 u2 + x3 u3 (1.5b).
    #[must_use]
    #[inline]
    pub fn dot(self, other: Self) -> T {
        vector::dot(&self.components, &other.components)
    }

    /// The squared norm x² = x̲ · x̄ (1.4b), without the square root.
    #[must_use]
    #[inline]
    pub fn norm_squared(self) -> T {
        vector::dot(&self.components, &self.components)
    }

    /// The norm ‖x̄‖ = √(x̲ · x̄) (1.4b).
    ///
    /// Within 1.5 ε relative wherever ‖x̄‖ is a normal number, up to the
    /// largest finite one (measured 1.29 ε in `f64`, 1.28 ε in `f32`,
    /// `tests/accuracy.rs`): elements whose squares would overflow or
    /// underflow are rescaled first. A norm below the normal range is
    /// within twice the smallest subnormal number (2⁻¹⁰⁷³ in `f64`), half
    /// of it from its last rounding. NaN in, NaN out; an infinite element
    /// gives infinity, and finite elements give infinity only when ‖x̄‖
    /// itself rounds beyond the largest finite number (near it, the norm is
    /// carried in two parts so that the last product cannot overflow;
    /// `tests/vectors.rs`, `a_norm_near_the_largest_number_is_finite_when_it_rounds_below_it`).
    #[must_use]
    #[inline]
    pub fn norm(self) -> T {
        vector::norm(&self.components)
    }

    /// The unit column x̄ / ‖x̄‖ in the same base.
    /// Each element within 2 ε of exact, at any scale from the smallest
    /// subnormal number to the largest finite one (measured 1.07 ε in
    /// `f64`, 1.15 ε in `f32`, `tests/accuracy.rs`).
    ///
    /// # Errors
    /// [`NormalizeError::NotFinite`] if an element is NaN or infinite,
    /// [`NormalizeError::Zero`] if every element is zero. Any other column,
    /// however tiny or large, normalises without overflow or underflow.
    ///
    /// ```
    /// use hassenpflug::{Column, NormalizeError};
    /// hassenpflug::frame! { pub S; }
    /// let a = Column::<S>::new(0.0, 3e-300, 4e-300).try_normalize().unwrap();
    /// assert_eq!(a.to_array(), [0.0, 0.6, 0.8]);
    /// assert_eq!(Column::<S>::zero().try_normalize(), Err(NormalizeError::Zero));
    /// ```
    pub fn try_normalize(self) -> Result<Self, NormalizeError> {
        vector::try_normalize(self.components).map(Self::from_data)
    }

    /// The vector product x̄ × ū (1.7a), for two columns of the same base.
    #[must_use]
    #[inline]
    pub fn cross(self, other: Self) -> Self {
        Self::from_array(vector::cross(&self.components, &other.components))
    }

    /// The cross-product tensor x̃ (1.8), with x̃ · ū = x̄ × ū.
    ///
    /// ```
    /// use hassenpflug::Column;
    /// hassenpflug::frame! { pub S; }
    /// let (x, u) = (Column::<S>::new(1.0, 2.0, 3.0), Column::new(-2.0, 0.5, 4.0));
    /// assert_eq!(x.tilde() * u, x.cross(u));
    /// ```
    #[must_use]
    #[inline]
    pub fn tilde(self) -> Tensor<A, A, T> {
        Tensor::from_data(matrix::tilde(&self.components))
    }

    /// The dyad x̄ ∘ ū = x̄ · u̲ (1.6), a tensor from base b to base a.
    #[must_use]
    #[inline]
    pub fn dyad<B>(self, u: Column<B, T>) -> Tensor<A, B, T> {
        Tensor::from_data(matrix::outer(&self.components, &u.components))
    }
}

/// Batches, as [`crate::batch`] describes.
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
        crate::batch::same_length(input.len(), output.len());
        crate::kernel::batch::try_normalize_slice(input, output, |x| x.components, Self::from_data)
    }
}

impl<A, T: Scalar> Row<A, T> {
    /// The column x̄^a = [x̲_a]ᵀ.
    #[must_use]
    #[inline]
    pub fn transpose(self) -> Column<A, T> {
        Column::from_array(self.components)
    }
}

impl<A: Frame, T: fmt::Display> Notation for Column<A, T> {
    const SYMBOL: &'static str = "x";
    fn fmt_named(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}^{} = ", over(symbol), A::NAME)?;
        write_list(f, &self.components)
    }

    const LATEX_SYMBOL: &'static str = "x";
    /// `\overline{x}^{a} = \begin{bmatrix} x_1 \\ x_2 \\ x_3 \end{bmatrix}`
    fn fmt_latex(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\\overline{{{symbol}}}")?;
        write_latex_upper(f, A::NAME)?;
        write_latex_column(f, &self.components)
    }
}

impl<A: Frame, T: fmt::Display> Notation for Row<A, T> {
    const SYMBOL: &'static str = "x";
    fn fmt_named(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let under = Barred {
            symbol,
            marks: "",
            bar: UNDERBAR,
        };
        write!(f, "{under}_{} = ", A::NAME)?;
        write_list(f, &self.components)
    }

    const LATEX_SYMBOL: &'static str = "x";
    /// `\underline{x}_{a} = \begin{bmatrix} x_1 & x_2 & x_3 \end{bmatrix}`
    fn fmt_latex(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\\underline{{{symbol}}}")?;
        write_latex_lower(f, A::NAME)?;
        write_latex_matrix(f, core::slice::from_ref(&self.components))
    }
}
