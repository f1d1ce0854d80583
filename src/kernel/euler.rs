//! Euler angles of the twelve sequences, intrinsic or extrinsic: the
//! rotation from three angles, and the angles of a rotation from its Euler
//! parameters by the method of E. Bernardes and S. Viollet, "Quaternion to
//! Euler angles conversion: A direct, general and computationally
//! efficient method", PLoS ONE 17(11): e0276302 (2022).
//!
//! Axes are 0, 1, 2 (ē_1, ē_2, ē_3). An intrinsic sequence (a, b, c) with
//! angles (α, β, γ) is R = R_a(α) R_b(β) R_c(γ): each turn about an axis
//! of the frame turned so far. The extrinsic sequence (a, b, c) is
//! R = R_c(γ) R_b(β) R_a(α): each turn about an axis of the fixed frame.

use super::compensated::{scale, two_product, two_sum};
use super::matrix::{self, M3};
use super::quaternion::Q4;
use super::scalar::{lit, Scalar};

/// The rotation through the angle with sine `s` and cosine `c` about axis
/// `k`, by rows: each element is 0, 1, ±s or ±c.
fn turn<T: Scalar>(k: usize, s: T, c: T) -> [[T; 3]; 3] {
    let (o, l) = (T::zero(), T::one());
    match k {
        0 => [[l, o, o], [o, c, -s], [o, s, c]],
        1 => [[c, o, s], [o, l, o], [-s, o, c]],
        _ => [[c, -s, o], [s, c, o], [o, o, l]],
    }
}

/// R of the sequence `axes` through `angles` (module docs), by columns.
///
/// The products of the three turns are formed in double-double
/// arithmetic (every element of a turn is 0, 1, ±sin or ±cos) and
/// rounded once, so each element is within half a unit in its last place
/// of the product of the rounded sines and cosines.
#[must_use]
pub fn to_matrix<T: Scalar>(axes: [usize; 3], extrinsic: bool, angles: [T; 3]) -> M3<T> {
    let [a, b, c] = axes;
    let sc = angles.map(|x| x.sin_cos());
    let [r1, r2, r3] = [
        turn(a, sc[0].0, sc[0].1),
        turn(b, sc[1].0, sc[1].1),
        turn(c, sc[2].0, sc[2].1),
    ];
    // Left to right: intrinsic R₁R₂R₃, extrinsic R₃R₂R₁.
    let (x, y, z) = if extrinsic {
        (r3, r2, r1)
    } else {
        (r1, r2, r3)
    };
    let zero = (T::zero(), T::zero());
    // y·z exactly: each element is one product of two elements of turns.
    let yz: [[(T, T); 3]; 3] = core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            (0..3).fold(zero, |acc, n| two_sum(acc, two_product(y[i][n], z[n][j])))
        })
    });
    let rows: [[T; 3]; 3] = core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            let sum = (0..3).fold(zero, |acc, n| two_sum(acc, scale(x[i][n], yz[n][j])));
            sum.0 + sum.1
        })
    });
    matrix::from_rows(rows)
}

/// The angles of the sequence `axes` of the rotation with the unit Euler
/// parameters `q` = [q0, q1, q2, q3] (Bernardes and Viollet, 2022): the
/// first and third in [−π, π], the second in [0, π] for a proper sequence
/// (a = c) and in [−π/2, π/2] for a Tait–Bryan one.
///
/// The second angle is 2 atan2(√(c² + d²), √(a² + b²)) of a permutation of
/// q, and the first and third are the sum and the difference of
/// atan2(b, a) and atan2(d, c): no arcsine, no threshold. Near gimbal lock
/// (the second angle near 0 or π, or ±π/2) the first and third are each
/// less certain, but only their sum (or difference) enters the rotation
/// there, and it is as accurate as anywhere. At gimbal lock as reported
/// (the middle angle equal to 0, π or ±π/2 in floating point) that split
/// is free: the third angle of the sequence as given is 0, and the first
/// carries the whole turn.
#[must_use]
pub fn from_quaternion<T: Scalar>(q: &Q4<T>, axes: [usize; 3], extrinsic: bool) -> [T; 3] {
    // The paper's method is for extrinsic sequences; an intrinsic (a, b, c)
    // through (α, β, γ) is the extrinsic (c, b, a) through (γ, β, α).
    let [i, j, k0] = if extrinsic {
        axes
    } else {
        [axes[2], axes[1], axes[0]]
    };
    let proper = i == k0;
    let k = if proper { 3 - i - j } else { k0 };
    // The sign of the permutation (i, j, k): +1 for (0, 1, 2) and its rotations.
    let sign = if (i + 1) % 3 == j {
        T::one()
    } else {
        -T::one()
    };
    let (w, v) = (q[0], [q[1], q[2], q[3]]);
    let (a, b, c, d) = if proper {
        (w, v[i], v[j], v[k] * sign)
    } else {
        (w - v[j], v[i] + v[k] * sign, v[j] + w, v[k] * sign - v[i])
    };
    let two = lit::<T>(2.0);
    let pi = T::PI();
    let (ab, cd) = (a.hypot(b), c.hypot(d));
    let raw = two * cd.atan2(ab);
    let (half_sum, half_diff) = (b.atan2(a), d.atan2(c));
    let middle = if proper { raw } else { raw - pi * lit(0.5) };
    // At gimbal lock, as reported (the middle angle equal to its lock in
    // floating point, whatever the last bits of c, d or a, b), the angle
    // of the last rotation of the sequence *as given* is 0: for an
    // extrinsic sequence the third computed here, for an intrinsic one the
    // first (the order is reversed above). The rotation then depends on
    // the sum (low lock) or the difference (high lock) of the two alone.
    let low = if proper {
        raw == T::zero()
    } else {
        middle == -(pi * lit(0.5))
    };
    let high = if proper {
        raw == pi
    } else {
        middle == pi * lit(0.5)
    };
    let (mut first, mut third) = if low {
        if extrinsic {
            (two * half_sum, T::zero())
        } else {
            (T::zero(), two * half_sum)
        }
    } else if high {
        if extrinsic {
            (-two * half_diff, T::zero())
        } else {
            (T::zero(), two * half_diff)
        }
    } else {
        (half_sum - half_diff, half_sum + half_diff)
    };
    if !proper {
        third = third * sign;
    }
    let wrap = |x: T| {
        if x > pi {
            x - two * pi
        } else if x < -pi {
            x + two * pi
        } else {
            x
        }
    };
    first = wrap(first);
    third = wrap(third);
    if extrinsic {
        [first, middle, third]
    } else {
        [third, middle, first]
    }
}

/// Beyond this distance from gimbal lock (|cos β| of a Tait–Bryan
/// sequence, |sin β| of a proper one) [`from_matrix`] reads the angles
/// from the matrix's elements; within it, from the Euler parameters. The
/// element formulas carry a matrix's own departure from orthonormal, η,
/// into the first and third angles as up to η / |cos β| each: at 0.05,
/// 20 η, and the quaternion method's error does not grow near lock.
pub const MATRIX_METHOD_BEYOND: f64 = 0.05;

/// The angles of the sequence `axes` of the rotation matrix `m` (by
/// columns), in the ranges of [`from_quaternion`].
///
/// Away from gimbal lock each angle is one atan2 of elements of the
/// matrix as given (for an intrinsic Tait–Bryan (i, j, k) of parity s:
/// β = atan2(s m_ik, √(m_ii² + m_ij²)), α = atan2(−s m_jk, m_kk),
/// γ = atan2(−s m_ij, m_ii); for a proper (i, j, i) with k the third axis:
/// β = atan2(√(m_ij² + m_ik²), m_ii), α = atan2(m_ji, −s m_ki),
/// γ = atan2(m_ij, s m_ik)), which loses nothing to a conversion first.
/// Within [`MATRIX_METHOD_BEYOND`] of lock, where α and γ each become
/// ill-conditioned but their sum or difference does not, the quaternion
/// method of [`from_quaternion`] is used. (Shuster and Markley, "General
/// formula for extracting the Euler angles", J. Guidance 29(1), 2006.)
#[must_use]
pub fn from_matrix<T: Scalar>(m: &M3<T>, axes: [usize; 3], extrinsic: bool) -> [T; 3] {
    // An extrinsic (a, b, c) through (α, β, γ) is the intrinsic (c, b, a)
    // through (γ, β, α).
    let [i, j, k0] = if extrinsic {
        [axes[2], axes[1], axes[0]]
    } else {
        axes
    };
    let proper = i == k0;
    let k = if proper { 3 - i - j } else { k0 };
    let s = if (i + 1) % 3 == j {
        T::one()
    } else {
        -T::one()
    };
    let e = |r: usize, c: usize| m[c][r];
    let away = if proper {
        e(i, j).hypot(e(i, k))
    } else {
        e(i, i).hypot(e(i, j))
    };
    if away.is_nan() || away <= lit(MATRIX_METHOD_BEYOND) {
        return from_quaternion(&super::quaternion::from_matrix(m), axes, extrinsic);
    }
    let (alpha, beta, gamma) = if proper {
        (
            e(j, i).atan2(-s * e(k, i)),
            away.atan2(e(i, i)),
            e(i, j).atan2(s * e(i, k)),
        )
    } else {
        (
            (-s * e(j, k)).atan2(e(k, k)),
            (s * e(i, k)).atan2(away),
            (-s * e(i, j)).atan2(e(i, i)),
        )
    };
    if extrinsic {
        [gamma, beta, alpha]
    } else {
        [alpha, beta, gamma]
    }
}
