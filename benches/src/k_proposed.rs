//! Proposed changes to `src/`, measured in a copy: each function is the
//! twin's ([`crate::twin`]) with one change, named in its comment. Nothing
//! here is in the library; `benches/README.md` lists what each would gain,
//! and `hassenpflug-benches accuracy` how far each moves the results.

use hassenpflug::Scalar;

use crate::plain;
use crate::twin::{self, M3, Q4, V3};

fn lit<T: Scalar>(x: f64) -> T {
    T::from(x).unwrap_or_else(T::nan)
}

/// `Column::try_normalize` with a fast path: when x² is a normal number
/// well inside the range (the usual case), x̄ / √(x²) directly, one square
/// root and three divisions; anything else (zero, tiny, huge, NaN,
/// infinite) falls through to the current rescaling code, unchanged.
#[inline]
pub fn try_normalize<T: Scalar>(a: V3<T>) -> Result<V3<T>, twin::NormalizeError> {
    let n2 = twin::norm_squared(a);
    if n2 > T::min_positive_value() / T::epsilon() && n2 <= T::max_value() {
        return Ok(twin::col_div(a, n2.sqrt()));
    }
    try_normalize_slow(a)
}

#[cold]
fn try_normalize_slow<T: Scalar>(a: V3<T>) -> Result<V3<T>, twin::NormalizeError> {
    twin::try_normalize(a)
}

/// `quaternion_kernel::to_matrix` with the doubling hoisted, as glam does:
/// 2q_i once, then nine products. The same bits as now (×2 is exact), 24
/// flops instead of 39.
#[inline]
pub fn quaternion_to_matrix<T: Scalar>(q: &Q4<T>) -> M3<T> {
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

/// `Rotation::rodrigues` with 1 − cos ϑ = sin²ϑ / (1 + cos ϑ) where
/// cos ϑ > 0: as free of cancellation as 2 sin²(ϑ/2), without the second
/// call of `sin`.
pub fn rodrigues<T: Scalar>(a: V3<T>, angle: T) -> M3<T> {
    let (sin, cos) = angle.sin_cos();
    let one = T::one();
    let versine = if cos > T::zero() {
        sin * sin / (one + cos)
    } else {
        one - cos
    };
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

/// `Rotation::from_axis_angle` with the fast `try_normalize` and the
/// `rodrigues` above.
pub fn from_axis_angle<T: Scalar>(axis: V3<T>, angle: T) -> Result<M3<T>, twin::AxisAngleError> {
    if !angle.is_finite() {
        return Err(twin::AxisAngleError::NonFiniteAngle);
    }
    let axis = try_normalize(axis).map_err(|e| match e {
        twin::NormalizeError::Zero => twin::AxisAngleError::ZeroAxis,
        twin::NormalizeError::NotFinite => twin::AxisAngleError::NonFiniteAxis,
    })?;
    Ok(rodrigues(axis, angle))
}

/// `Rotation::exp` with the norm taken once (ū / ‖ū‖ on the fast path)
/// and the `rodrigues` above.
pub fn exp<T: Scalar>(rotation_vector: V3<T>) -> M3<T> {
    let n2 = twin::norm_squared(rotation_vector);
    if n2 > T::min_positive_value() / T::epsilon() && n2 <= T::max_value() {
        let angle = n2.sqrt();
        return rodrigues(twin::col_div(rotation_vector, angle), angle);
    }
    exp_slow(rotation_vector)
}

#[cold]
fn exp_slow<T: Scalar>(rotation_vector: V3<T>) -> M3<T> {
    match twin::try_normalize(rotation_vector) {
        Ok(axis) => rodrigues(axis, twin::norm(rotation_vector)),
        Err(twin::NormalizeError::Zero) => twin::identity(),
        Err(twin::NormalizeError::NotFinite) => [[T::nan(); 3]; 3],
    }
}

/// A new `EulerParameters::from_rotation_vector(ϑā)`, the exponential map
/// of the Euler parameters: (cos ϑ/2, sin(ϑ/2)/ϑ · ϑā), canonical; one
/// norm, one `sin_cos`, one division. Today the way there is
/// `from_axis_angle(v, v.norm())`, which takes the norm twice and
/// normalises the axis by rescaling.
pub fn euler_from_rotation_vector<T: Scalar>(v: V3<T>) -> Result<Q4<T>, twin::AxisAngleError> {
    if !twin::is_finite(v) {
        return Err(twin::AxisAngleError::NonFiniteRotationVector);
    }
    let angle = twin::norm(v);
    if angle == T::zero() {
        return Ok([T::one(), T::zero(), T::zero(), T::zero()]);
    }
    let (sin, cos) = (angle * lit(0.5)).sin_cos();
    let k = sin / angle;
    Ok(twin::canonical([cos, v[0] * k, v[1] * k, v[2] * k]))
}

/// E · ω̃ as the rows of E crossed with ω̄, (E ω̃)ᵢ = eᵢ × ω̄: the same
/// bits as the product with the zeros of ω̃ (up to the sign of a zero),
/// 27 flops instead of 45.
fn matrix_rate<T: Scalar>(e: &M3<T>, w: &V3<T>) -> M3<T> {
    [
        twin::cross(&e[0], w),
        twin::cross(&e[1], w),
        twin::cross(&e[2], w),
    ]
}

/// The polar step ½(M + M⁻ᵀ) with M⁻ᵀ = cofactor · (1/det): one division
/// instead of nine, whose latency the single step waits for. (The step
/// only polishes rounding; its own rounding moves by an ulp.)
fn polar_step<T: Scalar>(m: &M3<T>) -> M3<T> {
    let inverse_det = T::one() / twin::det(m);
    let inverse_t = twin::map_m(twin::cofactor(m), |c| c * inverse_det);
    twin::zip_m(*m, inverse_t, |a, b| lit::<T>(0.5) * (a + b))
}

/// `EulerParameters::normalize` with the fast path of `try_normalize`:
/// q / √(q·q) when q·q is a normal number well inside the range, one
/// square root and four divisions that do not wait for one another, where
/// now a division by max |q_i| comes first; anything else falls through
/// to the current code.
pub fn euler_normalize<T: Scalar>(q: Q4<T>) -> Result<Q4<T>, twin::EulerParametersError<T>> {
    let n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if n2 > T::min_positive_value() / T::epsilon() && n2 <= T::max_value() {
        let norm = n2.sqrt();
        return Ok(q.map(|x| x / norm));
    }
    euler_normalize_slow(q)
}

#[cold]
fn euler_normalize_slow<T: Scalar>(q: Q4<T>) -> Result<Q4<T>, twin::EulerParametersError<T>> {
    twin::euler_normalize(q)
}

/// `attitude::euler_parameters_rk4_step` with the `euler_normalize` above.
pub fn euler_parameters_rk4_step<T: Scalar>(
    q: Q4<T>,
    t: T,
    h: T,
    omega: impl Fn(T) -> V3<T>,
) -> Q4<T> {
    let half = lit::<T>(0.5);
    let (w0, w_mid, w1) = (omega(t), omega(t + h * half), omega(t + h));
    let y = q;
    let f = |y: Q4<T>, w: V3<T>| twin::euler_derivative_from_body(y, w);
    let add = |a: Q4<T>, b: Q4<T>, k: T| -> Q4<T> { core::array::from_fn(|i| a[i] + k * b[i]) };
    let k1 = f(y, w0);
    let k2 = f(add(y, k1, h * half), w_mid);
    let k3 = f(add(y, k2, h * half), w_mid);
    let k4 = f(add(y, k3, h), w1);
    let sixth = h / lit(6.0);
    let next: Q4<T> =
        core::array::from_fn(|i| y[i] + sixth * (k1[i] + (k2[i] + k3[i]) * lit(2.0) + k4[i]));
    euler_normalize(next).unwrap_or(q)
}

/// `attitude::direct_step` with `matrix_rate` above and the RK4 sum as
/// y + h/6 (k1 + 2(k2 + k3) + k4), as `euler_parameters_rk4_step` already
/// forms it: 54 flops for the nine elements instead of 72.
pub fn direct_step<T: Scalar>(e: M3<T>, t: T, h: T, omega: impl Fn(T) -> V3<T>) -> M3<T> {
    let half = lit::<T>(0.5);
    let (w0, w_mid, w1) = (omega(t), omega(t + h * half), omega(t + h));
    let y = e;
    let add = |a: &M3<T>, b: &M3<T>, k: T| twin::zip_m(*a, *b, |x, y| x + k * y);
    let k1 = matrix_rate(&y, &w0);
    let k2 = matrix_rate(&add(&y, &k1, h * half), &w_mid);
    let k3 = matrix_rate(&add(&y, &k2, h * half), &w_mid);
    let k4 = matrix_rate(&add(&y, &k3, h), &w1);
    let sixth = h / lit(6.0);
    let next: M3<T> = core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            y[i][j] + sixth * (k1[i][j] + (k2[i][j] + k3[i][j]) * lit(2.0) + k4[i][j])
        })
    });
    polar_step(&next)
}

/// `attitude::exponential_step` with the `exp` above.
pub fn exponential_step<T: Scalar>(e: M3<T>, t: T, h: T, omega: impl Fn(T) -> V3<T>) -> M3<T> {
    let w = omega(t + h * lit(0.5));
    polar_step(&twin::mul(&e, &exp(twin::col_scale(w, h))))
}

fn dexp_inverse<T: Scalar>(u: &V3<T>, w: &V3<T>) -> V3<T> {
    let uxw = twin::cross(u, w);
    let uxuxw = twin::cross(u, &uxw);
    core::array::from_fn(|i| w[i] + lit::<T>(0.5) * uxw[i] + uxuxw[i] / lit(12.0))
}

/// `attitude::rkmk4_step` with the `exp` above.
pub fn rkmk4_step<T: Scalar>(e: M3<T>, t: T, h: T, omega: impl Fn(T) -> V3<T>) -> M3<T> {
    let half = lit::<T>(0.5);
    let (w0, w_mid, w1) = (omega(t), omega(t + h * half), omega(t + h));
    let scale = |v: &V3<T>, k: T| v.map(|x| x * k);
    let k1 = w0;
    let k2 = dexp_inverse(&scale(&k1, h * half), &w_mid);
    let k3 = dexp_inverse(&scale(&k2, h * half), &w_mid);
    let k4 = dexp_inverse(&scale(&k3, h), &w1);
    let sixth = h / lit(6.0);
    let u: V3<T> = core::array::from_fn(|i| sixth * (k1[i] + (k2[i] + k3[i]) * lit(2.0) + k4[i]));
    polar_step(&twin::mul(&e, &exp(u)))
}

/// The data every input of an operation shares (the twin's).
pub type Fixed = crate::k_twin::Fixed;

#[inline(always)]
fn bump_v(c: V3, z: f64) -> V3 {
    c.map(|x| x + z)
}

#[inline(always)]
fn bump_q(q: Q4, z: f64) -> Q4 {
    q.map(|x| x + z)
}

crate::ops! { "proposed";
    normalize: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| try_normalize(*p).unwrap_or(*p),
        fb |o, p| o;
    quat_to_mat: Q4 => M3,
        gen |i| plain::quat(i),
        |d, p| quaternion_to_matrix(p),
        fb |o, p| bump_q(p, o[0][0] * 0.0);
    rodrigues: (V3, f64) => M3,
        gen |i| (plain::v3(i), plain::angle(i)),
        |d, p| from_axis_angle(p.0, p.1).unwrap_or(twin::identity()),
        fb |o, p| {
            let z = o[0][0] * 0.0;
            (bump_v(p.0, z), p.1 + z)
        };
    rotvec_to_quat: V3 => Q4,
        gen |i| plain::v3(i),
        |d, p| euler_from_rotation_vector(*p).unwrap_or([1.0, 0.0, 0.0, 0.0]),
        fb |o, p| bump_v(p, o[0] * 0.0);
    direct_step: (M3, f64) => M3,
        gen |i| (plain::rot(i), plain::T + plain::DT * i as f64),
        |d, p| direct_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
    quat_rk4_step: (Q4, f64) => Q4,
        gen |i| (plain::quat(i), plain::T + plain::DT * i as f64),
        |d, p| euler_parameters_rk4_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
    exponential_step: (M3, f64) => M3,
        gen |i| (plain::rot(i), plain::T + plain::DT * i as f64),
        |d, p| exponential_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
    rkmk4_step: (M3, f64) => M3,
        gen |i| (plain::rot(i), plain::T + plain::DT * i as f64),
        |d, p| rkmk4_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
}
