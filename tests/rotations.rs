//! Section 2 of the paper: general rotations, (2.1)–(2.24).
//!
//! Tolerances are multiples of ε = `f64::EPSILON`. The accuracy tests at the
//! end compare with a double-double reference (`support/`, itself
//! checked against mpmath by `tests/reference_check.rs`); run
//! `cargo test --test rotations -- --nocapture accuracy` to see the figures.

use hassenpflug_test_support as common;

use core::f64::consts::{FRAC_PI_2, PI};

use approx::assert_abs_diff_eq;
use common::scalar::TestScalar;
use common::strategies::{angle, axis};
use hassenpflug::{AxisAngleError, Column, Rotation, Tensor, Transform};
use proptest::prelude::*;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

const EPS: f64 = f64::EPSILON;

/// The largest |element|, in `f64`.
fn largest<T: TestScalar>(t: Tensor<S, S, T>) -> f64 {
    t.to_rows()
        .iter()
        .flatten()
        .fold(0.0, |m: f64, x| m.max(x.f64().abs()))
}

fn max_diff<T: TestScalar>(a: Rotation<S, T>, b: Rotation<S, T>) -> f64 {
    largest(a.to_tensor() - b.to_tensor())
}

// The properties of rotations for f32 and f64, from one body.
common::for_f32_and_f64! {
    properties;

    const EPS: f64 = <T as TestScalar>::EPS;

    /// The shared strategies' axes, rounded to T.
    fn axis_t() -> impl Strategy<Value = Column<S, T>> {
        axis::<S>().prop_map(|a| Column::from_array(a.to_array().map(T::of)))
    }

    /// The shared strategies' angles, rounded to T.
    fn angle_t() -> impl Strategy<Value = T> {
        angle().prop_map(T::of)
    }

    /// A rotation from [`axis_t`] and [`angle_t`].
    fn rotation_t() -> impl Strategy<Value = Rotation<S, T>> {
        (axis_t(), angle_t()).prop_map(|(a, t)| Rotation::try_from_axis_angle(a, t).expect("valid input"))
    }

    /// The same numbers in f64 (exact).
    fn in_f64(x: Column<S, T>) -> Column<S> {
        Column::from_array(x.to_array().map(TestScalar::f64))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        /// Every constructed rotation is orthonormal with det +1 to a few ε.
        /// Elements within 4 ε of exact give |E·Eᵀ − I| up to about 12 ε (the
        /// worst of 10⁶ random cases near π measured 11.5 ε), so 16 ε.
        #[test]
        fn constructed_rotations_are_rotations(r in rotation_t(), v in prop::array::uniform3(-4.0..4.0_f64)) {
            for m in [r, Rotation::exp(Column::from_array(v.map(T::of)))] {
                prop_assert!(m.orthonormality_error().f64() <= 16.0 * EPS, "{}", m.orthonormality_error().f64() / EPS);
                prop_assert!((m.determinant().f64() - 1.0).abs() <= 16.0 * EPS);
                prop_assert!(Rotation::<S, T>::try_from_rows(m.to_rows()).is_ok());
            }
        }

        /// (2.2), (2.3) against (2.1): R̄·x̄ with R̄ = I + sin ϑ ã + (1 − cos ϑ) ã·ã
        /// is x̄ + sin ϑ (ā × x̄) + (1 − cos ϑ) ā × (ā × x̄), the vector form in
        /// f64 on the same inputs.
        #[test]
        fn rodrigues_matches_the_vector_form(a in axis_t(), t in -10.0..10.0_f64, x in prop::array::uniform3(-1.0..1.0_f64)) {
            let (x, t) = (Column::<S, T>::from_array(x.map(T::of)), T::of(t));
            let (x64, t64) = (in_f64(x), t.f64());
            let unit = in_f64(a).try_normalize().unwrap();
            let expected = x64 + unit.cross(x64) * t64.sin() + unit.cross(unit.cross(x64)) * (1.0 - t64.cos());
            let got = in_f64(Rotation::try_from_axis_angle(a, t).unwrap() * x);
            prop_assert!((got - expected).norm() <= 8.0 * EPS, "{}", (got - expected).norm() / EPS);
        }

        /// (2.4): the transpose is the rotation through −ϑ, and the inverse.
        #[test]
        fn transpose_is_the_opposite_angle(a in axis_t(), t in angle_t()) {
            let r = Rotation::try_from_axis_angle(a, t).unwrap();
            let back = Rotation::try_from_axis_angle(a, -t).unwrap();
            prop_assert!(max_diff(r.transpose(), back) <= 2.0 * EPS);
            prop_assert!(max_diff(r.transpose() * r, Rotation::identity()) <= 16.0 * EPS);
        }

        /// The axis is unchanged by the rotation: R̄ · ā = ā (2.12).
        #[test]
        fn the_axis_is_the_eigenvector_of_eigenvalue_one(r in rotation_t()) {
            let (a, _) = r.axis_angle();
            prop_assert!((r * a - a).norm().f64() <= 8.0 * EPS, "{}", (r * a - a).norm().f64() / EPS);
            prop_assert!((a.norm().f64() - 1.0).abs() <= 2.0 * EPS);
        }

        /// exp∘log is the identity on rotations.
        #[test]
        fn exp_of_log(r in rotation_t()) {
            let again = Rotation::exp(r.log());
            prop_assert!(max_diff(again, r) <= 8.0 * EPS, "{}", max_diff(again, r) / EPS);
        }

        /// log∘exp is the identity on rotation vectors of length below π.
        #[test]
        fn log_of_exp(a in axis_t(), t in 0.0..(PI - 1e-6)) {
            let v = a.try_normalize().unwrap() * T::of(t);
            let back = Rotation::exp(v).log();
            let (error, size) = ((back - v).norm().f64(), v.norm().f64());
            prop_assert!(error <= 8.0 * EPS * size, "{}", error / (EPS * size));
        }

        /// axis_angle inverts from_axis_angle, for angles in [0, π].
        #[test]
        fn axis_angle_inverts_from_axis_angle(a in axis_t(), t in 1e-300..PI) {
            let t = T::of(t);
            prop_assume!(t > T::of(0.0));
            let unit = a.try_normalize().unwrap();
            let (b, u) = Rotation::try_from_axis_angle(unit, t).unwrap().axis_angle();
            let (u, t) = (u.f64(), t.f64());
            prop_assert!((u - t).abs() <= 8.0 * EPS * t, "angle {t}: {}", (u - t).abs() / (EPS * t));
            // Near π the axis is defined by the matrix to within ε / (π − ϑ)
            // in sign only; its direction is accurate.
            prop_assert!(b.cross(unit).norm().f64() <= 8.0 * EPS, "{}", b.cross(unit).norm().f64() / EPS);
            if PI - t > 4096.0 * EPS {
                prop_assert!(b.dot(unit) > T::of(0.0));
            }
        }

        /// (2.13), (2.14), (2.15), (2.16): turning x̄ by R̄₁, then the result by
        /// R̄₂, is turning it by R̄ = R̄₂·R̄₁: composition is the product of the
        /// matrices, applied right to left, and associative. (2.17): the base
        /// r turned so has E^s_r = R̄₂·R̄₁.
        #[test]
        fn composition_is_the_matrix_product(r1 in rotation_t(), r2 in rotation_t(), r3 in rotation_t(), x in prop::array::uniform3(-1.0..1.0_f64)) {
            let x = Column::<S, T>::from_array(x.map(T::of));
            let product = r2.to_tensor() * r1.to_tensor();
            prop_assert_eq!((r2 * r1).to_rows(), product.to_rows());
            prop_assert!(((r2 * r1) * x - r2 * (r1 * x)).norm().f64() <= 4.0 * EPS);
            prop_assert!(max_diff((r3 * r2) * r1, r3 * (r2 * r1)) <= 8.0 * EPS);
            // (2.17): a vector fixed in r, with x̄^r the numbers of x̄^s, is
            // at R̄₂·(R̄₁·x̄^s) in s.
            let e_sr = Transform::<S, R, T>::from_rotation(r2 * r1);
            let x_r = Column::<R, T>::from_array(x.to_array());
            prop_assert!((in_f64((e_sr * x_r).retag::<S>()) - in_f64(r2 * (r1 * x))).norm() <= 4.0 * EPS);
            // (2.18): [R̄₂ · R̄₁]ᵀ = R̄₁ᵀ · R̄₂ᵀ, exactly: the same products.
            prop_assert_eq!((r2 * r1).transpose(), r1.transpose() * r2.transpose());
        }

        /// (2.19): about parallel axes, rotations add.
        #[test]
        fn rotations_about_parallel_axes_add(a in axis_t(), t1 in -3.0..3.0_f64, t2 in -3.0..3.0_f64) {
            let (t1, t2) = (T::of(t1), T::of(t2));
            let unit = a.try_normalize().unwrap();
            let product = Rotation::exp(unit * t2) * Rotation::exp(unit * t1);
            let sum = Rotation::exp(unit * (t1 + t2));
            // Three rotations of ≤ 4 ε each and one product of ≤ 3 ε: 16 ε.
            prop_assert!(max_diff(product, sum) <= 16.0 * EPS, "{}", max_diff(product, sum) / EPS);
            prop_assert!(max_diff(product, Rotation::exp(unit * t1) * Rotation::exp(unit * t2)) <= 16.0 * EPS);
        }

        /// (2.19): about axes that are not parallel, rotations neither commute
        /// nor add. For ϑ₁ā₁ and ϑ₂ā₂ the commutator's size is about
        /// ϑ₁ϑ₂ |ā₁ × ā₂|, so the test asks for a tenth of that.
        #[test]
        fn rotations_about_different_axes_neither_commute_nor_add(a1 in axis_t(), a2 in axis_t(), t1 in 0.1..1.0_f64, t2 in 0.1..1.0_f64) {
            let (t1, t2) = (T::of(t1), T::of(t2));
            let (u1, u2) = (a1.try_normalize().unwrap(), a2.try_normalize().unwrap());
            let sine = u1.cross(u2).norm().f64();
            prop_assume!(sine > 0.1);
            let (r1, r2) = (Rotation::exp(u1 * t1), Rotation::exp(u2 * t2));
            let expected = 0.1 * t1.f64() * t2.f64() * sine;
            prop_assert!((r2 * r1).angle_to(r1 * r2).f64() > expected);
            prop_assert!((r2 * r1).angle_to(Rotation::exp(u1 * t1 + u2 * t2)).f64() > 0.5 * expected * 0.1);
        }

        /// The angle between two rotations is a metric: symmetric, zero on the
        /// diagonal, and the triangle inequality holds.
        #[test]
        fn angle_to_is_a_metric(a in rotation_t(), b in rotation_t(), c in rotation_t()) {
            let angle = |x: Rotation<S, T>, y: Rotation<S, T>| x.angle_to(y).f64();
            prop_assert!(angle(a, a) <= 8.0 * EPS);
            prop_assert!((angle(a, b) - angle(b, a)).abs() <= 16.0 * EPS);
            prop_assert!(angle(a, c) <= angle(a, b) + angle(b, c) + 32.0 * EPS);
            prop_assert!(a.angle_to(b) <= T::of(PI));
        }

        /// slerp starts and ends at its ends, moves at a constant rate and stays
        /// on the rotation group.
        #[test]
        fn slerp_is_the_geodesic(a in rotation_t(), b in rotation_t(), t in 0.0..1.0_f64) {
            let t = T::of(t);
            let total = a.angle_to(b).f64();
            prop_assume!(total < PI - 1e-3);
            let m = a.slerp(b, t);
            let t = t.f64();
            prop_assert!(max_diff(a.slerp(b, T::of(0.0)), a) <= 8.0 * EPS);
            prop_assert!(max_diff(a.slerp(b, T::of(1.0)), b) <= 16.0 * EPS);
            prop_assert!((a.angle_to(m).f64() - t * total).abs() <= 32.0 * EPS);
            prop_assert!((m.angle_to(b).f64() - (1.0 - t) * total).abs() <= 32.0 * EPS);
            prop_assert!(m.orthonormality_error().f64() <= 16.0 * EPS, "{}", m.orthonormality_error().f64() / EPS);
        }

        /// (2.20): the first-order rotation differs from the exact one by
        /// ½Δϑ² in its largest element (the ã² term), to within Δϑ³.
        #[test]
        fn first_order_error_is_second_order(a in axis_t(), k in 2..6_i32) {
            let unit = a.try_normalize().unwrap();
            let dt = T::of(10f64.powi(-k));
            let error = largest(Rotation::exp(unit * dt).to_tensor() - Rotation::first_order(unit * dt));
            let second = largest((unit.tilde() * unit.tilde()) * (T::of(0.5) * dt * dt));
            let dt = dt.f64();
            prop_assert!((error - second).abs() <= dt * dt * dt + 4.0 * EPS, "{error} vs {second}");
        }
    }
}

#[test]
fn first_order_and_commutation_errors_fall_as_the_square() {
    // (2.20), (2.21) and (2.23): halving Δϑ quarters both errors; and
    // (2.22): ΔR̄₁·ΔR̄₂ is I + Δϑ₁ã₁ + Δϑ₂ã₂ but for Δϑ₁Δϑ₂ ã₁·ã₂.
    let (u1, u2) = (
        Column::<S>::new(1.0, 2.0, 2.0) / 3.0,
        Column::<S>::new(0.0, 0.6, -0.8),
    );
    let mut previous: Option<(f64, f64)> = None;
    for k in 0..8 {
        let dt = 1e-2 / 2f64.powi(k);
        let first = largest(Rotation::exp(u1 * dt).to_tensor() - Rotation::first_order(u1 * dt));
        let (d1, d2) = (
            Rotation::first_order(u1 * dt),
            Rotation::first_order(u2 * dt),
        );
        let commutation = largest(d1 * d2 - d2 * d1);
        let second = largest(u1.tilde() * u2.tilde()) * dt * dt;
        let neglected = largest(d1 * d2 - Rotation::first_order(u1 * dt + u2 * dt));
        assert!(
            (neglected - second).abs() <= 4.0 * EPS,
            "(2.22) {neglected:e} against {second:e}"
        );
        if let Some((p1, p2)) = previous {
            assert!(
                (p1 / first - 4.0).abs() < 0.01,
                "first-order ratio {}",
                p1 / first
            );
            assert!(
                (p2 / commutation - 4.0).abs() < 1e-6,
                "commutation ratio {}",
                p2 / commutation
            );
        }
        previous = Some((first, commutation));
    }
}

#[test]
fn infinitesimal_rotations_add_in_any_order() {
    // (2.24): the product of n first-order rotations is I + Σ Δϑᵢ ãᵢ to first order.
    let steps: Vec<Column<S>> = (0..10)
        .map(|i| Column::new(1e-6 * f64::from(i), -2e-6, 3e-6 / f64::from(i + 1)))
        .collect();
    let forward = steps
        .iter()
        .fold(Tensor::identity(), |p, d| p * Rotation::first_order(*d));
    let backward = steps
        .iter()
        .rev()
        .fold(Tensor::identity(), |p, d| p * Rotation::first_order(*d));
    let sum: Column<S> = steps.iter().copied().sum();
    let linear = Rotation::first_order(sum);
    // The neglected terms are products of two or more steps, each element
    // bounded by Σ_{i<j} |Δϑᵢ| |Δϑⱼ| (and smaller terms).
    let sizes: Vec<f64> = steps.iter().map(|d| d.norm()).collect();
    let pairs: f64 = (0..sizes.len())
        .flat_map(|i| (i + 1..sizes.len()).map(move |j| (i, j)))
        .map(|(i, j)| sizes[i] * sizes[j])
        .sum();
    assert!(
        largest(forward - linear) <= 1.01 * pairs,
        "{} > {pairs}",
        largest(forward - linear)
    );
    assert!(largest(backward - linear) <= 1.01 * pairs);
    // ... and they are really there: the products differ in second order.
    assert!(largest(forward - backward) > 0.0);
}

#[test]
fn exp_series_converges_to_the_closed_form() {
    // (2.7) truncated after n terms errs by about ϑⁿ/n!; the closed form
    // is e^{ϑã} (2.8), and e^{−ϑã} is its transpose.
    let v = Column::<S>::new(0.9, -1.2, 2.0);
    let theta = v.norm();
    let closed = Rotation::exp(v).to_tensor();
    let mut factorial = 1.0;
    for n in 1..=30_u32 {
        factorial *= f64::from(n);
        let error = largest(closed - Rotation::exp_series(v, n));
        let bound = theta.powi(n as i32) / factorial * 2.0 + 8.0 * EPS;
        assert!(error <= bound, "{n} terms: {error:e} > {bound:e}");
    }
    assert!(largest(closed - Rotation::exp_series(v, 40)) <= 8.0 * EPS);
    assert!(max_diff(Rotation::exp(-v), Rotation::exp(v).transpose()) <= 4.0 * EPS);
}

#[test]
fn exact_cases_at_zero_quarter_and_half_turns() {
    let identity = Rotation::<S>::try_from_axis_angle(Column::new(0.0, 0.0, 5.0), 0.0).unwrap();
    assert_eq!(identity, Rotation::identity());
    assert_eq!(Rotation::<S>::exp(Column::zero()), Rotation::identity());
    assert_eq!(Rotation::<S>::identity().axis_angle(), (Column::e1(), 0.0));
    assert_eq!(Rotation::<S>::identity().log(), Column::zero());

    let quarter = Rotation::<S>::try_from_axis_angle(Column::e3(), FRAC_PI_2).unwrap();
    let expected = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    assert_abs_diff_eq!(
        quarter,
        Rotation::try_from_rows(expected).unwrap(),
        epsilon = EPS
    );
    assert_abs_diff_eq!(quarter, Rotation::about_e3(FRAC_PI_2), epsilon = EPS);
    let (a, t) = quarter.axis_angle();
    assert_abs_diff_eq!(a, Column::e3(), epsilon = EPS);
    assert!((t - FRAC_PI_2).abs() <= EPS);

    // Half turns: R̄ = 2āā̲ − I, exactly, about each coordinate axis.
    for (i, e) in [Column::<S>::e1(), Column::e2(), Column::e3()]
        .into_iter()
        .enumerate()
    {
        let half = Rotation::try_from_axis_angle(e, PI).unwrap();
        let exact = (e * e.transpose()) * 2.0 - Tensor::identity();
        assert!(largest(half.to_tensor() - exact) <= EPS, "axis {i}");
        let (a, t) = half.axis_angle();
        assert_eq!(t, PI);
        assert_eq!(a.cross(e), Column::zero());
    }
}

#[test]
fn half_turn_about_mixed_sign_axes() {
    // The case pytransform3d got wrong: a half turn about (1, −1, 0)/√2, whose
    // axis must come back up to sign, not as (1, 1, 0)/√2.
    for raw in [
        [1.0, -1.0, 0.0],
        [1.0, 0.0, -1.0],
        [0.0, 1.0, -1.0],
        [1.0, -1.0, 1.0],
        [-1.0, 2.0, -3.0],
        [1.0, -1e-8, 0.0],
    ] {
        let axis = Column::<S>::from_array(raw).try_normalize().unwrap();
        let r = Rotation::try_from_axis_angle(axis, PI).unwrap();
        let (a, t) = r.axis_angle();
        assert_eq!(t, PI, "{raw:?}");
        assert!(a.cross(axis).norm() <= 4.0 * EPS, "{raw:?}: {a:?}");
        let log = r.log();
        assert!((log.norm() - PI).abs() <= 4.0 * EPS);
        assert!(max_diff(Rotation::exp(log), r) <= 8.0 * EPS);
    }
}

#[test]
fn tiny_angles_lose_nothing() {
    // sin ϑ rounds to ϑ for ϑ < 2⁻²⁶ ≈ 1.5 × 10⁻⁸.
    for k in [9, 16, 100, 200, 300, 307] {
        let t = 10f64.powi(-k);
        let v = Column::<S>::new(0.0, t, 0.0);
        let r = Rotation::exp(v);
        assert_eq!(r.to_rows()[0][2], t, "10^-{k}");
        assert_eq!(r.to_rows()[2][0], -t, "10^-{k}");
        let back = r.log();
        assert!((back - v).norm() <= EPS * t, "10^-{k}: {back:?}");
    }
}

#[test]
fn bad_input_is_an_error() {
    let e1 = Column::<S>::e1();
    assert_eq!(
        Rotation::try_from_axis_angle(Column::<S>::zero(), 1.0),
        Err(AxisAngleError::ZeroAxis)
    );
    assert_eq!(
        Rotation::try_from_axis_angle(Column::<S>::new(f64::NAN, 0.0, 1.0), 1.0),
        Err(AxisAngleError::NonFiniteAxis)
    );
    assert_eq!(
        Rotation::try_from_axis_angle(Column::<S>::new(f64::INFINITY, 0.0, 1.0), 1.0),
        Err(AxisAngleError::NonFiniteAxis)
    );
    assert_eq!(
        Rotation::try_from_axis_angle(e1, f64::NAN),
        Err(AxisAngleError::NonFiniteAngle)
    );
    assert_eq!(
        Rotation::try_from_axis_angle(e1, f64::NEG_INFINITY),
        Err(AxisAngleError::NonFiniteAngle)
    );
    // The angle is checked on the result (a NaN element): every axis
    // direction, both diagonal forms, and a bad angle before a bad axis.
    for axis in [
        Column::<S>::e2(),
        Column::new(0.0, 0.0, -3.0),
        Column::new(1.0, 1.0, 1.0),
        Column::new(1e-300, 0.0, 0.0),
    ] {
        for angle in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(
                Rotation::try_from_axis_angle(axis, angle),
                Err(AxisAngleError::NonFiniteAngle),
                "{axis:?} {angle}"
            );
        }
    }
    assert_eq!(
        Rotation::try_from_axis_angle(Column::<S>::zero(), f64::NAN),
        Err(AxisAngleError::NonFiniteAngle)
    );
    assert_eq!(
        Rotation::try_from_axis_angle(Column::<S>::new(f64::NAN, 0.0, 0.0), f64::INFINITY),
        Err(AxisAngleError::NonFiniteAngle)
    );
    assert!(Rotation::try_from_axis_angle(e1, f64::MAX).is_ok());
    assert_eq!(
        Rotation::try_exp(Column::<S>::new(0.0, f64::NAN, 0.0)),
        Err(AxisAngleError::NonFiniteRotationVector)
    );
    assert!(Rotation::exp(Column::<S>::new(0.0, f64::NAN, 0.0)).to_rows()[0][0].is_nan());
    assert!(Rotation::try_exp(Column::<S>::new(0.0, 1.0, 0.0)).is_ok());
    assert!(AxisAngleError::ZeroAxis.to_string().contains("zero"));
    // A tiny but non-zero axis is a direction.
    assert!(Rotation::try_from_axis_angle(Column::<S>::new(0.0, 0.0, 1e-310), 1.0).is_ok());
}

/// Every way through `exp` off its fast path (ū·ū zero, subnormal, below
/// or above the bounds of the fast path, overflowing, NaN, infinite), and
/// both sides of the lower bound: each the exact answer, not a stand-in.
#[test]
fn exp_is_exact_off_its_fast_path() {
    // Tiny vectors: e^{ũ} = I + ũ to the last bit (ϑ²/2 is below ε), on
    // both sides of the fast path's lower bound ū·ū = MIN_POSITIVE / ε.
    let lower = (f64::MIN_POSITIVE / EPS).sqrt();
    let e3_rows = |t: f64| [[1.0, -t, 0.0], [t, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for t in [
        f64::MIN_POSITIVE,
        1e-300,
        lower * (1.0 - EPS),
        lower,
        lower * (1.0 + EPS),
        1e-100,
    ] {
        let rows = Rotation::<S>::exp(Column::new(0.0, 0.0, t)).to_rows();
        assert_eq!(rows, e3_rows(t), "{t:e}");
        let rows = Rotation::<S>::exp(Column::new(t, 0.0, 0.0)).to_rows();
        assert_eq!(
            rows,
            [[1.0, 0.0, 0.0], [0.0, 1.0, -t], [0.0, t, 1.0]],
            "{t:e}"
        );
    }
    // A subnormal ϑ: ϑ/2 rounds to the subnormal grid, so sin ϑ is within
    // one step of it, 2⁻¹⁰⁷⁴ (the documented bound is 4 ε per element).
    let step = f64::from_bits(1);
    for t in [step, 3.0 * step, 1e-310] {
        let rows = Rotation::<S>::exp(Column::new(0.0, 0.0, t)).to_rows();
        let e = e3_rows(t);
        for i in 0..3 {
            for j in 0..3 {
                assert!((rows[i][j] - e[i][j]).abs() <= step, "{t:e}: {rows:?}");
            }
        }
    }
    // Huge vectors, whose ū·ū overflows: the rotation about ū/‖ū‖ through
    // ‖ū‖, the same bits as from_axis_angle, which rescales alike.
    for u in [
        Column::<S>::new(1e300, 1e300, 0.0),
        Column::new(-1e200, 3e200, 2e200),
        Column::new(f64::MAX, 0.0, 0.0),
    ] {
        let r = Rotation::exp(u);
        assert_eq!(
            r,
            Rotation::try_from_axis_angle(u, u.norm()).unwrap(),
            "{u:?}"
        );
        assert!(r.to_rows().iter().flatten().all(|x| x.is_finite()));
    }
    // Not finite: a matrix of NaN, every element.
    for u in [
        Column::<S>::new(f64::NAN, 0.0, 0.0),
        Column::new(0.0, f64::INFINITY, 0.0),
        Column::new(1.0, 1.0, f64::NEG_INFINITY),
    ] {
        let rows = Rotation::exp(u).to_rows();
        assert!(rows.iter().flatten().all(|x| x.is_nan()), "{u:?}: {rows:?}");
    }
    assert_eq!(
        Rotation::<S>::exp(Column::zero()).to_rows(),
        Rotation::<S>::identity().to_rows()
    );
}

#[test]
fn rotations_about_the_coordinate_axes_match_from_axis_angle() {
    for t in [-3.0, -0.5, 0.0, 1e-9, 0.7, 2.0, PI] {
        for (r, e) in [
            (Rotation::<S>::about_e1(t), Column::e1()),
            (Rotation::about_e2(t), Column::e2()),
            (Rotation::about_e3(t), Column::e3()),
        ] {
            assert!(max_diff(r, Rotation::try_from_axis_angle(e, t).unwrap()) <= 2.0 * EPS);
        }
    }
}

#[test]
fn passive_reading_and_retagging() {
    // (2.5), (1.20), (1.21): E^s_r = R̄, R^r_r = R^s_s.
    let r = Rotation::<S>::try_from_axis_angle(Column::new(1.0, 2.0, 3.0), 0.8).unwrap();
    let e_sr = Transform::<S, R>::from_rotation(r);
    assert_eq!(e_sr.to_rows(), r.to_rows());
    assert_eq!(e_sr.to_rotation(), r);
    let in_r: Rotation<R> = r.expressed_in(e_sr.transpose());
    assert!(
        largest((in_r.to_tensor() - r.in_rotated_base::<R>().to_tensor()).retag()) <= 4.0 * EPS
    );
    // The axis has the same components in both bases: E^r_s · ā^s = ā^s.
    let (a, _) = r.axis_angle();
    assert!((e_sr.transpose() * a - a.retag::<R>()).norm() <= 4.0 * EPS);
}

#[test]
fn f32_rotations() {
    let r = Rotation::<S, f32>::try_from_axis_angle(Column::new(1.0, 1.0, 0.0), 1.0).unwrap();
    assert!(r.orthonormality_error() <= 4.0 * f32::EPSILON);
    let (a, t) = r.axis_angle();
    assert!((t - 1.0).abs() <= 4.0 * f32::EPSILON);
    assert!((a.to_array()[0] - core::f32::consts::FRAC_1_SQRT_2).abs() <= 4.0 * f32::EPSILON);
    let tiny = Rotation::<S, f32>::exp(Column::new(1e-40, 0.0, 0.0));
    assert_eq!(tiny.log().to_array()[0], 1e-40);
}

mod accuracy {
    //! Every element of `from_axis_angle` and `exp` within 4 ε of the exact
    //! rotation; the angle of `axis_angle` and the vector of `log` within 8 ε
    //! relative, over 12,963 mixed cases and every special angle.

    use super::common::double_double::Dd;
    use super::common::reference::{self, Case};
    use super::common::worst::Worst;
    use super::*;

    const CASES: usize = 12_000;

    fn all_cases() -> Vec<Case> {
        let mut cases = reference::labelled_cases(CASES, 0x5eed_2024);
        cases.extend(reference::special_cases(0x5eed_0002));
        cases
    }

    #[test]
    fn accuracy_from_axis_angle_and_exp_every_element_within_4_eps() {
        let (mut rodrigues, mut exp) = (Worst::default(), Worst::default());
        for case in all_cases() {
            let r = Rotation::<S>::try_from_axis_angle(Column::from_array(case.axis), case.angle)
                .unwrap();
            let exact = reference::rodrigues(case.axis, case.angle);
            rodrigues.record(
                reference::max_abs_diff_mat(&r.to_rows(), &exact) / EPS,
                case,
            );

            let v = Column::<S>::from_array(case.axis) * case.angle;
            let exact = reference::exp_map(v.to_array());
            exp.record(
                reference::max_abs_diff_mat(&Rotation::exp(v).to_rows(), &exact) / EPS,
                case,
            );
        }
        rodrigues.check("from_axis_angle, max element error", 4.0, CASES);
        exp.check("exp, max element error", 4.0, CASES);
        book_states("try_from_axis_angle", 4.0, &rodrigues);
        book_states("exp", 4.0, &exp);
    }

    /// The book's accuracy table for (2.9) (`docs/src/2-1-rodrigues.md`)
    /// states this function's tested bound and a worst measured figure that
    /// this run does not exceed (the figure moves in its last digit with
    /// libm's sin and cos and with FMA, so it is an upper bound here).
    fn book_states(function: &str, bound: f64, worst: &Worst) {
        let page = include_str!("../docs/src/2-1-rodrigues.md");
        let prefix = format!("| `{function}`, ");
        let row = page
            .lines()
            .find(|l| l.starts_with(&prefix))
            .unwrap_or_else(|| panic!("no row for {function} in the book's table"));
        let cells: Vec<&str> = row.trim_matches('|').split(" | ").map(str::trim).collect();
        let figure = |cell: &str| -> f64 { cell.trim_end_matches(" ε").parse().unwrap() };
        assert_eq!(figure(cells[1]), bound, "{function}: the book's bound");
        assert!(
            worst.error <= figure(cells[2]) + 0.005,
            "{function}: measured {:.2} ε, the book says {}",
            worst.error,
            cells[2]
        );
    }

    /// Beyond π, where `from_axis_angle` promises 4 ε for any finite angle
    /// and `exp` 4 ε (1 + ‖ū‖/π): 100,000 axes with angles up to ±10³,
    /// then up to ±10⁶, against the exact rotation at the f64 angle (and,
    /// for `exp`, at the exact length of ū).
    #[test]
    fn beyond_pi_from_axis_angle_within_4_eps_and_exp_within_its_bound() {
        let mut rng = super::common::SplitMix64::new(0xB1_0D_E5);
        let (mut rodrigues, mut exp) = (0.0f64, 0.0f64);
        for i in 0..100_000 {
            let axis: [f64; 3] = core::array::from_fn(|_| rng.uniform(-1.0, 1.0));
            if axis.iter().map(|x| x * x).sum::<f64>() < 1e-6 {
                continue;
            }
            let limit = if i % 2 == 0 { 1e3 } else { 1e6 };
            let angle = rng.uniform(-limit, limit);
            let r = Rotation::<S>::try_from_axis_angle(Column::from_array(axis), angle).unwrap();
            let exact = reference::rodrigues(axis, angle);
            rodrigues = rodrigues.max(reference::max_abs_diff_mat(&r.to_rows(), &exact) / EPS);
            let u = Column::<S>::from_array(axis) * angle;
            let bound = 4.0 * (1.0 + u.norm() / PI);
            let exact = reference::exp_map(u.to_array());
            let e = reference::max_abs_diff_mat(&Rotation::exp(u).to_rows(), &exact) / EPS;
            exp = exp.max(e / bound);
        }
        println!("beyond π: from_axis_angle {rodrigues:.2} ε, exp {exp:.3} of its bound");
        assert!(rodrigues <= 4.0, "from_axis_angle {rodrigues} ε");
        assert!(exp <= 1.0, "exp {exp} of 4 ε (1 + ‖ū‖/π)");
    }

    /// The angle in [0, π] and the rotation vector of the exact rotation
    /// about `axis` through `angle` (which may exceed π by an ulp or two).
    fn exact_log(case: &Case) -> (Dd, [Dd; 3]) {
        let a = reference::unit_axis(case.axis);
        let theta = Dd::from_f64(case.angle);
        if theta > Dd::PI {
            let folded = Dd::PI * 2.0 - theta;
            (folded, a.map(|x| -x * folded))
        } else {
            (theta, a.map(|x| x * theta))
        }
    }

    fn relative(error: Dd, size: Dd) -> f64 {
        if size.is_zero() {
            error.to_f64()
        } else {
            (error / size).to_f64()
        }
    }

    #[test]
    fn accuracy_axis_angle_and_log_within_8_eps_relative() {
        let (mut angles, mut vectors, mut axes) = (Worst::default(), Worst::default(), 0);
        for case in all_cases() {
            let rows = reference::mat_to_f64(&reference::rodrigues(case.axis, case.angle));
            let r = Rotation::<S>::from_rows_unchecked(rows);
            let (exact_angle, exact_vector) = exact_log(&case);

            let (axis, angle) = r.axis_angle();
            let angle_error = (Dd::from_f64(angle) - exact_angle).abs();
            angles.record(relative(angle_error, exact_angle) / EPS, case);

            let log = r.log().to_array();
            let distance = |sign: f64| {
                let d: Vec<Dd> = (0..3)
                    .map(|i| Dd::from_f64(sign * log[i]) - exact_vector[i])
                    .collect();
                (d[0].sqr() + d[1].sqr() + d[2].sqr()).sqrt()
            };
            let size =
                (exact_vector[0].sqr() + exact_vector[1].sqr() + exact_vector[2].sqr()).sqrt();
            // At ϑ = π exactly, ±πā are both logarithms of the matrix; a
            // correctly rounded matrix cannot tell them apart.
            let error = if case.angle == PI {
                let (plus, minus) = (distance(1.0), distance(-1.0));
                if plus < minus {
                    plus
                } else {
                    minus
                }
            } else {
                distance(1.0)
            };
            vectors.record(relative(error, size) / EPS, case);

            if exact_angle.to_f64() > 0.0 {
                let unit = reference::unit_axis(case.axis);
                let sign = if case.angle > PI { -1.0 } else { 1.0 };
                let along: Dd = (0..3).map(|i| unit[i] * (sign * axis.to_array()[i])).sum();
                assert!(
                    case.angle == PI || along.to_f64() > 0.0,
                    "axis sign wrong at {case:?}"
                );
                axes += 1;
            }
        }
        angles.check("axis_angle, relative angle error", 8.0, CASES);
        vectors.check("log, relative rotation-vector error", 8.0, CASES);
        book_states("axis_angle", 8.0, &angles);
        book_states("log", 8.0, &vectors);
        assert!(axes > CASES / 2);
    }
}

/// A finite rotation vector whose length overflows: exp gives NaN, as its
/// docs say, and try_exp refuses it; one of length f64::MAX along an axis is
/// a rotation (about ē_1 here, so the first row stays (1, 0, 0)).
#[test]
fn exp_of_a_vector_whose_length_overflows() {
    let m = f64::MAX;
    let r = Rotation::<S>::exp(Column::new(m, m, m));
    assert!(r.to_rows().iter().flatten().all(|x| x.is_nan()));
    assert!(!r.is_finite());
    assert!(Rotation::<S>::try_exp(Column::new(m, m, m)).is_err());
    let about_e1 = Rotation::<S>::exp(Column::new(m, 0.0, 0.0));
    assert_eq!(about_e1.to_rows()[0], [1.0, 0.0, 0.0]);
    assert!(about_e1.orthonormality_error() <= 4.0 * EPS);
}

/// Checks of (1.12), (1.17), (1.18), (1.19), (1.22), (2.10), (2.11) and
/// (2.12) by routes independent of the library's own construction and checks.
mod independent {
    use super::common::double_double::Dd;
    use super::common::reference;
    use super::common::SplitMix64;
    use super::*;

    fn random_axis_angle(rng: &mut SplitMix64) -> ([f64; 3], f64) {
        loop {
            let a = [
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            ];
            if a.iter().map(|x| x * x).sum::<f64>() > 1e-2 {
                return (a, rng.uniform(-PI, PI));
            }
        }
    }

    /// (2.1) as a vector formula in double-double, for the unit axis `u`
    /// and the rounded sin ϑ and cos ϑ:
    /// x̄ cos ϑ + (ā × x̄) sin ϑ + ā (ā·x̄)(1 − cos ϑ).
    fn turned(u: [Dd; 3], x: [Dd; 3], sin: f64, cos: f64) -> [Dd; 3] {
        let (s, c) = (Dd::from_f64(sin), Dd::from_f64(cos));
        let cross = [
            u[1] * x[2] - u[2] * x[1],
            u[2] * x[0] - u[0] * x[2],
            u[0] * x[1] - u[1] * x[0],
        ];
        let along = u[0] * x[0] + u[1] * x[1] + u[2] * x[2];
        core::array::from_fn(|i| x[i] * c + cross[i] * s + u[i] * along * (Dd::from_f64(1.0) - c))
    }

    /// (1.12): E^s_r · E^r_s = I, for matrices the library did not make
    /// and did not check: Rodrigues' matrix in double-double, rounded to
    /// f64 element by element, its product with its transpose formed in
    /// double-double. Each element of E is within half an ulp (≤ ε/2) of
    /// an exact rotation, so every element of E·Eᵀ − I is within
    /// 2·3·(ε/2)·1 + 3(ε/2)² ≈ 3 ε.
    #[test]
    fn rows_of_a_rounded_exact_rotation_are_orthonormal_1_12() {
        let mut rng = SplitMix64::new(0x0001_0012);
        let mut worst = 0.0f64;
        for _ in 0..20_000 {
            let (a, t) = random_axis_angle(&mut rng);
            let exact = reference::rodrigues(a, t);
            let e: [[f64; 3]; 3] = exact.map(|row| row.map(|x| x.to_f64()));
            for i in 0..3 {
                for j in 0..3 {
                    let dot = (0..3).fold(Dd::from_f64(0.0), |s, k| {
                        s + Dd::from_prod(e[i][k], e[j][k])
                    });
                    let target = if i == j { 1.0 } else { 0.0 };
                    worst = worst.max((dot - Dd::from_f64(target)).abs().to_f64() / EPS);
                }
            }
        }
        println!("(1.12) on rounded exact rotations: |E·Eᵀ − I| ≤ {worst:.2} ε");
        assert!(worst <= 3.0, "{worst} ε");
    }

    /// (2.12): ā is the eigenvector of eigenvalue 1, and the other two are
    /// e^{±iϑ}: the characteristic polynomial λ³ − tλ² + mλ − d of R̄ has
    /// t = m = 1 + 2 cos ϑ (the trace and the sum of the principal 2×2
    /// minors) and d = 1; and R̄ turns a vector ū ⊥ ā through ϑ about ā:
    /// ū·R̄ū = cos ϑ |ū|², ā·(ū × R̄ū) = sin ϑ |ū|².
    #[test]
    fn eigenvalues_one_and_e_to_the_plus_minus_i_theta_2_12() {
        let mut rng = SplitMix64::new(0x0002_0012);
        for _ in 0..20_000 {
            let (a, t) = random_axis_angle(&mut rng);
            let axis = Column::<S>::from_array(a).try_normalize().unwrap();
            let r = Rotation::<S>::try_from_axis_angle(axis, t).unwrap();
            let m = r.to_rows();
            let trace = m[0][0] + m[1][1] + m[2][2];
            let minors = (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                + (m[0][0] * m[2][2] - m[0][2] * m[2][0])
                + (m[0][0] * m[1][1] - m[0][1] * m[1][0]);
            let expected = 1.0 + 2.0 * t.cos();
            assert!(
                (trace - expected).abs() <= 12.0 * EPS,
                "trace {trace} against {expected}"
            );
            assert!(
                (minors - expected).abs() <= 24.0 * EPS,
                "minors {minors} against {expected}"
            );
            assert!((r.to_tensor().determinant() - 1.0).abs() <= 12.0 * EPS);
            // A vector perpendicular to the axis turns through ϑ about it.
            let u = axis
                .cross(Column::new(0.3, -0.5, 0.8))
                .try_normalize()
                .unwrap();
            let ru = r * u;
            assert!((u.dot(ru) - t.cos()).abs() <= 8.0 * EPS);
            assert!((axis.dot(u.cross(ru)) - t.sin()).abs() <= 8.0 * EPS);
        }
    }

    /// (1.19): the rotated vector x̄_R^s = R̄ x̄^s against (2.1) written as a
    /// vector formula, x̄ cos ϑ + (ā × x̄) sin ϑ + ā (ā·x̄)(1 − cos ϑ), in
    /// double-double: the matrix product (1.19) and the vector form of the
    /// turn are different computations of one vector.
    #[test]
    fn rotated_vector_against_the_vector_form_of_2_1() {
        let mut rng = SplitMix64::new(0x0001_0019);
        let mut worst = 0.0f64;
        for _ in 0..20_000 {
            let (a, t) = random_axis_angle(&mut rng);
            let x = [
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            ];
            let r = Rotation::<S>::try_from_axis_angle(Column::from_array(a), t).unwrap();
            let got = (r * Column::<S>::from_array(x)).to_array();
            let exact = turned(
                reference::unit_axis(a),
                x.map(Dd::from_f64),
                t.sin(),
                t.cos(),
            );
            let size = x.iter().map(|v| v * v).sum::<f64>().sqrt();
            for i in 0..3 {
                worst = worst.max((Dd::from_f64(got[i]) - exact[i]).abs().to_f64() / (EPS * size));
            }
        }
        println!("(1.19) against the vector form of (2.1): {worst:.2} ε |x̄|");
        // The matrix's elements within 4 ε (2.9), the product's rounding
        // γ₃, and sin ϑ, cos ϑ rounded in the reference: 8 ε |x̄|.
        assert!(worst <= 8.0, "{worst}");
    }

    /// (1.16)–(1.18): turning each unit vector of base s by R̄ gives base
    /// r, B_r = R·B_s (1.17), so the columns of E^s_r = R^s_s (1.18) are
    /// the turned unit vectors ē_ri^s (1.14). The turned vectors come from
    /// (2.1) written as a vector formula in double-double, applied to ē_1,
    /// ē_2, ē_3 one by one (1.16), and the matrix from
    /// `Transform::from_rotation` of `Rotation::try_from_axis_angle`: two
    /// computations that share only the rounded sin ϑ and cos ϑ.
    #[test]
    fn turned_unit_vectors_are_the_columns_of_the_transformation_1_17_1_18() {
        let mut rng = SplitMix64::new(0x0001_0017);
        let mut worst = 0.0f64;
        for _ in 0..20_000 {
            let (a, t) = random_axis_angle(&mut rng);
            let e_sr = Transform::<S, R>::from_rotation(
                Rotation::try_from_axis_angle(Column::from_array(a), t).unwrap(),
            );
            let u = reference::unit_axis(a);
            for j in 0..3 {
                let e_j = core::array::from_fn(|i| Dd::from_f64(if i == j { 1.0 } else { 0.0 }));
                let exact = turned(u, e_j, t.sin(), t.cos());
                let got = e_sr.column(j).to_array();
                for i in 0..3 {
                    worst = worst.max((Dd::from_f64(got[i]) - exact[i]).abs().to_f64() / EPS);
                }
            }
        }
        println!("(1.17), (1.18): columns of E^s_r against the turned ē_i: {worst:.2} ε");
        // An element of (2.9) within 4 ε of the exact rotation of its
        // arguments, and sin ϑ, cos ϑ rounded in the reference: 6 ε.
        assert!(worst <= 6.0, "{worst} ε");
    }

    /// (2.10), (2.11): the angle and axis are in the trace and the skew
    /// part of (2.9): 2 cos ϑ = E_11 + E_22 + E_33 − 1 and
    /// 2 sin ϑ ā = (E_32 − E_23, E_13 − E_31, E_21 − E_12). The library
    /// does not recover ā and ϑ this way (it goes through the Euler
    /// parameters, (4.8)–(4.11)), so the relations check the matrix it builds, on
    /// random axes and angles.
    #[test]
    fn trace_and_skew_part_of_the_matrix_give_angle_and_axis_2_10_2_11() {
        let mut rng = SplitMix64::new(0x0002_0010);
        let (mut worst_cos, mut worst_sin) = (0.0f64, 0.0f64);
        for _ in 0..20_000 {
            let (a, t) = random_axis_angle(&mut rng);
            let axis = reference::unit_axis(a).map(|x| x.to_f64());
            let m = Rotation::<S>::try_from_axis_angle(Column::from_array(a), t)
                .unwrap()
                .to_rows();
            let trace = m[0][0] + m[1][1] + m[2][2] - 1.0;
            worst_cos = worst_cos.max((trace - 2.0 * t.cos()).abs() / EPS);
            let skew = [m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]];
            for i in 0..3 {
                worst_sin = worst_sin.max((skew[i] - 2.0 * t.sin() * axis[i]).abs() / EPS);
            }
        }
        println!("(2.10): {worst_cos:.2} ε, (2.11): {worst_sin:.2} ε");
        // Each element within 4 ε (2.9), three or two summed, and the
        // rounding of the sums: 16 ε and 12 ε.
        assert!(worst_cos <= 16.0, "(2.10) {worst_cos} ε");
        assert!(worst_sin <= 12.0, "(2.11) {worst_sin} ε");
    }

    /// (1.22): R̄⁻¹ = R̄ᵀ, with the inverse computed as the general inverse
    /// of a 3×3 tensor (cofactors over the determinant), which knows
    /// nothing of rotations.
    #[test]
    fn the_general_inverse_of_a_rotation_is_its_transpose_1_22() {
        let mut rng = SplitMix64::new(0x0001_0022);
        for _ in 0..20_000 {
            let (a, t) = random_axis_angle(&mut rng);
            let r = Rotation::<S>::try_from_axis_angle(Column::from_array(a), t).unwrap();
            let inverse = r.to_tensor().try_inverse().unwrap();
            let d = largest(inverse - r.transpose().to_tensor());
            assert!(d <= 16.0 * EPS, "{} ε", d / EPS);
        }
    }
}

/// The axis-angle constructors in degrees: a quarter turn of 90° is the
/// quarter turn of π/2 to the bit (90 · π/180 rounds to the `f64` nearest
/// π/2), for the matrix and for the Euler parameters; a NaN is refused
/// as in radians.
#[test]
fn axis_angle_in_degrees() {
    use hassenpflug::EulerParameters;
    let axis = Column::<S>::new(1.0, -2.0, 0.5);
    for (degrees, radians) in [(90.0, FRAC_PI_2), (180.0, PI), (-45.0, -PI / 4.0)] {
        assert_eq!(
            Rotation::try_from_axis_angle_degrees(axis, degrees).unwrap(),
            Rotation::try_from_axis_angle(axis, radians).unwrap()
        );
        assert_eq!(
            EulerParameters::<S, S>::try_from_axis_angle_degrees(axis, degrees).unwrap(),
            EulerParameters::try_from_axis_angle(axis, radians).unwrap()
        );
    }
    assert_eq!(
        Rotation::try_from_axis_angle_degrees(axis, f64::NAN),
        Err(AxisAngleError::NonFiniteAngle)
    );
}
