//! nalgebra 0.35: `Vector3`, `Matrix3`, `Rotation3`, `UnitQuaternion`,
//! written the way a nalgebra user would. nalgebra has no attitude
//! integrators: they are the library's algorithms, as plain functions (no
//! inline attribute, like the library's), written with nalgebra's
//! operations, on `Matrix3`.

use nalgebra::{
    Isometry3, Matrix3, Point3, Quaternion, Rotation3, Translation3, Unit, UnitQuaternion, Vector3,
};

use crate::plain;

/// The data every input of an operation shares.
pub struct Fixed {
    pub b: Vector3<f64>,
    pub e_sr: Rotation3<f64>,
    pub e_sa: Rotation3<f64>,
    pub e_ab: Rotation3<f64>,
    pub e_br: Rotation3<f64>,
    pub q_sr: UnitQuaternion<f64>,
    pub x_sr: Isometry3<f64>,
    pub t: f64,
    pub dt: f64,
}

impl Fixed {
    #[must_use]
    pub fn new() -> Self {
        Self {
            b: v(plain::b()),
            e_sr: r(plain::e(0)),
            e_sa: r(plain::e(1)),
            e_ab: r(plain::e(2)),
            e_br: r(plain::e(3)),
            q_sr: q(plain::q()),
            x_sr: iso(plain::e(0), plain::b()),
            t: plain::T,
            dt: plain::DT,
        }
    }
}

impl Default for Fixed {
    fn default() -> Self {
        Self::new()
    }
}

/// A column.
/// An isometry (nalgebra's pose: a unit quaternion and a translation)
/// from a rotation's rows and an origin.
#[must_use]
pub fn iso(r: [[f64; 3]; 3], o: [f64; 3]) -> Isometry3<f64> {
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m(r)));
    Isometry3::from_parts(Translation3::from(Vector3::from(o)), rotation)
}

#[must_use]
pub fn v(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

/// A matrix from its rows.
#[must_use]
pub fn m(r: [[f64; 3]; 3]) -> Matrix3<f64> {
    Matrix3::new(
        r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
    )
}

/// A rotation from its rows.
#[must_use]
pub fn r(rows: [[f64; 3]; 3]) -> Rotation3<f64> {
    Rotation3::from_matrix_unchecked(m(rows))
}

/// A unit quaternion from [q0, q1, q2, q3].
#[must_use]
pub fn q(a: [f64; 4]) -> UnitQuaternion<f64> {
    UnitQuaternion::new_unchecked(Quaternion::new(a[0], a[1], a[2], a[3]))
}

#[inline(always)]
fn omega(t: f64) -> Vector3<f64> {
    v(plain::omega(t))
}

/// ½(M + M⁻ᵀ).
#[inline(always)]
fn polar_step(m: Matrix3<f64>) -> Matrix3<f64> {
    (m + m.try_inverse().unwrap_or(m).transpose()) * 0.5
}

/// `propagation::direct_step` in nalgebra.
pub fn direct_step(
    e: Matrix3<f64>,
    t: f64,
    h: f64,
    omega: impl Fn(f64) -> Vector3<f64>,
) -> Matrix3<f64> {
    let (w0, w_mid, w1) = (omega(t), omega(t + h * 0.5), omega(t + h));
    let f = |y: Matrix3<f64>, w: Vector3<f64>| y * w.cross_matrix();
    let k1 = f(e, w0);
    let k2 = f(e + k1 * (h * 0.5), w_mid);
    let k3 = f(e + k2 * (h * 0.5), w_mid);
    let k4 = f(e + k3 * h, w1);
    polar_step(e + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0))
}

/// `propagation::euler_parameters_rk4_step` in nalgebra: q̇ = q ⊗ (0, ½ω̄^r),
/// the halving done to ω̄ as the library does it.
pub fn quat_rk4_step(
    q: UnitQuaternion<f64>,
    t: f64,
    h: f64,
    omega: impl Fn(f64) -> Vector3<f64>,
) -> UnitQuaternion<f64> {
    let (w0, w_mid, w1) = (omega(t) * 0.5, omega(t + h * 0.5) * 0.5, omega(t + h) * 0.5);
    let y = q.into_inner();
    let f = |q: Quaternion<f64>, w: Vector3<f64>| q * Quaternion::from_imag(w);
    let k1 = f(y, w0);
    let k2 = f(y + k1 * (h * 0.5), w_mid);
    let k3 = f(y + k2 * (h * 0.5), w_mid);
    let k4 = f(y + k3 * h, w1);
    UnitQuaternion::new_normalize(y + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0))
}

/// `propagation::exponential_step` in nalgebra.
pub fn exponential_step(
    e: Matrix3<f64>,
    t: f64,
    h: f64,
    omega: impl Fn(f64) -> Vector3<f64>,
) -> Matrix3<f64> {
    let w = omega(t + h * 0.5);
    polar_step(e * Rotation3::new(w * h).into_inner())
}

#[inline(always)]
fn dexp_inverse(u: Vector3<f64>, w: Vector3<f64>) -> Vector3<f64> {
    let uxw = u.cross(&w);
    w + uxw * 0.5 + u.cross(&uxw) / 12.0
}

/// `propagation::rkmk4_step` in nalgebra.
pub fn rkmk4_step(
    e: Matrix3<f64>,
    t: f64,
    h: f64,
    omega: impl Fn(f64) -> Vector3<f64>,
) -> Matrix3<f64> {
    let (w0, w_mid, w1) = (omega(t), omega(t + h * 0.5), omega(t + h));
    let k1 = w0;
    let k2 = dexp_inverse(k1 * (h * 0.5), w_mid);
    let k3 = dexp_inverse(k2 * (h * 0.5), w_mid);
    let k4 = dexp_inverse(k3 * h, w1);
    let u = (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
    polar_step(e * Rotation3::new(u).into_inner())
}

/// Every element plus `z`: the feedback of a chain, as in `k_ours`.
#[inline(always)]
fn bump_q(q: UnitQuaternion<f64>, z: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::new_unchecked(Quaternion::new(q.w + z, q.i + z, q.j + z, q.k + z))
}

crate::ops! { "nalgebra";
    dot: Vector3<f64> => f64,
        gen |i| v(plain::v3(i)),
        |d, p| p.dot(&d.b),
        fb |o, p| p.add_scalar(o * 0.0);
    cross: Vector3<f64> => Vector3<f64>,
        gen |i| v(plain::v3(i)),
        |d, p| p.cross(&d.b),
        fb |o, p| o;
    normalize: Vector3<f64> => Vector3<f64>,
        gen |i| v(plain::v3(i)),
        |d, p| p.try_normalize(0.0).unwrap_or_else(|| *p),
        fb |o, p| o;
    mat_vec: Vector3<f64> => Vector3<f64>,
        gen |i| v(plain::v3(i)),
        |d, p| d.e_sr * p,
        fb |o, p| o;
    mat_t_vec: Vector3<f64> => Vector3<f64>,
        gen |i| v(plain::v3(i)),
        |d, p| d.e_sr.inverse_transform_vector(p),
        fb |o, p| o;
    mat_mat: Rotation3<f64> => Rotation3<f64>,
        gen |i| r(plain::rot(i)),
        |d, p| d.e_sr * p,
        fb |o, p| o;
    quat_rotate: Vector3<f64> => Vector3<f64>,
        gen |i| v(plain::v3(i)),
        |d, p| d.q_sr * p,
        fb |o, p| o;
    quat_compose: UnitQuaternion<f64> => UnitQuaternion<f64>,
        gen |i| q(plain::quat(i)),
        |d, p| d.q_sr * p,
        fb |o, p| o;
    quat_compose_left: UnitQuaternion<f64> => UnitQuaternion<f64>,
        gen |i| q(plain::quat(i)),
        |d, p| p * d.q_sr,
        fb |o, p| o;
    quat_to_mat: UnitQuaternion<f64> => Rotation3<f64>,
        gen |i| q(plain::quat(i)),
        |d, p| p.to_rotation_matrix(),
        fb |o, p| bump_q(p, o[(0, 0)] * 0.0);
    mat_to_quat: Rotation3<f64> => UnitQuaternion<f64>,
        gen |i| r(plain::rot(i)),
        |d, p| UnitQuaternion::from_rotation_matrix(p),
        fb |o, p| Rotation3::from_matrix_unchecked(p.into_inner().add_scalar(o.w * 0.0));
    rodrigues: (Vector3<f64>, f64) => Rotation3<f64>,
        gen |i| (v(plain::v3(i)), plain::angle(i)),
        |d, p| Rotation3::from_axis_angle(&Unit::new_normalize(p.0), p.1),
        fb |o, p| {
            let z = o[(0, 0)] * 0.0;
            (p.0.add_scalar(z), p.1 + z)
        };
    rotvec_to_quat: Vector3<f64> => UnitQuaternion<f64>,
        gen |i| v(plain::v3(i)),
        |d, p| UnitQuaternion::from_scaled_axis(*p),
        fb |o, p| p.add_scalar(o.w * 0.0);
    direct_step: (Matrix3<f64>, f64) => Matrix3<f64>,
        gen |i| (m(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| direct_step(p.0, p.1, d.dt, omega),
        fb |o, p| (o, p.1 + 0.001);
    quat_rk4_step: (UnitQuaternion<f64>, f64) => UnitQuaternion<f64>,
        gen |i| (q(plain::quat(i)), plain::T + plain::DT * i as f64),
        |d, p| quat_rk4_step(p.0, p.1, d.dt, omega),
        fb |o, p| (o, p.1 + 0.001);
    exponential_step: (Matrix3<f64>, f64) => Matrix3<f64>,
        gen |i| (m(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| exponential_step(p.0, p.1, d.dt, omega),
        fb |o, p| (o, p.1 + 0.001);
    rkmk4_step: (Matrix3<f64>, f64) => Matrix3<f64>,
        gen |i| (m(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| rkmk4_step(p.0, p.1, d.dt, omega),
        fb |o, p| (o, p.1 + 0.001);
    pose_point: Point3<f64> => Point3<f64>,
        gen |i| Point3::from(plain::v3(i)),
        |d, p| d.x_sr * p,
        fb |o, p| o;
    pose_pose: Isometry3<f64> => Isometry3<f64>,
        gen |i| iso(plain::rot(i), plain::v3(i)),
        |d, p| d.x_sr * p,
        fb |o, p| o;
    pose_inverse: Isometry3<f64> => Isometry3<f64>,
        gen |i| iso(plain::rot(i), plain::v3(i)),
        |d, p| p.inverse(),
        fb |o, p| o;
    chain3: Vector3<f64> => Vector3<f64>,
        gen |i| v(plain::v3(i)),
        |d, p| d.e_sa * (d.e_ab * (d.e_br * p)),
        fb |o, p| o;
    twist_exp: [Vector3<f64>; 2] => Isometry3<f64>,
        gen |i| [Vector3::from(plain::v3(i)), Vector3::from(plain::v3(i + 1))],
        |d, p| screw_motion(p[0] * d.dt, p[1] * d.dt),
        fb |o, p| p.map(|x| x.add_scalar(o.translation.vector.x * 0.0));
    twist_shift: [Vector3<f64>; 2] => [Vector3<f64>; 2],
        gen |i| [Vector3::from(plain::v3(i)), Vector3::from(plain::v3(i + 1))],
        |d, p| [p[0], p[1] + p[0].cross(&d.b)],
        fb |o, p| o;
}

/// The screw motion of u = ω̄Δt, w = v̄Δt from nalgebra's operations, as
/// a nalgebra user would write it (nalgebra has no SE(3) exponential): the
/// rotation from the scaled axis and t̄ = w + B u × w + C u × (u × w), the
/// closed forms with a series below 10⁻⁴.
fn screw_motion(u: Vector3<f64>, w: Vector3<f64>) -> Isometry3<f64> {
    let theta = u.norm();
    let (b, c) = if theta < 1e-4 {
        let t2 = theta * theta;
        (0.5 - t2 / 24.0, 1.0 / 6.0 - t2 / 120.0)
    } else {
        let t2 = theta * theta;
        (
            (1.0 - theta.cos()) / t2,
            (theta - theta.sin()) / (t2 * theta),
        )
    };
    let uw = u.cross(&w);
    let t = w + uw * b + u.cross(&uw) * c;
    Isometry3::from_parts(Translation3::from(t), UnitQuaternion::from_scaled_axis(u))
}
