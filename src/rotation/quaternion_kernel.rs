//! Unit quaternions (Euler parameters) on plain arrays, scalar first: the
//! kernel behind `axis_angle`, `log` and, in section 4, the Euler parameters.

use crate::mat3::M3;
use crate::scalar::Scalar;

/// The unit quaternion [q0, q1, q2, q3] of a rotation matrix, with q0 ≥ 0.
///
/// The largest-parameter selection of (4.8)–(4.11) (Shepperd 1978,
/// "Quaternion from rotation matrix", J. Guidance and Control 1(3)): of
/// 4q0², 4q1², 4q2², 4q3² the largest picks the column of (4.8)–(4.9) to
/// use, and that column is normalised as a whole, as Markley ("Unit
/// quaternion from rotation matrix", J. Guidance, Control, and Dynamics
/// 31(2), 2008) does, so the result has unit norm even when the matrix has
/// drifted a little from orthonormal.
pub(crate) fn from_matrix<T: Scalar>(m: &M3<T>) -> [T; 4] {
    let one = T::one();
    let trace = m[0][0] + m[1][1] + m[2][2];
    // Each column is 4·q_i·[q0, q1, q2, q3] for the chosen i.
    let column = if trace >= m[0][0] && trace >= m[1][1] && trace >= m[2][2] {
        [
            one + trace,
            m[2][1] - m[1][2],
            m[0][2] - m[2][0],
            m[1][0] - m[0][1],
        ]
    } else if m[0][0] >= m[1][1] && m[0][0] >= m[2][2] {
        [
            m[2][1] - m[1][2],
            one + m[0][0] + m[0][0] - trace,
            m[0][1] + m[1][0],
            m[0][2] + m[2][0],
        ]
    } else if m[1][1] >= m[2][2] {
        [
            m[0][2] - m[2][0],
            m[0][1] + m[1][0],
            one + m[1][1] + m[1][1] - trace,
            m[1][2] + m[2][1],
        ]
    } else {
        [
            m[1][0] - m[0][1],
            m[0][2] + m[2][0],
            m[1][2] + m[2][1],
            one + m[2][2] + m[2][2] - trace,
        ]
    };
    let norm = norm4(&column);
    let sign = if column[0] < T::zero() { -one } else { one };
    column.map(|c| sign * c / norm)
}

/// The Euclidean norm of four elements; none of them is zero-scaled here
/// because the chosen column's diagonal entry is at least 1.
fn norm4<T: Scalar>(q: &[T; 4]) -> T {
    (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt()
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
