//! Section 4: attitude propagation by the four integrators of
//! `hassenpflug::propagation`, against two motions whose attitude is known in
//! closed form.
//!
//! - A constant body angular velocity ω̄^r: E^s_r(t) = E0 · e^{t ω̃^r}.
//! - Coning: E^s_r(t) = R_z(Ωt) · R_x(β) · R_z(−Ωt), the body axis ē_3 of r
//!   sweeping a cone of half angle β about ē_3 of s at the rate Ω, with
//!   ω̄^r(t) = Ω · R_z(Ωt) · (0, sin β, cos β − 1) (checked here by finite
//!   differences) and |ω| = 2Ω sin(β/2).
//!
//! The error of a computed attitude is the angle of the rotation between it
//! and the exact one (`Rotation::angle_to`). Run
//! `cargo test --test integration -- --nocapture` to see the convergence
//! ratios and the drift figures; `HASSENPFLUG_DRIFT_STEPS=1000000` runs the
//! drift measurement for longer (in release, for speed), as does
//! `cargo run --release --example attitude`.
//!
//! The convergence orders and the drift are measured in `f64`, where the
//! truncation error stands above rounding over four decades of Δt; the
//! `scalars` block at the end runs every integrator for `f32` and `f64`
//! from one body and checks what is left there: a rotation, and rounding.

use hassenpflug_test_support as common;

use hassenpflug::kinematics::{AngularVelocity, TensorRate, TimeStep};
use hassenpflug::propagation::{
    direct_step, euler_parameters_rk4_step, exponential_step, rkmk4_step,
};
use hassenpflug::{Column, EulerParameters, Rotation, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

const EPS: f64 = f64::EPSILON;

/// ω̄^r: the angular velocity of r relative to s, in r.
type Omega = AngularVelocity<R, R, S>;

/// A motion with a closed-form attitude.
trait Motion {
    /// The exact E^s_r(t).
    fn attitude(&self, t: f64) -> Transform<S, R>;
    /// ω̄^r(t).
    fn omega(&self, t: f64) -> Omega;
    fn name(&self) -> &'static str;
}

/// A constant ω̄^r from E0: E(t) = E0 · e^{t ω̃^r}.
struct Constant {
    start: Transform<S, R>,
    omega: Column<R>,
}

impl Constant {
    fn new(omega: [f64; 3]) -> Self {
        let start = Rotation::<S>::try_from_axis_angle(Column::new(1.0, 2.0, -2.0), 0.7).unwrap();
        Self {
            start: Transform::from_rotation(start),
            omega: Column::from_array(omega),
        }
    }
}

impl Motion for Constant {
    fn attitude(&self, t: f64) -> Transform<S, R> {
        let turn = Transform::<R, R>::from_rotation(Rotation::exp(self.omega * t));
        self.start * turn
    }

    fn omega(&self, _t: f64) -> Omega {
        AngularVelocity::from_array(self.omega.to_array())
    }

    fn name(&self) -> &'static str {
        "constant ω"
    }
}

/// Coning: E(t) = R_z(Ωt) · R_x(β) · R_z(−Ωt).
struct Coning {
    rate: f64,
    beta: f64,
}

impl Coning {
    /// Half angle β, with Ω chosen so that |ω| = 2Ω sin(β/2) = `speed`.
    fn with_angular_speed(beta: f64, speed: f64) -> Self {
        Self {
            rate: speed / (2.0 * (beta / 2.0).sin()),
            beta,
        }
    }
}

impl Motion for Coning {
    fn attitude(&self, t: f64) -> Transform<S, R> {
        let phase = self.rate * t;
        Transform::from_rotation(
            Rotation::about_e3(phase) * Rotation::about_e1(self.beta) * Rotation::about_e3(-phase),
        )
    }

    fn omega(&self, t: f64) -> Omega {
        let cone = Column::<R>::new(0.0, self.beta.sin(), self.beta.cos() - 1.0);
        let w = Rotation::<R>::about_e3(self.rate * t) * cone * self.rate;
        AngularVelocity::from_array(w.to_array())
    }

    fn name(&self) -> &'static str {
        "coning"
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Method {
    Direct,
    EulerParametersRk4,
    Exponential,
    Rkmk4,
}

impl Method {
    const ALL: [Method; 4] = [
        Method::Direct,
        Method::EulerParametersRk4,
        Method::Exponential,
        Method::Rkmk4,
    ];

    fn name(self) -> &'static str {
        match self {
            Method::Direct => "direct_step (4.1) RK4",
            Method::EulerParametersRk4 => "euler_parameters_rk4_step (4.13)",
            Method::Exponential => "exponential_step",
            Method::Rkmk4 => "rkmk4_step",
        }
    }
}

/// The outcome of `steps` steps of `dt` from the exact attitude at t = 0.
struct Run {
    /// The attitude at the end, as a transformation.
    end: Transform<S, R>,
    /// The angle between it and the exact attitude.
    error: f64,
    /// The largest attitude error over the run.
    max_error: f64,
    /// The largest max |E·Eᵀ − I| over the run (for the Euler parameters,
    /// of E(q)).
    max_orthonormality: f64,
    /// The largest |q0² + q̲·q̄ − 1| over the run (Euler parameters only).
    max_norm: f64,
}

fn attitude_error(computed: Transform<S, R>, exact: Transform<S, R>) -> f64 {
    computed.to_rotation().angle_to(exact.to_rotation())
}

/// Integrates `motion` by `method`, comparing with the exact attitude every
/// `check_every` steps and at the end.
fn run(method: Method, motion: &impl Motion, dt: f64, steps: usize, check_every: usize) -> Run {
    let omega = |t: f64| motion.omega(t);
    let start = motion.attitude(0.0);
    let mut e = start;
    let mut q = EulerParameters::from_transform(start);
    let (mut max_error, mut max_orthonormality, mut max_norm) = (0.0f64, 0.0f64, 0.0f64);
    for n in 0..steps {
        let t = n as f64 * dt;
        let h = TimeStep(dt);
        match method {
            Method::Direct => e = direct_step(e, t, h, omega),
            Method::EulerParametersRk4 => {
                q = euler_parameters_rk4_step(q, t, h, omega);
                e = q.to_transform();
                max_norm = max_norm.max(q.norm_error().abs());
            }
            Method::Exponential => e = exponential_step(e, t, h, omega),
            Method::Rkmk4 => e = rkmk4_step(e, t, h, omega),
        }
        max_orthonormality = max_orthonormality.max(e.orthonormality_error());
        if (n + 1) % check_every == 0 || n + 1 == steps {
            let exact = motion.attitude((n + 1) as f64 * dt);
            max_error = max_error.max(attitude_error(e, exact));
        }
    }
    Run {
        end: e,
        error: attitude_error(e, motion.attitude(steps as f64 * dt)),
        max_error,
        max_orthonormality,
        max_norm,
    }
}

/// Fourth-order central difference of E(t) at t: the rows of Ė^s_r.
fn rate_of(motion: &impl Motion, t: f64, h: f64) -> [[f64; 3]; 3] {
    let at = |k: f64| motion.attitude(t + k * h).to_rows();
    let (p2, p1, m1, m2) = (at(2.0), at(1.0), at(-1.0), at(-2.0));
    core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            (m2[i][j] - 8.0 * m1[i][j] + 8.0 * p1[i][j] - p2[i][j]) / (12.0 * h)
        })
    })
}

/// The ω̄^r of both motions is that of their closed-form attitudes: the
/// axial vector of E^r_s · Ė^s_r (3.13) with Ė by a fourth-order central
/// difference (h = 10⁻³: truncation h⁴|E⁽⁵⁾|/30 ≈ 10⁻¹³ Ω⁵, rounding
/// ≈ 1.5 ε/h ≈ 3·10⁻¹³), to 10⁻¹⁰ rad/s. Also the spatial form (3.9),
/// ω̃^s = Ė^s_r · E^r_s, against E^s_r · ω̄^r.
#[test]
fn the_exact_solutions_have_the_stated_angular_velocity() {
    let coning = Coning {
        rate: 1.7,
        beta: 0.6,
    };
    let constant = Constant::new([0.3, -1.1, 0.8]);
    let mut worst: f64 = 0.0;
    for k in 0..=40 {
        let t = -3.0 + 0.15 * f64::from(k);
        for (e, rate, w) in [
            (
                coning.attitude(t),
                rate_of(&coning, t, 1e-3),
                coning.omega(t),
            ),
            (
                constant.attitude(t),
                rate_of(&constant, t, 1e-3),
                constant.omega(t),
            ),
        ] {
            let body = e.angular_velocity_in_turning(TensorRate::from_rows(rate));
            worst = worst.max((body.to_column() - w.to_column()).norm());
            let spatial = e.angular_velocity_in_reference(TensorRate::from_rows(rate));
            let w_s: AngularVelocity<S, R, S> = e * w;
            worst = worst.max((spatial.to_column() - w_s.to_column()).norm());
        }
    }
    eprintln!("integration: exact ω̄^r against finite differences of E(t): {worst:e} rad/s");
    assert!(worst <= 1e-10, "{worst:e}");
    // |ω| = 2Ω sin(β/2), constant.
    let speed = 2.0 * coning.rate * (coning.beta / 2.0).sin();
    assert!((coning.omega(0.4).norm() - speed).abs() <= 4.0 * EPS);
    let start = Transform::from_rotation(Rotation::about_e1(0.6));
    assert_eq!(attitude_error(coning.attitude(0.0), start), 0.0);
}

/// The error at a fixed time T for three step sizes halving, and the two
/// ratios of successive errors.
fn ratios(method: Method, motion: &impl Motion, total: f64, steps: usize) -> ([f64; 3], [f64; 2]) {
    let errors: [f64; 3] = core::array::from_fn(|k| {
        let n = steps << k;
        run(method, motion, total / n as f64, n, n).error
    });
    (errors, [errors[0] / errors[1], errors[1] / errors[2]])
}

/// The order p of each method: the error at T falls by 2^p when the step
/// halves. direct_step integrates (4.1), Ė^s_r = ω̃^s_s·E^s_r, and converges
/// to the exact attitude at p = 4, as does every method here but one:
/// p = 4 for direct_step, euler_parameters_rk4_step and rkmk4_step
/// on both motions, p = 2 for exponential_step on coning. Step sizes are
/// chosen where the error is well above rounding (≥ 10⁻¹¹) and the next
/// term of the error expansion is small: both ratios within ±10 % of 2^p.
///
/// For a constant ω̄^r, exponential_step and rkmk4_step are exact (RKMK4's
/// stages all reduce to ω̄ Δt, since ū ∥ ω̄ makes every dexp⁻¹ correction
/// zero): after 40, 80 and 160 steps the error is rounding only, ≤ 100 ε
/// (measured: 0.5, 0.4 and 5.6 ε).
///
/// Measured ratios (Δt = 0.1, 0.05, 0.025 on constant ω; 0.075, 0.0375,
/// 0.01875 on coning): direct 15.89, 15.97 and 15.69, 15.92; (4.13) by RK4
/// 15.97, 15.99 and 16.00, 16.00; RKMK4 on coning 16.00, 16.00; exponential
/// on coning 4.00, 4.00.
#[test]
fn convergence_order_of_each_method() {
    let constant = Constant::new([0.6, -1.2, 0.9]); // |ω| ≈ 1.6 rad/s
    let coning = Coning {
        rate: 2.0,
        beta: 0.5,
    }; // |ω| ≈ 0.99 rad/s, turning at 2 rad/s
    let mut failures = Vec::new();
    for method in Method::ALL {
        let exact = matches!(method, Method::Exponential | Method::Rkmk4);
        check_order(
            method,
            &constant,
            4.0,
            40,
            (!exact).then_some(4),
            &mut failures,
        );
        let order = if method == Method::Exponential { 2 } else { 4 };
        check_order(method, &coning, 3.0, 40, Some(order), &mut failures);
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Records a failure unless the errors of `method` on `motion` over
/// [0, total], with `steps`, 2·`steps` and 4·`steps` steps, fall by 2^order
/// (±10 %) per halving, or, for `order` None, are all rounding (≤ 100 ε).
fn check_order(
    method: Method,
    motion: &impl Motion,
    total: f64,
    steps: usize,
    order: Option<u32>,
    failures: &mut Vec<String>,
) {
    let (errors, ratio) = ratios(method, motion, total, steps);
    eprintln!(
        "integration: order: {:34} {:10} Δt = {:.4}, {:.4}, {:.4}: errors {:.3e} {:.3e} {:.3e}, ratios {:.3} {:.3} (expected {})",
        method.name(),
        motion.name(),
        total / steps as f64,
        total / (2 * steps) as f64,
        total / (4 * steps) as f64,
        errors[0],
        errors[1],
        errors[2],
        ratio[0],
        ratio[1],
        order.map_or("exact".to_string(), |p| format!("2^{p} = {}", 1 << p)),
    );
    match order {
        None => {
            if errors.iter().any(|e| *e > 100.0 * EPS) {
                failures.push(format!(
                    "{} not exact on {}: {errors:?}",
                    method.name(),
                    motion.name()
                ));
            }
        }
        Some(p) => {
            let target = f64::from(1u32 << p);
            if errors[2] < 1e-11 || ratio.iter().any(|r| (r / target - 1.0).abs() > 0.1) {
                failures.push(format!(
                    "{} on {}: ratios {ratio:?}, errors {errors:?}",
                    method.name(),
                    motion.name()
                ));
            }
        }
    }
}

/// Over 10⁴ steps of 0.01 s (t = 100 s), on a coning motion and a constant
/// ω̄^r, both at |ω| = 3 rad/s, each method's attitude stays a rotation to
/// rounding: max |E·Eᵀ − I| ≤ 8 ε for the three matrix methods (each step
/// ends with a polar step), and |q0² + q̲·q̄ − 1| ≤ 6 ε for the Euler
/// parameters (renormalised each step), whose E(q) is orthonormal to 16 ε.
/// Without the polar step a product of rotations drifts steadily (see
/// `src/attitude.rs`).
#[test]
fn each_method_keeps_the_attitude_a_rotation() {
    let coning = Coning::with_angular_speed(1.0, 3.0);
    let constant = Constant::new([2.0, -1.0, 2.0]);
    for method in Method::ALL {
        for (name, r) in [
            (coning.name(), run(method, &coning, 0.01, 10_000, 10_000)),
            (
                constant.name(),
                run(method, &constant, 0.01, 10_000, 10_000),
            ),
        ] {
            eprintln!(
                "integration: rotation: {:34} {:10} max |E·Eᵀ − I| {:.1} ε, max |q·q − 1| {:.1} ε, det − 1 = {:.1} ε",
                method.name(),
                name,
                r.max_orthonormality / EPS,
                r.max_norm / EPS,
                (r.end.determinant() - 1.0) / EPS
            );
            let bound = if method == Method::EulerParametersRk4 {
                16.0
            } else {
                8.0
            };
            assert!(
                r.max_orthonormality <= bound * EPS,
                "{} on {name}: {} ε",
                method.name(),
                r.max_orthonormality / EPS
            );
            assert!(
                r.max_norm <= 6.0 * EPS,
                "{} on {name}: {} ε",
                method.name(),
                r.max_norm / EPS
            );
            assert!(Transform::<S, R>::try_from_rows(r.end.to_rows()).is_ok());
        }
    }
}

/// Drift at |ω| = 1 rad/s, Δt = 0.01 s: coning with β = 30° (as
/// `examples/attitude.rs`) and a constant ω̄^r, 10⁴ steps (t = 100 s;
/// `HASSENPFLUG_DRIFT_STEPS` for more). Prints, for each method, the
/// attitude error at the end and at worst, and the drift from a rotation.
/// The bounds asserted (for the default 10⁴ steps only) are 4–5× the
/// measured figures.
#[test]
fn drift_over_ten_thousand_steps() {
    let steps: usize = std::env::var("HASSENPFLUG_DRIFT_STEPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000);
    let coning = Coning::with_angular_speed(30f64.to_radians(), 1.0);
    let constant = Constant::new([0.6, -0.48, 0.64]);
    for method in Method::ALL {
        for (name, r) in [
            (coning.name(), run(method, &coning, 0.01, steps, 100)),
            (constant.name(), run(method, &constant, 0.01, steps, 100)),
        ] {
            eprintln!(
                "integration: drift: {:34} {:10} {steps} steps: error {:.3e} rad (max {:.3e}), max |E·Eᵀ − I| {:.1} ε, max |q·q − 1| {:.1} ε",
                method.name(),
                name,
                r.error,
                r.max_error,
                r.max_orthonormality / EPS,
                r.max_norm / EPS
            );
            if steps == 10_000 {
                // Measured: 5.0–8.3·10⁻⁹ (fourth order; 5.2·10⁻¹⁰ for
                // (4.13) on constant ω), 7.5·10⁻⁴ (exponential on coning),
                // 1.4–2.7·10⁻¹⁴ (exponential and RKMK4, exact for constant ω).
                let bound = match (method, name == coning.name()) {
                    (Method::Exponential, true) => 3e-3,
                    (Method::Exponential | Method::Rkmk4, false) => 1e-13,
                    _ => 4e-8,
                };
                assert!(
                    r.max_error <= bound,
                    "{} on {name}: {:e}",
                    method.name(),
                    r.max_error
                );
            }
        }
    }
}

/// A step so long that one Newton step cannot repair RK4's matrix: with
/// this ω̄, which grows by half over the step, one Newton step left 833 ε
/// at ‖ω̄‖Δt = 0.1, and with a constant ω̄ 1.1·10⁻⁸ at 0.5 and 4·10⁴ at 10,
/// before the iteration was run to convergence in those cases.
/// `direct_step` now returns a rotation within 4 ε at every length. The
/// Euler parameters' step is renormalised whatever the length.
#[test]
fn every_step_length_gives_a_rotation() {
    for angle_per_step in [1e-3, 0.1, 0.3, 0.5, 1.0, 3.0, 10.0, 100.0] {
        for axis in [[0.0, 0.0, 1.0], [0.6, -0.48, 0.64]] {
            let w = Column::<R>::from_array(axis) * angle_per_step;
            let omega = |t: f64| {
                // varying too, so that the stages see three different ω̄
                AngularVelocity::<R, R, S>::from_column(w * (1.0 + 0.5 * t))
            };
            let e = direct_step(Transform::<S, R>::identity(), 0.0, TimeStep(1.0), omega);
            assert!(
                e.orthonormality_error() <= 4.0 * EPS,
                "ω̄Δt = {angle_per_step}: {} ε",
                e.orthonormality_error() / EPS
            );
            assert!((e.determinant() - 1.0).abs() <= 4.0 * EPS);
            assert!(Transform::<S, R>::try_from_rows(e.to_rows()).is_ok());
            let q = euler_parameters_rk4_step(
                EulerParameters::<S, R>::identity(),
                0.0,
                TimeStep(1.0),
                omega,
            );
            let n = q.to_wxyz().iter().map(|x| x * x).sum::<f64>();
            assert!(
                (n - 1.0).abs() <= 4.0 * EPS,
                "ω̄Δt = {angle_per_step}: |q|² = {n}"
            );
        }
    }
}

/// NaN or infinite ω̄, or Δt, gives NaN from every step, never the
/// attitude it was given (which would look like a body at rest). A finite
/// ω̄ whose RK4 update overflows (10³⁰⁰ rad/s) gives NaN from the two RK4
/// steps and from RKMK4 (whose dexp⁻¹ overflows), and a rotation from the
/// exponential step, whose exp takes any finite rotation vector.
#[test]
fn bad_input_gives_nan_not_a_frozen_attitude() {
    let e0 = Transform::<S, R>::identity();
    let q0 = EulerParameters::<S, R>::identity();
    let nan_w = |_: f64| AngularVelocity::<R, R, S>::new(f64::NAN, 0.0, 0.0);
    let inf_w = |_: f64| AngularVelocity::<R, R, S>::new(f64::INFINITY, 0.0, 0.0);
    let huge_w = |_: f64| AngularVelocity::<R, R, S>::new(1e300, 1e300, 0.0);
    let ok_w = |_: f64| AngularVelocity::<R, R, S>::new(0.1, 0.2, 0.3);
    let all_nan = |a: &[f64]| a.iter().all(|x| x.is_nan());
    for (omega, dt) in [
        (&nan_w as &dyn Fn(f64) -> AngularVelocity<R, R, S>, 0.1),
        (&inf_w, 0.1),
        (&huge_w, 0.1),
        (&ok_w, f64::NAN),
        (&ok_w, f64::INFINITY),
    ] {
        let q = euler_parameters_rk4_step(q0, 0.0, TimeStep(dt), omega);
        assert!(all_nan(&q.to_wxyz()), "{:?}", q.to_wxyz());
        assert!(!q.is_finite());
        let e = direct_step(e0, 0.0, TimeStep(dt), omega);
        assert!(!e.is_finite(), "{:?}", e.to_rows());
        let finite_input = dt.is_finite() && omega(0.0).to_array().iter().all(|w| w.is_finite());
        let exponential = exponential_step(e0, 0.0, TimeStep(dt), omega);
        let rkmk4 = rkmk4_step(e0, 0.0, TimeStep(dt), omega);
        if finite_input {
            // exp(Δt ω̃) is a rotation for any finite rotation vector;
            // RKMK4's dexp⁻¹ overflows, and gives NaN, not a wrong rotation.
            assert!(
                exponential.orthonormality_error() <= 4.0 * EPS,
                "{:?}",
                exponential.to_rows()
            );
        } else {
            assert!(!exponential.is_finite(), "{:?}", exponential.to_rows());
        }
        assert!(!rkmk4.is_finite(), "{:?}", rkmk4.to_rows());
    }
    assert!(euler_parameters_rk4_step(q0, 0.0, TimeStep(0.1), ok_w).is_finite());
    assert!(direct_step(e0, 0.0, TimeStep(0.1), ok_w).is_finite());
}

// Each integrator for f32 and f64, from one body.
common::for_f32_and_f64! {
    scalars;

    use common::scalar::TestScalar;

    const EPS: f64 = <T as TestScalar>::EPS;

    /// `steps` steps of Δt in T of the motion, from its exact attitude at 0
    /// rounded to T (and orthonormalised there), with ω̄^r(t) in f64 rounded
    /// to T; returns the largest element of |E − E_exact| at the end (E_exact
    /// in f64), and the largest max |E·Eᵀ − I| and |q·q − 1| over the run.
    fn run_t(method: Method, motion: &impl Motion, dt: f64, steps: usize) -> (f64, f64, f64) {
        let omega = |t: T| {
            AngularVelocity::<R, R, S, T>::from_array(motion.omega(t.f64()).to_array().map(T::of))
        };
        let start = motion.attitude(0.0).to_rows().map(|r| r.map(T::of));
        let mut e = Transform::<S, R, T>::try_orthonormalize(start).expect("a rotation");
        let mut q = EulerParameters::from_transform(e);
        let (mut orthonormality, mut norm) = (0.0f64, 0.0f64);
        for n in 0..steps {
            let (t, h) = (T::of(n as f64 * dt), TimeStep(T::of(dt)));
            match method {
                Method::Direct => e = direct_step(e, t, h, omega),
                Method::EulerParametersRk4 => {
                    q = euler_parameters_rk4_step(q, t, h, omega);
                    e = q.to_transform();
                    norm = norm.max(q.norm_error().f64().abs());
                }
                Method::Exponential => e = exponential_step(e, t, h, omega),
                Method::Rkmk4 => e = rkmk4_step(e, t, h, omega),
            }
            orthonormality = orthonormality.max(e.orthonormality_error().f64());
        }
        let exact = motion.attitude(steps as f64 * dt).to_rows();
        let got = e.to_rows();
        let error = (0..9).fold(0.0f64, |m, k| {
            let (i, j) = (k / 3, k % 3);
            m.max((got[i][j].f64() - exact[i][j]).abs())
        });
        (error, orthonormality, norm)
    }

    /// 1000 steps of 1 ms at |ω| = 1 rad/s, where each method's truncation
    /// error (about (|ω|Δt)⁵/120 a step for the fourth-order ones, none for
    /// the exponential and RKMK4 steps on a constant ω̄) is below one ε of
    /// f64 a step: what is left is rounding, which must stay within N ε / 4
    /// of the exact attitude, in T's ε (measured: at most 0.056 N ε in f64
    /// and 0.029 N ε in f32), and the attitude a rotation to rounding
    /// as in f64 (8 ε, 16 ε for E(q), 6 ε for |q·q − 1|). Coning is left out
    /// for the exponential step, which is of second order there.
    #[test]
    fn each_method_keeps_a_rotation_and_only_rounding_is_left() {
        let steps = 1000;
        let constant = Constant::new([0.6, -0.48, 0.64]);
        let coning = Coning::with_angular_speed(30f64.to_radians(), 1.0);
        for method in Method::ALL {
            let mut runs = vec![(constant.name(), run_t(method, &constant, 1e-3, steps))];
            if method != Method::Exponential {
                runs.push((coning.name(), run_t(method, &coning, 1e-3, steps)));
            }
            for (name, (error, orthonormality, norm)) in runs {
                eprintln!(
                    "integration: {}: {:34} {:10} error {:.3} N ε, max |E·Eᵀ − I| {:.1} ε, max |q·q − 1| {:.1} ε",
                    core::any::type_name::<T>(),
                    method.name(),
                    name,
                    error / (steps as f64 * EPS),
                    orthonormality / EPS,
                    norm / EPS
                );
                assert!(error <= 0.25 * steps as f64 * EPS, "{} on {name}: {:.3} N ε", method.name(), error / (steps as f64 * EPS));
                let bound = if method == Method::EulerParametersRk4 { 16.0 } else { 8.0 };
                assert!(orthonormality <= bound * EPS, "{} on {name}: {} ε", method.name(), orthonormality / EPS);
                assert!(norm <= 6.0 * EPS, "{} on {name}: {} ε", method.name(), norm / EPS);
            }
        }
    }
}

/// The book's table of drift over 10⁶ steps (`docs/src/4-1-general.md`,
/// "Drift over 10⁶ steps"): the coning motion with |ω| = 1 rad/s, β = 30°,
/// Δt = 0.01 s. Each stated attitude error is met to 1 % (the last of its
/// three digits moves with libm's sin and cos and with FMA), each stated
/// maximum in ε is not exceeded and is "a few ε" (≤ 4), and the
/// exponential step's error is the coning error Δt²/24 · |ω × ω̇| per
/// second to 5 %.
#[test]
fn the_book_drift_table_holds() {
    const STEPS: usize = 1_000_000;
    let page = include_str!("../docs/src/4-1-general.md");
    let section = page
        .split("## Drift over 10⁶ steps")
        .nth(1)
        .expect("the page has its drift section");
    let rows: Vec<Vec<&str>> = section
        .lines()
        .filter(|l| l.starts_with("| `"))
        .map(|l| l.trim_matches('|').split(" | ").map(str::trim).collect())
        .collect();
    assert_eq!(rows.len(), 4, "one row per method");
    let coning = Coning::with_angular_speed(30f64.to_radians(), 1.0);
    for (method, row) in Method::ALL.into_iter().zip(&rows) {
        let short = method.name().split(' ').next().unwrap();
        assert_eq!(row[0], format!("`{short}`"), "the rows' order");
        let r = run(method, &coning, 0.01, STEPS, 1000);
        let stated_error = parse_scientific(row[1].trim_end_matches(" rad"));
        assert!(
            (r.error - stated_error).abs() <= 0.01 * stated_error,
            "{short}: error {:e} rad against the page's {}",
            r.error,
            row[1]
        );
        for (what, measured, stated) in [
            ("max |E·Eᵀ − I|", r.max_orthonormality, row[2]),
            ("max |q·q − 1|", r.max_norm, row[3]),
        ] {
            let Some(stated) = stated.strip_suffix(" ε") else {
                assert_eq!(stated, "—", "{short}: {what}");
                continue;
            };
            let stated: f64 = stated.parse().unwrap();
            assert!(
                measured / EPS <= stated && stated <= 4.0,
                "{short}: {what} {} ε against the page's {stated} ε",
                measured / EPS
            );
        }
        if method == Method::Exponential {
            // |ω × ω̇| for the coning motion, from its closed form at t = 0
            // (constant in time) and a central difference of ω̄.
            let h = 1e-4;
            let w = coning.omega(0.0).to_column().to_array();
            let (p, m) = (
                coning.omega(h).to_column().to_array(),
                coning.omega(-h).to_column().to_array(),
            );
            let w_dot: [f64; 3] = core::array::from_fn(|i| (p[i] - m[i]) / (2.0 * h));
            let cross = Column::<R>::from_array(w)
                .cross(Column::from_array(w_dot))
                .norm();
            let predicted = 0.01f64.powi(2) / 24.0 * cross * (STEPS as f64 * 0.01);
            assert!(
                (r.error - predicted).abs() <= 0.05 * predicted,
                "coning error {:e} rad against Δt²/24 · |ω × ω̇| · t = {predicted:e}",
                r.error
            );
        }
    }
}

/// "6.41 × 10⁻⁷" → 6.41e-7.
fn parse_scientific(text: &str) -> f64 {
    let (mantissa, power) = text.split_once(" × 10").expect("m × 10ⁿ");
    let exponent: String = power
        .chars()
        .map(|c| {
            if c == '⁻' {
                return '-';
            }
            let digit = "⁰¹²³⁴⁵⁶⁷⁸⁹".chars().position(|d| d == c);
            let digit = digit.unwrap_or_else(|| panic!("{c} in {text}"));
            char::from_digit(digit as u32, 10).unwrap()
        })
        .collect();
    format!("{mantissa}e{exponent}").parse().unwrap()
}
