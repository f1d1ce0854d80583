//! Alternatives to kernels of `src/`, measured and not adopted: each is the
//! twin's ([`crate::twin`]) with one change, named in its comment.
//! `benches/README.md` gives what each would gain in instructions, and
//! `tests/proposed_accuracy.rs` what it would cost in accuracy, against the
//! double-double reference. (The earlier proposals, a fast path for
//! `try_normalize`, Rodrigues with one `sin_cos`, exp with one norm,
//! `EulerParameters::from_rotation_vector`, E·ω̃ as cross products and the
//! polar step with one division, are in the library now.)

use hassenpflug::Scalar;

use crate::plain;
use crate::twin::{self, Cols, M3, Q4, V3};

fn lit<T: Scalar>(x: f64) -> T {
    T::from(x).unwrap_or_else(T::nan)
}

/// `quaternion_kernel::from_matrix` with the pivot chosen by two
/// comparisons instead of up to five, as glam chooses it (E33 ≤ 0 means
/// q1² + q2² ≥ q0² + q3², then E11 ≥ E22 picks q1 or q2; otherwise
/// E11 ≥ −E22 picks q0 or q3: the chosen 4q_i² is at least 1, not always
/// the largest), the column still normalised as a whole (Markley), and the
/// sign and the normalisation one multiplication by ±1/‖column‖.
#[inline]
pub fn quaternion_from_matrix<T: Scalar>(columns: &M3<T>) -> Q4<T> {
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
    } else if m(0, 0) >= -m(1, 1) {
        [
            one + m(0, 0) + m(1, 1) + m(2, 2),
            m(2, 1) - m(1, 2),
            m(0, 2) - m(2, 0),
            m(1, 0) - m(0, 1),
        ]
    } else {
        [
            m(1, 0) - m(0, 1),
            m(0, 2) + m(2, 0),
            m(1, 2) + m(2, 1),
            one - m(0, 0) - m(1, 1) + m(2, 2),
        ]
    };
    let [c0, c1, c2, c3] = column;
    let k = one / (c0 * c0 + c1 * c1 + c2 * c2 + c3 * c3).sqrt();
    let k = if c0 < T::zero() { -k } else { k };
    column.map(|c| c * k)
}

/// `EulerParameters::from_transform` with the `quaternion_from_matrix`
/// above.
pub fn euler_from_transform<T: Scalar>(e: Cols<T>) -> Q4<T> {
    twin::canonical(quaternion_from_matrix(&e.0))
}

/// `axis_angle::rodrigues` from the half angle: (s, c) = sin, cos ϑ/2 by
/// one `sin_cos`, then sin ϑ = 2sc, 1 − cos ϑ = 2s², cos ϑ = (c − s)(c + s):
/// no division and no branch for the versine; the elements formed as now.
pub fn rodrigues<T: Scalar>(a: V3<T>, angle: T) -> M3<T> {
    let (hs, hc) = (angle * lit(0.5)).sin_cos();
    let one = T::one();
    let two = one + one;
    let sin = two * hs * hc;
    let versine = two * hs * hs;
    let cos = (hc - hs) * (hc + hs);
    let [a1, a2, a3] = a;
    let squares = [a1 * a1, a2 * a2, a3 * a3];
    let diagonal = |i: usize| {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        if squares[i] < lit(0.5) {
            cos + versine * squares[i]
        } else {
            one - versine * (squares[j] + squares[k])
        }
    };
    let (s1, s2, s3) = (a1 * sin, a2 * sin, a3 * sin);
    let (v12, v13, v23) = (
        versine * (a1 * a2),
        versine * (a1 * a3),
        versine * (a2 * a3),
    );
    [
        [diagonal(0), v12 - s3, v13 + s2],
        [v12 + s3, diagonal(1), v23 - s1],
        [v13 - s2, v23 + s1, diagonal(2)],
    ]
}

/// `Rotation::from_axis_angle` with the `rodrigues` above.
pub fn from_axis_angle<T: Scalar>(axis: V3<T>, angle: T) -> Result<Cols<T>, twin::AxisAngleError> {
    if !angle.is_finite() {
        return Err(twin::AxisAngleError::NonFiniteAngle);
    }
    let axis = twin::try_normalize(axis).map_err(|e| match e {
        twin::NormalizeError::Zero => twin::AxisAngleError::ZeroAxis,
        twin::NormalizeError::NotFinite => twin::AxisAngleError::NonFiniteAxis,
    })?;
    Ok(twin::from_rows(rodrigues(axis, angle)))
}

/// The data every input of an operation shares (the twin's).
pub type Fixed = crate::k_twin::Fixed;

#[inline(always)]
fn bump_v(c: V3, z: f64) -> V3 {
    c.map(|x| x + z)
}

#[inline(always)]
fn bump_m(m: Cols, z: f64) -> Cols {
    Cols(m.0.map(|r| r.map(|x| x + z)))
}

crate::ops! { "proposed";
    mat_to_quat: Cols => Q4,
        gen |i| twin::from_rows(plain::rot(i)),
        |d, p| euler_from_transform(*p),
        fb |o, p| bump_m(p, o[0] * 0.0);
    rodrigues: (V3, f64) => Cols,
        gen |i| (plain::v3(i), plain::angle(i)),
        |d, p| from_axis_angle(p.0, p.1).unwrap_or_else(|_| Cols(twin::identity())),
        fb |o, p| {
            let z = o.0[0][0] * 0.0;
            (bump_v(p.0, z), p.1 + z)
        };
}
