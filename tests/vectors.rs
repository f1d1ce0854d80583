//! Section 1.1 of the paper, (1.1)–(1.10): columns, rows, the scalar, dyadic
//! and vector products, the cross-product tensor x̃ and its identities (1.9).
//!
//! Every floating-point property has a tolerance in multiples of
//! ε = `f64::EPSILON`, scaled by the magnitudes of its operands, with the
//! reasoning behind the multiple next to it. The error analysis uses the
//! standard bound for a computed n-term dot product,
//! |fl(a·b) − a·b| ≤ γₙ Σ|aᵢ||bᵢ| with γₙ ≈ n·ε/2, so γ₂ ≈ ε and γ₃ ≈ 1.5 ε,
//! and Σ|aᵢ||bᵢ| ≤ ‖a‖‖b‖ (Cauchy–Schwarz).
//!
//! Elements are generated over sixteen decades: O(1), a common scale
//! 10^[-8, 8], and each element in its own decade 10^[-8, 8].

use core::mem::size_of;

use approx::{assert_relative_eq, assert_ulps_eq, relative_eq, ulps_eq};
use hassenpflug_test_support as common;

use common::strategies::wide;
use hassenpflug::{Column, NormalizeError, Rotation, Row, Tensor, Transform};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

hassenpflug::frame! {
    /// A base s.
    pub S = "s";
    /// Another base r.
    pub R = "r";
}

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
// Strategies and helpers
// ---------------------------------------------------------------------------

/// Fails the case unless `difference ≤ bound`, and says by how much in
/// units of `scale` · ε.
macro_rules! prop_assert_within {
    ($difference:expr, $k:expr, $scale:expr, $what:literal) => {{
        let (difference, k, scale): (f64, f64, f64) = ($difference, $k, $scale);
        let bound = k * EPS * scale;
        prop_assert!(
            difference <= bound,
            "{}: |Δ| = {:e} = {:.2} ε·scale, allowed {} ε·scale (scale {:e})",
            $what,
            difference,
            difference / (EPS * scale),
            k,
            scale
        );
    }};
}

// ---------------------------------------------------------------------------
// (1.9): the identities of the cross-product tensor
// ---------------------------------------------------------------------------

// One body for f32 and f64: every bound is in ε of the scalar the test
// runs in.
common::for_f32_and_f64! {
    tilde;

    use common::scalar::{column_distance, column_of, tensor_distance, unit_column_of, TestScalar};

    const EPS: f64 = <T as TestScalar>::EPS;

    proptest! {
        #![proptest_config(config())]

        /// [x̃]ᵀ = −x̃: exact, since negation is exact and x̃ only moves elements.
        #[test]
        fn tilde_is_skew_symmetric(x in column_of::<S, T>()) {
            prop_assert_eq!(x.tilde().transpose(), -x.tilde());
            prop_assert_eq!(x.tilde().skew_part(), x.tilde());
            prop_assert_eq!(x.tilde().symmetric_part(), Tensor::zero());
        }

        /// x̃·ū = −ũ·x̄ (x × u = −u × x).
        ///
        /// Each element is a two-term difference, so each side is within
        /// γ₂|x||u| ≈ ε|x||u| of the exact value: k = 2. (In IEEE arithmetic the
        /// two roundings are in fact mirror images and the sides agree exactly.)
        #[test]
        fn tilde_product_anticommutes(x in column_of::<S, T>(), u in column_of::<S, T>()) {
            let scale = x.norm().f64() * u.norm().f64();
            prop_assert_within!(column_distance(x.tilde() * u, -(u.tilde() * x)), 2.0, scale, "x̃ū = −ũx̄");
        }

        /// (x̃ū)~ = x̃ũ − ũx̃: the tilde of x × u is the commutator.
        ///
        /// Left: each element of x × u within γ₂|x||u| ≈ ε|x||u|. Right: each
        /// element of x̃ũ is a 3-term dot product of a row of x̃ and a column of
        /// ũ (norms ≤ |x|, |u|), within γ₃|x||u| ≈ 1.5 ε|x||u|; two of them and
        /// the subtraction (≤ ε|x||u|) give 4 ε|x||u|. Total k = 5; allow 6.
        #[test]
        fn tilde_of_cross_is_commutator(x in column_of::<S, T>(), u in column_of::<S, T>()) {
            let scale = x.norm().f64() * u.norm().f64();
            let lhs = x.cross(u).tilde();
            let rhs = x.tilde() * u.tilde() - u.tilde() * x.tilde();
            prop_assert_within!(tensor_distance(lhs, rhs), 6.0, scale, "(x̃ū)~ = x̃ũ − ũx̃");
        }

        /// (x̄ + ū)~ = x̃ + ũ: exact, both sides round the same sums ±(xᵢ + uᵢ).
        #[test]
        fn tilde_is_additive(x in column_of::<S, T>(), u in column_of::<S, T>()) {
            prop_assert_eq!((x + u).tilde(), x.tilde() + u.tilde());
            prop_assert_eq!((x - u).tilde(), x.tilde() - u.tilde());
        }

        /// x̃² = x̄·x̲ − x²I.
        ///
        /// Left: 3-term dot products of vectors of norm ≤ |x|: γ₃|x|² = 1.5 ε|x|².
        /// Right: xᵢxⱼ rounds by ε/2·|x|², x² by γ₃|x|², and the subtraction by
        /// ≤ ε|x|²: 3 ε|x|². Total k = 4.5; allow 6.
        #[test]
        fn tilde_squared(x in column_of::<S, T>()) {
            let scale = x.norm_squared().f64();
            let lhs = x.tilde() * x.tilde();
            let rhs = x * x.transpose() - Tensor::identity() * x.norm_squared();
            prop_assert_within!(tensor_distance(lhs, rhs), 6.0, scale, "x̃² = x̄x̲ − x²I");
            prop_assert_within!(tensor_distance(x.tilde().powi(2), rhs), 6.0, scale, "powi(2)");
        }

        /// x̃³ = −x²x̃.
        ///
        /// Left: two 3×3 products; each adds γ₃ times |x̃||x̃||x̃|, whose elements
        /// are ≤ ‖|x̃|‖₂³ ≤ (√2|x|)³ (‖|x̃|‖_F = √2|x|): 2·1.5·2.83 ≈ 8.5 ε|x|³.
        /// Right: x² within γ₃, the product within ε/2: 2 ε|x|³. Total k ≈ 10.5;
        /// allow 12 (observed ≤ 2).
        #[test]
        fn tilde_cubed(x in column_of::<S, T>()) {
            let scale = x.norm_squared().f64() * x.norm().f64();
            let rhs = x.tilde() * -x.norm_squared();
            let lhs = x.tilde() * x.tilde() * x.tilde();
            prop_assert_within!(tensor_distance(lhs, rhs), 12.0, scale, "x̃³ = −x²x̃");
            prop_assert_within!(tensor_distance(x.tilde().powi(3), rhs), 12.0, scale, "powi(3)");
        }

        /// For a unit x̄: x̃^{2n} = (−1)^{n−1} x̃² and x̃^{2n−1} = (−1)^{n−1} x̃,
        /// n = 1..6 (the Errata: these powers hold for a unit vector).
        ///
        /// ‖x̃‖₂ = |x| = 1, so the powers neither grow nor shrink and the
        /// rounding error of x̃^m grows linearly with m: each of the products of
        /// `powi` adds at most a few ε, and a normalised column has
        /// |x² − 1| ≤ 2 ε, which x̃^m carries about m/2 times. k = 4m
        /// (observed ≤ 1.3 m).
        #[test]
        fn unit_tilde_powers(a in unit_column_of::<S, T>()) {
            let (t, t2) = (a.tilde(), a.tilde().powi(2));
            for n in 1..=6u32 {
                let sign = T::of(if n % 2 == 1 { 1.0 } else { -1.0 });
                let (even, odd) = (2 * n, 2 * n - 1);
                prop_assert_within!(
                    tensor_distance(t.powi(even), t2 * sign), 4.0 * f64::from(even), 1.0,
                    "x̃^{2n} = (−1)^{n−1} x̃²"
                );
                prop_assert_within!(
                    tensor_distance(t.powi(odd), t * sign), 4.0 * f64::from(odd), 1.0,
                    "x̃^{2n−1} = (−1)^{n−1} x̃"
                );
            }
        }

        /// Without the unit length the powers carry the factor (−x²)^{n−1}:
        /// x̃^{2n−1} = (−x²)^{n−1} x̃ and x̃^{2n} = (−x²)^{n−1} x̃². The errors are
        /// relative to |x|^m; the same linear growth, plus (n−1) roundings of
        /// x² (γ₃ each) in the factor: k = 6m.
        #[test]
        fn tilde_powers(x in column_of::<S, T>()) {
            let (t, t2, x2) = (x.tilde(), x.tilde().powi(2), x.norm_squared());
            for n in 1..=6u32 {
                let factor = T::of((-x2.f64()).powi(n as i32 - 1));
                let (even, odd) = (2 * n, 2 * n - 1);
                prop_assert_within!(
                    tensor_distance(t.powi(even), t2 * factor), 6.0 * f64::from(even),
                    x.norm().f64().powi(even as i32), "x̃^{2n} = (−x²)^{n−1} x̃²"
                );
                prop_assert_within!(
                    tensor_distance(t.powi(odd), t * factor), 6.0 * f64::from(odd),
                    x.norm().f64().powi(odd as i32), "x̃^{2n−1} = (−x²)^{n−1} x̃"
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------
// (1.2)–(1.8): norm, scalar product, dyad, cross product, x̃
// ---------------------------------------------------------------------------

// (1.2)–(1.8) for f32 and f64, from one body.
common::for_f32_and_f64! {
    norm_dot_dyad_cross;

    use common::scalar::{column_distance, column_of, TestScalar};

    const EPS: f64 = <T as TestScalar>::EPS;

    /// A unit column e and a unit column f ⟂ e, from two random directions.
    fn orthonormal_pair() -> impl Strategy<Value = (Column<S, T>, Column<S, T>)> {
        (
            prop::array::uniform3(-1.0..=1.0f64),
            prop::array::uniform3(-1.0..=1.0f64),
        )
            .prop_filter_map("nearly parallel directions", |(e, w)| {
                let e = Column::<S, T>::from_array(e.map(T::of));
                let w = Column::<S, T>::from_array(w.map(T::of));
                let (ne, nw) = (e.norm(), w.norm());
                // |e × w| ≥ ½|e||w|: f = e × w is well away from the rounding level.
                let c = e.cross(w);
                if ne > T::of(0.1) && nw > T::of(0.1) && c.norm() >= T::of(0.5) * ne * nw {
                    Some((e.try_normalize().ok()?, c.try_normalize().ok()?))
                } else {
                    None
                }
            })
    }

    /// A magnitude 10^[-D, D] times [0.1, 1], rounded to T.
    fn magnitude() -> impl Strategy<Value = T> {
        let d = T::DECADES;
        (0.1..=1.0f64, -d..=d).prop_map(|(m, e)| T::of(m * 10f64.powi(e)))
    }

    proptest! {
        #![proptest_config(config())]

        /// (1.4b): ‖x̄‖ = √(x̲·x̄) = √(x1² + x2² + x3²).
        ///
        /// Against `hypot` applied twice (each within 1 ulp): the sum of three
        /// positive squares is within γ₃ = 1.5 ε relative, its square root
        /// within 0.75 ε + 0.5 ε; with the reference's 2 ulps, k = 4 relative.
        #[test]
        fn norm_is_root_of_row_times_column(x in column_of::<S, T>()) {
            let [x1, x2, x3] = x.to_array();
            let reference = x1.f64().hypot(x2.f64()).hypot(x3.f64());
            prop_assert_within!((x.norm().f64() - reference).abs(), 4.0, reference, "‖x̄‖ against hypot");
            // x̲·x̄ and x1² + x2² + x3² are the same sum, rounded the same way.
            prop_assert_eq!(x.transpose() * x, x.norm_squared());
            prop_assert_eq!(x.norm_squared(), x1 * x1 + x2 * x2 + x3 * x3);
            prop_assert_eq!((-x).norm(), x.norm());
        }

        /// ‖2^j x̄‖ = 2^j ‖x̄‖ over the whole exponent range, j in [-1000, 1000]
        /// for f64 and [-120, 120] for f32:
        /// no overflow or underflow of the squares. Scaling by 2^j is exact (but
        /// for elements pushed into the subnormal range, which lose at most
        /// half the smallest subnormal each); the fast and the rescaled path
        /// may each round differently, by ≤ 2 ε relative: k = 4 relative, plus
        /// 4 subnormals.
        #[test]
        fn norm_scales_over_the_exponent_range(
            x in prop::array::uniform3(-1.0..=1.0f64).prop_map(|x| Column::<S, T>::from_array(x.map(T::of))),
            j in -T::MAX_BINARY_EXP..=T::MAX_BINARY_EXP,
        ) {
            let scale = 2f64.powi(j);
            let expected = x.norm().f64() * scale;
            let got = (x * T::of(scale)).norm().f64();
            let bound = 4.0 * EPS * expected + 4.0 * T::TINY;
            prop_assert!((got - expected).abs() <= bound, "‖2^{j} x‖ = {got:e}, expected {expected:e}");
            prop_assert!(got.is_finite());
        }

        /// A normalised column has unit length, whatever its scale
        /// (10^[-300, 300] for f64, 10^[-36, 36] for f32): within ~2 ε, allow 4 ε.
        #[test]
        fn normalize_gives_unit_length(
            m in prop::array::uniform3(-1.0..=1.0f64),
            e in -T::MAX_DECADE..=T::MAX_DECADE,
        ) {
            let x = Column::<S, T>::from_array(m.map(|c| T::of(c * 10f64.powi(e))));
            prop_assume!(x.to_array().iter().any(|&c| c != T::of(0.0)));
            let a = x.try_normalize().unwrap();
            prop_assert_within!((a.norm().f64() - 1.0).abs(), 4.0, 1.0, "‖x̄/‖x̄‖‖ = 1");
            // Same direction: a × x ≈ 0 relative to |x|.
            let x1 = x / x.norm();
            prop_assert_within!(column_distance(a, x1), 4.0, 1.0, "direction");
        }

        /// (1.5b): x̄ • ū = x̲·ū = x1u1 + x2u2 + x3u3, and it is symmetric. All
        /// exact: the same three products summed in the same order.
        #[test]
        fn dot_is_row_times_column(x in column_of::<S, T>(), u in column_of::<S, T>()) {
            let ([x1, x2, x3], [u1, u2, u3]) = (x.to_array(), u.to_array());
            prop_assert_eq!(x.dot(u), x.transpose() * u);
            prop_assert_eq!(x.dot(u), x1 * u1 + x2 * u2 + x3 * u3);
            prop_assert_eq!(x.dot(u), u.dot(x));
            prop_assert_eq!(x.transpose() * u, u.transpose() * x);
        }

        /// (1.5a): x·u = x u cos φ, for columns built at a known angle φ:
        /// x̄ = a ē, ū = b (cos φ ē + sin φ f̄) with ē ⟂ f̄ unit.
        ///
        /// ē and f̄ are unit within 2 ε and e·f is within ~4 ε of 0 (f̄ is the
        /// normalised ē × w̄ with |ē × w̄| ≥ ½|w̄|); building ū rounds by ~2 ε
        /// relative; the dot product by γ₃ = 1.5 ε: k ≈ 9.5 in a b; allow 12.
        #[test]
        fn dot_is_cosine_of_angle(
            (e, f) in orthonormal_pair(),
            phi in 0.0..=core::f64::consts::PI,
            a in magnitude(),
            b in magnitude(),
        ) {
            let x = e * a;
            let u = (e * T::of(phi.cos()) + f * T::of(phi.sin())) * b;
            let ab = a.f64() * b.f64();
            prop_assert_within!((x.dot(u).f64() - ab * phi.cos()).abs(), 12.0, ab, "x·u = x u cos φ");
            // (1.7b) ‖x × u‖ = x u sin φ, with the same budget plus the norm.
            prop_assert_within!(
                (x.cross(u).norm().f64() - ab * phi.sin()).abs(), 12.0, ab,
                "‖x × u‖ = x u sin φ"
            );
        }

        /// (1.6): the dyad x̄ ∘ ū = x̄·u̲ has elements xᵢuⱼ (exact: one rounded
        /// product each), and `Column * Row` is the dyad, across bases.
        #[test]
        fn dyad_elements(x in column_of::<S, T>(), u in column_of::<R, T>(), v in column_of::<R, T>()) {
            let d: Tensor<S, R, T> = x * u.transpose();
            prop_assert_eq!(d, x.dyad(u));
            let (xa, ua) = (x.to_array(), u.to_array());
            for i in 0..3 {
                for j in 0..3 {
                    prop_assert_eq!(d[(i, j)], xa[i] * ua[j]);
                }
            }
            prop_assert_eq!(d.transpose(), u.dyad(x));
            // (x̄ ∘ ū)·v̄ = x̄ (u̲·v̄). Left: xᵢuⱼ within ε/2, then the dot product
            // within γ₃: 2 ε|x||u||v|. Right: u·v within γ₃, times xᵢ within ε/2:
            // 2 ε|x||u||v|. k = 4.
            let scale = x.norm().f64() * u.norm().f64() * v.norm().f64();
            let (lhs, rhs) = (d * v, x * (u.transpose() * v));
            prop_assert_within!(column_distance(lhs, rhs), 4.0, scale, "(x∘u)·v = x (u·v)");
        }

        /// (1.7a): x̄ × ū = (x2u3 − x3u2, x3u1 − x1u3, x1u2 − x2u1); exact, the
        /// same expressions.
        #[test]
        fn cross_components(x in column_of::<S, T>(), u in column_of::<S, T>()) {
            let ([x1, x2, x3], [u1, u2, u3]) = (x.to_array(), u.to_array());
            prop_assert_eq!(
                x.cross(u).to_array(),
                [x2 * u3 - x3 * u2, x3 * u1 - x1 * u3, x1 * u2 - x2 * u1]
            );
            prop_assert_eq!(x.cross(u), -u.cross(x));
            prop_assert_eq!(x.cross(x), Column::zero());
        }

        /// x × u ⟂ x and u.
        ///
        /// c = x × u has elements within γ₂ Σ|xⱼuₖ| of exact, so
        /// |δc·x| ≤ ε Σᵢ|xᵢ|(|xⱼuₖ| + |xₖuⱼ|) ≤ 2 ε|x|²|u|; the dot product adds
        /// γ₃|c||x| ≤ 1.5 ε|x|²|u|. k = 3.5; allow 4.
        #[test]
        fn cross_is_perpendicular(x in column_of::<S, T>(), u in column_of::<S, T>()) {
            let c = x.cross(u);
            let (nx, nu) = (x.norm().f64(), u.norm().f64());
            prop_assert_within!(c.dot(x).f64().abs(), 4.0, nx * nx * nu, "(x × u)·x = 0");
            prop_assert_within!(c.dot(u).f64().abs(), 4.0, nx * nu * nu, "(x × u)·u = 0");
        }

        /// (1.8): x̃ has the layout of (1.8), x̃·ū = x̄ × ū (exact: the zero
        /// element adds nothing and the other two products are the same), and
        /// `axial` inverts `tilde` (exact: (xᵢ − (−xᵢ))/2 = xᵢ).
        #[test]
        fn tilde_times_column_is_cross(x in column_of::<S, T>(), u in column_of::<S, T>()) {
            let [x1, x2, x3] = x.to_array();
            prop_assert_eq!(
                x.tilde().to_rows(),
                [[T::of(0.0), -x3, x2], [x3, T::of(0.0), -x1], [-x2, x1, T::of(0.0)]]
            );
            prop_assert_eq!(x.tilde() * u, x.cross(u));
            prop_assert_eq!(x.tilde().axial(), x);
            // A row times x̃: u̲·x̃ = [x̃ᵀ·ū]ᵀ = −[x̃·ū]ᵀ, exact.
            prop_assert_eq!(u.transpose() * x.tilde(), -(x.cross(u)).transpose());
        }

        /// (1.3): transpose takes a column to the row of the same elements and
        /// back; x̲·X = [Xᵀ·x̄]ᵀ, exact (the same products in the same order).
        #[test]
        fn transpose_column_row(
            x in column_of::<S, T>(),
            rows in prop::array::uniform3(prop::array::uniform3(wide())),
        ) {
            let row: Row<S, T> = x.transpose();
            prop_assert_eq!(row.to_array(), x.to_array());
            prop_assert_eq!(row.transpose(), x);
            let m = Tensor::<S, R, T>::from_rows(rows.map(|r| r.map(T::of)));
            prop_assert_eq!((x.transpose() * m).transpose(), m.transpose() * x);
            for i in 0..3 {
                prop_assert_eq!(row[i], x[i]);
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Exact cases
// ---------------------------------------------------------------------------

#[test]
fn norm_does_not_underflow() {
    // The squares (9e-600) underflow to zero; the norm must not.
    assert_eq!(Column::<S>::new(3e-300, 4e-300, 0.0).norm(), 5e-300);
    assert_eq!(Column::<S>::new(0.0, -3e-300, 4e-300).norm(), 5e-300);
    // The smallest subnormal.
    let tiny = f64::from_bits(1);
    assert_eq!(Column::<S>::new(tiny, 0.0, 0.0).norm(), tiny);
}

#[test]
fn norm_does_not_overflow() {
    // The squares (9e400) overflow; the norm is finite and within 1 ulp of
    // the correctly rounded 5e200. See `norm_is_correctly_rounded_at_5e200`.
    let n = Column::<S>::new(3e200, 4e200, 0.0).norm();
    assert!(n.is_finite());
    assert!((n - 5e200).abs() <= EPS * 5e200, "{n:e}");
    // The largest finite column: the norm overflows only because the value does.
    assert_eq!(Column::<S>::new(f64::MAX, 0.0, 0.0).norm(), f64::MAX);
    assert_eq!(
        Column::<S>::new(f64::MAX, f64::MAX, 0.0).norm(),
        f64::INFINITY
    );
    assert_eq!(
        Column::<S>::new(f64::INFINITY, 1.0, 0.0).norm(),
        f64::INFINITY
    );
    assert!(Column::<S>::new(f64::NAN, 1.0, 0.0).norm().is_nan());
}

/// Within rounding of the largest finite number, m · √(s̲ · s̄) can round
/// past it although the norm does not (issue 29's input): the norm is then
/// finite and within 2 ε of the double-double reference (the bound of
/// `norm`, as the contract states it), and infinite
/// only when the reference is, for a sweep of columns around f64::MAX.
#[test]
fn a_norm_near_the_largest_number_is_finite_when_it_rounds_below_it() {
    let c = [7.935150391448511e307, 1.613082294795292e308, 0.0];
    let reference = common::reference::norm(c).to_f64();
    assert_eq!(reference, f64::MAX, "the exact norm rounds to f64::MAX");
    assert_eq!(Column::<S>::from_array(c).norm(), f64::MAX);
    let mut rng = common::rng::SplitMix64::new(29);
    let (mut finite, mut infinite) = (0, 0);
    for _ in 0..20_000 {
        let t = rng.uniform(0.0, std::f64::consts::FRAC_PI_2);
        let p = rng.uniform(-1.0, 1.0).asin();
        let r = f64::MAX * rng.uniform(0.999_999_999_99, 1.0);
        let c = [r * t.cos() * p.cos(), r * t.sin() * p.cos(), r * p.sin()];
        if !c.iter().all(|x| x.is_finite()) {
            continue;
        }
        let exact = common::reference::norm(c).to_f64();
        let n = Column::<S>::from_array(c).norm();
        if exact.is_finite() {
            finite += 1;
            assert!(
                (n - exact).abs() <= 2.0 * EPS * exact,
                "{c:?}: {n:e}, not {exact:e}"
            );
        } else {
            infinite += 1;
            assert_eq!(n, f64::INFINITY, "{c:?}");
        }
    }
    assert!(
        finite > 1000,
        "only {finite} finite norms drawn ({infinite} beyond)"
    );
}

#[test]
fn try_normalize_errors() {
    assert_eq!(
        Column::<S>::zero().try_normalize(),
        Err(NormalizeError::Zero)
    );
    assert_eq!(
        Column::<S>::new(-0.0, 0.0, -0.0).try_normalize(),
        Err(NormalizeError::Zero)
    );
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for i in 0..3 {
            let mut c = [1.0, 0.0, 2.0];
            c[i] = bad;
            assert_eq!(
                Column::<S>::from_array(c).try_normalize(),
                Err(NormalizeError::NotFinite),
                "{c:?}"
            );
        }
    }
    // NaN wins over zero: a NaN column is not "zero".
    assert_eq!(
        Column::<S>::new(f64::NAN, 0.0, 0.0).try_normalize(),
        Err(NormalizeError::NotFinite)
    );
    assert!(NormalizeError::Zero.to_string().contains("zero"));
    assert!(NormalizeError::NotFinite.to_string().contains("NaN"));
}

#[test]
fn try_normalize_extremes() {
    let tiny = f64::from_bits(1);
    assert_eq!(
        Column::<S>::new(0.0, tiny, 0.0).try_normalize().unwrap(),
        Column::e2()
    );
    assert_eq!(
        Column::<S>::new(0.0, 0.0, -f64::MAX)
            .try_normalize()
            .unwrap(),
        -Column::e3()
    );
    let a = Column::<S>::new(f64::MAX, f64::MAX, 0.0)
        .try_normalize()
        .unwrap();
    assert_ulps_eq!(
        a,
        Column::new(
            core::f64::consts::FRAC_1_SQRT_2,
            core::f64::consts::FRAC_1_SQRT_2,
            0.0
        ),
        max_ulps = 2
    );
    assert_eq!(
        Column::<S>::new(0.0, 3e-300, 4e-300)
            .try_normalize()
            .unwrap()
            .to_array(),
        [0.0, 0.6, 0.8]
    );
}

#[test]
fn unit_columns_of_the_base() {
    assert_eq!(Column::<S>::e1().to_array(), [1.0, 0.0, 0.0]);
    assert_eq!(Column::<S>::e1().cross(Column::e2()), Column::e3());
    assert_eq!(Column::<S>::e2().cross(Column::e3()), Column::e1());
    assert_eq!(Column::<S>::e3().cross(Column::e1()), Column::e2());
    assert_eq!(
        Tensor::<S, S>::identity().to_rows(),
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    );
    // (1.1), (1.2): a column is its elements along the unit columns,
    // x̄ = ē_1 x_1 + ē_2 x_2 + ē_3 x_3, exactly; (1.10): I's rows above.
    let x = Column::<S>::new(1.5, -2.25, 4.0);
    let sum = Column::<S>::e1() * 1.5 + Column::e2() * -2.25 + Column::e3() * 4.0;
    assert_eq!(sum, x);
    assert_eq!(x.to_array(), [1.5, -2.25, 4.0]);
    // (1.9) on exact small integers: every identity holds exactly.
    let (x, u) = (Column::<S>::new(1.0, 2.0, 3.0), Column::new(-2.0, 0.5, 4.0));
    assert_eq!(x.tilde().powi(3), x.tilde() * -14.0);
    assert_eq!(
        x.cross(u).tilde(),
        x.tilde() * u.tilde() - u.tilde() * x.tilde()
    );
}

#[test]
fn f32_works() {
    let x = Column::<S, f32>::new(1.0, 2.0, 2.0);
    let u = Column::<S, f32>::new(0.0, -1.0, 0.5);
    assert_eq!(x.norm(), 3.0f32);
    assert_eq!(x.dot(u), -1.0f32);
    assert_eq!(x.transpose() * u, -1.0f32);
    assert_eq!(x.tilde() * u, x.cross(u));
    assert_eq!(x.cross(u).to_array(), [3.0f32, -0.5, -1.0]);
    assert_eq!(x.tilde().axial(), x);
    assert_eq!(2.0f32 * x, x + x);
    let a = x.try_normalize().unwrap();
    assert!((a.norm() - 1.0).abs() <= 2.0 * f32::EPSILON);
    assert_eq!(Column::<S, f32>::new(3e-30, 4e-30, 0.0).norm(), 5e-30f32);
    let t = x.tilde();
    let rhs = x * x.transpose() - Tensor::identity() * x.norm_squared();
    assert_eq!(t * t, rhs);
    assert_eq!(format!("{x}"), "x\u{304}^s = [1, 2, 2]");
    let e =
        Transform::<S, R, f32>::try_from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
            .unwrap();
    assert_eq!(e * Column::<R, f32>::e1(), Column::e2());
}

#[test]
fn sizes_are_those_of_the_numbers() {
    assert_eq!(size_of::<Column<S>>(), 24);
    assert_eq!(size_of::<Row<S>>(), 24);
    assert_eq!(size_of::<Tensor<S, R>>(), 72);
    assert_eq!(size_of::<Transform<S, R>>(), 72);
    assert_eq!(size_of::<Rotation<S>>(), 72);
    assert_eq!(size_of::<Column<S, f32>>(), 12);
    assert_eq!(size_of::<Transform<S, R, f32>>(), 36);
}

/// The tags are `PhantomData<fn() -> ..>`: they never take `Send`, `Sync`,
/// `Copy` or `Unpin` away, even from an uninhabited base.
#[test]
fn tags_do_not_affect_auto_traits() {
    fn assert_traits<X: Send + Sync + Copy + Unpin + 'static>() {}
    assert_traits::<Column<S>>();
    assert_traits::<Row<S>>();
    assert_traits::<Tensor<S, R>>();
    assert_traits::<Transform<S, R>>();
    assert_traits::<Rotation<S>>();
}

#[test]
fn display_in_the_notation() {
    let x = Column::<S>::new(1.0, 2.0, 3.0);
    assert_eq!(format!("{x}"), "x\u{304}^s = [1, 2, 3]");
    assert_eq!(format!("{}", x.transpose()), "x\u{332}_s = [1, 2, 3]");
    let m = Tensor::<S, R>::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    assert_eq!(format!("{m}"), "X^s_r = [[1, 2, 3], [4, 5, 6], [7, 8, 9]]");
    assert_eq!(
        format!("{}", Transform::<S, R>::identity()),
        "E^s_r = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]"
    );
    assert_eq!(
        format!("{}", Rotation::<R>::identity()),
        "R^r_r = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]"
    );
    // Precision applies to every element.
    let y = Column::<R>::new(1.0, -0.125, 2.0 / 3.0);
    assert_eq!(format!("{y:.2}"), "x\u{304}^r = [1.00, -0.12, 0.67]");
    assert_eq!(
        format!("{:.2}", y.transpose()),
        "x\u{332}_r = [1.00, -0.12, 0.67]"
    );
    assert_eq!(
        format!("{:.1}", m * 0.5),
        "X^s_r = [[0.5, 1.0, 1.5], [2.0, 2.5, 3.0], [3.5, 4.0, 4.5]]"
    );
}

#[test]
fn debug_names_the_bases() {
    let x = Column::<S>::new(1.0, 2.0, 3.0);
    let d = format!("{x:?}");
    assert!(d.starts_with("Column<s>"), "{d}");
    assert!(d.contains("1.0") && d.contains("3.0"), "{d}");
    assert!(format!("{:?}", x.transpose()).starts_with("Row<s>"));
    assert!(format!("{:?}", Tensor::<S, R>::zero()).starts_with("Tensor<s, r>"));
    assert!(format!("{:?}", Transform::<S, R>::identity()).starts_with("Transform<s, r>"));
    assert!(format!("{:?}", Rotation::<R>::identity()).starts_with("Rotation<r>"));
}

#[test]
fn approx_comparisons() {
    let x = Column::<S>::new(1.0, 2.0, 3.0);
    let y = Column::<S>::new(1.0 + EPS, 2.0, 3.0 - 2.0 * EPS);
    assert_ne!(x, y);
    assert_relative_eq!(x, y, max_relative = 2.0 * EPS);
    assert_ulps_eq!(x, y, max_ulps = 4);
    assert!(!relative_eq!(x, x * 1.001, max_relative = 1e-6));
    assert!(!ulps_eq!(x, x * 1.001));

    let m = x.tilde() * x.tilde();
    let n = x * x.transpose() - Tensor::identity() * x.norm_squared();
    assert_relative_eq!(m, n);
    assert_ulps_eq!(m, n * (1.0 + EPS), max_ulps = 2);
    assert_relative_eq!(m, n + Tensor::identity() * 1e-13, epsilon = 1e-12);
    assert!(!relative_eq!(m, n + Tensor::identity() * 1e-6));
}

// ---------------------------------------------------------------------------
// Many columns normalised at once
// ---------------------------------------------------------------------------

// Each for f32 and f64, from one body.
common::for_f32_and_f64! {
    normalize_slices;

    use common::scalar::{column_of, TestScalar};

    /// Columns of every kind `try_normalize` meets: ordinary ones (the
    /// strategy above, rounded to T), and ones its rescaling way takes or
    /// refuses: tiny, subnormal, huge (x² overflows), zero, NaN and infinite.
    fn any_column() -> impl Strategy<Value = Column<S, T>> {
        // Scales that keep column_of's 10^±DECADES inside T's normal range.
        let reach = T::MAX_DECADE - T::DECADES;
        let (tiny, huge) = (T::of(10f64.powi(-reach)), T::of(10f64.powi(reach)));
        prop_oneof![
            6 => column_of::<S, T>(),
            1 => column_of::<S, T>().prop_map(move |x| x * tiny),
            1 => column_of::<S, T>().prop_map(move |x| x * huge),
            1 => Just(Column::new(0.0, T::of(3.0 * T::TINY), -0.0)),
            1 => Just(Column::zero()),
            1 => (0..3usize, prop_oneof![Just(T::NAN), Just(T::INFINITY), Just(T::NEG_INFINITY)])
                .prop_map(|(i, bad)| {
                    let mut c = [0.5, -2.0, 1.0];
                    c[i] = bad;
                    Column::from_array(c)
                }),
        ]
    }

    /// The same bits, component by component (NaN included).
    fn same_bits(a: Column<S, T>, b: Column<S, T>) -> bool {
        a.to_array()
            .iter()
            .zip(b.to_array())
            .all(|(x, y)| x.to_bits() == y.to_bits())
    }

    proptest! {
        #![proptest_config(config())]

        /// Every column as `try_normalize` gives it, bit for bit; a refused
        /// column copied unchanged; the error naming the first refused column,
        /// why, and how many were refused.
        #[test]
        fn try_normalize_slice_is_try_normalize_per_column(x in prop::collection::vec(any_column(), 0..40)) {
            let mut out = vec![Column::<S, T>::new(7.0, 7.0, 7.0); x.len()];
            let result = Column::try_normalize_slice(&x, &mut out);
            for (x, y) in x.iter().zip(&out) {
                let want = x.try_normalize().unwrap_or(*x);
                prop_assert!(same_bits(*y, want), "{x:?}: {y:?}, not {want:?}");
            }
            let refused: Vec<(usize, NormalizeError)> = x
                .iter()
                .enumerate()
                .filter_map(|(i, x)| x.try_normalize().err().map(|e| (i, e)))
                .collect();
            match refused.first() {
                None => prop_assert_eq!(result, Ok(())),
                Some(&(index, error)) => prop_assert_eq!(
                    result,
                    Err(hassenpflug::batch::NormalizeSliceError { index, error, refused: refused.len() })
                ),
            }
        }
    }
}

#[test]
fn try_normalize_slice_cases() {
    use hassenpflug::batch::NormalizeSliceError;
    // Well scaled throughout: the first pass alone.
    let x: Vec<Column<S>> = (1..=64)
        .map(|i| Column::new(i as f64, 1.0 - i as f64, 0.25 * i as f64))
        .collect();
    let mut out = vec![Column::zero(); x.len()];
    assert_eq!(Column::try_normalize_slice(&x, &mut out), Ok(()));
    assert!(x
        .iter()
        .zip(&out)
        .all(|(x, y)| *y == x.try_normalize().unwrap()));
    // An empty batch.
    assert_eq!(Column::<S>::try_normalize_slice(&[], &mut []), Ok(()));
    // A tiny column, a huge one and two refused: the others still done.
    let x = [
        Column::<S>::new(0.0, 3e-300, 4e-300),
        Column::new(f64::NAN, 0.0, 0.0),
        Column::new(1e200, 1e200, 0.0),
        Column::zero(),
    ];
    let mut out = [Column::new(9.0, 9.0, 9.0); 4];
    let err = Column::try_normalize_slice(&x, &mut out).unwrap_err();
    assert_eq!(
        err,
        NormalizeSliceError {
            index: 1,
            error: NormalizeError::NotFinite,
            refused: 2
        }
    );
    assert_eq!(out[0].to_array(), [0.0, 0.6, 0.8]);
    assert!(out[1].to_array()[0].is_nan());
    assert_eq!(out[2], x[2].try_normalize().unwrap());
    assert_eq!(out[3], Column::zero());
    assert_eq!(
        err.to_string(),
        "column 1 of the batch could not be normalised (2 columns not normalised)"
    );
    let source = std::error::Error::source(&err).expect("the column's error");
    assert_eq!(source.to_string(), NormalizeError::NotFinite.to_string());
}

#[test]
#[should_panic(expected = "batch: 2 input columns but room for 3 results")]
fn try_normalize_slice_lengths_must_match() {
    let mut out = [Column::<S>::zero(); 3];
    let _ = Column::try_normalize_slice(&[Column::zero(); 2], &mut out);
}
