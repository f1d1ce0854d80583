//! The traits every tagged type shares, written once: [`tagged!`] gives a
//! type `Clone`, `Copy`, `PartialEq`, `Debug`, the `approx` comparisons and
//! `from_data`; [`vector_space!`] gives one whose values add and scale its
//! sums, multiples, `Default` and `Sum`.
//!
//! Tags are phantom type parameters, so none of this is derived: a derive
//! would demand the same traits of the bases. Each impl is a one-line
//! wrapper of a function generic over the scalar alone, so that a new tag
//! instantiates nothing beneath it.

use core::fmt;

use crate::kernel::{matrix, vector};

/// The plain data, over the scalar `T`, that a tagged type holds: `[T; 3]`, `[T; 4]`, a matrix by
/// columns, or a kernel state.
pub(crate) trait Data<T> {
    /// `Debug` of the data as it is read: a matrix by rows.
    fn fmt_data(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result;
}

/// Data that is a list of scalars, for the element-wise `approx`
/// comparisons.
pub(crate) trait Elements<T> {
    /// The elements in storage order.
    fn elements(&self) -> &[T];
}

impl<T: fmt::Debug, const N: usize> Data<T> for [T; N] {
    fn fmt_data(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

impl<T, const N: usize> Elements<T> for [T; N] {
    #[inline]
    fn elements(&self) -> &[T] {
        self
    }
}

impl<T: fmt::Debug> Data<T> for matrix::M3<T> {
    fn fmt_data(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(&crate::notation::rows_of(self), f)
    }
}

impl<T> Elements<T> for matrix::M3<T> {
    #[inline]
    fn elements(&self) -> &[T] {
        self.as_flattened()
    }
}

impl<T: fmt::Debug> Data<T> for [[T; 3]; 4] {
    /// A pose's [E | ō] by columns: printed as its three rows.
    fn fmt_data(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let rows: [[&T; 4]; 3] = core::array::from_fn(|i| core::array::from_fn(|j| &self[j][i]));
        fmt::Debug::fmt(&rows, f)
    }
}

impl<T> Elements<T> for [[T; 3]; 4] {
    #[inline]
    fn elements(&self) -> &[T] {
        self.as_flattened()
    }
}

/// The `approx` comparisons element by element, on slices of any length.
pub(crate) mod elements {
    pub(crate) fn abs_diff_eq<T>(a: &[T], b: &[T], epsilon: T) -> bool
    where
        T: approx::AbsDiffEq<Epsilon = T> + Copy,
    {
        a.iter().zip(b).all(|(a, b)| a.abs_diff_eq(b, epsilon))
    }

    pub(crate) fn relative_eq<T>(a: &[T], b: &[T], epsilon: T, max_relative: T) -> bool
    where
        T: approx::RelativeEq<Epsilon = T> + Copy,
    {
        a.iter()
            .zip(b)
            .all(|(a, b)| a.relative_eq(b, epsilon, max_relative))
    }

    pub(crate) fn ulps_eq<T>(a: &[T], b: &[T], epsilon: T, max_ulps: u32) -> bool
    where
        T: approx::UlpsEq<Epsilon = T> + Copy,
    {
        a.iter()
            .zip(b)
            .all(|(a, b)| a.ulps_eq(b, epsilon, max_ulps))
    }
}

/// The element-wise arithmetic of a tagged type's data: [`vector_space!`]
/// calls it.
pub(crate) trait Linear<T>: Copy {
    fn add(self, other: Self) -> Self;
    fn sub(self, other: Self) -> Self;
    fn neg(self) -> Self;
    fn scale(self, k: T) -> Self;
    fn div(self, k: T) -> Self;
    fn zero() -> Self;
}

impl<T: crate::Scalar> Linear<T> for vector::V3<T> {
    #[inline]
    fn add(self, other: Self) -> Self {
        vector::add(self, other)
    }
    #[inline]
    fn sub(self, other: Self) -> Self {
        vector::sub(self, other)
    }
    #[inline]
    fn neg(self) -> Self {
        vector::neg(self)
    }
    #[inline]
    fn scale(self, k: T) -> Self {
        vector::scale(self, k)
    }
    #[inline]
    fn div(self, k: T) -> Self {
        vector::div(self, k)
    }
    #[inline]
    fn zero() -> Self {
        vector::filled(T::zero())
    }
}

impl<T: crate::Scalar> Linear<T> for matrix::M3<T> {
    #[inline]
    fn add(self, other: Self) -> Self {
        matrix::add(self, other)
    }
    #[inline]
    fn sub(self, other: Self) -> Self {
        matrix::sub(self, other)
    }
    #[inline]
    fn neg(self) -> Self {
        matrix::neg(self)
    }
    #[inline]
    fn scale(self, k: T) -> Self {
        matrix::scale(self, k)
    }
    #[inline]
    fn div(self, k: T) -> Self {
        matrix::div(self, k)
    }
    #[inline]
    fn zero() -> Self {
        matrix::filled(T::zero())
    }
}

/// `Clone`, `Copy`, `PartialEq`, `Debug`, `from_data` and (unless
/// `@no_approx`) the `approx` traits for a tagged type `$ty<tags.., T>`
/// whose data is the field `$field` and whose tags are the field `tags`.
/// `Debug` prints the type by its bases' names, without the scalar, then
/// the data: `Column<S>([1.0, 2.0, 3.0])`. (The `@generic` arm, for a type
/// with a const parameter, writes no `Debug`: the type writes its own.)
macro_rules! tagged {
    ($ty:ident < $($tag:ident),+ >, $field:ident : $data:ty) => {
        $crate::impls::tagged!(@no_approx $ty < $($tag),+ >, $field : $data);

        impl<$($tag,)+ T> approx::AbsDiffEq for $ty<$($tag,)+ T>
        where
            T: $crate::Scalar + approx::AbsDiffEq<Epsilon = T>,
        {
            type Epsilon = T;
            fn default_epsilon() -> T {
                T::default_epsilon()
            }
            fn abs_diff_eq(&self, other: &Self, epsilon: T) -> bool {
                $crate::impls::elements::abs_diff_eq(
                    $crate::impls::Elements::<T>::elements(&self.$field),
                    $crate::impls::Elements::<T>::elements(&other.$field),
                    epsilon,
                )
            }
        }

        impl<$($tag,)+ T> approx::RelativeEq for $ty<$($tag,)+ T>
        where
            T: $crate::Scalar + approx::RelativeEq<Epsilon = T>,
        {
            fn default_max_relative() -> T {
                T::default_max_relative()
            }
            fn relative_eq(&self, other: &Self, epsilon: T, max_relative: T) -> bool {
                $crate::impls::elements::relative_eq(
                    $crate::impls::Elements::<T>::elements(&self.$field),
                    $crate::impls::Elements::<T>::elements(&other.$field),
                    epsilon,
                    max_relative,
                )
            }
        }

        impl<$($tag,)+ T> approx::UlpsEq for $ty<$($tag,)+ T>
        where
            T: $crate::Scalar + approx::UlpsEq<Epsilon = T>,
        {
            fn default_max_ulps() -> u32 {
                T::default_max_ulps()
            }
            fn ulps_eq(&self, other: &Self, epsilon: T, max_ulps: u32) -> bool {
                $crate::impls::elements::ulps_eq(
                    $crate::impls::Elements::<T>::elements(&self.$field),
                    $crate::impls::Elements::<T>::elements(&other.$field),
                    epsilon,
                    max_ulps,
                )
            }
        }
    };
    (@no_approx $ty:ident < $($tag:ident),+ >, $field:ident : $data:ty) => {
        $crate::impls::tagged!(@generic $ty [$($tag),+] [$($tag),+], $field : $data);

        impl<$($tag: $crate::frame::DebugTag,)+ T: core::fmt::Debug> core::fmt::Debug
            for $ty<$($tag,)+ T>
        {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                $crate::frame::write_tagged(
                    f,
                    ::core::stringify!($ty),
                    &[$(<$tag as $crate::frame::DebugTag>::TAG),+],
                )?;
                f.write_str("(")?;
                $crate::impls::Data::<T>::fmt_data(&self.$field, f)?;
                f.write_str(")")
            }
        }
    };
    // `[impl generics] [type arguments]`, for a type with a const parameter.
    (@generic $ty:ident [$($gen:tt)*] [$($arg:tt)*], $field:ident : $data:ty) => {
        impl<$($gen)*, T> $ty<$($arg)*, T> {
            /// The value with this data, taken on trust.
            #[inline]
            #[allow(dead_code)]
            pub(crate) const fn from_data($field: $data) -> Self {
                Self {
                    $field,
                    tags: core::marker::PhantomData,
                }
            }
        }

        impl<$($gen)*, T: Copy> Clone for $ty<$($arg)*, T> {
            #[inline]
            fn clone(&self) -> Self {
                *self
            }
        }

        impl<$($gen)*, T: Copy> Copy for $ty<$($arg)*, T> {}

        impl<$($gen)*, T: PartialEq> PartialEq for $ty<$($arg)*, T> {
            #[inline]
            fn eq(&self, other: &Self) -> bool {
                self.$field == other.$field
            }
        }
    };
}

/// Sums, differences, negation, scalar multiples and quotients,
/// `Default` (zero) and `Sum` within one set of bases, for a tagged type
/// made by [`tagged!`] whose data is [`Linear`]. `@no_sums` leaves out `+`
/// and `-` (not `+=`, `-=` and `Sum`), for a type that writes them out so
/// that rustc quotes a readable impl when they fail.
macro_rules! vector_space {
    ($ty:ident < $($tag:ident),+ >, $field:ident) => {
        impl<$($tag,)+ T: $crate::Scalar> core::ops::Add for $ty<$($tag,)+ T> {
            type Output = Self;
            #[inline]
            fn add(self, rhs: Self) -> Self {
                Self::from_data($crate::impls::Linear::add(self.$field, rhs.$field))
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::ops::Sub for $ty<$($tag,)+ T> {
            type Output = Self;
            #[inline]
            fn sub(self, rhs: Self) -> Self {
                Self::from_data($crate::impls::Linear::sub(self.$field, rhs.$field))
            }
        }

        $crate::impls::vector_space!(@no_sums $ty < $($tag),+ >, $field);
    };
    (@no_sums $ty:ident < $($tag:ident),+ >, $field:ident) => {
        impl<$($tag,)+ T: $crate::Scalar> core::ops::AddAssign for $ty<$($tag,)+ T> {
            #[inline]
            fn add_assign(&mut self, rhs: Self) {
                self.$field = $crate::impls::Linear::add(self.$field, rhs.$field);
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::ops::SubAssign for $ty<$($tag,)+ T> {
            #[inline]
            fn sub_assign(&mut self, rhs: Self) {
                self.$field = $crate::impls::Linear::sub(self.$field, rhs.$field);
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::iter::Sum for $ty<$($tag,)+ T> {
            fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
                // A loop, not `fold` with a closure: a closure here would be
                // a new type, and a new `fold`, for every tag.
                let mut sum = <_ as $crate::impls::Linear<T>>::zero();
                for x in iter {
                    sum = $crate::impls::Linear::add(sum, x.$field);
                }
                Self::from_data(sum)
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::ops::Neg for $ty<$($tag,)+ T> {
            type Output = Self;
            #[inline]
            fn neg(self) -> Self {
                Self::from_data($crate::impls::Linear::neg(self.$field))
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::ops::Div<T> for $ty<$($tag,)+ T> {
            type Output = Self;
            #[inline]
            fn div(self, k: T) -> Self {
                Self::from_data($crate::impls::Linear::div(self.$field, k))
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::ops::MulAssign<T> for $ty<$($tag,)+ T> {
            #[inline]
            fn mul_assign(&mut self, k: T) {
                self.$field = $crate::impls::Linear::scale(self.$field, k);
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::ops::DivAssign<T> for $ty<$($tag,)+ T> {
            #[inline]
            fn div_assign(&mut self, k: T) {
                self.$field = $crate::impls::Linear::div(self.$field, k);
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> Default for $ty<$($tag,)+ T> {
            /// The zero quantity.
            fn default() -> Self {
                Self::from_data(<_ as $crate::impls::Linear<T>>::zero())
            }
        }

        $crate::impls::left_scalar_mul!($ty < $($tag),+ >, f32);
        $crate::impls::left_scalar_mul!($ty < $($tag),+ >, f64);
    };
}

/// `k * x` for a concrete scalar type (coherence forbids a generic `T * x`).
macro_rules! left_scalar_mul {
    ($ty:ident < $($tag:ident),+ >, $scalar:ty) => {
        impl<$($tag),+> core::ops::Mul<$ty<$($tag,)+ $scalar>> for $scalar {
            type Output = $ty<$($tag,)+ $scalar>;
            #[inline]
            fn mul(self, x: $ty<$($tag,)+ $scalar>) -> Self::Output {
                x * self
            }
        }
    };
}

/// The constructors and accessors of a tagged type of three elements in
/// the base of its first tag: `new`, `from_array`, `to_array`, `as_array`,
/// `zero` (not with `@no_zero`: a point has an origin instead), `is_finite`,
/// and indexing `x[i]`.
macro_rules! three_elements {
    ($ty:ident < $($tag:ident),+ >, $what:literal) => {
        $crate::impls::three_elements!(@no_zero $ty < $($tag),+ >, $what);

        impl<$($tag,)+ T: $crate::Scalar> $ty<$($tag,)+ T> {
            #[doc = concat!("The zero ", $what, ".")]
            #[must_use]
            #[inline]
            pub fn zero() -> Self {
                Self::from_data($crate::kernel::vector::filled(T::zero()))
            }
        }
    };
    (@no_zero $ty:ident < $($tag:ident),+ >, $what:literal) => {
        impl<$($tag,)+ T> $ty<$($tag,)+ T> {
            #[doc = concat!("The ", $what, " with the elements `x1`, `x2`, `x3`.")]
            #[must_use]
            #[inline]
            pub const fn new(x1: T, x2: T, x3: T) -> Self {
                Self::from_data([x1, x2, x3])
            }

            #[doc = concat!("The ", $what, " with the given elements `[x1, x2, x3]`.")]
            #[must_use]
            #[inline]
            pub const fn from_array(components: [T; 3]) -> Self {
                Self::from_data(components)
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
        }

        impl<$($tag,)+ T: $crate::Scalar> $ty<$($tag,)+ T> {
            /// True when every element is finite (not NaN, not infinite).
            #[must_use]
            #[inline]
            pub fn is_finite(self) -> bool {
                $crate::kernel::vector::is_finite(&self.components)
            }
        }

        impl<$($tag,)+ T> core::ops::Index<usize> for $ty<$($tag,)+ T> {
            type Output = T;
            /// The element `x_{i+1}`: index 0, 1, 2 for x1, x2, x3.
            #[inline]
            fn index(&self, i: usize) -> &T {
                &self.components[i]
            }
        }
    };
}

pub(crate) use {left_scalar_mul, tagged, three_elements, vector_space};
