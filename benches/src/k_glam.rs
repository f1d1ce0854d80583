//! glam 0.34: `DVec3`, `DMat3`, `DQuat`, written the way a glam user would.
//! glam has no attitude integrators: they are the library's algorithms
//! written with glam's operations.

use glam::{DAffine3, DMat3, DQuat, DVec3};

use crate::plain;

/// The data every input of an operation shares.
pub struct Fixed {
    pub b: DVec3,
    pub e_sr: DMat3,
    pub e_sa: DMat3,
    pub e_ab: DMat3,
    pub e_br: DMat3,
    pub q_sr: DQuat,
    pub x_sr: DAffine3,
    pub t: f64,
    pub dt: f64,
}

impl Fixed {
    #[must_use]
    pub fn new() -> Self {
        Self {
            b: v(plain::b()),
            e_sr: m(plain::e(0)),
            e_sa: m(plain::e(1)),
            e_ab: m(plain::e(2)),
            e_br: m(plain::e(3)),
            q_sr: q(plain::q()),
            x_sr: DAffine3::from_mat3_translation(m(plain::e(0)), v(plain::b())),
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
#[must_use]
pub fn v(a: [f64; 3]) -> DVec3 {
    DVec3::from_array(a)
}

/// A matrix from its rows (glam stores columns).
#[must_use]
pub fn m(r: [[f64; 3]; 3]) -> DMat3 {
    DMat3::from_cols_array_2d(&r).transpose()
}

/// A quaternion from [q0, q1, q2, q3] (glam stores x, y, z, w).
#[must_use]
pub fn q(a: [f64; 4]) -> DQuat {
    DQuat::from_xyzw(a[1], a[2], a[3], a[0])
}

#[inline(always)]
fn omega(t: f64) -> DVec3 {
    v(plain::omega(t))
}

#[inline(always)]
fn tilde(w: DVec3) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(0.0, w.z, -w.y),
        DVec3::new(-w.z, 0.0, w.x),
        DVec3::new(w.y, -w.x, 0.0),
    )
}

/// ½(M + M⁻ᵀ).
#[inline(always)]
fn polar_step(m: DMat3) -> DMat3 {
    (m + m.inverse().transpose()) * 0.5
}

/// e^{ũ} by Rodrigues, the identity for ū = 0.
#[inline(always)]
fn exp(u: DVec3) -> DMat3 {
    let angle = u.length();
    if angle > 0.0 {
        DMat3::from_axis_angle(u / angle, angle)
    } else {
        DMat3::IDENTITY
    }
}

/// `propagation::direct_step` in glam.
pub fn direct_step(e: DMat3, t: f64, h: f64, omega: impl Fn(f64) -> DVec3) -> DMat3 {
    let (w0, w_mid, w1) = (omega(t), omega(t + h * 0.5), omega(t + h));
    let f = |y: DMat3, w: DVec3| y * tilde(w);
    let k1 = f(e, w0);
    let k2 = f(e + k1 * (h * 0.5), w_mid);
    let k3 = f(e + k2 * (h * 0.5), w_mid);
    let k4 = f(e + k3 * h, w1);
    polar_step(e + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0))
}

/// `propagation::euler_parameters_rk4_step` in glam: q̇ = q ⊗ (0, ½ω̄^r), the
/// halving done to ω̄ as the library does it.
pub fn quat_rk4_step(q: DQuat, t: f64, h: f64, omega: impl Fn(f64) -> DVec3) -> DQuat {
    let (w0, w_mid, w1) = (omega(t) * 0.5, omega(t + h * 0.5) * 0.5, omega(t + h) * 0.5);
    let f = |q: DQuat, w: DVec3| q * DQuat::from_xyzw(w.x, w.y, w.z, 0.0);
    let k1 = f(q, w0);
    let k2 = f(q + k1 * (h * 0.5), w_mid);
    let k3 = f(q + k2 * (h * 0.5), w_mid);
    let k4 = f(q + k3 * h, w1);
    (q + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0)).normalize()
}

/// `propagation::exponential_step` in glam.
pub fn exponential_step(e: DMat3, t: f64, h: f64, omega: impl Fn(f64) -> DVec3) -> DMat3 {
    let w = omega(t + h * 0.5);
    polar_step(e * exp(w * h))
}

#[inline(always)]
fn dexp_inverse(u: DVec3, w: DVec3) -> DVec3 {
    let uxw = u.cross(w);
    w + uxw * 0.5 + u.cross(uxw) / 12.0
}

/// `propagation::rkmk4_step` in glam.
pub fn rkmk4_step(e: DMat3, t: f64, h: f64, omega: impl Fn(f64) -> DVec3) -> DMat3 {
    let (w0, w_mid, w1) = (omega(t), omega(t + h * 0.5), omega(t + h));
    let k1 = w0;
    let k2 = dexp_inverse(k1 * (h * 0.5), w_mid);
    let k3 = dexp_inverse(k2 * (h * 0.5), w_mid);
    let k4 = dexp_inverse(k3 * h, w1);
    let u = (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
    polar_step(e * exp(u))
}

/// Every element plus `z`: the feedback of a chain, as in `k_ours`.
#[inline(always)]
fn bump_m(m: DMat3, z: f64) -> DMat3 {
    let z = DVec3::splat(z);
    DMat3::from_cols(m.x_axis + z, m.y_axis + z, m.z_axis + z)
}

#[inline(always)]
fn bump_q(q: DQuat, z: f64) -> DQuat {
    DQuat::from_xyzw(q.x + z, q.y + z, q.z + z, q.w + z)
}

crate::ops! { "glam";
    dot: DVec3 => f64,
        gen |i| v(plain::v3(i)),
        |d, p| p.dot(d.b),
        fb |o, p| p + DVec3::splat(o * 0.0);
    cross: DVec3 => DVec3,
        gen |i| v(plain::v3(i)),
        |d, p| p.cross(d.b),
        fb |o, p| o;
    normalize: DVec3 => DVec3,
        gen |i| v(plain::v3(i)),
        |d, p| p.try_normalize().unwrap_or_else(|| *p),
        fb |o, p| o;
    mat_vec: DVec3 => DVec3,
        gen |i| v(plain::v3(i)),
        |d, p| d.e_sr * *p,
        fb |o, p| o;
    mat_t_vec: DVec3 => DVec3,
        gen |i| v(plain::v3(i)),
        |d, p| d.e_sr.transpose() * *p,
        fb |o, p| o;
    mat_mat: DMat3 => DMat3,
        gen |i| m(plain::rot(i)),
        |d, p| d.e_sr * *p,
        fb |o, p| o;
    quat_rotate: DVec3 => DVec3,
        gen |i| v(plain::v3(i)),
        |d, p| d.q_sr * *p,
        fb |o, p| o;
    quat_compose: DQuat => DQuat,
        gen |i| q(plain::quat(i)),
        |d, p| d.q_sr * *p,
        fb |o, p| o;
    quat_compose_left: DQuat => DQuat,
        gen |i| q(plain::quat(i)),
        |d, p| *p * d.q_sr,
        fb |o, p| o;
    quat_to_mat: DQuat => DMat3,
        gen |i| q(plain::quat(i)),
        |d, p| DMat3::from_quat(*p),
        fb |o, p| bump_q(p, o.x_axis.x * 0.0);
    mat_to_quat: DMat3 => DQuat,
        gen |i| m(plain::rot(i)),
        |d, p| DQuat::from_mat3(p),
        fb |o, p| bump_m(p, o.w * 0.0);
    rodrigues: (DVec3, f64) => DMat3,
        gen |i| (v(plain::v3(i)), plain::angle(i)),
        |d, p| DMat3::from_axis_angle(p.0.normalize(), p.1),
        fb |o, p| {
            let z = o.x_axis.x * 0.0;
            (p.0 + DVec3::splat(z), p.1 + z)
        };
    rotvec_to_quat: DVec3 => DQuat,
        gen |i| v(plain::v3(i)),
        |d, p| DQuat::from_scaled_axis(*p),
        fb |o, p| p + DVec3::splat(o.w * 0.0);
    direct_step: (DMat3, f64) => DMat3,
        gen |i| (m(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| direct_step(p.0, p.1, d.dt, omega),
        fb |o, p| (o, p.1 + 0.001);
    quat_rk4_step: (DQuat, f64) => DQuat,
        gen |i| (q(plain::quat(i)), plain::T + plain::DT * i as f64),
        |d, p| quat_rk4_step(p.0, p.1, d.dt, omega),
        fb |o, p| (o, p.1 + 0.001);
    exponential_step: (DMat3, f64) => DMat3,
        gen |i| (m(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| exponential_step(p.0, p.1, d.dt, omega),
        fb |o, p| (o, p.1 + 0.001);
    rkmk4_step: (DMat3, f64) => DMat3,
        gen |i| (m(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| rkmk4_step(p.0, p.1, d.dt, omega),
        fb |o, p| (o, p.1 + 0.001);
    pose_point: DVec3 => DVec3,
        gen |i| v(plain::v3(i)),
        |d, p| d.x_sr.transform_point3(*p),
        fb |o, p| o;
    pose_pose: DAffine3 => DAffine3,
        gen |i| DAffine3::from_mat3_translation(m(plain::rot(i)), v(plain::v3(i))),
        |d, p| d.x_sr * *p,
        fb |o, p| o;
    pose_inverse: DAffine3 => DAffine3,
        gen |i| DAffine3::from_mat3_translation(m(plain::rot(i)), v(plain::v3(i))),
        |d, p| p.inverse(),
        fb |o, p| o;
    chain3: DVec3 => DVec3,
        gen |i| v(plain::v3(i)),
        |d, p| d.e_sa * (d.e_ab * (d.e_br * *p)),
        fb |o, p| o;
    twist_exp: [DVec3; 2] => DAffine3,
        gen |i| [v(plain::v3(i)), v(plain::v3(i + 1))],
        |d, p| screw_motion(p[0] * d.dt, p[1] * d.dt),
        fb |o, p| p.map(|x| x + DVec3::splat(o.matrix3.x_axis.x * 0.0));
    twist_shift: [DVec3; 2] => [DVec3; 2],
        gen |i| [v(plain::v3(i)), v(plain::v3(i + 1))],
        |d, p| [p[0], p[1] + p[0].cross(d.b)],
        fb |o, p| o;
}

/// The screw motion of u = ω̄Δt, w = v̄Δt from glam's operations, as a
/// glam user would write it: the rotation from the scaled axis and
/// t̄ = w + B u × w + C u × (u × w), the closed forms with a series
/// below 10⁻⁴.
fn screw_motion(u: DVec3, w: DVec3) -> DAffine3 {
    let theta = u.length();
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
    let uw = u.cross(w);
    let t = w + b * uw + c * u.cross(uw);
    DAffine3::from_mat3_translation(DMat3::from_quat(DQuat::from_scaled_axis(u)), t)
}
