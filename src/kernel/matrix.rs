//! 3×3 matrices stored by columns, `[[T; 3]; 3]` with `m[j]` the column
//! j + 1 and `m[j][i]` the element (i + 1, j + 1), as the tagged matrices
//! store them (and glam and nalgebra): E · x̄ = x1 ē1 + x2 ē2 + x3 ē3 is a
//! sum of scaled columns, which vectorises.
//!
//! Every function here takes and gives that storage. Where a formula reads
//! rows (a determinant expanded along the first row, the adjugate's cross
//! products), [`row`] reads them out of the columns.

use super::scalar::{lit, Scalar};
use super::vector::{self, cross, dot, V3};

/// A 3×3 matrix by its columns: `m[j][i]` is the element (i + 1, j + 1).
pub type M3<T> = [[T; 3]; 3];

/// The identity I (1.10).
#[inline]
#[must_use]
pub fn identity<T: Scalar>() -> M3<T> {
    let (o, l) = (T::zero(), T::one());
    [[l, o, o], [o, l, o], [o, o, l]]
}

/// The transpose, by value and for any element type. It is also the
/// change of storage: the columns of a matrix are the rows of its
/// transpose, so `transpose(rows)` gives the columns.
#[inline]
#[must_use]
pub const fn transpose<T: Copy>(m: M3<T>) -> M3<T> {
    let [[a, b, c], [d, e, f], [g, h, i]] = m;
    [[a, d, g], [b, e, h], [c, f, i]]
}

/// The matrix with these rows, by its columns.
#[inline]
#[must_use]
pub const fn from_rows<T: Copy>(rows: M3<T>) -> M3<T> {
    transpose(rows)
}

/// The rows of a matrix given by its columns.
#[inline]
#[must_use]
pub const fn to_rows<T: Copy>(m: M3<T>) -> M3<T> {
    transpose(m)
}

/// Row `i` of a matrix given by its columns.
#[inline]
#[must_use]
pub fn row<T: Copy>(m: &M3<T>, i: usize) -> V3<T> {
    [m[0][i], m[1][i], m[2][i]]
}

/// `f` of each element.
#[inline]
#[must_use]
pub fn map<T: Copy>(a: M3<T>, f: impl Fn(T) -> T) -> M3<T> {
    a.map(|column| column.map(&f))
}

/// `f` of each pair of elements.
#[inline]
#[must_use]
pub fn zip<T: Copy>(a: M3<T>, b: M3<T>, f: impl Fn(T, T) -> T) -> M3<T> {
    core::array::from_fn(|j| vector::zip(a[j], b[j], &f))
}

/// a + b
#[inline]
#[must_use]
pub fn add<T: Scalar>(a: M3<T>, b: M3<T>) -> M3<T> {
    zip(a, b, |a, b| a + b)
}

/// a − b
#[inline]
#[must_use]
pub fn sub<T: Scalar>(a: M3<T>, b: M3<T>) -> M3<T> {
    zip(a, b, |a, b| a - b)
}

/// −a
#[inline]
#[must_use]
pub fn neg<T: Scalar>(a: M3<T>) -> M3<T> {
    map(a, |a| -a)
}

/// a · k
#[inline]
#[must_use]
pub fn scale<T: Scalar>(a: M3<T>, k: T) -> M3<T> {
    a.map(|column| column.map(|x| x * k))
}

/// a / k
#[inline]
#[must_use]
pub fn div<T: Scalar>(a: M3<T>, k: T) -> M3<T> {
    map(a, |a| a / k)
}

/// Every element `x`.
#[inline]
#[must_use]
pub fn filled<T: Copy>(x: T) -> M3<T> {
    [[x; 3]; 3]
}

/// True when every element is finite.
#[inline]
#[must_use]
pub fn is_finite<T: Scalar>(a: &M3<T>) -> bool {
    a.iter().flatten().all(|x| x.is_finite())
}

/// max |m_ij|.
#[inline]
#[must_use]
pub fn largest_abs<T: Scalar>(m: &M3<T>) -> T {
    vector::largest_abs(m.iter().flatten())
}

/// M · x̄ = x1 m̄1 + x2 m̄2 + x3 m̄3 (1.13): the columns scaled and summed.
#[inline]
#[must_use]
pub fn mul_vec<T: Scalar>(m: &M3<T>, x: &V3<T>) -> V3<T> {
    core::array::from_fn(|i| x[0] * m[0][i] + x[1] * m[1][i] + x[2] * m[2][i])
}

/// Mᵀ · x̄, the elements m̄_j · x̄; also x̲ · M as a row.
#[inline]
#[must_use]
pub fn transpose_mul_vec<T: Scalar>(m: &M3<T>, x: &V3<T>) -> V3<T> {
    [dot(&m[0], x), dot(&m[1], x), dot(&m[2], x)]
}

/// A · B: column j is A · b̄_j.
#[inline]
#[must_use]
pub fn mul<T: Scalar>(a: &M3<T>, b: &M3<T>) -> M3<T> {
    core::array::from_fn(|j| mul_vec(a, &b[j]))
}

/// det M, expanded along the first row: m̲_1 · (m̲_2 × m̲_3).
#[inline]
#[must_use]
pub fn det<T: Scalar>(m: &M3<T>) -> T {
    dot(&row(m, 0), &cross(&row(m, 1), &row(m, 2)))
}

/// The adjugate adj M = det M · M⁻¹: its columns are the cross products
/// of M's rows, m̲_2 × m̲_3, m̲_3 × m̲_1, m̲_1 × m̲_2.
#[inline]
#[must_use]
pub fn adjugate<T: Scalar>(m: &M3<T>) -> M3<T> {
    let (r0, r1, r2) = (row(m, 0), row(m, 1), row(m, 2));
    [cross(&r1, &r2), cross(&r2, &r0), cross(&r0, &r1)]
}

/// The cofactors of the array `m` read as rows, cross products of its
/// rows: for a matrix stored by columns, these are the columns of its
/// cofactor matrix det M · M⁻ᵀ (each 2×2 minor is the same numbers, in the
/// same products, for M and Mᵀ). The polar iteration's M⁻ᵀ.
#[inline]
#[must_use]
pub fn cofactor<T: Scalar>(m: &M3<T>) -> M3<T> {
    [
        cross(&m[1], &m[2]),
        cross(&m[2], &m[0]),
        cross(&m[0], &m[1]),
    ]
}

/// M⁻¹ at any scale and for rows of any scales. adj M / det M where every
/// non-zero element is well inside the range (between ∛MIN·16 and
/// ∛MAX/16, so that no product of two or three of them overflows or
/// underflows); otherwise, or if that fails, adj M′ / det M′ for M with
/// each row divided by its largest element, M = D·M′, and then
/// M⁻¹ = M′⁻¹·D⁻¹: 10⁻¹¹⁰ · I gives 10¹¹⁰ · I, diag(10³⁰⁰, 10³⁰⁰, 10⁻¹⁰)
/// its inverse, diag(10⁻¹⁶⁰, 10⁻¹⁶⁰, 1) its inverse to the ulp. `None` if
/// M has a NaN or infinite element, a zero row, if det M′ is zero or
/// subnormal (M is singular, or so nearly that rounding decides), or if
/// an element of the inverse is beyond the range.
#[must_use]
pub fn try_inverse<T: Scalar>(m: &M3<T>) -> Option<M3<T>> {
    if !is_finite(m) {
        return None;
    }
    let (low, high) = (
        T::min_positive_value().cbrt() * lit(16.0),
        T::max_value().cbrt() / lit(16.0),
    );
    let in_range = m
        .iter()
        .flatten()
        .all(|x| *x == T::zero() || (x.abs() > low && x.abs() < high));
    if in_range {
        if let Some(inverse) = plain_inverse(m) {
            return Some(inverse);
        }
    }
    let scales: V3<T> = core::array::from_fn(|i| vector::largest_abs(&row(m, i)));
    if scales.iter().any(|&k| k == T::zero()) {
        return None;
    }
    let equilibrated = m.map(|column| core::array::from_fn(|i| column[i] / scales[i]));
    let inverse = plain_inverse(&equilibrated)?;
    // Column j of M′⁻¹ · D⁻¹ is column j of M′⁻¹ over the scale of row j.
    let inverse: M3<T> = core::array::from_fn(|j| vector::div(inverse[j], scales[j]));
    is_finite(&inverse).then_some(inverse)
}

/// adj M / det M, if det M is a finite normal number (a subnormal one has
/// lost digits) and every element of the result is finite.
fn plain_inverse<T: Scalar>(m: &M3<T>) -> Option<M3<T>> {
    let det = det(m);
    if det.abs() < T::min_positive_value() || !det.is_finite() {
        return None;
    }
    let inverse = map(adjugate(m), |c| c / det);
    is_finite(&inverse).then_some(inverse)
}

/// m11 + m22 + m33
#[inline]
#[must_use]
pub fn trace<T: Scalar>(m: &M3<T>) -> T {
    m[0][0] + m[1][1] + m[2][2]
}

/// Mⁿ (M⁰ = I), by repeated squaring.
#[must_use]
pub fn powi<T: Scalar>(m: &M3<T>, n: u32) -> M3<T> {
    let (mut result, mut base, mut n) = (identity(), *m, n);
    while n > 0 {
        if n & 1 == 1 {
            result = mul(&result, &base);
        }
        base = mul(&base, &base);
        n >>= 1;
    }
    result
}

/// ½(M + Mᵀ)
#[must_use]
pub fn symmetric_part<T: Scalar>(m: &M3<T>) -> M3<T> {
    scale(add(*m, transpose(*m)), lit::<T>(0.5))
}

/// ½(M − Mᵀ)
#[must_use]
pub fn skew_part<T: Scalar>(m: &M3<T>) -> M3<T> {
    scale(sub(*m, transpose(*m)), lit::<T>(0.5))
}

/// The axial column of M's skew-symmetric part, the inverse of [`tilde`]:
/// ½(m32 − m23, m13 − m31, m21 − m12).
#[must_use]
pub fn axial<T: Scalar>(m: &M3<T>) -> V3<T> {
    let half: T = lit::<T>(0.5);
    [
        (m[1][2] - m[2][1]) * half,
        (m[2][0] - m[0][2]) * half,
        (m[0][1] - m[1][0]) * half,
    ]
}

/// E · M · Eᵀ: the change of base of (1.20).
#[inline]
#[must_use]
pub fn change_base<T: Scalar>(e: &M3<T>, m: &M3<T>) -> M3<T> {
    mul(&mul(e, m), &transpose(*e))
}

/// The cross-product tensor x̃ of (1.8), x̃ · ū = x̄ × ū.
#[inline]
#[must_use]
pub fn tilde<T: Scalar>(x: &V3<T>) -> M3<T> {
    let o = T::zero();
    [[o, x[2], -x[1]], [-x[2], o, x[0]], [x[1], -x[0], o]]
}

/// The dyad x̄ ∘ ū = x̄ · u̲ of (1.6): column j is u_j x̄.
#[inline]
#[must_use]
pub fn outer<T: Scalar>(x: &V3<T>, u: &V3<T>) -> M3<T> {
    core::array::from_fn(|j| core::array::from_fn(|i| x[i] * u[j]))
}

/// The rotation through `angle` about ē_1.
#[inline]
#[must_use]
pub fn about_e1<T: Scalar>(angle: T) -> M3<T> {
    let (s, c) = angle.sin_cos();
    let (o, l) = (T::zero(), T::one());
    [[l, o, o], [o, c, s], [o, -s, c]]
}

/// The rotation through `angle` about ē_2.
#[inline]
#[must_use]
pub fn about_e2<T: Scalar>(angle: T) -> M3<T> {
    let (s, c) = angle.sin_cos();
    let (o, l) = (T::zero(), T::one());
    [[c, o, -s], [o, l, o], [s, o, c]]
}

/// The rotation through `angle` about ē_3.
#[inline]
#[must_use]
pub fn about_e3<T: Scalar>(angle: T) -> M3<T> {
    let (s, c) = angle.sin_cos();
    let (o, l) = (T::zero(), T::one());
    [[c, s, o], [-s, c, o], [o, o, l]]
}

/// The series (2.7), I + ũ + ũ²/2! + …, summed to `terms` terms.
#[must_use]
pub fn exp_series<T: Scalar>(rotation_vector: &V3<T>, terms: u32) -> M3<T> {
    let generator = tilde(rotation_vector);
    let mut term = identity();
    let mut sum = filled(T::zero());
    for n in 0..terms {
        sum = add(sum, term);
        term = div(
            mul(&term, &generator),
            T::from(n + 1).unwrap_or_else(T::nan),
        );
    }
    sum
}

/// I + ũ (2.20).
#[inline]
#[must_use]
pub fn first_order<T: Scalar>(rotation_vector: &V3<T>) -> M3<T> {
    add(identity(), tilde(rotation_vector))
}
