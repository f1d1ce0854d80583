//! The traits every tagged type shares, written once.
//!
//! Tags are phantom type parameters, so `Clone`, `Copy`, `PartialEq`, `Debug`
//! and the `approx` comparisons are implemented by hand: a derive would demand
//! the same traits of the bases, which are uninhabited marker types.

/// Element-wise kernels for a column's `[T; 3]`, generic over the scalar
/// only: the tagged impls call them, so that a new tag instantiates a
/// one-line wrapper and nothing beneath it (no closure of a tag-generic body,
/// which would be a new type, and a new `map`, for every tag).
pub(crate) mod vector {
    /// `Debug` of the components.
    pub(crate) fn debug<T: core::fmt::Debug>(
        a: &[T; 3],
        f: &mut core::fmt::Formatter<'_>,
    ) -> core::fmt::Result {
        core::fmt::Debug::fmt(a, f)
    }

    use crate::mat3::V3;
    use crate::Scalar;

    /// `a + b`
    #[inline]
    pub(crate) fn add<T: Scalar>(a: V3<T>, b: V3<T>) -> V3<T> {
        crate::mat3::zip(a, b, |a, b| a + b)
    }

    /// `a − b`
    #[inline]
    pub(crate) fn sub<T: Scalar>(a: V3<T>, b: V3<T>) -> V3<T> {
        crate::mat3::zip(a, b, |a, b| a - b)
    }

    /// `−a`
    #[inline]
    pub(crate) fn neg<T: Scalar>(a: V3<T>) -> V3<T> {
        a.map(|a| -a)
    }

    /// `a · k`
    #[inline]
    pub(crate) fn scale<T: Scalar>(a: V3<T>, k: T) -> V3<T> {
        a.map(|x| x * k)
    }

    /// `a / k`
    #[inline]
    pub(crate) fn div<T: Scalar>(a: V3<T>, k: T) -> V3<T> {
        a.map(|a| a / k)
    }

    #[inline]
    pub(crate) fn filled<T: Copy>(x: T) -> V3<T> {
        [x; 3]
    }

    /// True when every element is finite.
    #[inline]
    pub(crate) fn is_finite<T: Scalar>(a: &V3<T>) -> bool {
        a.iter().all(|x| x.is_finite())
    }

    pub(crate) fn abs_diff_eq<T>(a: &V3<T>, b: &V3<T>, epsilon: T) -> bool
    where
        T: approx::AbsDiffEq<Epsilon = T> + Copy,
    {
        super::elements::abs_diff_eq(a, b, epsilon)
    }

    pub(crate) fn relative_eq<T>(a: &V3<T>, b: &V3<T>, epsilon: T, max_relative: T) -> bool
    where
        T: approx::RelativeEq<Epsilon = T> + Copy,
    {
        super::elements::relative_eq(a, b, epsilon, max_relative)
    }

    pub(crate) fn ulps_eq<T>(a: &V3<T>, b: &V3<T>, epsilon: T, max_ulps: u32) -> bool
    where
        T: approx::UlpsEq<Epsilon = T> + Copy,
    {
        super::elements::ulps_eq(a, b, epsilon, max_ulps)
    }
}

/// Element-wise kernels for a matrix's `[[T; 3]; 3]`, as [`vector`]'s.
pub(crate) mod matrix {
    /// `Debug` of a matrix stored by columns: its rows, as they are read.
    pub(crate) fn debug<T: core::fmt::Debug>(
        columns: &[[T; 3]; 3],
        f: &mut core::fmt::Formatter<'_>,
    ) -> core::fmt::Result {
        core::fmt::Debug::fmt(&crate::notation::rows_of(columns), f)
    }

    use crate::mat3::M3;
    use crate::Scalar;

    /// `a + b`
    #[inline]
    pub(crate) fn add<T: Scalar>(a: M3<T>, b: M3<T>) -> M3<T> {
        crate::mat3::zip_m(a, b, |a, b| a + b)
    }

    /// `a − b`
    #[inline]
    pub(crate) fn sub<T: Scalar>(a: M3<T>, b: M3<T>) -> M3<T> {
        crate::mat3::zip_m(a, b, |a, b| a - b)
    }

    /// `−a`
    #[inline]
    pub(crate) fn neg<T: Scalar>(a: M3<T>) -> M3<T> {
        crate::mat3::map_m(a, |a| -a)
    }

    /// `a · k`
    #[inline]
    pub(crate) fn scale<T: Scalar>(a: M3<T>, k: T) -> M3<T> {
        a.map(|row| row.map(|x| x * k))
    }

    /// `a / k`
    #[inline]
    pub(crate) fn div<T: Scalar>(a: M3<T>, k: T) -> M3<T> {
        crate::mat3::map_m(a, |a| a / k)
    }

    #[inline]
    pub(crate) fn filled<T: Copy>(x: T) -> M3<T> {
        [[x; 3]; 3]
    }

    /// True when every element is finite.
    #[inline]
    pub(crate) fn is_finite<T: Scalar>(a: &M3<T>) -> bool {
        a.iter().flatten().all(|x| x.is_finite())
    }

    pub(crate) fn abs_diff_eq<T>(a: &M3<T>, b: &M3<T>, epsilon: T) -> bool
    where
        T: approx::AbsDiffEq<Epsilon = T> + Copy,
    {
        super::elements::abs_diff_eq(a.as_flattened(), b.as_flattened(), epsilon)
    }

    pub(crate) fn relative_eq<T>(a: &M3<T>, b: &M3<T>, epsilon: T, max_relative: T) -> bool
    where
        T: approx::RelativeEq<Epsilon = T> + Copy,
    {
        super::elements::relative_eq(a.as_flattened(), b.as_flattened(), epsilon, max_relative)
    }

    pub(crate) fn ulps_eq<T>(a: &M3<T>, b: &M3<T>, epsilon: T, max_ulps: u32) -> bool
    where
        T: approx::UlpsEq<Epsilon = T> + Copy,
    {
        super::elements::ulps_eq(a.as_flattened(), b.as_flattened(), epsilon, max_ulps)
    }
}

/// The `approx` comparisons element by element, on slices of any length:
/// the kernels behind every tagged type's `approx` impls.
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

/// `Clone`, `Copy`, `PartialEq`, `Debug` and the `approx` traits for a tagged
/// type `$ty<tags.., T>` whose data is the field `$field`.
macro_rules! tagged_common {
    ($ty:ident < $($tag:ident),+ >, $field:ident, $kind:ident) => {
        impl<$($tag,)+ T: Copy> Clone for $ty<$($tag,)+ T> {
            #[inline]
            fn clone(&self) -> Self {
                *self
            }
        }

        impl<$($tag,)+ T: Copy> Copy for $ty<$($tag,)+ T> {}

        impl<$($tag,)+ T: PartialEq> PartialEq for $ty<$($tag,)+ T> {
            #[inline]
            fn eq(&self, other: &Self) -> bool {
                self.$field == other.$field
            }
        }

        impl<$($tag,)+ T: core::fmt::Debug> core::fmt::Debug for $ty<$($tag,)+ T> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(f, "{}<", stringify!($ty))?;
                let mut separator = "";
                $(
                    write!(f, "{separator}{}", $crate::frame::short_type_name::<$tag>())?;
                    separator = ", ";
                )+
                let _ = separator;
                f.write_str(">")?;
                f.write_str("(")?;
                $crate::impls::$kind::debug(&self.$field, f)?;
                f.write_str(")")
            }
        }

        impl<$($tag,)+ T> approx::AbsDiffEq for $ty<$($tag,)+ T>
        where
            T: $crate::Scalar + approx::AbsDiffEq<Epsilon = T>,
        {
            type Epsilon = T;
            fn default_epsilon() -> T {
                T::default_epsilon()
            }
            fn abs_diff_eq(&self, other: &Self, epsilon: T) -> bool {
                $crate::impls::$kind::abs_diff_eq(&self.$field, &other.$field, epsilon)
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
                $crate::impls::$kind::relative_eq(&self.$field, &other.$field, epsilon, max_relative)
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
                $crate::impls::$kind::ulps_eq(&self.$field, &other.$field, epsilon, max_ulps)
            }
        }
    };
}

/// Sums, differences, negation and scalar multiples within one base, for a
/// tagged type built by `Self::from_data`. (`x * k` is written out in
/// `product.rs`, so that rustc quotes a readable impl when a product fails.)
macro_rules! vector_space {
    ($ty:ident < $($tag:ident),+ >, $field:ident, $kind:ident) => {
        $crate::impls::vector_space!(@sums $ty < $($tag),+ >, $field, $kind);
        $crate::impls::vector_space!(@rest $ty < $($tag),+ >, $field, $kind);
    };
    (@sums $ty:ident < $($tag:ident),+ >, $field:ident, $kind:ident) => {
        impl<$($tag,)+ T: $crate::Scalar> core::ops::Add for $ty<$($tag,)+ T> {
            type Output = Self;
            #[inline]
            fn add(self, rhs: Self) -> Self {
                Self::from_data($crate::impls::$kind::add(self.$field, rhs.$field))
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::ops::Sub for $ty<$($tag,)+ T> {
            type Output = Self;
            #[inline]
            fn sub(self, rhs: Self) -> Self {
                Self::from_data($crate::impls::$kind::sub(self.$field, rhs.$field))
            }
        }

    };
    (@rest $ty:ident < $($tag:ident),+ >, $field:ident, $kind:ident) => {
        impl<$($tag,)+ T: $crate::Scalar> core::ops::Neg for $ty<$($tag,)+ T> {
            type Output = Self;
            #[inline]
            fn neg(self) -> Self {
                Self::from_data($crate::impls::$kind::neg(self.$field))
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::ops::Div<T> for $ty<$($tag,)+ T> {
            type Output = Self;
            #[inline]
            fn div(self, k: T) -> Self {
                Self::from_data($crate::impls::$kind::div(self.$field, k))
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::ops::AddAssign for $ty<$($tag,)+ T> {
            #[inline]
            fn add_assign(&mut self, rhs: Self) {
                self.$field = $crate::impls::$kind::add(self.$field, rhs.$field);
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::ops::SubAssign for $ty<$($tag,)+ T> {
            #[inline]
            fn sub_assign(&mut self, rhs: Self) {
                self.$field = $crate::impls::$kind::sub(self.$field, rhs.$field);
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::ops::MulAssign<T> for $ty<$($tag,)+ T> {
            #[inline]
            fn mul_assign(&mut self, k: T) {
                self.$field = $crate::impls::$kind::scale(self.$field, k);
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::ops::DivAssign<T> for $ty<$($tag,)+ T> {
            #[inline]
            fn div_assign(&mut self, k: T) {
                self.$field = $crate::impls::$kind::div(self.$field, k);
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> core::iter::Sum for $ty<$($tag,)+ T> {
            fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
                // A loop, not `fold` with a closure: a closure here would be
                // a new type, and a new `fold`, for every tag.
                let mut sum = $crate::impls::$kind::filled(T::zero());
                for x in iter {
                    sum = $crate::impls::$kind::add(sum, x.$field);
                }
                Self::from_data(sum)
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> Default for $ty<$($tag,)+ T> {
            /// The zero quantity.
            fn default() -> Self {
                Self::from_data($crate::impls::$kind::filled(T::zero()))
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

pub(crate) use {left_scalar_mul, tagged_common, vector_space};
