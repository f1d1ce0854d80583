//! Alternatives to kernels of `src/`, measured and not adopted: each is the
//! twin's ([`crate::k_twin`], the library's kernel) with one change, named in its comment.
//! `benches/README.md` gives what each would gain in instructions, and
//! `tests/proposed_accuracy.rs` what it would cost in accuracy, against the
//! double-double reference. (The earlier proposals, a fast path for
//! `try_normalize`, Rodrigues with one `sin_cos` of the half angle, exp
//! with one norm, `EulerParameters::try_exp`, E·ω̃ as cross
//! products, the polar step with one division and the two-comparison pivot
//! of `from_transform`, are in the library now.)

use hassenpflug::Scalar;

use crate::k_twin::{self as twin, Cols, M3, Q4, V3};
use crate::plain;
use hassenpflug::kernel::error::{AxisAngleError, NormalizeError};
use hassenpflug::kernel::{matrix, orthonormal, rotation, vector};

/// `axis_angle::rodrigues` with one form for every diagonal element,
/// cos ϑ + (1 − cos ϑ) aᵢ², instead of a choice of two by the size of aᵢ:
/// no branch.
pub fn rodrigues<T: Scalar>(a: V3<T>, angle: T) -> M3<T> {
    let (s, c) = (angle * (T::one() / (T::one() + T::one()))).sin_cos();
    let one = T::one();
    let two = one + one;
    let sin = two * s * c;
    let versine = two * s * s;
    let cos = (c - s) * (c + s);
    let [a1, a2, a3] = a;
    let (s1, s2, s3) = (a1 * sin, a2 * sin, a3 * sin);
    let (v12, v13, v23) = (
        versine * (a1 * a2),
        versine * (a1 * a3),
        versine * (a2 * a3),
    );
    [
        [cos + versine * (a1 * a1), v12 - s3, v13 + s2],
        [v12 + s3, cos + versine * (a2 * a2), v23 - s1],
        [v13 - s2, v23 + s1, cos + versine * (a3 * a3)],
    ]
}

/// `Rotation::try_from_axis_angle` with the `rodrigues` above.
#[inline(always)]
pub fn from_axis_angle<T: Scalar>(axis: V3<T>, angle: T) -> Result<Cols<T>, AxisAngleError> {
    if !angle.is_finite() {
        return Err(AxisAngleError::NonFiniteAngle);
    }
    match twin::try_normalize(axis) {
        Ok(unit) => Ok(twin::from_rows(rodrigues(unit, angle))),
        Err(NormalizeError::Zero) => Err(AxisAngleError::ZeroAxis),
        Err(_) => Err(AxisAngleError::NonFiniteAxis),
    }
}

/// `propagation::exponential_step` with glam's test in exp: ϑ = √(ū·ū) and
/// ϑ > 0, one comparison, instead of `well_scaled` and a rescaling path.
/// Since the rescaling path is a function of its own it saves no
/// instructions (283 both) and about 1 ns, and it loses every ū whose ū·ū
/// underflows or overflows: exp(10⁻³⁰⁰ ē_1) would be I, not exact, and a
/// ū near f64::MAX all NaN.
pub fn exponential_step<T: Scalar>(e: Cols<T>, t: T, h: T, omega: impl Fn(T) -> V3<T>) -> Cols<T> {
    let w = omega(t + h * (T::one() / (T::one() + T::one())));
    let u = vector::scale(w, h);
    let angle = vector::dot(&u, &u).sqrt();
    let step = if angle > T::zero() {
        rotation::rodrigues(u.map(|x| x / angle), angle)
    } else {
        matrix::identity()
    };
    Cols(orthonormal::polar_step(&matrix::mul(&e.0, &step)))
}

/// The data every input of an operation shares (the twin's).
/// `EulerParameters::from_transform` without branches: all four columns
/// 4q_i·q̄ of (4.8)–(4.9) are formed from the six sums and differences of
/// the off-diagonal elements and the four diagonal combinations, the pivot
/// of the same two comparisons chooses one by selects, and the canonical
/// sign (4.7) is a select too. The same bits as the library's (the same
/// operations on the chosen column); more instructions, since every column
/// is built, and no branch for a random matrix to mispredict.
pub fn from_transform_branch_free<T: Scalar>(e: Cols<T>) -> Q4<T> {
    let m = |i: usize, j: usize| e.0[j][i];
    let one = T::one();
    let zero = T::zero();
    let (m00, m11, m22) = (m(0, 0), m(1, 1), m(2, 2));
    let (d1, d2, d3) = (m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
    let (s1, s2, s3) = (m(1, 2) + m(2, 1), m(0, 2) + m(2, 0), m(0, 1) + m(1, 0));
    let t0 = one + (m00 + m11) + m22;
    let t1 = one + m00 - m11 - m22;
    let t2 = one - m00 + m11 - m22;
    let t3 = one - m00 - m11 + m22;
    let (low, a, b) = (m22 <= zero, m00 >= m11, m00 + m11 >= zero);
    let pick = |c1: T, c2: T, c0: T, c3: T| {
        if low {
            if a {
                c1
            } else {
                c2
            }
        } else if b {
            c0
        } else {
            c3
        }
    };
    let c = [
        pick(d1, d2, t0, d3),
        pick(t1, s3, d1, s2),
        pick(s3, t2, d2, s1),
        pick(s2, s1, d3, t3),
    ];
    let norm = ((c[0] * c[0] + c[1] * c[1]) + (c[2] * c[2] + c[3] * c[3])).sqrt();
    let q = c.map(|x| x / norm);
    let nonzero = |x: T, otherwise: T| if x != zero { x } else { otherwise };
    let leading = nonzero(q[0], nonzero(q[1], nonzero(q[2], q[3])));
    let negate = leading < zero;
    q.map(|x| if negate { -x } else { x })
}

pub type Fixed = crate::k_twin::Fixed;

#[inline(always)]
fn bump_v(c: V3, z: f64) -> V3 {
    c.map(|x| x + z)
}

crate::ops! { "proposed";
    exponential_step: (Cols, f64) => Cols,
        gen |i| (twin::from_rows(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| exponential_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
    rodrigues: (V3, f64) => Cols,
        gen |i| (plain::v3(i), plain::angle(i)),
        |d, p| from_axis_angle(p.0, p.1).unwrap_or_else(|_| Cols(matrix::identity())),
        fb |o, p| {
            let z = o.0[0][0] * 0.0;
            (bump_v(p.0, z), p.1 + z)
        };
    mat_to_quat: Cols => Q4,
        gen |i| twin::from_rows(plain::rot(i)),
        |d, p| from_transform_branch_free(*p),
        fb |o, p| Cols(p.0.map(|r| r.map(|x| x + o[0] * 0.0)));
    quat_compose: Q4 => Q4,
        gen |i| plain::quat(i),
        |d, p| hamilton(d.q_sr, *p),
        fb |o, p| o;
    quat_compose_left: Q4 => Q4,
        gen |i| plain::quat(i),
        |d, p| hamilton(*p, d.q_sr),
        fb |o, p| o;
}

/// `euler_mul` summed by the elements of a, a0 ⊗ … first, as the paper
/// writes the product and as the library did until 2026-12-15: 24
/// instructions against 25, but a chain of products on the right operand
/// 7.3 ns against 4.9: its 4-wide form crosses the 128-bit lanes of b on
/// the critical path.
#[inline]
pub fn hamilton<T: Scalar>(a: Q4<T>, b: Q4<T>) -> Q4<T> {
    let [a0, a1, a2, a3] = a;
    let [b0, b1, b2, b3] = b;
    [
        a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
        a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
        a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
        a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
    ]
}
