//! Section 4.2 of the paper: the Euler parameters, (4.2)–(4.14).
//!
//! Tolerances are multiples of ε = `f64::EPSILON`. The accuracy tests
//! (`mod accuracy`, at the end) compare with the double-double reference of
//! `support/` over 10⁵ cases; run
//! `cargo test --test euler_parameters -- --nocapture accuracy` to see the
//! figures. The property tests bound what the accuracy figures imply, with
//! the worst value measured over 10⁶ random cases quoted beside each bound.

use hassenpflug_test_support as common;

use core::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI};

use hassenpflug::kinematics::AngularVelocity;
use hassenpflug::rotation::AxisAngleError;
use hassenpflug::{Column, EulerParameters, EulerParametersError, Rotation, Tensor, Transform};
use proptest::prelude::*;

use common::double_double::Dd;
use common::reference;
use common::scalar::TestScalar;
use common::strategies::{angle, axis, euler_parameters, omega};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

const EPS: f64 = f64::EPSILON;

type Params = EulerParameters<S, R>;

fn max_diff4(a: [f64; 4], b: [f64; 4]) -> f64 {
    a.iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The distance between two sets of parameters of the same rotation: the
/// smaller of |a − b| and |a + b| (4.7), component-wise.
fn max_diff4_up_to_sign(a: [f64; 4], b: [f64; 4]) -> f64 {
    max_diff4(a, b).min(max_diff4(a, b.map(|x| -x)))
}

fn max_diff_rows(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn norm4(q: [f64; 4]) -> f64 {
    q.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Is `q` in the documented canonical form: q0 > 0, or q0 = 0 and the first
/// non-zero of q1, q2, q3 positive?
fn is_canonical(q: [f64; 4]) -> bool {
    q.iter()
        .copied()
        .find(|x| *x != 0.0)
        .is_some_and(|x| x > 0.0)
}

fn column_r() -> impl Strategy<Value = Column<R>> {
    prop::array::uniform3(-10.0..10.0_f64).prop_map(Column::from_array)
}

/// (4.3) written with the crate's tensors: I + 2 q0 q̃ + 2 q̃·q̃.
fn matrix_by_4_3(q: Params) -> [[f64; 3]; 3] {
    let [q0, q1, q2, q3] = q.to_wxyz();
    let q_tilde = Column::<S>::new(q1, q2, q3).tilde();
    let e: Tensor<S, S> = Tensor::identity() + q_tilde * (2.0 * q0) + q_tilde * q_tilde * 2.0;
    e.to_rows()
}

/// (4.13) as printed, ½ [0, −ω̲; ω̄, ∓ω̃] · [q0; q̄], as a 4 × 4 matrix product
/// (`sign` −1 for ω̄^r, +1 for ω̄^s).
fn rate_by_4_13(q: [f64; 4], w: [f64; 3], sign: f64) -> [f64; 4] {
    let [w1, w2, w3] = w;
    let w_tilde = [[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]];
    let mut m = [[0.0; 4]; 4];
    for i in 0..3 {
        m[0][i + 1] = -w[i];
        m[i + 1][0] = w[i];
        for j in 0..3 {
            m[i + 1][j + 1] = sign * w_tilde[i][j];
        }
    }
    core::array::from_fn(|i| 0.5 * (0..4).map(|j| m[i][j] * q[j]).sum::<f64>())
}

/// The exact half turn E = 2 ā āᵀ − I about `direction`, formed in
/// double-double and rounded: a symmetric matrix, as every half turn is.
fn exact_half_turn(direction: [f64; 3]) -> [[f64; 3]; 3] {
    let a = reference::unit_axis(direction);
    let mut m = [[0.0; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            let delta = if i == j { Dd::ONE } else { Dd::ZERO };
            *x = (a[i] * a[j] * 2.0 - delta).to_f64();
        }
    }
    m
}

// Sections 4.1-4.3 for f32 and f64, from one body.
common::for_f32_and_f64! {
    properties;

    const EPS: f64 = <T as TestScalar>::EPS;

    type Params = EulerParameters<S, R, T>;

    /// Exactly, in f64.
    fn a64<const N: usize>(x: [T; N]) -> [f64; N] {
        x.map(TestScalar::f64)
    }

    fn r64(rows: [[T; 3]; 3]) -> [[f64; 3]; 3] {
        rows.map(a64)
    }

    fn norm3(x: [f64; 3]) -> f64 {
        x.iter().map(|c| c * c).sum::<f64>().sqrt()
    }

    /// The shared strategies' axes, rounded to T.
    fn axis_t() -> impl Strategy<Value = Column<S, T>> {
        axis::<S>().prop_map(|a| Column::from_array(a.to_array().map(T::of)))
    }

    /// The shared strategies' angles, rounded to T.
    fn angle_t() -> impl Strategy<Value = T> {
        angle().prop_map(T::of)
    }

    /// The shared strategies' parameters, rounded to T and normalised
    /// there.
    fn params_t<A: hassenpflug::Frame, B: hassenpflug::Frame>() -> impl Strategy<Value = EulerParameters<A, B, T>> {
        euler_parameters::<A, B>()
            .prop_map(|q| EulerParameters::try_normalize_wxyz(q.to_wxyz().map(T::of)).expect("unit parameters"))
    }

    fn omega_t() -> impl Strategy<Value = AngularVelocity<R, R, S, T>> {
        omega::<R, R, S>().prop_map(|w| AngularVelocity::from_array(w.to_array().map(T::of)))
    }

    fn column_r_t() -> impl Strategy<Value = Column<R, T>> {
        column_r().prop_map(|x| Column::from_array(x.to_array().map(T::of)))
    }

    /// (4.3) written with the crate's tensors in T: I + 2 q0 q̃ + 2 q̃·q̃.
    fn matrix_by_4_3(q: Params) -> [[T; 3]; 3] {
        let [q0, q1, q2, q3] = q.to_wxyz();
        let two = T::of(2.0);
        let q_tilde = Column::<S, T>::new(q1, q2, q3).tilde();
        let e: Tensor<S, S, T> = Tensor::identity() + q_tilde * (two * q0) + q_tilde * q_tilde * two;
        e.to_rows()
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        /// (4.2): q0 = cos(ϑ/2), q̄ = sin(ϑ/2) ā, in the canonical sign (the
        /// same operations as the test's: measured 0); and E^s_r(q) (4.3)/(4.5)
        /// is the Rodrigues matrix R̄(ϑ, ā) of (2.3). Each matrix is within a
        /// few ε of exact (accuracy below): their difference within 12 ε
        /// (measured: 6 ε).
        #[test]
        fn from_axis_angle_is_4_2(a in axis_t(), t in angle_t()) {
            let q = Params::try_from_axis_angle(a, t).unwrap();
            let unit = a64(a.to_array());
            let n = norm3(unit);
            let unit = unit.map(|x| x / n);
            let (s, c) = (0.5 * t.f64()).sin_cos();
            let expected = [c, s * unit[0], s * unit[1], s * unit[2]];
            let sign = if c < 0.0 { -1.0 } else { 1.0 };
            prop_assert!(max_diff4(a64(q.to_wxyz()), expected.map(|x| sign * x)) <= 2.0 * EPS);
            let rodrigues = Transform::<S, R, T>::from_rotation(Rotation::try_from_axis_angle(a, t).unwrap());
            let d = max_diff_rows(r64(q.to_transform().to_rows()), r64(rodrigues.to_rows()));
            prop_assert!(d <= 12.0 * EPS, "{} ε", d / EPS);
            let r = max_diff_rows(r64(q.to_rotation().to_rows()), r64(rodrigues.to_rows()));
            prop_assert!(r <= 12.0 * EPS, "{} ε", r / EPS);
        }

        /// The exponential map of the parameters: from_rotation_vector(ϑā) is
        /// (4.2) for the angle ‖ϑā‖ and the axis ϑā/‖ϑā‖, canonical for any
        /// length, 4π and more included (the two ways round differently:
        /// within 2 ε, measured 1 ε), and the same rotation as Rotation::exp
        /// (within 12 ε, as above).
        #[test]
        fn from_rotation_vector_is_4_2_of_the_norm(a in axis_t(), t in -15.0..15.0_f64) {
            let u = a * T::of(t);
            let q = Params::try_exp(u).unwrap();
            let via_axis = Params::try_from_axis_angle(u, u.norm()).unwrap();
            let d = max_diff4(a64(q.to_wxyz()), a64(via_axis.to_wxyz()));
            prop_assert!(d <= 2.0 * EPS, "{} ε", d / EPS);
            prop_assert!(is_canonical(a64(q.to_wxyz())));
            let exp = Rotation::<S, T>::exp(u);
            let r = max_diff_rows(r64(q.to_rotation().to_rows()), r64(exp.to_rows()));
            prop_assert!(r <= 12.0 * EPS, "{} ε", r / EPS);
        }

        /// (4.5), the element form the crate uses (homogeneous, over q·q),
        /// against (4.3), I + 2 q0 q̃ + 2 q̃·q̃, with the crate's tensors (which
        /// takes q·q = 1): each within a few ε of the exact matrix
        /// (`tests/accuracy.rs`), so to 6 ε of each other.
        #[test]
        fn element_form_4_5_is_4_3(q in params_t::<S, R>()) {
            let d = max_diff_rows(r64(q.to_transform().to_rows()), r64(matrix_by_4_3(q)));
            prop_assert!(d <= 6.0 * EPS, "{} ε", d / EPS);
        }

        /// (4.4): E^r_s = E^s_r(q0, −q̄) = (E^s_r)ᵀ. (4.5) forms each pair of
        /// transposed elements from the same products, so the match is exact.
        #[test]
        fn conjugate_is_the_transpose_4_4(q in params_t::<S, R>()) {
            let e_rs: Transform<R, S, T> = q.conjugate().to_transform();
            prop_assert_eq!(e_rs.to_rows(), q.to_transform().transpose().to_rows());
            prop_assert_eq!(q.inverse(), q.conjugate());
            let [q0, q1, q2, q3] = q.to_wxyz();
            prop_assert_eq!(q.conjugate().to_wxyz(), [q0, -q1, -q2, -q3]);
            // q ⊗ q* = (1, 0̄): E^s_r · E^r_s = I, to 6 ε (measured: 3 ε).
            let identity: EulerParameters<S, S, T> = q * q.conjugate();
            prop_assert!(max_diff4(a64(identity.to_wxyz()), [1.0, 0.0, 0.0, 0.0]) <= 6.0 * EPS);
        }

        /// (4.6): every constructor gives unit parameters: |q| − 1 within 2 ε
        /// (measured: 1.5 ε), and q0² + q̲·q̄ − 1 as `norm_error` computes it,
        /// with its own rounding, within 6 ε (measured: 3 ε); `normalize` at any
        /// scale from 10⁻³⁰⁰ to 10³⁰⁰.
        #[test]
        fn every_constructor_is_unit_4_6(
            a in axis_t(),
            t in angle_t(),
            p in params_t::<S, R>(),
            raw in prop::array::uniform4(-1.0..1.0_f64),
            scale in -T::MAX_DECADE..T::MAX_DECADE,
            f in 0.0..1.0_f64,
        ) {
            let q = Params::try_from_axis_angle(a, t).unwrap();
            let from_rotation = Params::from_transform(Transform::from_rotation(
                Rotation::try_from_axis_angle(a, t).unwrap(),
            ));
            let scaled = raw.map(|x| T::of(x * 10f64.powi(scale)));
            let mut all = vec![
                ("from_axis_angle", q),
                ("from_transform", from_rotation),
                ("from_transform(to_transform)", Params::from_transform(p.to_transform())),
                ("identity", Params::identity()),
                ("default", Params::default()),
                ("canonical", Params::from_wxyz_unchecked(q.to_wxyz().map(|x| -x)).canonical()),
                ("slerp", q.slerp(p, T::of(f))),
                ("try_from_wxyz", Params::try_from_wxyz(q.to_wxyz()).unwrap()),
                ("try_from_xyzw", Params::try_from_xyzw(q.to_xyzw()).unwrap()),
                ("conjugate", q.conjugate().conjugate()),
            ];
            if scaled.iter().any(|x| *x != T::of(0.0)) {
                all.push(("try_normalize", Params::try_normalize_wxyz(scaled).unwrap()));
            }
            for (name, x) in all {
                prop_assert!(x.norm_error().f64().abs() <= 6.0 * EPS, "{}: {} ε", name, x.norm_error().f64() / EPS);
                prop_assert!((norm4(a64(x.to_wxyz())) - 1.0).abs() <= 2.0 * EPS, "{}", name);
            }
            // The product of two unit sets is unit to rounding, to 10 ε
            // (measured: 5 ε).
            let product = q * p.conjugate();
            prop_assert!(product.norm_error().f64().abs() <= 10.0 * EPS, "{} ε", product.norm_error().f64() / EPS);
        }

        /// (4.7): −q gives the same matrix, and the same rotated vectors,
        /// exactly (every term of (4.5) is a product of two parameters); the
        /// angle between q and −q is 0 to rounding (measured: 0.7 ε).
        #[test]
        fn the_sign_does_not_matter_4_7(q in params_t::<S, R>(), x in column_r_t()) {
            let minus = Params::from_wxyz_unchecked(q.to_wxyz().map(|c| -c));
            prop_assert_eq!(minus.to_transform().to_rows(), q.to_transform().to_rows());
            prop_assert_eq!(minus.rotate(x).to_array(), q.rotate(x).to_array());
            prop_assert!(minus.angle_to(q).f64() <= 2.0 * EPS);
            prop_assert_eq!(minus.canonical(), q);
            prop_assert_eq!(minus.angle(), q.angle());
        }

        /// Composition: E(q_sr ⊗ q_rq) = E^s_r · E^r_q, to 16 ε (measured: 9 ε),
        /// and rotating by the product is rotating by each, to 16 ε |x̄|
        /// (measured: 9 ε).
        #[test]
        fn product_is_composition(q_sr in params_t::<S, R>(), q_rq in params_t::<R, Q>(), x in prop::array::uniform3(-10.0..10.0_f64)) {
            let q_sq: EulerParameters<S, Q, T> = q_sr * q_rq;
            let e_sq: Transform<S, Q, T> = q_sr.to_transform() * q_rq.to_transform();
            let d = max_diff_rows(r64(q_sq.to_transform().to_rows()), r64(e_sq.to_rows()));
            prop_assert!(d <= 16.0 * EPS, "{} ε", d / EPS);
            let x = Column::<Q, T>::from_array(x.map(T::of));
            let via_parameters = q_sr.rotate(q_rq.rotate(x));
            prop_assert!((q_sq.rotate(x) - via_parameters).norm().f64() <= 16.0 * EPS * x.norm().f64());
        }

        /// `rotate` is E^s_r · x̄^r without the matrix, to 8 ε |x̄| (measured:
        /// 4 ε).
        #[test]
        fn rotate_is_the_matrix_product(q in params_t::<S, R>(), x in column_r_t()) {
            let (d, size) = ((q.rotate(x) - q.to_transform() * x).norm().f64(), x.norm().f64());
            prop_assert!(d <= 8.0 * EPS * size, "{} ε", d / (EPS * size));
        }

        /// from_transform ∘ to_transform is the identity on canonical parameters,
        /// to 6 ε (measured: 3 ε). Where |q0| is at rounding level (a half turn
        /// to within ε) the sign of q0 is not determined by the matrix: compare
        /// up to sign there.
        #[test]
        fn from_transform_inverts_to_transform(q in params_t::<S, R>()) {
            let back = Params::from_transform(q.to_transform());
            prop_assert!(is_canonical(a64(back.to_wxyz())));
            let (b, q4) = (a64(back.to_wxyz()), a64(q.to_wxyz()));
            let d = if q4[0] > 4.0 * EPS {
                max_diff4(b, q4)
            } else {
                max_diff4_up_to_sign(b, q4)
            };
            prop_assert!(d <= 6.0 * EPS, "{} ε", d / EPS);
            // The sign given is irrelevant: the matrix is the same (4.7).
            let minus = Params::from_wxyz_unchecked(q.to_wxyz().map(|c| -c));
            prop_assert_eq!(Params::from_transform(minus.to_transform()), back);
        }

        /// The canonical form: q0 > 0 for any angle; for an exact half turn
        /// (q0 = 0) about any axis, the first non-zero component positive. The
        /// axis is within 3 ε of ±ā (measured: 1.04 ε) and the matrix within
        /// 8 ε of the half turn (measured: 4.5 ε).
        #[test]
        fn constructors_return_the_canonical_form(a in axis_t(), t in -20.0..20.0_f64) {
            let q = Params::try_from_axis_angle(a, T::of(t)).unwrap();
            prop_assert!(q.to_wxyz()[0] > T::of(0.0), "{:?}", q);
            let m = exact_half_turn(a64(a.to_array())).map(|r| r.map(T::of));
            let half = Params::from_transform(Transform::from_rows_unchecked(m));
            prop_assert_eq!(half.to_wxyz()[0], T::of(0.0));
            prop_assert!(is_canonical(a64(half.to_wxyz())), "{:?}", half);
            let exact = reference::unit_axis(a64(a.to_array()));
            let mut v = [Dd::ZERO; 4];
            v[1..].copy_from_slice(&exact);
            let h = a64(half.to_wxyz());
            let d = reference::max_abs_diff_vec(&h, &v)
                .min(reference::max_abs_diff_vec(&h.map(|x| -x), &v));
            prop_assert!(d <= 3.0 * EPS, "{} ε", d / EPS);
            let e = max_diff_rows(r64(half.to_transform().to_rows()), r64(m));
            prop_assert!(e <= 8.0 * EPS, "{} ε", e / EPS);
        }

        /// (4.13) both ways: the rate from ω̄^r and from ω̄^s = E^s_r · ω̄^r
        /// agree (to 6 ε |ω|; measured 3.0 ε, most of it the rounding of ω̄^s),
        /// and each matches the matrix of (4.13) as printed (to 2 ε |ω|;
        /// measured 0.77 ε).
        #[test]
        fn rate_from_turning_and_reference_agree_4_13(q in params_t::<S, R>(), w in omega_t()) {
            let w_s: AngularVelocity<S, R, S, T> = q.to_transform() * w;
            let body = a64(q.derivative_from_turning(w).to_wxyz());
            let spatial = a64(q.derivative_from_reference(w_s).to_wxyz());
            let size = w.norm().f64();
            let d = max_diff4(body, spatial);
            prop_assert!(d <= 6.0 * EPS * size, "{} ε|ω|", d / (EPS * size));
            let d = max_diff4(body, rate_by_4_13(a64(q.to_wxyz()), a64(w.to_array()), -1.0));
            prop_assert!(d <= 2.0 * EPS * size, "{} ε|ω|", d / (EPS * size));
            let d = max_diff4(spatial, rate_by_4_13(a64(q.to_wxyz()), a64(w_s.to_array()), 1.0));
            prop_assert!(d <= 2.0 * EPS * size, "{} ε|ω|", d / (EPS * size));
        }

        /// (4.13) against (3.10): the rate of (4.5) along q̇ is Ė^s_r = E^s_r ω̃^r.
        /// `to_transform` is E(q/‖q‖); times q·q it is (4.5)'s homogeneous form,
        /// quadratic in q, so the central difference
        /// [(q·q) E(q + hq̇) − (q·q) E(q − hq̇)] / 2h is its derivative exactly,
        /// which at unit q is Ė because q·q̇ = 0 (4.14). To 16 ε |ω|.
        #[test]
        fn rate_of_the_parameters_is_the_rate_of_the_matrix(q in params_t::<S, R>(), w in omega_t()) {
            let rate = a64(q.derivative_from_turning(w).to_wxyz());
            let size = w.norm().f64();
            let h = 1.0 / size.max(1.0);
            let q4 = a64(q.to_wxyz());
            // The difference in f64, of T's parameters and rate.
            let at = |k: f64| {
                let p: [f64; 4] = core::array::from_fn(|i| q4[i] + k * h * rate[i]);
                let square: f64 = p.iter().map(|x| x * x).sum();
                EulerParameters::<S, R>::from_wxyz_unchecked(p).to_transform().to_rows().map(|r| r.map(|x| x * square))
            };
            let (plus, minus) = (at(1.0), at(-1.0));
            let difference: [[f64; 3]; 3] =
                core::array::from_fn(|i| core::array::from_fn(|j| (plus[i][j] - minus[i][j]) / (2.0 * h)));
            let expected = r64(q.to_transform().derivative_from_turning(w).to_rows());
            let d = max_diff_rows(difference, expected);
            prop_assert!(d <= 16.0 * EPS * size, "{} ε|ω|", d / (EPS * size));
        }

        /// (4.14): q·q̇ = 0 for the rate (4.13) of either form, to 2 ε |ω|
        /// (measured: 0.55 ε).
        #[test]
        fn the_rate_keeps_the_constraint_4_14(q in params_t::<S, R>(), w in omega_t()) {
            let w_s: AngularVelocity<S, R, S, T> = q.to_transform() * w;
            let size = w.norm().f64();
            let body = q.constraint_rate(q.derivative_from_turning(w)).f64();
            let spatial = q.constraint_rate(q.derivative_from_reference(w_s)).f64();
            prop_assert!(body.abs() <= 2.0 * EPS * size, "{} ε|ω|", body / (EPS * size));
            prop_assert!(spatial.abs() <= 2.0 * EPS * size, "{} ε|ω|", spatial / (EPS * size));
        }

        /// slerp: the endpoints (t = 1 gives `other` up to sign, the shorter
        /// arc; to 4 ε, measured 2 ε), a constant rate about a fixed axis (the
        /// angle from `self` is t times the whole, to 8 ε rad; measured 4 ε),
        /// the shorter arc whatever the sign of `other`, and the same path as
        /// `Rotation::slerp` (to 16 ε rad; measured 6.4 ε).
        #[test]
        fn slerp_is_the_geodesic(p in params_t::<S, R>(), q in params_t::<S, R>(), t in 0.0..1.0_f64) {
            let start = p.slerp(q, T::of(0.0));
            prop_assert!(max_diff4(a64(start.to_wxyz()), a64(p.to_wxyz())) <= 4.0 * EPS);
            let end = p.slerp(q, T::of(1.0));
            let d_end = max_diff4_up_to_sign(a64(end.to_wxyz()), a64(q.to_wxyz()));
            prop_assert!(d_end <= 4.0 * EPS, "{} ε", d_end / EPS);
            prop_assert!(end.angle_to(q).f64() <= 8.0 * EPS);
            prop_assert!(T::of(0.0) <= p.angle_to(q) && p.angle_to(q) <= T::of(PI));
            let whole = p.angle_to(q).f64();
            let t = T::of(t);
            let m = p.slerp(q, t);
            let t = t.f64();
            // Constant rate, and m lies on the arc between them.
            let d1 = (p.angle_to(m).f64() - t * whole).abs();
            let d2 = (m.angle_to(q).f64() - (1.0 - t) * whole).abs();
            prop_assert!(d1 <= 8.0 * EPS, "{} ε", d1 / EPS);
            prop_assert!(d2 <= 8.0 * EPS, "{} ε", d2 / EPS);
            // The shorter arc whatever the sign of `other`.
            let minus = Params::from_wxyz_unchecked(q.to_wxyz().map(|c| -c));
            prop_assert!(p.slerp(minus, T::of(t)).angle_to(m).f64() <= 4.0 * EPS);
            // The same geodesic as the matrices', where it is unique.
            if whole < PI - 1e-6 {
                let r = p.to_rotation().slerp(q.to_rotation(), T::of(t));
                let d = m.to_rotation().angle_to(r).f64();
                prop_assert!(d <= 16.0 * EPS, "{} ε", d / EPS);
            }
        }

        /// angle_to is the angle of p* ⊗ q in [0, π], symmetric (to 8 ε;
        /// measured 3 ε), and the angle between the two matrices
        /// (`Rotation::angle_to`, to 16 ε; measured 7 ε); `angle` is the
        /// matrix's angle (to 8 ε relative above 1 rad; measured 3.3 ε).
        #[test]
        fn angle_to_is_the_rotation_angle_between(p in params_t::<S, R>(), q in params_t::<S, R>()) {
            prop_assert!(T::of(0.0) <= p.angle_to(q) && p.angle_to(q) <= T::of(PI));
            let a = p.angle_to(q).f64();
            prop_assert!((a - q.angle_to(p).f64()).abs() <= 8.0 * EPS);
            let m = p.to_rotation().angle_to(q.to_rotation()).f64();
            prop_assert!((a - m).abs() <= 16.0 * EPS, "{} ε", (a - m).abs() / EPS);
            prop_assert!(p.angle_to(p).f64() <= 2.0 * EPS);
            let angle = p.angle().f64();
            prop_assert!((angle - p.to_rotation().angle().f64()).abs() <= 8.0 * EPS * angle.max(1.0));
        }

        /// Whatever `try_from_wxyz` accepts (up to 128 ε from unit, here scaled
        /// by 1 + kε for k up to ±60), its E^s_r passes `try_from_rows`, and the
        /// sign is kept.
        #[test]
        fn accepted_parameters_give_a_rotation(q in params_t::<S, R>(), k in -60.0..60.0f64) {
            let scaled = q.to_wxyz().map(|x| x * T::of(1.0 + k * EPS));
            let p = Params::try_from_wxyz(scaled).unwrap();
            prop_assert!(Transform::<S, R, T>::try_from_rows(p.to_transform().to_rows()).is_ok());
            // 4 ε from unit kept as given is about 16 ε in E, plus rounding.
            prop_assert!(p.to_transform().orthonormality_error().f64() <= 24.0 * EPS);
            prop_assert!(p.to_wxyz().iter().zip(&scaled).all(|(a, b)| *a * *b >= T::of(0.0)));
        }

        /// The scalar-last order `[x, y, z, w]` round trips exactly.
        #[test]
        fn xyzw_round_trips(q in params_t::<S, R>()) {
            let [q0, q1, q2, q3] = q.to_wxyz();
            prop_assert_eq!(q.to_xyzw(), [q1, q2, q3, q0]);
            prop_assert_eq!(Params::try_from_xyzw(q.to_xyzw()).unwrap(), q);
            prop_assert_eq!(Params::try_from_wxyz(q.to_wxyz()).unwrap(), q);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// (4.12) and (4.13), the rate of (4.2) in the element form the paper's
    /// text lacks and in the matrix form, against a finite difference of
    /// a known motion: a product of
    /// two rotations about fixed axes, q_sr(t) = q_sq(θ₁(t)) ⊗ q_qr(θ₂(t)),
    /// whose angular velocity is ω_rs = ω_rq + ω_qs, with ω̄_qs = θ̇₁ ā and
    /// ω̄_rq = θ̇₂ b̄ (the axes are fixed in both bases of each factor). The
    /// fourth-order central difference with h = 10⁻³ has a truncation error
    /// of h⁴|q⁽⁵⁾|/30 ≲ h⁴(|ω|/2)⁵/30 ≈ 10⁻¹⁰ for |ω| up to 10 rad/s here,
    /// and a rounding error of about 1.5 ε / h ≈ 3·10⁻¹³: the tolerance is
    /// 10⁻⁹ (measured over 10⁵ cases: 6.6·10⁻¹¹).
    #[test]
    fn rate_matches_a_finite_difference_of_a_known_motion(
        a in axis::<S>(),
        b in axis::<S>(),
        c in prop::array::uniform4(-2.0..2.0_f64),
        t in -2.0..2.0_f64,
    ) {
        let b = b.retag::<Q>();
        let theta = |t: f64| (c[0] * t + 0.5 * c[1] * t * t, c[2] * t + (c[3] * t).sin());
        let theta_rate = |t: f64| (c[0] + c[1] * t, c[2] + c[3] * (c[3] * t).cos());
        let motion = |t: f64| {
            let (t1, t2) = theta(t);
            let q_sq = EulerParameters::<S, Q>::try_from_axis_angle(a, t1).unwrap();
            let q_qr = EulerParameters::<Q, R>::try_from_axis_angle(b, t2).unwrap();
            (q_sq, q_qr, q_sq * q_qr)
        };
        let (q_sq, q_qr, q) = motion(t);
        // Align each sample's sign with q(t): the canonical sign may flip.
        let sample = |t: f64| {
            let p = motion(t).2.to_wxyz();
            let dot: f64 = (0..4).map(|i| p[i] * q.to_wxyz()[i]).sum();
            p.map(|x| if dot < 0.0 { -x } else { x })
        };
        let h = 1e-3;
        let (p2, p1, m1, m2) = (sample(t + 2.0 * h), sample(t + h), sample(t - h), sample(t - 2.0 * h));
        let difference: [f64; 4] =
            core::array::from_fn(|i| (m2[i] - 8.0 * m1[i] + 8.0 * p1[i] - p2[i]) / (12.0 * h));

        let (r1, r2) = theta_rate(t);
        let unit_a = a.try_normalize().unwrap() * r1;
        let unit_b = b.try_normalize().unwrap() * r2;
        let w_qs_q = AngularVelocity::<Q, Q, S>::from_array(unit_a.to_array());
        let w_rq_r = AngularVelocity::<R, R, Q>::from_array(unit_b.to_array());
        let w_rq_q = AngularVelocity::<Q, R, Q>::from_array(unit_b.to_array());
        let w_qs_s = AngularVelocity::<S, Q, S>::from_array(unit_a.to_array());
        let body: AngularVelocity<R, R, S> = w_rq_r + q_qr.to_transform().transpose() * w_qs_q;
        let spatial: AngularVelocity<S, R, S> = q_sq.to_transform() * w_rq_q + w_qs_s;
        for rate in [q.derivative_from_turning(body), q.derivative_from_reference(spatial)] {
            let d = max_diff4(rate.to_wxyz(), difference);
            prop_assert!(d <= 1e-9, "{:e}", d);
        }
    }
}

/// slerp turns at a constant rate on arcs of every length, to 4 ε relative
/// (measured: 2.8 ε), including those about 2.8·10⁻³ rad long, where an
/// earlier version switched to normalised linear interpolation and was off
/// the geodesic by up to 9·10⁻¹¹ rad.
#[test]
fn slerp_has_a_constant_rate_on_short_arcs() {
    let mut worst: f64 = 0.0;
    let p = Params::identity();
    let arcs = (0..=600)
        .map(|k| 1e-3 * 1.005f64.powi(k))
        .chain((1..=300).map(|k| 10f64.powi(-k)));
    for arc in arcs {
        let q = Params::try_from_axis_angle(Column::new(1.0, -2.0, 0.5), arc).unwrap();
        let whole = p.angle_to(q);
        for i in 1..10 {
            let t = f64::from(i) / 10.0;
            let m = p.slerp(q, t);
            worst = worst.max((p.angle_to(m) - t * whole).abs() / (EPS * whole));
        }
    }
    eprintln!("slerp: worst constant-rate error on short arcs {worst:.2} ε relative");
    assert!(worst <= 4.0, "{worst} ε");
}

#[test]
fn exact_cases_at_0_half_pi_and_pi() {
    let e3 = Column::<S>::e3();
    // ϑ = 0: exactly the identity.
    let zero = Params::try_from_axis_angle(e3, 0.0).unwrap();
    assert_eq!(zero, Params::identity());
    assert_eq!(zero.to_wxyz(), [1.0, 0.0, 0.0, 0.0]);
    assert_eq!(
        zero.to_transform().to_rows(),
        Transform::<S, R>::identity().to_rows()
    );
    assert_eq!(
        Params::from_transform(Transform::identity()),
        Params::identity()
    );
    assert_eq!(zero.angle(), 0.0);

    // ϑ = π/2 about ē_3: q = (√½, 0, 0, √½), E = [[0, −1, 0], [1, 0, 0], [0, 0, 1]].
    let quarter = Params::try_from_axis_angle(e3, FRAC_PI_2).unwrap();
    assert!(max_diff4(quarter.to_wxyz(), [FRAC_1_SQRT_2, 0.0, 0.0, FRAC_1_SQRT_2]) <= EPS);
    let e = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    assert!(max_diff_rows(quarter.to_transform().to_rows(), e) <= 2.0 * EPS);
    let from_matrix = Params::from_transform(Transform::from_rows_unchecked(e));
    // 2/√8 rounds to one ulp below √½; the zeros are exact.
    let [q0, q1, q2, q3] = from_matrix.to_wxyz();
    assert!(max_diff4([q0, q1, q2, q3], [FRAC_1_SQRT_2, 0.0, 0.0, FRAC_1_SQRT_2]) <= EPS);
    assert_eq!([q1, q2], [0.0, 0.0]);
    let x = quarter.rotate(Column::<R>::e1());
    assert!((x - Column::e2()).norm() <= 2.0 * EPS);
    assert!((quarter.angle() - FRAC_PI_2).abs() <= 2.0 * EPS);
    assert!((Params::identity().angle_to(quarter) - FRAC_PI_2).abs() <= 2.0 * EPS);

    // ϑ = π about ē_3: E = diag(−1, −1, 1); the matrix gives q = (0, 0, 0, 1).
    let half = Params::try_from_axis_angle(e3, PI).unwrap();
    assert!(max_diff4(half.to_wxyz(), [0.0, 0.0, 0.0, 1.0]) <= EPS);
    let e = [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]];
    assert!(max_diff_rows(half.to_transform().to_rows(), e) <= 2.0 * EPS);
    let from_matrix = Params::from_transform(Transform::from_rows_unchecked(e));
    assert_eq!(from_matrix.to_wxyz(), [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(from_matrix.angle(), PI);
    assert_eq!(Params::identity().angle_to(from_matrix), PI);
    // A half turn about −ē_3 is the same matrix, and the same canonical q.
    let e_minus = Transform::from_rows_unchecked(exact_half_turn([0.0, 0.0, -1.0]));
    assert_eq!(Params::from_transform(e_minus), from_matrix);
    // The rate at a half turn: q̇0 = −½ ω̲·q̄ is the whole turning rate.
    let w = AngularVelocity::<R, R, S>::new(0.0, 0.0, 2.0);
    let rate = from_matrix.derivative_from_turning(w).to_wxyz();
    assert_eq!(rate, [-1.0, 0.0, 0.0, 0.0]);
    assert_eq!(
        from_matrix.constraint_rate(from_matrix.derivative_from_turning(w)),
        0.0
    );
}

/// (4.8), (4.9), (4.10), (4.11): the parameters from the matrix, the
/// squares (4.8) and products (4.9) of its elements, the largest |2q_i|
/// (4.10) and its column (4.11). Each of the four columns is taken where the two
/// comparisons of the diagonal send it (E33 ≤ 0 and E11 ≥ E22: q1;
/// E33 ≤ 0 and E11 < E22: q2; E33 > 0 and E11 + E22 ≥ 0: q0; E33 > 0 and
/// E11 + E22 < 0: q3), on both sides of each boundary, and gives the exact
/// parameters within 2 ε, in the canonical sign, with unit norm within 2 ε
/// even from a drifted matrix.
#[test]
fn from_transform_takes_each_of_the_four_columns() {
    let column_of = |m: [[f64; 3]; 3]| match (m[2][2] <= 0.0, m[0][0] >= m[1][1]) {
        (true, true) => 1,
        (true, false) => 2,
        (false, _) if m[0][0] + m[1][1] >= 0.0 => 0,
        (false, _) => 3,
    };
    let unit = |q: [f64; 4]| q.map(|x| x / norm4(q));
    // q0 < 0 in the columns of q1, q2, q3, so the sign is turned there.
    let cases: [([f64; 4], usize); 6] = [
        (unit([0.9, 0.3, -0.3, 0.1]), 0),
        (unit([-0.1, 0.9, 0.3, -0.2]), 1),
        (unit([-0.1, 0.3, 0.9, 0.2]), 2),
        (unit([-0.1, -0.2, 0.3, 0.9]), 3),
        // q1 the largest, yet the column of q0 (4q0² ≥ 1 suffices).
        (unit([0.55, 0.69, 0.0, 0.47]), 0),
        (unit([0.0, 0.3, -0.4, 0.2]), 2),
    ];
    for (q, column) in cases {
        let m = matrix_by_4_3(Params::from_wxyz_unchecked(q));
        assert_eq!(column_of(m), column, "{q:?}");
        let expected = Params::from_wxyz_unchecked(q).canonical().to_wxyz();
        let got = Params::from_transform(Transform::from_rows_unchecked(m)).to_wxyz();
        assert!(is_canonical(got), "{q:?}: {got:?}");
        assert!(max_diff4(got, expected) <= 2.0 * EPS, "{q:?}: {got:?}");
        // Drifted by 10⁻⁶ (every element scaled): still unit.
        let drifted = m.map(|r| r.map(|x| x * (1.0 + 1e-6)));
        let q_drifted = Params::from_transform(Transform::from_rows_unchecked(drifted)).to_wxyz();
        assert!((norm4(q_drifted) - 1.0).abs() <= 2.0 * EPS, "{q:?}");
        assert!(max_diff4(q_drifted, expected) <= 1e-6, "{q:?}");
    }
    // The boundaries, exactly: a quarter turn about ē_1 has E33 = 0 (the
    // column of q1), about ē_3 E11 + E22 = 0 (the column of q0).
    let h = FRAC_1_SQRT_2;
    let about_e1 = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];
    let about_e3 = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    for (m, column, expected) in [
        (about_e1, 1, [h, h, 0.0, 0.0]),
        (about_e3, 0, [h, 0.0, 0.0, h]),
    ] {
        assert_eq!(column_of(m), column);
        let got = Params::from_transform(Transform::from_rows_unchecked(m)).to_wxyz();
        assert!(max_diff4(got, expected) <= EPS, "{got:?}");
    }
    // Half turns about the base vectors: q0 = 0 in the columns of q1, q2, q3.
    for (i, column) in [(0, 1), (1, 2), (2, 3)] {
        let mut direction = [0.0; 3];
        direction[i] = 1.0;
        let m = exact_half_turn(direction);
        assert_eq!(column_of(m), column);
        let mut expected = [0.0; 4];
        expected[i + 1] = 1.0;
        let got = Params::from_transform(Transform::from_rows_unchecked(m)).to_wxyz();
        assert_eq!(got, expected);
    }
}

#[test]
fn half_turns_about_mixed_sign_axes_are_canonical() {
    for direction in reference::MIXED_SIGN_DIRECTIONS {
        for sign in [1.0, -1.0] {
            let m = exact_half_turn(direction.map(|x| sign * x));
            let q = Params::from_transform(Transform::from_rows_unchecked(m)).to_wxyz();
            assert_eq!(q[0], 0.0, "{direction:?}");
            assert!(is_canonical(q), "{direction:?}: {q:?}");
            // The axis ±ā, with the sign fixed by its first non-zero component.
            let a = reference::unit_axis(direction);
            let leading = a.iter().find(|x| x.to_f64() != 0.0).unwrap().to_f64();
            let expected: Vec<Dd> = a
                .iter()
                .map(|&x| if leading < 0.0 { -x } else { x })
                .collect();
            let d = reference::max_abs_diff_vec(
                &[q[1], q[2], q[3]],
                &[expected[0], expected[1], expected[2]],
            );
            assert!(d <= 3.0 * EPS, "{direction:?}: {} ε", d / EPS);
        }
    }
    // The documented examples of the rule.
    let canonical = |q: [f64; 4]| Params::from_wxyz_unchecked(q).canonical().to_wxyz();
    assert_eq!(canonical([0.0, -0.6, 0.8, 0.0]), [0.0, 0.6, -0.8, 0.0]);
    assert_eq!(canonical([0.0, 0.0, -1.0, 0.0]), [0.0, 0.0, 1.0, 0.0]);
    assert_eq!(canonical([-0.0, 0.0, 0.0, -1.0]), [0.0, -0.0, -0.0, 1.0]);
    assert_eq!(canonical([-0.5, 0.5, -0.5, 0.5]), [0.5, -0.5, 0.5, -0.5]);
    assert_eq!(canonical([0.5, -0.5, -0.5, -0.5]), [0.5, -0.5, -0.5, -0.5]);
    // Products and try_from_wxyz keep the sign they are given.
    let minus = Params::try_from_wxyz([-1.0, 0.0, 0.0, 0.0]).unwrap();
    assert_eq!(minus.to_wxyz(), [-1.0, 0.0, 0.0, 0.0]);
    assert_eq!((minus * Params::identity().conjugate()).to_wxyz()[0], -1.0);
}

#[test]
fn try_from_wxyz_checks_finite_and_unit() {
    for index in 0..4 {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut q = [0.5; 4];
            q[index] = bad;
            assert_eq!(
                Params::try_from_wxyz(q),
                Err(EulerParametersError::NotFinite { index })
            );
            assert_eq!(
                Params::try_from_xyzw(q),
                Err(EulerParametersError::NotFinite { index }),
                "xyzw"
            );
            assert_eq!(
                Params::try_normalize_wxyz(q),
                Err(EulerParametersError::NotFinite { index })
            );
        }
    }
    // The first offending component, in the order given.
    let q = [1.0, f64::NAN, 0.0, f64::INFINITY];
    assert_eq!(
        Params::try_from_wxyz(q),
        Err(EulerParametersError::NotFinite { index: 1 })
    );
    assert_eq!(
        Params::try_from_xyzw(q),
        Err(EulerParametersError::NotFinite { index: 1 })
    );

    let tolerance = f64::from(hassenpflug::TOLERANCE_IN_EPSILON) * EPS;
    assert_eq!(Params::tolerance(), tolerance);
    assert_eq!(
        Params::try_from_wxyz([1.0, 1.0, 0.0, 0.0]),
        Err(EulerParametersError::NotUnit {
            deviation: 1.0,
            tolerance
        })
    );
    match Params::try_from_xyzw([0.0, 0.0, 0.0, 0.5]) {
        Err(EulerParametersError::NotUnit { deviation, .. }) => assert_eq!(deviation, -0.75),
        other => panic!("{other:?}"),
    }
    // Within the tolerance (128 ε on q0² + q̲·q̄ − 1) is accepted; within
    // 4 ε kept bit for bit, farther divided by the norm, sign kept, so
    // that E(q) passes Transform's check.
    let near = 1.0 + EPS; // q0² − 1 = 2 ε
    assert_eq!(
        Params::try_from_wxyz([near, 0.0, 0.0, 0.0])
            .unwrap()
            .to_wxyz(),
        [near, 0.0, 0.0, 0.0]
    );
    let inside = 1.0 + 50.0 * EPS; // q0² − 1 ≈ 100 ε
    assert_eq!(
        Params::try_from_wxyz([inside, 0.0, 0.0, 0.0])
            .unwrap()
            .to_wxyz(),
        [1.0, 0.0, 0.0, 0.0]
    );
    assert_eq!(
        Params::try_from_wxyz([-inside, 0.0, 0.0, 0.0])
            .unwrap()
            .to_wxyz(),
        [-1.0, 0.0, 0.0, 0.0]
    );
    let h = FRAC_1_SQRT_2 * (1.0 - 60.0 * EPS); // 2h² − 1 ≈ −120 ε
    let q = Params::try_from_wxyz([h, 0.0, -h, 0.0]).unwrap();
    assert!((q.to_wxyz().iter().map(|x| x * x).sum::<f64>() - 1.0).abs() <= 2.0 * EPS);
    // The review's case: a half turn 127 ε from unit, whose E(q) was 504 ε
    // from orthonormal when kept as given.
    for q in [
        [0.0, (1.0 + 127.0 * EPS).sqrt(), 0.0, 0.0],
        [0.0, 0.6, (0.64 - 120.0 * EPS).sqrt(), 0.0],
    ] {
        let p = Params::try_from_wxyz(q).unwrap();
        let e = p.to_transform();
        assert!(
            e.orthonormality_error() <= 8.0 * EPS,
            "{} ε",
            e.orthonormality_error() / EPS
        );
        assert!(Transform::<S, R>::try_from_rows(e.to_rows()).is_ok());
        let [x, y, z, w] = p.to_xyzw();
        assert_eq!(Params::try_from_xyzw([x, y, z, w]).unwrap(), p);
    }
    let outside = 1.0 + 70.0 * EPS; // ≈ 140 ε
    assert!(matches!(
        Params::try_from_wxyz([outside, 0.0, 0.0, 0.0]),
        Err(EulerParametersError::NotUnit { .. })
    ));
    assert!(Params::try_from_wxyz([0.0, 0.0, 0.0, 0.0]).is_err());
    let message = Params::try_from_wxyz([1.0, 1.0, 0.0, 0.0])
        .unwrap_err()
        .to_string();
    assert!(message.contains("(4.6)"), "{message}");
}

#[test]
fn normalize_repairs_any_non_zero_length() {
    assert_eq!(
        Params::try_normalize_wxyz([0.0; 4]),
        Err(EulerParametersError::Zero)
    );
    assert_eq!(
        Params::try_normalize_wxyz([0.0, -0.0, 0.0, -0.0]),
        Err(EulerParametersError::Zero)
    );
    assert_eq!(
        Params::try_normalize_wxyz([2.0, 0.0, 0.0, 0.0])
            .unwrap()
            .to_wxyz(),
        [1.0, 0.0, 0.0, 0.0]
    );
    assert_eq!(
        Params::try_normalize_wxyz([-2.0, 0.0, 0.0, 0.0])
            .unwrap()
            .to_wxyz(),
        [-1.0, 0.0, 0.0, 0.0]
    );
    for scale in [1e-310, 1e-300, 1.0, 1e300, 1e307] {
        let q = Params::try_normalize_wxyz([3.0, 0.0, -4.0, 0.0].map(|x| x * scale)).unwrap();
        assert!(
            max_diff4(q.to_wxyz(), [0.6, 0.0, -0.8, 0.0]) <= EPS,
            "{scale:e}: {q:?}"
        );
        let q = Params::try_normalize_wxyz([scale; 4]).unwrap();
        assert_eq!(q.to_wxyz(), [0.5; 4], "{scale:e}");
    }
    let e = Params::try_normalize_wxyz([0.0; 4]).unwrap_err();
    assert!(!e.to_string().is_empty());
}

/// from_rotation_vector at zero, tiny (subnormal included: q̄ = ū/2
/// correctly rounded), exactly π, beyond π, huge and non-finite vectors.
#[test]
fn from_rotation_vector_exact_cases() {
    let q = |u: [f64; 3]| Params::try_exp(Column::from_array(u)).map(|q| q.to_wxyz());
    assert_eq!(q([0.0; 3]), Ok([1.0, 0.0, 0.0, 0.0]));
    assert_eq!(q([0.0, 0.0, 1e-300]), Ok([1.0, 0.0, 0.0, 5e-301]));
    assert_eq!(q([3e-320, -4e-320, 0.0]), Ok([1.0, 1.5e-320, -2e-320, 0.0]));
    assert_eq!(q([0.0, 2e-9, 0.0]), Ok([1.0, 0.0, 1e-9, 0.0]));
    // ϑ = π: q0 = cos(π/2) rounded (6.1e-17), q̄ = ē_2.
    let half_turn = q([0.0, PI, 0.0]).unwrap();
    assert!(half_turn[0] > 0.0 && half_turn[0] < EPS);
    assert_eq!(half_turn[1..], [0.0, 1.0, 0.0]);
    // ϑ = 3π/2 about ē_1 is −π/2 about it: canonical (q0 ≥ 0), q1 < 0.
    let three_quarters = q([1.5 * PI, 0.0, 0.0]).unwrap();
    let expected = [FRAC_1_SQRT_2, -FRAC_1_SQRT_2, 0.0, 0.0];
    assert!(
        max_diff4(three_quarters, expected) <= EPS,
        "{three_quarters:?}"
    );
    // A length beyond the square root of the range: rescaled, still unit.
    let huge = q([3e200, 4e200, 0.0]).unwrap();
    assert!((norm4(huge) - 1.0).abs() <= 2.0 * EPS, "{huge:?}");
    for bad in [
        [f64::NAN, 0.0, 0.0],
        [0.0, f64::INFINITY, 0.0],
        [0.0, 0.0, f64::NEG_INFINITY],
        [f64::MAX, f64::MAX, f64::MAX],
    ] {
        assert_eq!(
            q(bad),
            Err(AxisAngleError::NonFiniteRotationVector),
            "{bad:?}"
        );
    }
    let message = AxisAngleError::NonFiniteRotationVector.to_string();
    assert!(message.contains("rotation vector"), "{message}");
}

/// The rate type's plain accessors.
#[test]
fn rate_components() {
    let w = AngularVelocity::<R, R, S>::new(1.0, 0.0, 0.0);
    let rate = Params::identity().derivative_from_turning(w);
    assert_eq!(rate.to_wxyz(), [0.0, 0.5, 0.0, 0.0]);
    assert_eq!(rate.to_xyzw(), [0.5, 0.0, 0.0, 0.0]);
}

mod accuracy {
    //! `from_transform` of the correctly rounded matrix of the exact rotation
    //! has every component within 3 ε of the exact parameters (up to the
    //! sign (4.7)); `to_transform` of the correctly rounded exact parameters
    //! has every element within 4 ε of the exact matrix. Over 10⁵ mixed
    //! cases (random, π − 10⁻ᵏ, π ± ulps, exactly π, 10⁻ᵏ for k up to 300,
    //! zero), every special angle, and 3000 more within 10⁻⁸ of π.

    use super::common::reference::{self, AngleClass, AxisClass, Case};
    use super::common::worst::Worst;
    use super::common::SplitMix64;
    use super::*;

    const CASES: usize = 100_000;

    fn all_cases() -> Vec<Case> {
        let mut cases = reference::labelled_cases(CASES, 0x4e75_2024);
        cases.extend(reference::special_cases(0x4e75_0002));
        // π − δ for δ log-uniform in [10⁻¹⁷, 10⁻⁸] (those below half an ulp
        // of π round to π), about each kind of axis.
        let mut rng = SplitMix64::new(0x4e75_0003);
        for i in 0..3_000 {
            let exponent = rng.uniform(8.0, 17.0);
            let axis_class = [
                AxisClass::Random,
                AxisClass::MixedSign,
                AxisClass::Coordinate,
            ][i % 3];
            let axis = match axis_class {
                AxisClass::Random => reference::random_axis(&mut rng),
                AxisClass::MixedSign => {
                    reference::normalize_f64(*rng.pick(&reference::MIXED_SIGN_DIRECTIONS))
                }
                AxisClass::Coordinate => *rng.pick(&reference::COORDINATE_AXES),
            };
            cases.push(Case {
                axis,
                angle: PI - 10f64.powf(-exponent),
                axis_class,
                angle_class: AngleClass::NearPi(exponent as u32),
            });
        }
        cases
    }

    #[test]
    fn accuracy_from_transform_within_3_eps_and_to_transform_within_4_eps() {
        let (mut from, mut to, mut axis_angle, mut rotation_vector) = (
            Worst::default(),
            Worst::default(),
            Worst::default(),
            Worst::default(),
        );
        let (mut near_pi, mut tiny) = (0, 0);
        for case in all_cases() {
            let exact = reference::quaternion(case.axis, case.angle);
            let minus = exact.map(|x| -x);

            let rows = reference::mat_to_f64(&reference::rodrigues(case.axis, case.angle));
            let q = Params::from_transform(Transform::from_rows_unchecked(rows)).to_wxyz();
            let error = reference::max_abs_diff_vec(&q, &exact)
                .min(reference::max_abs_diff_vec(&q, &minus));
            from.record(error / EPS, case);

            let rounded = reference::vec_to_f64(&exact);
            let e = Params::from_wxyz_unchecked(rounded)
                .to_transform()
                .to_rows();
            to.record(
                reference::max_abs_diff_mat(&e, &reference::quaternion_to_matrix(exact)) / EPS,
                case,
            );

            let q = Params::try_from_axis_angle(Column::from_array(case.axis), case.angle)
                .unwrap()
                .to_wxyz();
            let error = reference::max_abs_diff_vec(&q, &exact)
                .min(reference::max_abs_diff_vec(&q, &minus));
            axis_angle.record(error / EPS, case);

            // The rotation vector rounded to f64 moves the exact parameters
            // by at most ½ε ϑ/2 in each component; the bound allows for it.
            let u = Column::<S>::from_array(case.axis) * case.angle;
            let q = Params::try_exp(u).unwrap().to_wxyz();
            let error = reference::max_abs_diff_vec(&q, &exact)
                .min(reference::max_abs_diff_vec(&q, &minus));
            rotation_vector.record(error / EPS, case);

            match case.angle_class {
                AngleClass::NearPi(k) if k >= 8 => near_pi += 1,
                AngleClass::PiUlps(_) | AngleClass::Pi => near_pi += 1,
                AngleClass::Tiny(_) => tiny += 1,
                _ => {}
            }
        }
        eprintln!("accuracy: {near_pi} cases within 1e-8 of π, {tiny} of angle 10^-k");
        from.check("from_transform, max component error", 3.0, CASES);
        to.check("to_transform, max element error", 4.0, CASES);
        axis_angle.check("from_axis_angle, max component error", 2.0, CASES);
        rotation_vector.check("from_rotation_vector, max component error", 3.0, CASES);
        assert!(near_pi > CASES / 10 && tiny > CASES / 4);
    }
}

/// A NaN or infinite t has no point on the geodesic: NaN parameters, as
/// `Rotation::slerp` gives a NaN matrix, never one of the ends.
#[test]
fn slerp_with_a_nan_or_infinite_t_is_nan() {
    let a = Params::identity();
    let b = Params::try_from_axis_angle(Column::e3(), 1.0).unwrap();
    for t in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for (p, q) in [(a, b), (a, a), (b, a)] {
            let m = p.slerp(q, t);
            assert!(
                m.to_wxyz().iter().all(|x| x.is_nan()),
                "{t}: {:?}",
                m.to_wxyz()
            );
            assert!(!m.is_finite());
            let r = p.to_rotation().slerp(q.to_rotation(), t);
            assert!(
                r.to_rows().iter().flatten().all(|x| x.is_nan()),
                "{t}: {:?}",
                r.to_rows()
            );
        }
    }
    assert_eq!(a.slerp(b, 0.0), a);
}
