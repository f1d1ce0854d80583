//! High-precision reference rotations, computed entirely in double-double
//! ([`Dd`]) from exact `f64` inputs, plus deterministic test-case generators.
//!
//! Conventions (those of the library): for a unit axis `a` and angle `θ`,
//! `R = I + sin θ ã + (1 − cos θ) ã ã` with
//! `ã = [[0, −a3, a2], [a3, 0, −a1], [−a2, a1, 0]]`; Euler parameters
//! `q = [q0, q1, q2, q3] = [cos(θ/2), sin(θ/2) a]` (scalar first) and
//! `E = I + 2 q0 q̃ + 2 q̃ q̃`.
//!
//! The axis passed to these functions need not be exactly unit: it is
//! normalised in double-double, so the reference is the rotation about the
//! exact direction of the given `f64` vector. `1 − cos θ` is computed as
//! `2 sin²(θ/2)` (no cancellation). Norms are taken after an exact
//! power-of-two rescaling, so vectors as small as 1e-300 (or subnormal) or as
//! large as 1e300 are handled without under/overflow.
//!
//! Agreement with mpmath (60 digits) is checked by `tests/reference_check.rs`.

#![allow(dead_code)]

use crate::double_double::{pow2, Dd};
use crate::rng::SplitMix64;
use std::f64::consts::PI;

pub type DdVec3 = [Dd; 3];
pub type DdMat3 = [[Dd; 3]; 3];
pub type DdQuat = [Dd; 4];

// ---------------------------------------------------------------------------
// Reference functions
// ---------------------------------------------------------------------------

/// Unit direction and Euclidean norm of `v`, both in double-double, or `None`
/// for the zero vector. `v` is first scaled exactly by a power of two so that
/// its largest component lies in [1, 2); squares are then exact.
pub fn direction_and_norm(v: [f64; 3]) -> Option<(DdVec3, Dd)> {
    assert!(v.iter().all(|x| x.is_finite()), "non-finite vector {v:?}");
    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 {
        return None;
    }
    // Bring m into the normal range first, then read off its exponent.
    let pre = if m < pow2(-900) {
        1000
    } else if m > pow2(900) {
        -1000
    } else {
        0
    };
    let m = m * pow2(pre);
    let e = ((m.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    let shift = pre - e; // v * 2^shift has largest component in [1, 2)
    let u = v.map(|x| Dd::from_f64(x * pow2(pre) * pow2(-e)));
    let n = u.iter().map(|x| x.sqr()).sum::<Dd>().sqrt();
    let dir = u.map(|x| x / n);
    Some((dir, n.ldexp(-shift)))
}

/// The unit vector along `axis`, in double-double. Panics on a zero axis.
pub fn unit_axis(axis: [f64; 3]) -> DdVec3 {
    direction_and_norm(axis)
        .unwrap_or_else(|| panic!("zero rotation axis"))
        .0
}

/// Euclidean norm `|v|` in double-double (no under/overflow).
pub fn norm(v: [f64; 3]) -> Dd {
    direction_and_norm(v).map_or(Dd::ZERO, |(_, n)| n)
}

pub fn identity() -> DdMat3 {
    let mut m = [[Dd::ZERO; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        row[i] = Dd::ONE;
    }
    m
}

/// Rodrigues' formula for an axis already unit in double-double.
pub fn rodrigues_unit(a: DdVec3, theta: Dd) -> DdMat3 {
    let s = theta.sin();
    let h = (theta * 0.5).sin();
    let t = h.sqr() * 2.0; // 1 - cos θ
    let [a1, a2, a3] = a;
    let (s1, s2, s3) = (s * a1, s * a2, s * a3);
    let (t12, t13, t23) = (t * (a1 * a2), t * (a1 * a3), t * (a2 * a3));
    // ã ã = a aᵀ − I for unit a, so its diagonal is −(a_j² + a_k²).
    [
        [Dd::ONE - t * (a2.sqr() + a3.sqr()), t12 - s3, t13 + s2],
        [t12 + s3, Dd::ONE - t * (a1.sqr() + a3.sqr()), t23 - s1],
        [t13 - s2, t23 + s1, Dd::ONE - t * (a1.sqr() + a2.sqr())],
    ]
}

/// Rotation matrix `R = I + sin θ ã + (1 − cos θ) ã ã` about `axis`
/// (normalised in double-double) by `angle` radians.
pub fn rodrigues(axis: [f64; 3], angle: f64) -> DdMat3 {
    rodrigues_unit(unit_axis(axis), Dd::from_f64(angle))
}

/// Exponential map `exp(v) = R(v/|v|, |v|)`; `exp(0) = I`.
///
/// The angle `|v|` is rounded to double-double (relative error ~2^-107), so
/// near `|v| = π` the `sin|v|` terms are accurate to ~1e-32 *absolutely*
/// (not relative to their ~1e-16 size); elsewhere, and for tiny `v`, every
/// element is accurate to ~1e-31 relative to the size of its terms.
pub fn exp_map(v: [f64; 3]) -> DdMat3 {
    match direction_and_norm(v) {
        None => identity(),
        Some((a, theta)) => rodrigues_unit(a, theta),
    }
}

/// The rotation vector `angle * axis / |axis|` (what `log` should return for
/// angles in [0, π)).
pub fn rotation_vector(axis: [f64; 3], angle: f64) -> DdVec3 {
    unit_axis(axis).map(|a| a * angle)
}

/// Unit quaternion / Euler parameters `[cos(θ/2), sin(θ/2) a]`, scalar first.
pub fn quaternion_unit(a: DdVec3, theta: Dd) -> DdQuat {
    let (s, c) = (theta * 0.5).sin_cos();
    [c, s * a[0], s * a[1], s * a[2]]
}

/// Unit quaternion `[cos(θ/2), sin(θ/2) a]` (scalar first) for the rotation
/// about `axis` (normalised in double-double) by `angle`.
pub fn quaternion(axis: [f64; 3], angle: f64) -> DdQuat {
    quaternion_unit(unit_axis(axis), Dd::from_f64(angle))
}

/// Unit quaternion of the exponential map: `[cos(|v|/2), sin(|v|/2) v/|v|]`.
pub fn exp_map_quaternion(v: [f64; 3]) -> DdQuat {
    match direction_and_norm(v) {
        None => [Dd::ONE, Dd::ZERO, Dd::ZERO, Dd::ZERO],
        Some((a, theta)) => quaternion_unit(a, theta),
    }
}

/// `E = I + 2 q0 q̃ + 2 q̃ q̃` (uses `q̃ q̃ = q̄ q̄ᵀ − |q̄|² I`, an identity valid
/// for any `q̄`; `q` is not renormalised).
pub fn quaternion_to_matrix(q: DdQuat) -> DdMat3 {
    let [q0, q1, q2, q3] = q;
    let two = |x: Dd| x * 2.0;
    [
        [
            Dd::ONE - two(q2.sqr() + q3.sqr()),
            two(q1 * q2 - q0 * q3),
            two(q1 * q3 + q0 * q2),
        ],
        [
            two(q1 * q2 + q0 * q3),
            Dd::ONE - two(q1.sqr() + q3.sqr()),
            two(q2 * q3 - q0 * q1),
        ],
        [
            two(q1 * q3 - q0 * q2),
            two(q2 * q3 + q0 * q1),
            Dd::ONE - two(q1.sqr() + q2.sqr()),
        ],
    ]
}

// ---------------------------------------------------------------------------
// Small helpers for comparing f64 results against the reference
// ---------------------------------------------------------------------------

pub fn mat_mul(a: &DdMat3, b: &DdMat3) -> DdMat3 {
    let mut m = [[Dd::ZERO; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

pub fn transpose(a: &DdMat3) -> DdMat3 {
    let mut m = *a;
    for (i, row) in m.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = a[j][i];
        }
    }
    m
}

/// Rounds every element to the nearest `f64`.
pub fn mat_to_f64(m: &DdMat3) -> [[f64; 3]; 3] {
    m.map(|row| row.map(Dd::to_f64))
}

pub fn vec_to_f64<const N: usize>(v: &[Dd; N]) -> [f64; N] {
    v.map(Dd::to_f64)
}

/// `max_ij |m_ij − r_ij|`, the difference taken in double-double.
pub fn max_abs_diff_mat(m: &[[f64; 3]; 3], r: &DdMat3) -> f64 {
    let mut worst = 0.0f64;
    for (mr, rr) in m.iter().zip(r) {
        worst = worst.max(max_abs_diff_vec(mr, rr));
    }
    worst
}

/// `max_i |v_i − r_i|`, the difference taken in double-double.
pub fn max_abs_diff_vec<const N: usize>(v: &[f64; N], r: &[Dd; N]) -> f64 {
    v.iter()
        .zip(r)
        .map(|(&x, &y)| (Dd::from_f64(x) - y).abs().to_f64())
        .fold(0.0, f64::max)
}

// ---------------------------------------------------------------------------
// Deterministic case generators
// ---------------------------------------------------------------------------

/// `10^-k` correctly rounded (parsed, not computed with `powi`).
pub fn pow10_neg(k: u32) -> f64 {
    format!("1e-{k}").parse().unwrap()
}

/// `v / |v|` rounded to `f64` (a "unit-ish" axis: |a| = 1 within ~1 ulp).
pub fn normalize_f64(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|x| x / n)
}

/// The six signed coordinate axes ±e1, ±e2, ±e3 (exactly unit).
pub const COORDINATE_AXES: [[f64; 3]; 6] = [
    [1.0, 0.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, -1.0, 0.0],
    [0.0, 0.0, 1.0],
    [0.0, 0.0, -1.0],
];

/// Directions with mixed signs (and a few nearly along a coordinate axis),
/// before normalisation; see [`mixed_sign_axes`].
pub const MIXED_SIGN_DIRECTIONS: [[f64; 3]; 12] = [
    [1.0, -1.0, 0.0],
    [-1.0, 1.0, 0.0],
    [1.0, 0.0, -1.0],
    [0.0, -1.0, 1.0],
    [1.0, 1.0, 1.0],
    [1.0, -1.0, 1.0],
    [-1.0, -1.0, 1.0],
    [1.0, 2.0, -3.0],
    [-3.0, 1.0, 2.0],
    [2.0, -3.0, -1.0],
    [1.0, 1e-8, -1e-8],
    [-1e-12, 1.0, 1e-12],
];

/// [`MIXED_SIGN_DIRECTIONS`] normalised in `f64` (unit-ish).
pub fn mixed_sign_axes() -> Vec<[f64; 3]> {
    MIXED_SIGN_DIRECTIONS
        .iter()
        .map(|&d| normalize_f64(d))
        .collect()
}

/// A random direction (uniform on the sphere, by rejection from the cube),
/// normalised in `f64` (unit-ish).
pub fn random_axis(rng: &mut SplitMix64) -> [f64; 3] {
    loop {
        let v = [
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        ];
        let n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        if n2 > 1e-4 && n2 <= 1.0 {
            return normalize_f64(v);
        }
    }
}

/// `f64` values adjacent to `x`: `steps` ulps up (positive) or down.
pub fn ulps_from(x: f64, steps: i64) -> f64 {
    assert!(x > 0.0);
    f64::from_bits((x.to_bits() as i64 + steps) as u64)
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AxisClass {
    /// Uniform random direction, normalised in f64.
    Random,
    /// One of [`MIXED_SIGN_DIRECTIONS`], normalised in f64.
    MixedSign,
    /// One of [`COORDINATE_AXES`].
    Coordinate,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AngleClass {
    /// Uniform in [0, π).
    Uniform,
    /// `π − 10^-k` (in f64), k = 2..=16.
    NearPi(u32),
    /// The f64 `k` ulps away from `f64::consts::PI`, k ∈ {−2, −1, 1, 2}
    /// (the positive ones are slightly above π).
    PiUlps(i64),
    /// Exactly `f64::consts::PI`.
    Pi,
    /// `10^-k`, k = 1..=300.
    Tiny(u32),
    /// Exactly 0.
    Zero,
}

impl AngleClass {
    pub fn angle(self, rng: &mut SplitMix64) -> f64 {
        match self {
            AngleClass::Uniform => rng.uniform(0.0, PI),
            AngleClass::NearPi(k) => PI - pow10_neg(k),
            AngleClass::PiUlps(k) => ulps_from(PI, k),
            AngleClass::Pi => PI,
            AngleClass::Tiny(k) => pow10_neg(k),
            AngleClass::Zero => 0.0,
        }
    }

    /// Every non-uniform class, each once.
    pub fn all_special() -> Vec<AngleClass> {
        let mut v = vec![AngleClass::Zero, AngleClass::Pi];
        v.extend([-2, -1, 1, 2].map(AngleClass::PiUlps));
        v.extend((2..=16).map(AngleClass::NearPi));
        v.extend((1..=300).map(AngleClass::Tiny));
        v
    }
}

/// A generated case with its classes (for diagnostics).
#[derive(Clone, Copy, Debug)]
pub struct Case {
    pub axis: [f64; 3],
    pub angle: f64,
    pub axis_class: AxisClass,
    pub angle_class: AngleClass,
}

fn random_axis_of(class: AxisClass, rng: &mut SplitMix64) -> [f64; 3] {
    match class {
        AxisClass::Random => random_axis(rng),
        AxisClass::MixedSign => normalize_f64(*rng.pick(&MIXED_SIGN_DIRECTIONS)),
        AxisClass::Coordinate => *rng.pick(&COORDINATE_AXES),
    }
}

/// `n` deterministic cases mixing the classes: axes 50 % random, 30 % mixed
/// sign, 20 % coordinate; angles 35 % uniform in [0, π), 15 % π − 10^-k,
/// 8 % π ± 1–2 ulp, 4 % exactly π, 33 % 10^-k (k = 1..=300), 5 % zero.
pub fn labelled_cases(n: usize, seed: u64) -> Vec<Case> {
    let mut rng = SplitMix64::new(seed);
    (0..n)
        .map(|_| {
            let axis_class = match rng.below(10) {
                0..=4 => AxisClass::Random,
                5..=7 => AxisClass::MixedSign,
                _ => AxisClass::Coordinate,
            };
            let axis = random_axis_of(axis_class, &mut rng);
            let angle_class = match rng.below(100) {
                0..=34 => AngleClass::Uniform,
                35..=49 => AngleClass::NearPi(2 + rng.below(15) as u32),
                50..=57 => AngleClass::PiUlps(*rng.pick(&[-2, -1, 1, 2])),
                58..=61 => AngleClass::Pi,
                62..=94 => AngleClass::Tiny(1 + rng.below(300) as u32),
                _ => AngleClass::Zero,
            };
            let angle = angle_class.angle(&mut rng);
            Case {
                axis,
                angle,
                axis_class,
                angle_class,
            }
        })
        .collect()
}

/// `n` deterministic `(axis, angle)` cases mixing all classes (see
/// [`labelled_cases`]). The axes are unit-ish (normalised in f64 or exact
/// coordinate axes); the angles lie in [0, π + 2 ulp].
pub fn cases(n: usize, seed: u64) -> Vec<([f64; 3], f64)> {
    labelled_cases(n, seed)
        .into_iter()
        .map(|c| (c.axis, c.angle))
        .collect()
}

/// Every special angle (all of [`AngleClass::all_special`]) once with each
/// axis class: a random axis, a mixed-sign axis and a coordinate axis.
pub fn special_cases(seed: u64) -> Vec<Case> {
    let mut rng = SplitMix64::new(seed);
    let mut out = Vec::new();
    for angle_class in AngleClass::all_special() {
        for axis_class in [
            AxisClass::Random,
            AxisClass::MixedSign,
            AxisClass::Coordinate,
        ] {
            let axis = random_axis_of(axis_class, &mut rng);
            let angle = angle_class.angle(&mut rng);
            out.push(Case {
                axis,
                angle,
                axis_class,
                angle_class,
            });
        }
    }
    out
}
