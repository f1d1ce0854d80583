//! Time derivatives that know the base they were taken in, and their order.

use core::fmt;

use super::order::{Order, Order1, Order2};

use super::{AngularAcceleration, AngularVelocity};
use crate::impls::{tagged, three_elements, vector_space};
use crate::kernel::{kinematics, matrix, vector};
use crate::notation::{
    write_latex_column, write_latex_lower, write_latex_upper, write_list, Notation, OVERBAR,
};
use crate::{Column, Frame, Scalar, Tensor};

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
    pub(crate) components: [T; 3],
    pub(crate) tags: crate::frame::Tags<(A, W, N)>,
}

/// A velocity: the first derivative taken in base W, expressed in base A.
pub type Velocity<A, W, T = f64> = Derivative<A, W, Order1, T>;

/// An acceleration: the second derivative taken in base W, expressed in base A.
pub type Acceleration<A, W, T = f64> = Derivative<A, W, Order2, T>;

tagged!(Derivative<A, W, N>, components: [T; 3]);
vector_space!(Derivative<A, W, N>, components);

three_elements!(Derivative<A, W, N>, "derivative");

impl<A, W, N, T> Derivative<A, W, N, T> {
    /// The elements as a plain column in base a, forgetting the base the
    /// derivative was taken in and its order: an explicit escape hatch.
    #[must_use]
    #[inline]
    pub fn to_column(self) -> Column<A, T> {
        Column::from_data(self.components)
    }

    /// The same elements with other tags: an explicit escape hatch.
    #[must_use]
    #[inline]
    pub fn retag<B, V, M>(self) -> Derivative<B, V, M, T> {
        Derivative::from_data(self.components)
    }
}

impl<A, W, N, T: Scalar> Derivative<A, W, N, T> {
    /// The norm, as [`Column::norm`].
    #[must_use]
    pub fn norm(self) -> T {
        vector::norm(&self.components)
    }
}

impl<A, N, T: Scalar> Derivative<A, A, N, T> {
    /// The derivative of the components in base a, taken in a: the elements
    /// of d^N x̄^a/dt^N, computed or measured by you.
    #[must_use]
    #[inline]
    pub fn of_components(column: Column<A, T>) -> Self {
        Self::from_data(column.components)
    }
}

/// The transport theorem (3.12), once and twice.
impl<E, R, T: Scalar> Derivative<E, R, Order1, T> {
    /// The transport theorem (3.12): the velocity taken in base s from the
    /// velocity taken in base r,
    ///
    /// d/dt|_s x⃗ = d/dt|_r x⃗ + ω⃗_rs × x⃗,
    ///
    /// with every vector expressed in one base e. With e = r it is the
    /// bracket of (3.12), ẋ^r + ω̃^r_r · x̄^r, and `E^s_r *` the result is ẋ^s.
    ///
    /// <div class="math">
    /// \dot{\overline{x}}^{s} = \underline{\overline{E}}^{s}_{r}\cdot\left[\dot{\overline{x}}^{r} + \underline{\overline{\tilde{\omega}}}^{r}_{r}\cdot\overline{x}^{r}\right]
    /// </div>
    ///
    /// ```
    /// use hassenpflug::{Column, Transform};
    /// use hassenpflug::kinematics::{AngularVelocity, Velocity};
    /// hassenpflug::frame! { pub S = "s"; pub R = "r"; }
    /// // A point at rest on a table that turns at 2 rad/s about ē_3.
    /// let x_r = Column::<R>::new(1.0, 0.0, 0.0);
    /// let apparent = Velocity::<R, R>::zero();
    /// let w = AngularVelocity::<R, R, S>::new(0.0, 0.0, 2.0);
    /// let e_sr = Transform::<S, R>::identity();
    /// let absolute: Velocity<S, S> = e_sr * apparent.transport(x_r, w); // ẋ^s (3.12)
    /// assert_eq!(absolute.to_array(), [0.0, 2.0, 0.0]);
    /// ```
    #[must_use]
    pub fn transport<S>(
        self,
        position: Column<E, T>,
        omega: AngularVelocity<E, R, S, T>,
    ) -> Derivative<E, S, Order1, T> {
        Derivative::from_data(kinematics::transport_velocity(
            self.components,
            &position.components,
            &omega.components,
        ))
    }
}

impl<E, R, T: Scalar> Derivative<E, R, Order2, T> {
    /// The transport theorem applied twice: the acceleration taken in base s
    /// from the motion taken in base r,
    ///
    /// d²x⃗/dt²|_s = d²x⃗/dt²|_r + 2 ω⃗ × dx⃗/dt|_r + ω⃗̇ × x⃗ + ω⃗ × (ω⃗ × x⃗),
    ///
    /// with ω⃗ = ω⃗_rs, and every vector expressed in one base e: the apparent
    /// acceleration plus the Coriolis, Euler and centripetal terms.
    #[must_use]
    pub fn transport<S>(
        self,
        position: Column<E, T>,
        velocity: Derivative<E, R, Order1, T>,
        omega: AngularVelocity<E, R, S, T>,
        omega_dot: AngularAcceleration<E, R, S, T>,
    ) -> Derivative<E, S, Order2, T> {
        Derivative::from_data(kinematics::transport_acceleration(
            self.components,
            &position.components,
            &velocity.components,
            &omega.components,
            &omega_dot.components,
        ))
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
        match dots(<N::Count as typenum::Unsigned>::USIZE) {
            Some(d) => {
                let barred = crate::notation::Barred {
                    symbol,
                    marks: d,
                    bar: OVERBAR,
                };
                write!(f, "{barred}^{}", A::NAME)?;
            }
            None => write!(
                f,
                "{}^{}_({})",
                crate::notation::over(symbol),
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
    pub(crate) columns: [[T; 3]; 3],
    pub(crate) tags: crate::frame::Tags<(A, B, N)>,
}

tagged!(TensorRate<A, B, N>, columns: [[T; 3]; 3]);
vector_space!(TensorRate<A, B, N>, columns);

impl<A, B, N, T: Copy> TensorRate<A, B, N, T> {
    /// The rate tensor with the given rows.
    #[must_use]
    #[inline]
    pub const fn from_rows(rows: [[T; 3]; 3]) -> Self {
        Self::from_data(matrix::from_rows(rows))
    }

    /// The rows.
    #[must_use]
    #[inline]
    pub fn to_rows(self) -> [[T; 3]; 3] {
        matrix::to_rows(self.columns)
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
        TensorRate::from_data(matrix::transpose(self.columns))
    }
}

impl<A, N, T: Scalar> TensorRate<A, A, N, T> {
    /// The axial column of the skew-symmetric part, as [`Tensor::axial`]:
    /// ω̄ from ω̃.
    #[must_use]
    pub fn axial(self) -> Derivative<A, A, N, T> {
        Derivative::from_data(matrix::axial(&self.columns))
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
