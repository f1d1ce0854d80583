//! The checks that make a matrix a rotation: finite, orthonormal (1.12),
//! (1.15), of determinant +1; and the repair of a matrix that has drifted
//! from them, the orthogonal factor of the polar decomposition.
//!
//! Matrices are stored by columns ([`matrix`](super::matrix)).

use super::error::RotationMatrixError;
use super::matrix::{self, M3};
use super::scalar::{exponent, lit, times_power_of_two, Scalar};

/// max |(M·Mᵀ − I)_ij|: how far the rows of M are from orthonormal.
#[must_use]
pub fn orthonormality_error<T: Scalar>(m: &M3<T>) -> T {
    // M·Mᵀ is symmetric to the bit (each element's products commute), so
    // reading it by rows or by columns visits the same numbers in turn.
    let gram = matrix::mul(m, &matrix::transpose(*m));
    let identity = matrix::identity::<T>();
    let mut worst = T::zero();
    for i in 0..3 {
        for j in 0..3 {
            let d = (gram[j][i] - identity[j][i]).abs();
            if not_within(d, worst) {
                worst = d;
            }
        }
    }
    worst
}

/// Checks that M is a rotation within `tolerance`: every element finite,
/// max |(M·Mᵀ − I)_ij| ≤ tolerance, |det M − 1| ≤ 2 · tolerance.
///
/// # Errors
/// The first check that fails, with its amounts.
pub fn check<T: Scalar>(m: &M3<T>, tolerance: T) -> Result<(), RotationMatrixError<T>> {
    check_finite(m)?;
    let deviation = orthonormality_error(m);
    if not_within(deviation, tolerance) {
        return Err(RotationMatrixError::NotOrthonormal {
            deviation,
            tolerance,
        });
    }
    let determinant = matrix::det(m);
    let det_tolerance = tolerance + tolerance;
    if not_within((determinant - T::one()).abs(), det_tolerance) {
        return Err(RotationMatrixError::NotProper {
            determinant,
            tolerance: det_tolerance,
        });
    }
    Ok(())
}

/// The Frobenius norm, computed without overflow for finite entries; the
/// squares summed by rows.
#[must_use]
pub fn frobenius<T: Scalar>(m: &M3<T>) -> T {
    let scale = matrix::largest_abs(m);
    if scale == T::zero() || !scale.is_finite() {
        return scale;
    }
    let mut sum = T::zero();
    for i in 0..3 {
        for column in m {
            let x = column[i] / scale;
            sum = sum + x * x;
        }
    }
    scale * sum.sqrt()
}

/// The rotation nearest to M in the Frobenius norm: the orthogonal factor
/// of the polar decomposition M = Q·H, by Newton's iteration
/// Q ← ½(γQ + γ⁻¹Q⁻ᵀ) with Higham's scaling γ (Higham 1986, "Computing the
/// polar decomposition — with applications", SIAM J. Sci. Stat. Comput. 7),
/// checked by [`check`] with `tolerance` at the end.
///
/// # Errors
/// [`RotationMatrixError::NotFinite`] for a NaN or infinite element,
/// [`RotationMatrixError::Degenerate`] for a matrix whose determinant is not
/// positive beyond its rounding error.
pub fn nearest_rotation<T: Scalar>(
    m: &M3<T>,
    tolerance: T,
) -> Result<M3<T>, RotationMatrixError<T>> {
    check_finite(m)?;
    let largest = matrix::largest_abs(m);
    if largest == T::zero() {
        return Err(RotationMatrixError::Degenerate {
            determinant: T::zero(),
        });
    }
    // The polar factor does not depend on the scale: scaled by the power of
    // two that brings the largest element into [1, 2), exactly, so that no
    // product below overflows or underflows and the answer is the same at
    // every scale (the iteration starts from M/‖M‖, the same bits either
    // way).
    let start = scaled_by_power_of_two(m, largest);
    if !clearly_positive(&start) {
        return Err(RotationMatrixError::Degenerate {
            determinant: matrix::det(m),
        });
    }
    let size = frobenius(&start);
    let half: T = lit(0.5);
    let mut q = matrix::map(start, |x| x / size);
    let mut scaling = true;
    for _ in 0..64 {
        if scaling {
            // γ·q below does not depend on q's scale; this keeps det q in
            // range when q is far from orthonormal (diag(1, 1, 10⁻³⁰⁰)).
            let largest = matrix::largest_abs(&q);
            if !in_range(largest) {
                q = matrix::map(q, |x| x / largest);
            }
        }
        let inverse_t = accurate_inverse_transpose(&q);
        let gamma = if scaling {
            (frobenius(&inverse_t) / frobenius(&q)).sqrt()
        } else {
            T::one()
        };
        let next = matrix::zip(q, inverse_t, |a, b| half * (gamma * a + b / gamma));
        let step = frobenius(&matrix::zip(next, q, |a, b| a - b));
        q = next;
        if step < lit(1e-2) {
            scaling = false;
        }
        // Quadratic convergence: a step this small means the next is at the
        // rounding level, so one more iteration finishes.
        if step <= T::epsilon().sqrt() * lit(1e-2) {
            let inverse_t = accurate_inverse_transpose(&q);
            q = matrix::zip(q, inverse_t, |a, b| half * (a + b));
            break;
        }
    }
    if check(&q, tolerance).is_ok() {
        return Ok(q);
    }
    // So ill-conditioned (σ_min/σ_max near ε or below) that the iteration
    // lost the orientation or overflowed: the rotation that maximises
    // tr(Qᵀ M), which for det M > 0 is the same polar factor, from the
    // quaternion eigenvector, which always gives a rotation.
    let q = maximum_trace_rotation(&start);
    check(&q, tolerance)?;
    Ok(q)
}

/// The rotation Q that maximises tr(Qᵀ M) = q̲ K q over unit quaternions q,
/// with K = [[t, −ā^T], [−ā, M + Mᵀ − t I]], t = tr M and
/// ā = (M₂₃ − M₃₂, M₃₁ − M₁₃, M₁₂ − M₂₁) (Horn 1987, "Closed-form solution of
/// absolute orientation using unit quaternions", JOSA A 4(4); Bar-Itzhack
/// 2000, "New method for extracting the quaternion from a rotation
/// matrix", J. Guidance 23(6)): E(q) for the top eigenvector of K.
#[must_use]
pub fn maximum_trace_rotation<T: Scalar>(m: &M3<T>) -> M3<T> {
    let k = super::eigen::trace_form(m);
    let q = super::eigen::top_eigenvector(&k);
    let norm = super::quaternion::dot4(&q, &q).sqrt();
    super::quaternion::to_matrix(&q.map(|x| x / norm))
}

/// M⁻ᵀ = cofactor(M) / det M with every cofactor to within an ulp or so of
/// itself (compensated 2×2 minors): plain minors of two nearly parallel
/// columns cancel to an absolute error of ε·|a|·|b|, which tilts even the
/// direction in which M is well determined.
fn accurate_inverse_transpose<T: Scalar>(m: &M3<T>) -> M3<T> {
    let c = [
        super::compensated::cross(&m[1], &m[2]),
        super::compensated::cross(&m[2], &m[0]),
        super::compensated::cross(&m[0], &m[1]),
    ];
    let det = m[0][0] * c[0][0] + m[0][1] * c[0][1] + m[0][2] * c[0][2];
    matrix::map(c, |c| c / det)
}

/// One Newton step towards the orthogonal polar factor, ½(M + M⁻ᵀ): it
/// removes a drift from orthonormal to first order and changes a rotation
/// by no more than rounding. It commutes with the transpose, so it works
/// on either storage.
#[inline]
#[must_use]
pub fn polar_step<T: Scalar>(m: &M3<T>) -> M3<T> {
    newton_average(m, &inverse_transpose(m))
}

/// M⁻ᵀ = cofactor(M) · (1 / det M): one division, not nine.
#[inline(always)]
#[must_use]
pub fn inverse_transpose<T: Scalar>(m: &M3<T>) -> M3<T> {
    let c = matrix::cofactor(m);
    // det M expanded on the cofactors at hand, along the array's second
    // element of each triple: any line would do; this one vectorises best.
    let det = m[0][1] * c[0][1] + m[1][1] * c[1][1] + m[2][1] * c[2][1];
    let inverse_det = T::one() / det;
    matrix::map(c, |c| c * inverse_det)
}

/// ½(M + M⁻ᵀ), given M⁻ᵀ.
#[inline(always)]
#[must_use]
pub fn newton_average<T: Scalar>(m: &M3<T>, inverse_t: &M3<T>) -> M3<T> {
    matrix::zip(*m, *inverse_t, |a, b| lit::<T>(0.5) * (a + b))
}

/// M · 2⁻ᵏ with 2ᵏ ≤ `largest` < 2ᵏ⁺¹: exact, since only exponents change
/// (an element below 2⁻¹⁰²² of the largest may round, which no polar
/// factor notices).
fn scaled_by_power_of_two<T: Scalar>(m: &M3<T>, largest: T) -> M3<T> {
    let k = exponent(largest);
    matrix::map(*m, |x| times_power_of_two(x, -k))
}

/// Whether a product of three elements of at most `largest` stays well
/// inside the range: largest³ neither overflows nor comes near the
/// subnormals.
fn in_range<T: Scalar>(largest: T) -> bool {
    let sixteen: T = lit(16.0);
    largest < T::max_value().cbrt() / sixteen && largest > T::min_positive_value().cbrt() * sixteen
}

/// Whether det M is positive beyond its own rounding error. The
/// determinant m̲₁ · (m̲₂ × m̲₃) is a sum of six products of three elements;
/// each is rounded a few times, so the computed sum is within about
/// 5u = 2.5 ε of the exact one times the sum of the products' magnitudes
/// (Higham 2002, "Accuracy and Stability of Numerical Algorithms", 3.1).
/// Below 8 ε times that sum the sign is noise. Relative to its largest
/// element L, det M must also be at least the smallest normal number
/// (det M ≥ MIN_POSITIVE · L³), which keeps the iteration's inverse finite.
fn clearly_positive<T: Scalar>(m: &M3<T>) -> bool {
    let determinant = matrix::det(m);
    // |m_ij|, read by rows.
    let a = |i: usize, j: usize| m[j][i].abs();
    let magnitude = a(0, 0) * (a(1, 1) * a(2, 2) + a(1, 2) * a(2, 1))
        + a(0, 1) * (a(1, 2) * a(2, 0) + a(1, 0) * a(2, 2))
        + a(0, 2) * (a(1, 0) * a(2, 1) + a(1, 1) * a(2, 0));
    let largest = matrix::largest_abs(m);
    determinant > lit::<T>(8.0) * T::epsilon() * magnitude
        && determinant >= T::min_positive_value() * largest * largest * largest
}

/// True when `x > limit` or either is NaN: a NaN never passes a check.
#[must_use]
pub fn not_within<T: PartialOrd>(x: T, limit: T) -> bool {
    !matches!(
        x.partial_cmp(&limit),
        Some(core::cmp::Ordering::Less | core::cmp::Ordering::Equal)
    )
}

/// The first element, by rows, that is NaN or infinite.
fn check_finite<T: Scalar>(m: &M3<T>) -> Result<(), RotationMatrixError<T>> {
    for row in 0..3 {
        if let Some(column) = matrix::row(m, row).iter().position(|x| !x.is_finite()) {
            return Err(RotationMatrixError::NotFinite { row, column });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::quaternion;
    use crate::kernel::scalar::default_tolerance;

    /// For M = Q · H with H symmetric positive definite, the maximum-trace
    /// rotation is Q, the polar factor: checked against Q itself on
    /// rotations times diagonal and full H.
    #[test]
    fn maximum_trace_rotation_is_the_polar_factor() {
        let mut seed = 1u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for _ in 0..2000 {
            let q = [next(), next(), next(), next()];
            let n = quaternion::dot4(&q, &q).sqrt();
            let rotation = quaternion::to_matrix(&q.map(|x| x / n));
            let g: M3<f64> = core::array::from_fn(|_| core::array::from_fn(|_| next()));
            // H = GᵀG + I/2: symmetric positive definite.
            let h = matrix::add(
                matrix::mul(&matrix::transpose(g), &g),
                matrix::scale(matrix::identity(), 0.5),
            );
            let m = matrix::mul(&rotation, &h);
            let found = maximum_trace_rotation(&m);
            let worst = (0..9).fold(0.0f64, |w, k| {
                w.max((found[k / 3][k % 3] - rotation[k / 3][k % 3]).abs())
            });
            assert!(worst <= 64.0 * f64::EPSILON, "{worst:e}");
            let newton = nearest_rotation(&m, default_tolerance()).unwrap();
            let apart = (0..9).fold(0.0f64, |w, k| {
                w.max((found[k / 3][k % 3] - newton[k / 3][k % 3]).abs())
            });
            assert!(apart <= 64.0 * f64::EPSILON, "{apart:e}");
        }
    }
}
