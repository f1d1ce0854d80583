//! The order of a time derivative, as a type: `Order0` for a position or a
//! displacement, `Order1` for a velocity or a rate, `Order2` for an
//! acceleration, up to `Order4`.
//!
//! The arithmetic is typenum's: each order carries a [`typenum::Unsigned`]
//! count, raising and lowering add and subtract one with typenum, and the
//! result is mapped back to a marker. The markers are there for the reader of
//! an error message, who sees `Derivative<S, R, Order1>` rather than
//! `Derivative<S, R, UInt<UTerm, B1>>`.

use core::ops::{Add, Sub};

use typenum::{Add1, Sub1, Unsigned, B1};

/// The order of a time derivative. Implemented by [`Order0`] … [`Order4`].
pub trait Order: 'static {
    /// The order as a typenum integer, for arithmetic.
    type Count: Unsigned;
}

/// The marker of the order counted by a typenum integer: the inverse of
/// [`Order::Count`], implemented for 0 to 4.
pub trait Counted {
    /// The marker type.
    type Order: Order;
}

/// The order one above `N`: the derivative of an `N`-th derivative, for a
/// concrete `N` (`Raised<Order1>` is `Order2`).
///
/// In code generic over the order, write `N: Raise` and `N::Up` instead:
/// the alias's own bounds are typenum arithmetic, which a generic signature
/// would have to spell out.
///
/// ```
/// use hassenpflug::kinematics::{Derivative, Raise, TimeStep};
/// fn rate<S, N: Raise>(d: Derivative<S, S, N>, dt: TimeStep) -> Derivative<S, S, N::Up> {
///     d / dt
/// }
/// # hassenpflug::frame! { pub S; }
/// # use hassenpflug::kinematics::{Order1, Order2};
/// let v = hassenpflug::kinematics::Velocity::<S, S>::of_components(hassenpflug::Column::e1());
/// let a: Derivative<S, S, Order2> = rate::<S, Order1>(v, TimeStep(0.5));
/// assert_eq!(a.to_column().to_array(), [2.0, 0.0, 0.0]);
/// ```
pub type Raised<N> = <Add1<<N as Order>::Count> as Counted>::Order;

/// The order one below `N`: an `N`-th derivative times a time step, for a
/// concrete `N`; in generic code, `N: Lower` and `N::Down` (as
/// [`Raised`]).
pub type Lowered<N> = <Sub1<<N as Order>::Count> as Counted>::Order;

/// An order that can be raised by one (all but the highest).
pub trait Raise: Order {
    /// The order one above.
    type Up: Order;
}

/// An order that can be lowered by one (all but the zeroth).
pub trait Lower: Order {
    /// The order one below.
    type Down: Order;
}

impl<N: Order> Raise for N
where
    N::Count: Add<B1>,
    Add1<N::Count>: Counted,
{
    type Up = Raised<N>;
}

impl<N: Order> Lower for N
where
    N::Count: Sub<B1>,
    Sub1<N::Count>: Counted,
{
    type Down = Lowered<N>;
}

macro_rules! orders {
    ($($name:ident = $count:ident, $what:literal;)*) => {
        $(
            #[doc = concat!("Derivative order ", $what, ".")]
            #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
            pub enum $name {}

            impl Order for $name {
                type Count = typenum::$count;
            }

            impl $crate::frame::DebugTag for $name {
                const TAG: &'static str = ::core::stringify!($name);
            }

            impl Counted for typenum::$count {
                type Order = $name;
            }
        )*
    };
}

orders! {
    Order0 = U0, "0: a position, a displacement, an angle";
    Order1 = U1, "1: a velocity, an angular velocity, a rate";
    Order2 = U2, "2: an acceleration";
    Order3 = U3, "3: a jerk";
    Order4 = U4, "4: a snap";
}
