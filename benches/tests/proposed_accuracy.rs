//! The alternative kernels (`src/k_proposed.rs`) against the library's own
//! double-double reference (`../tests/common`, checked against mpmath), next
//! to the current kernels (the twin): the largest element error in ε over
//! the reference's deterministic cases. Run with
//! `cargo test --release --test proposed_accuracy -- --nocapture`.

#[path = "../../tests/common/mod.rs"]
#[allow(dead_code, clippy::all)]
mod common;

use common::reference::{self, cases, max_abs_diff_mat, max_abs_diff_vec};
use hassenpflug_benches::{k_proposed as p, twin as t};

const EPS: f64 = f64::EPSILON;

#[test]
fn alternative_kernels_against_the_current_ones() {
    let cases = cases(200_000, 0x5EED);
    let (mut rod_now, mut rod_new) = (0.0_f64, 0.0_f64);
    let (mut q_now, mut q_new) = (0.0_f64, 0.0_f64);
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
        // From the correctly rounded exact matrix to the exact parameters,
        // to the nearer sign (±q are one rotation).
        let rows = reference::mat_to_f64(&exact);
        let q_exact = reference::quaternion(axis, angle);
        let nearer = |q: [f64; 4]| {
            let minus = q.map(|x| -x);
            max_abs_diff_vec(&q, &q_exact).min(max_abs_diff_vec(&minus, &q_exact))
        };
        q_now = q_now.max(nearer(t::euler_from_transform(rows)));
        q_new = q_new.max(nearer(p::euler_from_transform(rows)));
    }
    println!("| kernel | current | alternative |");
    println!("|---|---:|---:|");
    for (name, now, new) in [
        ("Rodrigues (from_axis_angle)", rod_now, rod_new),
        ("E → Euler parameters (from_transform)", q_now, q_new),
    ] {
        println!("| {name} | {:.2} ε | {:.2} ε |", now / EPS, new / EPS);
    }
    // The library documents 4 ε and 3 ε for these.
    assert!(rod_now <= 4.0 * EPS && rod_new <= 4.0 * EPS);
    assert!(q_now <= 3.0 * EPS && q_new <= 3.0 * EPS);
}
