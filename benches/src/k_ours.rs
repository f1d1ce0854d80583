//! hassenpflug, tagged: every operation through the public API.

use hassenpflug::kinematics::{AngularVelocity, TimeStep, Twist, Velocity};
use hassenpflug::propagation;
use hassenpflug::{Column, EulerParameters, Point, Pose, Rotation, Transform};

use crate::plain;

hassenpflug::frame! {
    /// The stationary base.
    pub S = "s";
    /// The rotating base.
    pub R = "r";
    /// The first intermediate base of the chain.
    pub A = "a";
    /// The second intermediate base of the chain.
    pub B = "b";
}

/// The data every input of an operation shares.
pub struct Fixed {
    pub b: Column<S>,
    pub e_sr: Transform<S, R>,
    pub e_sa: Transform<S, A>,
    pub e_ab: Transform<A, B>,
    pub e_br: Transform<B, R>,
    pub q_sr: EulerParameters<S, R>,
    pub x_sr: Pose<S, R>,
    pub t: f64,
    pub dt: f64,
}

impl Fixed {
    #[must_use]
    pub fn new() -> Self {
        Self {
            b: col(plain::b()),
            e_sr: tr(plain::e(0)),
            e_sa: tr(plain::e(1)),
            e_ab: tr(plain::e(2)),
            e_br: tr(plain::e(3)),
            q_sr: ep(plain::q()),
            x_sr: Pose::new(tr(plain::e(0)), Point::from_array(plain::b())),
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

fn col<X>(a: [f64; 3]) -> Column<X> {
    Column::from_array(a)
}

fn tr<X, Y>(m: [[f64; 3]; 3]) -> Transform<X, Y> {
    Transform::try_from_rows(m).expect("a rotation")
}

fn ep<X, Y>(q: [f64; 4]) -> EulerParameters<X, Y> {
    EulerParameters::try_from_wxyz(q).expect("unit")
}

/// ω̄^r of r relative to s, in r.
#[inline(always)]
fn omega(t: f64) -> AngularVelocity<R, R, S> {
    AngularVelocity::from_array(plain::omega(t))
}

/// Every element plus `z` (a zero that the compiler cannot fold away): the
/// feedback of a chain, so that every input depends on the last result.
#[inline(always)]
fn bump_v<X>(c: Column<X>, z: f64) -> Column<X> {
    Column::from_array(c.to_array().map(|x| x + z))
}

#[inline(always)]
fn bump_m<X, Y>(m: Transform<X, Y>, z: f64) -> Transform<X, Y> {
    Transform::from_rows_unchecked(m.to_rows().map(|r| r.map(|x| x + z)))
}

#[inline(always)]
fn bump_q<X, Y>(q: EulerParameters<X, Y>, z: f64) -> EulerParameters<X, Y> {
    EulerParameters::from_wxyz_unchecked(q.to_wxyz().map(|x| x + z))
}

crate::ops! { "ours";
    dot: Column<S> => f64,
        gen |i| col(plain::v3(i)),
        |d, p| p.dot(d.b),
        fb |o, p| bump_v(p, o * 0.0);
    cross: Column<S> => Column<S>,
        gen |i| col(plain::v3(i)),
        |d, p| p.cross(d.b),
        fb |o, p| o;
    normalize: Column<S> => Column<S>,
        gen |i| col(plain::v3(i)),
        |d, p| p.try_normalize().unwrap_or_else(|_| *p),
        fb |o, p| o;
    mat_vec: Column<R> => Column<S>,
        gen |i| col(plain::v3(i)),
        |d, p| d.e_sr * *p,
        fb |o, p| o.retag();
    mat_t_vec: Column<S> => Column<R>,
        gen |i| col(plain::v3(i)),
        |d, p| d.e_sr.transpose() * *p,
        fb |o, p| o.retag();
    mat_mat: Transform<R, S> => Transform<S, S>,
        gen |i| tr(plain::rot(i)),
        |d, p| d.e_sr * *p,
        fb |o, p| o.retag();
    quat_rotate: Column<R> => Column<S>,
        gen |i| col(plain::v3(i)),
        |d, p| d.q_sr.rotate(*p),
        fb |o, p| o.retag();
    quat_compose: EulerParameters<R, S> => EulerParameters<S, S>,
        gen |i| ep(plain::quat(i)),
        |d, p| d.q_sr * *p,
        fb |o, p| EulerParameters::from_wxyz_unchecked(o.to_wxyz());
    quat_compose_left: EulerParameters<S, S> => EulerParameters<S, R>,
        gen |i| ep(plain::quat(i)),
        |d, p| *p * d.q_sr,
        fb |o, p| EulerParameters::from_wxyz_unchecked(o.to_wxyz());
    quat_to_mat: EulerParameters<S, R> => Transform<S, R>,
        gen |i| ep(plain::quat(i)),
        |d, p| p.to_transform(),
        fb |o, p| bump_q(p, o[(0, 0)] * 0.0);
    mat_to_quat: Transform<S, R> => EulerParameters<S, R>,
        gen |i| tr(plain::rot(i)),
        |d, p| EulerParameters::from_transform(*p),
        fb |o, p| bump_m(p, o.to_wxyz()[0] * 0.0);
    rodrigues: (Column<S>, f64) => Rotation<S>,
        gen |i| (col(plain::v3(i)), plain::angle(i)),
        |d, p| Rotation::try_from_axis_angle(p.0, p.1).unwrap_or_else(|_| Rotation::identity()),
        fb |o, p| {
            let z = o[(0, 0)] * 0.0;
            (bump_v(p.0, z), p.1 + z)
        };
    rotvec_to_quat: Column<S> => EulerParameters<S, R>,
        gen |i| col(plain::v3(i)),
        |d, p| EulerParameters::try_exp(*p).unwrap_or_else(|_| EulerParameters::identity()),
        fb |o, p| bump_v(p, o.to_wxyz()[0] * 0.0);
    direct_step: (Transform<S, R>, f64) => Transform<S, R>,
        gen |i| (tr(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| propagation::direct_step(p.0, p.1, TimeStep(d.dt), omega),
        fb |o, p| (o, p.1 + 0.001);
    quat_rk4_step: (EulerParameters<S, R>, f64) => EulerParameters<S, R>,
        gen |i| (ep(plain::quat(i)), plain::T + plain::DT * i as f64),
        |d, p| propagation::euler_parameters_rk4_step(p.0, p.1, TimeStep(d.dt), omega),
        fb |o, p| (o, p.1 + 0.001);
    exponential_step: (Transform<S, R>, f64) => Transform<S, R>,
        gen |i| (tr(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| propagation::exponential_step(p.0, p.1, TimeStep(d.dt), omega),
        fb |o, p| (o, p.1 + 0.001);
    rkmk4_step: (Transform<S, R>, f64) => Transform<S, R>,
        gen |i| (tr(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| propagation::rkmk4_step(p.0, p.1, TimeStep(d.dt), omega),
        fb |o, p| (o, p.1 + 0.001);
    pose_point: Point<R> => Point<S>,
        gen |i| Point::from_array(plain::v3(i)),
        |d, p| d.x_sr * *p,
        fb |o, p| o.retag();
    pose_pose: Pose<R, R> => Pose<S, R>,
        gen |i| Pose::new(tr(plain::rot(i)), Point::from_array(plain::v3(i))),
        |d, p| d.x_sr * *p,
        fb |o, p| o.retag();
    pose_inverse: Pose<S, R> => Pose<R, S>,
        gen |i| Pose::new(tr(plain::rot(i)), Point::from_array(plain::v3(i))),
        |d, p| p.inverse(),
        fb |o, p| o.retag();
    chain3: Column<R> => Column<S>,
        gen |i| col(plain::v3(i)),
        |d, p| d.e_sa * (d.e_ab * (d.e_br * *p)),
        fb |o, p| o.retag();
    twist_exp: Twist<R, R, S> => hassenpflug::pose::RigidMotion<R>,
        gen |i| twist(i),
        |d, p| p.exp(TimeStep(d.dt)),
        fb |o, p| bump_t(p, o.rotation()[(0, 0)] * 0.0);
    twist_shift: Twist<R, R, S> => Twist<R, A, S>,
        gen |i| twist(i),
        |d, p| p.shift::<A>(Point::from_array(d.b.to_array())),
        fb |o, p| o.retag();
}

/// The i-th twist: ω̄ and v̄ from the shared inputs.
fn twist(i: usize) -> Twist<R, R, S> {
    Twist::new(
        AngularVelocity::from_array(plain::v3(i)),
        Velocity::from_array(plain::v3(i + 1)),
    )
}

#[inline(always)]
fn bump_t(t: Twist<R, R, S>, z: f64) -> Twist<R, R, S> {
    let x = t.to_array().map(|x| x + z);
    Twist::new(
        AngularVelocity::from_array([x[0], x[1], x[2]]),
        Velocity::from_array([x[3], x[4], x[5]]),
    )
}
