//! The untagged twin ([`crate::twin`]): the same kernels on plain arrays.

use crate::plain;
use crate::twin::{self, Cols, Q4, V3};

/// The data every input of an operation shares.
pub struct Fixed {
    pub b: V3,
    pub e_sr: Cols,
    pub e_sa: Cols,
    pub e_ab: Cols,
    pub e_br: Cols,
    pub q_sr: Q4,
    pub t: f64,
    pub dt: f64,
}

impl Fixed {
    #[must_use]
    pub fn new() -> Self {
        Self {
            b: plain::b(),
            e_sr: twin::from_rows(plain::e(0)),
            e_sa: twin::from_rows(plain::e(1)),
            e_ab: twin::from_rows(plain::e(2)),
            e_br: twin::from_rows(plain::e(3)),
            q_sr: plain::q(),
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

/// Every element plus `z`: the feedback of a chain, as in `k_ours`.
#[inline(always)]
fn bump_v(c: V3, z: f64) -> V3 {
    c.map(|x| x + z)
}

#[inline(always)]
fn bump_m(m: Cols, z: f64) -> Cols {
    Cols(m.0.map(|r| r.map(|x| x + z)))
}

#[inline(always)]
fn bump_q(q: Q4, z: f64) -> Q4 {
    q.map(|x| x + z)
}

crate::ops! { "twin";
    dot: V3 => f64,
        gen |i| plain::v3(i),
        |d, p| twin::col_dot(*p, d.b),
        fb |o, p| bump_v(p, o * 0.0);
    cross: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| twin::col_cross(*p, d.b),
        fb |o, p| o;
    normalize: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| twin::try_normalize(*p).unwrap_or_else(|_| *p),
        fb |o, p| o;
    mat_vec: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| twin::tr_mul_col(d.e_sr, *p),
        fb |o, p| o;
    mat_t_vec: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| twin::tr_mul_col(twin::tr_transpose(d.e_sr), *p),
        fb |o, p| o;
    mat_mat: Cols => Cols,
        gen |i| twin::from_rows(plain::rot(i)),
        |d, p| twin::tr_mul_tr(d.e_sr, *p),
        fb |o, p| o;
    quat_rotate: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| twin::euler_rotate(d.q_sr, *p),
        fb |o, p| o;
    quat_compose: Q4 => Q4,
        gen |i| plain::quat(i),
        |d, p| twin::euler_mul(d.q_sr, *p),
        fb |o, p| o;
    quat_compose_left: Q4 => Q4,
        gen |i| plain::quat(i),
        |d, p| twin::euler_mul(*p, d.q_sr),
        fb |o, p| o;
    quat_to_mat: Q4 => Cols,
        gen |i| plain::quat(i),
        |d, p| twin::euler_to_transform(*p),
        fb |o, p| bump_q(p, o.0[0][0] * 0.0);
    mat_to_quat: Cols => Q4,
        gen |i| twin::from_rows(plain::rot(i)),
        |d, p| twin::euler_from_transform(*p),
        fb |o, p| bump_m(p, o[0] * 0.0);
    rodrigues: (V3, f64) => Cols,
        gen |i| (plain::v3(i), plain::angle(i)),
        |d, p| twin::from_axis_angle(p.0, p.1).unwrap_or_else(|_| Cols(twin::identity())),
        fb |o, p| {
            let z = o.0[0][0] * 0.0;
            (bump_v(p.0, z), p.1 + z)
        };
    rotvec_to_quat: V3 => Q4,
        gen |i| plain::v3(i),
        |d, p| twin::euler_from_rotation_vector(*p).unwrap_or_else(|_| [1.0, 0.0, 0.0, 0.0]),
        fb |o, p| bump_v(p, o[0] * 0.0);
    direct_step: (Cols, f64) => Cols,
        gen |i| (twin::from_rows(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| twin::direct_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
    quat_rk4_step: (Q4, f64) => Q4,
        gen |i| (plain::quat(i), plain::T + plain::DT * i as f64),
        |d, p| twin::euler_parameters_rk4_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
    exponential_step: (Cols, f64) => Cols,
        gen |i| (twin::from_rows(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| twin::exponential_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
    rkmk4_step: (Cols, f64) => Cols,
        gen |i| (twin::from_rows(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| twin::rkmk4_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
    chain3: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| twin::tr_mul_col(d.e_sa, twin::tr_mul_col(d.e_ab, twin::tr_mul_col(d.e_br, *p))),
        fb |o, p| o;
}
