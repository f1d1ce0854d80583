//! Time derivatives that know the base they were taken in, and their order.

use core::fmt;
use core::marker::PhantomData;
use core::ops::{Add, Div, Mul};

use super::order::{Lower, Order, Order0, Order1, Order2, Raise};

use crate::impls::{tagged_common, vector_space};
use crate::notation::{
    write_latex_column, write_latex_lower, write_latex_upper, write_list, Notation, OVERBAR,
};
use crate::{Column, Frame, Rotation, Scalar, Tensor, Transform};

/// A time step Δt: multiplying a derivative by it lowers the derivative's
/// order by one, dividing raises it.
///
/// A plain scalar leaves the order alone (`v * 2.0` is still a velocity); a
/// `TimeStep` changes it (`v * dt` is a displacement). The unit is yours:
/// the crate only requires that it is the same everywhere.
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Default)]
pub struct TimeStep<T = f64>(pub T);

/// The N-th time derivative of a vector, **taken in base W**, with its
/// components **expressed in base A**: (d^N x̄^w/dt^N) turned into base a.
///
/// d/dt of the components x̄^r is ẋ^r, "taken in r, expressed in r":
/// `Derivative<R, R, Order1>`. Turned into base s by E^s_r it is E^s_r · ẋ^r,
/// "taken in r, expressed in s": `Derivative<S, R, Order1>`, which is **not**
/// ẋ^s, the derivative taken in s (`Derivative<S, S, Order1>`). The two differ by
/// the rotation of r relative to s, and only the transport theorem (3.12),
/// [`Derivative::transport`], turns one into the other.
///
/// The order N is a marker, [`Order1`](super::Order1) for a velocity,
/// [`Order2`](super::Order2) for an acceleration, with typenum arithmetic
/// behind it; [`Velocity`] and [`Acceleration`] name the common ones.
/// Derivatives add only with derivatives of the same three parameters.
///
/// ```
/// use hassenpflug::{Column, Transform};
/// use hassenpflug::kinematics::{TimeStep, Velocity};
/// hassenpflug::frame! { pub S = "s"; pub R = "r"; }
/// let x0 = Column::<R>::new(1.0, 0.0, 0.0);
/// let x1 = Column::<R>::new(1.0, 0.5, 0.0);
/// let apparent: Velocity<R, R> = (x1 - x0) / TimeStep(0.5);   // ẋ^r
/// let turned: Velocity<S, R> = Transform::<S, R>::identity() * apparent; // E^s_r · ẋ^r
/// assert_eq!(apparent * TimeStep(0.5) + x0, x1);              // x̄^r + ẋ^r Δt
/// ```
pub struct Derivative<A, W, N, T = f64> {
    components: [T; 3],
    tags: crate::frame::Tags<(A, W, N)>,
}

/// A velocity: the first derivative taken in base W, expressed in base A.
pub type Velocity<A, W, T = f64> = Derivative<A, W, Order1, T>;

/// An acceleration: the second derivative taken in base W, expressed in base A.
pub type Acceleration<A, W, T = f64> = Derivative<A, W, Order2, T>;

tagged_common!(Derivative<A, W, N>, components, vector);
vector_space!(Derivative<A, W, N>, components, vector);

impl<A, W, N, T> Derivative<A, W, N, T> {
    /// The derivative with the given elements.
    #[must_use]
    #[inline]
    pub const fn new(x1: T, x2: T, x3: T) -> Self {
        Self::from_array([x1, x2, x3])
    }

    /// The derivative with the given elements.
    #[must_use]
    #[inline]
    pub const fn from_array(components: [T; 3]) -> Self {
        Self {
            components,
            tags: PhantomData,
        }
    }

    #[inline]
    pub(crate) const fn from_data(components: [T; 3]) -> Self {
        Self::from_array(components)
    }

    /// The elements `[x1, x2, x3]`.
    #[must_use]
    #[inline]
    pub fn to_array(self) -> [T; 3] {
        self.components
    }

    /// The elements, borrowed.
    #[must_use]
    #[inline]
    pub const fn as_array(&self) -> &[T; 3] {
        &self.components
    }

    /// The elements as a plain column in base a, forgetting the base the
    /// derivative was taken in and its order: an explicit escape hatch.
    #[must_use]
    #[inline]
    pub fn to_column(self) -> Column<A, T> {
        Column::from_array(self.components)
    }

    /// The same elements with other tags: an explicit escape hatch.
    #[must_use]
    #[inline]
    pub fn retag<B, V, M>(self) -> Derivative<B, V, M, T> {
        Derivative::from_array(self.components)
    }
}

impl<A, W, N, T: Scalar> Derivative<A, W, N, T> {
    /// The zero derivative.
    #[must_use]
    pub fn zero() -> Self {
        Self::from_array([T::zero(); 3])
    }

    /// The norm, as [`Column::norm`].
    #[must_use]
    pub fn norm(self) -> T {
        crate::mat3::norm(&self.components)
    }

    /// True when every element is finite.
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.components.iter().all(|x| x.is_finite())
    }
}

impl<A, N, T: Scalar> Derivative<A, A, N, T> {
    /// The derivative of the components in base a, taken in a: the elements
    /// of d^N x̄^a/dt^N, computed or measured by you.
    #[must_use]
    #[inline]
    pub fn of_components(column: Column<A, T>) -> Self {
        Self::from_array(column.to_array())
    }
}

/// (d^N x/dt^N) · Δt = d^(N−1) x/dt^(N−1) over the step: the order drops.
impl<A, W, N: Lower, T: Scalar> Mul<TimeStep<T>> for Derivative<A, W, N, T> {
    type Output = Derivative<A, W, N::Down, T>;
    #[inline]
    fn mul(self, dt: TimeStep<T>) -> Self::Output {
        Derivative::from_array(crate::impls::vector::scale(self.components, dt.0))
    }
}

/// (d^N x/dt^N) / Δt: a finite difference of derivatives; the order rises.
impl<A, W, N: Raise, T: Scalar> Div<TimeStep<T>> for Derivative<A, W, N, T> {
    type Output = Derivative<A, W, N::Up, T>;
    #[inline]
    fn div(self, dt: TimeStep<T>) -> Self::Output {
        Derivative::from_array(crate::impls::vector::div(self.components, dt.0))
    }
}

/// Δx̄^a / Δt: the finite difference of a column's components in base a is a
/// velocity taken in a.
impl<A, T: Scalar> Div<TimeStep<T>> for Column<A, T> {
    type Output = Derivative<A, A, Order1, T>;
    #[inline]
    fn div(self, dt: TimeStep<T>) -> Self::Output {
        Derivative::from_array(crate::impls::vector::div(self.to_array(), dt.0))
    }
}

/// x̄^a + Δx̄^a: a column advanced by a displacement taken in its own base
/// (for example ẋ^a · Δt).
impl<A, T: Scalar> Add<Derivative<A, A, Order0, T>> for Column<A, T> {
    type Output = Column<A, T>;
    #[inline]
    fn add(self, step: Derivative<A, A, Order0, T>) -> Column<A, T> {
        Column::from_array(crate::impls::vector::add(self.to_array(), step.components))
    }
}

/// Δx̄^a + x̄^a, as above.
impl<A, T: Scalar> Add<Column<A, T>> for Derivative<A, A, Order0, T> {
    type Output = Column<A, T>;
    #[inline]
    fn add(self, x: Column<A, T>) -> Column<A, T> {
        Column::from_array(crate::impls::vector::add(self.components, x.to_array()))
    }
}

/// E^s_a · (d^N x/dt^N, expressed in a) = the same derivative expressed in
/// s: the base it was taken in does not change.
impl<A, B, W, N, T: Scalar> Mul<Derivative<B, W, N, T>> for Transform<A, B, T> {
    type Output = Derivative<A, W, N, T>;
    #[inline]
    fn mul(self, d: Derivative<B, W, N, T>) -> Self::Output {
        Derivative::from_array(crate::mat3::vec_mul(&d.components, &self.columns))
    }
}

/// R̄ · (a derivative in base a): the vector turned within a.
impl<A, W, N, T: Scalar> Mul<Derivative<A, W, N, T>> for Rotation<A, T> {
    type Output = Derivative<A, W, N, T>;
    #[inline]
    fn mul(self, d: Derivative<A, W, N, T>) -> Self::Output {
        Derivative::from_array(crate::mat3::vec_mul(&d.components, &self.columns))
    }
}

/// The combining marks for N dots above a symbol, or `None` past two.
fn dots(order: usize) -> Option<&'static str> {
    match order {
        0 => Some(""),
        1 => Some("\u{0307}"),
        2 => Some("\u{0308}"),
        _ => None,
    }
}

impl<A: Frame, W: Frame, N: Order, T: fmt::Display> Notation for Derivative<A, W, N, T> {
    const SYMBOL: &'static str = "x";
    /// `ẋ^a = [..]`, or `ẋ^a (taken in w) = [..]` when the bases differ;
    /// orders past two print as `x^(3)`.
    fn fmt_named(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (head, tail) = crate::notation::split_first_char(symbol);
        match dots(<N::Count as typenum::Unsigned>::USIZE) {
            Some(d) => write!(f, "{head}{d}{OVERBAR}{tail}^{}", A::NAME)?,
            None => write!(
                f,
                "{head}{OVERBAR}{tail}^{}_({})",
                A::NAME,
                <N::Count as typenum::Unsigned>::USIZE
            )?,
        }
        if A::NAME != W::NAME {
            write!(f, " (taken in {})", W::NAME)?;
        }
        f.write_str(" = ")?;
        write_list(f, &self.components)
    }

    const LATEX_SYMBOL: &'static str = "x";
    /// `\dot{\overline{x}}^{a}` for a derivative taken in its own base;
    /// `\underline{\overline{E}}^{a}_{w} \dot{\overline{x}}^{w}` for one
    /// taken in w and written in a, which is what it is; orders past two as
    /// `\overline{x}^{(n)}`.
    fn fmt_latex(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if A::NAME != W::NAME {
            f.write_str("\\underline{\\overline{E}}")?;
            write_latex_upper(f, A::NAME)?;
            write_latex_lower(f, W::NAME)?;
            f.write_str(" ")?;
        }
        match <N::Count as typenum::Unsigned>::USIZE {
            0 => write!(f, "\\overline{{{symbol}}}")?,
            1 => write!(f, "\\dot{{\\overline{{{symbol}}}}}")?,
            2 => write!(f, "\\ddot{{\\overline{{{symbol}}}}}")?,
            n => write!(f, "\\overline{{{symbol}}}^{{({n})}}")?,
        }
        write_latex_upper(f, W::NAME)?;
        write_latex_column(f, &self.components)
    }
}

/// A tensor of rate order N: Ė^s_r, ω̃^s_s, ω̃^r_r (3.9)–(3.13) are of order 1
/// ([`Order1`](super::Order1)).
///
/// It multiplies with transformations where the indices contract, like a
/// [`Tensor`], and keeps its order: Ė^s_r = ω̃^s_s · E^s_r (3.9) is
/// `TensorRate<S, S, Order1> * Transform<S, R> = TensorRate<S, R, Order1>`.
pub struct TensorRate<A, B, N, T = f64> {
    /// The columns, as a [`Tensor`] stores them.
    columns: [[T; 3]; 3],
    tags: crate::frame::Tags<(A, B, N)>,
}

tagged_common!(TensorRate<A, B, N>, columns, matrix);
vector_space!(TensorRate<A, B, N>, columns, matrix);

impl<A, B, N, T: Copy> TensorRate<A, B, N, T> {
    /// The rate tensor with the given rows.
    #[must_use]
    #[inline]
    pub const fn from_rows(rows: [[T; 3]; 3]) -> Self {
        Self::from_data(crate::mat3::transposed(rows))
    }

    /// The rate tensor with the given stored columns.
    #[inline]
    pub(crate) const fn from_data(columns: [[T; 3]; 3]) -> Self {
        Self {
            columns,
            tags: PhantomData,
        }
    }

    /// The rows.
    #[must_use]
    #[inline]
    pub fn to_rows(self) -> [[T; 3]; 3] {
        crate::mat3::transposed(self.columns)
    }

    /// The same numbers as a plain tensor X^a_b, forgetting the order: an
    /// explicit escape hatch.
    #[must_use]
    #[inline]
    pub fn to_tensor(self) -> Tensor<A, B, T> {
        Tensor::from_data(self.columns)
    }
}

impl<A, B, N, T: Scalar> TensorRate<A, B, N, T> {
    /// The transpose, with the indices swapped.
    #[must_use]
    pub fn transpose(self) -> TensorRate<B, A, N, T> {
        TensorRate::from_data(crate::mat3::transpose(&self.columns))
    }
}

impl<A, N, T: Scalar> TensorRate<A, A, N, T> {
    /// The axial column of the skew-symmetric part, as [`Tensor::axial`]:
    /// ω̄ from ω̃.
    #[must_use]
    pub fn axial(self) -> Derivative<A, A, N, T> {
        Derivative::from_array(crate::mat3::axial(&crate::mat3::transposed(self.columns)))
    }
}

/// E^a_b · X^b_c (rate N) = X^a_c (rate N).
impl<A, B, C, N, T: Scalar> Mul<TensorRate<B, C, N, T>> for Transform<A, B, T> {
    type Output = TensorRate<A, C, N, T>;
    #[inline]
    fn mul(self, x: TensorRate<B, C, N, T>) -> Self::Output {
        TensorRate::from_data(crate::mat3::mul(&x.columns, &self.columns))
    }
}

/// X^a_b (rate N) · E^b_c = X^a_c (rate N).
impl<A, B, C, N, T: Scalar> Mul<Transform<B, C, T>> for TensorRate<A, B, N, T> {
    type Output = TensorRate<A, C, N, T>;
    #[inline]
    fn mul(self, e: Transform<B, C, T>) -> Self::Output {
        TensorRate::from_data(crate::mat3::mul(&e.columns, &self.columns))
    }
}

/// X (rate N) · Δt: the change over the step, of order N − 1.
impl<A, B, N: Lower, T: Scalar> Mul<TimeStep<T>> for TensorRate<A, B, N, T> {
    type Output = TensorRate<A, B, N::Down, T>;
    #[inline]
    fn mul(self, dt: TimeStep<T>) -> Self::Output {
        TensorRate::from_data(crate::impls::matrix::scale(self.columns, dt.0))
    }
}

impl<A: Frame, B: Frame, N, T: fmt::Display> Notation for TensorRate<A, B, N, T> {
    const SYMBOL: &'static str = "Ẋ";
    /// `Ẋ^a_b = [..]`; the symbol is written as given, so name Ė^s_r `"Ė"`
    /// and ω̃^r_r `"ω̃"`.
    fn fmt_named(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{symbol}^{}_{} = ", A::NAME, B::NAME)?;
        crate::notation::write_columns_as_rows(f, &self.columns)
    }

    const LATEX_SYMBOL: &'static str = "\\dot{X}";
    /// `\underline{\overline{\dot{X}}}^{a}_{b} = \begin{bmatrix} .. \end{bmatrix}`;
    /// name Ė^s_r `\dot{E}` and ω̃^r_r `\tilde{\omega}`.
    fn fmt_latex(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\\underline{{\\overline{{{symbol}}}}}")?;
        write_latex_upper(f, A::NAME)?;
        write_latex_lower(f, B::NAME)?;
        crate::notation::write_latex_columns(f, &self.columns)
    }
}

/// A scalar multiple of a derivative: the order stays.
impl<A, W, N, T: Scalar> Mul<T> for Derivative<A, W, N, T> {
    type Output = Self;
    #[inline]
    fn mul(self, k: T) -> Self {
        Self::from_array(crate::impls::vector::scale(self.components, k))
    }
}

/// A scalar multiple of a rate tensor: the order stays.
impl<A, B, N, T: Scalar> Mul<T> for TensorRate<A, B, N, T> {
    type Output = Self;
    #[inline]
    fn mul(self, k: T) -> Self {
        Self::from_data(crate::impls::matrix::scale(self.columns, k))
    }
}

impl<A: Frame, W: Frame, N: Order, T: fmt::Display> fmt::Display for Derivative<A, W, N, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.fmt_named(Self::SYMBOL, f)
    }
}

impl<A: Frame, B: Frame, N, T: fmt::Display> fmt::Display for TensorRate<A, B, N, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.fmt_named(Self::SYMBOL, f)
    }
}
