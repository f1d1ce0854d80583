//! Sections 1.2 and 1.3 of the paper, (1.11)–(1.22): transformation matrices
//! E^s_r, rotations R̄, their checked construction and their repair.
//!
//! Random rotations come from random unit quaternions through the standard
//! quaternion-to-matrix formula. Their rows are orthonormal only to within
//! η = max |E·Eᵀ − I|, which that formula leaves at up to ~10 ε; every
//! tolerance below is k·ε (rounding) plus c·η (the matrix's own departure
//! from orthonormal), scaled to the operands, with the reasoning beside it.
//! The rounding analysis uses |fl(a·b) − a·b| ≤ γ₃ Σ|aᵢ||bᵢ|, γ₃ ≈ 1.5 ε.

use std::cell::RefCell;

use hassenpflug_test_support as common;

use common::scalar::{column_of, TestScalar};
use common::strategies::{quaternion_rows, rotation_rows, wide};
use hassenpflug::{Column, Rotation, RotationMatrixError, Tensor, Transform, TOLERANCE_IN_EPSILON};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use proptest::test_runner::{TestRng, TestRunner};

hassenpflug::frame! {
    /// The stationary base s.
    pub S = "s";
    /// A base r.
    pub R = "r";
    /// A base q.
    pub Q = "q";
    /// A base p.
    pub P = "p";
}

type Rows = [[f64; 3]; 3];

const EPS: f64 = f64::EPSILON;
const CASES: u32 = 1000;

/// At least 1000 cases per property. A failing case is kept beside this file
/// (`<name>.proptest-regressions`), where proptest looks for it next time.
fn config() -> ProptestConfig {
    ProptestConfig {
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..ProptestConfig::with_cases(CASES)
    }
}

// ---------------------------------------------------------------------------
// Random rotations
// ---------------------------------------------------------------------------

/// The rows of a small rotation, by an angle θ in [1e-5, 0.5] about a random
/// axis: the quaternion (cos θ/2, sin θ/2 · a).
fn small_rotation_rows() -> impl Strategy<Value = Rows> {
    (prop::array::uniform3(-1.0..=1.0f64), -5.0..=-0.3f64).prop_filter_map(
        "zero axis",
        |(a, log_theta)| {
            let a = Column::<S>::from_array(a).try_normalize().ok()?;
            let half = 10f64.powf(log_theta) / 2.0;
            let [x, y, z] = (a * half.sin()).to_array();
            Some(quaternion_rows([half.cos(), x, y, z]))
        },
    )
}

/// A general tensor X^a_b: O(1) elements, or each in its own decade.
fn tensor<A: hassenpflug::Frame, B: hassenpflug::Frame>() -> impl Strategy<Value = Tensor<A, B>> {
    prop_oneof![
        prop::array::uniform3(prop::array::uniform3(-1.0..=1.0f64)).prop_map(Tensor::from_rows),
        prop::array::uniform3(prop::array::uniform3(wide())).prop_map(Tensor::from_rows),
    ]
}

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

/// max |aᵢⱼ − bᵢⱼ|.
fn distance(a: Rows, b: Rows) -> f64 {
    let mut m = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max((a[i][j] - b[i][j]).abs());
        }
    }
    m
}

/// max |aᵢ − bᵢ|, in f64.
fn column_distance<A, T: TestScalar>(a: Column<A, T>, b: Column<A, T>) -> f64 {
    let (a, b) = (a.to_array(), b.to_array());
    (0..3).fold(0.0, |m, i| m.max((a[i].f64() - b[i].f64()).abs()))
}

/// The same numbers in f64 (exact).
fn r64<T: TestScalar>(rows: [[T; 3]; 3]) -> Rows {
    rows.map(|r| r.map(TestScalar::f64))
}

/// ‖a − b‖_F.
fn frobenius_distance(a: Rows, b: Rows) -> f64 {
    frobenius(sub(a, b))
}

fn frobenius(a: Rows) -> f64 {
    a.iter().flatten().map(|x| x * x).sum::<f64>().sqrt()
}

fn sub(a: Rows, b: Rows) -> Rows {
    core::array::from_fn(|i| core::array::from_fn(|j| a[i][j] - b[i][j]))
}

fn mul(a: Rows, b: Rows) -> Rows {
    core::array::from_fn(|i| core::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

const IDENTITY: Rows = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// η: how far the rows and the columns of `e` are from orthonormal,
/// max(max |E·Eᵀ − I|, max |Eᵀ·E − I|).
fn eta<A, B, T: TestScalar>(e: Transform<A, B, T>) -> f64 {
    e.orthonormality_error()
        .f64()
        .max(e.transpose().orthonormality_error().f64())
}

/// Fails the case unless `difference ≤ bound`, reporting in units of ε.
macro_rules! prop_assert_within {
    ($difference:expr, $bound:expr, $what:literal) => {{
        let (difference, bound): (f64, f64) = ($difference, $bound);
        prop_assert!(
            difference <= bound,
            "{}: |Δ| = {:e} ({:.2} ε) exceeds {:e} ({:.2} ε)",
            $what,
            difference,
            difference / EPS,
            bound,
            bound / EPS
        );
    }};
}

/// The 24 signed permutation matrices of determinant +1: exact rotations.
fn exact_rotations() -> Vec<Rows> {
    let permutations = [
        [0, 1, 2],
        [1, 2, 0],
        [2, 0, 1],
        [0, 2, 1],
        [2, 1, 0],
        [1, 0, 2],
    ];
    let mut out = Vec::new();
    for (p, perm) in permutations.iter().enumerate() {
        let parity = if p < 3 { 1.0 } else { -1.0 };
        for signs in 0..8 {
            let s: [f64; 3] =
                core::array::from_fn(|i| if signs >> i & 1 == 1 { -1.0 } else { 1.0 });
            if s[0] * s[1] * s[2] * parity > 0.0 {
                let mut m = [[0.0; 3]; 3];
                for i in 0..3 {
                    m[i][perm[i]] = s[i];
                }
                out.push(m);
            }
        }
    }
    assert_eq!(out.len(), 24);
    out
}

// ---------------------------------------------------------------------------
// Checked construction: try_from_rows accepts rotations and rejects
// everything else, saying why (f32 and f64, from one body)
// ---------------------------------------------------------------------------

common::for_f32_and_f64! {
    checked_construction;

    const EPS: f64 = <T as TestScalar>::EPS;
    /// The default tolerance of `try_from_rows` in T.
    const TOLERANCE: f64 = TOLERANCE_IN_EPSILON as f64 * EPS;
    /// Chains of this many rotations, recorded at every length.
    const CHAIN: usize = 200;

    type RowsT = [[T; 3]; 3];

    /// The shared strategies' rotation rows, rounded to T.
    fn rows_t() -> impl Strategy<Value = RowsT> {
        rotation_rows().prop_map(|rows| rows.map(|r| r.map(T::of)))
    }

    fn t_rows(rows: Rows) -> RowsT {
        rows.map(|r| r.map(T::of))
    }

    type Check = fn(RowsT) -> Result<(), RotationMatrixError<T>>;

    const CHECKS: [(&str, Check); 2] = [
        ("Transform", |rows| {
            Transform::<S, R, T>::try_from_rows(rows).map(drop)
        }),
        ("Rotation", |rows| {
            Rotation::<S, T>::try_from_rows(rows).map(drop)
        }),
    ];

    /// The growth of η = max |E·Eᵀ − I| along chains of `CHAIN` random
    /// rotations, recorded at every length n (a fixed seed, so the figures
    /// printed are reproducible).
    ///
    /// Each product adds rounding of about γ₃ to η and, more, the η of the
    /// new factor, partly cancelling: η grows like a random walk, as √n.
    /// Every product of up to 50 must pass the default check
    /// (`TOLERANCE_IN_EPSILON` promises it), and every product must stay
    /// within 12 ε √n + 4 ε.
    #[test]
    fn products_of_up_to_200_rotations() {
        let config = ProptestConfig {
            failure_persistence: None,
            ..ProptestConfig::with_cases(CASES)
        };
        let mut runner = TestRunner::new_with_rng(
            config.clone(),
            TestRng::deterministic_rng(config.rng_algorithm),
        );
        let worst = RefCell::new([[0.0f64; CHAIN + 1]; 2]);
        runner
            .run(&prop::collection::vec(rows_t(), CHAIN), |chain| {
                let mut e = Transform::<S, S, T>::identity();
                let mut r = Rotation::<S, T>::identity();
                for (i, rows) in chain.iter().enumerate() {
                    let n = i + 1;
                    e = e * Transform::try_from_rows(*rows).unwrap();
                    r = Rotation::try_from_rows(*rows).unwrap() * r;
                    let bound = (12.0 * (n as f64).sqrt() + 4.0) * EPS;
                    for (k, (what, eta)) in [
                        ("E·E·…·E", e.orthonormality_error().f64()),
                        ("R̄ₙ·…·R̄₁", r.orthonormality_error().f64()),
                    ]
                    .into_iter()
                    .enumerate()
                    {
                        let mut w = worst.borrow_mut();
                        w[k][n] = w[k][n].max(eta / EPS);
                        prop_assert!(
                            eta <= bound,
                            "η of {} of {} = {} ε, more than {} ε",
                            what,
                            n,
                            eta / EPS,
                            bound / EPS
                        );
                    }
                    prop_assert!((e.determinant().f64() - 1.0).abs() <= 2.0 * bound);
                    if n <= 50 {
                        let t = Transform::<S, S, T>::try_from_rows(e.to_rows());
                        prop_assert!(t.is_ok(), "product of {}: {:?}", n, t);
                        let t = Rotation::<S, T>::try_from_rows(r.to_rows());
                        prop_assert!(t.is_ok(), "product of {}: {:?}", n, t);
                    }
                }
                Ok(())
            })
            .unwrap();
        let w = worst.borrow();
        eprintln!("worst η of a product of n rotations, in ε ({CASES} chains):");
        eprintln!("    n   E·E·…·E   R̄ₙ·…·R̄₁   η/(ε√n)");
        for n in [1, 2, 3, 5, 10, 20, 50, 100, 150, 200] {
            let most = w[0][n].max(w[1][n]);
            eprintln!("  {n:3}   {:7.2}   {:7.2}   {:7.2}", w[0][n], w[1][n], most / (n as f64).sqrt());
        }
    }

    /// The exact rotations (signed permutations) have η = 0 and det = 1 exactly.
    #[test]
    fn exact_rotations_are_exact() {
        for rows in exact_rotations() {
            let e = Transform::<S, R, T>::try_from_rows(t_rows(rows)).unwrap();
            assert_eq!(e.orthonormality_error(), 0.0);
            assert_eq!(e.determinant(), 1.0);
            assert_eq!(e * e.transpose(), Transform::identity());
        }
    }

    /// The tolerance is `TOLERANCE_IN_EPSILON` ε on max |E·Eᵀ − I|: a scale
    /// 1 + kε makes E·Eᵀ = (1 + 2kε) I exactly (k²ε² is below half an ulp),
    /// so k = half the tolerance − 1 passes and k = half + 1 does not.
    #[test]
    fn tolerance_is_as_documented() {
        let half = f64::from(TOLERANCE_IN_EPSILON / 2);
        for rows in exact_rotations() {
            let inside = (T::of(1.0 + (half - 1.0) * EPS), T::of(1.0 + (half + 1.0) * EPS));
            let scaled = |s: T| t_rows(rows).map(|row| row.map(|x| x * s));
            assert!(Transform::<S, R, T>::try_from_rows(scaled(inside.0)).is_ok());
            assert!(Rotation::<S, T>::try_from_rows(scaled(inside.0)).is_ok());
            match Transform::<S, R, T>::try_from_rows(scaled(inside.1)) {
                Err(RotationMatrixError::NotOrthonormal {
                    deviation,
                    tolerance,
                }) => {
                    assert_eq!(deviation, T::of(2.0 * (half + 1.0) * EPS));
                    assert_eq!(tolerance, T::of(TOLERANCE));
                }
                other => panic!("expected NotOrthonormal, got {other:?}"),
            }
            // With your own tolerance the same matrix passes.
            assert!(Transform::<S, R, T>::try_from_rows_within(
                scaled(inside.1),
                T::of(4.0 * TOLERANCE)
            )
            .is_ok());
        }
    }

    proptest! {
        #![proptest_config(config())]

        /// Every rotation from a unit quaternion, rounded to T, passes both
        /// checks, and the accessors give its numbers back.
        #[test]
        fn try_from_rows_accepts_rotations(rows in rows_t()) {
            let e = Transform::<S, R, T>::try_from_rows(rows);
            prop_assert!(e.is_ok(), "{:?}", e);
            let e = e.unwrap();
            prop_assert_eq!(e.to_rows(), rows);
            prop_assert!(e.orthonormality_error().f64() <= TOLERANCE);
            prop_assert!((e.determinant().f64() - 1.0).abs() <= 2.0 * TOLERANCE);
            let r = Rotation::<S, T>::try_from_rows(rows);
            prop_assert!(r.is_ok(), "{:?}", r);
            prop_assert_eq!(r.unwrap().to_rows(), rows);
            for i in 0..3 {
                for j in 0..3 {
                    prop_assert_eq!(e[(i, j)], rows[i][j]);
                }
            }
        }

        /// A reflection (one row negated, or two rows swapped) has orthonormal
        /// rows and det = −1 (within 4 ε + 2η): `NotProper`.
        #[test]
        fn rejects_reflections(rows in rows_t(), i in 0..3usize, swap in any::<bool>()) {
            let mut m = rows;
            if swap {
                m.swap(i, (i + 1) % 3);
            } else {
                m[i] = m[i].map(|x| -x);
            }
            let eta = Transform::<S, R, T>::try_from_rows(rows).unwrap().orthonormality_error().f64();
            for (name, check) in CHECKS {
                match check(m) {
                    Err(RotationMatrixError::NotProper { determinant, tolerance }) => {
                        let bound = 4.0 * EPS + 2.0 * eta;
                        prop_assert_within!((determinant.f64() + 1.0).abs(), bound, "det = −1");
                        prop_assert_eq!(tolerance, T::of(2.0 * TOLERANCE));
                    }
                    other => prop_assert!(false, "{}: expected NotProper, got {:?}", name, other),
                }
            }
        }

        /// k·E with k = 1.001 rounded to T: E·Eᵀ = k² I, `NotOrthonormal`
        /// with deviation k² − 1.
        #[test]
        fn rejects_scaled_rotations(rows in rows_t()) {
            let k = T::of(1.001);
            let m = rows.map(|row| row.map(|x| k * x));
            let eta = Transform::<S, R, T>::try_from_rows(rows).unwrap().orthonormality_error().f64();
            let expected = k.f64() * k.f64() - 1.0;
            for (name, check) in CHECKS {
                match check(m) {
                    Err(RotationMatrixError::NotOrthonormal { deviation, tolerance }) => {
                        // k² (η + a few ε of rounding in the Gram matrix), and
                        // the rounding of k·x: 2 ε more.
                        prop_assert_within!(
                            (deviation.f64() - expected).abs(), 6.0 * EPS + 2.0 * eta,
                            "deviation of 1.001·E"
                        );
                        prop_assert_eq!(tolerance, T::of(TOLERANCE));
                    }
                    other => prop_assert!(false, "{}: expected NotOrthonormal, got {:?}", name, other),
                }
            }
        }

        /// A shear E·[[1, s, 0], [0, 1, 0], [0, 0, 1]], |s| from max(10⁻⁶,
        /// 1000 ε) to 0.5 (formed in f64, then rounded to T): not orthonormal.
        #[test]
        fn rejects_shears(
            rows in rotation_rows(),
            s in prop_oneof![(1e-6f64).max(1e3 * EPS)..=0.5f64, -0.5..=-(1e-6f64).max(1e3 * EPS)],
        ) {
            let shear = [[1.0, s, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
            let m = t_rows(mul(rows, shear));
            for (name, check) in CHECKS {
                match check(m) {
                    Err(RotationMatrixError::NotOrthonormal { deviation, .. }) => {
                        // E·S·Sᵀ·Eᵀ − I = E·(S·Sᵀ − I)·Eᵀ, whose largest element
                        // is at least its spectral norm / 3 ≥ |s|(1 − |s|)/3,
                        // less the η of E and the rounding (≤ 16 ε here).
                        let floor = s.abs() * (1.0 - s.abs()) / 3.0 - 16.0 * EPS;
                        prop_assert!(deviation.f64() >= floor, "{} < {}", deviation, floor);
                    }
                    other => prop_assert!(false, "{}: expected NotOrthonormal, got {:?}", name, other),
                }
            }
        }
    }

    #[test]
    fn rejects_the_plain_shear() {
        let shear = t_rows([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
        for (name, check) in CHECKS {
            // E·Eᵀ = [[1 + 0.1², 0.1, 0], [0.1, 1, 0], [0, 0, 1]]: 0.1 the largest.
            match check(shear) {
                Err(RotationMatrixError::NotOrthonormal { deviation, .. }) => {
                    assert_eq!(deviation, T::of(0.1), "{name}");
                }
                other => panic!("{name}: expected NotOrthonormal, got {other:?}"),
            }
        }
    }

    #[test]
    fn rejects_non_finite_elements_where_they_are() {
        for bad in [T::NAN, T::INFINITY, T::NEG_INFINITY] {
            for i in 0..3 {
                for j in 0..3 {
                    let mut m = t_rows(IDENTITY);
                    m[i][j] = bad;
                    for (name, check) in CHECKS {
                        assert_eq!(
                            check(m),
                            Err(RotationMatrixError::NotFinite { row: i, column: j }),
                            "{name}: {bad} at ({i}, {j})"
                        );
                    }
                }
            }
        }
        // The first in row-major order is reported.
        let mut m = t_rows(IDENTITY);
        m[2][0] = T::NAN;
        m[0][2] = T::INFINITY;
        m[1][1] = T::NAN;
        for (_, check) in CHECKS {
            assert_eq!(
                check(m),
                Err(RotationMatrixError::NotFinite { row: 0, column: 2 })
            );
        }
    }

    #[test]
    fn rejects_the_zero_and_singular_matrices() {
        let singular = t_rows([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]]);
        for (name, check) in CHECKS {
            assert!(
                matches!(
                    check([[0.0; 3]; 3]),
                    Err(RotationMatrixError::NotOrthonormal { deviation, .. }) if deviation == 1.0
                ),
                "{name}"
            );
            assert!(
                matches!(
                    check(singular),
                    Err(RotationMatrixError::NotOrthonormal { deviation, .. }) if deviation == 1.0
                ),
                "{name}"
            );
        }
    }

    #[test]
    fn errors_name_the_check_and_the_amount() {
        let reflection = t_rows([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]);
        let e = Transform::<S, R, T>::try_from_rows(reflection).unwrap_err();
        assert_eq!(
            e,
            RotationMatrixError::NotProper {
                determinant: -1.0,
                tolerance: T::of(2.0 * TOLERANCE)
            }
        );
        let text = e.to_string();
        assert!(text.contains("determinant -1 "), "{text}");
        assert!(text.contains("reflection"), "{text}");
        assert!(text.contains(&format!("{:e}", T::of(2.0 * TOLERANCE))), "{text}");

        let k = T::of(1.001);
        let scaled = t_rows(IDENTITY).map(|row| row.map(|x| k * x));
        let e = Rotation::<S, T>::try_from_rows(scaled).unwrap_err();
        let RotationMatrixError::NotOrthonormal {
            deviation,
            tolerance,
        } = e
        else {
            panic!("{e:?}")
        };
        // k² − 1 rounded to T once (k² is formed, then 1 taken off exactly).
        assert!((deviation.f64() - (k.f64() * k.f64() - 1.0)).abs() <= EPS);
        let text = e.to_string();
        assert!(text.contains("not orthonormal"), "{text}");
        assert!(text.contains(&format!("{deviation:e}")), "{text}");
        assert!(text.contains(&format!("{tolerance:e}")), "{text}");

        let mut m = t_rows(IDENTITY);
        m[1][2] = T::NAN;
        let text = Transform::<S, R, T>::try_from_rows(m).unwrap_err().to_string();
        assert!(text.contains("(1, 2)") && text.contains("NaN"), "{text}");

        let text = Transform::<S, R, T>::try_orthonormalize(reflection)
            .unwrap_err()
            .to_string();
        assert!(text.contains("determinant -1e0"), "{text}");
        assert!(text.contains("not positive"), "{text}");

        // The error is a std::error::Error.
        let boxed: Box<dyn std::error::Error> = Box::new(e);
        assert!(boxed.to_string().contains("orthonormal"));
    }
}

// ---------------------------------------------------------------------------
// (1.12)–(1.15): E^s_r, its transpose and its inverse
// ---------------------------------------------------------------------------

// Sections (1.12)-(1.22) for f32 and f64, from one body.
common::for_f32_and_f64! {
    products_and_rotations;

    const EPS: f64 = <T as TestScalar>::EPS;
    /// The default tolerance of `try_from_rows` in T.
    const TOLERANCE: f64 = TOLERANCE_IN_EPSILON as f64 * EPS;

    /// The shared strategies' rotation rows, rounded to T and checked there.
    fn rows_t() -> impl Strategy<Value = [[T; 3]; 3]> {
        rotation_rows().prop_map(|rows| rows.map(|r| r.map(T::of)))
    }

    fn transform_t<A: hassenpflug::Frame, B: hassenpflug::Frame>() -> impl Strategy<Value = Transform<A, B, T>> {
        rows_t().prop_map(|rows| Transform::try_from_rows(rows).expect("a rotation"))
    }

    fn rotation_t<A: hassenpflug::Frame>() -> impl Strategy<Value = Rotation<A, T>> {
        rows_t().prop_map(|rows| Rotation::try_from_rows(rows).expect("a rotation"))
    }

    fn tensor_t<A: hassenpflug::Frame, B: hassenpflug::Frame>() -> impl Strategy<Value = Tensor<A, B, T>> {
        tensor::<A, B>().prop_map(|x| Tensor::from_rows(x.to_rows().map(|r| r.map(T::of))))
    }

    proptest! {
        #![proptest_config(config())]

        /// (1.12), (1.15): E·Eᵀ = I and Eᵀ·E = I within η; Eᵀ = E⁻¹.
        #[test]
        fn transpose_is_inverse(e in transform_t::<S, R>()) {
            let gram = r64((e * e.transpose()).to_rows());
            prop_assert_eq!(distance(gram, IDENTITY), e.orthonormality_error().f64());
            prop_assert!(distance(gram, IDENTITY) <= TOLERANCE);
            prop_assert!(distance(r64((e.transpose() * e).to_rows()), IDENTITY) <= TOLERANCE);
            prop_assert_eq!(e.inverse(), e.transpose());
            prop_assert_eq!(e.transpose().transpose(), e);
            prop_assert_eq!(e.transpose().to_tensor(), e.to_tensor().transpose());
            // The general inverse: cofactors / det. E⁻¹ = Eᵀ(E·Eᵀ)⁻¹ differs from
            // Eᵀ by ≤ √3 η; the cofactors (γ₂), det (≈ 3 ε) and the division
            // round by ≤ 5 ε: k = 5, c = 2.
            let inverse = e.to_tensor().try_inverse().unwrap();
            prop_assert_within!(
                distance(r64(inverse.to_rows()), r64(e.transpose().to_rows())), 5.0 * EPS + 2.0 * eta(e),
                "Tensor::try_inverse(E) = Eᵀ"
            );
        }

        /// The general inverse at any scale: k·E for a rotation E and k = 10^p,
        /// p from −300 to 300, has the inverse Eᵀ/k, to the same 5 ε + 2η
        /// relative (the scaled way divides by k twice more: 2 ε). Before, the
        /// determinant k³ over- or underflowed beyond |p| ≈ 102 and gave `None`.
        #[test]
        fn try_inverse_at_any_scale(e in transform_t::<S, R>(), p in -T::MAX_DECADE..=T::MAX_DECADE) {
            let k = 10f64.powi(p);
            let scaled = Tensor::<S, R, T>::from_rows(e.to_rows().map(|r| r.map(|x| T::of(x.f64() * k))));
            let inverse = scaled.try_inverse().unwrap();
            let back = r64(inverse.to_rows()).map(|r| r.map(|x| x * k));
            prop_assert_within!(
                distance(back, r64(e.transpose().to_rows())), 7.0 * EPS + 2.0 * eta(e),
                "Tensor::try_inverse(k E) = Eᵀ / k"
            );
        }

        /// (1.13): x̄^r = E^r_s·x̄^s and back, x̄^s = E^s_r·x̄^r.
        ///
        /// Eᵀ(E x) = x + (EᵀE − I) x: the second term ≤ √3 η|x|. Each product
        /// rounds by γ₃|x| per element, and the first one's error passes through
        /// Eᵀ as ≤ √3 γ₃|x|: (1.5 + 2.6) ε|x|. k = 5, c = 2.
        #[test]
        fn components_round_trip(e_sr in transform_t::<S, R>(), x_s in column_of::<S, T>()) {
            let e_rs = e_sr.transpose();
            let x_r: Column<R, T> = e_rs * x_s;
            let back: Column<S, T> = e_sr * x_r;
            prop_assert_within!(
                column_distance(back, x_s), (5.0 * EPS + 2.0 * eta(e_sr)) * x_s.norm().f64(),
                "E^s_r·(E^r_s·x̄^s) = x̄^s"
            );
            // A row changes base from the other side: x̲_s·E^s_r = x̲_r, exactly
            // [E^r_s·x̄^s]ᵀ (the same products, summed in the same order).
            prop_assert_eq!((x_s.transpose() * e_sr).transpose(), x_r);
        }

        /// (1.14): the columns of E^s_r are the unit vectors ē_{rj}^s of r in s,
        /// E^s_r·ē_j (exact: two of the three products are by zero); its rows
        /// are the unit vectors of s in r.
        #[test]
        fn columns_and_rows(e_sr in transform_t::<S, R>()) {
            let unit = [Column::<R, T>::e1(), Column::e2(), Column::e3()];
            for (j, e_j) in unit.into_iter().enumerate() {
                prop_assert_eq!(e_sr.column(j), e_sr * e_j);
                prop_assert_eq!(e_sr.row(j), e_j.retag::<S>().transpose() * e_sr);
                prop_assert_eq!(e_sr.row(j).transpose(), e_sr.transpose().column(j));
                prop_assert_eq!(e_sr.column(j), e_sr.to_tensor().column(j));
                // Unit length: |c|² = (EᵀE)_jj, so ||c| − 1| ≤ η/2 + 2 ε.
                let length = e_sr.column(j).norm().f64();
                prop_assert_within!((length - 1.0).abs(), 2.0 * EPS + eta(e_sr), "|ē_rj^s| = 1");
            }
            let columns = [e_sr.column(0), e_sr.column(1), e_sr.column(2)];
            prop_assert_eq!(Transform::<S, R, T>::try_from_columns(columns).unwrap(), e_sr);
            prop_assert_eq!(Tensor::from_columns(columns), e_sr.to_tensor());
            // Right-handed: ē_r1 × ē_r2 = ē_r3 within η and the cross product's
            // rounding (γ₂ per element).
            prop_assert_within!(
                column_distance(columns[0].cross(columns[1]), columns[2]), 2.0 * EPS + 3.0 * eta(e_sr),
                "ē_r1 × ē_r2 = ē_r3"
            );
        }

        /// Associativity, (E^s_r E^r_q) E^q_p = E^s_r (E^r_q E^q_p), and
        /// (E·E)·x̄ = E·(E·x̄).
        ///
        /// Both sides round the same exact product. Rows and columns are unit,
        /// so Σₖ|aᵢₖ||bₖⱼ| ≤ 1 (Cauchy–Schwarz): the first product errs by ≤ γ₃
        /// per element, which the second carries as ≤ √3 γ₃ (‖column‖₁ ≤ √3),
        /// and the second rounds by ≤ γ₃ itself: (1 + √3) γ₃ ≈ 4.1 ε per side,
        /// k = 9 for the difference. With a column x̄ the same count, in |x|.
        #[test]
        fn products_associate(
            e_sr in transform_t::<S, R>(),
            e_rq in transform_t::<R, Q>(),
            e_qp in transform_t::<Q, P>(),
            x_p in column_of::<P, T>(),
        ) {
            let left: Transform<S, P, T> = (e_sr * e_rq) * e_qp;
            let right: Transform<S, P, T> = e_sr * (e_rq * e_qp);
            prop_assert_within!(distance(r64(left.to_rows()), r64(right.to_rows())), 9.0 * EPS, "(EE)E = E(EE)");
            let e_sq = e_sr * e_rq;
            let x_q: Column<Q, T> = e_qp * x_p;
            prop_assert_within!(
                column_distance(e_sq * x_q, e_sr * (e_rq * x_q)), 9.0 * EPS * x_q.norm().f64(),
                "(EE)x = E(Ex)"
            );
        }

        /// The inverse of a composition, (E^s_r E^r_q)ᵀ = E^q_r E^r_s: exact,
        /// since (AB)ᵀᵢⱼ and (BᵀAᵀ)ᵢⱼ are the same products in the same order.
        #[test]
        fn inverse_of_a_composition(e_sr in transform_t::<S, R>(), e_rq in transform_t::<R, Q>()) {
            let e_qs: Transform<Q, S, T> = (e_sr * e_rq).transpose();
            prop_assert_eq!(e_qs, e_rq.transpose() * e_sr.transpose());
            prop_assert_eq!(e_qs, (e_sr * e_rq).inverse());
        }

        /// Change of base of a tensor, X^r_r = E^r_s·X^s_s·E^s_r: it preserves
        /// the trace and the determinant.
        ///
        /// Trace: tr(EᵀXE) = tr(X) + tr(X(EEᵀ − I)), the second term
        /// ≤ Σ|Xᵢⱼ|η ≤ 3η‖X‖_F; the two products round each diagonal element by
        /// ≤ 3γ₃‖X‖_F and the trace sums add ≤ 2√3 ε‖X‖_F: k = 16, c = 3.
        /// Determinant: det(EᵀXE) = det X det²E, |det²E − 1| ≤ 3η; the rounded
        /// elements (≤ 4.5 ε‖X‖_F each) move det by ≤ ‖adj X‖_F‖ΔX‖_F
        /// ≤ 7.8 ε‖X‖³_F, and each det rounds by ≤ 3 ε‖X‖³_F: k = 16, c = 3.
        #[test]
        fn tensor_changes_base(e_sr in transform_t::<S, R>(), x_ss in tensor_t::<S, S>()) {
            let e_rs = e_sr.transpose();
            let x_rr: Tensor<R, R, T> = e_rs * x_ss * e_sr;
            // Either grouping is the same product of three: as for
            // `products_associate`, Σ|eᵢₖ||xₖₗ||eₗⱼ| ≤ ‖X‖_F and each side rounds
            // by ≤ 2γ₃‖X‖_F: k = 6.
            let f = frobenius(r64(x_ss.to_rows()));
            prop_assert_within!(
                distance(r64(x_rr.to_rows()), r64((e_rs * (x_ss * e_sr)).to_rows())), 6.0 * EPS * f,
                "(E X) E = E (X E)"
            );
            prop_assert_within!(
                (x_rr.trace().f64() - x_ss.trace().f64()).abs(), (16.0 * EPS + 3.0 * eta(e_sr)) * f,
                "tr X^r_r = tr X^s_s"
            );
            prop_assert_within!(
                (x_rr.determinant().f64() - x_ss.determinant().f64()).abs(),
                (16.0 * EPS + 3.0 * eta(e_sr)) * f * f * f,
                "det X^r_r = det X^s_s"
            );
            // And it goes back: E^s_r·X^r_r·E^r_s = X^s_s, within η (twice) and
            // rounding (twice the above).
            let back: Tensor<S, S, T> = e_sr * x_rr * e_rs;
            prop_assert_within!(
                distance(r64(back.to_rows()), r64(x_ss.to_rows())), (22.0 * EPS + 6.0 * eta(e_sr)) * f,
                "X^s_s round trip"
            );
        }

        /// The dyad changes base consistently:
        /// E^r_s·(x̄^s ∘ ū^s)·E^s_r = x̄^r ∘ ū^r, x̄^r = E^r_s·x̄^s.
        ///
        /// In exact arithmetic both sides are (E x)(E u)ᵀ, whatever η. Left:
        /// xᵢuⱼ within ε/2 and two products each within γ₃ (carried with factors
        /// ≤ √3): ≤ 6 ε|x||u|. Right: E x, E u within γ₃|x|, γ₃|u| per element,
        /// their product within ε/2: 3.5 ε|x||u|. k = 10.
        #[test]
        fn dyad_changes_base(e_sr in transform_t::<S, R>(), x_s in column_of::<S, T>(), u_s in column_of::<S, T>()) {
            let e_rs = e_sr.transpose();
            let lhs: Tensor<R, R, T> = e_rs * (x_s * u_s.transpose()) * e_sr;
            let rhs: Tensor<R, R, T> = (e_rs * x_s) * (e_rs * u_s).transpose();
            prop_assert_within!(
                distance(r64(lhs.to_rows()), r64(rhs.to_rows())), 10.0 * EPS * x_s.norm().f64() * u_s.norm().f64(),
                "E^r_s (x ∘ u) E^s_r = x^r ∘ u^r"
            );
        }

        /// E preserves lengths and scalar products: the length of a vector is
        /// its own, ‖x⃗‖ = x (1.4a), the same from its elements in any base.
        ///
        /// |Ex|² = |x|² + xᵀ(EᵀE − I)x, so ||Ex| − |x|| ≤ 1.5 η|x|; the product
        /// rounds by ≤ √3 γ₃|x| and the norm by 1.25 ε|x|: k = 4, c = 2.
        /// (Ex)·(Eu) = x·u + xᵀ(EᵀE − I)u, ≤ 3η|x||u|; E x and E u round by
        /// √3 γ₃ (2.6 ε) each, and both dot products by γ₃: k = 9, c = 3.
        #[test]
        fn transform_preserves_lengths_and_angles(
            e_sr in transform_t::<S, R>(),
            x_r in column_of::<R, T>(),
            u_r in column_of::<R, T>(),
        ) {
            let (x_s, u_s) = (e_sr * x_r, e_sr * u_r);
            let (nx, nu) = (x_r.norm().f64(), u_r.norm().f64());
            let bound = (4.0 * EPS + 2.0 * eta(e_sr)) * nx;
            prop_assert_within!((x_s.norm().f64() - nx).abs(), bound, "|E x| = |x|");
            prop_assert_within!(
                (x_s.dot(u_s).f64() - x_r.dot(u_r).f64()).abs(), (9.0 * EPS + 3.0 * eta(e_sr)) * nx * nu,
                "(E x)·(E u) = x·u"
            );
            // The cross product turns with the base (det E = 1):
            // E(x × u) = (Ex) × (Eu), within η and rounding (k = 12, c = 6).
            prop_assert_within!(
                column_distance(e_sr * x_r.cross(u_r), x_s.cross(u_s)),
                (12.0 * EPS + 6.0 * eta(e_sr)) * nx * nu,
                "E(x × u) = (Ex) × (Eu)"
            );
        }
    }

    // ---------------------------------------------------------------------------
    // (1.16)–(1.22): rotations
    // ---------------------------------------------------------------------------

    proptest! {
        #![proptest_config(config())]

        /// (1.20): R^r_r = E^r_s·R^s_s·E^s_r is what `expressed_in` computes
        /// (exactly: the same products), and it acts on x̄^r as R̄ acts on x̄^s.
        ///
        /// R^r x^r = E R Eᵀ E x = E R x + E R (EᵀE − I) x: ≤ √3 η|x| from η,
        /// and five products each rounding by ≤ √3 γ₃|x|: k = 13, c = 2.
        #[test]
        fn expressed_in_is_1_20(
            r_ss in rotation_t::<S>(),
            e_rs in transform_t::<R, S>(),
            x_s in column_of::<S, T>(),
        ) {
            let r_rr: Rotation<R, T> = r_ss.expressed_in(e_rs);
            let by_hand: Tensor<R, R, T> = e_rs * r_ss.to_tensor() * e_rs.transpose();
            prop_assert_eq!(r_rr.to_tensor(), by_hand);
            let x_r = e_rs * x_s;
            prop_assert_within!(
                column_distance(r_rr * x_r, e_rs * (r_ss * x_s)),
                (13.0 * EPS + 2.0 * eta(e_rs)) * x_s.norm().f64(),
                "R^r_r x^r = E^r_s R^s_s x^s"
            );
            // In the same base (E = I) it is the same rotation, exactly.
            prop_assert_eq!(r_ss.expressed_in(Transform::<S, S, T>::identity()), r_ss);
            // The rotated matrix is still a rotation: η grows by ≤ 2η_E + rounding.
            prop_assert!(r_rr.orthonormality_error().f64() <= 3.0 * TOLERANCE);
        }

        /// (1.20) for the base r that R̄ turns s into, E^s_r = R̄ (1.21): there
        /// R^r_r = E^r_s R̄ E^s_r = R̄ᵀ R̄ R̄ = R̄, the numbers `in_rotated_base`
        /// gives. R̄ᵀR̄R̄ − R̄ = (R̄ᵀR̄ − I)R̄ ≤ √3 η, and two products round by
        /// ≤ 5.2 ε: k = 6, c = 2.
        #[test]
        fn in_rotated_base_is_expressed_in(r_ss in rotation_t::<S>()) {
            let e_sr = Transform::<S, R, T>::from_rotation(r_ss);
            prop_assert_eq!(e_sr.to_rows(), r_ss.to_rows());
            prop_assert_eq!(e_sr.to_rotation(), r_ss);
            let tagged: Rotation<R, T> = r_ss.in_rotated_base();
            prop_assert_eq!(tagged.to_rows(), r_ss.to_rows());
            let computed: Rotation<R, T> = r_ss.expressed_in(e_sr.transpose());
            prop_assert_within!(
                distance(r64(computed.to_rows()), r64(tagged.to_rows())),
                6.0 * EPS + 2.0 * eta(e_sr),
                "E^r_s R̄ E^s_r = R̄"
            );
        }

        /// (1.19): x̄_R^s = R̄·x̄^s = E^s_r·x̄_R^r, with E^s_r = R̄ (1.21) and
        /// x̄_R^r = x̄^s in numbers (the vector is fixed in the turning base).
        /// Exact: the same numbers through the same product.
        #[test]
        fn active_and_passive_1_19(r_ss in rotation_t::<S>(), x_s in column_of::<S, T>()) {
            let e_sr = Transform::<S, R, T>::from_rotation(r_ss);
            let x_rot_s = r_ss * x_s;
            let x_rot_r: Column<R, T> = x_s.retag();
            prop_assert_eq!(x_rot_s, e_sr * x_rot_r);
            // And back: E^r_s·x̄_R^s = R̄ᵀR̄ x̄^s = x̄^s (k = 5, c = 2 as for
            // `components_round_trip`).
            prop_assert_within!(
                column_distance(e_sr.transpose() * x_rot_s, x_rot_r),
                (5.0 * EPS + 2.0 * eta(e_sr)) * x_s.norm().f64(),
                "E^r_s x̄_R^s = x̄_R^r"
            );
        }

        /// Composition (2.16) and inverse (1.22) of rotations: (R̄₂R̄₁)x̄ =
        /// R̄₂(R̄₁x̄) (k = 9 as for `products_associate`), and
        /// (R̄₂R̄₁)⁻¹ = R̄₁⁻¹R̄₂⁻¹ exactly.
        #[test]
        fn rotations_compose_and_invert(
            r1 in rotation_t::<S>(),
            r2 in rotation_t::<S>(),
            x in column_of::<S, T>(),
        ) {
            let r = r2 * r1;
            prop_assert_within!(
                column_distance(r * x, r2 * (r1 * x)), 9.0 * EPS * x.norm().f64(), "(R̄₂R̄₁)x = R̄₂(R̄₁x)"
            );
            prop_assert_eq!(r.inverse(), r1.inverse() * r2.inverse());
            // R̄⁻¹ = R̄ᵀ (1.22) holds by construction here (`inverse` is the
            // transpose); `tests/rotations.rs` checks it against the general
            // inverse, which knows nothing of rotations.
            let eta1 = eta(Transform::<S, S, T>::from_rotation(r1));
            prop_assert!(distance(r64((r1.inverse() * r1).to_rows()), IDENTITY) <= eta1);
            prop_assert_within!(
                column_distance(r1.inverse() * (r1 * x), x), (5.0 * EPS + 2.0 * eta1) * x.norm().f64(),
                "R̄⁻¹R̄x = x"
            );
            // Composition is not commutative (2.18), but both orders are rotations.
            prop_assert!(Rotation::<S, T>::try_from_rows((r1 * r2).to_rows()).is_ok());
            // A rotation preserves lengths (as E does).
            let bound = (4.0 * EPS + 2.0 * eta1) * x.norm().f64();
            prop_assert_within!(((r1 * x).norm().f64() - x.norm().f64()).abs(), bound, "|R̄x| = |x|");
        }
    }
}

// ---------------------------------------------------------------------------
// orthonormalize: the nearest rotation
// ---------------------------------------------------------------------------

/// Uniform noise in [-δ, δ] on each element.
fn noise(delta: f64) -> impl Strategy<Value = Rows> {
    prop::array::uniform3(prop::array::uniform3(-delta..=delta))
}

// orthonormalize for f32 and f64, from one body: Q, N and H in f64, M
// rounded to T.
common::for_f32_and_f64! {
    orthonormalize;

    const EPS: f64 = <T as TestScalar>::EPS;

    /// The shared strategies' rotation rows, rounded to T.
    fn rows_t() -> impl Strategy<Value = [[T; 3]; 3]> {
        rotation_rows().prop_map(|rows| rows.map(|r| r.map(T::of)))
    }

    proptest! {
        #![proptest_config(config())]

        /// A rotation Q plus noise N of size δ = 1e-6 or 1e-3 is repaired: the
        /// result passes `try_from_rows` and lies within ‖N‖_F of Q. (To first
        /// order the polar factor of Q + N is Q(I + skew(QᵀN)), and
        /// ‖skew(A)‖_F ≤ ‖A‖_F; allow 10‖N‖²_F for the second order.) It is
        /// nearer to M than Q and than rotations near either.
        #[test]
        fn orthonormalize_repairs_noise(
            q in rotation_rows(),
            delta in prop_oneof![Just(1e-6), Just(1e-3)],
            n in prop::array::uniform3(prop::array::uniform3(-1.0..=1.0f64)),
            turn in small_rotation_rows(),
        ) {
            let n = n.map(|row| row.map(|x| x * delta));
            let m: Rows = core::array::from_fn(|i| core::array::from_fn(|j| q[i][j] + n[i][j]));
            // M in T: its rounding (half an ulp of T per element) is part of N.
            let m_t = m.map(|r| r.map(T::of));
            let m = r64(m_t);
            let o = Transform::<S, R, T>::try_orthonormalize(m_t);
            prop_assert!(o.is_ok(), "{:?}", o);
            let o_t = o.unwrap().to_rows();
            prop_assert!(Transform::<S, R, T>::try_from_rows(o_t).is_ok());
            prop_assert!(Rotation::<S, T>::try_from_rows(o_t).is_ok());
            let o = r64(o_t);
            let nf = frobenius(n);
            let bound = nf + 10.0 * nf * nf + 16.0 * EPS;
            prop_assert_within!(frobenius_distance(o, q), bound, "‖O − Q‖_F ≤ ‖N‖_F");
            // The nearest: no other rotation tried is nearer to M (to within the
            // rounding of the norms, 8 ε·‖M‖_F).
            let d = frobenius_distance(o, m);
            let slack = 8.0 * EPS * frobenius(m);
            for other in [q, mul(o, turn), mul(turn, o), mul(q, turn)] {
                prop_assert!(d <= frobenius_distance(other, m) + slack,
                    "‖O − M‖ = {:e} > ‖P − M‖ = {:e}", d, frobenius_distance(other, m));
            }
            // The same for a Rotation.
            prop_assert_eq!(Rotation::<S, T>::try_orthonormalize(m_t).unwrap().to_rows(), o_t);
        }

        /// On a rotation it changes elements by at most about its own η (the
        /// nearest exact rotation is that close) plus a few ε; and it is
        /// idempotent on its own result.
        #[test]
        fn orthonormalize_is_idempotent(q in rows_t()) {
            let eta = eta(Transform::<S, S, T>::try_from_rows(q).unwrap());
            let o = Transform::<S, R, T>::try_orthonormalize(q).unwrap();
            prop_assert_within!(distance(r64(o.to_rows()), r64(q)), 4.0 * EPS + eta, "orthonormalize(Q) = Q");
            let eta_o = o.orthonormality_error().f64();
            prop_assert!(eta_o <= 4.0 * EPS, "η = {} ε", eta_o / EPS);
            let oo = Transform::<S, R, T>::try_orthonormalize(o.to_rows()).unwrap();
            prop_assert_within!(distance(r64(oo.to_rows()), r64(o.to_rows())), 4.0 * EPS, "orthonormalize twice");
        }

        /// Far from orthonormal: M = Q·H with H symmetric positive definite (the
        /// polar decomposition) gives back Q. H = U diag(d) Uᵀ with d in
        /// [0.1, 10]; the polar factor's condition is about (d_max + d_min)/
        /// (d_i + d_j) ≤ 100, so allow 64 ε plus η of Q and U.
        #[test]
        fn orthonormalize_polar_factor(
            q in rotation_rows(),
            u in rotation_rows(),
            d in prop::array::uniform3(0.1..=10.0f64),
        ) {
            let diag = [[d[0], 0.0, 0.0], [0.0, d[1], 0.0], [0.0, 0.0, d[2]]];
            let ut: Rows = core::array::from_fn(|i| core::array::from_fn(|j| u[j][i]));
            let h = mul(mul(u, diag), ut);
            let m = mul(q, h).map(|r| r.map(T::of));
            let o = Transform::<S, R, T>::try_orthonormalize(m).unwrap();
            let eta = eta(Transform::<S, S>::try_from_rows(q).unwrap())
                + eta(Transform::<S, S>::try_from_rows(u).unwrap());
            let bound = 64.0 * EPS + 16.0 * eta;
            prop_assert_within!(distance(r64(o.to_rows()), q), bound, "polar factor of Q·H");
        }
    }
}

#[test]
fn orthonormalize_diagonal_gives_identity() {
    for d in [
        [1.0, 2.0, 3.0],
        [3.0, 2.0, 1.0],
        [1e-3, 1.0, 1e3],
        [1e-6, 1e-6, 1e-6],
        [1e6, 1e6, 2e6],
    ] {
        let m = [[d[0], 0.0, 0.0], [0.0, d[1], 0.0], [0.0, 0.0, d[2]]];
        let o = Transform::<S, R>::try_orthonormalize(m).unwrap();
        assert!(
            distance(o.to_rows(), IDENTITY) <= 4.0 * EPS,
            "{d:?} -> {:?}",
            o.to_rows()
        );
    }
    // Any exact rotation comes back within a few ε (24 signed permutations).
    for q in exact_rotations() {
        let o = Transform::<S, R>::try_orthonormalize(q).unwrap();
        assert!(
            distance(o.to_rows(), q) <= 2.0 * EPS,
            "{q:?} -> {:?}",
            o.to_rows()
        );
        // diag(1, 2, 3)·Q has polar factor Q... only if Q commutes; use Q·diag.
        let m = mul(q, [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]);
        let o = Rotation::<S>::try_orthonormalize(m).unwrap();
        assert!(
            distance(o.to_rows(), q) <= 4.0 * EPS,
            "{q:?} -> {:?}",
            o.to_rows()
        );
    }
}

fn scaled(m: Rows, k: f64) -> Rows {
    m.map(|row| row.map(|x| x * k))
}

/// The polar factor does not depend on the scale, nor on how unequal the
/// singular values are, as long as det M is positive beyond its rounding:
/// k·E for k from the smallest subnormal to the largest finite number, and
/// diag(1, 1, d) or diag(d, 1, 1) for any normal d > 0 (below 10¹⁵⁴: above,
/// the two small singular values' product, relative to the largest,
/// underflows), come back as E.
#[test]
fn orthonormalize_at_any_scale_and_conditioning() {
    let q = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    for k in [
        5e-324,
        1e-310,
        f64::MIN_POSITIVE,
        1e-200,
        1e-108,
        1e103,
        1e200,
        f64::MAX,
    ] {
        let o = Transform::<S, R>::try_orthonormalize(scaled(q, k)).unwrap();
        assert_eq!(o.to_rows(), q, "{k}");
        let o = Rotation::<S>::try_orthonormalize(scaled(IDENTITY, k)).unwrap();
        assert_eq!(o.to_rows(), IDENTITY, "{k}");
    }
    for d in [1e8, 1e16, 1e150, 1e-16, 1e-20, 1e-300, f64::MIN_POSITIVE] {
        for i in 0..3 {
            let mut m = IDENTITY;
            m[i][i] = d;
            let o = Transform::<S, R>::try_orthonormalize(m).unwrap();
            assert!(
                distance(o.to_rows(), IDENTITY) <= 2.0 * EPS,
                "{d} at {i}: {:?}",
                o.to_rows()
            );
        }
    }
    // A rotation with one row stretched by 10⁸: the polar factor is not the
    // rotation (the stretch is not symmetric about it), but it is a rotation,
    // and diag(1e8, 1, 1)·Q gives Q back.
    let stretched = mul([[1e8, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], q);
    let o = Transform::<S, R>::try_orthonormalize(stretched).unwrap();
    assert!(distance(o.to_rows(), q) <= 2.0 * EPS, "{:?}", o.to_rows());
    assert!(o.orthonormality_error() <= 2.0 * EPS);
}

/// `try_inverse`: exact cases, and `None` for what has no inverse.
#[test]
fn try_inverse_exact_cases_and_refusals() {
    let t = |rows: Rows| Tensor::<S, R>::from_rows(rows);
    let diag = |a: f64, b: f64, c: f64| [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]];
    assert_eq!(
        t(diag(2.0, 4.0, 8.0)).try_inverse().unwrap().to_rows(),
        diag(0.5, 0.25, 0.125)
    );
    for k in [1e-110, 1e110, 1e-300, 1e300, f64::MIN_POSITIVE] {
        assert_eq!(
            t(diag(k, k, k)).try_inverse().unwrap().to_rows(),
            diag(1.0 / k, 1.0 / k, 1.0 / k),
            "{k}"
        );
    }
    // diag(1, 1, 10³⁰⁰)⁻¹ = diag(1, 1, 10⁻³⁰⁰); diag(1e-300, 1, 1) has an
    // inverse element of 10³⁰⁰.
    assert_eq!(
        t(diag(1.0, 1.0, 1e300)).try_inverse().unwrap().to_rows(),
        diag(1.0, 1.0, 1e-300)
    );
    assert_eq!(
        t(diag(1e-300, 1.0, 1.0)).try_inverse().unwrap().to_rows(),
        diag(1.0 / 1e-300, 1.0, 1.0)
    );
    // No inverse: singular, zero, NaN, infinite, or an inverse beyond the range.
    assert!(t([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]])
        .try_inverse()
        .is_none());
    assert!(t([[0.0; 3]; 3]).try_inverse().is_none());
    assert!(t(diag(f64::NAN, 1.0, 1.0)).try_inverse().is_none());
    assert!(t(diag(f64::INFINITY, 1.0, 1.0)).try_inverse().is_none());
    assert!(t(diag(5e-324, 1.0, 1.0)).try_inverse().is_none());
}

#[test]
fn orthonormalize_rejects_degenerate_matrices() {
    let singular = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]];
    let rank_one = [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [-1.0, -2.0, -3.0]];
    let reflection = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    // Singular in exact arithmetic; det rounds to +1.7e-17, a sign that is
    // noise next to the magnitudes of the six products (about 0.5).
    let singular_in_rounding = [[0.1, 0.2, 0.3], [0.4, 0.5, 0.6], [0.7, 0.8, 0.9]];
    for (m, det) in [
        (singular, 0.0),
        (rank_one, 0.0),
        (reflection, -1.0),
        ([[0.0; 3]; 3], 0.0),
        (singular_in_rounding, 1.734723475976807e-17),
        (scaled(reflection, 1e300), -f64::INFINITY),
        (scaled(singular_in_rounding, 1e-200), 0.0),
        // Relative to its largest element det is 10⁻⁶⁰⁰: no orientation in
        // range, and the error gives det M as computed.
        ([[1e300, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], 1e300),
    ] {
        assert_eq!(
            Transform::<S, R>::try_orthonormalize(m),
            Err(RotationMatrixError::Degenerate { determinant: det }),
            "{m:?}"
        );
        assert_eq!(
            Rotation::<S>::try_orthonormalize(m),
            Err(RotationMatrixError::Degenerate { determinant: det }),
            "{m:?}"
        );
    }
    for bad in [f64::NAN, f64::INFINITY] {
        for (i, j) in [(0, 0), (1, 2), (2, 1)] {
            let mut m = IDENTITY;
            m[i][j] = bad;
            assert_eq!(
                Transform::<S, R>::try_orthonormalize(m),
                Err(RotationMatrixError::NotFinite { row: i, column: j })
            );
        }
    }
}

proptest! {
    #![proptest_config(config())]

    /// A random reflection (a rotation with one row negated), however
    /// perturbed, has no rotation near it: `Degenerate` with det ≈ −1.
    #[test]
    fn orthonormalize_rejects_reflections(q in rotation_rows(), i in 0..3usize, n in noise(1e-3)) {
        let mut m: Rows = core::array::from_fn(|r| core::array::from_fn(|c| q[r][c] + n[r][c]));
        m[i] = m[i].map(|x| -x);
        match Transform::<S, R>::try_orthonormalize(m) {
            Err(RotationMatrixError::Degenerate { determinant }) => {
                prop_assert!((determinant + 1.0).abs() < 1e-2, "{}", determinant);
            }
            other => prop_assert!(false, "expected Degenerate, got {:?}", other),
        }
    }
}

#[test]
fn transform_defaults_to_the_identity() {
    assert_eq!(Transform::<S, R>::default(), Transform::identity());
    assert_eq!(Transform::<S, R>::default().to_rows(), IDENTITY);
}

/// A NaN tolerance accepts nothing, and a tolerance of 1 accepts a
/// reflection, as `try_from_rows_within` warns.
#[test]
fn try_from_rows_within_takes_the_tolerance_at_its_word() {
    assert!(matches!(
        Transform::<S, R>::try_from_rows_within(IDENTITY, f64::NAN),
        Err(RotationMatrixError::NotOrthonormal { .. })
    ));
    let reflection = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    assert!(Transform::<S, R>::try_from_rows_within(reflection, 1.0).is_ok());
    assert!(Transform::<S, R>::try_from_rows(reflection).is_err());
}

/// `apply_to_columns_fused` and `apply_to_columns` against the exact
/// products (double-double): each element within γ₃ Σⱼ|E_ij x_j|, about
/// 1.5 ε of it (the plain dot product rounds five times, the fused one
/// three, and no term of either more than three times, the fused one's
/// second and third terms fewer: its bound is the smaller). Built for
/// x86-64-v3 (CI does) the fused path has FMA: measured 1.35 ε against
/// the plain 1.37 ε of Σ|E x| there.
#[test]
fn fused_and_plain_batches_are_within_their_bound_of_the_exact_products() {
    use common::double_double::Dd;
    use hassenpflug::batch::Columns;
    let config = ProptestConfig {
        failure_persistence: None,
        ..ProptestConfig::with_cases(CASES)
    };
    let strategy = (
        rotation_rows(),
        prop::array::uniform32(prop::array::uniform3(wide())),
    );
    let mut runner = TestRunner::new(config);
    let (worst_fused, worst_plain) = (RefCell::new(0.0f64), RefCell::new(0.0f64));
    runner
        .run(&strategy, |(rows, xs)| {
            let e = Transform::<S, R>::try_from_rows(rows).unwrap();
            let columns = xs.map(Column::<R>::from_array);
            let input = Columns::from_columns(&columns);
            let (mut fused, mut plain) = (Columns::<S, 32>::default(), Columns::<S, 32>::default());
            e.apply_to_columns_fused(&input, &mut fused);
            e.apply_to_columns(&input, &mut plain);
            for (i, x) in xs.iter().enumerate() {
                for (k, row) in rows.iter().enumerate() {
                    let exact =
                        (0..3).fold(Dd::from(0.0), |s, j| s + Dd::from(row[j]) * Dd::from(x[j]));
                    let size: f64 = (0..3).map(|j| (row[j] * x[j]).abs()).sum();
                    // γ₃ = 3u/(1 − 3u), u = ε/2, and the rounding of the sum of sizes.
                    let gamma3 = 1.5 * EPS / (1.0 - 1.5 * EPS);
                    let bound = gamma3 * size * (1.0 + 4.0 * EPS);
                    let (f, p) = (fused.column(i).to_array()[k], plain.column(i).to_array()[k]);
                    let (df, dp) = (
                        (Dd::from(f) - exact).abs().to_f64(),
                        (Dd::from(p) - exact).abs().to_f64(),
                    );
                    prop_assert!(df <= bound, "fused: {df:e} > {bound:e}");
                    prop_assert!(dp <= bound, "plain: {dp:e} > {bound:e}");
                    if size > 0.0 {
                        let mut w = worst_fused.borrow_mut();
                        *w = w.max(df / (EPS * size));
                        let mut w = worst_plain.borrow_mut();
                        *w = w.max(dp / (EPS * size));
                    }
                }
            }
            Ok(())
        })
        .unwrap();
    println!(
        "batch of E x̄ against the exact products: fused {:.3} ε Σ|E x|, plain {:.3} ε Σ|E x|",
        worst_fused.borrow(),
        worst_plain.borrow()
    );
}

/// The same answer at every power-of-two scale (issue 29): for a matrix
/// with subnormal elements, M and 2⁶⁰·M differed by one ulp, because the
/// scaling to unit size rounded twice on the way into the subnormals. Now
/// it rounds once, and 2ʲ·M gives the bits of M for j from −60 to 60.
#[test]
fn try_orthonormalize_is_the_same_at_every_power_of_two_scale() {
    let m = [
        [
            0.002567166349202903,
            -1.7276011106392665e-230,
            5.747823641813589e-293,
        ],
        [3.5e-323, 2.7853e-319, 5.159217418032826e-56],
        [-20.400310900023612, 0.0, 0.0],
    ];
    let at_one = Transform::<S, R>::try_orthonormalize(m).unwrap().to_rows();
    for j in -60..=60 {
        let scale = 2f64.powi(j);
        let scaled = m.map(|row| row.map(|x| x * scale));
        if scaled
            .iter()
            .flatten()
            .zip(m.iter().flatten())
            .any(|(a, b)| a / scale != *b)
        {
            // 2ʲ·M itself rounded (its subnormals lost bits): not the same matrix.
            continue;
        }
        let rows = Transform::<S, R>::try_orthonormalize(scaled)
            .unwrap()
            .to_rows();
        assert_eq!(
            rows.map(|r| r.map(f64::to_bits)),
            at_one.map(|r| r.map(f64::to_bits)),
            "2^{j}·M"
        );
    }
}

/// The direction in which M is well determined is kept (issue 29): M is
/// nearly of rank one, its third column dominating by 10³⁸ and its second
/// nearly parallel to it, so M's third column normalised is where the polar
/// factor takes ē₃. The plain 2×2 minors of the two nearly parallel
/// columns cancelled to an absolute error that tilted that direction by
/// 1.4·10⁻³ rad; compensated minors keep it within 2 ε.
#[test]
fn try_orthonormalize_keeps_the_well_determined_direction() {
    let m = [
        [
            3.7188100610756466e-287,
            1940865.8828446772,
            -3.695159197923943e44,
        ],
        [
            1.110813900183484e-148,
            1940865.88284467,
            -3.695159197923943e44,
        ],
        [
            -1.8556458765401154e-9,
            -326705.7313811022,
            6.220057238359739e43,
        ],
    ];
    let q = Transform::<S, R>::try_orthonormalize(m).unwrap();
    let third = Column::<S>::new(m[0][2], m[1][2], m[2][2])
        .try_normalize()
        .unwrap();
    let off = (q.column(2) - third).norm();
    assert!(off <= 2.0 * f64::EPSILON, "{off:e}");
}
