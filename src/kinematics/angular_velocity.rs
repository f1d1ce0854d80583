//! Angular velocity ω̄ (3.6)–(3.8) and angular acceleration, with the three
//! bases that give them meaning.

use core::fmt;
use core::ops::{Add, Neg, Sub};

use super::Order1;

use super::{TensorRate, TimeStep};
use crate::impls::{tagged, three_elements};
use crate::kernel::{matrix, vector};
use crate::notation::{
    display_by_notation, write_latex_base, write_latex_column, write_latex_upper, write_list,
    Notation, OVERBAR,
};
use crate::{Column, Frame, Scalar};

/// The angular velocity ω̄ of base r **relative to** base s, with its
/// components **expressed in** base e: ω̄^r or ω̄^s of the paper (3.16), for
/// `E = R` or `E = S`.
///
/// It is a defined vector, not the derivative of anything (the paper's
/// warning after (3.8)): it does not integrate to an attitude. What the
/// types allow follows the physics:
///
/// - a change of the expressed base by a transformation,
///   `E^s_r · ω̄^r = ω̄^s`;
/// - negation swaps the turning and reference bases, −ω_rs = ω_sr;
/// - angular velocities add only when they chain and share a base,
///   ω_qs = ω_qr + ω_rs (`AngularVelocity<E, Q, R> + AngularVelocity<E, R, S>`);
/// - ω̃ (3.6) is a [`TensorRate`] of order 1 in base e.
///
/// ```
/// use hassenpflug::Transform;
/// use hassenpflug::kinematics::AngularVelocity;
/// hassenpflug::frame! { pub S = "s"; pub R = "r"; pub Q = "q"; }
/// let w_qr = AngularVelocity::<S, Q, R>::new(0.0, 0.0, 1.0); // q turns in r
/// let w_rs = AngularVelocity::<S, R, S>::new(0.5, 0.0, 0.0); // r turns in s
/// let w_qs: AngularVelocity<S, Q, S> = w_qr + w_rs;
/// assert_eq!(w_qs.to_array(), [0.5, 0.0, 1.0]);
/// let w_sq: AngularVelocity<S, S, Q> = -w_qs;
/// let e_rs = Transform::<R, S>::identity();
/// let in_r: AngularVelocity<R, Q, S> = e_rs * w_qs;
/// # let _ = (w_sq, in_r);
/// ```
pub struct AngularVelocity<E, R, S, T = f64> {
    pub(crate) components: [T; 3],
    pub(crate) tags: crate::frame::Tags<(R, S, E)>,
}

/// The angular acceleration ω̇ of base r relative to base s, expressed in e.
///
/// The derivative of ω_rs is the same taken in r or in s (ω × ω = 0), so
/// where e is r or s it is the derivative of the components ω̄^e.
pub struct AngularAcceleration<E, R, S, T = f64> {
    pub(crate) components: [T; 3],
    pub(crate) tags: crate::frame::Tags<(R, S, E)>,
}

tagged!(AngularVelocity<E, R, S>, components: [T; 3]);
tagged!(AngularAcceleration<E, R, S>, components: [T; 3]);
display_by_notation!(AngularVelocity<E, R, S>);
display_by_notation!(AngularAcceleration<E, R, S>);

macro_rules! three_base_vector {
    ($ty:ident, $what:literal) => {
        impl<E, R, S, T> $ty<E, R, S, T> {
            /// The elements as a plain column in base e: an explicit escape
            /// hatch that forgets which bases turn.
            #[must_use]
            #[inline]
            pub fn to_column(self) -> Column<E, T> {
                Column::from_data(self.components)
            }

            #[doc = concat!("The ", $what, " with the elements of a column in base e: the")]
            /// converse of [`to_column`](Self::to_column), the explicit way in
            /// that names which bases turn.
            #[must_use]
            #[inline]
            pub fn from_column(column: Column<E, T>) -> Self {
                Self::from_data(column.components)
            }
        }

        impl<E, R, S, T: Scalar> $ty<E, R, S, T> {
            /// The magnitude.
            #[must_use]
            pub fn norm(self) -> T {
                vector::norm(&self.components)
            }
        }

        /// −ω_rs = ω_sr: the reference and the turning base swap.
        impl<E, R, S, T: Scalar> Neg for $ty<E, R, S, T> {
            type Output = $ty<E, S, R, T>;
            #[inline]
            fn neg(self) -> Self::Output {
                $ty::from_data(vector::neg(self.components))
            }
        }

        impl<E, R, S, T: Scalar> $ty<E, R, S, T> {
            #[doc = concat!("(1 − t) · self + t · other: the ", $what, " of the same bases")]
            /// between two samples, at t = 0 `self` and at t = 1 `other`
            /// (`+` chains the subscripts, ω_qr + ω_rs = ω_qs, so it cannot
            /// average two samples of one ω_rs).
            #[must_use]
            pub fn lerp(self, other: Self, t: T) -> Self {
                Self::from_data(vector::lerp(self.components, other.components, t))
            }
        }
    };
}

three_elements!(AngularVelocity<E, R, S>, "angular velocity");
three_elements!(AngularAcceleration<E, R, S>, "angular acceleration");
three_base_vector!(AngularVelocity, "angular velocity");
three_base_vector!(AngularAcceleration, "angular acceleration");

/// ω_qr + ω_rs = ω_qs: angular velocities chain like the subscripts.
impl<E, Q, R, S, T: Scalar> Add<AngularVelocity<E, R, S, T>> for AngularVelocity<E, Q, R, T> {
    type Output = AngularVelocity<E, Q, S, T>;
    #[inline]
    fn add(self, w_rs: AngularVelocity<E, R, S, T>) -> Self::Output {
        AngularVelocity::from_data(vector::add(self.components, w_rs.components))
    }
}

/// ω_qs − ω_rs = ω_qr.
impl<E, Q, R, S, T: Scalar> Sub<AngularVelocity<E, R, S, T>> for AngularVelocity<E, Q, S, T> {
    type Output = AngularVelocity<E, Q, R, T>;
    #[inline]
    fn sub(self, w_rs: AngularVelocity<E, R, S, T>) -> Self::Output {
        AngularVelocity::from_data(vector::sub(self.components, w_rs.components))
    }
}

impl<E, R, S, T: Scalar> AngularVelocity<E, R, S, T> {
    /// The cross-product tensor ω̃^e_e (3.6), with ω̃ · x̄ = ω̄ × x̄ (3.7):
    /// a tensor of rate order 1.
    #[must_use]
    pub fn tilde(self) -> TensorRate<E, E, Order1, T> {
        TensorRate::from_data(matrix::tilde(&self.components))
    }

    /// ω̄ × x̄ (3.7): the velocity of a vector x̄ fixed in r, seen from s.
    #[must_use]
    pub fn cross(self, x: Column<E, T>) -> Column<E, T> {
        Column::from_data(vector::cross(&self.components, &x.components))
    }
}

/// Angular accelerations of the same bases add: they are derivatives of the
/// same ω_rs, so sums are what finite-difference formulas need.
impl<E, R, S, T: Scalar> Add for AngularAcceleration<E, R, S, T> {
    type Output = Self;
    #[inline]
    fn add(self, other: Self) -> Self {
        Self::from_data(vector::add(self.components, other.components))
    }
}

/// The difference of two angular accelerations of the same bases.
impl<E, R, S, T: Scalar> Sub for AngularAcceleration<E, R, S, T> {
    type Output = Self;
    #[inline]
    fn sub(self, other: Self) -> Self {
        Self::from_data(vector::sub(self.components, other.components))
    }
}

impl<R, S, T: Scalar> AngularAcceleration<R, R, S, T> {
    /// (ω̄^r(t + Δt) − ω̄^r(t)) / Δt: a finite difference of the components in
    /// the turning base r, of second order at the midpoint t + Δt/2.
    #[must_use]
    pub fn from_difference_in_turning(
        before: AngularVelocity<R, R, S, T>,
        after: AngularVelocity<R, R, S, T>,
        dt: TimeStep<T>,
    ) -> Self {
        Self::from_data(difference_quotient(before.components, after.components, dt))
    }
}

impl<R, S, T: Scalar> AngularAcceleration<S, R, S, T> {
    /// (ω̄^s(t + Δt) − ω̄^s(t)) / Δt: a finite difference of the components in
    /// the reference base s, of second order at the midpoint t + Δt/2.
    #[must_use]
    pub fn from_difference_in_reference(
        before: AngularVelocity<S, R, S, T>,
        after: AngularVelocity<S, R, S, T>,
        dt: TimeStep<T>,
    ) -> Self {
        Self::from_data(difference_quotient(before.components, after.components, dt))
    }
}

/// (after − before) / Δt.
#[inline]
fn difference_quotient<T: Scalar>(before: [T; 3], after: [T; 3], dt: TimeStep<T>) -> [T; 3] {
    vector::div(vector::sub(after, before), dt.0)
}

impl<E: Frame, R: Frame, S: Frame, T: fmt::Display> Notation for AngularVelocity<E, R, S, T> {
    const SYMBOL: &'static str = "ω";
    /// `ω̄_rs^e = [..]`: ω of r relative to s, in base e.
    fn fmt_named(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_three_base::<R, S, E, T>(f, symbol, "", &self.components)
    }

    const LATEX_SYMBOL: &'static str = "\\omega";
    /// `\overline{\omega}_{rs}^{e} = \begin{bmatrix} .. \end{bmatrix}`
    fn fmt_latex(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\\overline{{{symbol}}}")?;
        write_three_base_latex::<R, S, E, T>(f, &self.components)
    }
}

impl<E: Frame, R: Frame, S: Frame, T: fmt::Display> Notation for AngularAcceleration<E, R, S, T> {
    const SYMBOL: &'static str = "ω";
    /// `ω̇_rs^e = [..]`.
    fn fmt_named(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_three_base::<R, S, E, T>(f, symbol, "\u{0307}", &self.components)
    }

    const LATEX_SYMBOL: &'static str = "\\omega";
    /// `\dot{\overline{\omega}}_{rs}^{e} = \begin{bmatrix} .. \end{bmatrix}`
    fn fmt_latex(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\\dot{{\\overline{{{symbol}}}}}")?;
        write_three_base_latex::<R, S, E, T>(f, &self.components)
    }
}

/// `ω̄_rs^e = [..]`, with `dot` (a combining mark or nothing) on the symbol.
fn write_three_base<R: Frame, S: Frame, E: Frame, T: fmt::Display>(
    f: &mut fmt::Formatter<'_>,
    symbol: &str,
    dot: &str,
    components: &[T; 3],
) -> fmt::Result {
    let barred = crate::notation::Barred {
        symbol,
        marks: dot,
        bar: OVERBAR,
    };
    write!(f, "{barred}_{}^{} = ", Pair(R::NAME, S::NAME), E::NAME)?;
    write_list(f, components)
}

/// The LaTeX indices `_{rs}^{e}` and the elements, after the symbol.
fn write_three_base_latex<R: Frame, S: Frame, E: Frame, T: fmt::Display>(
    f: &mut fmt::Formatter<'_>,
    components: &[T; 3],
) -> fmt::Result {
    f.write_str("_{")?;
    write_latex_base(f, R::NAME)?;
    if !Pair(R::NAME, S::NAME).is_short() {
        f.write_str(",")?;
    }
    write_latex_base(f, S::NAME)?;
    f.write_str("}")?;
    write_latex_upper(f, E::NAME)?;
    write_latex_column(f, components)
}

/// The subscript pair "rs" of ω_rs, written `(ecef,eci)` when a name has more
/// than one letter, so that it still reads as two bases.
struct Pair(&'static str, &'static str);

impl Pair {
    fn is_short(&self) -> bool {
        self.0.chars().count() == 1 && self.1.chars().count() == 1
    }
}

impl fmt::Display for Pair {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_short() {
            write!(f, "{}{}", self.0, self.1)
        } else {
            write!(f, "({},{})", self.0, self.1)
        }
    }
}
