//! Columns of three elements, `[T; 3]`: (1.2)–(1.8) on plain arrays.

use super::error::{AxisAngleError, NormalizeError};
use super::scalar::Scalar;

/// Three elements x1, x2, x3.
pub type V3<T> = [T; 3];

/// x̲ · ū = x1 u1 + x2 u2 + x3 u3 (1.5b).
#[inline]
#[must_use]
pub fn dot<T: Scalar>(a: &V3<T>, b: &V3<T>) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// x̄ × ū (1.7a).
#[inline]
#[must_use]
pub fn cross<T: Scalar>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `f` of each pair of elements.
#[inline]
#[must_use]
pub fn zip<T: Copy, const N: usize>(a: [T; N], b: [T; N], f: impl Fn(T, T) -> T) -> [T; N] {
    core::array::from_fn(|i| f(a[i], b[i]))
}

/// a + b
#[inline]
#[must_use]
pub fn add<T: Scalar>(a: V3<T>, b: V3<T>) -> V3<T> {
    zip(a, b, |a, b| a + b)
}

/// a − b
#[inline]
#[must_use]
pub fn sub<T: Scalar>(a: V3<T>, b: V3<T>) -> V3<T> {
    zip(a, b, |a, b| a - b)
}

/// −a
#[inline]
#[must_use]
pub fn neg<T: Scalar>(a: V3<T>) -> V3<T> {
    a.map(|a| -a)
}

/// a · k
#[inline]
#[must_use]
pub fn scale<T: Scalar>(a: V3<T>, k: T) -> V3<T> {
    a.map(|x| x * k)
}

/// a / k
#[inline]
#[must_use]
pub fn div<T: Scalar>(a: V3<T>, k: T) -> V3<T> {
    a.map(|a| a / k)
}

/// (1 − t) a + t b, exact at both ends (not a + t(b − a), which can miss b
/// at t = 1).
#[inline]
#[must_use]
pub fn lerp<T: Scalar>(a: V3<T>, b: V3<T>, t: T) -> V3<T> {
    let s = T::one() - t;
    core::array::from_fn(|i| s * a[i] + t * b[i])
}

/// Every element `x`.
#[inline]
#[must_use]
pub fn filled<T: Copy>(x: T) -> V3<T> {
    [x; 3]
}

/// True when every element is finite.
#[inline]
#[must_use]
pub fn is_finite<T: Scalar>(a: &V3<T>) -> bool {
    a.iter().all(|x| x.is_finite())
}

/// max |xᵢ|: the scale by which the rescaling paths divide.
#[inline]
#[must_use]
pub fn largest_abs<'a, T: Scalar + 'a>(xs: impl IntoIterator<Item = &'a T>) -> T {
    xs.into_iter().fold(T::zero(), |m, x| m.max(x.abs()))
}

/// Whether a sum of squares is a normal number well inside the range, so
/// that dividing by its square root loses nothing: the test of every fast
/// path that normalises (`try_normalize`, `exp`, the Euler parameters').
#[inline]
#[must_use]
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn well_scaled<T: Scalar>(squares: T) -> bool {
    // `!(x > max)` rather than `x <= max`: the first test has already failed
    // NaN, and this form compares with the constant in memory.
    squares > T::min_positive_value() / T::epsilon() && !(squares > T::max_value())
}

/// [`well_scaled`] with both comparisons always made and joined by `&`, not
/// `&&`: no branch, so that a loop of it vectorises.
#[inline]
#[must_use]
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn well_scaled_branch_free<T: Scalar>(squares: T) -> bool {
    (squares > T::min_positive_value() / T::epsilon()) & !(squares > T::max_value())
}

/// ‖x̄‖ = √(x̲ · x̄) (1.4b): √(x²) when x² is [`well_scaled`], else rescaled
/// first. NaN in, NaN out; an infinite element gives infinity.
#[inline]
#[must_use]
pub fn norm<T: Scalar>(c: &V3<T>) -> T {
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
    let scaled = div(*c, m);
    let n = m * dot(&scaled, &scaled).sqrt();
    if n.is_finite() {
        return n;
    }
    norm_near_overflow(&scaled, m)
}

/// m · ‖s̄‖ for finite elements whose plain product m · √(s̲ · s̄) rounded
/// to infinity: within rounding of the largest finite number, that product
/// can overflow although the norm does not. Here √(s̲ · s̄) is carried as
/// hi + lo (the squares and their sum compensated, the square root's
/// residual by a fused multiply-add) and multiplied at half scale, so the
/// result is infinite only if the norm itself rounds beyond the largest
/// finite number.
#[cold]
fn norm_near_overflow<T: Scalar>(s: &V3<T>, m: T) -> T {
    // Two-sum and two-product written out: `compensated` builds on this
    // module, and using it here would close an import cycle.
    let (mut hi, mut lo) = (T::zero(), T::zero());
    for x in s {
        let square = *x * *x;
        let square_error = x.mul_add(*x, -square);
        let sum = hi + square;
        let back = sum - hi;
        lo = lo + ((hi - (sum - back)) + (square - back)) + square_error;
        hi = sum;
    }
    let d = hi + lo;
    let d_lo = lo - (d - hi);
    let r = d.sqrt();
    let r_lo = ((-r).mul_add(r, d) + d_lo) / (r + r);
    let half = m / (T::one() + T::one());
    let p = half * r;
    let p_lo = half.mul_add(r, -p) + half * r_lo;
    (p + p_lo) * (T::one() + T::one())
}

/// x̄ / ‖x̄‖: the usual case, x² a normal number well inside the range, as
/// x̄ / √(x²), which loses nothing; anything else rescaled first.
///
/// # Errors
/// [`NormalizeError::NotFinite`] or [`NormalizeError::Zero`].
#[inline]
pub fn try_normalize<T: Scalar>(c: V3<T>) -> Result<V3<T>, NormalizeError> {
    let n2 = dot(&c, &c);
    if well_scaled(n2) {
        return Ok(div(c, n2.sqrt()));
    }
    try_normalize_rescaled(c)
}

/// The rescaling path of [`try_normalize`]: inlined, not `#[cold]`, because
/// a call would return its `Result` through memory and the fast path would
/// pay for that merge.
#[inline(always)]
fn try_normalize_rescaled<T: Scalar>(c: V3<T>) -> Result<V3<T>, NormalizeError> {
    if !is_finite(&c) {
        return Err(NormalizeError::NotFinite);
    }
    let m = largest_abs(&c);
    if m == T::zero() {
        return Err(NormalizeError::Zero);
    }
    let scaled = div(c, m);
    Ok(div(scaled, norm(&scaled)))
}

/// The first pass of a batch normalisation: x̄ / √(x²) without a branch,
/// and whether x² was [`well_scaled`] (if not, redo the column with
/// [`try_normalize`]).
#[inline(always)]
#[must_use]
pub fn normalize_unchecked<T: Scalar>(c: V3<T>) -> (V3<T>, bool) {
    let n2 = dot(&c, &c);
    (div(c, n2.sqrt()), well_scaled_branch_free(n2))
}

/// The unit axis of a rotation through a finite `angle`.
///
/// # Errors
/// [`AxisAngleError::NonFiniteAngle`] first, then the axis's.
#[inline]
pub fn unit_axis<T: Scalar>(axis: V3<T>, angle: T) -> Result<V3<T>, AxisAngleError> {
    if !angle.is_finite() {
        return Err(AxisAngleError::NonFiniteAngle);
    }
    try_normalize(axis).map_err(AxisAngleError::of_axis)
}

#[cfg(test)]
mod tests {
    use super::{well_scaled, well_scaled_branch_free};

    /// The two comparisons, joined either way, agree with the definition,
    /// lower < x ≤ MAX, at each end and beyond it, ∞ and NaN included.
    fn agrees_with_the_definition<T: super::Scalar + core::fmt::Display>() {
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
