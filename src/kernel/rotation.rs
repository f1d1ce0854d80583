//! Rotations about an axis: the Rodrigues formula (2.1)–(2.5), (2.9), the
//! exponential map (2.6)–(2.8) and their inverses, on matrices stored by
//! columns.

use super::error::{AxisAngleError, NormalizeError};
use super::matrix::{self, M3};
use super::quaternion;
use super::scalar::{lit, Scalar};
use super::vector::{self, V3};

/// R̄ = I + sin ϑ ã + (1 − cos ϑ) ã·ã (2.3) for any non-zero finite axis and
/// finite angle: the checks, then (2.9). Always inlined, so that a caller
/// who matches on the `Result` gets the matrix without a copy through
/// memory.
///
/// # Errors
/// [`AxisAngleError::ZeroAxis`], [`AxisAngleError::NonFiniteAxis`] or
/// [`AxisAngleError::NonFiniteAngle`].
#[inline(always)]
pub fn from_axis_angle<T: Scalar>(axis: V3<T>, angle: T) -> Result<M3<T>, AxisAngleError> {
    match vector::try_normalize(axis) {
        Ok(unit) => {
            // With a unit axis only a NaN or infinite angle gives a NaN
            // element (its sine and cosine are NaN, and every element
            // takes them in): one test of the result instead of one of the
            // angle before.
            let rows = rodrigues_rows(unit, angle);
            if rows[0][0].is_nan() {
                Err(AxisAngleError::NonFiniteAngle)
            } else {
                Ok(matrix::from_rows(rows))
            }
        }
        Err(_) if !angle.is_finite() => Err(AxisAngleError::NonFiniteAngle),
        Err(e) => Err(AxisAngleError::of_axis(e)),
    }
}

/// (2.9) for a unit axis `a` and a finite angle.
///
/// Each element is formed so that no large product is subtracted from a
/// number of similar size: sin ϑ, the versine 1 − cos ϑ and cos ϑ come from
/// one `sin_cos` of ϑ/2, the first two to a few ulps relative and cos ϑ to
/// within 1.25 ε absolute (c − s or c + s cancels near ϑ = ±π/2, so not
/// relative; the element bound is absolute), and a diagonal element
/// is cos ϑ + (1 − cos ϑ) aᵢ², which for ϑ ≤ π/2 adds two numbers ≥ 0; past
/// π/2 that form is kept for a small aᵢ and 1 − (1 − cos ϑ)(aⱼ² + aₖ²) taken
/// for a large one.
#[inline]
#[must_use]
pub fn rodrigues<T: Scalar>(a: V3<T>, angle: T) -> M3<T> {
    matrix::from_rows(rodrigues_rows(a, angle))
}

/// [`rodrigues`] by rows, as the paper prints (2.9). The functions here
/// work on these rows and change to columns at the end: the compiler
/// vectorises that order of the same operations best
/// (`benches/README.md`, "What changed", item 19).
#[inline]
fn rodrigues_rows<T: Scalar>(a: V3<T>, angle: T) -> M3<T> {
    // From the half angle: sin ϑ = 2sc, 1 − cos ϑ = 2s² (a few ulps
    // relative) and cos ϑ = (c − s)(c + s) (within 1.25 ε absolute; a factor
    // cancels near ±π/2), with no division and no branch on the way to the
    // elements.
    let (s, c) = (angle * lit(0.5)).sin_cos();
    let one = T::one();
    let two = one + one;
    let sin = two * s * c;
    let versine = two * s * s;
    let cos = (c - s) * (c + s);
    let [a1, a2, a3] = a;
    let squares = [a1 * a1, a2 * a2, a3 * a3];
    // For ϑ ≤ π/2 (1 − cos ϑ ≤ 1) both terms of cos ϑ + (1 − cos ϑ) aᵢ² are
    // ≥ 0, so that form cancels nothing for any aᵢ: one test instead of
    // three. (Written `!(v > 1)`, it compares with 1 in memory; a NaN takes
    // either form to NaN.)
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let diagonal = if !(versine > one) {
        squares.map(|x| cos + versine * x)
    } else {
        core::array::from_fn(|i| {
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            if squares[i] < lit(0.5) {
                cos + versine * squares[i]
            } else {
                one - versine * (squares[j] + squares[k])
            }
        })
    };
    let (s1, s2, s3) = (a1 * sin, a2 * sin, a3 * sin);
    let (v12, v13, v23) = (
        versine * (a1 * a2),
        versine * (a1 * a3),
        versine * (a2 * a3),
    );
    [
        [diagonal[0], v12 - s3, v13 + s2],
        [v12 + s3, diagonal[1], v23 - s1],
        [v13 - s2, v23 + s1, diagonal[2]],
    ]
}

/// e^{ũ} (2.8): ϑ = ‖ū‖ and ā = ū / ϑ, then (2.9).
///
/// The usual case, ū² a normal number well inside the range, takes the
/// norm once and divides by it; anything else (zero, tiny, huge, NaN,
/// infinite) goes the rescaling way of `try_normalize` and `norm`, in a
/// cold function that returns the whole matrix: joined at the matrix, not
/// at (ā, ϑ) before one call of `rodrigues`, which is faster
/// (`benches/README.md`). The zero vector gives I; NaN or infinite
/// elements, or a norm that overflows, a matrix of NaN.
#[inline(always)]
#[must_use]
pub fn exp<T: Scalar>(u: V3<T>) -> M3<T> {
    matrix::from_rows(exp_rows(u))
}

/// [`exp`] by rows.
#[inline(always)]
fn exp_rows<T: Scalar>(u: V3<T>) -> M3<T> {
    let n2 = vector::dot(&u, &u);
    if vector::well_scaled(n2) {
        let angle = n2.sqrt();
        return rodrigues_rows(u.map(|x| x / angle), angle);
    }
    exp_rescaled_rows(u[0], u[1], u[2])
}

#[cold]
#[inline(never)]
fn exp_rescaled_rows<T: Scalar>(u1: T, u2: T, u3: T) -> M3<T> {
    let u = [u1, u2, u3];
    match vector::try_normalize(u) {
        Ok(axis) => rodrigues_rows(axis, vector::norm(&u)),
        Err(NormalizeError::Zero) => matrix::identity(),
        Err(NormalizeError::NotFinite) => [[T::nan(); 3]; 3],
    }
}

/// The unit axis and the angle ϑ ∈ [0, π] of a rotation matrix, from its
/// Euler parameters ([`quaternion::from_matrix`]): ϑ = 2 atan2(‖q̄‖, q0),
/// ā = q̄ / ‖q̄‖ normalised as [`vector::try_normalize`] does, so that it is
/// a unit column even where q̄ is subnormal (ϑ below 10⁻³⁰⁷ in `f64`).
/// ē_1 and 0 for the identity; NaN for a matrix with a NaN or infinite
/// element.
#[must_use]
pub fn axis_angle<T: Scalar>(m: &M3<T>) -> (V3<T>, T) {
    let [q0, q1, q2, q3] = quaternion::from_matrix(m);
    let vector = [q1, q2, q3];
    let half_sin = vector::norm(&vector);
    let angle = lit::<T>(2.0) * half_sin.atan2(q0);
    match vector::try_normalize(vector) {
        Ok(axis) => (axis, angle),
        Err(NormalizeError::Zero) => ([T::one(), T::zero(), T::zero()], T::zero()),
        Err(NormalizeError::NotFinite) => ([T::nan(); 3], T::nan()),
    }
}

/// The rotation vector ϑā, ϑ ∈ [0, π]: the inverse of [`exp`].
#[must_use]
pub fn log<T: Scalar>(m: &M3<T>) -> V3<T> {
    let (axis, angle) = axis_angle(m);
    vector::scale(axis, angle)
}

/// The angle of R̄₁ · R̄₀ᵀ, the rotation that takes `from` to `to`.
#[must_use]
pub fn angle_to<T: Scalar>(from: &M3<T>, to: &M3<T>) -> T {
    axis_angle(&matrix::mul(to, &matrix::transpose(*from))).1
}

/// R̄(t) = e^{t·log(R̄₁·R̄₀ᵀ)} · R̄₀: the geodesic from `from` (t = 0) to
/// `to` (t = 1).
#[must_use]
pub fn slerp<T: Scalar>(from: &M3<T>, to: &M3<T>, t: T) -> M3<T> {
    let step = log(&matrix::mul(to, &matrix::transpose(*from)));
    matrix::mul(&exp(vector::scale(step, t)), from)
}
