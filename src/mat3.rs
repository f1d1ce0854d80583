//! Untagged 3×3 kernels on plain arrays: the arithmetic behind every tagged
//! product. Keeping it here means the tags are the only difference between a
//! typed operation and its untagged twin.
//!
//! The kernels take and give matrices as rows, `m[i][j]` the element
//! (i+1, j+1). The tagged matrices (`Tensor`, `Transform`, `Rotation`) store
//! their columns, as glam and nalgebra do, so that E·x̄ is a sum of scaled
//! columns, x1 ē1 + x2 ē2 + x3 ē3, which vectorises; their stored array is
//! the transpose of the rows, and their products call these kernels with
//! the operands swapped: (A·B)ᵀ = Bᵀ·Aᵀ, the same operations in the same
//! order, so the same bits.

use crate::scalar::Scalar;
use crate::NormalizeError;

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

/// The transpose, by value and for any element type: how the tagged
/// matrices turn their column storage into rows and back.
#[inline]
pub(crate) const fn transposed<T: Copy>(m: M3<T>) -> M3<T> {
    let [[a, b, c], [d, e, f], [g, h, i]] = m;
    [[a, d, g], [b, e, h], [c, f, i]]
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

/// max |xᵢ|: the scale by which the rescaling paths divide.
#[inline]
pub(crate) fn largest_abs<'a, T: Scalar + 'a>(xs: impl IntoIterator<Item = &'a T>) -> T {
    xs.into_iter().fold(T::zero(), |m, x| m.max(x.abs()))
}

/// The Frobenius norm, computed without overflow for finite entries.
pub(crate) fn frobenius<T: Scalar>(m: &M3<T>) -> T {
    let scale = largest_abs(m.iter().flatten());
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

/// The norm ‖x̄‖ of [`Column::norm`](crate::Column::norm): √(x²) when x² is
/// [`well_scaled`], else rescaled first.
#[inline]
pub(crate) fn norm<T: Scalar>(c: &V3<T>) -> T {
    let n2 = dot(c, c);
    if well_scaled(n2) {
        return n2.sqrt();
    }
    norm_rescaled(c)
}

#[cold]
fn norm_rescaled<T: Scalar>(c: &V3<T>) -> T {
    if c.iter().any(|x| x.is_nan()) {
        return T::nan();
    }
    let m = largest_abs(c);
    if m == T::zero() || m.is_infinite() {
        return m;
    }
    let scaled = crate::impls::vector::div(*c, m);
    m * dot(&scaled, &scaled).sqrt()
}

/// Whether a sum of squares is a normal number well inside the range, so
/// that dividing by its square root loses nothing: the test of every fast
/// path that normalises (`try_normalize`, `exp`, the Euler parameters').
#[inline]
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub(crate) fn well_scaled<T: Scalar>(squares: T) -> bool {
    // `!(x > max)` rather than `x <= max`: the first test has already failed
    // NaN, and this form compares with the constant in memory.
    squares > T::min_positive_value() / T::epsilon() && !(squares > T::max_value())
}

/// [`well_scaled`] with both comparisons always made and joined by `&`, not
/// `&&`: no branch, so that a loop of it vectorises (the first pass of
/// [`Column::try_normalize_slice`](crate::Column::try_normalize_slice)).
#[inline]
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub(crate) fn well_scaled_branch_free<T: Scalar>(squares: T) -> bool {
    (squares > T::min_positive_value() / T::epsilon()) & !(squares > T::max_value())
}

/// [`Column::try_normalize`](crate::Column::try_normalize): the usual
/// case, c² a normal number well inside the range, as c / √(c²), which
/// loses nothing; anything else rescaled first.
#[inline]
pub(crate) fn try_normalize<T: Scalar>(c: V3<T>) -> Result<V3<T>, NormalizeError> {
    let n2 = dot(&c, &c);
    if well_scaled(n2) {
        return Ok(crate::impls::vector::div(c, n2.sqrt()));
    }
    try_normalize_rescaled(c)
}

/// The rescaling path of [`try_normalize`]: inlined, not `#[cold]`, because
/// a call would return its `Result` through memory and the fast path would
/// pay for that merge (8 instructions, `benches/instructions.sh`).
#[inline(always)]
fn try_normalize_rescaled<T: Scalar>(c: V3<T>) -> Result<V3<T>, NormalizeError> {
    if !crate::impls::vector::is_finite(&c) {
        return Err(NormalizeError::NotFinite);
    }
    let m = largest_abs(&c);
    if m == T::zero() {
        return Err(NormalizeError::Zero);
    }
    let scaled = crate::impls::vector::div(c, m);
    Ok(crate::impls::vector::div(scaled, norm(&scaled)))
}

/// The inverse of [`Tensor::try_inverse`](crate::Tensor::try_inverse): the
/// transposed cofactors over the determinant. Where that overflows or
/// underflows (10¹¹⁰ · I: det = 10³³⁰), the same for m scaled to a largest
/// element of 1, m⁻¹ = (m/k)⁻¹/k. `None` if m has a NaN or infinite
/// element, if det(m/k) is zero (m is singular, or so nearly that its
/// determinant underflows), or if an element of the inverse is beyond the
/// range.
pub(crate) fn try_inverse<T: Scalar>(m: &M3<T>) -> Option<M3<T>> {
    if let Some(inverse) = plain_inverse(m) {
        return Some(inverse);
    }
    if !crate::impls::matrix::is_finite(m) {
        return None;
    }
    let k = largest_abs(m.iter().flatten());
    if k == T::zero() {
        return None;
    }
    let inverse = map_m(plain_inverse(&map_m(*m, |x| x / k))?, |x| x / k);
    crate::impls::matrix::is_finite(&inverse).then_some(inverse)
}

/// adj(m) / det m, if det m is a finite non-zero number and every element
/// of the result is finite.
fn plain_inverse<T: Scalar>(m: &M3<T>) -> Option<M3<T>> {
    let det = det(m);
    if det == T::zero() || !det.is_finite() {
        return None;
    }
    let inverse = map_m(transpose(&cofactor(m)), |c| c / det);
    crate::impls::matrix::is_finite(&inverse).then_some(inverse)
}

/// m11 + m22 + m33
#[inline]
pub(crate) fn trace<T: Scalar>(m: &M3<T>) -> T {
    m[0][0] + m[1][1] + m[2][2]
}

/// mⁿ (m⁰ = I), by repeated squaring.
pub(crate) fn powi<T: Scalar>(m: &M3<T>, n: u32) -> M3<T> {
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

/// ½(m + mᵀ)
pub(crate) fn symmetric_part<T: Scalar>(m: &M3<T>) -> M3<T> {
    use crate::impls::matrix;
    matrix::scale(matrix::add(*m, transpose(m)), crate::scalar::lit::<T>(0.5))
}

/// ½(m − mᵀ)
pub(crate) fn skew_part<T: Scalar>(m: &M3<T>) -> M3<T> {
    use crate::impls::matrix;
    matrix::scale(matrix::sub(*m, transpose(m)), crate::scalar::lit::<T>(0.5))
}

/// The axial column of m's skew-symmetric part, the inverse of [`tilde`].
pub(crate) fn axial<T: Scalar>(m: &M3<T>) -> V3<T> {
    let half: T = crate::scalar::lit::<T>(0.5);
    [
        (m[2][1] - m[1][2]) * half,
        (m[0][2] - m[2][0]) * half,
        (m[1][0] - m[0][1]) * half,
    ]
}

/// e · m · eᵀ: the change of base of (1.20).
#[inline]
pub(crate) fn change_base<T: Scalar>(e: &M3<T>, m: &M3<T>) -> M3<T> {
    mul(&mul(e, m), &transpose(e))
}

/// The rotation through `angle` about ē_1.
#[inline]
pub(crate) fn about_e1<T: Scalar>(angle: T) -> M3<T> {
    let (s, c) = angle.sin_cos();
    let (o, l) = (T::zero(), T::one());
    [[l, o, o], [o, c, -s], [o, s, c]]
}

/// The rotation through `angle` about ē_2.
#[inline]
pub(crate) fn about_e2<T: Scalar>(angle: T) -> M3<T> {
    let (s, c) = angle.sin_cos();
    let (o, l) = (T::zero(), T::one());
    [[c, o, s], [o, l, o], [-s, o, c]]
}

/// The rotation through `angle` about ē_3.
#[inline]
pub(crate) fn about_e3<T: Scalar>(angle: T) -> M3<T> {
    let (s, c) = angle.sin_cos();
    let (o, l) = (T::zero(), T::one());
    [[c, -s, o], [s, c, o], [o, o, l]]
}

/// The series (2.7) of [`Rotation::exp_series`](crate::Rotation::exp_series),
/// summed to `terms` terms.
pub(crate) fn exp_series<T: Scalar>(rotation_vector: &V3<T>, terms: u32) -> M3<T> {
    use crate::impls::matrix;
    let generator = tilde(rotation_vector);
    let mut term = identity();
    let mut sum = matrix::filled(T::zero());
    for n in 0..terms {
        sum = matrix::add(sum, term);
        term = matrix::div(
            mul(&term, &generator),
            T::from(n + 1).unwrap_or_else(T::nan),
        );
    }
    sum
}

/// I + ϑã (2.20).
#[inline]
pub(crate) fn first_order<T: Scalar>(rotation_vector: &V3<T>) -> M3<T> {
    crate::impls::matrix::add(identity(), tilde(rotation_vector))
}

#[cfg(test)]
mod tests {
    use super::{well_scaled, well_scaled_branch_free};

    /// The two comparisons, joined either way, agree with the definition,
    /// lower < x ≤ MAX, at each end and beyond it, ∞ and NaN included.
    fn agrees_with_the_definition<T: crate::Scalar + core::fmt::Display>() {
        let lower = T::min_positive_value() / T::epsilon();
        let (max, eps) = (T::max_value(), T::epsilon());
        let one = T::one();
        let cases = [
            T::zero(),
            T::min_positive_value() * eps,
            T::min_positive_value(),
            lower * (one - eps),
            lower,
            lower * (one + eps),
            one,
            max * (one - eps),
            max,
            T::infinity(),
            T::nan(),
        ];
        for x in cases {
            assert_eq!(well_scaled(x), x > lower && x <= max, "{x}");
            assert_eq!(well_scaled_branch_free(x), well_scaled(x), "{x}");
        }
    }

    #[test]
    fn well_scaled_agrees_with_the_definition() {
        agrees_with_the_definition::<f64>();
        agrees_with_the_definition::<f32>();
    }
}
