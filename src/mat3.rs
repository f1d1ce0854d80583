//! Untagged 3×3 kernels on plain arrays: the arithmetic behind every tagged
//! product. Keeping it here means the tags are the only difference between a
//! typed operation and its untagged twin.

use crate::scalar::Scalar;

pub(crate) type V3<T> = [T; 3];
pub(crate) type M3<T> = [[T; 3]; 3];

#[inline]
pub(crate) fn dot<T: Scalar>(a: &V3<T>, b: &V3<T>) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
pub(crate) fn cross<T: Scalar>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline]
pub(crate) fn zip<T: Copy, const N: usize>(a: [T; N], b: [T; N], f: impl Fn(T, T) -> T) -> [T; N] {
    core::array::from_fn(|i| f(a[i], b[i]))
}

#[inline]
pub(crate) fn zip_m<T: Copy>(a: M3<T>, b: M3<T>, f: impl Fn(T, T) -> T) -> M3<T> {
    core::array::from_fn(|i| zip(a[i], b[i], &f))
}

#[inline]
pub(crate) fn map_m<T: Copy>(a: M3<T>, f: impl Fn(T) -> T) -> M3<T> {
    a.map(|row| row.map(&f))
}

#[inline]
pub(crate) fn identity<T: Scalar>() -> M3<T> {
    let (o, l) = (T::zero(), T::one());
    [[l, o, o], [o, l, o], [o, o, l]]
}

#[inline]
pub(crate) fn transpose<T: Copy>(m: &M3<T>) -> M3<T> {
    [
        [m[0][0], m[1][0], m[2][0]],
        [m[0][1], m[1][1], m[2][1]],
        [m[0][2], m[1][2], m[2][2]],
    ]
}

/// `m · v`
#[inline]
pub(crate) fn mul_vec<T: Scalar>(m: &M3<T>, v: &V3<T>) -> V3<T> {
    [dot(&m[0], v), dot(&m[1], v), dot(&m[2], v)]
}

/// `v · m` (a row times a matrix)
#[inline]
pub(crate) fn vec_mul<T: Scalar>(v: &V3<T>, m: &M3<T>) -> V3<T> {
    core::array::from_fn(|j| v[0] * m[0][j] + v[1] * m[1][j] + v[2] * m[2][j])
}

#[inline]
pub(crate) fn mul<T: Scalar>(a: &M3<T>, b: &M3<T>) -> M3<T> {
    core::array::from_fn(|i| vec_mul(&a[i], b))
}

#[inline]
pub(crate) fn det<T: Scalar>(m: &M3<T>) -> T {
    dot(&m[0], &cross(&m[1], &m[2]))
}

/// The cofactor matrix: `det(m) · m⁻ᵀ`.
#[inline]
pub(crate) fn cofactor<T: Scalar>(m: &M3<T>) -> M3<T> {
    [
        cross(&m[1], &m[2]),
        cross(&m[2], &m[0]),
        cross(&m[0], &m[1]),
    ]
}

/// The Frobenius norm, computed without overflow for finite entries.
pub(crate) fn frobenius<T: Scalar>(m: &M3<T>) -> T {
    let scale = m
        .iter()
        .flatten()
        .fold(T::zero(), |acc, x| acc.max(x.abs()));
    if scale == T::zero() || !scale.is_finite() {
        return scale;
    }
    let sum = m
        .iter()
        .flatten()
        .fold(T::zero(), |acc, &x| acc + (x / scale) * (x / scale));
    scale * sum.sqrt()
}

/// The cross-product tensor x̃ of (1.8).
#[inline]
pub(crate) fn tilde<T: Scalar>(x: &V3<T>) -> M3<T> {
    let o = T::zero();
    [[o, -x[2], x[1]], [x[2], o, -x[0]], [-x[1], x[0], o]]
}

/// The dyad x̄ ∘ ū = x̄ · u̲ of (1.6).
#[inline]
pub(crate) fn outer<T: Scalar>(x: &V3<T>, u: &V3<T>) -> M3<T> {
    core::array::from_fn(|i| core::array::from_fn(|j| x[i] * u[j]))
}
