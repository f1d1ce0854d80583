//! Validates the double-double reference in `support/` against mpmath
//! (60 digits): `tests/data/mpmath_rodrigues.txt`, written by
//! `tests/data/generate_mpmath_reference.py`.
//!
//! Every matrix element and quaternion component must agree with mpmath to
//! within `ABS_TOL` absolutely and, for off-diagonal elements and quaternion
//! components, to within `REL_TOL` relative to the element's scale (so tiny
//! rotations are checked to full relative precision as well). The worst
//! differences are reported with `eprintln!` (`cargo test -- --nocapture`).

use hassenpflug_test_support as common;

use common::double_double::{parse_hex_f64, two_prod, two_sum, Dd};
use common::reference::{
    cases, exp_map, exp_map_quaternion, labelled_cases, mat_mul, quaternion, quaternion_to_matrix,
    rodrigues, rotation_vector, special_cases, transpose, unit_axis, AngleClass, AxisClass, DdMat3,
    DdQuat,
};
use std::f64::consts::PI;

const DATA: &str = include_str!("data/mpmath_rodrigues.txt");

/// Absolute tolerance on every element (the brief asks for <= 1e-28).
const ABS_TOL: f64 = 2e-31;
/// Relative tolerance, relative to an element's scale (see `Check::compare`).
const REL_TOL: f64 = 2e-31;
/// Below this, relative precision of a double-double is not meaningful: its
/// low part is subnormal (granularity 2^-1074 ~ 5e-324).
const REL_FLOOR: f64 = 1e-290;

// ---------------------------------------------------------------------------
// Parsing the data file
// ---------------------------------------------------------------------------

struct RRecord {
    axis: [f64; 3],
    angle: f64,
    matrix: DdMat3,
    quaternion: DdQuat,
}

struct ERecord {
    v: [f64; 3],
    matrix: DdMat3,
}

struct SRecord {
    x: f64,
    sin: Dd,
    cos: Dd,
}

#[derive(Default)]
struct Data {
    r: Vec<RRecord>,
    e: Vec<ERecord>,
    s: Vec<SRecord>,
}

/// Parses `hi lo` (two f64 in Rust/Python repr) into a `Dd`, checking that
/// the pair is normalised.
fn take_dd<'a>(fields: &mut impl Iterator<Item = &'a str>) -> Dd {
    let hi: f64 = fields.next().expect("missing hi").parse().expect("bad hi");
    let lo: f64 = fields.next().expect("missing lo").parse().expect("bad lo");
    assert_eq!(
        hi + lo,
        hi,
        "value {hi} {lo} is not a normalised hi/lo pair"
    );
    Dd { hi, lo }
}

fn take_hex<'a>(fields: &mut impl Iterator<Item = &'a str>) -> f64 {
    parse_hex_f64(fields.next().expect("missing input"))
}

fn take_mat<'a>(fields: &mut impl Iterator<Item = &'a str>) -> DdMat3 {
    let mut m = [[Dd::ZERO; 3]; 3];
    for row in &mut m {
        for x in row {
            *x = take_dd(fields);
        }
    }
    m
}

fn load() -> Data {
    let mut data = Data::default();
    for (n, line) in DATA.lines().enumerate() {
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        let mut f = line.split(' ');
        match f.next() {
            Some("R") => {
                let axis = [take_hex(&mut f), take_hex(&mut f), take_hex(&mut f)];
                let angle = take_hex(&mut f);
                let matrix = take_mat(&mut f);
                let quaternion = [(); 4].map(|_| take_dd(&mut f));
                data.r.push(RRecord {
                    axis,
                    angle,
                    matrix,
                    quaternion,
                });
            }
            Some("E") => {
                let v = [take_hex(&mut f), take_hex(&mut f), take_hex(&mut f)];
                let matrix = take_mat(&mut f);
                data.e.push(ERecord { v, matrix });
            }
            Some("S") => {
                let x = take_hex(&mut f);
                let sin = take_dd(&mut f);
                let cos = take_dd(&mut f);
                data.s.push(SRecord { x, sin, cos });
            }
            other => panic!("line {}: unknown record {other:?}", n + 1),
        }
        assert!(f.next().is_none(), "line {}: trailing fields", n + 1);
    }
    data
}

// ---------------------------------------------------------------------------
// Comparison bookkeeping
// ---------------------------------------------------------------------------

struct Check {
    name: &'static str,
    count: usize,
    worst_abs: f64,
    worst_abs_at: String,
    worst_rel: f64,
    worst_rel_at: String,
    failures: Vec<String>,
    n_failures: usize,
}

impl Check {
    fn new(name: &'static str) -> Self {
        Check {
            name,
            count: 0,
            worst_abs: 0.0,
            worst_abs_at: String::new(),
            worst_rel: 0.0,
            worst_rel_at: String::new(),
            failures: Vec::new(),
            n_failures: 0,
        }
    }

    /// Compares `got` with `want`: `|got − want| <= ABS_TOL` and
    /// `|got − want| <= REL_TOL * max(scale, REL_FLOOR)`.
    fn compare(&mut self, at: impl Fn() -> String, got: Dd, want: Dd, scale: f64) {
        self.count += 1;
        let diff = (got - want).abs().to_f64();
        let rel = diff / scale.max(REL_FLOOR);
        if !(diff <= ABS_TOL && rel <= REL_TOL) {
            self.n_failures += 1;
            if self.failures.len() < 20 {
                self.failures.push(format!(
                    "{}: got {got}, mpmath {want}, |diff| = {diff:e}, rel = {rel:e}",
                    at()
                ));
            } else if self.failures.len() == 20 {
                self.failures.push("...".into());
            }
        }
        if diff > self.worst_abs || self.worst_abs_at.is_empty() {
            self.worst_abs = diff;
            self.worst_abs_at = at();
        }
        if rel > self.worst_rel || self.worst_rel_at.is_empty() {
            self.worst_rel = rel;
            self.worst_rel_at = at();
        }
    }

    /// Element-wise matrix comparison. Diagonal elements are compared
    /// absolutely (they are 1 + O(1) terms); off-diagonal (i, j) relative to
    /// max(|R_ij|, |R_ji|) = |t a_i a_j| + |s a_k|, the size of its terms, or
    /// to `sensitivity[k]` (k ≠ i, j) if larger.
    ///
    /// The sensitivity is for the exponential map: there the angle |v| is
    /// itself rounded to double-double (relative error ~2^-107), which moves
    /// `s a_k = sin|v| v_k / |v|` by up to ~2^-107 |v_k cos|v||; near
    /// |v| = π that is much more than 2^-107 |sin|v| v_k / |v||.
    fn compare_mat(
        &mut self,
        at: &dyn Fn() -> String,
        got: &DdMat3,
        want: &DdMat3,
        sensitivity: [f64; 3],
    ) {
        for i in 0..3 {
            for j in 0..3 {
                let scale = if i == j {
                    1.0
                } else {
                    want[i][j]
                        .hi
                        .abs()
                        .max(want[j][i].hi.abs())
                        .max(sensitivity[3 - i - j])
                };
                self.compare(
                    || format!("{} [{i}][{j}]", at()),
                    got[i][j],
                    want[i][j],
                    scale,
                );
            }
        }
    }

    fn finish(self) {
        eprintln!(
            "{}: {} values; worst |diff| = {:e} at {}; worst relative = {:e} at {}",
            self.name,
            self.count,
            self.worst_abs,
            self.worst_abs_at,
            self.worst_rel,
            self.worst_rel_at
        );
        assert!(
            self.failures.is_empty(),
            "{}: {} disagreements with mpmath (tolerances abs {ABS_TOL:e}, rel {REL_TOL:e}):\n{}",
            self.name,
            self.n_failures,
            self.failures.join("\n")
        );
    }
}

fn describe(axis: &[f64; 3], angle: f64) -> String {
    format!("axis {axis:?}, angle {angle:e}")
}

// ---------------------------------------------------------------------------
// Against mpmath
// ---------------------------------------------------------------------------

#[test]
fn data_file_is_complete() {
    let data = load();
    assert!(data.r.len() >= 200, "only {} R records", data.r.len());
    assert!(data.e.len() >= 40, "only {} E records", data.e.len());
    assert!(data.s.len() >= 90, "only {} S records", data.s.len());
    // The classes of the brief are present.
    let has = |p: &dyn Fn(f64) -> bool| data.r.iter().any(|r| p(r.angle));
    assert!(has(&|a| a == 0.0));
    assert!(has(&|a| a == PI));
    assert!(has(&|a| a == PI - 1e-15));
    assert!(has(&|a| a == f64::from_bits(PI.to_bits() - 1)));
    assert!(has(&|a| a == f64::from_bits(PI.to_bits() + 1)));
    assert!(has(&|a| a == 1e-300));
    assert!(data
        .r
        .iter()
        .any(|r| r.axis == [1.0, 0.0, 0.0] || r.axis == [-1.0, 0.0, 0.0]));
}

#[test]
fn rodrigues_matches_mpmath() {
    let data = load();
    let mut check = Check::new("rodrigues");
    for r in &data.r {
        let at = || describe(&r.axis, r.angle);
        check.compare_mat(&at, &rodrigues(r.axis, r.angle), &r.matrix, [0.0; 3]);
    }
    check.finish();
}

#[test]
fn quaternion_matches_mpmath() {
    let data = load();
    let mut check = Check::new("quaternion");
    for r in &data.r {
        let q = quaternion(r.axis, r.angle);
        for (k, (&got, &want)) in q.iter().zip(&r.quaternion).enumerate() {
            let at = || format!("{} q{k}", describe(&r.axis, r.angle));
            check.compare(at, got, want, want.hi.abs());
        }
    }
    check.finish();
}

#[test]
fn quaternion_to_matrix_matches_mpmath() {
    let data = load();
    let mut check = Check::new("quaternion_to_matrix");
    for r in &data.r {
        let at = || describe(&r.axis, r.angle);
        let e = quaternion_to_matrix(quaternion(r.axis, r.angle));
        check.compare_mat(&at, &e, &r.matrix, [0.0; 3]);
    }
    check.finish();
}

#[test]
fn exp_map_matches_mpmath() {
    let data = load();
    let mut check = Check::new("exp_map");
    let mut check_q = Check::new("quaternion_to_matrix(exp_map_quaternion)");
    for e in &data.e {
        let at = || format!("v {:?}", e.v);
        let sensitivity = e.v.map(f64::abs);
        check.compare_mat(&at, &exp_map(e.v), &e.matrix, sensitivity);
        let from_q = quaternion_to_matrix(exp_map_quaternion(e.v));
        check_q.compare_mat(&at, &from_q, &e.matrix, sensitivity);
    }
    check.finish();
    check_q.finish();
}

#[test]
fn sin_cos_atan2_match_mpmath() {
    let data = load();
    let mut check = Check::new("sin/cos");
    let mut check_atan2 = Check::new("atan2");
    for s in &data.s {
        let (sin, cos) = Dd::from_f64(s.x).sin_cos();
        check.compare(|| format!("sin({:e})", s.x), sin, s.sin, s.sin.hi.abs());
        check.compare(|| format!("cos({:e})", s.x), cos, s.cos, s.cos.hi.abs());
        if s.x.abs() <= PI {
            let t = Dd::atan2(s.sin, s.cos);
            let at = || format!("atan2(sin, cos) of {:e}", s.x);
            check_atan2.compare(at, t, Dd::from_f64(s.x), s.x.abs());
        }
    }
    check.finish();
    check_atan2.finish();
}

// ---------------------------------------------------------------------------
// Self-consistency on the generated cases (beyond the data file)
// ---------------------------------------------------------------------------

fn max_dev_from_identity(m: &DdMat3) -> f64 {
    let mut worst = 0.0f64;
    for (i, row) in m.iter().enumerate() {
        for (j, &x) in row.iter().enumerate() {
            let target = if i == j { 1.0 } else { 0.0 };
            worst = worst.max((x - target).abs().to_f64());
        }
    }
    worst
}

fn det(m: &DdMat3) -> Dd {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

#[test]
fn generated_cases_are_consistent() {
    let mut all = labelled_cases(2000, 0x5eed);
    all.extend(special_cases(7));
    let mut worst = [0.0f64; 4];
    for c in &all {
        let r = rodrigues(c.axis, c.angle);
        let q = quaternion(c.axis, c.angle);
        let orth = max_dev_from_identity(&mat_mul(&r, &transpose(&r)));
        let d = (det(&r) - 1.0).abs().to_f64();
        let e = quaternion_to_matrix(q);
        let mut eq = 0.0f64;
        for i in 0..3 {
            for j in 0..3 {
                eq = eq.max((e[i][j] - r[i][j]).abs().to_f64());
            }
        }
        let qn = (q.iter().map(|x| x.sqr()).sum::<Dd>() - 1.0).abs().to_f64();
        for (w, x) in worst.iter_mut().zip([orth, d, eq, qn]) {
            *w = w.max(x);
        }
        assert!(
            orth < 5e-31 && d < 5e-31 && eq < 5e-31 && qn < 5e-31,
            "{c:?}: |R Rᵀ − I| = {orth:e}, |det − 1| = {d:e}, |E − R| = {eq:e}, |q|²−1 = {qn:e}"
        );
        // exp of the rotation vector, when it is exactly representable
        // (coordinate axes): exp_map must reproduce rodrigues.
        if c.axis_class == AxisClass::Coordinate {
            let v = rotation_vector(c.axis, c.angle).map(|x| x.to_f64());
            let m = exp_map(v);
            for i in 0..3 {
                for j in 0..3 {
                    assert_eq!(m[i][j], r[i][j], "{c:?}");
                }
            }
        }
    }
    eprintln!(
        "generated cases ({}): worst |R Rᵀ − I| = {:e}, |det R − 1| = {:e}, |E(q) − R| = {:e}, ||q|² − 1| = {:e}",
        all.len(),
        worst[0],
        worst[1],
        worst[2],
        worst[3]
    );
}

#[test]
fn case_generators_are_deterministic_and_cover_the_classes() {
    assert_eq!(cases(500, 42), cases(500, 42));
    assert_ne!(cases(500, 42), cases(500, 43));
    let labelled = labelled_cases(1000, 42);
    let any = |p: &dyn Fn(AngleClass) -> bool| labelled.iter().any(|c| p(c.angle_class));
    assert!(any(&|a| a == AngleClass::Uniform));
    assert!(any(&|a| matches!(a, AngleClass::NearPi(_))));
    assert!(any(&|a| matches!(a, AngleClass::PiUlps(_))));
    assert!(any(&|a| a == AngleClass::Pi));
    assert!(any(&|a| matches!(a, AngleClass::Tiny(_))));
    assert!(any(&|a| a == AngleClass::Zero));
    for class in [
        AxisClass::Random,
        AxisClass::MixedSign,
        AxisClass::Coordinate,
    ] {
        assert!(labelled.iter().any(|c| c.axis_class == class));
    }
    for c in &labelled {
        let n = (c.axis.iter().map(|x| x * x).sum::<f64>() - 1.0).abs();
        assert!(n < 1e-15, "axis {:?} is not unit-ish", c.axis);
        assert!((0.0..=f64::from_bits(PI.to_bits() + 2)).contains(&c.angle));
    }
    let special = special_cases(1);
    assert!(special.iter().any(|c| c.angle == 1e-300));
    assert!(special.iter().any(|c| c.angle == PI - 1e-16));
}

// ---------------------------------------------------------------------------
// Building blocks
// ---------------------------------------------------------------------------

#[test]
fn error_free_transformations_are_exact() {
    // (1 + 2^-30)^2 = 1 + 2^-29 + 2^-60: the last term is the rounding error,
    // recovered only if mul_add is really fused.
    let a = 1.0 + 2f64.powi(-30);
    assert_eq!(two_prod(a, a), (1.0 + 2f64.powi(-29), 2f64.powi(-60)));
    assert_eq!(two_sum(1.0, 2f64.powi(-60)), (1.0, 2f64.powi(-60)));
    assert_eq!(two_sum(2f64.powi(-60), 1.0), (1.0, 2f64.powi(-60)));
    let x = Dd::from_f64(1.0) / 3.0;
    assert_eq!(x * 3.0, Dd::ONE);
    let two = Dd::from_f64(2.0).sqrt().sqr();
    assert!((two - 2.0).abs().to_f64() < 1e-31);
    assert!(Dd::from_f64(0.1) < Dd::new(0.1, 1e-30));
    assert_eq!(Dd::new(1.0, 2f64.powi(-53)).to_f64(), 1.0); // tie to even
    assert_eq!(
        Dd::new(1.0, 2f64.powi(-53) + 2f64.powi(-80)).to_f64(),
        1.0 + f64::EPSILON
    );
}

#[test]
fn constants_and_hex_parser() {
    assert_eq!(parse_hex_f64("0x1.921fb54442d18p+1"), PI);
    assert_eq!(parse_hex_f64("-0x1.921fb54442d18p+1"), -PI);
    assert_eq!(parse_hex_f64("0x0.0p+0"), 0.0);
    assert_eq!(parse_hex_f64("0x0.0000000000001p-1022"), 5e-324);
    assert_eq!(parse_hex_f64("0x1.fffffffffffffp+1023"), f64::MAX);
    assert_eq!(parse_hex_f64("0x1.0000000000000p-1022"), f64::MIN_POSITIVE);
    assert_eq!(parse_hex_f64("0x1.1a62633145c07p-53"), Dd::PI.lo);
    assert_eq!(Dd::PI.hi, PI);
    assert_eq!(Dd::FRAC_PI_2, Dd::PI * 0.5);
    // PI.hi + PI.lo = π + 2.99e-33, so sin(Dd::PI) = −2.99e-33 (the third
    // 53-bit part of π): this checks the 212-bit argument reduction.
    let s = Dd::PI.sin().to_f64();
    assert!((s + 2.9947698097183397e-33).abs() < 1e-47, "{s:e}");
}

#[test]
fn unit_axis_normalises_in_double_double() {
    for v in [
        [1.0, -1.0, 0.0],
        [1e-300, -1e-300, 0.0],
        [1e300, 1e300, 0.0],
    ] {
        let a = unit_axis(v);
        let n = a.iter().map(|x| x.sqr()).sum::<Dd>();
        assert!((n - 1.0).abs().to_f64() < 1e-31, "{v:?}");
        assert!((a[0] - Dd::from_f64(0.5).sqrt()).abs().to_f64() < 1e-32);
    }
}
