//! Unit quaternions (Euler parameters) on plain arrays, scalar first: the
//! kernel behind `axis_angle`, `log` and, in section 4, the Euler parameters.

use crate::impls::vector;
use crate::mat3::{self, M3, V3};
use crate::scalar::{lit, Scalar};
use crate::{AxisAngleError, EulerParameters, EulerParametersError, NormalizeError};

/// The unit quaternion [q0, q1, q2, q3] of a rotation matrix given by its
/// columns (`columns[j][i]` = E_{i+1, j+1}), with q0 ≥ 0.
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
pub(crate) fn from_matrix<T: Scalar>(columns: &M3<T>) -> [T; 4] {
    from_matrix_signed(
        columns,
        |q| {
            if q[0] < T::zero() {
                q.map(|c| -c)
            } else {
                q
            }
        },
    )
}

/// [`from_matrix`] with `sign` choosing the sign of the result (4.7). The
/// column of 4q0² is chosen when E_33 > 0 and E_11 + E_22 ≥ 0, so that
/// 4q0² = 1 + E_11 + E_22 + E_33 > 1: it comes out with q0 > 0, which both
/// sign rules keep, and only the other three columns are passed to `sign`.
#[inline(always)]
fn from_matrix_signed<T: Scalar>(columns: &M3<T>, sign: impl Fn([T; 4]) -> [T; 4]) -> [T; 4] {
    // E_{i+1, j+1}, read from the column storage of the tagged matrices.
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
fn unit<T: Scalar>(c: [T; 4]) -> [T; 4] {
    let norm = ((c[0] * c[0] + c[1] * c[1]) + (c[2] * c[2] + c[3] * c[3])).sqrt();
    c.map(|x| x / norm)
}

/// The rotation matrix of a unit quaternion (4.3)/(4.5), for section 4:
/// E = I + 2 q0 q̃ + 2 q̃·q̃, with the doublings 2q_i formed once (exact, so
/// the same bits as doubling each product).
#[inline]
pub(crate) fn to_matrix<T: Scalar>(q: &[T; 4]) -> M3<T> {
    let [q0, q1, q2, q3] = *q;
    let one = T::one();
    let (d1, d2, d3) = (q1 + q1, q2 + q2, q3 + q3);
    let (xx, yy, zz) = (q1 * d1, q2 * d2, q3 * d3);
    let (xy, xz, yz) = (q1 * d2, q1 * d3, q2 * d3);
    let (wx, wy, wz) = (q0 * d1, q0 * d2, q0 * d3);
    [
        [one - (yy + zz), xy - wz, xz + wy],
        [xy + wz, one - (xx + zz), yz - wx],
        [xz - wy, yz + wx, one - (xx + yy)],
    ]
}

/// q0² + q̲·q̄ over four elements, a · b.
#[inline]
pub(crate) fn dot4<T: Scalar>(a: &[T; 4], b: &[T; 4]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

/// The identity (1, 0̄).
#[inline]
pub(crate) fn identity<T: Scalar>() -> [T; 4] {
    let o = T::zero();
    [T::one(), o, o, o]
}

/// The checks of [`EulerParameters::try_from_array`](crate::EulerParameters::try_from_array):
/// finite, and of unit norm within the default tolerance (4.6).
pub(crate) fn check_unit<T: Scalar>(q: &[T; 4]) -> Result<(), EulerParametersError<T>> {
    if let Some(index) = q.iter().position(|x| !x.is_finite()) {
        return Err(EulerParametersError::NotFinite { index });
    }
    let deviation = dot4(q, q) - T::one();
    let tolerance = crate::orthonormal::default_tolerance();
    if deviation.abs() > tolerance {
        return Err(EulerParametersError::NotUnit {
            deviation,
            tolerance,
        });
    }
    Ok(())
}

/// [`EulerParameters::try_from_xyzw`](crate::EulerParameters::try_from_xyzw):
/// `[q0, q1, q2, q3]` from `[q1, q2, q3, q0]`, checked.
pub(crate) fn from_xyzw<T: Scalar>(xyzw: [T; 4]) -> Result<[T; 4], EulerParametersError<T>> {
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

/// q0 = cos(ϑ/2), q̄ = sin(ϑ/2) ā (4.2) for any non-zero finite axis,
/// canonical.
pub(crate) fn from_axis_angle<T: Scalar>(axis: [T; 3], angle: T) -> Result<[T; 4], AxisAngleError> {
    if !angle.is_finite() {
        return Err(AxisAngleError::NonFiniteAngle);
    }
    let a = mat3::try_normalize(axis).map_err(|e| match e {
        NormalizeError::Zero => AxisAngleError::ZeroAxis,
        NormalizeError::NotFinite => AxisAngleError::NonFiniteAxis,
    })?;
    let (sin, cos) = (angle * lit(0.5)).sin_cos();
    let [a1, a2, a3] = a;
    Ok(canonical([cos, sin * a1, sin * a2, sin * a3]))
}

/// [`from_matrix`] in the canonical sign: one choice of sign, not the
/// q0 ≥ 0 of `from_matrix` and then [`canonical`]'s (the same bits).
pub(crate) fn from_matrix_canonical<T: Scalar>(m: &M3<T>) -> [T; 4] {
    from_matrix_signed(m, canonical)
}

/// The canonical sign (4.7): q0 > 0, or for a half turn the first non-zero
/// of q1, q2, q3 positive.
#[inline]
pub(crate) fn canonical<T: Scalar>(q: [T; 4]) -> [T; 4] {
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
pub(crate) fn conjugate<T: Scalar>(q: &[T; 4]) -> [T; 4] {
    let [q0, q1, q2, q3] = *q;
    [q0, -q1, -q2, -q3]
}

/// The Hamilton product a ⊗ b, each element summed over the elements of b
/// in the order b0, b1, b3, b2: of the orders measured, the one whose
/// vector code keeps a chain of products short whichever operand the chain
/// runs through (benches/README.md, "What changed", item 15).
#[inline]
pub(crate) fn hamilton<T: Scalar>(a: &[T; 4], b: &[T; 4]) -> [T; 4] {
    let [a0, a1, a2, a3] = *a;
    let [b0, b1, b2, b3] = *b;
    [
        b0 * a0 - b1 * a1 - b3 * a3 - b2 * a2,
        b0 * a1 + b1 * a0 + b3 * a2 - b2 * a3,
        b0 * a2 + b1 * a3 - b3 * a1 + b2 * a0,
        b0 * a3 - b1 * a2 + b3 * a0 + b2 * a1,
    ]
}

/// E(q) · x̄ = x̄ + 2q0 (q̄ × x̄) + 2 q̄ × (q̄ × x̄), without the matrix.
#[inline]
pub(crate) fn rotate<T: Scalar>(q: &[T; 4], x: &V3<T>) -> V3<T> {
    let [q0, q1, q2, q3] = *q;
    let v = [q1, q2, q3];
    let two = lit::<T>(2.0);
    let t = vector::scale(mat3::cross(&v, x), two);
    vector::add(vector::add(*x, vector::scale(t, q0)), mat3::cross(&v, &t))
}

/// q0² + q̲·q̄ − 1.
#[inline]
pub(crate) fn norm_error<T: Scalar>(q: &[T; 4]) -> T {
    dot4(q, q) - T::one()
}

/// The angle ϑ ∈ [0, π], 2 atan2(‖q̄‖, |q0|).
pub(crate) fn angle<T: Scalar>(q: &[T; 4]) -> T {
    let [q0, q1, q2, q3] = *q;
    let v = mat3::norm(&[q1, q2, q3]);
    lit::<T>(2.0) * v.atan2(q0.abs())
}

/// The angle of a* ⊗ b.
pub(crate) fn angle_to<T: Scalar>(a: &[T; 4], b: &[T; 4]) -> T {
    angle(&hamilton(&conjugate(a), b))
}

/// [`EulerParameters::slerp`](crate::EulerParameters::slerp): the geodesic
/// from `a` (t = 0) to `b` (t = 1).
pub(crate) fn slerp<T: Scalar>(a: &[T; 4], b: &[T; 4], t: T) -> [T; 4] {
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
        let d: [T; 4] = core::array::from_fn(|i| end[i] + sign * a[i]);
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
    let q: [T; 4] = core::array::from_fn(|i| w0 * a[i] + w1 * end[i]);
    match EulerParameters::<(), (), T>::normalize(q) {
        Ok(unit) => unit.to_array(),
        // The weighted sum cancelled to zero (t far outside [0, 1]): no
        // answer to give, and NaN says so.
        Err(_) => [T::nan(); 4],
    }
}

/// q̇ = ½ [0, −ω̲; ω̄, sign · ω̃] · q (4.13), as [−h̲·q̄, q0 h̄ + sign · h̄ × q̄]
/// with h̄ = ½ω̄: the halving, exact above the subnormal range, is done to
/// ω̄, which an integrator's stages share, and not to each rate.
pub(crate) fn rate<T: Scalar>(q: &[T; 4], w: &V3<T>, sign: T) -> [T; 4] {
    let [q0, q1, q2, q3] = *q;
    let h = vector::scale(*w, lit::<T>(0.5));
    let v = [q1, q2, q3];
    let [v1, v2, v3] = vector::add(
        vector::scale(h, q0),
        vector::scale(mat3::cross(&h, &v), sign),
    );
    [-mat3::dot(&h, &v), v1, v2, v3]
}

/// The unit axis and the angle ϑ ∈ [0, π] of a rotation matrix given by its
/// columns, as [`Rotation::axis_angle`](crate::Rotation::axis_angle): ē_1
/// and 0 for the identity.
pub(crate) fn axis_angle<T: Scalar>(columns: &M3<T>) -> (V3<T>, T) {
    let [q0, q1, q2, q3] = from_matrix(columns);
    let vector = [q1, q2, q3];
    let half_sin = mat3::norm(&vector);
    if half_sin == T::zero() {
        return ([T::one(), T::zero(), T::zero()], T::zero());
    }
    let angle = lit::<T>(2.0) * half_sin.atan2(q0);
    (vector::div(vector, half_sin), angle)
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
