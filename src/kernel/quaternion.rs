//! Unit quaternions (Euler parameters) `[q0, q1, q2, q3]`, scalar first:
//! (4.2)–(4.14) on plain arrays.

use super::error::{AxisAngleError, EulerParametersError};
use super::matrix::M3;
use super::scalar::{default_tolerance, lit, Scalar};
use super::vector::{self, V3};

/// Four elements `[q0, q1, q2, q3]`, scalar first.
pub type Q4<T> = [T; 4];

/// The unit quaternion of a rotation matrix, with q0 ≥ 0.
///
/// The parameter selection of (4.8)–(4.11): one of the four columns of
/// (4.8)–(4.9), 4q_i·[q0, q1, q2, q3], is used, and its diagonal entry
/// 4q_i² must be large. The paper takes the largest of the four (Shepperd
/// 1978, "Quaternion from rotation matrix", J. Guidance and Control 1(3)),
/// which costs three comparisons; here two comparisons of the diagonal pick
/// a column whose 4q_i² is at least 1 (Day 2015, "Converting a rotation
/// matrix to a quaternion", Insomniac Games), and so q_i² ≥ 1/4, the bound
/// the largest also has. The column is normalised as a whole, as Markley
/// ("Unit quaternion from rotation matrix", J. Guidance, Control, and
/// Dynamics 31(2), 2008) does, so the result has unit norm even when the
/// matrix has drifted a little from orthonormal.
#[must_use]
pub fn from_matrix<T: Scalar>(m: &M3<T>) -> Q4<T> {
    from_matrix_signed(m, |q| if q[0] < T::zero() { q.map(|c| -c) } else { q })
}

/// [`from_matrix`] in the canonical sign: one choice of sign, not the
/// q0 ≥ 0 of `from_matrix` and then [`canonical`]'s (the same bits).
#[must_use]
pub fn from_matrix_canonical<T: Scalar>(m: &M3<T>) -> Q4<T> {
    from_matrix_signed(m, canonical)
}

/// [`from_matrix`] with `sign` choosing the sign of the result (4.7). The
/// column of 4q0² is chosen when E_33 > 0 and E_11 + E_22 ≥ 0, so that
/// 4q0² = 1 + E_11 + E_22 + E_33 > 1: it comes out with q0 > 0, which both
/// sign rules keep, and only the other three columns are passed to `sign`.
#[inline(always)]
fn from_matrix_signed<T: Scalar>(columns: &M3<T>, sign: impl Fn(Q4<T>) -> Q4<T>) -> Q4<T> {
    // E_{i+1, j+1}, read from the column storage.
    let m = |i: usize, j: usize| columns[j][i];
    let one = T::one();
    let column = if m(2, 2) <= T::zero() {
        if m(0, 0) >= m(1, 1) {
            [
                m(2, 1) - m(1, 2),
                one + m(0, 0) - m(1, 1) - m(2, 2),
                m(0, 1) + m(1, 0),
                m(0, 2) + m(2, 0),
            ]
        } else {
            [
                m(0, 2) - m(2, 0),
                m(0, 1) + m(1, 0),
                one - m(0, 0) + m(1, 1) - m(2, 2),
                m(1, 2) + m(2, 1),
            ]
        }
    } else if m(0, 0) + m(1, 1) >= T::zero() {
        return unit([
            one + (m(0, 0) + m(1, 1)) + m(2, 2),
            m(2, 1) - m(1, 2),
            m(0, 2) - m(2, 0),
            m(1, 0) - m(0, 1),
        ]);
    } else {
        [
            m(1, 0) - m(0, 1),
            m(0, 2) + m(2, 0),
            m(1, 2) + m(2, 1),
            one - m(0, 0) - m(1, 1) + m(2, 2),
        ]
    };
    sign(unit(column))
}

/// The chosen column over its Euclidean norm. No element is zero-scaled:
/// the column's diagonal entry is at least 1. The squares are summed in
/// pairs, (c0² + c1²) + (c2² + c3²), which the compiler does two at a time.
#[inline(always)]
fn unit<T: Scalar>(c: Q4<T>) -> Q4<T> {
    let norm = ((c[0] * c[0] + c[1] * c[1]) + (c[2] * c[2] + c[3] * c[3])).sqrt();
    c.map(|x| x / norm)
}

/// E(q/‖q‖) (4.3) in the homogeneous element form of (4.5) over q·q:
/// E_ii = (q0² + q_i² − q_j² − q_k²)/q·q and E_ij = 2(q_i q_j ∓ q0 q_k)/q·q,
/// by columns. Exact for parameters of any norm, so that parameters
/// normalised in floating point (q·q a few ε from 1) lose nothing to it;
/// for unit q it is (4.5) as the paper prints it. (The other diagonal,
/// 1 − 2(q_j² + q_k²), equals this only for unit q, and rounds worse.)
/// The squares are formed once and give q·q too; the doublings 2q_i are
/// exact.
#[inline]
#[must_use]
pub fn to_matrix<T: Scalar>(q: &Q4<T>) -> M3<T> {
    let [q0, q1, q2, q3] = *q;
    let (ww, xx, yy, zz) = (q0 * q0, q1 * q1, q2 * q2, q3 * q3);
    let c = T::one() / ((ww + xx) + (yy + zz));
    let (d1, d2, d3) = (q1 + q1, q2 + q2, q3 + q3);
    let (xy, xz, yz) = (q1 * d2, q1 * d3, q2 * d3);
    let (wx, wy, wz) = (q0 * d1, q0 * d2, q0 * d3);
    [
        [((ww + xx) - (yy + zz)) * c, (xy + wz) * c, (xz - wy) * c],
        [(xy - wz) * c, ((ww + yy) - (xx + zz)) * c, (yz + wx) * c],
        [(xz + wy) * c, (yz - wx) * c, ((ww + zz) - (xx + yy)) * c],
    ]
}

/// a · b over four elements.
#[inline]
#[must_use]
pub fn dot4<T: Scalar>(a: &Q4<T>, b: &Q4<T>) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

/// The identity (1, 0̄).
#[inline]
#[must_use]
pub fn identity<T: Scalar>() -> Q4<T> {
    let o = T::zero();
    [T::one(), o, o, o]
}

/// Finite, and of unit norm within the default tolerance (4.6).
///
/// # Errors
/// [`EulerParametersError::NotFinite`] or [`EulerParametersError::NotUnit`].
pub fn check_unit<T: Scalar>(q: &Q4<T>) -> Result<(), EulerParametersError<T>> {
    if let Some(index) = q.iter().position(|x| !x.is_finite()) {
        return Err(EulerParametersError::NotFinite { index });
    }
    let deviation = dot4(q, q) - T::one();
    let tolerance = default_tolerance();
    if deviation.abs() > tolerance {
        return Err(EulerParametersError::NotUnit {
            deviation,
            tolerance,
        });
    }
    Ok(())
}

/// `[q0, q1, q2, q3]` from `[q1, q2, q3, q0]`, checked by [`check_unit`].
///
/// # Errors
/// As `check_unit`, with `index` in the order given.
pub fn from_xyzw<T: Scalar>(xyzw: Q4<T>) -> Result<Q4<T>, EulerParametersError<T>> {
    // Checked here, in the order given, so that `index` is the first
    // offending component of `xyzw` (not of the reordered array).
    if let Some(index) = xyzw.iter().position(|x| !x.is_finite()) {
        return Err(EulerParametersError::NotFinite { index });
    }
    let [x, y, z, w] = xyzw;
    let q = [w, x, y, z];
    check_unit(&q)?;
    Ok(q)
}

/// `q`, already checked to be within the tolerance of unit, divided by its
/// norm if q0² + q̲·q̄ is more than 4 ε from 1.
#[must_use]
pub fn nearly_unit<T: Scalar>(q: Q4<T>) -> Q4<T> {
    let n2 = dot4(&q, &q);
    if (n2 - T::one()).abs() <= lit::<T>(4.0) * T::epsilon() {
        return q;
    }
    let norm = n2.sqrt();
    q.map(|x| x / norm)
}

/// q / ‖q‖: directly when q·q is well scaled, else rescaled by max |q_i|.
/// The sign is kept.
///
/// # Errors
/// [`EulerParametersError::NotFinite`] or [`EulerParametersError::Zero`].
pub fn normalize<T: Scalar>(q: Q4<T>) -> Result<Q4<T>, EulerParametersError<T>> {
    let n2 = dot4(&q, &q);
    if vector::well_scaled(n2) {
        let norm = n2.sqrt();
        return Ok(q.map(|x| x / norm));
    }
    normalize_rescaled(q)
}

#[cold]
fn normalize_rescaled<T: Scalar>(q: Q4<T>) -> Result<Q4<T>, EulerParametersError<T>> {
    if let Some(index) = q.iter().position(|x| !x.is_finite()) {
        return Err(EulerParametersError::NotFinite { index });
    }
    let scale = vector::largest_abs(&q);
    if scale == T::zero() {
        return Err(EulerParametersError::Zero);
    }
    let scaled = q.map(|x| x / scale);
    let norm = dot4(&scaled, &scaled).sqrt();
    Ok(scaled.map(|x| x / norm))
}

/// q0 = cos(ϑ/2), q̄ = sin(ϑ/2) ā (4.2) for any non-zero finite axis,
/// canonical.
///
/// # Errors
/// As [`vector::unit_axis`].
pub fn from_axis_angle<T: Scalar>(axis: V3<T>, angle: T) -> Result<Q4<T>, AxisAngleError> {
    let a = vector::unit_axis(axis, angle)?;
    let (sin, cos) = (angle * lit(0.5)).sin_cos();
    let [a1, a2, a3] = a;
    Ok(canonical([cos, sin * a1, sin * a2, sin * a3]))
}

/// (cos(ϑ/2), (sin(ϑ/2) / ϑ) ū) with ϑ = ‖ū‖, q0 ≥ 0.
///
/// # Errors
/// [`AxisAngleError::NonFiniteRotationVector`].
#[inline]
pub fn from_rotation_vector<T: Scalar>(u: V3<T>) -> Result<Q4<T>, AxisAngleError> {
    // Both ways meet in (cos ϑ/2, sin(ϑ/2)/ϑ), two scalars in registers,
    // not in two finished arrays, which would meet in memory.
    let n2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    let (cos, k) = if vector::well_scaled(n2) {
        let angle = n2.sqrt();
        let (sin, cos) = (angle * lit(0.5)).sin_cos();
        (cos, sin / angle)
    } else {
        match half_angle_rescaled(u)? {
            Rescaled::HalfAngle(cos, k) => (cos, k),
            Rescaled::Parameters(q) => return Ok(q),
        }
    };
    Ok(half_angle_parameters(u, cos, k))
}

/// [cos, k ū], negated when cos < 0 (ϑ > π) so that q0 ≥ 0. cos(ϑ/2) is
/// never exactly zero for a finite ϑ, so q0 alone decides the sign.
#[inline]
fn half_angle_parameters<T: Scalar>(u: V3<T>, cos: T, k: T) -> Q4<T> {
    let k = if cos < T::zero() { -k } else { k };
    [cos.abs(), k * u[0], k * u[1], k * u[2]]
}

/// What the rare way gives: (cos ϑ/2, sin(ϑ/2)/ϑ) as the usual way does,
/// or the finished parameters where sin(ϑ/2)/ϑ would be subnormal.
enum Rescaled<T> {
    HalfAngle(T, T),
    Parameters(Q4<T>),
}

/// (cos ϑ/2, sin(ϑ/2)/ϑ) for a rotation vector that is zero, tiny, huge or
/// not finite. Beyond ϑ = 1/(the smallest normal number), 2¹⁰²² in `f64`,
/// sin(ϑ/2)/ϑ is subnormal and k ū would lose its last bits: there the
/// parameters are sin(ϑ/2) (ū/ϑ), the axis first.
#[cold]
fn half_angle_rescaled<T: Scalar>(u: V3<T>) -> Result<Rescaled<T>, AxisAngleError> {
    let angle = vector::norm(&u);
    if !angle.is_finite() {
        return Err(AxisAngleError::NonFiniteRotationVector);
    }
    if angle < T::epsilon().sqrt() {
        // sin(ϑ/2)/ϑ = ½ (1 − ϑ²/24 + …) is ½ to the last bit here, and ϑ/2
        // itself could lose the last bit of a subnormal ϑ.
        return Ok(Rescaled::HalfAngle(T::one(), lit(0.5)));
    }
    let (sin, cos) = (angle * lit(0.5)).sin_cos();
    if angle > T::one() / T::min_positive_value() {
        let axis = u.map(|x| x / angle);
        return Ok(Rescaled::Parameters(half_angle_parameters(axis, cos, sin)));
    }
    Ok(Rescaled::HalfAngle(cos, sin / angle))
}

/// The canonical sign (4.7): q0 > 0, or for a half turn the first non-zero
/// of q1, q2, q3 positive.
#[inline]
#[must_use]
pub fn canonical<T: Scalar>(q: Q4<T>) -> Q4<T> {
    // One comparison of q0 decides the usual case.
    if q[0] > T::zero() {
        return q;
    }
    if q[0] < T::zero() {
        return q.map(|c| -c);
    }
    let leading = q.iter().copied().find(|x| *x != T::zero());
    match leading {
        Some(x) if x < T::zero() => q.map(|c| -c),
        _ => q,
    }
}

/// The conjugate (q0, −q̄) (4.4).
#[inline]
#[must_use]
pub fn conjugate<T: Scalar>(q: &Q4<T>) -> Q4<T> {
    let [q0, q1, q2, q3] = *q;
    [q0, -q1, -q2, -q3]
}

/// The Hamilton product a ⊗ b, each element summed over the elements of b
/// in the order b0, b1, b3, b2: of the orders measured, the one whose
/// vector code keeps a chain of products short whichever operand the chain
/// runs through (`benches/README.md`).
#[inline]
#[must_use]
pub fn hamilton<T: Scalar>(a: &Q4<T>, b: &Q4<T>) -> Q4<T> {
    let [a0, a1, a2, a3] = *a;
    let [b0, b1, b2, b3] = *b;
    [
        b0 * a0 - b1 * a1 - b3 * a3 - b2 * a2,
        b0 * a1 + b1 * a0 + b3 * a2 - b2 * a3,
        b0 * a2 + b1 * a3 - b3 * a1 + b2 * a0,
        b0 * a3 - b1 * a2 + b3 * a0 + b2 * a1,
    ]
}

/// E(q/‖q‖) · x̄: [`to_matrix`] applied to x̄, the accurate way for
/// parameters of any norm (the form x̄ + 2q0 (q̄ × x̄) + 2 q̄ × (q̄ × x̄)
/// assumes q·q = 1 and costs half; for parameters normalised in `f64` it
/// was twice as far from the exact rotation, `benches/README.md`).
#[inline]
#[must_use]
pub fn rotate<T: Scalar>(q: &Q4<T>, x: &V3<T>) -> V3<T> {
    super::matrix::mul_vec(&to_matrix(q), x)
}

/// q0² + q̲·q̄ − 1.
#[inline]
#[must_use]
pub fn norm_error<T: Scalar>(q: &Q4<T>) -> T {
    dot4(q, q) - T::one()
}

/// The angle ϑ ∈ [0, π], 2 atan2(‖q̄‖, |q0|).
#[must_use]
pub fn angle<T: Scalar>(q: &Q4<T>) -> T {
    let [q0, q1, q2, q3] = *q;
    let v = vector::norm(&[q1, q2, q3]);
    lit::<T>(2.0) * v.atan2(q0.abs())
}

/// The angle of a* ⊗ b.
#[must_use]
pub fn angle_to<T: Scalar>(a: &Q4<T>, b: &Q4<T>) -> T {
    angle(&hamilton(&conjugate(a), b))
}

/// The geodesic from `a` (t = 0) to `b` (t = 1) on the unit quaternions,
/// along the shorter arc; NaN for a NaN or infinite t.
#[must_use]
pub fn slerp<T: Scalar>(a: &Q4<T>, b: &Q4<T>, t: T) -> Q4<T> {
    if !t.is_finite() {
        return [T::nan(); 4];
    }
    let mut end = *b;
    if dot4(a, b) < T::zero() {
        end = end.map(|x| -x);
    }
    // The arc θ between the two unit 4-vectors from the chords,
    // θ = 2 atan2(|b − a|, |b + a|): accurate for every arc, where
    // acos(a·b) loses half the digits of a short one. sin(tθ)/sin θ is
    // then accurate down to the smallest θ, so the linear weights are
    // needed only for θ = 0.
    let chord = |sign: T| {
        let d: Q4<T> = core::array::from_fn(|i| end[i] + sign * a[i]);
        dot4(&d, &d).sqrt()
    };
    let theta = lit::<T>(2.0) * chord(-T::one()).atan2(chord(T::one()));
    let sin = theta.sin();
    let (w0, w1) = if sin == T::zero() {
        (T::one() - t, t)
    } else {
        (
            ((T::one() - t) * theta).sin() / sin,
            (t * theta).sin() / sin,
        )
    };
    let q: Q4<T> = core::array::from_fn(|i| w0 * a[i] + w1 * end[i]);
    // The weighted sum can cancel to zero (t far outside [0, 1]): no answer
    // to give, and NaN says so.
    normalize(q).unwrap_or([T::nan(); 4])
}

/// q̇ = ½ [0, −ω̲; ω̄, sign · ω̃] · q (4.13), as [−h̲·q̄, q0 h̄ + sign · h̄ × q̄]
/// with h̄ = ½ω̄: the halving, exact above the subnormal range, is done to
/// ω̄, which an integrator's stages share, and not to each rate. `sign` is
/// −1 for ω̄ in the turning base, +1 in the reference base.
#[must_use]
pub fn rate<T: Scalar>(q: &Q4<T>, w: &V3<T>, sign: T) -> Q4<T> {
    let [q0, q1, q2, q3] = *q;
    let h = vector::scale(*w, lit::<T>(0.5));
    let v = [q1, q2, q3];
    let [v1, v2, v3] = vector::add(
        vector::scale(h, q0),
        vector::scale(vector::cross(&h, &v), sign),
    );
    [-vector::dot(&h, &v), v1, v2, v3]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_of_a_half_turn_about_a_mixed_sign_axis() {
        let h = core::f64::consts::FRAC_1_SQRT_2;
        let m: [[f64; 3]; 3] = [[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]];
        let q = from_matrix(&m);
        assert!((q[1].abs() - h).abs() < 2.0 * f64::EPSILON);
        assert_eq!(q[1].signum(), -q[2].signum());
        assert_eq!(to_matrix(&q).map(|r| r.map(|x| x.round())), m);
    }
}
