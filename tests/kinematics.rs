//! Section 3 of the paper: rotation kinematics, (3.1)–(3.21).
//!
//! Three kinds of check:
//!
//! 1. A smooth closed-form motion E^s_r(t) = R(ā(t), ϑ(t)) against finite
//!    differences of E(t) and of x̄^s(t) = E^s_r(t) · x̄^r(t): (3.9), (3.10),
//!    (3.12), (3.13), (3.15), (3.16), (3.18), (3.20) and the acceleration
//!    transport.
//! 2. Properties of random motions (proptest, ≥ 1000 cases each): (3.14),
//!    (3.17)–(3.21), composition, negation and change of base of angular
//!    velocities, and the order arithmetic of a `TimeStep`.
//! 3. The singularity of (3.20) and the printed notation.
//!
//! The properties (2) run for `f32` and `f64` from one body, with
//! tolerances in each scalar's ε. The finite-difference checks (1) run in
//! `f64` only: they test the formulas, which are generic, and in `f32` the
//! stencil's rounding term δ/h^m would be 10⁸ times larger and hide the
//! truncation term they separate.
//!
//! Tolerances are multiples of ε = `f64::EPSILON` scaled to the magnitudes
//! involved. A finite-difference tolerance is the sum of a rounding term,
//! (Σ|c_k| / d) · δ / h^m for a stencil with coefficients c_k / (d h^m) applied
//! to values with absolute error δ, and the stencil's truncation term
//! C h^p · max|f^(p+m)|; the higher derivative is bounded by estimating it
//! over the whole time range with a coarse finite difference and doubling it
//! (`support/src/finite_difference.rs`). Run `cargo test --test kinematics --
//! --nocapture` to see the measured errors next to the tolerances.

use core::f64::consts::TAU;
use std::array::from_fn;
use std::cell::Cell;
use std::fmt::Debug;

use hassenpflug::kinematics::{
    axis_rate_threshold, try_axis_rate_tensor_reference, try_axis_rate_tensor_turning,
    Acceleration, AngularAcceleration, AngularVelocity, AxisAngleMotion, AxisRateError, Derivative,
    Order0, Order1, TensorRate, TimeStep, Velocity,
};
use hassenpflug::{AxisAngleError, Column, Notation, Rotation, Tensor, Transform};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};

use hassenpflug_test_support as common;

use common::finite_difference::*;

hassenpflug::frame! {
    /// The stationary base.
    pub S = "s";
    /// The rotating base.
    pub R = "r";
    /// A base turning relative to r.
    pub Q = "q";
}

const EPS: f64 = f64::EPSILON;

// ---------------------------------------------------------------------------
// The closed-form motion
// ---------------------------------------------------------------------------

/// ϑ(t) = 1.6 + 0.9 sin 1.3t ∈ [0.7, 2.5]: away from 0 and 2π, so that
/// cot(ϑ/2) ≤ 2.74 in (3.20).
fn theta(t: f64) -> f64 {
    1.6 + 0.9 * (1.3 * t).sin()
}

fn theta_dot(t: f64) -> f64 {
    1.17 * (1.3 * t).cos()
}

fn theta_ddot(t: f64) -> f64 {
    -1.521 * (1.3 * t).sin()
}

/// b̄(t) = (cos 0.8t, sin 0.8t, 0.5 + 0.2t); ā = b̄ / ‖b̄‖, ‖b̄‖ ≥ 1.
fn b(t: f64) -> Column<S> {
    let (s, c) = (0.8 * t).sin_cos();
    Column::new(c, s, 0.5 + 0.2 * t)
}

fn b_dot(t: f64) -> Column<S> {
    let (s, c) = (0.8 * t).sin_cos();
    Column::new(-0.8 * s, 0.8 * c, 0.2)
}

fn b_ddot(t: f64) -> Column<S> {
    let (s, c) = (0.8 * t).sin_cos();
    Column::new(-0.64 * c, -0.64 * s, 0.0)
}

fn axis(t: f64) -> Column<S> {
    b(t) / b(t).norm()
}

/// ȧ = (ḃ − ā (ā·ḃ)) / ‖b̄‖.
fn axis_dot(t: f64) -> Column<S> {
    let n = b(t).norm();
    let a = axis(t);
    let bd = b_dot(t);
    (bd - a * a.dot(bd)) / n
}

/// ä = (b̈ − 2 (ā·ḃ) ȧ − ā (ȧ·ḃ + ā·b̈)) / ‖b̄‖.
fn axis_ddot(t: f64) -> Column<S> {
    let n = b(t).norm();
    let (a, ad) = (axis(t), axis_dot(t));
    let (bd, bdd) = (b_dot(t), b_ddot(t));
    (bdd - ad * (2.0 * a.dot(bd)) - a * (ad.dot(bd) + a.dot(bdd))) / n
}

/// E^s_r(t) = R(ā(t), ϑ(t)) by `Rotation::try_from_axis_angle`.
fn e_sr(t: f64) -> Transform<S, R> {
    Transform::from_rotation(Rotation::try_from_axis_angle(b(t), theta(t)).unwrap())
}

fn e_flat(t: f64) -> [f64; 9] {
    flat(e_sr(t).to_rows())
}

/// (ā, ϑ, ȧ, ϑ̇) at t, from the analytic derivatives.
fn motion(t: f64) -> AxisAngleMotion<S, R> {
    AxisAngleMotion::try_new(
        axis(t),
        theta(t),
        Velocity::of_components(axis_dot(t)),
        theta_dot(t),
    )
    .unwrap()
}

/// ω̄^r(t) by (3.16).
fn omega_r(t: f64) -> AngularVelocity<R, R, S> {
    motion(t).angular_velocity_in_turning()
}

/// ω̄^s(t) by (3.16).
fn omega_s(t: f64) -> AngularVelocity<S, R, S> {
    motion(t).angular_velocity_in_reference()
}

/// d/dt of (3.16), analytic:
/// ω̇^r = ϑ̈ā + (1 + cos ϑ) ϑ̇ ȧ + sin ϑ ä ∓ sin ϑ ϑ̇ ã·ȧ ∓ 2 sin²(ϑ/2) ã·ä,
/// with − for ω̄^r and + for ω̄^s. Returned as components in base s.
fn omega_dot(t: f64, body: bool) -> Column<S> {
    let (th, thd, thdd) = (theta(t), theta_dot(t), theta_ddot(t));
    let (a, ad, add) = (axis(t), axis_dot(t), axis_ddot(t));
    let sign = if body { -1.0 } else { 1.0 };
    let half = (0.5 * th).sin();
    a * thdd
        + ad * ((1.0 + th.cos()) * thd)
        + add * th.sin()
        + a.cross(ad) * (sign * th.sin() * thd)
        + a.cross(add) * (sign * 2.0 * half * half)
}

fn omega_r_dot(t: f64) -> AngularAcceleration<R, R, S> {
    AngularAcceleration::from_array(omega_dot(t, true).to_array())
}

/// A point moving in the rotating base: x̄^r(t) and its derivatives.
fn x_r(t: f64) -> Column<R> {
    Column::new(
        1.2 + 0.3 * (2.0 * t).sin(),
        -0.2 + 0.5 * (1.1 * t).cos(),
        0.3 * (0.7 * t).sin() + 0.1 * t,
    )
}

fn x_r_dot(t: f64) -> Column<R> {
    Column::new(
        0.6 * (2.0 * t).cos(),
        -0.55 * (1.1 * t).sin(),
        0.21 * (0.7 * t).cos() + 0.1,
    )
}

fn x_r_ddot(t: f64) -> Column<R> {
    Column::new(
        -1.2 * (2.0 * t).sin(),
        -0.605 * (1.1 * t).cos(),
        -0.147 * (0.7 * t).sin(),
    )
}

/// x̄^s(t) = E^s_r(t) · x̄^r(t) (3.11).
fn x_s(t: f64) -> [f64; 3] {
    (e_sr(t) * x_r(t)).to_array()
}

/// Absolute error of an element of E(t): `from_axis_angle` is within 4 ε of
/// the exact rotation of its (rounded) arguments; ā(t) is off by ≲ 3 ε in
/// direction and ϑ(t) by ≲ 3 ε, and an element of R moves by at most
/// 2 per unit of angle and 2(|sin ϑ| + 2(1 − cos ϑ)) ≤ 10 per unit of axis
/// direction: δ_E ≤ 4 ε + 6 ε + 30 ε, rounded up to 48 ε.
const DELTA_E: f64 = 48.0 * EPS;

// ---------------------------------------------------------------------------
// 1. The closed-form motion against finite differences
// ---------------------------------------------------------------------------

/// The analytic derivatives of the closed form against finite differences:
/// the reference itself is checked before anything is checked against it.
#[test]
fn closed_form_derivatives_agree_with_finite_differences() {
    let worst = Worst::new("closed form: analytic vs finite differences");
    let th = |t: f64| [theta(t)];
    let th_d = |t: f64| [theta_dot(t)];
    let a = |t: f64| axis(t).to_array();
    let a_d = |t: f64| axis_dot(t).to_array();
    let x = |t: f64| x_r(t).to_array();
    let x_d = |t: f64| x_r_dot(t).to_array();
    let w = |t: f64| omega_r(t).to_array();
    let w_s = |t: f64| omega_s(t).to_array();
    // Values with |f| ≤ 3 and a few roundings: δ ≤ 16 ε.
    let delta = 16.0 * EPS;
    for t in TIMES {
        let cases: [(&str, f64, f64); 7] = [
            (
                "ϑ̇",
                max_abs(d1(&th, t), [theta_dot(t)]),
                d1_bound(delta, derivative_bound(&th, 5)),
            ),
            (
                "ϑ̈",
                max_abs(d1(&th_d, t), [theta_ddot(t)]),
                d1_bound(delta, derivative_bound(&th_d, 5)),
            ),
            (
                "ȧ",
                max_abs(d1(&a, t), axis_dot(t).to_array()),
                d1_bound(delta, derivative_bound(&a, 5)),
            ),
            (
                "ä",
                max_abs(d1(&a_d, t), axis_ddot(t).to_array()),
                d1_bound(delta, derivative_bound(&a_d, 5)),
            ),
            (
                "ẍ^r",
                max_abs(d1(&x_d, t), x_r_ddot(t).to_array()),
                d1_bound(delta, derivative_bound(&x_d, 5)),
            ),
            (
                "ω̇^r",
                max_abs(d1(&w, t), omega_dot(t, true).to_array()),
                d1_bound(delta, derivative_bound(&w, 5)),
            ),
            (
                "ω̇^s",
                max_abs(d1(&w_s, t), omega_dot(t, false).to_array()),
                d1_bound(delta, derivative_bound(&w_s, 5)),
            ),
        ];
        for (what, error, tolerance) in cases {
            worst.check(&format!("{what} at t = {t}"), error, tolerance);
        }
        worst.check(
            &format!("ẋ^r at t = {t}"),
            max_abs(d1(&x, t), x_r_dot(t).to_array()),
            d1_bound(delta, derivative_bound(&x, 5)),
        );
        // ā is a unit vector and ȧ ⟂ ā, the premise of (3.14).
        worst.check("‖ā‖ = 1", (axis(t).norm() - 1.0).abs(), 4.0 * EPS);
        worst.check("ā·ȧ = 0", axis(t).dot(axis_dot(t)).abs(), 8.0 * EPS);
    }
}

/// (3.9) Ė = ω̃^s·E and (3.10) Ė = E·ω̃^r, with ω̄ from (3.16), against the
/// finite difference of E(t); and (3.13) backwards: ω̄ from (E, Ė).
#[test]
fn transformation_rate_matches_finite_differences() {
    let worst_e = Worst::new("(3.9), (3.10) Ė vs finite difference");
    let worst_w = Worst::new("(3.13) ω from (E, Ė_fd) vs (3.16)");
    let m5 = derivative_bound(&e_flat, 5);
    // |ω| ≤ |ϑ̇| + 2|ȧ| ≤ 1.17 + 2 · 0.9 < 3 on the range (ȧ ≤ 0.9 since
    // ‖ḃ‖ ≤ 0.83 and ‖b̄‖ ≥ 1).
    let bound_e = d1_bound(DELTA_E, m5);
    println!("E(t): max|E⁽⁵⁾| ≤ {m5:.3}, tolerance for Ė {bound_e:.3e}");
    for t in TIMES {
        let e = e_sr(t);
        let rate_fd = TensorRate::<S, R, Order1>::from_rows(unflat(d1(&e_flat, t)));
        let (w_r, w_s) = (omega_r(t), omega_s(t));
        let w = w_r.norm();
        // ω̃ · E: each element a 3-term sum of |ω| · 1 with a few roundings.
        let product = 8.0 * EPS * w;
        let from_s = e.derivative_from_reference(w_s);
        let from_r = e.derivative_from_turning(w_r);
        worst_e.check(
            &format!("(3.9) at t = {t}"),
            max_abs(flat(from_s.to_rows()), flat(rate_fd.to_rows())),
            bound_e + product,
        );
        worst_e.check(
            &format!("(3.10) at t = {t}"),
            max_abs(flat(from_r.to_rows()), flat(rate_fd.to_rows())),
            bound_e + product,
        );
        // (3.13): Eᵀ·Ė has elements with error ≤ 3 bound_e (three terms, E's
        // elements ≤ 1); the axial column averages two of them.
        let body: AngularVelocity<R, R, S> = e.angular_velocity_in_turning(rate_fd);
        let spatial: AngularVelocity<S, R, S> = e.angular_velocity_in_reference(rate_fd);
        let tolerance = 3.0 * bound_e + 16.0 * EPS * w;
        worst_w.check(
            &format!("ω^r at t = {t}"),
            max_abs(body.to_array(), w_r.to_array()),
            tolerance,
        );
        worst_w.check(
            &format!("ω^s at t = {t}"),
            max_abs(spatial.to_array(), w_s.to_array()),
            tolerance,
        );
        // (3.13) as tensors: ω̃^r_r = E^r_s·Ė^s_r and ω̃^s_s = Ė^s_r·E^r_s,
        // and both are skew.
        let tilde_r: TensorRate<R, R, Order1> = e.transpose() * rate_fd;
        let tilde_s: TensorRate<S, S, Order1> = rate_fd * e.transpose();
        worst_w.check(
            "ω̃^r_r = E^r_s·Ė^s_r",
            max_abs(flat(tilde_r.to_rows()), flat(w_r.tilde().to_rows())),
            tolerance,
        );
        worst_w.check(
            "ω̃^s_s = Ė^s_r·E^r_s",
            max_abs(flat(tilde_s.to_rows()), flat(w_s.tilde().to_rows())),
            tolerance,
        );
        // The round trip through the library alone: (3.10) then (3.13).
        worst_w.check(
            "(3.13) of (3.10)",
            max_abs(
                e.angular_velocity_in_turning(from_r).to_array(),
                w_r.to_array(),
            ),
            16.0 * EPS * w,
        );
        worst_w.check(
            "(3.13) of (3.9)",
            max_abs(
                e.angular_velocity_in_reference(from_s).to_array(),
                w_s.to_array(),
            ),
            16.0 * EPS * w,
        );
    }
}

/// (3.1)–(3.4): three small turns about ē_1, ē_2 and ē_3 in turn,
/// ΔR̄ = ΔR̄_1·ΔR̄_2·ΔR̄_3, are one turn I + Δϑ̃ (3.1) with Δϑ̃ the cross
/// tensor of (Δϑ_1, Δϑ_2, Δϑ_3) (3.2), up to second order; so a vector
/// turned by them is x̄_Δ = x̄ + Δϑ̃·x̄ (3.3) and the change is
/// Δx̄ = Δϑ̃·x̄ (3.4). The turns are exact rotations
/// (`Rotation::try_from_axis_angle`), so the neglected part is the second-order
/// term ½ΣΔϑ̃_i² + Σ_{i<j} Δϑ̃_i·Δϑ̃_j, each element at most
/// ½ΣΔϑ_i² + Σ_{i<j}|Δϑ_i Δϑ_j|; and it falls as the square of the turn.
#[test]
fn three_small_turns_about_the_axes_are_one_cross_tensor_3_1_to_3_4() {
    let direction = [0.3, -0.7, 0.5];
    let x = Column::<S>::new(0.4, 1.1, -0.8);
    let axes = [Column::<S>::e1(), Column::e2(), Column::e3()];
    let mut errors = Vec::new();
    for k in 2..=5 {
        let h = 10f64.powi(-k);
        let d = direction.map(|c| c * h);
        let turn = |i: usize| {
            Rotation::try_from_axis_angle(axes[i], d[i])
                .unwrap()
                .to_tensor()
        };
        let product: Tensor<S, S> = turn(0) * turn(1) * turn(2);
        let theta = Column::<S>::from_array(d).tilde();
        let second = 0.5 * d.iter().map(|v| v * v).sum::<f64>()
            + (d[0] * d[1]).abs()
            + (d[0] * d[2]).abs()
            + (d[1] * d[2]).abs();
        let error = max_abs(
            flat(product.to_rows()),
            flat((Tensor::identity() + theta).to_rows()),
        );
        println!("(3.1), (3.2) at |Δϑ| ~ 1e-{k}: {error:.3e}, second-order bound {second:.3e}");
        assert!(
            error <= 1.01 * second + 8.0 * EPS,
            "(3.1) {error:e} > {second:e}"
        );
        // (3.3), (3.4): a row of P − I − Δϑ̃ times x̄ is at most 3·error·|x̄|.
        let moved = product * x;
        let change = moved - x;
        let first_order = theta * x;
        let error_x = max_abs(change.to_array(), first_order.to_array());
        let bound_x = 3.0 * (1.01 * second + 8.0 * EPS) * x.norm();
        assert!(error_x <= bound_x, "(3.4) {error_x:e} > {bound_x:e}");
        assert!(
            max_abs(moved.to_array(), (x + first_order).to_array()) <= bound_x,
            "(3.3)"
        );
        errors.push(error);
    }
    // Second order, not first: ten times smaller turns, a hundred times
    // smaller error (rounding is 10⁻¹⁶, far below the smallest, 10⁻¹⁰).
    for pair in errors.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!((90.0..=110.0).contains(&ratio), "error ratio {ratio}");
    }
}

/// (3.5)–(3.8): a vector fixed in the turning base, x̄^s(t) = E^s_r(t)·x̄^r
/// with x̄^r constant, moves by ẋ^s = ω̃^s_s·x̄^s (3.6) = ω̄^s × x̄^s (3.7):
/// its derivative (3.5) by finite differences against ω̄^s of (3.16) and the
/// library's cross product, and against the cross tensor's rows multiplied
/// out here. And (3.8): ω_i is the limit of Δϑ_i/Δt, with Δϑ̄ the rotation
/// vector (`Rotation::log`, another code path) of the turn
/// E^s_r(t + Δt)·E^r_s(t) over the step: the central difference of it
/// converges to ω̄^s at second order.
#[test]
fn a_vector_fixed_in_the_turning_base_moves_by_omega_cross_x_3_5_to_3_8() {
    let worst = Worst::new("(3.5)–(3.7) ẋ^s vs finite difference");
    let fixed = Column::<R>::new(0.7, -1.3, 0.4);
    let f = |t: f64| (e_sr(t) * fixed).to_array();
    let m5 = derivative_bound(&f, 5);
    // Each element of E^s_r·x̄^r sums three elements of E times |x_j|.
    let delta = DELTA_E * (0.7 + 1.3 + 0.4) + 4.0 * EPS * fixed.norm();
    let bound = d1_bound(delta, m5);
    for t in TIMES {
        let rate_fd = d1(&f, t);
        let w_s = omega_s(t);
        let x_s = e_sr(t) * fixed;
        let product = 8.0 * EPS * w_s.norm() * x_s.norm();
        worst.check(
            &format!("(3.7) ω̄^s × x̄^s at t = {t}"),
            max_abs(w_s.cross(x_s).to_array(), rate_fd),
            bound + product,
        );
        let tilde = w_s.tilde().to_rows();
        let by_rows: [f64; 3] = from_fn(|i| (0..3).map(|j| tilde[i][j] * x_s.to_array()[j]).sum());
        worst.check(
            &format!("(3.6) ω̃^s_s·x̄^s at t = {t}"),
            max_abs(by_rows, rate_fd),
            bound + product,
        );
        // (3.8): Δϑ̄(Δt)/Δt → ω̄^s, central, at Δt = 1/32, 1/64, 1/128.
        let turn = |dt: f64| (e_sr(t + dt) * e_sr(t).transpose()).to_rotation().log();
        let errors: Vec<f64> = [32.0, 64.0, 128.0]
            .iter()
            .map(|n| {
                let dt = 1.0 / n;
                let rate = (turn(dt) - turn(-dt)) * (0.5 / dt);
                max_abs(rate.to_array(), w_s.to_array())
            })
            .collect();
        for pair in errors.windows(2) {
            let ratio = pair[0] / pair[1];
            assert!(
                (3.5..=4.5).contains(&ratio),
                "(3.8) at t = {t}: errors {errors:?} do not fall as Δt²"
            );
        }
    }
}

/// E^s_r·ω̄^r = ω̄^s, (3.15), (3.18) and (3.20) along the closed-form motion.
#[test]
fn axis_angle_rates_along_the_motion() {
    let worst = Worst::new("(3.15)-(3.20) along the motion");
    let bound_e = d1_bound(DELTA_E, derivative_bound(&e_flat, 5));
    for t in TIMES {
        let m = motion(t);
        let e = e_sr(t);
        let (a, ad, th, thd) = (axis(t), axis_dot(t), theta(t), theta_dot(t));
        let (w_r, w_s) = (
            m.angular_velocity_in_turning(),
            m.angular_velocity_in_reference(),
        );
        let w = w_r.norm();
        // The motion's transformation is E(t).
        worst.check(
            "AxisAngleMotion::transform = E(t)",
            max_abs(flat(m.transform().to_rows()), e_flat(t)),
            2.0 * DELTA_E,
        );
        // E^s_r · ω̄^r = ω̄^s.
        let turned: AngularVelocity<S, R, S> = e * w_r;
        worst.check(
            "E^s_r·ω^r = ω^s",
            max_abs(turned.to_array(), w_s.to_array()),
            16.0 * EPS * w,
        );
        // (3.15): ω̃^r_r = ϑ̇ã + sin ϑ ȧ̃ − 2 sin²(ϑ/2) [ã·ȧ̃ − ȧ̃·ã]
        //                = ϑ̇ã + sin ϑ ȧ̃ − 2 sin²(ϑ/2) (ã·ȧ)~.
        let (at, adt) = (a.tilde(), ad.tilde());
        let half = (0.5 * th).sin();
        let versine = 2.0 * half * half;
        let first: Tensor<S, S> = at * thd + adt * th.sin() - (at * adt - adt * at) * versine;
        let second: Tensor<S, S> = at * thd + adt * th.sin() - a.cross(ad).tilde() * versine;
        let e_rs_rate: TensorRate<R, R, Order1> =
            e.transpose() * TensorRate::from_rows(unflat(d1(&e_flat, t)));
        worst.check(
            "(3.15) first form vs ω̃^r",
            max_abs(flat(first.to_rows()), flat(w_r.tilde().to_rows())),
            16.0 * EPS * w,
        );
        worst.check(
            "(3.15) second form vs ω̃^r",
            max_abs(flat(second.to_rows()), flat(w_r.tilde().to_rows())),
            16.0 * EPS * w,
        );
        worst.check(
            "(3.15) vs E^r_s·Ė_fd",
            max_abs(flat(first.to_rows()), flat(e_rs_rate.to_rows())),
            3.0 * bound_e + 16.0 * EPS * w,
        );
        // (3.18): ϑ̇ = a̲·ω̄^r = a̲·ω̄^s, from (3.16) and from (E, Ė_fd).
        let rate_fd = TensorRate::<S, R, Order1>::from_rows(unflat(d1(&e_flat, t)));
        let w_r_fd = e.angular_velocity_in_turning(rate_fd);
        let w_s_fd = e.angular_velocity_in_reference(rate_fd);
        worst.check(
            "(3.18) a·ω^r",
            (a.dot(w_r.to_column().retag()) - thd).abs(),
            8.0 * EPS * w,
        );
        worst.check(
            "(3.18) a·ω^s",
            (a.dot(w_s.to_column()) - thd).abs(),
            8.0 * EPS * w,
        );
        worst.check(
            "(3.18) a·ω^r (fd)",
            (a.dot(w_r_fd.to_column().retag()) - thd).abs(),
            3.0 * (3.0 * bound_e) + 8.0 * EPS * w,
        );
        worst.check(
            "(3.18) a·ω^s (fd)",
            (a.dot(w_s_fd.to_column()) - thd).abs(),
            3.0 * (3.0 * bound_e) + 8.0 * EPS * w,
        );
        // (3.20) via from_turning / from_reference recovers ȧ and ϑ̇. K has
        // elements ≤ ½(1 + |cot(ϑ/2)|), so an error Δω in ω gives at most
        // 3 · ½(1 + |cot|) · 2 Δω in ȧ (ã and ã·ã have elements ≤ 1).
        let cot = 1.0 / (0.5 * th).tan();
        let k_gain = 3.0 * (1.0 + cot.abs());
        for (what, recovered, delta_w) in [
            (
                "from_turning",
                AxisAngleMotion::try_from_turning(a, th, w_r),
                16.0 * EPS * w,
            ),
            (
                "from_reference",
                AxisAngleMotion::try_from_reference(a, th, w_s),
                16.0 * EPS * w,
            ),
            (
                "from_turning (fd)",
                AxisAngleMotion::try_from_turning(a, th, w_r_fd),
                3.0 * bound_e,
            ),
            (
                "from_reference (fd)",
                AxisAngleMotion::try_from_reference(a, th, w_s_fd),
                3.0 * bound_e,
            ),
        ] {
            let recovered = recovered.unwrap();
            worst.check(
                &format!("(3.20) {what}: ȧ at t = {t}"),
                max_abs(recovered.axis_rate().to_array(), ad.to_array()),
                k_gain * delta_w + 8.0 * EPS * w,
            );
            worst.check(
                &format!("(3.18) {what}: ϑ̇ at t = {t}"),
                (recovered.angle_rate() - thd).abs(),
                3.0 * delta_w + 8.0 * EPS * w,
            );
        }
        // ȧ = K_r·ω̄^r = K_s·ω̄^s with the tensors themselves.
        let k_r: Tensor<S, R> = try_axis_rate_tensor_turning(a, th).unwrap();
        let k_s: Tensor<S, S> = try_axis_rate_tensor_reference(a, th).unwrap();
        worst.check(
            "(3.20) K_r·ω^r",
            max_abs((k_r * w_r.to_column()).to_array(), ad.to_array()),
            k_gain * 16.0 * EPS * w,
        );
        worst.check(
            "(3.20) K_s·ω^s",
            max_abs((k_s * w_s.to_column()).to_array(), ad.to_array()),
            k_gain * 16.0 * EPS * w,
        );
    }
}

// ---------------------------------------------------------------------------
// 2. The transport theorem
// ---------------------------------------------------------------------------

/// (3.12) ẋ^s = E^s_r·[ẋ^r + ω̃^r_r·x̄^r], and the acceleration transport,
/// against finite differences of x̄^s(t) = E^s_r(t)·x̄^r(t) (3.11).
#[test]
fn transport_theorem_matches_finite_differences() {
    let worst_v = Worst::new("(3.12) velocity transport vs fd");
    let worst_a = Worst::new("acceleration transport vs fd");
    // x̄^s = E·x̄^r with ‖x̄^r‖∞ ≤ 1.5: each element is a 3-term sum, so
    // δ_x ≤ 3 · 1.5 · δ_E + 4 ε · 1.5 · 3.
    let delta_x = 4.5 * DELTA_E + 18.0 * EPS;
    let m5 = derivative_bound(&x_s, 5);
    let m8 = derivative_bound(&x_s, 8);
    let bound_v = d1_bound(delta_x, m5);
    let bound_a = d2_bound(delta_x, m8);
    println!(
        "x^s(t): max|x⁽⁵⁾| ≤ {m5:.3}, max|x⁽⁸⁾| ≤ {m8:.3}; tolerance for ẋ {bound_v:.3e}, for ẍ {bound_a:.3e}"
    );
    for t in TIMES {
        let e = e_sr(t);
        let position = x_r(t);
        let apparent = Velocity::<R, R>::of_components(x_r_dot(t));
        let apparent_acceleration = Acceleration::<R, R>::of_components(x_r_ddot(t));
        let (w_r, w_s) = (omega_r(t), omega_s(t));
        let w_r_dot = omega_r_dot(t);
        // Magnitudes of the right-hand sides, for their rounding.
        let size_v = 3.0 * (x_r_dot(t).norm() + w_r.norm() * position.norm());
        let size_a = 6.0
            * (x_r_ddot(t).norm()
                + 2.0 * w_r.norm() * x_r_dot(t).norm()
                + (w_r_dot.norm() + w_r.norm().powi(2)) * position.norm());

        let fd_v = d1(&x_s, t);
        // Expressed in r, then turned into s.
        let in_r: Velocity<R, S> = apparent.transport(position, w_r);
        let absolute: Velocity<S, S> = e * in_r;
        worst_v.check(
            &format!("E·transport in r at t = {t}"),
            max_abs(absolute.to_array(), fd_v),
            bound_v + 8.0 * EPS * size_v,
        );
        // Expressed in s throughout: E·ẋ^r is "taken in r, expressed in s".
        let turned: Velocity<S, R> = e * apparent;
        let absolute_s: Velocity<S, S> = turned.transport(e * position, w_s);
        worst_v.check(
            &format!("transport in s at t = {t}"),
            max_abs(absolute_s.to_array(), fd_v),
            bound_v + 8.0 * EPS * size_v,
        );
        // (3.12) in the paper's own form, E·[ẋ^r + E^r_s·Ė^s_r·x̄^r].
        let rate = e.derivative_from_turning(w_r);
        let bracket = x_r_dot(t) + ((e.transpose() * rate).to_tensor() * position);
        worst_v.check(
            "(3.12) with E^r_s·Ė^s_r",
            max_abs((e * bracket).to_array(), fd_v),
            bound_v + 16.0 * EPS * size_v,
        );

        let fd_a = d2(&x_s, t);
        let in_r: Acceleration<R, S> =
            apparent_acceleration.transport(position, apparent, w_r, w_r_dot);
        let absolute: Acceleration<S, S> = e * in_r;
        worst_a.check(
            &format!("E·transport in r at t = {t}"),
            max_abs(absolute.to_array(), fd_a),
            bound_a + 8.0 * EPS * size_a,
        );
        let w_s_dot: AngularAcceleration<S, R, S> = e * w_r_dot;
        let absolute_s: Acceleration<S, S> =
            (e * apparent_acceleration).transport(e * position, e * apparent, w_s, w_s_dot);
        worst_a.check(
            &format!("transport in s at t = {t}"),
            max_abs(absolute_s.to_array(), fd_a),
            bound_a + 8.0 * EPS * size_a,
        );
    }
}

/// ω̇ by `from_difference_in_turning` / `..._in_reference_base`, made
/// 4th order by differencing the combinations 8ω(t ± h) − ω(t ± 2h) over
/// 12h, against the analytic ω̇; ω̇^s = E^s_r·ω̇^r ("the same taken in r or
/// in s"); and the acceleration transport with the finite-difference ω̇.
#[test]
fn angular_acceleration_by_differences() {
    let worst = Worst::new("ω̇ by from_difference_* vs analytic");
    let w_r_flat = |t: f64| omega_r(t).to_array();
    let w_s_flat = |t: f64| omega_s(t).to_array();
    // ω̄ from (3.16) with |ω| < 3: δ_ω ≤ 16 ε · 3.
    let delta_w = 48.0 * EPS;
    let bound_r = d1_bound(delta_w, derivative_bound(&w_r_flat, 5));
    let bound_s = d1_bound(delta_w, derivative_bound(&w_s_flat, 5));
    let combine = |a: [f64; 3], b: [f64; 3]| from_fn(|i| 8.0 * a[i] - b[i]);
    for t in TIMES {
        let h = H1;
        let before = AngularVelocity::<R, R, S>::from_array(combine(
            omega_r(t - h).to_array(),
            omega_r(t - 2.0 * h).to_array(),
        ));
        let after = AngularVelocity::<R, R, S>::from_array(combine(
            omega_r(t + h).to_array(),
            omega_r(t + 2.0 * h).to_array(),
        ));
        let w_r_dot =
            AngularAcceleration::from_difference_in_turning(before, after, TimeStep(12.0 * h));
        worst.check(
            &format!("ω̇^r at t = {t}"),
            max_abs(w_r_dot.to_array(), omega_dot(t, true).to_array()),
            bound_r,
        );
        let before = AngularVelocity::<S, R, S>::from_array(combine(
            omega_s(t - h).to_array(),
            omega_s(t - 2.0 * h).to_array(),
        ));
        let after = AngularVelocity::<S, R, S>::from_array(combine(
            omega_s(t + h).to_array(),
            omega_s(t + 2.0 * h).to_array(),
        ));
        let w_s_dot =
            AngularAcceleration::from_difference_in_reference(before, after, TimeStep(12.0 * h));
        worst.check(
            &format!("ω̇^s at t = {t}"),
            max_abs(w_s_dot.to_array(), omega_dot(t, false).to_array()),
            bound_s,
        );
        // d/dt ω̄^s = Ė ω̄^r + E ω̇^r = E (ω̃^r ω̄^r + ω̇^r) = E ω̇^r.
        let turned: AngularAcceleration<S, R, S> = e_sr(t) * w_r_dot;
        worst.check(
            "ω̇^s = E·ω̇^r",
            max_abs(turned.to_array(), w_s_dot.to_array()),
            bound_r * 3.0 + bound_s,
        );
        // The acceleration transport with this ω̇: the Euler term ω̇ × x moves
        // by at most 2 ‖x‖ bound_r.
        let position = x_r(t);
        let apparent = Velocity::<R, R>::of_components(x_r_dot(t));
        let exact = Acceleration::<R, R>::of_components(x_r_ddot(t)).transport(
            position,
            apparent,
            omega_r(t),
            omega_r_dot(t),
        );
        let with_fd = Acceleration::<R, R>::of_components(x_r_ddot(t)).transport(
            position,
            apparent,
            omega_r(t),
            w_r_dot,
        );
        worst.check(
            "acceleration transport with ω̇_fd",
            max_abs(exact.to_array(), with_fd.to_array()),
            2.0 * position.norm() * bound_r + 64.0 * EPS,
        );
    }
}

// ---------------------------------------------------------------------------
// 3. Properties of random motions
// ---------------------------------------------------------------------------

const CASES: u32 = 1024;

/// Runs a property over `CASES` cases and prints the worst ratio of the
/// error to its tolerance (the test returns that ratio).
fn property<V>(name: &str, strategy: V, test: impl Fn(V::Value) -> Result<f64, TestCaseError>)
where
    V: Strategy,
    V::Value: Debug,
{
    let worst = Cell::new(0.0_f64);
    let mut runner = TestRunner::new(Config {
        cases: CASES,
        failure_persistence: None,
        ..Config::default()
    });
    let result = runner.run(&strategy, |value| {
        let measured = test(value)?;
        worst.set(worst.get().max(measured));
        Ok(())
    });
    if let Err(e) = result {
        panic!("{name}: {e}");
    }
    println!("{name:<52} largest error/tolerance {:.3}", worst.get());
}

/// `error ≤ k ε scale`, returning error / (k ε scale) for the report.
fn within(what: &str, error: f64, scale: f64, k: f64) -> Result<f64, TestCaseError> {
    within_eps(what, error, scale, k, EPS)
}

/// [`within`] for the ε `eps` of another scalar.
fn within_eps(what: &str, error: f64, scale: f64, k: f64, eps: f64) -> Result<f64, TestCaseError> {
    let tolerance = k * eps * scale.max(f64::MIN_POSITIVE);
    if error <= tolerance {
        Ok(error / tolerance)
    } else {
        Err(TestCaseError::fail(format!(
            "{what}: error {error:e} > {k} ε · {scale:e}"
        )))
    }
}

// The properties of random motions for f32 and f64, from one body.
common::for_f32_and_f64! {
    random_motions;

    use common::scalar::TestScalar;

    const EPS: f64 = <T as TestScalar>::EPS;

    /// `error ≤ k ε scale` in T's ε, returning error / (k ε scale).
    fn within(what: &str, error: f64, scale: f64, k: f64) -> Result<f64, TestCaseError> {
        within_eps(what, error, scale, k, EPS)
    }

    /// Exactly, in f64.
    fn a64<const N: usize>(x: [T; N]) -> [f64; N] {
        x.map(TestScalar::f64)
    }

    fn r64(rows: [[T; 3]; 3]) -> [[f64; 3]; 3] {
        rows.map(a64)
    }

    fn axis_strategy() -> impl Strategy<Value = Column<S, T>> {
        prop::array::uniform3(-1.0..1.0_f64)
            .prop_filter("non-zero axis", |a| {
                a.iter().map(|x| x * x).sum::<f64>() > 1e-4
            })
            .prop_map(|a| Column::from_array(a.map(T::of)))
    }

    /// Any angle in [−4π, 4π], or one close to a singularity 2πk of (3.20) with
    /// |sin(ϑ/2)| = 10^e, e ∈ [0.945 log₁₀ √ε, 0] (above the threshold √ε:
    /// 10^−7.83 for f64, where e starts at −7.40, and 10^−3.46 for f32), in T.
    /// The uniform arm lands within the threshold of 2πk about once in 9,000
    /// f32 cases, so every value, shrunk ones included, is held to that floor.
    fn regular_angle() -> impl Strategy<Value = T> {
        let lowest = 0.945 * EPS.sqrt().log10();
        let floor = 0.99 * 10f64.powf(lowest);
        prop_oneof![
            (-2.0 * TAU..2.0 * TAU).prop_map(T::of),
            (-2..=2_i32, lowest..0.0_f64, prop::bool::ANY).prop_map(|(k, e, plus)| {
                let offset = 2.0 * 10f64.powf(e).asin();
                T::of(f64::from(k) * TAU + if plus { offset } else { -offset })
            }),
        ]
        .prop_filter("away from 2πk", move |angle| {
            (0.5 * angle.f64()).sin().abs() >= floor
        })
    }

    /// As [`regular_angle`], and also the singular angles themselves.
    fn any_angle() -> impl Strategy<Value = T> {
        prop_oneof![
            4 => regular_angle(),
            1 => (-2..=2_i32).prop_map(|k| T::of(f64::from(k) * TAU)),
            1 => (-300..-8_i32).prop_map(|k| T::of(10f64.powi(k))),
        ]
    }

    /// The raw axis rate (before `AxisAngleMotion::try_new` removes its component
    /// along ā) and the motion.
    fn motion_strategy(
        angle: impl Strategy<Value = T>,
    ) -> impl Strategy<Value = (AxisAngleMotion<S, R, T>, Column<S, T>)> {
        (
            axis_strategy(),
            angle,
            prop::array::uniform3(-3.0..3.0_f64),
            -3.0..3.0_f64,
        )
            .prop_map(|(a, angle, rate, angle_rate)| {
                let rate = Column::from_array(rate.map(T::of));
                let m = AxisAngleMotion::try_new(a, angle, Velocity::of_components(rate), T::of(angle_rate))
                    .unwrap();
                (m, rate)
            })
    }

    /// |ϑ̇| + 2‖ȧ‖ + ‖ȧ₀‖: a bound on ‖ω̄‖ from (3.16), plus the raw axis rate
    /// ȧ₀ given to `AxisAngleMotion::try_new`. The projection there leaves
    /// a̲·ȧ ≈ ε‖ȧ₀‖, not ε‖ȧ‖, and that residual reaches a̲·ω̄ (3.18) through
    /// sin ϑ a̲·ȧ: with ‖ȧ₀‖ = 3.4, ‖ȧ‖ = 0.15 and ϑ̇ = 0 it was 5.5 ε against a
    /// scale of 0.29 without the ȧ₀ term.
    fn omega_scale(m: AxisAngleMotion<S, R, T>, raw: Column<S, T>) -> f64 {
        m.angle_rate().f64().abs() + 2.0 * m.axis_rate().norm().f64() + raw.norm().f64()
    }

    /// (3.17) with the erratum: ω² = ϑ̇² + 4 sin²(ϑ/2) ‖ȧ‖², for ω̄^r and ω̄^s.
    #[test]
    fn norm_of_angular_velocity_3_17() {
        property(
            "(3.17) ω² [16 ε (|ϑ̇| + 2|ȧ| + |ȧ₀|)²]",
            motion_strategy(any_angle()),
            |(m, raw)| {
                let half = (0.5 * m.angle().f64()).sin();
                let axis_rate = a64(m.axis_rate().to_array());
                let expected = m.angle_rate().f64().powi(2)
                    + 4.0 * half * half * axis_rate.iter().map(|x| x * x).sum::<f64>();
                let scale = omega_scale(m, raw).powi(2);
                let body = m.angular_velocity_in_turning().to_column().norm_squared().f64();
                let spatial = m.angular_velocity_in_reference().to_column().norm_squared().f64();
                Ok(
                    within("ω^r", (body - expected).abs(), scale, 16.0)?.max(within(
                        "ω^s",
                        (spatial - expected).abs(),
                        scale,
                        16.0,
                    )?),
                )
            },
        );
    }

    /// (3.18) ϑ̇ = a̲·ω̄^r = a̲·ω̄^s.
    #[test]
    fn angle_rate_3_18() {
        property(
            "(3.18) ϑ̇ = a·ω [8 ε (|ϑ̇| + 2|ȧ| + |ȧ₀|)]",
            motion_strategy(any_angle()),
            |(m, raw)| {
                let a = m.axis();
                let scale = omega_scale(m, raw);
                let body = a
                    .retag::<R>()
                    .dot(m.angular_velocity_in_turning().to_column());
                let spatial = a.dot(m.angular_velocity_in_reference().to_column());
                let (body, spatial, rate) = (body.f64(), spatial.f64(), m.angle_rate().f64());
                Ok(
                    within("a·ω^r", (body - rate).abs(), scale, 8.0)?.max(within(
                        "a·ω^s",
                        (spatial - rate).abs(),
                        scale,
                        8.0,
                    )?),
                )
            },
        );
    }

    /// (3.19) ϑ̇ā = ω̄ + ã·ã·ω̄, for ω̄^r and ω̄^s.
    #[test]
    fn axial_part_3_19() {
        property(
            "(3.19) ϑ̇a = ω + ãã·ω [16 ε (|ϑ̇| + 2|ȧ| + |ȧ₀|)]",
            motion_strategy(any_angle()),
            |(m, raw)| {
                let a = m.axis();
                let scale = omega_scale(m, raw);
                let w_r = m.angular_velocity_in_turning().to_column();
                let w_s = m.angular_velocity_in_reference().to_column();
                let a_r = a.retag::<R>();
                let lhs_r = a_r * m.angle_rate();
                let rhs_r = w_r + a_r.tilde() * a_r.tilde() * w_r;
                let lhs_s = a * m.angle_rate();
                let rhs_s = w_s + a.tilde() * a.tilde() * w_s;
                Ok(within(
                    "ω^r",
                    max_abs(a64(lhs_r.to_array()), a64(rhs_r.to_array())),
                    scale,
                    16.0,
                )?
                .max(within(
                    "ω^s",
                    max_abs(a64(lhs_s.to_array()), a64(rhs_s.to_array())),
                    scale,
                    16.0,
                )?))
            },
        );
    }

    /// (3.21) K_r = K_s·E^s_r.
    #[test]
    fn mixed_base_tensors_3_21() {
        property(
            "(3.21) K_r = K_s·E [16 ε (1 + |cot(ϑ/2)|)]",
            (axis_strategy(), regular_angle()),
            |(a, angle)| {
                let e: Transform<S, R, T> =
                    Transform::from_rotation(Rotation::try_from_axis_angle(a, angle).unwrap());
                let k_r: Tensor<S, R, T> = try_axis_rate_tensor_turning(a, angle).unwrap();
                let k_s: Tensor<S, S, T> = try_axis_rate_tensor_reference(a, angle).unwrap();
                let product: Tensor<S, R, T> = k_s * e;
                let scale = 1.0 + (1.0 / (0.5 * angle.f64()).tan()).abs();
                within(
                    "K_r − K_s·E",
                    max_abs(flat(r64(k_r.to_rows())), flat(r64(product.to_rows()))),
                    scale,
                    16.0,
                )
            },
        );
    }

    /// (3.14) ã·ȧ̃·ã = 0 for a unit axis with a̲·ȧ = 0 (and ȧ̃·ã·ȧ̃ = 0, from
    /// x̃·ỹ·x̃ = −(x̲·ȳ) x̃).
    #[test]
    fn unit_axis_identities_3_14() {
        property(
            "(3.14) ã·ȧ̃·ã = 0 [16 ε ‖ȧ₀‖ (1 + ‖ȧ₀‖)]",
            motion_strategy(any_angle()),
            |(m, raw)| {
                let (at, adt) = (m.axis().tilde(), m.axis_rate().to_column().tilde());
                // ā·ȧ is zero to about 2 ε ‖raw ȧ‖ after the projection in `new`.
                let scale = raw.norm().f64() * (1.0 + raw.norm().f64());
                Ok(within(
                    "ã·ȧ̃·ã",
                    max_norm(flat(r64((at * adt * at).to_rows()))),
                    scale,
                    16.0,
                )?
                .max(within(
                    "ȧ̃·ã·ȧ̃",
                    max_norm(flat(r64((adt * at * adt).to_rows()))),
                    scale,
                    16.0,
                )?))
            },
        );
    }

    /// `from_turning` ∘ `angular_velocity_in_turning` and `from_reference` ∘
    /// `angular_velocity_in_reference` give back ȧ and ϑ̇: ȧ to
    /// ε (1 + |cot(ϑ/2)|)(|ϑ̇| + 2|ȧ| + |ȧ₀|), which grows like 1/ϑ near the
    /// singularity, as the conditioning of (3.20) does.
    #[test]
    fn from_body_round_trip() {
        property(
            "(3.16)→(3.20) round trip [32 ε (1+|cot|)(|ϑ̇|+2|ȧ|+|ȧ₀|)]",
            motion_strategy(regular_angle()),
            |(m, raw)| {
                // Shrinking moves angles towards 0: keep it out of the singularity.
                prop_assume!((0.5 * m.angle().f64()).sin().abs() >= axis_rate_threshold::<T>().f64());
                let cot = 1.0 / (0.5 * m.angle().f64()).tan();
                let scale = (1.0 + cot.abs()) * omega_scale(m, raw);
                let body =
                    AxisAngleMotion::try_from_turning(m.axis(), m.angle(), m.angular_velocity_in_turning())
                        .unwrap();
                let spatial = AxisAngleMotion::try_from_reference(
                    m.axis(),
                    m.angle(),
                    m.angular_velocity_in_reference(),
                )
                .unwrap();
                let mut worst = 0.0_f64;
                for back in [body, spatial] {
                    worst = worst.max(within(
                        "ȧ",
                        max_abs(a64(back.axis_rate().to_array()), a64(m.axis_rate().to_array())),
                        scale,
                        32.0,
                    )?);
                    worst = worst.max(within(
                        "ϑ̇",
                        (back.angle_rate().f64() - m.angle_rate().f64()).abs(),
                        omega_scale(m, raw),
                        8.0,
                    )?);
                    // The axis is normalised again, which may move it by an ulp.
                    worst = worst.max(within(
                        "ā",
                        max_abs(a64(back.axis().to_array()), a64(m.axis().to_array())),
                        1.0,
                        2.0,
                    )?);
                    prop_assert_eq!(back.angle(), m.angle());
                }
                Ok(worst)
            },
        );
    }

    /// −ω_rs = ω_sr, physically: the angular velocity of s relative to r, read
    /// from E^r_s = (E^s_r)ᵀ and its rate (Ė^s_r)ᵀ, is minus that of r
    /// relative to s; and ω_rs + ω_sr = ω_ss = 0 exactly.
    #[test]
    fn negation_swaps_the_bases() {
        property(
            "−ω_rs = ω_sr [2 ε (|ϑ̇| + 2|ȧ| + |ȧ₀|)]",
            motion_strategy(any_angle()),
            |(m, raw)| {
                let e = m.transform();
                let w_r = m.angular_velocity_in_turning();
                let rate: TensorRate<S, R, Order1, T> = e.derivative_from_turning(w_r);
                let w_sr: AngularVelocity<R, S, R, T> = e
                    .transpose()
                    .angular_velocity_in_reference(rate.transpose());
                let minus: AngularVelocity<R, S, R, T> = -e.angular_velocity_in_turning(rate);
                let zero: AngularVelocity<R, S, S, T> = w_sr + w_r;
                prop_assert_eq!((-(-w_r)).to_array(), w_r.to_array());
                let scale = omega_scale(m, raw);
                let measured = within("ω_sr + ω_rs", max_norm(a64(zero.to_array())), scale, 16.0)?;
                Ok(measured.max(within(
                    "ω_sr = −ω_rs",
                    max_abs(a64(w_sr.to_array()), a64(minus.to_array())),
                    scale,
                    2.0,
                )?))
            },
        );
    }

    /// E^s_r·ω̄^r = ω̄^s and E^r_s·ω̄^s = ω̄^r for random motions, with the
    /// norm kept.
    #[test]
    fn change_of_expressed_base() {
        property(
            "E·ω^r = ω^s [16 ε (|ϑ̇| + 2|ȧ| + |ȧ₀|)]",
            motion_strategy(any_angle()),
            |(m, raw)| {
                let e = m.transform();
                let (w_r, w_s) = (
                    m.angular_velocity_in_turning(),
                    m.angular_velocity_in_reference(),
                );
                let scale = omega_scale(m, raw);
                let to_s: AngularVelocity<S, R, S, T> = e * w_r;
                let to_r: AngularVelocity<R, R, S, T> = e.transpose() * w_s;
                Ok(within(
                    "E·ω^r",
                    max_abs(a64(to_s.to_array()), a64(w_s.to_array())),
                    scale,
                    16.0,
                )?
                .max(within(
                    "Eᵀ·ω^s",
                    max_abs(a64(to_r.to_array()), a64(w_r.to_array())),
                    scale,
                    16.0,
                )?)
                .max(within("‖ω‖", (w_r.norm().f64() - w_s.norm().f64()).abs(), scale, 16.0)?))
            },
        );
    }
}

/// ω_qs = ω_qr + ω_rs, physically: r turns in s and q turns in r at
/// constant angular velocities, E^s_r(t) = exp(t ω̃_rs^s)·E0 and
/// E^r_q(t) = exp(t ω̃_qr^r)·E1, and ω of q relative to s is read from the
/// finite difference of E^s_q = E^s_r·E^r_q by (3.13).
///
/// Tolerance: the elements of d⁵E^s_q/dt⁵ are bounded by W⁵ with
/// W = ‖ω_rs‖ + ‖ω_qr‖ (each derivative brings down one of the two
/// generators, whose spectral norms are the ‖ω‖); an element of E^s_q is
/// within δ = (64 + 4 W |t|) ε (four 4 ε exponentials and products, and the
/// rounding of ω t); so Ė_fd is within B = 1.5 δ/h + h⁴ W⁵/30 and ω within
/// 3B + 16 ε W.
#[test]
fn composition_of_angular_velocities() {
    let strategy = (
        prop::array::uniform3(-2.0..2.0_f64),
        prop::array::uniform3(-2.0..2.0_f64),
        prop::array::uniform3(-3.0..3.0_f64),
        prop::array::uniform3(-3.0..3.0_f64),
        -64..=64_i32,
    );
    property(
        "ω_qs = ω_qr + ω_rs [tolerance 3B + 16εW]",
        strategy,
        |(w_rs, w_qr, r0, r1, k)| {
            let t = f64::from(k) / 16.0;
            let (w_rs, w_qr) = (Column::<S>::from_array(w_rs), Column::<R>::from_array(w_qr));
            let e0 = Rotation::<S>::exp(Column::from_array(r0));
            let e1 = Rotation::<R>::exp(Column::from_array(r1));
            let e_sr = |t: f64| Transform::<S, R>::from_rotation(Rotation::exp(w_rs * t) * e0);
            let e_rq = |t: f64| Transform::<R, Q>::from_rotation(Rotation::exp(w_qr * t) * e1);
            let e_sq_flat = |t: f64| flat((e_sr(t) * e_rq(t)).to_rows());
            let e_sq: Transform<S, Q> = e_sr(t) * e_rq(t);
            let rate = TensorRate::<S, Q, Order1>::from_rows(unflat(d1(&e_sq_flat, t)));

            let big_w = w_rs.norm() + w_qr.norm();
            let delta = (64.0 + 4.0 * big_w * t.abs()) * EPS;
            let bound = 3.0 * d1_bound(delta, big_w.powi(5)) + 16.0 * EPS * big_w;

            let omega_rs = AngularVelocity::<S, R, S>::from_array(w_rs.to_array());
            let omega_qr = AngularVelocity::<R, Q, R>::from_array(w_qr.to_array());
            // ω_qr expressed in s, then the chain: AngularVelocity<S, Q, R> +
            // AngularVelocity<S, R, S> = AngularVelocity<S, Q, S>.
            let sum: AngularVelocity<S, Q, S> = e_sr(t) * omega_qr + omega_rs;
            let measured: AngularVelocity<S, Q, S> = e_sq.angular_velocity_in_reference(rate);
            let error_s = max_abs(measured.to_array(), sum.to_array());
            // The same in base q.
            let sum_q: AngularVelocity<Q, Q, S> = e_sq.transpose() * sum;
            let measured_q: AngularVelocity<Q, Q, S> = e_sq.angular_velocity_in_turning(rate);
            let error_q = max_abs(measured_q.to_array(), sum_q.to_array());
            // And the difference: ω_qs − ω_rs = ω_qr.
            let difference: AngularVelocity<S, Q, R> = measured - omega_rs;
            let error_d = max_abs(
                (e_sr(t).transpose() * difference).to_array(),
                w_qr.to_array(),
            );
            let error = error_s.max(error_q).max(error_d);
            prop_assert!(
            error <= bound,
            "ω_qs: error {error:e} > {bound:e} (in s {error_s:e}, in q {error_q:e}, difference {error_d:e})"
        );
            Ok(error / bound)
        },
    );
}

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.log10()..hi.log10()).prop_map(|e| 10f64.powf(e))
}

/// v·Δt / Δt = v, with the orders 1 → 0 → 1 and 2 → 1 → 2 checked by the
/// annotated types, to one rounding each way: |fl(fl(x Δt)/Δt) − x| ≤
/// (ε + ε²/4)|x|. And (x̄1 − x̄0)/Δt is a `Velocity<A, A>` with
/// x̄0 + v·Δt = x̄1 to 4 ε max(|x0|, |x1|) (four roundings, two of them of
/// |x1 − x0| ≤ 2 max: 3.5 ε).
#[test]
fn time_step_changes_the_order() {
    let strategy = (
        prop::array::uniform3(-1e3..1e3_f64),
        prop::array::uniform3(-1e3..1e3_f64),
        log_uniform(1e-3, 1e3),
    );
    property(
        "TimeStep order arithmetic [(1 + ε) ε |x|, 4 ε |x|]",
        strategy,
        |(x0, x1, dt)| {
            let dt = TimeStep(dt);
            let v = Velocity::<S, R>::from_array(x0);
            let step: Derivative<S, R, Order0> = v * dt;
            let back: Velocity<S, R> = step / dt;
            let a = Acceleration::<S, R>::from_array(x1);
            let dv: Velocity<S, R> = a * dt;
            let a_back: Acceleration<S, R> = dv / dt;
            let mut worst = 0.0_f64;
            for (got, want) in [(back.to_array(), x0), (a_back.to_array(), x1)] {
                for (g, w) in got.into_iter().zip(want) {
                    worst = worst.max(within("v·Δt/Δt", (g - w).abs(), w.abs(), 1.0 + EPS)?);
                }
            }
            let (p0, p1) = (Column::<S>::from_array(x0), Column::<S>::from_array(x1));
            let velocity: Velocity<S, S> = (p1 - p0) / dt;
            let advanced: Column<S> = p0 + velocity * dt;
            for i in 0..3 {
                let scale = x0[i].abs().max(x1[i].abs());
                worst = worst.max(within(
                    "x0 + v·Δt",
                    (advanced.to_array()[i] - x1[i]).abs(),
                    scale,
                    4.0,
                )?);
            }
            Ok(worst)
        },
    );
}

// ---------------------------------------------------------------------------
// 4. The singularity of (3.20)
// ---------------------------------------------------------------------------

fn assert_singular<X: Debug>(what: &str, result: Result<X, AxisRateError<f64>>, angle: f64) {
    match result {
        Err(AxisRateError::Singular {
            angle: reported,
            threshold,
        }) => {
            assert_eq!(
                reported.to_bits(),
                angle.to_bits(),
                "{what}: angle reported"
            );
            assert_eq!(threshold, EPS.sqrt(), "{what}: threshold reported");
        }
        other => panic!("{what} at ϑ = {angle:e}: expected Singular, got {other:?}"),
    }
}

fn finite(x: &[f64]) -> bool {
    x.iter().all(|v| v.is_finite())
}

#[test]
fn documented_threshold_is_sqrt_epsilon() {
    assert_eq!(axis_rate_threshold::<f64>(), f64::EPSILON.sqrt());
    assert!((1.4901e-8..1.4902e-8).contains(&axis_rate_threshold::<f64>()));
    assert_eq!(axis_rate_threshold::<f32>(), f32::EPSILON.sqrt());
}

#[test]
fn singular_angles_are_refused() {
    let axis = Column::<S>::new(0.3, -0.4, 0.5);
    let w_r = AngularVelocity::<R, R, S>::new(0.1, -0.2, 0.3);
    let w_s = AngularVelocity::<S, R, S>::new(-0.3, 0.2, 0.1);
    let threshold = axis_rate_threshold::<f64>();
    let just_below = 2.0 * (0.5 * threshold).asin();
    for angle in [
        0.0,
        -0.0,
        1e-9,
        -1e-9,
        1e-300,
        TAU,
        -TAU,
        2.0 * TAU,
        -2.0 * TAU,
        just_below,
        TAU - just_below,
        -TAU + just_below,
    ] {
        assert!((0.5 * angle).sin().abs() < threshold);
        assert_singular(
            "from_turning",
            AxisAngleMotion::<S, R>::try_from_turning(axis, angle, w_r),
            angle,
        );
        assert_singular(
            "from_reference",
            AxisAngleMotion::<S, R>::try_from_reference(axis, angle, w_s),
            angle,
        );
        assert_singular(
            "K_r",
            try_axis_rate_tensor_turning::<S, R, f64>(axis, angle),
            angle,
        );
        assert_singular(
            "K_s",
            try_axis_rate_tensor_reference::<S, f64>(axis, angle),
            angle,
        );
    }
    let message = try_axis_rate_tensor_reference::<S, f64>(axis, 0.0)
        .unwrap_err()
        .to_string();
    assert!(message.contains("(3.20) is singular"), "{message}");
}

/// Just above the threshold, |sin(ϑ/2)| = 2·threshold, everything is
/// finite; K is about cot(ϑ/2)/2 ≈ 1/(4·threshold) ≈ 1.7·10⁷.
#[test]
fn just_above_the_threshold_is_finite() {
    let axis = Column::<S>::new(0.3, -0.4, 0.5);
    let w_r = AngularVelocity::<R, R, S>::new(0.1, -0.2, 0.3);
    let w_s = AngularVelocity::<S, R, S>::new(-0.3, 0.2, 0.1);
    let threshold = axis_rate_threshold::<f64>();
    for factor in [2.0, 1.0 + 1e-6] {
        let offset = 2.0 * (factor * threshold).asin();
        for angle in [
            offset,
            -offset,
            TAU - offset,
            TAU + offset,
            -TAU + offset,
            -TAU - offset,
            2.0 * TAU + offset,
            2.0 * TAU - offset,
        ] {
            let half_sin = (0.5 * angle).sin().abs();
            assert!(
                half_sin >= threshold,
                "ϑ = {angle}: |sin(ϑ/2)| = {half_sin:e}"
            );
            if factor == 2.0 {
                assert!((half_sin / (2.0 * threshold) - 1.0).abs() < 1e-7);
            }
            let body = AxisAngleMotion::<S, R>::try_from_turning(axis, angle, w_r).unwrap();
            let spatial = AxisAngleMotion::<S, R>::try_from_reference(axis, angle, w_s).unwrap();
            for m in [body, spatial] {
                assert!(finite(&m.axis_rate().to_array()) && m.angle_rate().is_finite());
                assert!(finite(&m.angular_velocity_in_turning().to_array()));
            }
            let k_r = try_axis_rate_tensor_turning::<S, R, f64>(axis, angle).unwrap();
            let k_s = try_axis_rate_tensor_reference::<S, f64>(axis, angle).unwrap();
            assert!(finite(&flat(k_r.to_rows())) && finite(&flat(k_s.to_rows())));
            let largest = max_norm(flat(k_r.to_rows()));
            let cot = 1.0 / (0.5 * angle).tan();
            assert!(largest <= 0.5 * (1.0 + cot.abs()) && largest > 0.1 * cot.abs());
            // Near the singularity ȧ = K_r·ω still satisfies (3.16) back.
            let back = body.angular_velocity_in_turning();
            let scale = (1.0 + cot.abs()) * w_r.norm();
            let error = max_abs(back.to_array(), w_r.to_array());
            assert!(error <= 32.0 * EPS * scale, "ϑ = {angle}: {error:e}");
        }
    }
}

#[test]
fn bad_axis_or_angle_is_an_axis_angle_error() {
    let axis = Column::<S>::new(0.3, -0.4, 0.5);
    let w_r = AngularVelocity::<R, R, S>::new(0.1, -0.2, 0.3);
    let w_s = AngularVelocity::<S, R, S>::new(-0.3, 0.2, 0.1);
    let zero = Column::<S>::zero();
    let nan_axis = Column::<S>::new(f64::NAN, 0.0, 1.0);
    let cases = [
        (axis, f64::NAN, AxisAngleError::NonFiniteAngle),
        (axis, f64::INFINITY, AxisAngleError::NonFiniteAngle),
        (zero, 1.0, AxisAngleError::ZeroAxis),
        // The input is checked before the singularity.
        (zero, 0.0, AxisAngleError::ZeroAxis),
        (nan_axis, 1.0, AxisAngleError::NonFiniteAxis),
    ];
    for (a, angle, expected) in cases {
        let want = Err(AxisRateError::AxisAngle(expected));
        assert_eq!(
            AxisAngleMotion::<S, R>::try_from_turning(a, angle, w_r).map(|_| ()),
            want
        );
        assert_eq!(
            AxisAngleMotion::<S, R>::try_from_reference(a, angle, w_s).map(|_| ()),
            want
        );
        assert_eq!(
            try_axis_rate_tensor_turning::<S, R, f64>(a, angle).map(|_| ()),
            want
        );
        assert_eq!(
            try_axis_rate_tensor_reference::<S, f64>(a, angle).map(|_| ()),
            want
        );
        assert_eq!(
            AxisAngleMotion::<S, R>::try_new(a, angle, Velocity::zero(), 0.0).map(|_| ()),
            Err(expected)
        );
    }
    // A NaN angular velocity gives an error that says so, never a motion
    // with NaN in it; so does a NaN rate given to `new`.
    let nan_w = AngularVelocity::<R, R, S>::new(f64::NAN, 0.0, 0.0);
    assert_eq!(
        AxisAngleMotion::<S, R>::try_from_turning(axis, 1.0, nan_w).map(|_| ()),
        Err(AxisRateError::NonFiniteAngularVelocity)
    );
    let nan_w = AngularVelocity::<S, R, S>::new(0.0, f64::INFINITY, 0.0);
    assert_eq!(
        AxisAngleMotion::<S, R>::try_from_reference(axis, 1.0, nan_w).map(|_| ()),
        Err(AxisRateError::NonFiniteAngularVelocity)
    );
    assert_eq!(
        AxisAngleMotion::<S, R>::try_new(axis, 1.0, Velocity::new(f64::NAN, 0.0, 0.0), 0.0)
            .map(|_| ()),
        Err(AxisAngleError::NonFiniteRate)
    );
    assert_eq!(
        AxisAngleMotion::<S, R>::try_new(axis, 1.0, Velocity::zero(), f64::NAN).map(|_| ()),
        Err(AxisAngleError::NonFiniteRate)
    );
}

// ---------------------------------------------------------------------------
// 5. The printed notation
// ---------------------------------------------------------------------------

#[test]
fn display_names_the_bases() {
    let quarter =
        Transform::<S, R>::try_from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
            .unwrap();
    let apparent = Velocity::<R, R>::new(1.0, 2.0, 3.0);
    assert_eq!(format!("{apparent}"), "x\u{307}\u{304}^r = [1, 2, 3]");
    let turned: Velocity<S, R> = quarter * apparent;
    assert_eq!(
        format!("{turned}"),
        "x\u{307}\u{304}^s (taken in r) = [-2, 1, 3]"
    );
    let absolute: Velocity<S, S> =
        turned.transport(Column::zero(), AngularVelocity::<S, R, S>::zero());
    assert_eq!(format!("{absolute}"), "x\u{307}\u{304}^s = [-2, 1, 3]");
    let acceleration = Acceleration::<R, R>::new(0.5, 0.0, -1.0);
    assert_eq!(
        format!("{acceleration}"),
        "x\u{308}\u{304}^r = [0.5, 0, -1]"
    );
    assert_eq!(
        format!("{:.1}", quarter * acceleration),
        "x\u{308}\u{304}^s (taken in r) = [0.0, 0.5, -1.0]"
    );
    let displacement: Derivative<S, R, Order0> = turned * TimeStep(0.5);
    assert_eq!(
        format!("{displacement}"),
        "x\u{304}^s (taken in r) = [-1, 0.5, 1.5]"
    );
    assert_eq!(
        format!("{}", apparent.named("v")),
        "v\u{307}\u{304}^r = [1, 2, 3]"
    );

    let w = AngularVelocity::<R, R, S>::new(0.5, 0.0, 2.0);
    assert_eq!(format!("{w}"), "ω\u{304}_rs^r = [0.5, 0, 2]");
    assert_eq!(format!("{}", quarter * w), "ω\u{304}_rs^s = [0, 0.5, 2]");
    assert_eq!(format!("{}", -w), "ω\u{304}_sr^r = [-0.5, -0, -2]");
    let w_dot = AngularAcceleration::<R, R, S>::new(0.0, 1.0, 0.0);
    assert_eq!(format!("{w_dot}"), "ω\u{307}\u{304}_rs^r = [0, 1, 0]");

    // A rate tensor prints under the symbol it is given, as given; by
    // default as Ẋ (U+1E8A).
    let rate: TensorRate<S, R, Order1> = quarter.derivative_from_turning(w);
    assert_eq!(
        format!("{rate:.1}"),
        "\u{1e8a}^s_r = [[-2.0, 0.0, 0.5], [0.0, -2.0, 0.0], [0.0, 0.5, 0.0]]"
    );
    assert_eq!(
        format!("{:.1}", rate.named("E\u{307}")),
        "E\u{307}^s_r = [[-2.0, 0.0, 0.5], [0.0, -2.0, 0.0], [0.0, 0.5, 0.0]]"
    );
}

/// An axis rate near the largest finite numbers: ā·ȧ overflowed and the
/// motion held NaN. Now its part across ā is formed on ȧ scaled down and
/// scaled back: finite, ⟂ ā, and exact here (ȧ ∥ ā leaves nothing; ȧ ⟂ ā
/// is kept). A rate whose part across ā itself overflows is refused.
#[test]
fn huge_axis_rates_stay_finite_or_are_refused() {
    let big = 1.5e308;
    let along = AxisAngleMotion::<S, R>::try_new(
        Column::new(1.0, 1.0, 1.0),
        1.0,
        Velocity::of_components(Column::new(big, big, big)),
        0.0,
    )
    .unwrap();
    let rate = along.axis_rate().to_column();
    assert!(rate.is_finite(), "{rate:?}");
    assert!(rate.norm() <= 8.0 * f64::EPSILON * big, "{rate:?}");
    assert!(along.angular_velocity_in_turning().to_column().is_finite());

    let across = AxisAngleMotion::<S, R>::try_new(
        Column::e3(),
        1.0,
        Velocity::of_components(Column::new(big, -big, 0.0)),
        0.0,
    )
    .unwrap();
    assert_eq!(across.axis_rate().to_column().to_array(), [big, -big, 0.0]);

    // (MAX, MAX, −MAX) with ā = (1, 1, 1)/√3: its part across ā is
    // MAX·(2/3, 2/3, −4/3), beyond the range.
    let m = f64::MAX;
    assert_eq!(
        AxisAngleMotion::<S, R>::try_new(
            Column::new(1.0, 1.0, 1.0),
            1.0,
            Velocity::of_components(Column::new(m, m, -m)),
            0.0
        ),
        Err(AxisAngleError::NonFiniteRate)
    );
}

/// The axis-rate error names its cause as `source`, and the fieldless
/// errors can key a set.
#[test]
fn axis_rate_error_source_and_hashable_errors() {
    use std::error::Error as _;
    let e: AxisRateError<f64> = AxisRateError::AxisAngle(AxisAngleError::ZeroAxis);
    let source = e.source().expect("a source");
    assert_eq!(
        source.downcast_ref::<AxisAngleError>(),
        Some(&AxisAngleError::ZeroAxis)
    );
    assert!(
        !e.to_string().contains(&source.to_string()),
        "{e} repeats its source"
    );
    assert!(AxisRateError::<f64>::NonFiniteAngularVelocity
        .source()
        .is_none());
    let set: std::collections::HashSet<AxisAngleError> = [
        AxisAngleError::ZeroAxis,
        AxisAngleError::ZeroAxis,
        AxisAngleError::NonFiniteRate,
    ]
    .into();
    assert_eq!(set.len(), 2);
    let normalize: std::collections::HashSet<hassenpflug::NormalizeError> = [
        hassenpflug::NormalizeError::Zero,
        hassenpflug::NormalizeError::NotFinite,
    ]
    .into();
    assert_eq!(normalize.len(), 2);
}

#[test]
fn is_finite_on_rates() {
    assert!(AngularVelocity::<R, R, S>::new(1.0, 2.0, 3.0).is_finite());
    assert!(!AngularVelocity::<R, R, S>::new(1.0, f64::NAN, 3.0).is_finite());
    assert!(!AngularAcceleration::<R, R, S>::new(f64::INFINITY, 0.0, 0.0).is_finite());
    assert!(Velocity::<S, S>::of_components(Column::e1()).is_finite());
    assert!(!Velocity::<S, S>::of_components(Column::new(0.0, 0.0, f64::NAN)).is_finite());
}

/// Two samples of one ω_rs: `lerp` between them and a scalar division, with
/// the bases kept (`+` chains subscripts, so it cannot average them).
#[test]
fn samples_of_one_angular_velocity_interpolate() {
    let w0 = AngularVelocity::<R, R, S>::new(1.0, 2.0, -4.0);
    let w1 = AngularVelocity::<R, R, S>::new(3.0, -2.0, 0.0);
    assert_eq!(w0.lerp(w1, 0.0), w0);
    assert_eq!(w0.lerp(w1, 1.0), w1);
    let mid: AngularVelocity<R, R, S> = w0.lerp(w1, 0.5);
    assert_eq!(mid.to_array(), [2.0, 0.0, -2.0]);
    assert_eq!((w1 / 2.0).to_array(), [1.5, -1.0, 0.0]);
    // The ends exactly, even where a + t(b − a) would miss: 1e16 and 1.
    let (big, one) = (
        AngularVelocity::<R, R, S>::new(1e16, 0.0, 0.0),
        AngularVelocity::<R, R, S>::new(1.0, 0.0, 0.0),
    );
    assert_eq!(big.lerp(one, 1.0), one);
    assert_eq!(big.lerp(one, 0.0), big);
    let a = AngularAcceleration::<R, R, S>::new(2.0, 4.0, 6.0);
    assert_eq!(a.lerp(a * 3.0, 0.25).to_array(), [3.0, 6.0, 9.0]);
    assert_eq!((a / 4.0).to_array(), [0.5, 1.0, 1.5]);
}
