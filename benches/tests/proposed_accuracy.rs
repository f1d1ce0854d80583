//! The proposed kernels (`src/k_proposed.rs`) against the library's own
//! double-double reference (`../tests/common`, checked against mpmath), next
//! to the current kernels (the twin): the largest element error in ε over
//! the reference's deterministic cases. Run with
//! `cargo test --release --test proposed_accuracy -- --nocapture`.

#[path = "../../tests/common/mod.rs"]
#[allow(dead_code, clippy::all)]
mod common;

use common::double_double::Dd;
use common::reference::{self, cases, max_abs_diff_mat, max_abs_diff_vec};
use hassenpflug_benches::{k_proposed as p, twin as t};

const EPS: f64 = f64::EPSILON;

#[test]
fn proposed_kernels_are_as_accurate_as_the_current_ones() {
    let cases = cases(200_000, 0x5EED);
    let (mut rod_now, mut rod_new) = (0.0_f64, 0.0_f64);
    let (mut exp_now, mut exp_new) = (0.0_f64, 0.0_f64);
    let (mut q_now, mut q_new) = (0.0_f64, 0.0_f64);
    let (mut m_now, mut m_new) = (0.0_f64, 0.0_f64);
    for (axis, angle) in cases {
        let exact = reference::rodrigues(axis, angle);
        rod_now = rod_now.max(max_abs_diff_mat(
            &t::from_axis_angle(axis, angle).unwrap(),
            &exact,
        ));
        rod_new = rod_new.max(max_abs_diff_mat(
            &p::from_axis_angle(axis, angle).unwrap(),
            &exact,
        ));
        let v = t::col_scale(axis, angle);
        let exact = reference::exp_map(v);
        exp_now = exp_now.max(max_abs_diff_mat(&t::exp(v), &exact));
        exp_new = exp_new.max(max_abs_diff_mat(&p::exp(v), &exact));
        // ±q are one rotation: the error is to the nearer sign.
        let exact = reference::exp_map_quaternion(v);
        let to_either = |q: [f64; 4]| {
            let minus = q.map(|x| -x);
            max_abs_diff_vec(&q, &exact).min(max_abs_diff_vec(&minus, &exact))
        };
        let now = t::euler_from_axis_angle(v, t::norm(v)).unwrap_or([1.0, 0.0, 0.0, 0.0]);
        let new = p::euler_from_rotation_vector(v).unwrap();
        q_now = q_now.max(to_either(now));
        q_new = q_new.max(to_either(new));
        // to_matrix of the f64 parameters, against the exact matrix of
        // those same parameters.
        let q = t::euler_from_axis_angle(axis, angle).unwrap();
        let exact = reference::quaternion_to_matrix(q.map(|x| Dd::new(x, 0.0)));
        m_now = m_now.max(max_abs_diff_mat(&t::quaternion_to_matrix(&q), &exact));
        m_new = m_new.max(max_abs_diff_mat(&p::quaternion_to_matrix(&q), &exact));
    }
    println!("| kernel | current | proposed |");
    println!("|---|---:|---:|");
    for (name, now, new) in [
        ("Rodrigues (from_axis_angle)", rod_now, rod_new),
        ("exp", exp_now, exp_new),
        ("rotation vector → Euler parameters", q_now, q_new),
        ("Euler parameters → E", m_now, m_new),
    ] {
        println!("| {name} | {:.2} ε | {:.2} ε |", now / EPS, new / EPS);
    }
    // The library documents 4 ε for each of these.
    assert!(rod_new <= 4.0 * EPS && exp_new <= 4.0 * EPS);
    assert!(q_new <= 4.0 * EPS && m_new <= 4.0 * EPS);
}
