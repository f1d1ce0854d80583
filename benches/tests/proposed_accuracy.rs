//! The alternative kernels (`src/k_proposed.rs`) against the library's own
//! double-double reference (`../support`, checked against mpmath), next
//! to the current kernels (the twin): the largest element error in ε over
//! the reference's deterministic cases. Run with
//! `cargo test --release --test proposed_accuracy -- --nocapture`.

use hassenpflug_benches::{k_proposed as p, k_twin as t};
use hassenpflug_test_support::reference;
use reference::{cases, max_abs_diff_mat, max_abs_diff_vec};

const EPS: f64 = f64::EPSILON;

#[test]
fn alternative_kernels_against_the_current_ones() {
    let cases = cases(200_000, 0x5EED);
    let (mut rod_now, mut rod_new) = (0.0_f64, 0.0_f64);
    let mut q_now = 0.0_f64;
    let (mut rod_glam, mut rod_na, mut q_glam, mut q_na) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    for (axis, angle) in cases {
        let exact = reference::rodrigues(axis, angle);
        rod_now = rod_now.max(max_abs_diff_mat(
            &t::to_rows(t::from_axis_angle(axis, angle).unwrap()),
            &exact,
        ));
        rod_new = rod_new.max(max_abs_diff_mat(
            &t::to_rows(p::from_axis_angle(axis, angle).unwrap()),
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
        q_now = q_now.max(nearer(t::euler_from_transform(t::from_rows(rows))));
        // The peers, on the same inputs (rows of the f64 matrices).
        let g = glam::DMat3::from_axis_angle(glam::DVec3::from(axis).normalize(), angle);
        let g_rows = g.transpose().to_cols_array_2d();
        rod_glam = rod_glam.max(max_abs_diff_mat(&g_rows, &exact));
        let n = nalgebra::Rotation3::from_axis_angle(
            &nalgebra::Unit::new_normalize(nalgebra::Vector3::from(axis)),
            angle,
        );
        let n_rows: [[f64; 3]; 3] = core::array::from_fn(|i| core::array::from_fn(|j| n[(i, j)]));
        rod_na = rod_na.max(max_abs_diff_mat(&n_rows, &exact));
        let gq = glam::DQuat::from_mat3(&glam::DMat3::from_cols_array_2d(&rows).transpose());
        q_glam = q_glam.max(nearer([gq.w, gq.x, gq.y, gq.z]));
        let nm = nalgebra::Matrix3::from_fn(|i, j| rows[i][j]);
        let nq = nalgebra::UnitQuaternion::from_rotation_matrix(
            &nalgebra::Rotation3::from_matrix_unchecked(nm),
        );
        q_na = q_na.max(nearer([nq.w, nq.i, nq.j, nq.k]));
    }
    println!("| kernel | current | alternative | glam | nalgebra |");
    println!("|---|---:|---:|---:|---:|");
    let e = |x: f64| format!("{:.2} ε", x / EPS);
    for (name, now, new, g, n) in [
        (
            "Rodrigues (from_axis_angle)",
            rod_now,
            e(rod_new),
            rod_glam,
            rod_na,
        ),
        (
            "E → Euler parameters (from_transform)",
            q_now,
            "– (adopted)".to_string(),
            q_glam,
            q_na,
        ),
    ] {
        println!("| {name} | {} | {new} | {} | {} |", e(now), e(g), e(n));
    }
    // The library documents 4 ε and 3 ε for these.
    assert!(rod_now <= 4.0 * EPS && rod_new <= 4.0 * EPS);
    assert!(q_now <= 3.0 * EPS);
}

/// The Hamilton product a ⊗ b of two unit quaternions, each element a sum
/// of four products: the element error against the exact product of the
/// same f64 inputs (each product exact in double-double, the sums rounded
/// once at the end), for the library's order (b0, b1, b3, b2), the order it
/// had before (a0, a1, a2, a3, the proposed column) and the peers.
#[test]
fn hamilton_product_orders() {
    use hassenpflug_test_support::double_double::Dd;
    let qs: Vec<[f64; 4]> = cases(100_000, 0xC0FFEE)
        .into_iter()
        .map(|(axis, angle)| reference::vec_to_f64(&reference::quaternion(axis, angle)))
        .collect();
    let exact = |a: [f64; 4], b: [f64; 4]| -> [f64; 4] {
        // (sign, index of a, index of b) of each term, by element.
        const TERMS: [[(f64, usize, usize); 4]; 4] = [
            [(1.0, 0, 0), (-1.0, 1, 1), (-1.0, 2, 2), (-1.0, 3, 3)],
            [(1.0, 0, 1), (1.0, 1, 0), (1.0, 2, 3), (-1.0, 3, 2)],
            [(1.0, 0, 2), (-1.0, 1, 3), (1.0, 2, 0), (1.0, 3, 1)],
            [(1.0, 0, 3), (1.0, 1, 2), (-1.0, 2, 1), (1.0, 3, 0)],
        ];
        TERMS.map(|terms| {
            terms
                .iter()
                .fold(Dd::new(0.0, 0.0), |sum, &(sign, i, j)| {
                    sum + Dd::from_prod(sign * a[i], b[j])
                })
                .to_f64()
        })
    };
    let err = |q: [f64; 4], r: [f64; 4]| {
        q.iter()
            .zip(&r)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let (mut now, mut before, mut g, mut n) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    for pair in qs.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let r = exact(a, b);
        now = now.max(err(t::euler_mul(a, b), r));
        before = before.max(err(p::hamilton(a, b), r));
        let gq = glam::DQuat::from_xyzw(a[1], a[2], a[3], a[0])
            * glam::DQuat::from_xyzw(b[1], b[2], b[3], b[0]);
        g = g.max(err([gq.w, gq.x, gq.y, gq.z], r));
        let nq = nalgebra::Quaternion::new(a[0], a[1], a[2], a[3])
            * nalgebra::Quaternion::new(b[0], b[1], b[2], b[3]);
        n = n.max(err([nq.w, nq.i, nq.j, nq.k], r));
    }
    let e = |x: f64| format!("{:.2} ε", x / EPS);
    println!(
        "| Hamilton product a ⊗ b | {} | {} (before) | {} | {} |",
        e(now),
        e(before),
        e(g),
        e(n)
    );
    // Four products, each within ½ ulp of a number ≤ 1, and three sums.
    assert!(now <= 2.0 * EPS && before <= 2.0 * EPS);
}

/// `from_transform_branch_free` (the proposed mat_to_quat) claims the bits
/// of the library's `from_transform`: checked on rotations over the
/// reference's cases, on half turns (q0 = 0, where the canonical sign looks
/// past q0), on matrices on each boundary of the pivot, on arbitrary
/// matrices that are not rotations, and on NaN, infinite and zero elements.
#[test]
fn branch_free_from_transform_has_the_same_bits() {
    let bits = |q: [f64; 4]| q.map(f64::to_bits);
    let same = |rows: [[f64; 3]; 3]| {
        let e = t::from_rows(rows);
        assert_eq!(
            bits(p::from_transform_branch_free(e)),
            bits(t::euler_from_transform(e)),
            "rows {rows:?}"
        );
    };
    for (axis, angle) in cases(50_000, 0xB175) {
        same(reference::mat_to_f64(&reference::rodrigues(axis, angle)));
        // The half turn about the same axis: E = 2āāᵀ − I.
        let n = axis.iter().map(|x| x * x).sum::<f64>().sqrt();
        let a = axis.map(|x| x / n);
        same(core::array::from_fn(|i| {
            core::array::from_fn(|j| 2.0 * a[i] * a[j] - f64::from(u8::from(i == j)))
        }));
    }
    // Arbitrary matrices, elements in [-2, 2] and on the pivot's
    // boundaries (E33 = 0, E11 = E22, E11 + E22 = 0), by a fixed LCG.
    let mut state = 0x2545_F491_4F6C_DD1D_u64;
    let mut next = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1);
        (state >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
    };
    for k in 0..100_000 {
        let mut rows: [[f64; 3]; 3] = core::array::from_fn(|_| core::array::from_fn(|_| next()));
        match k % 4 {
            1 => rows[2][2] = 0.0,
            2 => rows[1][1] = rows[0][0],
            3 => rows[1][1] = -rows[0][0],
            _ => {}
        }
        same(rows);
    }
    for special in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -0.0, 1e300] {
        for i in 0..9 {
            let mut rows = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
            rows[i / 3][i % 3] = special;
            same(rows);
            let mut half = [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]];
            half[i / 3][i % 3] = special;
            same(half);
        }
        same([[special; 3]; 3]);
    }
}
