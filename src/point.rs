//! Points r̄^a: positions measured from the origin of a frame a, with their
//! components in base a. A frame is a base with an origin; the same
//! [`Frame`] types name both.
//!
//! <div class="math">
//! \overline{r}^{a}_{P} - \overline{r}^{a}_{Q} = \overline{x}^{a}
//! \qquad
//! \overline{r}^{s}_{P} = \underline{\overline{E}}^{s}_{r}\cdot\overline{r}^{r}_{P} + \overline{r}^{s}_{O_r}
//! </div>
//!
//! A point is not a vector: two points do not add, a transformation E^s_r
//! alone does not move one between frames (the origins differ; only a
//! [`Pose`](crate::Pose) does), and a point is not accepted where a
//! [`Column`] is. Their difference is a vector, a `Column<A>`, and a point
//! plus a vector is a point.

use core::fmt;

use crate::impls::{tagged, three_elements};
use crate::kernel::vector::{self, V3};
use crate::notation::{display_by_notation, write_latex_column, write_latex_upper, write_list};
use crate::notation::{over, Notation};
use crate::{Column, Frame, Scalar};

/// A point r̄^a: its position from the origin O_a of frame a, its
/// components in base a.
///
/// | operation | result |
/// |---|---|
/// | `Point<A> - Point<A>` | `Column<A>`, the displacement |
/// | `Point<A> ± Column<A>`, `Column<A> + Point<A>` | `Point<A>` |
/// | `Pose<S, A> * Point<A>` | `Point<S>` |
///
/// ```
/// use hassenpflug::{Column, Point};
/// hassenpflug::frame! { pub S = "s"; }
/// let tower = Point::<S>::new(100.0, 20.0, -30.0);
/// let runway = Point::<S>::new(40.0, 20.0, 0.0);
/// let d: Column<S> = tower - runway;           // a displacement, a vector
/// assert_eq!(d.to_array(), [60.0, 0.0, -30.0]);
/// assert_eq!(runway + d, tower);
/// assert_eq!(Point::<S>::origin().to_array(), [0.0; 3]);
/// ```
///
/// ```compile_fail,E0369
/// # use hassenpflug::Point;
/// # hassenpflug::frame! { pub S; }
/// let (a, b) = (Point::<S>::origin(), Point::<S>::origin());
/// let wrong = a + b; // two positions do not add
/// ```
pub struct Point<A, T = f64> {
    pub(crate) components: V3<T>,
    pub(crate) tags: crate::frame::Tags<A>,
}

tagged!(Point<A>, components: [T; 3]);
three_elements!(@no_zero Point<A>, "point r̄^a");
display_by_notation!(Point<A>);

impl<A, T: Scalar> Point<A, T> {
    /// The origin O_a of frame a, r̄^a = 0̄.
    #[must_use]
    #[inline]
    pub fn origin() -> Self {
        Self::from_data(vector::filled(T::zero()))
    }

    /// The point at `displacement` from the origin: r̄^a = O_a + x̄^a.
    #[must_use]
    #[inline]
    pub fn from_column(displacement: Column<A, T>) -> Self {
        Self::from_data(displacement.components)
    }

    /// The displacement from the origin, r̄^a − O_a, as a vector.
    #[must_use]
    #[inline]
    pub fn to_column(self) -> Column<A, T> {
        Column::from_data(self.components)
    }

    /// The distance ‖r̄ − p̄‖ to another point of the same frame.
    #[must_use]
    #[inline]
    pub fn distance(self, other: Self) -> T {
        vector::norm(&vector::sub(self.components, other.components))
    }

    /// The same numbers measured from frame b's origin in base b: an
    /// explicit escape hatch, for when you know the two frames coincide.
    #[must_use]
    #[inline]
    pub fn retag<B>(self) -> Point<B, T> {
        Point::from_data(self.components)
    }
}

impl<A: Frame, T: fmt::Display> Notation for Point<A, T> {
    const SYMBOL: &'static str = "r";
    fn fmt_named(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}^{} = ", over(symbol), A::NAME)?;
        write_list(f, &self.components)
    }

    const LATEX_SYMBOL: &'static str = "r";
    /// `\overline{r}^{a} = \begin{bmatrix} .. \end{bmatrix}`
    fn fmt_latex(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\\overline{{{symbol}}}")?;
        write_latex_upper(f, A::NAME)?;
        write_latex_column(f, &self.components)
    }
}
