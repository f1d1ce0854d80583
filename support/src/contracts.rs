//! The documented contracts of the public fallible constructors and
//! conversions, as functions that panic on a violation: the fuzz targets
//! (`fuzz/fuzz_targets/*.rs`, libFuzzer on nightly) and the stable tests
//! (`tests/contracts.rs`: a deterministic sweep of special values and the
//! committed corpus) call the same ones.
//!
//! Each family takes bytes, decodes them into inputs of `f64` and of `f32`
//! ([`Bytes`]: raw bit patterns, special values, and structured inputs
//! near the acceptance boundaries), and checks every entry point of the
//! family on them: no panic, an `Ok` value finite and within its stated
//! bound, an error among the documented ones and only when its condition
//! holds, round trips where documented.

#![allow(dead_code)]
// A contract that a NaN must fail is written `!(x <= limit)`: the negation
// is the point.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use core::fmt::{Debug, Display, LowerExp};

use hassenpflug::kinematics::{
    axis_rate_threshold, try_axis_rate_tensor_reference, try_axis_rate_tensor_turning,
    AngularVelocity, AxisAngleMotion, AxisRateError, Derivative, TimeStep,
};
use hassenpflug::{
    propagation, AxisAngleError, Column, EulerParameters, EulerParametersError, NormalizeError,
    Rotation, RotationMatrixError, Scalar, Tensor, Transform,
};

hassenpflug::frame! { S = "s"; R = "r"; }

/// The scalars the contracts run for.
pub trait Real: Scalar + Debug + Display + LowerExp {
    /// Bits of this type from the next bytes.
    fn raw(b: &mut Bytes) -> Self;
}

impl Real for f64 {
    fn raw(b: &mut Bytes) -> Self {
        f64::from_bits(b.u64())
    }
}

impl Real for f32 {
    fn raw(b: &mut Bytes) -> Self {
        f32::from_bits(b.u64() as u32)
    }
}

/// Special values of every kind, for any slot.
pub const SPECIAL: [f64; 24] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    1e-320,
    -1e-320,
    5e-324,
    1e-160,
    1e160,
    1e-300,
    1e300,
    f64::MAX,
    -f64::MAX,
    f64::MIN_POSITIVE,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
    f64::EPSILON,
    core::f64::consts::PI,
    core::f64::consts::FRAC_PI_2,
    1e-45,
    3.4e38,
];

/// A cursor over the fuzzer's bytes; past the end it reads zeros.
pub struct Bytes<'a> {
    data: &'a [u8],
    at: usize,
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Self { data, at: 0 }
    }

    pub fn u8(&mut self) -> u8 {
        let x = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        x
    }

    pub fn u64(&mut self) -> u64 {
        (0..8).fold(0, |acc, _| (acc << 8) | u64::from(self.u8()))
    }

    /// A number in [−1, 1] from two bytes.
    pub fn unit(&mut self) -> f64 {
        let x = u16::from(self.u8()) << 8 | u16::from(self.u8());
        f64::from(x) / 32767.5 - 1.0
    }

    /// One scalar, by a mode byte: raw bits, a special value, a number of
    /// order one, or one scaled by a power of ten.
    pub fn scalar<T: Real>(&mut self) -> T {
        let mode = self.u8();
        match mode % 4 {
            0 => T::raw(self),
            1 => lit(SPECIAL[usize::from(self.u8()) % SPECIAL.len()]),
            2 => lit(4.0 * self.unit()),
            _ => {
                let e = i32::from(self.u8() % 64) * 10 - 320;
                lit(self.unit() * 10f64.powi(e))
            }
        }
    }

    pub fn column<T: Real>(&mut self) -> [T; 3] {
        [self.scalar(), self.scalar(), self.scalar()]
    }

    /// A rotation's rows from a quaternion of four bytes pairs.
    pub fn rotation_rows(&mut self) -> [[f64; 3]; 3] {
        quaternion_rows([self.unit(), self.unit(), self.unit(), self.unit() + 1e-3])
    }

    /// A matrix, by a mode byte: raw or special elements; a rotation with
    /// each element moved by up to a few hundred ε; R₁ · diag · R₂ with
    /// singular values of any scales (near rank 2 and rank 1 included);
    /// a rotation near 0 or π; each scaled by a power of two.
    pub fn matrix<T: Real>(&mut self) -> [[T; 3]; 3] {
        let mode = self.u8() % 6;
        let rows: [[T; 3]; 3] = match mode {
            0 => [self.column(), self.column(), self.column()],
            1 => {
                let r = self.rotation_rows();
                let k = f64::from(self.u8()) - 128.0;
                let eps = lit::<T>(1.0).epsilon_f64();
                let m = r.map(|row| row.map(|x| x + k * eps * self.unit()));
                m.map(|row| row.map(lit))
            }
            2 => {
                let (a, b) = (self.rotation_rows(), self.rotation_rows());
                let sigma: [f64; 3] = core::array::from_fn(|_| {
                    let e = -i32::from(self.u8() % 40);
                    let sign = if self.u8().is_multiple_of(8) {
                        -1.0
                    } else {
                        1.0
                    };
                    sign * (1.0 + self.unit() * 0.5) * 10f64.powi(e)
                });
                let m: [[f64; 3]; 3] = core::array::from_fn(|i| {
                    core::array::from_fn(|j| (0..3).map(|k| a[i][k] * sigma[k] * b[k][j]).sum())
                });
                m.map(|row| row.map(lit))
            }
            3 => {
                let axis = [self.unit(), self.unit(), self.unit() + 1e-3];
                let small = 10f64.powi(-i32::from(self.u8() % 200));
                let angle = if self.u8().is_multiple_of(2) {
                    small
                } else {
                    core::f64::consts::PI - small
                };
                match Rotation::<S>::try_from_axis_angle(Column::from_array(axis), angle) {
                    Ok(r) => r.to_rows().map(|row| row.map(lit)),
                    Err(_) => [[T::zero(); 3]; 3],
                }
            }
            4 => {
                let r = self.rotation_rows();
                let i = usize::from(self.u8() % 9);
                let mut m = r.map(|row| row.map(lit::<T>));
                m[i / 3][i % 3] = self.scalar();
                m
            }
            _ => {
                let d = [self.scalar::<T>(), self.scalar(), self.scalar()];
                let o = T::zero();
                [[d[0], o, o], [o, d[1], o], [o, o, d[2]]]
            }
        };
        let power = i32::from(self.u8() % 16) * 40 - 300;
        if self.u8().is_multiple_of(2) {
            rows
        } else {
            let two = T::one() + T::one();
            rows.map(|row| row.map(|x| x * two.powi(power / 2) * two.powi(power - power / 2)))
        }
    }
}

/// The rows of the rotation by the unit quaternion q/|q|, q = (w, x, y, z),
/// by the standard formula: a proper rotation.
pub fn quaternion_rows(q: [f64; 4]) -> [[f64; 3]; 3] {
    let n = q.iter().map(|c| c * c).sum::<f64>().sqrt();
    let [w, x, y, z] = q.map(|c| c / n);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// An `f64` in `T`.
pub fn lit<T: Real>(x: f64) -> T {
    T::from(x).unwrap_or_else(T::nan)
}

trait Eps {
    fn epsilon_f64(self) -> f64;
}

impl<T: Real> Eps for T {
    fn epsilon_f64(self) -> f64 {
        T::epsilon().to_f64().unwrap_or(f64::NAN)
    }
}

fn eps<T: Real>() -> f64 {
    T::epsilon().to_f64().unwrap()
}

fn f<T: Real>(x: T) -> f64 {
    x.to_f64().unwrap_or(f64::NAN)
}

fn all_finite<T: Real>(xs: &[T]) -> bool {
    xs.iter().all(|x| x.is_finite())
}

/// The first element, by rows, that is not finite.
fn first_not_finite<T: Real>(rows: &[[T; 3]; 3]) -> Option<(usize, usize)> {
    (0..9)
        .map(|k| (k / 3, k % 3))
        .find(|&(i, j)| !rows[i][j].is_finite())
}

/// Whether the rows pass the rotation check with the default tolerance,
/// measured here independently, in `f64`.
pub fn is_rotation<T: Real>(rows: &[[T; 3]; 3], slack: f64) -> bool {
    let m = rows.map(|row| row.map(f));
    if !m.iter().flatten().all(|x| x.is_finite()) {
        return false;
    }
    // The check rounds in T: a few ε beyond the tolerance, measured here
    // exactly, still passes it.
    let tol = 128.0 * eps::<T>() * slack + 8.0 * eps::<T>();
    let gram_ok = (0..3).all(|i| {
        (0..3).all(|j| {
            let g: f64 = (0..3).map(|k| m[i][k] * m[j][k]).sum();
            (g - if i == j { 1.0 } else { 0.0 }).abs() <= tol
        })
    });
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    gram_ok && (det - 1.0).abs() <= 2.0 * tol
}

/// `try_from_rows`, `try_from_columns` and `orthonormalize` of `Transform`
/// and `Rotation`, and the axis and angle of every matrix they accept.
pub fn rotation_matrix(data: &[u8]) {
    let mut b = Bytes::new(data);
    rotation_matrix_for::<f64>(b.matrix());
    rotation_matrix_for::<f32>(b.matrix());
}

pub fn rotation_matrix_for<T: Real>(rows: [[T; 3]; 3]) {
    let checked = Transform::<S, R, T>::try_from_rows(rows);
    assert_eq!(
        checked.map(Transform::to_rows),
        Rotation::<S, T>::try_from_rows(rows).map(Rotation::to_rows)
    );
    let columns = core::array::from_fn(|j| Column::<S, T>::from_array(rows.map(|r| r[j])));
    assert_eq!(
        checked.map(Transform::to_rows),
        Transform::<S, R, T>::try_from_columns(columns).map(Transform::to_rows)
    );
    match checked {
        Ok(e) => {
            assert_eq!(e.to_rows(), rows, "round trip");
            assert!(is_rotation(&rows, 1.0 + 1e-9), "accepted {rows:?}");
            axis_angle_of_rotation(e.to_rotation());
        }
        Err(RotationMatrixError::NotFinite { row, column }) => {
            assert_eq!(first_not_finite(&rows), Some((row, column)));
        }
        Err(RotationMatrixError::NotOrthonormal {
            deviation,
            tolerance,
        }) => {
            assert!(first_not_finite(&rows).is_none());
            assert!(!(deviation <= tolerance), "{deviation:e} ≤ {tolerance:e}");
        }
        Err(RotationMatrixError::NotProper {
            determinant,
            tolerance,
        }) => {
            assert!(first_not_finite(&rows).is_none());
            assert!(!((determinant - T::one()).abs() <= tolerance));
        }
        Err(e) => panic!("try_from_rows: an undocumented error {e:?} for {rows:?}"),
    }
    // The polar factor does not depend on the scale: at a power of two
    // drawn from the matrix's own bits, the same answer, bit for bit,
    // wherever 2ʲ·M is M scaled exactly.
    let j = i32::try_from(f(rows[0][0]).to_bits() % 121).unwrap_or(0) - 60;
    let factor = T::from(2f64.powi(j)).unwrap_or_else(T::one);
    let scaled = rows.map(|row| row.map(|x| x * factor));
    let exact = scaled
        .iter()
        .flatten()
        .zip(rows.iter().flatten())
        .all(|(a, x)| f(*a / factor).to_bits() == f(*x).to_bits());
    if exact {
        let (one, other) = (
            Transform::<S, R, T>::try_orthonormalize(rows).map(Transform::to_rows),
            Transform::<S, R, T>::try_orthonormalize(scaled).map(Transform::to_rows),
        );
        match (one, other) {
            (Ok(a), Ok(b)) => assert!(
                a.iter()
                    .flatten()
                    .zip(b.iter().flatten())
                    .all(|(x, y)| f(*x).to_bits() == f(*y).to_bits()),
                "orthonormalize of {rows:?} and of 2^{j} times it: {a:?}, {b:?}"
            ),
            (Err(_), Err(_)) => {}
            (a, b) => panic!("orthonormalize of {rows:?}: {a:?}, at 2^{j}: {b:?}"),
        }
    }
    match Transform::<S, R, T>::try_orthonormalize(rows) {
        Ok(q) => {
            assert!(
                Transform::<S, R, T>::try_from_rows(q.to_rows()).is_ok(),
                "orthonormalize gave {:?} for {rows:?}",
                q.to_rows()
            );
            assert!(
                clearly_positive_by_a_margin(&rows, 0.25).unwrap_or(true),
                "{rows:?}"
            );
            is_the_polar_factor(&rows, &q.to_rows());
        }
        Err(RotationMatrixError::NotFinite { row, column }) => {
            assert_eq!(first_not_finite(&rows), Some((row, column)), "{rows:?}");
        }
        Err(RotationMatrixError::Degenerate { .. }) => {
            assert!(first_not_finite(&rows).is_none());
            assert!(
                !clearly_positive_by_a_margin(&rows, 4.0).unwrap_or(false),
                "orthonormalize refused {rows:?}, whose determinant is clearly positive"
            );
        }
        Err(e) => panic!("orthonormalize: an undocumented error {e:?} for {rows:?}"),
    }
}

/// `orthonormalize`'s Q of M against the polar factor, in double-double.
///
/// Backward: Q is the polar factor of a matrix within 8 ε ‖M‖_F of M,
/// that is H = Qᵀ M is symmetric and positive semi-definite to that
/// (‖H − Hᵀ‖_F/2 ≤ 8 ε ‖M‖_F, and ½(H + Hᵀ) + 8 ε ‖M‖_F I positive
/// definite; measured 1.57 ε). This keeps the direction in which M is well determined
/// (σ₁ ≫ σ₂) to a few ε whatever σ₂ and σ₃.
///
/// Forward: every element within 8 ε (1 + σ₁/(σ₂ + σ₃)) of the
/// double-double polar factor, with σ₁/(σ₂ + σ₃) ≤ 1.2 ‖M‖²_F/‖cof M‖_F
/// (‖cof M‖²_F = σ₁²σ₂² + σ₁²σ₃² + σ₂²σ₃², ‖M‖_F ≥ σ₁); skipped where
/// the double-double iteration itself does not settle.
fn is_the_polar_factor<T: Real>(rows: &[[T; 3]; 3], q: &[[T; 3]; 3]) {
    use crate::dd_algebra::{self, Dd3};
    use crate::double_double::Dd;
    let m = rows.map(|row| row.map(f));
    let largest = m.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
    // M scaled exactly to a largest element in [1, 2), so that no
    // product below leaves the range; Q does not change.
    let k = largest.log2().floor() as i32;
    let m = dd_algebra::from_f64(m).map(|row| row.map(|x| x.ldexp(-k)));
    let q = dd_algebra::from_f64(q.map(|row| row.map(f)));
    let eps = eps::<T>();
    let size = dd_algebra::frobenius(&m);
    let tolerance = size * (8.0 * eps);
    let h = dd_algebra::mul(&dd_algebra::transpose(&q), &m);
    let skew: Dd3 = core::array::from_fn(|i| core::array::from_fn(|j| (h[i][j] - h[j][i]) * 0.5));
    let asymmetry = dd_algebra::frobenius(&skew);
    assert!(
        asymmetry <= tolerance,
        "orthonormalize of {rows:?}: QᵀM is {:e} ‖M‖ from symmetric",
        (asymmetry / size).to_f64()
    );
    // Cholesky of ½(H + Hᵀ) + τI: every pivot positive.
    let mut a: Dd3 = core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            (h[i][j] + h[j][i]) * 0.5 + if i == j { tolerance } else { Dd::ZERO }
        })
    });
    for p in 0..3 {
        assert!(
            a[p][p] > Dd::ZERO,
            "orthonormalize of {rows:?}: QᵀM is not positive semi-definite (pivot {p})"
        );
        let pivot = a[p];
        for row in a.iter_mut().skip(p + 1) {
            let l = row[p] / pivot[p];
            for (x, y) in row.iter_mut().zip(pivot).skip(p + 1) {
                *x -= l * y;
            }
        }
    }
    let Some(polar) = dd_algebra::polar_factor(dd_algebra::to_f64(&m)) else {
        return;
    };
    let cofactor = dd_algebra::frobenius(&dd_algebra::cofactor(&m));
    let condition = (size.sqr() / cofactor).to_f64() * 1.2;
    let bound = 8.0 * eps * (1.0 + condition);
    let apart = (0..9).fold(0.0f64, |w, n| {
        w.max((q[n / 3][n % 3] - polar[n / 3][n % 3]).abs().to_f64())
    });
    assert!(
        apart <= bound,
        "orthonormalize of {rows:?}: {apart:e} from the polar factor, beyond {bound:e}"
    );
}

/// det M against `8 ε · factor` times the magnitude of its six products,
/// on M scaled by a power of two (exact) to a largest element in [1, 2),
/// in `f64`, or `None` for a non-finite matrix. With `factor` < 1 it is
/// what any acceptance must satisfy; with `factor` > 1 what any refusal
/// must not.
fn clearly_positive_by_a_margin<T: Real>(rows: &[[T; 3]; 3], factor: f64) -> Option<bool> {
    let m = rows.map(|row| row.map(f));
    if !m.iter().flatten().all(|x| x.is_finite()) {
        return None;
    }
    let largest = m.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
    if largest == 0.0 {
        return Some(false);
    }
    let k = largest.log2().floor() as i32;
    let m = m.map(|row| row.map(|x| x * 2f64.powi(-k / 2) * 2f64.powi(-k + k / 2)));
    let a = m.map(|row| row.map(f64::abs));
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    let magnitude = a[0][0] * (a[1][1] * a[2][2] + a[1][2] * a[2][1])
        + a[0][1] * (a[1][2] * a[2][0] + a[1][0] * a[2][2])
        + a[0][2] * (a[1][0] * a[2][1] + a[1][1] * a[2][0]);
    let largest = m.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
    let floor = f(T::min_positive_value()) * factor * largest.powi(3);
    let own_rounding = 4.0 * f64::EPSILON * magnitude * if factor > 1.0 { 1.0 } else { -1.0 };
    Some(det > 8.0 * eps::<T>() * factor * magnitude + own_rounding && det > floor)
}

/// The axis and angle of an accepted rotation: a unit axis, an angle in
/// [0, π], and exp of the log the same rotation.
fn axis_angle_of_rotation<T: Real>(r: Rotation<S, T>) {
    let (axis, angle) = r.axis_angle();
    assert!(
        (f(axis.norm_squared()) - 1.0).abs() <= 8.0 * eps::<T>(),
        "axis {:?} of {:?} is not unit",
        axis.to_array(),
        r.to_rows()
    );
    assert!(angle >= T::zero() && angle <= T::PI(), "angle {angle}");
    assert_eq!(f(r.angle()), f(angle));
    let back = Rotation::<S, T>::exp(r.log());
    assert!(is_rotation(&back.to_rows(), 1.0));
}

/// The constructors of Euler parameters from four numbers, from an axis
/// and an angle, from a rotation vector and from a matrix.
pub fn euler_parameters(data: &[u8]) {
    let mut b = Bytes::new(data);
    euler_parameters_for::<f64>(&mut b);
    euler_parameters_for::<f32>(&mut b);
}

fn quaternion<T: Real>(b: &mut Bytes) -> [T; 4] {
    match b.u8() % 3 {
        0 => [b.scalar(), b.scalar(), b.scalar(), b.scalar()],
        1 => {
            // Near unit: a unit quaternion times 1 + k ε.
            let q = [b.unit(), b.unit(), b.unit(), b.unit() + 1e-3];
            let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
            let k = f64::from(b.u8()) - 128.0;
            q.map(|x| lit(x / n * (1.0 + k * eps::<T>())))
        }
        _ => {
            let q = [b.unit(), b.unit(), b.unit(), b.unit()];
            let e = i32::from(b.u8() % 64) * 10 - 320;
            q.map(|x| lit(x * 10f64.powi(e)))
        }
    }
}

fn euler_parameters_for<T: Real>(b: &mut Bytes) {
    let q: [T; 4] = quaternion(b);
    let tolerance = f(EulerParameters::<S, R, T>::tolerance());
    let square = q.iter().map(|&x| f(x) * f(x)).sum::<f64>();
    match EulerParameters::<S, R, T>::try_from_wxyz(q) {
        Ok(p) => {
            assert!((square - 1.0).abs() <= tolerance + 4.0 * eps::<T>());
            unit_parameters(p, q);
        }
        Err(EulerParametersError::NotFinite { index }) => {
            assert_eq!(q.iter().position(|x| !x.is_finite()), Some(index));
        }
        Err(EulerParametersError::NotUnit { deviation, .. }) => {
            assert!(all_finite(&q));
            assert!(!(f(deviation).abs() <= tolerance));
        }
        Err(e) => panic!("try_from_wxyz: undocumented {e:?}"),
    }
    let [w, x, y, z] = q;
    let xyzw = [x, y, z, w];
    match (
        EulerParameters::<S, R, T>::try_from_xyzw(xyzw),
        EulerParameters::<S, R, T>::try_from_wxyz(q),
    ) {
        (Ok(a), Ok(b)) => assert_eq!(a.to_wxyz(), b.to_wxyz()),
        (Err(EulerParametersError::NotFinite { index }), Err(_)) => {
            assert_eq!(xyzw.iter().position(|v| !v.is_finite()), Some(index));
        }
        (Err(a), Err(b)) => assert_eq!(a, b),
        (a, b) => panic!("try_from_xyzw {a:?} against try_from_wxyz {b:?}"),
    }
    match EulerParameters::<S, R, T>::try_normalize_wxyz(q) {
        Ok(p) => unit_parameters(p, q),
        Err(EulerParametersError::NotFinite { index }) => {
            assert!(!q[index].is_finite());
        }
        Err(EulerParametersError::Zero) => assert!(q.iter().all(|x| *x == T::zero())),
        Err(e) => panic!("normalize: undocumented {e:?}"),
    }
    let (axis, angle) = (b.column::<T>(), b.scalar::<T>());
    // In degrees: the radians constructor's answer at x · π/180, errors
    // included.
    assert_eq!(
        Rotation::<S, T>::try_from_axis_angle_degrees(Column::from_array(axis), angle),
        Rotation::<S, T>::try_from_axis_angle(Column::from_array(axis), angle.to_radians())
    );
    assert_eq!(
        EulerParameters::<S, R, T>::try_from_axis_angle_degrees(Column::from_array(axis), angle),
        EulerParameters::<S, R, T>::try_from_axis_angle(
            Column::from_array(axis),
            angle.to_radians()
        )
    );
    let from_rotation = Rotation::<S, T>::try_from_axis_angle(Column::from_array(axis), angle);
    let from_parameters =
        EulerParameters::<S, R, T>::try_from_axis_angle(Column::from_array(axis), angle);
    match (from_rotation, from_parameters) {
        (Ok(r), Ok(p)) => {
            assert!(is_rotation(&r.to_rows(), 1.0));
            assert!(p.to_wxyz()[0] >= T::zero());
            unit_parameters(p, p.to_wxyz());
        }
        (Err(e), Err(g)) => {
            assert_eq!(e, g);
            let axis_ok = all_finite(&axis) && axis.iter().any(|x| *x != T::zero());
            match e {
                AxisAngleError::NonFiniteAngle => assert!(!angle.is_finite()),
                AxisAngleError::ZeroAxis => {
                    assert!(angle.is_finite() && axis.iter().all(|x| *x == T::zero()))
                }
                AxisAngleError::NonFiniteAxis => {
                    assert!(angle.is_finite() && !all_finite(&axis))
                }
                e => panic!("from_axis_angle: undocumented {e:?}"),
            }
            assert!(!(axis_ok && angle.is_finite()));
        }
        (r, p) => panic!("from_axis_angle: {r:?} against {p:?}"),
    }
    let u = b.column::<T>();
    let norm_finite = Column::<S, T>::from_array(u).norm().is_finite();
    match EulerParameters::<S, R, T>::try_exp(Column::from_array(u)) {
        Ok(p) => {
            assert!(norm_finite);
            assert!(p.to_wxyz()[0] >= T::zero());
            unit_parameters(p, p.to_wxyz());
        }
        Err(AxisAngleError::NonFiniteRotationVector) => assert!(!norm_finite),
        Err(e) => panic!("from_rotation_vector: undocumented {e:?}"),
    }
    match Rotation::<S, T>::try_exp(Column::from_array(u)) {
        Ok(r) => {
            assert!(norm_finite);
            assert!(is_rotation(&r.to_rows(), 1.0), "exp {u:?}");
        }
        Err(AxisAngleError::NonFiniteRotationVector) => {
            assert!(!norm_finite);
            assert!(!Rotation::<S, T>::exp(Column::from_array(u)).is_finite());
        }
        Err(e) => panic!("try_exp: undocumented {e:?}"),
    }
    let rows = b.matrix::<T>();
    if let Ok(e) = Transform::<S, R, T>::try_from_rows(rows) {
        let p = EulerParameters::from_transform(e);
        unit_parameters(p, p.to_wxyz());
    }
}

/// Parameters that a checked constructor gave: finite, unit within 4 ε,
/// the sign of `given`, and an E(q) that passes the rotation check.
fn unit_parameters<T: Real>(p: EulerParameters<S, R, T>, given: [T; 4]) {
    let q = p.to_wxyz();
    assert!(all_finite(&q), "{q:?}");
    assert!(
        f(p.norm_error()).abs() <= 4.0 * eps::<T>(),
        "|q|² − 1 = {:e}",
        p.norm_error()
    );
    for (a, g) in q.iter().zip(given) {
        assert!(
            !(*a * g < T::zero()),
            "the sign of {given:?} not kept: {q:?}"
        );
    }
    assert!(
        Transform::<S, R, T>::try_from_rows(p.to_transform().to_rows()).is_ok(),
        "E(q) of {q:?} is not a rotation"
    );
}

/// `Column::try_normalize`, `norm` and `try_normalize_slice`.
pub fn normalize(data: &[u8]) {
    let mut b = Bytes::new(data);
    normalize_for::<f64>(&mut b);
    normalize_for::<f32>(&mut b);
}

fn normalize_for<T: Real>(b: &mut Bytes) {
    let columns: [[T; 3]; 4] = core::array::from_fn(|_| b.column());
    for c in columns {
        let x = Column::<S, T>::from_array(c);
        // In double-double, after an exact power-of-two rescaling, so that
        // a norm within rounding of the largest number is finite here too.
        let reference = if all_finite(&c) {
            crate::reference::norm(c.map(f)).to_f64()
        } else {
            f64::INFINITY
        };
        let norm = f(x.norm());
        if reference.is_finite() && reference <= f(T::max_value()) {
            assert!(
                norm.is_finite(),
                "norm of {c:?} is {norm:e}, not {reference:e}"
            );
            assert!(
                (norm - reference).abs()
                    <= 2.0 * eps::<T>() * reference + f(T::min_positive_value()) * 4.0,
                "norm of {c:?}: {norm:e}, not {reference:e}"
            );
        }
        match x.try_normalize() {
            Ok(u) => {
                assert!(all_finite(&u.to_array()));
                assert!(
                    (f(u.norm()) - 1.0).abs() <= 2.0 * eps::<T>(),
                    "{:?}",
                    u.to_array()
                );
                for (a, g) in u.to_array().iter().zip(c) {
                    assert!(!(*a * g < T::zero()));
                }
            }
            Err(NormalizeError::Zero) => assert!(c.iter().all(|v| *v == T::zero())),
            Err(NormalizeError::NotFinite) => assert!(!all_finite(&c)),
            Err(e) => panic!("try_normalize: undocumented {e:?}"),
        }
    }
    let input = columns.map(Column::<S, T>::from_array);
    let mut output = [Column::<S, T>::zero(); 4];
    let result = Column::try_normalize_slice(&input, &mut output);
    let one_by_one = input.map(|x| x.try_normalize());
    for (i, (o, single)) in output.iter().zip(one_by_one).enumerate() {
        match single {
            Ok(u) => assert_eq!(o.to_array().map(f), u.to_array().map(f)),
            Err(_) => assert_eq!(
                o.to_array().map(|v| f(v).to_bits()),
                input[i].to_array().map(|v| f(v).to_bits())
            ),
        }
    }
    match result {
        Ok(()) => assert!(one_by_one.iter().all(Result::is_ok)),
        Err(e) => {
            assert_eq!(Some(e.index), one_by_one.iter().position(Result::is_err));
            assert_eq!(e.refused, one_by_one.iter().filter(|r| r.is_err()).count());
        }
    }
}

/// `Tensor::try_inverse`.
pub fn inverse(data: &[u8]) {
    let mut b = Bytes::new(data);
    inverse_for::<f64>(b.matrix());
    inverse_for::<f32>(b.matrix());
}

pub fn inverse_for<T: Real>(rows: [[T; 3]; 3]) {
    let x = Tensor::<S, R, T>::from_rows(rows);
    match x.try_inverse() {
        Some(inverse) => {
            assert!(inverse.is_finite(), "{rows:?}");
            assert!(all_finite(rows.as_flattened()));
            // A diagonal matrix's inverse is the reciprocals, within the four
            // roundings of adj/det.
            let off_diagonal = (0..9)
                .filter(|k| k % 4 != 0)
                .all(|k| rows[k / 3][k % 3] == T::zero());
            if off_diagonal {
                let inv = inverse.to_rows();
                for i in 0..3 {
                    let want = 1.0 / f(rows[i][i]);
                    let got = f(inv[i][i]);
                    // A subnormal result has absolute spacing MIN_POSITIVE·ε.
                    let spacing = f(T::min_positive_value()) * eps::<T>();
                    assert!(
                        (got - want).abs() <= 2.0 * eps::<T>() * want.abs() + 2.0 * spacing,
                        "1/{} gave {got:e}, not {want:e}",
                        rows[i][i]
                    );
                }
            }
        }
        None => {
            // Refused: a non-finite element, a zero row, a singular matrix,
            // or an inverse beyond the range.
            let m = rows.map(|r| r.map(f));
            if m.iter().flatten().all(|v| v.is_finite())
                && m.iter().all(|r| r.iter().any(|v| *v != 0.0))
            {
                let scaled = m.map(|r| {
                    let k = r.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                    r.map(|v| v / k)
                });
                let det = scaled[0][0]
                    * (scaled[1][1] * scaled[2][2] - scaled[1][2] * scaled[2][1])
                    - scaled[0][1] * (scaled[1][0] * scaled[2][2] - scaled[1][2] * scaled[2][0])
                    + scaled[0][2] * (scaled[1][0] * scaled[2][1] - scaled[1][1] * scaled[2][0]);
                // Far from singular and well in range: it had to be given.
                let in_range = m
                    .iter()
                    .flatten()
                    .all(|v| *v == 0.0 || (v.abs() > 1e-30 && v.abs() < 1e30));
                assert!(
                    !(det.abs() > 1e-3 && in_range),
                    "try_inverse refused {rows:?}, det of the equilibrated rows {det:e}"
                );
            }
        }
    }
}

/// `AxisAngleMotion::try_new`, `from_turning`, `from_reference` and the K
/// tensors of (3.20).
pub fn axis_angle_motion(data: &[u8]) {
    let mut b = Bytes::new(data);
    axis_angle_motion_for::<f64>(&mut b);
    axis_angle_motion_for::<f32>(&mut b);
}

fn axis_angle_motion_for<T: Real>(b: &mut Bytes) {
    let (axis, angle, rate, angle_rate, w) = (
        b.column::<T>(),
        b.scalar::<T>(),
        b.column::<T>(),
        b.scalar::<T>(),
        b.column::<T>(),
    );
    let axis_ok = all_finite(&axis) && axis.iter().any(|x| *x != T::zero());
    match AxisAngleMotion::<S, R, T>::try_new(
        Column::from_array(axis),
        angle,
        Derivative::from_array(rate),
        angle_rate,
    ) {
        Ok(m) => {
            assert!(axis_ok && angle.is_finite() && angle_rate.is_finite() && all_finite(&rate));
            let a = m.axis();
            assert!((f(a.norm()) - 1.0).abs() <= 2.0 * eps::<T>());
            let r = m.axis_rate().to_column();
            assert!(r.is_finite());
            assert!(
                f(a.dot(r)).abs()
                    <= 8.0 * eps::<T>() * f(Column::<S, T>::from_array(rate).norm())
                        + f(T::min_positive_value()),
                "ȧ {:?} not ⟂ ā {:?} (from {rate:?}, {axis:?})",
                r.to_array(),
                a.to_array()
            );
        }
        Err(AxisAngleError::NonFiniteAngle) => assert!(!angle.is_finite()),
        Err(AxisAngleError::ZeroAxis) => assert!(axis.iter().all(|x| *x == T::zero())),
        Err(AxisAngleError::NonFiniteAxis) => assert!(!all_finite(&axis)),
        Err(AxisAngleError::NonFiniteRate) => {
            assert!(axis_ok && angle.is_finite());
        }
        Err(e) => panic!("AxisAngleMotion::try_new: undocumented {e:?}"),
    }
    let singular = !(f((angle * lit(0.5)).sin()).abs() >= f(axis_rate_threshold::<T>()));
    let turning = AxisAngleMotion::<S, R, T>::try_from_turning(
        Column::from_array(axis),
        angle,
        AngularVelocity::from_array(w),
    );
    let reference = AxisAngleMotion::<S, R, T>::try_from_reference(
        Column::from_array(axis),
        angle,
        AngularVelocity::from_array(w),
    );
    for m in [turning, reference] {
        match m {
            Ok(m) => {
                assert!(all_finite(&w) && axis_ok && angle.is_finite() && !singular);
                assert!(m.axis().is_finite() && m.axis_rate().is_finite());
                assert!(m.angle_rate().is_finite());
            }
            Err(AxisRateError::NonFiniteAngularVelocity) => assert!(!all_finite(&w)),
            Err(AxisRateError::Singular { .. }) => assert!(singular),
            Err(AxisRateError::AxisAngle(_)) => {
                assert!(!axis_ok || !angle.is_finite() || all_finite(&w));
            }
            Err(e) => panic!("from_turning: undocumented {e:?}"),
        }
    }
    for k in [
        try_axis_rate_tensor_turning::<S, R, T>(Column::from_array(axis), angle)
            .map(|t| t.to_rows()),
        try_axis_rate_tensor_reference::<S, T>(Column::from_array(axis), angle)
            .map(|t| t.to_rows()),
    ] {
        match k {
            Ok(k) => {
                assert!(axis_ok && angle.is_finite() && !singular);
                assert!(all_finite(k.as_flattened()));
            }
            Err(AxisRateError::Singular { .. }) => assert!(singular),
            Err(AxisRateError::AxisAngle(_)) => assert!(!axis_ok || !angle.is_finite()),
            Err(e) => panic!("axis_rate_tensor: undocumented {e:?}"),
        }
    }
}

/// The four attitude steps, and slerp: a rotation, or NaN for non-finite
/// or overflowing input; never a finite matrix that is no rotation.
pub fn attitude(data: &[u8]) {
    let mut b = Bytes::new(data);
    attitude_for::<f64>(&mut b);
    attitude_for::<f32>(&mut b);
}

fn attitude_for<T: Real>(b: &mut Bytes) {
    let e = Transform::<S, R, T>::try_from_rows(b.rotation_rows().map(|r| r.map(lit)))
        .unwrap_or_else(|_| Transform::identity());
    let (w, t, dt) = (b.column::<T>(), b.scalar::<T>(), b.scalar::<T>());
    let omega = |_: T| AngularVelocity::<R, R, S, T>::from_array(w);
    // A step's products overflow for |ω̄| beyond √MAX, whatever Δt.
    let speed = f(Column::<S, T>::from_array(w).norm());
    let modest = all_finite(&w)
        && t.is_finite()
        && dt.is_finite()
        && speed <= f(T::max_value()).sqrt()
        && speed * f(dt).abs() <= 10.0;
    for next in [
        propagation::direct_step(e, t, TimeStep(dt), omega),
        propagation::exponential_step(e, t, TimeStep(dt), omega),
        propagation::rkmk4_step(e, t, TimeStep(dt), omega),
    ] {
        let rows = next.to_rows();
        if next.is_finite() {
            assert!(is_rotation(&rows, 1.0), "a step gave {rows:?}");
        } else {
            assert!(rows.iter().flatten().all(|x| x.is_nan()), "{rows:?}");
            assert!(!modest, "a step gave NaN for ω̄ {w:?}, Δt {dt}");
        }
    }
    let q = EulerParameters::from_transform(e);
    let next = propagation::euler_parameters_rk4_step(q, t, TimeStep(dt), omega);
    if next.is_finite() {
        assert!(f(next.norm_error()).abs() <= 4.0 * eps::<T>());
    } else {
        assert!(!modest);
    }
    let (r0, r1) = (
        e.to_rotation(),
        Rotation::<S, T>::try_from_rows(b.rotation_rows().map(|r| r.map(lit)))
            .unwrap_or_else(|_| Rotation::identity()),
    );
    let s = b.scalar::<T>();
    let between = r0.slerp(r1, s);
    if between.is_finite() {
        assert!(is_rotation(&between.to_rows(), 1.0));
    } else {
        assert!(!(s.is_finite() && f(s).abs() <= 1e6));
    }
    let (q0, q1) = (
        EulerParameters::from_rotation(r0),
        EulerParameters::from_rotation(r1),
    );
    let between = q0.slerp(q1, s);
    if between.is_finite() {
        assert!(f(between.norm_error()).abs() <= 4.0 * eps::<T>());
    } else {
        assert!(!(s.is_finite() && f(s).abs() <= 1e6));
    }
}

/// Euler parameters from a rotation, as the tests of slerp need them.
trait FromRotation<T> {
    fn from_rotation(r: Rotation<S, T>) -> Self;
}

impl<T: Real> FromRotation<T> for EulerParameters<S, R, T> {
    fn from_rotation(r: Rotation<S, T>) -> Self {
        EulerParameters::from_transform(Transform::<S, S, T>::from_rotation(r).retag::<S, R>())
    }
}

/// `Pose::try_from_homogeneous`, the round trip, and `interpolate`.
pub fn pose(data: &[u8]) {
    let mut b = Bytes::new(data);
    pose_for::<f64>(&mut b);
    pose_for::<f32>(&mut b);
}

fn pose_for<T: Real>(b: &mut Bytes) {
    use hassenpflug::{Point, Pose, PoseError};
    let block = b.matrix::<T>();
    let origin = b.column::<T>();
    let bottom: [T; 4] = match b.u8() % 4 {
        0 => [b.scalar(), b.scalar(), b.scalar(), b.scalar()],
        _ => [T::zero(), T::zero(), T::zero(), T::one()],
    };
    let rows: [[T; 4]; 4] = core::array::from_fn(|i| {
        if i == 3 {
            bottom
        } else {
            [block[i][0], block[i][1], block[i][2], origin[i]]
        }
    });
    let first_not_finite = (0..16)
        .map(|k| (k / 4, k % 4))
        .find(|&(i, j)| !rows[i][j].is_finite());
    match Pose::<S, R, T>::try_from_homogeneous(rows) {
        Ok(x) => {
            assert_eq!(x.to_homogeneous(), rows, "round trip");
            assert!(is_rotation(&block, 1.0), "{block:?}");
            assert!(x.is_finite());
        }
        Err(PoseError::NotFinite { row, column }) => {
            assert_eq!(first_not_finite, Some((row, column)));
        }
        Err(PoseError::BottomRow { deviation }) => {
            assert!(first_not_finite.is_none());
            let want = [T::zero(), T::zero(), T::zero(), T::one()];
            let d = bottom
                .iter()
                .zip(want)
                .fold(T::zero(), |d, (x, w)| d.max((*x - w).abs()));
            assert_eq!(f(deviation), f(d));
            assert!(deviation > T::zero());
        }
        Err(PoseError::Rotation(e)) => {
            assert!(first_not_finite.is_none());
            assert_eq!(
                Transform::<S, R, T>::try_from_rows(block).map(|_| ()),
                Err(e)
            );
        }
        Err(e) => panic!("try_from_homogeneous: undocumented {e:?}"),
    }
    // Interpolation between two poses: exact at the ends, a pose between.
    let ends: [Pose<S, R, T>; 2] = core::array::from_fn(|_| {
        let e = Transform::try_from_rows(b.rotation_rows().map(|r| r.map(lit)))
            .unwrap_or_else(|_| Transform::identity());
        let o: [T; 3] = core::array::from_fn(|_| lit(4.0 * b.unit()));
        Pose::new(e, Point::from_array(o))
    });
    let t = b.scalar::<T>();
    assert_eq!(ends[0].interpolate(ends[1], T::zero()), ends[0]);
    assert_eq!(ends[0].interpolate(ends[1], T::one()), ends[1]);
    let between = ends[0].interpolate(ends[1], t);
    if t.is_finite() && f(t).abs() <= 1e6 {
        assert!(
            is_rotation(&between.transform().to_rows(), 1.0),
            "interpolate at {t}: {:?}",
            between.transform().to_rows()
        );
        assert!(between.origin().is_finite());
    }
}

/// The equatorial radius of WGS 84, metres: the scale at which a geodetic
/// round trip rounds.
const EARTH: f64 = 6_378_137.0;

/// `Geodetic::try_new`, `from_degrees`, `from_ecef` and the round trips.
pub fn geodetic(data: &[u8]) {
    use hassenpflug::Point;
    use hassenpflug_frames::{Ecef, Geodetic, GeodeticError};
    let mut b = Bytes::new(data);
    let (lat, lon, h) = (b.scalar::<f64>(), b.scalar::<f64>(), b.scalar::<f64>());
    match Geodetic::try_new(lat, lon, h) {
        Ok(g) => {
            assert!(lat.abs() <= core::f64::consts::FRAC_PI_2 && lon.is_finite() && h.is_finite());
            let x = g.to_ecef();
            if x.is_finite() && h.abs() < 1e9 {
                let back = Geodetic::try_from_ecef(x).expect("a finite ECEF position");
                let again = back.to_ecef();
                // (N + h) cos φ rounds at the scale of the Earth's radius.
                let scale = EARTH + x.to_column().norm();
                assert!(
                    (again - x).norm() <= 8.0 * f64::EPSILON * scale,
                    "{lat}, {lon}, {h}: {:?} came back as {:?}",
                    x.to_array(),
                    again.to_array()
                );
            }
        }
        Err(GeodeticError::Latitude(x)) => assert!(!(x.abs() <= core::f64::consts::FRAC_PI_2)),
        Err(GeodeticError::Longitude(x)) => assert!(!x.is_finite()),
        Err(GeodeticError::Height(x)) => assert!(!x.is_finite()),
        Err(e) => panic!("Geodetic::try_new: undocumented {e:?}"),
    }
    let x = b.column::<f64>();
    match Geodetic::try_from_ecef(Point::<Ecef>::from_array(x)) {
        Ok(g) => {
            assert!(all_finite(&x));
            let back = g.to_ecef();
            let d = Column::<Ecef>::from_array(x).norm();
            if d < 1e9 && d > 1e-300 {
                assert!(
                    (back - Point::from_array(x)).norm() <= 8.0 * f64::EPSILON * (EARTH + d),
                    "{x:?} came back as {:?}",
                    back.to_array()
                );
            }
        }
        Err(GeodeticError::EcefNotFinite { index }) => {
            assert_eq!(x.iter().position(|v| !v.is_finite()), Some(index));
        }
        Err(GeodeticError::Height(_)) => assert!(Column::<Ecef>::from_array(x).norm() > 1e300),
        Err(e) => panic!("Geodetic::try_from_ecef: undocumented {e:?}"),
    }
}

/// `AzElRange::try_new`, `AzElRange::try_from_point` and a site's local level from
/// fuzzed coordinates (`LocalLevel::assume_at`): what each accepts and
/// refuses, and the round trips within their bounds.
pub fn site(data: &[u8]) {
    use core::f64::consts::{FRAC_PI_2, TAU};
    use hassenpflug::Point;
    use hassenpflug_frames::{AzElRange, AzElRangeError, Enu, Geodetic, LocalLevel, Ned};
    hassenpflug_frames::site! {
        /// The site the fuzzer moves about.
        Fuzzed = "fuzzed";
    }
    let mut b = Bytes::new(data);
    let (az, el, range) = (b.scalar::<f64>(), b.scalar::<f64>(), b.scalar::<f64>());
    match AzElRange::<Enu<Fuzzed>>::try_new(az, el, range) {
        Ok(look) => {
            assert!(az.is_finite() && el.abs() <= FRAC_PI_2 && range >= 0.0 && range.is_finite());
            assert_eq!(
                (look.azimuth(), look.elevation(), look.range()),
                (az, el, range)
            );
            let p = look.to_point();
            assert!(p.is_finite(), "{look:?} gave {p:?}");
            // The angles and the range come back at every range, within
            // 4 ε and the absolute rounding of subnormal elements, as the
            // docs state it: 2⁻¹⁰⁷⁴ m over ρ cos β for the azimuth, over ρ
            // for the elevation.
            // Within 4 ε of the largest finite number the point's norm can
            // round past it: then `Range(inf)`, as the docs say.
            let tiny = f64::from_bits(1);
            if range > 0.0
                && range <= f64::MAX * (1.0 - 4.0 * f64::EPSILON)
                && el.abs() < FRAC_PI_2 - 1e-6
            {
                let back = AzElRange::try_from_point(p)
                    .unwrap_or_else(|e| panic!("{look:?} gave {p:?}, then {e:?}"));
                assert!(
                    (back.range() - range).abs() <= 4.0 * f64::EPSILON * range + 4.0 * tiny,
                    "{look:?} came back as {back:?}"
                );
                assert!(
                    (back.elevation() - el).abs() <= 4.0 * f64::EPSILON + 4.0 * tiny / range,
                    "{look:?} came back as {back:?}"
                );
                let reduced = az.rem_euclid(TAU);
                let d = (back.azimuth() - reduced).abs();
                let d = d.min((d - TAU).abs());
                // The azimuth as given may be large: its reduction rounds.
                assert!(
                    d <= 8.0 * f64::EPSILON * az.abs().max(1.0) + 4.0 * tiny / (range * el.cos()),
                    "{az} came back as {}",
                    back.azimuth()
                );
            }
        }
        Err(AzElRangeError::Azimuth(x)) => assert!(!x.is_finite() && x.to_bits() == az.to_bits()),
        Err(AzElRangeError::Elevation(x)) => {
            assert!(az.is_finite() && !(x.abs() <= FRAC_PI_2) && x.to_bits() == el.to_bits());
        }
        Err(AzElRangeError::Range(x)) => {
            assert!(az.is_finite() && el.abs() <= FRAC_PI_2);
            assert!(!(x >= 0.0 && x.is_finite()) && x.to_bits() == range.to_bits());
        }
        Err(e) => panic!("AzElRange::try_new: undocumented {e:?}"),
    }
    let x = b.column::<f64>();
    match AzElRange::<Enu<Fuzzed>>::try_from_point(Point::<Enu<Fuzzed>>::from_array(x)) {
        Ok(look) => {
            assert!(all_finite(&x));
            assert!((0.0..TAU).contains(&look.azimuth()), "{look:?}");
            assert!(
                look.elevation().abs() <= FRAC_PI_2 && look.range() >= 0.0,
                "{look:?}"
            );
            // Back within 8 ε of the range, and the absolute rounding of
            // subnormal elements, at every scale.
            let size = look.range();
            let back = look.to_point();
            assert!(
                (back - Point::from_array(x)).norm()
                    <= 8.0 * f64::EPSILON * size + 8.0 * f64::from_bits(1),
                "{x:?} came back as {back:?}"
            );
        }
        Err(AzElRangeError::NotFinite { index }) => {
            assert_eq!(x.iter().position(|v| !v.is_finite()), Some(index));
        }
        Err(AzElRangeError::Range(r)) => {
            // Only a norm that rounds beyond the largest finite number.
            assert!(all_finite(&x) && r == f64::INFINITY);
            assert!(!crate::reference::norm(x).to_f64().is_finite(), "{x:?}");
        }
        Err(e) => panic!("AzElRange::try_from_point: undocumented {e:?}"),
    }
    let (lat, lon, h) = (b.scalar::<f64>(), b.scalar::<f64>(), b.scalar::<f64>());
    let d = b.column::<f64>();
    if let Ok(g) = Geodetic::try_new(lat, lon, h) {
        let site = LocalLevel::<Fuzzed>::assume_at(g);
        assert_eq!(site.origin(), g.to_ecef());
        assert!(site.ecef_from_ned().orthonormality_error() <= 4.0 * f64::EPSILON);
        let size = Point::<Ned<Fuzzed>>::from_array(d).to_column().norm();
        if all_finite(&d) && h.abs() < 1e7 && size < 1e7 {
            let p = site.ecef_of_ned(Point::from_array(d));
            assert!(p.is_finite());
            let scale = EARTH + h.abs() + size;
            let back = site.ned_of(p);
            assert!(
                (back - Point::from_array(d)).norm() <= 8.0 * f64::EPSILON * scale,
                "{d:?} came back as {back:?}"
            );
            let look = site.try_look_at(p).expect("a finite point");
            assert!((site.point_at(look) - p).norm() <= 8.0 * f64::EPSILON * scale);
        }
    }
    // A look in a body's FRD: refused exactly for a non-finite element
    // (named in FRD's order) or a distance that overflows; otherwise the
    // point back within 8 ε of its size.
    hassenpflug_frames::body! {
        /// The body the fuzzer looks from.
        Looker = "looker";
    }
    let x = b.column::<f64>();
    let p = Point::<hassenpflug_frames::Frd<Looker>>::from_array(x);
    match AzElRange::try_from_point(p) {
        Ok(look) => {
            let size = p.to_column().norm();
            assert!(all_finite(&x) && size.is_finite());
            assert!((0.0..core::f64::consts::TAU).contains(&look.azimuth()));
            assert!(look.elevation().abs() <= FRAC_PI_2);
            if size > 1e-290 {
                assert!(
                    (look.to_point() - p).norm() <= 8.0 * f64::EPSILON * size,
                    "{x:?}"
                );
            }
        }
        Err(AzElRangeError::NotFinite { index }) => {
            assert_eq!(x.iter().position(|v| !v.is_finite()), Some(index));
        }
        Err(AzElRangeError::Range(r)) => assert!(all_finite(&x) && !r.is_finite()),
        Err(e) => panic!("AzElRange::try_from_point in FRD: undocumented {e:?}"),
    }
}

/// The typed times of `hassenpflug_frames::earth` (`DaysSinceJ2000::try_new`,
/// `JulianDate::try_new`, `from_parts`, `from_modified`): `Ok` exactly when
/// the numbers are finite and the time lies within 10⁶ days of J2000.0,
/// the documented error otherwise, and for every `Ok` time an Earth
/// rotation angle that is finite and in [0, 2π).
pub fn earth_time(data: &[u8]) {
    earth_time::check(data);
}

mod earth_time {
    use core::f64::consts::TAU;

    use hassenpflug_frames::earth::{rotation_angle, DaysSinceJ2000, JulianDate, TimeError};

    use super::Bytes;

    pub fn check(data: &[u8]) {
        let mut b = Bytes::new(data);
        let (x, y) = (b.time(), b.time());
        time_days_since_j2000(x);
        time_days_since_j2000(y);
        time_julian_date("JulianDate::try_new", JulianDate::try_new(x), x, 0.0);
        time_julian_date(
            "JulianDate::try_from_parts",
            JulianDate::try_from_parts(x, y),
            x,
            y,
        );
        time_julian_date(
            "JulianDate::try_from_parts",
            JulianDate::try_from_parts(y, x),
            y,
            x,
        );
        time_julian_date(
            "JulianDate::try_from_modified",
            JulianDate::try_from_modified(y),
            TIME_MJD_ZERO,
            y,
        );
        // Each error displays its amounts.
        for e in [
            DaysSinceJ2000::try_new(x).err(),
            JulianDate::try_from_parts(x, y).err(),
        ]
        .into_iter()
        .flatten()
        {
            assert!(!e.to_string().is_empty());
        }
    }

    const TIME_J2000: f64 = 2_451_545.0;
    const TIME_MJD_ZERO: f64 = 2_400_000.5;
    const TIME_LIMIT: f64 = 1.0e6;

    /// Times at and around the acceptance boundaries, and special values.
    const TIME_SPECIAL: [f64; 26] = [
        0.0,
        -0.0,
        TIME_LIMIT,
        -TIME_LIMIT,
        TIME_J2000,
        TIME_J2000 + TIME_LIMIT,
        TIME_J2000 - TIME_LIMIT,
        TIME_MJD_ZERO,
        51_544.5,
        51_544.5 + TIME_LIMIT,
        51_544.5 - TIME_LIMIT,
        2_460_000.5,
        0.123_456_789,
        1.0e7,
        -TIME_J2000,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::MAX,
        -f64::MAX,
        f64::MIN_POSITIVE,
        5e-324,
        -5e-324,
        1e300,
        (1_u64 << 60) as f64,
        -((1_u64 << 60) as f64),
    ];

    impl Bytes<'_> {
        /// One time: a scalar as [`Bytes::scalar`] reads it, or a time at or
        /// about an acceptance boundary, moved by up to ±128 units in the last
        /// place.
        fn time(&mut self) -> f64 {
            if self.u8() & 1 == 0 {
                return self.scalar::<f64>();
            }
            let base = TIME_SPECIAL[usize::from(self.u8()) % TIME_SPECIAL.len()];
            let step = i64::from(self.u8() as i8);
            f64::from_bits((base.to_bits() as i64).wrapping_add(step) as u64)
        }
    }

    /// The angle of an accepted time: finite, in [0, 2π).
    fn time_angle_of(t: DaysSinceJ2000, what: &str) {
        let theta = rotation_angle(t);
        assert!(
            theta.is_finite() && (0.0..TAU).contains(&theta),
            "{what}: θ({}) = {theta}",
            t.days()
        );
    }

    fn time_days_since_j2000(x: f64) {
        match DaysSinceJ2000::try_new(x) {
            Ok(t) => {
                assert!(
                    x.is_finite() && x.abs() <= TIME_LIMIT,
                    "DaysSinceJ2000::try_new({x:e}) accepted"
                );
                assert_eq!(t.days().to_bits(), x.to_bits());
                time_angle_of(t, "DaysSinceJ2000::try_new");
            }
            Err(TimeError::NotFinite { value }) => {
                assert!(
                    !x.is_finite() && value.to_bits() == x.to_bits(),
                    "{x:e}: {value:e}"
                );
            }
            Err(e @ TimeError::OutOfRange { days, limit }) => {
                assert!(
                    x.is_finite() && x.abs() > TIME_LIMIT,
                    "DaysSinceJ2000::try_new({x:e}) refused"
                );
                assert!(
                    days.to_bits() == x.to_bits() && limit == TIME_LIMIT,
                    "{e:?}"
                );
                let hint = e.to_string().contains("JulianDate");
                assert_eq!(hint, x > TIME_LIMIT && x < 1.0e7, "{x:e}: {e}");
            }
            Err(e) => panic!("DaysSinceJ2000::try_new({x:e}): undocumented {e:?}"),
        }
    }

    /// The documented outcome of `from_parts(day, fraction)`.
    fn time_expected(day: f64, fraction: f64) -> Result<f64, TimeError> {
        for value in [day, fraction] {
            if !value.is_finite() {
                return Err(TimeError::NotFinite { value });
            }
        }
        let count = (day - TIME_J2000) + fraction;
        for days in [count, (day + fraction) - TIME_J2000] {
            if days.abs() > TIME_LIMIT {
                return Err(TimeError::OutOfRange {
                    days,
                    limit: TIME_LIMIT,
                });
            }
        }
        Ok(count)
    }

    fn time_julian_date(what: &str, got: Result<JulianDate, TimeError>, day: f64, fraction: f64) {
        let same_bits = |a: f64, b: f64| a.to_bits() == b.to_bits();
        match (got, time_expected(day, fraction)) {
            (Ok(jd), Ok(count)) => {
                let (d, f) = jd.parts();
                assert!(
                    same_bits(d, day) && same_bits(f, fraction),
                    "{what}: parts {d}, {f}"
                );
                let t = jd.to_days_since_j2000();
                assert!(
                    same_bits(t.days(), count),
                    "{what}: {} against {count}",
                    t.days()
                );
                assert_eq!(DaysSinceJ2000::from(jd), t);
                // The invariant of DaysSinceJ2000 holds for the converted time.
                assert_eq!(DaysSinceJ2000::try_new(t.days()), Ok(t), "{what}");
                let jd_f64 = jd.to_f64();
                assert!(
                    (jd_f64 - TIME_J2000).abs() <= TIME_LIMIT,
                    "{what}: JD {jd_f64}"
                );
                time_angle_of(t, what);
            }
            (Err(TimeError::NotFinite { value: a }), Err(TimeError::NotFinite { value: b })) => {
                assert!(same_bits(a, b), "{what}: NotFinite {a:e}, documented {b:e}");
            }
            (
                Err(TimeError::OutOfRange { days: a, limit }),
                Err(TimeError::OutOfRange { days: b, .. }),
            ) => {
                assert!(
                    same_bits(a, b) && limit == TIME_LIMIT,
                    "{what}: {a:e}, documented {b:e}"
                );
            }
            (got, documented) => {
                panic!("{what}({day:e}, {fraction:e}): {got:?}, documented {documented:?}")
            }
        }
    }
}

/// `Sequence::try_new`, `EulerAngles::try_new` and the angles of a rotation: what
/// is accepted and refused; for every rotation `try_from_rows` accepts,
/// angles in their ranges that rebuild it within 4 ε + 40 η.
pub fn euler_angles(data: &[u8]) {
    use hassenpflug::euler_angles::{Axis, Convention, EulerAngles, EulerAnglesError, Sequence};
    let mut b = Bytes::new(data);
    let axis = |x: u8| [Axis::E1, Axis::E2, Axis::E3][usize::from(x % 3)];
    let axes = [axis(b.u8()), axis(b.u8()), axis(b.u8())];
    let order = if b.u8() & 1 == 0 {
        Convention::Intrinsic
    } else {
        Convention::Extrinsic
    };
    let sequence = match Sequence::try_new(axes, order) {
        Ok(s) => {
            assert!(axes[0] != axes[1] && axes[1] != axes[2]);
            s
        }
        Err(EulerAnglesError::RepeatedAxis { position }) => {
            assert_eq!(axes[position], axes[position + 1]);
            assert!(position == 0 || axes[0] != axes[1]);
            return;
        }
        Err(e) => panic!("Sequence::try_new: undocumented {e:?}"),
    };
    let angles = [b.scalar::<f64>(), b.scalar::<f64>(), b.scalar::<f64>()];
    to_transform_is_the_rounded_product(sequence, [b.scalar::<f32>(), b.scalar(), b.scalar()]);
    // In degrees: refused exactly where an angle is not finite, named by
    // its index; otherwise the angles x · π/180.
    match EulerAngles::<S, R>::try_from_degrees(sequence, angles) {
        Ok(a) => assert_eq!(a.angles(), angles.map(f64::to_radians)),
        Err(EulerAnglesError::NotFinite { index }) => {
            assert_eq!(angles.iter().position(|v| !v.is_finite()), Some(index));
        }
        Err(e) => panic!("EulerAngles::try_from_degrees: undocumented {e:?}"),
    }
    match EulerAngles::<S, R>::try_new(sequence, angles) {
        Ok(a) => {
            assert!(all_finite(&angles));
            let e = a.to_transform();
            assert!(e.is_finite());
            assert!(
                e.orthonormality_error() <= 4.0 * f64::EPSILON,
                "{a:?}: {e:?}"
            );
            to_transform_is_the_rounded_product(sequence, angles);
        }
        Err(EulerAnglesError::NotFinite { index }) => {
            assert_eq!(angles.iter().position(|v| !v.is_finite()), Some(index));
        }
        Err(e) => panic!("EulerAngles::try_new: undocumented {e:?}"),
    }
    let rows = b.rotation_rows();
    if let Ok(e) = Transform::<S, R>::try_from_rows(rows) {
        let a = EulerAngles::from_transform(e, sequence).angles();
        let pi = core::f64::consts::PI;
        let middle = if sequence.is_proper() {
            (0.0..=pi).contains(&a[1])
        } else {
            a[1].abs() <= pi / 2.0
        };
        assert!(
            middle && a[0].abs() <= pi && a[2].abs() <= pi,
            "{sequence}: {a:?}"
        );
        let rebuilt = EulerAngles::<S, R>::try_new(sequence, a)
            .unwrap()
            .to_transform()
            .to_rows();
        let eta = e
            .orthonormality_error()
            .max(e.transpose().orthonormality_error());
        let d = (0..9).fold(0.0f64, |m, n| {
            m.max((rebuilt[n / 3][n % 3] - rows[n / 3][n % 3]).abs())
        });
        assert!(
            d <= 4.0 * f64::EPSILON + 40.0 * eta,
            "{sequence}: {d:e} with η {eta:e}"
        );
    }
}

/// `EulerAngles::to_transform` against the product of its turns
/// R_k(θ) = e^{θ ẽ_k} formed exactly (double-double) from the sines and
/// cosines rounded in `T`: every element within half an ulp of it, plus
/// the rounding of the library's compensated pair, 16 ε² relative to the
/// products' size (at most 1).
pub fn to_transform_is_the_rounded_product<T: Real>(
    sequence: hassenpflug::euler_angles::Sequence,
    angles: [T; 3],
) {
    use crate::double_double::Dd;
    use crate::reference::{mat_mul, DdMat3};
    use hassenpflug::euler_angles::{Axis, Convention, EulerAngles};
    let Ok(a) = EulerAngles::<S, R, T>::try_new(sequence, angles) else {
        return;
    };
    let rows = a.to_transform().to_rows();
    let turn = |axis: Axis, angle: T| -> DdMat3 {
        let (s, c) = angle.sin_cos();
        let (s, c, o, l) = (Dd::from_f64(f(s)), Dd::from_f64(f(c)), Dd::ZERO, Dd::ONE);
        match axis {
            Axis::E1 => [[l, o, o], [o, c, -s], [o, s, c]],
            Axis::E2 => [[c, o, s], [o, l, o], [-s, o, c]],
            Axis::E3 => [[c, -s, o], [s, c, o], [o, o, l]],
        }
    };
    let [x, y, z] = core::array::from_fn(|i| turn(sequence.axes()[i], angles[i]));
    let product = match sequence.convention() {
        Convention::Intrinsic => mat_mul(&mat_mul(&x, &y), &z),
        Convention::Extrinsic => mat_mul(&mat_mul(&z, &y), &x),
    };
    let eps = eps::<T>();
    let smallest = f(T::min_positive_value()) * eps;
    for i in 0..3 {
        for j in 0..3 {
            let exact = product[i][j];
            let size = exact.to_f64().abs();
            let ulp = if size == 0.0 {
                smallest
            } else {
                (2f64.powi(size.log2().floor() as i32) * eps).max(smallest)
            };
            let off = (Dd::from_f64(f(rows[i][j])) - exact).abs().to_f64();
            assert!(
                off <= 0.5 * ulp + 16.0 * eps * eps,
                "{sequence} {angles:?}: element ({i}, {j}) {off:e} from the product, ulp {ulp:e}"
            );
        }
    }
}

/// `Observation::try_new`, the four solvers of `wahba`, `try_shortest_rotation`
/// and `register`: what each accepts and refuses, and for every answer a
/// rotation, a finite non-negative loss no larger than the identity's
/// (for the optimal three), and the shortest rotation taking its first
/// direction to its second.
pub fn wahba(data: &[u8]) {
    use hassenpflug::wahba::{self, Observation, WahbaError};
    use hassenpflug::Point;
    let mut b = Bytes::new(data);
    let count = usize::from(b.u8() % 7);
    let mut seen = Vec::new();
    for _ in 0..count {
        let (r, m, w) = (b.column::<f64>(), b.column::<f64>(), b.scalar::<f64>());
        match Observation::<S, R>::try_new(Column::from_array(r), Column::from_array(m), w) {
            Ok(o) => {
                assert!(all_finite(&r) && all_finite(&m) && w > 0.0 && w.is_finite());
                seen.push(o);
            }
            Err(WahbaError::Direction { measured }) => {
                let bad = |x: [f64; 3]| Column::<S>::from_array(x).try_normalize().is_err();
                assert!(
                    if measured { bad(m) && !bad(r) } else { bad(r) },
                    "{r:?} {m:?}"
                );
            }
            Err(WahbaError::Weight(x)) => assert!(!(x > 0.0 && x.is_finite())),
            Err(e) => panic!("Observation::try_new: undocumented {e:?}"),
        }
    }
    let identity_loss: f64 = seen
        .iter()
        .map(|o| 0.5 * o.weight() * (o.reference().retag::<R>() - o.measured()).norm_squared())
        .sum();
    type Solver = fn(&[Observation<S, R>]) -> Result<wahba::Attitude<S, R>, WahbaError<f64>>;
    let solvers: [(&str, Solver); 3] = [
        ("q_method", wahba::q_method),
        ("quest", wahba::quest),
        ("svd", wahba::svd),
    ];
    let reference = (seen.len() >= 2).then(|| q_method_in_double_double(&seen));
    let mut losses: Vec<(&str, f64)> = Vec::new();
    for (name, solve) in solvers {
        let answer = solve(&seen);
        if let Some((optimum, gap)) = reference {
            agrees_with_the_double_double_q_method(name, &answer, &optimum, gap, &seen);
        }
        match answer {
            Ok(a) => {
                losses.push((name, a.loss()));
                let e = a.transform();
                assert!(
                    e.is_finite() && e.orthonormality_error() <= 16.0 * f64::EPSILON,
                    "{name}: {e:?}"
                );
                let loss = a.loss();
                // Infinite only where the identity's is too: weights near the
                // largest number make a loss beyond it.
                assert!(
                    loss >= 0.0 && (loss.is_finite() || identity_loss.is_infinite()),
                    "{name}: loss {loss}, the identity's {identity_loss}"
                );
                // The optimum is no worse than the identity, to rounding.
                // (And the smallest normal number: with subnormal weights the
                // losses underflow, and their rounding is absolute.)
                let slack = 64.0 * f64::EPSILON * seen.iter().map(|o| o.weight()).sum::<f64>()
                    + f64::MIN_POSITIVE;
                assert!(
                    loss <= identity_loss + slack || identity_loss.is_infinite(),
                    "{name}: {loss} > {identity_loss}"
                );
                covariance_is_a_covariance(name, a.covariance().to_rows());
            }
            Err(WahbaError::TooFew { given, needed }) => {
                assert!(given < needed && given == seen.len())
            }
            Err(WahbaError::Parallel { .. } | WahbaError::NotUnique { .. }) => {
                assert!(seen.len() >= 2)
            }
            Err(e) => panic!("{name}: undocumented {e:?}"),
        }
    }
    // The three solve one problem: where they answer, their losses are
    // the optimum's to rounding (QUEST once settled on the wrong root).
    let slack =
        64.0 * f64::EPSILON * seen.iter().map(|o| o.weight()).sum::<f64>() + f64::MIN_POSITIVE;
    for (name, loss) in &losses {
        for (other, other_loss) in &losses {
            assert!(
                *loss <= *other_loss + slack || other_loss.is_infinite(),
                "{name}'s loss {loss:e} beyond {other}'s {other_loss:e}"
            );
        }
    }
    if seen.len() >= 2 {
        match wahba::triad(seen[0], seen[1]) {
            Ok(a) => {
                assert!(a.transform().orthonormality_error() <= 16.0 * f64::EPSILON);
                covariance_is_a_covariance("triad", a.covariance().to_rows());
            }
            Err(WahbaError::Parallel { .. }) => {}
            Err(e) => panic!("triad: undocumented {e:?}"),
        }
    }
    let (from, to) = (b.column::<f64>(), b.column::<f64>());
    if let Ok(r) =
        wahba::try_shortest_rotation(Column::<S>::from_array(from), Column::from_array(to))
    {
        let (a, t) = (
            Column::<S>::from_array(from).try_normalize().unwrap(),
            Column::<S>::from_array(to).try_normalize().unwrap(),
        );
        assert!(
            (r * a - t).norm() <= 8.0 * f64::EPSILON,
            "{from:?} → {to:?}: {}",
            (r * a - t).norm()
        );
    }
    let points: Vec<(Point<S>, Point<R>)> = (0..usize::from(b.u8() % 6))
        .map(|_| {
            (
                Point::from_array(b.column::<f64>()),
                Point::from_array(b.column::<f64>()),
            )
        })
        .collect();
    match wahba::register(&points) {
        Ok(x) => assert!(
            x.transform().orthonormality_error() <= 16.0 * f64::EPSILON
                && x.transform().determinant() > 0.0
        ),
        Err(WahbaError::TooFew { given, .. }) => assert_eq!(given, points.len()),
        Err(WahbaError::NotUnique { .. } | WahbaError::Direction { .. }) => {}
        Err(e) => panic!("register: undocumented {e:?}"),
    }
    // A generated problem, at a power-of-two scale from the bytes: the
    // tetrahedron (0, ē₁, ē₂, ē₃) scaled by 2ᵏ, turned by a rotation from
    // the bytes and moved by 2ᵏ·(3, −1, 2). A rotation does not depend on
    // the unit of length: the registration is the truth at every scale.
    let (axis, angle) = (b.column::<f64>(), b.scalar::<f64>());
    let k = i32::from(b.u8()) * 8 - 1020;
    if let Ok(rotation) = Rotation::<S>::try_from_axis_angle(Column::from_array(axis), angle) {
        let e = Transform::<S, R>::from_rotation(rotation);
        let scale = 2f64.powi(k);
        let unit = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let origin = Column::<S>::new(3.0, -1.0, 2.0) * scale;
        let pairs: Vec<(Point<S>, Point<R>)> = unit
            .iter()
            .map(|p| {
                let r = Column::<R>::from_array(p.map(|x| x * scale));
                (
                    Point::from_array((e * r + origin).to_array()),
                    Point::from_array(r.to_array()),
                )
            })
            .collect();
        let found = wahba::register(&pairs)
            .unwrap_or_else(|err| panic!("register at 2^{k}, {rotation:?}: {err}"));
        let turn = (found.transform() * e.transpose()).to_rows();
        let off = turn
            .iter()
            .enumerate()
            .map(|(i, row)| {
                row.iter()
                    .enumerate()
                    .map(|(j, x)| (x - if i == j { 1.0 } else { 0.0 }).abs())
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max);
        assert!(
            off <= 16.0 * f64::EPSILON,
            "register at 2^{k}: {off:e} from the truth"
        );
        let moved = (found.origin().to_column() - origin).norm();
        assert!(
            moved <= 16.0 * f64::EPSILON * scale,
            "register at 2^{k}: origin {moved:e} off at scale {scale:e}"
        );
    }
}

/// Davenport's q-method in double-double on the observations as stored
/// (unit directions, weights): B = Σ (wᵢ/Σw) r̄ᵢ b̄ᵢᵀ, its optimal E^s_r
/// rounded to `f64`, and K's gap λ₁ − λ₂ (of B/Σw, as the solvers see it).
pub fn q_method_in_double_double<N, B>(
    seen: &[hassenpflug::wahba::Observation<N, B>],
) -> ([[f64; 3]; 3], f64) {
    use crate::double_double::Dd;
    let largest = seen.iter().fold(0.0f64, |m, o| m.max(o.weight()));
    // Weights over a power of two near the largest: exact, and no sum
    // overflows.
    let k = largest.log2().floor() as i32;
    let weights: Vec<Dd> = seen
        .iter()
        .map(|o| Dd::from_f64(o.weight()).ldexp(-k))
        .collect();
    let total: Dd = weights.iter().copied().sum();
    let mut b = [[Dd::ZERO; 3]; 3];
    for (o, w) in seen.iter().zip(&weights) {
        let (r, m) = (o.reference().to_array(), o.measured().to_array());
        for i in 0..3 {
            for j in 0..3 {
                b[i][j] += Dd::from_prod(r[i], m[j]) * *w / total;
            }
        }
    }
    let (e, _, gap) = crate::dd_algebra::q_method(&b);
    (crate::dd_algebra::to_f64(&e), gap.to_f64())
}

/// A Wahba solver's answer against the double-double q-method's on the
/// same input: an attitude within 16 ε (1 + 1/gap) of the optimum, the
/// conditioning of the problem (measured 3.44 ε for q_method, 4.20 ε for
/// quest, 1.18 ε for svd); a refusal as not unique only where the
/// true gap is within rounding (16 ε) of the solver's threshold, 16 ε
/// (q_method, quest) or 2 · 16 ε (svd's σ₂ + d σ₃ is half of K's gap);
/// as parallel only where every direction is within 16 ε of one line
/// in a base, which bounds σ₂ + σ₃ of B/Σw by 32 ε and so the gap by 64 ε.
fn agrees_with_the_double_double_q_method(
    name: &str,
    answer: &Result<hassenpflug::wahba::Attitude<S, R>, hassenpflug::wahba::WahbaError<f64>>,
    optimum: &[[f64; 3]; 3],
    gap: f64,
    seen: &[hassenpflug::wahba::Observation<S, R>],
) {
    use hassenpflug::wahba::WahbaError;
    let e = f64::EPSILON;
    match answer {
        Ok(a) => {
            let rows = a.transform().to_rows();
            let apart = (0..9).fold(0.0f64, |w, n| {
                w.max((rows[n / 3][n % 3] - optimum[n / 3][n % 3]).abs())
            });
            let bound = 16.0 * e * (1.0 + 1.0 / gap.max(0.0));
            assert!(
                apart <= bound,
                "{name}: {apart:e} from the double-double q-method (gap {gap:e}) for {seen:?}"
            );
        }
        Err(WahbaError::NotUnique { .. }) => {
            let threshold = if name == "svd" { 32.0 * e } else { 16.0 * e };
            assert!(
                gap <= threshold + 16.0 * e,
                "{name}: not unique, but the double-double gap is {gap:e}, for {seen:?}"
            );
        }
        Err(WahbaError::Parallel { .. }) => assert!(
            gap <= 64.0 * e + 16.0 * e,
            "{name}: parallel, but the double-double gap is {gap:e}, for {seen:?}"
        ),
        Err(_) => {}
    }
}

/// A covariance is symmetric and positive semi-definite: variances not
/// negative, each covariance within the geometric mean of its variances
/// (Cauchy–Schwarz), to rounding; or all infinite, when F is singular.
fn covariance_is_a_covariance(name: &str, p: [[f64; 3]; 3]) {
    if p.iter().flatten().all(|x| *x == f64::INFINITY) {
        return;
    }
    assert!(
        p.iter().flatten().all(|x| x.is_finite()),
        "{name}: covariance {p:?}"
    );
    let tolerance = 64.0 * f64::EPSILON;
    // Rounding in the inverse is absolute, at ε of its largest variance.
    let absolute = tolerance * p[0][0].max(p[1][1]).max(p[2][2]) + 4.0 * f64::from_bits(1);
    for i in 0..3 {
        assert!(p[i][i] >= 0.0, "{name}: variance {i} of {p:?} is negative");
        for j in 0..i {
            let scale = p[i][i].sqrt() * p[j][j].sqrt();
            assert!(
                (p[i][j] - p[j][i]).abs() <= tolerance * scale + absolute,
                "{name}: covariance {p:?} is not symmetric"
            );
            assert!(
                p[i][j].abs() <= (p[i][i].sqrt() * p[j][j].sqrt()) * (1.0 + tolerance) + absolute,
                "{name}: covariance ({i}, {j}) of {p:?} exceeds its variances"
            );
        }
    }
}

/// `Twist::exp`, `Twist::try_from_motion` and `Pose::step` on arbitrary
/// twists and time steps, in `f64` and `f32`: the screw motion of a finite
/// twist over a finite step is a rotation (to 16 ε) and a finite
/// translation wherever ‖v̄Δt‖ (1 + θ) is finite; its logarithm is refused
/// only for a zero, NaN or infinite step or a non-finite motion, and
/// below θ = 3 gives back ω̄Δt within 8 ε (1 + θ + ‖v̄Δt‖) and v̄Δt
/// within 8 ε (1 + θ)(1 + ‖v̄Δt‖) · (1 + θ).
pub fn twist(data: &[u8]) {
    let mut b = Bytes::new(data);
    twist_for::<f64>(&mut b);
    twist_for::<f32>(&mut b);
}

fn twist_for<T: Real>(b: &mut Bytes) {
    use hassenpflug::kinematics::{TimeStep, Twist, TwistError, Velocity};
    let (w, v, dt) = (b.column::<T>(), b.column::<T>(), b.scalar::<T>());
    let twist = Twist::<R, R, S, T>::new(AngularVelocity::from_array(w), Velocity::from_array(v));
    let motion = twist.exp(TimeStep(dt));
    let u: [f64; 3] = w.map(|x| f(x) * f(dt));
    let wd: [f64; 3] = v.map(|x| f(x) * f(dt));
    let theta = u.iter().map(|x| x * x).sum::<f64>().sqrt();
    let length = wd.iter().map(|x| x * x).sum::<f64>().sqrt();
    let e = eps::<T>();
    let finite_in = all_finite(&w) && all_finite(&v) && dt.is_finite();
    // Away from overflow: the screw's translation, and the twist itself
    // (the logarithm divides by Δt again).
    let big = f(T::max_value()) / 16.0;
    let moderate = theta.is_finite()
        && length.is_finite()
        && theta < 1e6
        && length * (1.0 + theta) < big
        && w.iter().chain(&v).all(|x| f(*x).abs() < big);
    if finite_in && moderate {
        let rows = motion.rotation().to_rows();
        assert!(
            is_rotation(&rows, 16.0 / 128.0),
            "exp of {w:?}, {v:?}, {dt:?}: {rows:?}"
        );
        assert!(
            all_finite(&motion.translation().to_array()),
            "{w:?} {v:?} {dt:?}"
        );
    }
    // The screw: none exactly for the zero twist or a non-finite one; else
    // a unit axis, its point perpendicular to it, a magnitude ≥ 0.
    match twist.try_screw() {
        Some(screw) => {
            assert!(
                all_finite(&w) && all_finite(&v) && (w.iter().chain(&v).any(|x| *x != T::zero()))
            );
            assert!((f(screw.axis.norm()) - 1.0).abs() <= 8.0 * e, "{screw:?}");
            assert!(screw.magnitude >= T::zero());
            let q = screw.point.to_column();
            let size = 1.0 + f(q.norm());
            // Where ω̄ and v̄ are normal numbers (subnormal ones carry only a
            // few bits, which the division by ‖ω̄‖ magnifies).
            let normal = |x: &[T; 3]| {
                x.iter()
                    .all(|c| *c == T::zero() || f(c.abs()) >= f(T::min_positive_value()))
            };
            assert!(
                f(q.dot(screw.axis)).abs() <= 16.0 * e * size
                    || !q.is_finite()
                    || !(normal(&w) && normal(&v)),
                "{screw:?}"
            );
        }
        None => {
            let big = |x: &[T; 3]| !Column::<R, T>::from_array(*x).norm().is_finite();
            let zero_w = w.iter().all(|x| *x == T::zero());
            assert!(
                !(all_finite(&w) && all_finite(&v))
                    || (zero_w && v.iter().all(|x| *x == T::zero()))
                    || big(&w)
                    || (zero_w && big(&v)),
                "no screw for {w:?} {v:?}"
            );
        }
    }
    match Twist::<R, R, S, T>::try_from_motion(motion, TimeStep(dt)) {
        Ok(back) => {
            assert!(dt != T::zero() && dt.is_finite());
            if finite_in && moderate && theta < 3.0 && theta > 0.0 {
                let x = back.to_array();
                let got_u: [f64; 3] = core::array::from_fn(|i| f(x[i]) * f(dt));
                let got_w: [f64; 3] = core::array::from_fn(|i| f(x[3 + i]) * f(dt));
                // The step's own rounding: ω̄Δt is rounded, and so is v̄Δt.
                let bound_u = 8.0 * e * (1.0 + theta + length);
                let bound_w = 8.0 * e * (1.0 + theta) * (1.0 + length) * (1.0 + theta);
                for i in 0..3 {
                    assert!(
                        (got_u[i] - u[i]).abs() <= bound_u,
                        "log exp ω: {got_u:?} {u:?}"
                    );
                    assert!(
                        (got_w[i] - wd[i]).abs() <= bound_w,
                        "log exp v: {got_w:?} {wd:?}"
                    );
                }
            }
        }
        Err(TwistError::TimeStep(x)) => {
            assert!(x == T::zero() || !x.is_finite());
            assert_eq!(f(x).to_bits(), f(dt).to_bits());
        }
        Err(TwistError::NotFinite) => {
            let (r, t) = (motion.rotation().to_rows(), motion.translation().to_array());
            assert!(!r.iter().flatten().all(|x| x.is_finite()) || !all_finite(&t));
        }
        Err(e) => panic!("Twist::try_from_motion: undocumented {e:?}"),
    }
    if finite_in && moderate {
        let start = hassenpflug::Pose::<S, R, T>::identity();
        let next = start.step(twist, TimeStep(dt));
        assert!(is_rotation(&next.transform().to_rows(), 16.0 / 128.0));
    }
    // A joint about the bytes' axis: refused exactly for a zero or
    // non-finite axis; its pose at a finite angle is a pose, and its twist
    // at a finite rate lies along its unit axis.
    use hassenpflug::kinematics::{Joint, JointRate};
    let (axis, q) = (b.column::<T>(), b.scalar::<T>());
    let bad = Column::<R, T>::from_array(axis).try_normalize().is_err();
    for revolute in [true, false] {
        let home = hassenpflug::Pose::<S, R, T>::identity();
        let joint = if revolute {
            Joint::try_revolute(home, Column::from_array(axis))
        } else {
            Joint::try_prismatic(home, Column::from_array(axis))
        };
        match joint {
            Ok(j) => {
                assert!(!bad, "{axis:?}");
                assert!((f(j.axis().norm()) - 1.0).abs() <= 4.0 * e);
                if q.is_finite() && f(q).abs() < 1e6 {
                    let x = j.pose(q);
                    assert!(is_rotation(&x.transform().to_rows(), 16.0 / 128.0));
                    let rate = lit::<T>(0.5);
                    let xi = j.twist(JointRate::new(rate)).to_array();
                    let along = if revolute { &xi[..3] } else { &xi[3..] };
                    let norm = along.iter().map(|x| f(*x) * f(*x)).sum::<f64>().sqrt();
                    assert!((norm - 0.5).abs() <= 4.0 * e, "{xi:?}");
                }
            }
            Err(AxisAngleError::ZeroAxis | AxisAngleError::NonFiniteAxis) => {
                assert!(bad, "{axis:?}")
            }
            Err(e) => panic!("Joint: undocumented {e:?}"),
        }
    }
}

/// A family's name and its check of one input.
pub type Family = (&'static str, fn(&[u8]));

/// Every family by name, for the corpus replay and the fuzz targets.
pub const FAMILIES: [Family; 13] = [
    ("rotation_matrix", rotation_matrix),
    ("euler_parameters", euler_parameters),
    ("normalize", normalize),
    ("inverse", inverse),
    ("axis_angle_motion", axis_angle_motion),
    ("attitude", attitude),
    ("geodetic", geodetic),
    ("pose", pose),
    ("site", site),
    ("earth_time", earth_time),
    ("euler_angles", euler_angles),
    ("wahba", wahba),
    ("twist", twist),
];
