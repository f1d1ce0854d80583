//! Frames that move: the velocity and acceleration of a point of a moving
//! frame, the composition of twists, against finite differences of
//! closed-form motions (the off-axis turntable with a bead sliding on a
//! rod, a translating and spinning body); the screw motion of a twist and
//! its logarithm against a double-double reference at every angle from 0
//! to past π.

use hassenpflug_test_support as common;

use common::double_double::Dd;
use common::finite_difference::{d1, d1_bound, d2, d2_bound, derivative_bound, flat, Worst, TIMES};
use common::reference::{self, DdMat3};
use common::SplitMix64;
use hassenpflug::kinematics::{
    Acceleration, AngularAcceleration, AngularVelocity, SpatialAcceleration, TimeStep, Twist,
    TwistError, Velocity,
};
use hassenpflug::pose::RigidMotion;
use hassenpflug::{Column, Point, Pose, Rotation, Transform};

hassenpflug::frame! {
    /// The room.
    pub S = "s";
    /// The turntable, or the moving body.
    pub R = "r";
    /// A frame moving on the turntable.
    pub Q = "q";
}

const EPS: f64 = f64::EPSILON;

/// A motion of frame r in frame s: turning about the fixed unit axis ā by
/// θ(t) = θ₀ + ω₀t + ½αt², its origin at c̄(t) = c̄₀ + v̄₀t + ½āt² (in s);
/// and a point P moving in r along p̄(t) = p̄₀ + p̄₁t + ½p̄₂t² (in r), a
/// bead sliding on a rod that the table carries.
#[derive(Clone, Copy)]
struct Motion {
    axis: [f64; 3],
    theta: [f64; 3],
    origin: [[f64; 3]; 3],
    bead: [[f64; 3]; 3],
}

fn quadratic(c: [f64; 3], t: f64) -> [f64; 3] {
    [c[0] + c[1] * t + 0.5 * c[2] * t * t, c[1] + c[2] * t, c[2]]
}

fn vec_quadratic(c: [[f64; 3]; 3], t: f64) -> [[f64; 3]; 3] {
    let at = |k: usize| quadratic([c[0][k], c[1][k], c[2][k]], t);
    let (x, y, z) = (at(0), at(1), at(2));
    [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
}

impl Motion {
    fn e_sr(&self, t: f64) -> Transform<S, R> {
        let theta = quadratic(self.theta, t)[0];
        Transform::from_rotation(
            Rotation::try_from_axis_angle(Column::from_array(self.axis), theta).unwrap(),
        )
    }

    /// r̄^s_P(t), the point's position in the room.
    fn position(&self, t: f64) -> [f64; 3] {
        let pose = Pose::new(
            self.e_sr(t),
            Point::from_array(vec_quadratic(self.origin, t)[0]),
        );
        (pose * Point::<R>::from_array(vec_quadratic(self.bead, t)[0])).to_array()
    }

    /// The body twist and spatial acceleration of r relative to s, in r.
    fn twist(&self, t: f64) -> (Twist<R, R, S>, SpatialAcceleration<R, R, S>) {
        let th = quadratic(self.theta, t);
        let e_rs = self.e_sr(t).transpose();
        let c = vec_quadratic(self.origin, t);
        let unit = Column::<R>::from_array(self.axis).try_normalize().unwrap();
        let twist = Twist::new(
            AngularVelocity::from_column(unit * th[1]),
            e_rs * Velocity::<S, S>::from_array(c[1]),
        );
        let acceleration = SpatialAcceleration::new(
            AngularAcceleration::from_column(unit * th[2]),
            e_rs * Acceleration::<S, S>::from_array(c[2]),
        );
        (twist, acceleration)
    }
}

fn motions() -> Vec<(&'static str, Motion)> {
    vec![
        (
            // The turntable: its axis ē₃ off the room's origin, speeding
            // up; the bead slides outwards along the table's ē₁.
            "off-axis turntable, bead on a rod",
            Motion {
                axis: [0.0, 0.0, 1.0],
                theta: [0.3, 2.0, 0.5],
                origin: [[1.5, -0.75, 0.25], [0.0; 3], [0.0; 3]],
                bead: [[0.2, 0.0, 0.1], [0.4, 0.0, 0.0], [-0.3, 0.0, 0.0]],
            },
        ),
        (
            // A body translating with acceleration and spinning about a
            // tilted axis, a point moving in it on a parabola.
            "translating, spinning body",
            Motion {
                axis: [0.3, -0.5, 0.8],
                theta: [-0.2, 1.3, -0.4],
                origin: [[2.0, 1.0, -3.0], [0.5, -1.5, 0.25], [0.1, 0.2, -0.3]],
                bead: [[0.5, -0.25, 0.75], [-0.2, 0.3, 0.1], [0.05, -0.1, 0.2]],
            },
        ),
    ]
}

/// v̄^s_P = v̄^s_{O_r} + E^s_r (ṙ^r_P + ω̃^r r̄^r_P) and the acceleration with
/// its Euler, centripetal and Coriolis terms, against the fourth- and
/// sixth-order central differences of the point's closed-form path.
#[test]
fn point_velocity_and_acceleration_against_finite_differences() {
    let velocity = Worst::new("v̄_P of a moving frame's point");
    let acceleration = Worst::new("ā_P of a moving frame's point");
    for (name, m) in motions() {
        let path = |t: f64| m.position(t);
        let size = (-1..=4).map(|t| {
            path(f64::from(t))
                .iter()
                .fold(0.0f64, |a, x| a.max(x.abs()))
        });
        let delta = 8.0 * EPS * size.fold(1.0f64, f64::max);
        let m5 = derivative_bound(&path, 5);
        let m8 = derivative_bound(&path, 8);
        for t in TIMES {
            let (twist, accel) = m.twist(t);
            let bead = vec_quadratic(m.bead, t);
            let p = Point::<R>::from_array(bead[0]);
            let e = m.e_sr(t);
            let v: Velocity<S, S> = e * twist.velocity_of(p, Velocity::from_array(bead[1]));
            let a: Acceleration<S, S> = e * twist.acceleration_of(
                p,
                Velocity::from_array(bead[1]),
                Acceleration::from_array(bead[2]),
                accel,
            );
            let fd_v = d1(&path, t);
            let fd_a = d2(&path, t);
            let err_v = (0..3).fold(0.0f64, |w, i| w.max((v.to_array()[i] - fd_v[i]).abs()));
            let err_a = (0..3).fold(0.0f64, |w, i| w.max((a.to_array()[i] - fd_a[i]).abs()));
            velocity.check(
                name,
                err_v,
                d1_bound(delta, m5) + 16.0 * EPS * size_of(fd_v),
            );
            acceleration.check(
                name,
                err_a,
                d2_bound(delta, m8) + 16.0 * EPS * size_of(fd_a),
            );
        }
    }
}

fn size_of(x: [f64; 3]) -> f64 {
    x.iter().fold(1.0f64, |a, v| a.max(v.abs()))
}

/// The twist of q relative to s composed from q relative to r (a second
/// turntable riding on the first) and r relative to s: its angular part
/// against ω̃^s = Ė^s_q E^q_s and its linear part against the velocity of
/// q's origin, both by finite differences of the composed pose.
#[test]
fn composed_twists_against_finite_differences() {
    let worst = Worst::new("twist of q rel. s, composed");
    let (_, outer) = motions()[1];
    let inner = Motion {
        axis: [0.0, 1.0, 0.0],
        theta: [0.4, -0.9, 0.3],
        origin: [[0.3, 0.2, -0.1], [0.2, 0.0, 0.1], [0.0, 0.05, 0.0]],
        bead: [[0.0; 3]; 3],
    };
    let pose_sq = |t: f64| {
        let x_sr = Pose::new(
            outer.e_sr(t),
            Point::<S>::from_array(vec_quadratic(outer.origin, t)[0]),
        );
        let e_rq: Transform<R, Q> = inner.e_sr(t).retag();
        let x_rq = Pose::new(
            e_rq,
            Point::<R>::from_array(vec_quadratic(inner.origin, t)[0]),
        );
        x_sr * x_rq
    };
    let origin = |t: f64| pose_sq(t).origin().to_array();
    let rows = |t: f64| flat(pose_sq(t).transform().to_rows());
    let m5_origin = derivative_bound(&origin, 5);
    let m5_rows = derivative_bound(&rows, 5);
    for t in TIMES {
        let (twist_rs, _) = outer.twist(t);
        let (inner_twist, _) = inner.twist(t);
        // The inner motion's twist is of q relative to r, in q; in r:
        let e_rq: Transform<R, Q> = inner.e_sr(t).retag();
        let q_in_r: Twist<R, Q, R> = e_rq * inner_twist.retag::<Q, Q, R>();
        let origin_of_q = Point::<R>::from_array(vec_quadratic(inner.origin, t)[0]);
        let composed: Twist<R, Q, S> = twist_rs.compose(q_in_r, origin_of_q);
        let e_sr = outer.e_sr(t);
        let in_s: Twist<S, Q, S> = e_sr * composed;
        let v_fd = d1(&origin, t);
        let e_dot = d1(&rows, t);
        let e = pose_sq(t).transform().to_rows();
        // ω̃^s = Ė Eᵀ: (ω̃)₃₂, (ω̃)₁₃, (ω̃)₂₁.
        let w_tilde = |i: usize, j: usize| (0..3).map(|k| e_dot[3 * i + k] * e[j][k]).sum::<f64>();
        let w_fd = [w_tilde(2, 1), w_tilde(0, 2), w_tilde(1, 0)];
        let x = in_s.to_array();
        let err_w = (0..3).fold(0.0f64, |m, i| m.max((x[i] - w_fd[i]).abs()));
        let err_v = (0..3).fold(0.0f64, |m, i| m.max((x[3 + i] - v_fd[i]).abs()));
        worst.check("ω", err_w, 3.0 * d1_bound(8.0 * EPS, m5_rows) + 16.0 * EPS);
        worst.check(
            "v of O_q",
            err_v,
            d1_bound(64.0 * EPS, m5_origin) + 64.0 * EPS,
        );
    }

    // The spatial acceleration, composed with the Coriolis term: against
    // the derivative of ω̄^s_qs (the composed twist's, checked above) and
    // the second derivative of q's origin.
    let acceleration = Worst::new("spatial acceleration of q rel. s, composed");
    let composed_at = |t: f64| {
        let (twist_rs, accel_rs) = outer.twist(t);
        let (inner_twist, inner_accel) = inner.twist(t);
        let e_rq: Transform<R, Q> = inner.e_sr(t).retag();
        let q_in_r: Twist<R, Q, R> = e_rq * inner_twist.retag::<Q, Q, R>();
        let x = inner_accel.to_array();
        let q_accel_in_r: SpatialAcceleration<R, Q, R> = e_rq
            * SpatialAcceleration::<Q, Q, R>::new(
                AngularAcceleration::from_array([x[0], x[1], x[2]]),
                Acceleration::from_array([x[3], x[4], x[5]]),
            );
        let origin_of_q = Point::<R>::from_array(vec_quadratic(inner.origin, t)[0]);
        let e_sr = outer.e_sr(t);
        let twist: Twist<S, Q, S> = e_sr * twist_rs.compose(q_in_r, origin_of_q);
        let accel: SpatialAcceleration<S, Q, S> =
            e_sr * twist_rs.compose_acceleration(accel_rs, q_in_r, q_accel_in_r, origin_of_q);
        (twist.to_array(), accel.to_array())
    };
    let omega_s = |t: f64| {
        let x = composed_at(t).0;
        [x[0], x[1], x[2]]
    };
    let m5_omega = derivative_bound(&omega_s, 5);
    let m8_origin = derivative_bound(&origin, 8);
    for t in TIMES {
        let a = composed_at(t).1;
        let alpha_fd = d1(&omega_s, t);
        let a_fd = d2(&origin, t);
        let err_alpha = (0..3).fold(0.0f64, |m, i| m.max((a[i] - alpha_fd[i]).abs()));
        let err_a = (0..3).fold(0.0f64, |m, i| m.max((a[3 + i] - a_fd[i]).abs()));
        acceleration.check("ω̇", err_alpha, d1_bound(64.0 * EPS, m5_omega) + 64.0 * EPS);
        acceleration.check(
            "a of O_q",
            err_a,
            d2_bound(64.0 * EPS, m8_origin) + 64.0 * EPS,
        );
    }
}

/// The screw motion in double-double: R̄ = e^{ũ} (the reference's
/// exponential map) and t̄ = V w̄ with V's coefficients from the closed
/// forms, or their series where θ is below 10⁻⁸ (where the closed forms
/// cancel even in double-double).
fn exp_reference(u: [f64; 3], w: [f64; 3]) -> (DdMat3, [Dd; 3]) {
    let r = reference::exp_map(u);
    let theta = reference::norm(u);
    let (b, c) = if theta.hi < 1e-8 {
        let t2 = theta.sqr();
        (Dd::from(0.5) - t2 / 24.0, Dd::from(1.0 / 6.0) - t2 / 120.0)
    } else {
        let (s, _) = theta.sin_cos();
        let half = (theta * 0.5).sin();
        (
            (half.sqr() * 2.0) / theta.sqr(),
            (theta - s) / (theta.sqr() * theta),
        )
    };
    let ud = u.map(Dd::from);
    let wd = w.map(Dd::from);
    let cross = |a: [Dd; 3], b: [Dd; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let uw = cross(ud, wd);
    let uuw = cross(ud, uw);
    (r, core::array::from_fn(|i| wd[i] + b * uw[i] + c * uuw[i]))
}

/// exp of a twist times Δt at every angle, against the double-double screw
/// motion, at angles from 0 to 5: the rotation within 4 ε per element
/// (measured 2.85 ε), the
/// translation within 2 ε (1 + θ) ‖w̄‖ (measured 0.76); and its logarithm
/// back to the twist within 4 ε (1 + ‖ū‖ + ‖w̄‖) (measured 2.4) below
/// π − 10⁻³ (nearer π the axis is ill-conditioned in the rotation itself).
#[test]
fn screw_motion_and_its_logarithm_at_every_angle() {
    let rotation = Worst::new("twist exp, rotation");
    let translation = Worst::new("twist exp, translation");
    let logarithm = Worst::new("twist log of exp");
    let mut rng = SplitMix64::new(311);
    let angles = [
        0.0,
        1e-300,
        1e-150,
        1e-20,
        1e-8,
        1e-3,
        0.1,
        0.5,
        0.999,
        1.0,
        1.001,
        2.0,
        3.0,
        3.1,
        core::f64::consts::PI - 1e-3,
        core::f64::consts::PI,
        5.0,
    ];
    for &angle in &angles {
        for _ in 0..200 {
            let axis = Column::<R>::new(rng.signed(), rng.signed(), rng.signed())
                .try_normalize()
                .unwrap();
            let u = (axis * angle).to_array();
            let w = [rng.signed(), rng.signed(), rng.signed()].map(|x| x * 10.0);
            let dt = 0.25;
            let twist = Twist::<R, R, S>::new(
                AngularVelocity::from_array(u.map(|x| x / dt)),
                Velocity::from_array(w.map(|x| x / dt)),
            );
            // u and w as the twist holds them, times Δt (exact: Δt = 1/4).
            let held = twist.to_array();
            let u = [held[0], held[1], held[2]].map(|x| x * dt);
            let w = [held[3], held[4], held[5]].map(|x| x * dt);
            let motion = twist.exp(TimeStep(dt));
            let (r_ref, t_ref) = exp_reference(u, w);
            let rows = motion.rotation().to_rows();
            let err_r = (0..9).fold(0.0f64, |m, k| {
                m.max(
                    (Dd::from(rows[k / 3][k % 3]) - r_ref[k / 3][k % 3])
                        .abs()
                        .to_f64(),
                )
            });
            let t = motion.translation().to_array();
            let err_t = (0..3).fold(0.0f64, |m, i| {
                m.max((Dd::from(t[i]) - t_ref[i]).abs().to_f64())
            });
            let theta = angle;
            let w_norm = w.iter().map(|x| x * x).sum::<f64>().sqrt();
            rotation.check(&format!("θ = {angle:e}"), err_r, 4.0 * EPS);
            translation.check(
                &format!("θ = {angle:e}"),
                err_t,
                2.0 * EPS * (1.0 + theta) * w_norm,
            );
            // At π the logarithm's axis is one of two (the round trip is
            // half_turns_zero_and_refusals'), and beyond π it is another
            // screw: the exponential alone is checked there.
            if angle >= core::f64::consts::PI {
                continue;
            }
            let back = Twist::<R, R, S>::try_from_motion(motion, TimeStep(dt)).unwrap();
            let b = back.to_array();
            let err_log = (0..6).fold(0.0f64, |m, i| m.max((b[i] - held[i]).abs() * dt));
            logarithm.check(
                &format!("θ = {angle:e}"),
                err_log,
                4.0 * EPS * (1.0 + theta + w_norm),
            );
        }
    }
}

/// At a half turn the logarithm is one of the two screws, and its screw
/// motion is the motion given, within 8 ε; the zero twist is the
/// identity exactly; a zero or infinite time step, or a NaN, is refused.
#[test]
fn half_turns_zero_and_refusals() {
    let half_turn = RigidMotion::<R>::new(
        Rotation::try_from_axis_angle(Column::new(1.0, 2.0, -2.0), core::f64::consts::PI).unwrap(),
        Column::new(0.5, -1.0, 2.0),
    );
    let twist = Twist::<R, R, S>::try_from_motion(half_turn, TimeStep(1.0)).unwrap();
    let again = twist.exp(TimeStep(1.0));
    let (a, b) = (again.rotation().to_rows(), half_turn.rotation().to_rows());
    let err = (0..9).fold(0.0f64, |m, k| {
        m.max((a[k / 3][k % 3] - b[k / 3][k % 3]).abs())
    });
    assert!(err <= 8.0 * EPS, "{err:e}");
    let err_t = (again.translation() - half_turn.translation()).norm();
    assert!(err_t <= 16.0 * EPS * 3.0, "{err_t:e}");

    let still = Twist::<R, R, S>::zero().exp(TimeStep(2.0));
    assert_eq!(still, RigidMotion::identity());
    assert_eq!(
        Twist::<R, R, S>::try_from_motion(half_turn, TimeStep(0.0)),
        Err(TwistError::TimeStep(0.0))
    );
    assert!(matches!(
        Twist::<R, R, S>::try_from_motion(half_turn, TimeStep(f64::INFINITY)),
        Err(TwistError::TimeStep(_))
    ));
    let broken = RigidMotion::<R>::new(Rotation::identity(), Column::new(f64::NAN, 0.0, 0.0));
    assert_eq!(
        Twist::<R, R, S>::try_from_motion(broken, TimeStep(1.0)),
        Err(TwistError::NotFinite)
    );
}

/// Pose::step with a constant body twist follows the closed form of a
/// constant screw: a frame turning at ω about its ē₃ while its origin
/// moves at v along its ē₁ traces a circle of radius v/ω, and after a
/// whole turn in 64 steps it is back where it started, within 64 ε.
#[test]
fn pose_steps_along_a_screw() {
    let (omega, speed) = (2.0, 3.0);
    let twist = Twist::<R, R, S>::new(
        AngularVelocity::new(0.0, 0.0, omega),
        Velocity::new(speed, 0.0, 0.0),
    );
    let start = Pose::<S, R>::new(Transform::identity(), Point::new(1.0, 2.0, 0.5));
    let dt = TimeStep(core::f64::consts::TAU / omega / 64.0);
    let mut x = start;
    let mut farthest = 0.0f64;
    for _ in 0..64 {
        x = x.step(twist, dt);
        // Every pose on the circle about (1, 2 + v/ω): its distance is v/ω.
        let centre = Point::<S>::new(1.0, 2.0 + speed / omega, 0.5);
        farthest = farthest.max(((x.origin() - centre).norm() - speed / omega).abs());
    }
    assert!(farthest <= 64.0 * EPS * 4.0, "{farthest:e}");
    assert!((x.origin() - start.origin()).norm() <= 64.0 * EPS * 4.0);
    assert!(x.angle_to(start) <= 64.0 * EPS, "{}", x.angle_to(start));
}

proptest::proptest! {
    /// Shift, Drake's `V_WBq = V_WBp.Shift(p_BpBq)`: the velocity of a point
    /// fixed in r is the same from the twist at O_r and from the twist
    /// shifted to a point p of r (a frame q with r's axes at p), within
    /// the rounding of the cross products.
    #[test]
    fn a_shifted_twist_gives_the_same_point_velocities(
        w in proptest::array::uniform3(-10.0f64..10.0),
        v in proptest::array::uniform3(-10.0f64..10.0),
        p in proptest::array::uniform3(-10.0f64..10.0),
        x in proptest::array::uniform3(-10.0f64..10.0),
    ) {
        let twist = Twist::<R, R, S>::new(AngularVelocity::from_array(w), Velocity::from_array(v));
        let at_p: Twist<Q, Q, S> = twist.shift::<Q>(Point::from_array(p)).retag();
        let sum: [f64; 3] = core::array::from_fn(|i| p[i] + x[i]);
        let direct = twist.velocity_of_fixed(Point::from_array(sum)).to_array();
        let shifted = at_p.velocity_of_fixed(Point::from_array(x)).to_array();
        let size = 10.0 + 10.0 * 30.0;
        for i in 0..3 {
            proptest::prop_assert!((direct[i] - shifted[i]).abs() <= 16.0 * EPS * size * 3.0);
        }
    }

    /// Composing with a frame q at rest in r is shifting to q's origin,
    /// to the bit.
    #[test]
    fn composing_with_a_frame_at_rest_is_a_shift(
        w in proptest::array::uniform3(-10.0f64..10.0),
        v in proptest::array::uniform3(-10.0f64..10.0),
        p in proptest::array::uniform3(-10.0f64..10.0),
    ) {
        let twist = Twist::<R, R, S>::new(AngularVelocity::from_array(w), Velocity::from_array(v));
        let at_rest = Twist::<R, Q, R>::zero();
        proptest::prop_assert_eq!(
            twist.compose(at_rest, Point::from_array(p)),
            twist.shift::<Q>(Point::from_array(p))
        );
    }
}

/// A chain of a revolute, a prismatic and a revolute joint with a tool
/// offset: the tool tip's velocity from the joints' twists carried down
/// the chain, and the geometric Jacobian's J q̇, against the fourth-order
/// central difference of the forward kinematics along q(t) = q₀ + q̇t.
#[test]
fn a_joint_chain_against_finite_differences() {
    use hassenpflug::kinematics::{Jacobian, Joint, JointRate};
    hassenpflug::frame! { pub Base = "b"; pub Slider = "1"; pub Arm = "2"; pub Tool = "t"; }
    let waist = Joint::try_revolute(
        Pose::<Base, Q>::new(
            Transform::from_rotation(Rotation::about_e1(0.2)),
            Point::new(0.1, 0.0, 0.3),
        ),
        Column::new(0.0, 0.3, 1.0),
    )
    .unwrap();
    let slide =
        Joint::try_prismatic(Pose::<Q, Slider>::identity(), Column::new(1.0, 0.0, 0.2)).unwrap();
    let elbow = Joint::try_revolute(
        Pose::<Slider, Arm>::from_translation(Point::new(0.0, 0.1, 0.0)),
        Column::e2(),
    )
    .unwrap();
    let x_at = Pose::<Arm, Tool>::new(
        Transform::from_rotation(Rotation::about_e3(0.4)),
        Point::new(0.35, 0.0, -0.05),
    );
    let chain = |q: [f64; 3], rates: [f64; 3]| {
        let (x_bq, x_q1, x_12) = (waist.pose(q[0]), slide.pose(q[1]), elbow.pose(q[2]));
        let v_q = waist.twist(JointRate::new(rates[0]));
        let v_1 = v_q.chain(x_q1, slide.twist(JointRate::new(rates[1])));
        let v_2 = v_1.chain(x_12, elbow.twist(JointRate::new(rates[2])));
        let v_t = v_2.chain(x_at, Twist::zero());
        (x_bq * x_q1 * x_12 * x_at, v_t)
    };
    let tip = Point::<Tool>::new(0.05, 0.02, 0.1);
    let worst = Worst::new("joint chain, tip velocity");
    for (q0, rates) in [
        ([0.3, 0.2, -0.7], [0.9, -0.4, 1.3]),
        ([-1.2, 0.0, 2.0], [-0.5, 0.25, 0.0]),
    ] {
        let path = |t: f64| {
            let q = core::array::from_fn(|i| q0[i] + rates[i] * t);
            (chain(q, [0.0; 3]).0 * tip).to_array()
        };
        let m5 = derivative_bound(&path, 5);
        for t in TIMES {
            let q = core::array::from_fn(|i| q0[i] + rates[i] * t);
            let (x, v_t) = chain(q, rates);
            let v: Velocity<Base, Base> = x.transform() * v_t.velocity_of_fixed(tip);
            let fd = d1(&path, t);
            let err = (0..3).fold(0.0f64, |m, i| m.max((v.to_array()[i] - fd[i]).abs()));
            worst.check("tip", err, d1_bound(16.0 * EPS, m5) + 16.0 * EPS);
            let unit = |k: usize| core::array::from_fn(|i| f64::from(u8::from(i == k)));
            let j = Jacobian::<Base, Tool, Base, 3>::from_columns(core::array::from_fn(|k| {
                x.transform() * chain(q, unit(k)).1
            }));
            let by_j = j.twist(rates).to_array();
            let direct = (x.transform() * v_t).to_array();
            let apart = (0..6).fold(0.0f64, |m, i| m.max((by_j[i] - direct[i]).abs()));
            assert!(
                apart <= 16.0 * EPS,
                "J q̇ is {apart:e} from the chain's twist"
            );
        }
    }
}

/// The screw of a twist (Chasles): the screw motion over Δt moves every
/// point as the turn by ‖ω̄‖Δt about the line through q̄ along ŝ and the
/// slide h‖ω̄‖Δt along it (built here by Rodrigues' formula about that
/// line, not by V); a pure translation has an infinite pitch; the zero
/// twist has no screw.
#[test]
fn the_screw_of_a_twist() {
    let mut rng = SplitMix64::new(312);
    let worst = Worst::new("screw motion about its line");
    for _ in 0..2000 {
        let w = [rng.signed(), rng.signed(), rng.signed()].map(|x| x * 3.0);
        let v = [rng.signed(), rng.signed(), rng.signed()].map(|x| x * 5.0);
        let twist = Twist::<R, R, S>::new(AngularVelocity::from_array(w), Velocity::from_array(v));
        let screw = twist.try_screw().unwrap();
        let dt = 0.375;
        let motion = twist.exp(TimeStep(dt));
        let p = Point::<R>::new(rng.signed(), rng.signed(), rng.signed());
        let turn = screw.magnitude * dt;
        let about_line = Rotation::try_from_axis_angle(screw.axis, turn).unwrap();
        let expected =
            screw.point + about_line * (p - screw.point) + screw.axis * (screw.pitch * turn);
        let got = motion * p;
        let size = 1.0 + screw.point.to_column().norm() + (screw.pitch * turn).abs() + 2.0;
        worst.check("p moved", (got - expected).norm(), 16.0 * EPS * size);
        // ω̄ ∥ ŝ and the line's point is the nearest to O_r: q̄ ⊥ ŝ.
        assert!(screw.point.to_column().dot(screw.axis).abs() <= 8.0 * EPS * size);
    }
    let sliding = Twist::<R, R, S>::new(AngularVelocity::zero(), Velocity::new(0.0, 3.0, 4.0));
    let screw = sliding.try_screw().unwrap();
    assert_eq!((screw.pitch, screw.magnitude), (f64::INFINITY, 5.0));
    assert_eq!(screw.axis.to_array(), [0.0, 0.6, 0.8]);
    assert!(Twist::<R, R, S>::zero().try_screw().is_none());
}

/// Pose integration of a varying body twist, against the closed-form
/// motion of a translating, spinning body from t = 0 to 1: the fourth-order
/// Munthe-Kaas step's error falls 16-fold per halving of Δt (between 12
/// and 20, over four halvings), the exponential step at the midpoint
/// twist 4-fold (3 to 5); both stay poses (orthonormal to rounding).
#[test]
fn pose_integration_orders() {
    let (_, m) = motions()[1];
    let exact_at = |t: f64| {
        Pose::new(
            m.e_sr(t),
            Point::<S>::from_array(vec_quadratic(m.origin, t)[0]),
        )
    };
    let twist_at = |t: f64| m.twist(t).0;
    let error = |x: Pose<S, R>| {
        let exact = exact_at(1.0);
        x.angle_to(exact).max((x.origin() - exact.origin()).norm())
    };
    let run = |steps: u32, fourth: bool| {
        let h = 1.0 / f64::from(steps);
        let mut x = exact_at(0.0);
        for k in 0..steps {
            let t = f64::from(k) * h;
            x = if fourth {
                x.step_rk4(twist_at, t, TimeStep(h))
            } else {
                x.step(twist_at(t + 0.5 * h), TimeStep(h))
            };
        }
        assert!(x.transform().orthonormality_error() <= 64.0 * EPS);
        error(x)
    };
    for (fourth, low, high, name) in [
        (true, 12.0, 20.0, "Munthe-Kaas"),
        (false, 3.0, 5.0, "midpoint exp"),
    ] {
        let errors: Vec<f64> = [4, 8, 16, 32, 64].iter().map(|&n| run(n, fourth)).collect();
        for pair in errors.windows(2) {
            let ratio = pair[0] / pair[1];
            assert!(
                (low..=high).contains(&ratio),
                "{name}: errors {errors:?}, ratio {ratio}"
            );
        }
        let shown: Vec<String> = errors.iter().map(|e| format!("{e:.2e}")).collect();
        println!("{name}: errors at 4 … 64 steps {shown:?}");
    }
}

/// Ẋ^s_r = (E^s_r ω̃^r, E^s_r v̄^r) against central differences of the
/// closed-form pose, and the twist read back from it.
#[test]
fn the_rate_of_a_pose() {
    let worst = Worst::new("Ẋ of a pose from its twist");
    for (name, m) in motions() {
        let pose_at = |t: f64| {
            Pose::new(
                m.e_sr(t),
                Point::<S>::from_array(vec_quadratic(m.origin, t)[0]),
            )
        };
        let rows = |t: f64| flat(pose_at(t).transform().to_rows());
        let origin = |t: f64| pose_at(t).origin().to_array();
        let (m5_rows, m5_origin) = (derivative_bound(&rows, 5), derivative_bound(&origin, 5));
        for t in TIMES {
            let (twist, _) = m.twist(t);
            let (e_dot, v) = pose_at(t).rate(twist);
            let (fd_rows, fd_v) = (d1(&rows, t), d1(&origin, t));
            let e_dot = flat(e_dot.to_rows());
            let err_e = (0..9).fold(0.0f64, |w, k| w.max((e_dot[k] - fd_rows[k]).abs()));
            let err_v = (0..3).fold(0.0f64, |w, i| w.max((v.to_array()[i] - fd_v[i]).abs()));
            worst.check(name, err_e, d1_bound(8.0 * EPS, m5_rows) + 16.0 * EPS);
            worst.check(name, err_v, d1_bound(64.0 * EPS, m5_origin) + 64.0 * EPS);
            let (e_dot, v) = pose_at(t).rate(twist);
            let back = Twist::from_pose_rate(pose_at(t), e_dot, v).to_array();
            let x = twist.to_array();
            let apart = (0..6).fold(0.0f64, |w, i| w.max((back[i] - x[i]).abs()));
            assert!(apart <= 16.0 * EPS * 4.0, "{name}: {apart:e}");
        }
    }
}

/// Drift: each step ends with one Newton step of the polar decomposition,
/// so over 10⁴ steps the orthonormality error stays at rounding (measured
/// 2 ε; 180 ε without the polar step, growing linearly).
#[test]
fn pose_integration_drift() {
    let (_, m) = motions()[1];
    let twist_at = |t: f64| m.twist(t).0;
    let h = 1e-3;
    let mut x = Pose::new(
        m.e_sr(0.0),
        Point::<S>::from_array(vec_quadratic(m.origin, 0.0)[0]),
    );
    let mut worst = 0.0f64;
    for k in 0..10_000 {
        x = x.step_rk4(twist_at, f64::from(k) * h, TimeStep(h));
        worst = worst.max(x.transform().orthonormality_error());
    }
    println!(
        "orthonormality error over 10⁴ Munthe-Kaas steps: {:.2} ε",
        worst / EPS
    );
    assert!(worst <= 8.0 * EPS, "{:.2} ε", worst / EPS);
}
