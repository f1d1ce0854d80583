//! The untagged twin: the library's own kernels (`hassenpflug::kernel`,
//! public under `--cfg hassenpflug_internals`) called on plain `[T; 3]`, `[[T; 3]; 3]`
//! by columns and `[T; 4]`, with no frame tags. The tagged library calls
//! the same functions, so the zero-cost guard measures what the tags cost
//! and nothing else; there is no copy to keep in step.

use hassenpflug::kernel::error::AxisAngleError;
use hassenpflug::kernel::error::NormalizeError;
use hassenpflug::kernel::{batch, matrix, pose, propagation, quaternion, rotation, twist, vector};
use hassenpflug::Scalar;

use crate::plain;

pub type V3<T = f64> = [T; 3];
pub type M3<T = f64> = [[T; 3]; 3];
pub type Q4<T = f64> = [T; 4];

/// A `Transform` or `Rotation` without its tags: the matrix by its
/// columns, `Cols(c)` with `c[j][i]` = E_{i+1, j+1}, as the library stores it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cols<T = f64>(pub M3<T>);

/// A `Pose` without its tags, laid out as `Pose` is: E's three columns,
/// then the origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseT<T = f64>(pub [V3<T>; 4]);

impl<T: Copy> PoseT<T> {
    #[inline]
    fn new(e: M3<T>, origin: V3<T>) -> Self {
        let [c0, c1, c2] = e;
        PoseT([c0, c1, c2, origin])
    }

    #[inline]
    fn parts(&self) -> (M3<T>, V3<T>) {
        let [c0, c1, c2, o] = self.0;
        ([c0, c1, c2], o)
    }
}

/// `Pose * Point`.
#[inline]
pub fn pose_apply<T: Scalar>(x: PoseT<T>, p: V3<T>) -> V3<T> {
    let (e, o) = x.parts();
    pose::apply(&e, &o, &p)
}

/// `Pose * Pose`.
#[inline]
pub fn pose_mul<T: Scalar>(a: PoseT<T>, b: PoseT<T>) -> PoseT<T> {
    let ((e1, o1), (e2, o2)) = (a.parts(), b.parts());
    let (e, o) = pose::compose((&e1, &o1), (&e2, &o2));
    PoseT::new(e, o)
}

/// `Pose::inverse`.
#[inline]
pub fn pose_inverse<T: Scalar>(x: PoseT<T>) -> PoseT<T> {
    let (e, o) = x.parts();
    let (e, o) = pose::inverse(&e, &o);
    PoseT::new(e, o)
}

/// `from_rows_unchecked`.
#[inline]
pub fn from_rows<T: Scalar>(rows: M3<T>) -> Cols<T> {
    Cols(matrix::from_rows(rows))
}

/// `to_rows`.
#[inline]
pub fn to_rows<T: Scalar>(e: Cols<T>) -> M3<T> {
    matrix::to_rows(e.0)
}

/// `x̲ · ū`, by value as the API takes it.
#[inline]
pub fn col_dot<T: Scalar>(a: V3<T>, b: V3<T>) -> T {
    vector::dot(&a, &b)
}

/// `x̄ × ū`.
#[inline]
pub fn col_cross<T: Scalar>(a: V3<T>, b: V3<T>) -> V3<T> {
    vector::cross(&a, &b)
}

/// `Column::try_normalize`.
#[inline]
pub fn try_normalize<T: Scalar>(a: V3<T>) -> Result<V3<T>, NormalizeError> {
    vector::try_normalize(a)
}

/// `Column::try_normalize_slice` on plain arrays: the index of the first
/// refused column and the count.
///
/// # Errors
/// As `Column::try_normalize_slice`.
pub fn try_normalize_slice<T: Scalar>(
    input: &[V3<T>],
    output: &mut [V3<T>],
) -> Result<(), (usize, usize)> {
    batch::try_normalize_slice(input, output, |x| *x, |x| x).map_err(|f| (f.index, f.refused))
}

/// `E · x̄`.
#[inline]
pub fn tr_mul_col<T: Scalar>(e: Cols<T>, x: V3<T>) -> V3<T> {
    matrix::mul_vec(&e.0, &x)
}

/// `E · E`.
#[inline]
pub fn tr_mul_tr<T: Scalar>(a: Cols<T>, b: Cols<T>) -> Cols<T> {
    Cols(matrix::mul(&a.0, &b.0))
}

/// `Eᵀ`.
#[inline]
pub fn tr_transpose<T: Scalar>(e: Cols<T>) -> Cols<T> {
    Cols(matrix::transpose(e.0))
}

/// `Rotation::try_from_axis_angle`.
///
/// # Errors
/// As `Rotation::try_from_axis_angle`.
#[inline(always)]
pub fn from_axis_angle<T: Scalar>(axis: V3<T>, angle: T) -> Result<Cols<T>, AxisAngleError> {
    match rotation::from_axis_angle(axis, angle) {
        Ok(m) => Ok(Cols(m)),
        Err(e) => Err(e),
    }
}

/// `EulerParameters::rotate`.
#[inline]
pub fn euler_rotate<T: Scalar>(q: Q4<T>, x: V3<T>) -> V3<T> {
    quaternion::rotate(&q, &x)
}

/// `q ⊗ p`.
#[inline]
pub fn euler_mul<T: Scalar>(a: Q4<T>, b: Q4<T>) -> Q4<T> {
    quaternion::hamilton(&a, &b)
}

/// `EulerParameters::to_transform`.
#[inline]
pub fn euler_to_transform<T: Scalar>(q: Q4<T>) -> Cols<T> {
    Cols(quaternion::to_matrix(&q))
}

/// `EulerParameters::from_transform`.
#[inline]
pub fn euler_from_transform<T: Scalar>(e: Cols<T>) -> Q4<T> {
    quaternion::from_matrix_canonical(&e.0)
}

/// `EulerParameters::try_exp`.
///
/// # Errors
/// As `EulerParameters::try_exp`.
#[inline]
pub fn euler_from_rotation_vector<T: Scalar>(u: V3<T>) -> Result<Q4<T>, AxisAngleError> {
    quaternion::from_rotation_vector(u)
}

/// `propagation::direct_step`.
pub fn direct_step<T: Scalar>(e: Cols<T>, t: T, h: T, omega: impl Fn(T) -> V3<T>) -> Cols<T> {
    propagation::direct_step(&e.0, t, h, omega, Cols)
}

/// `propagation::euler_parameters_rk4_step`.
pub fn euler_parameters_rk4_step<T: Scalar>(
    q: Q4<T>,
    t: T,
    h: T,
    omega: impl Fn(T) -> V3<T>,
) -> Q4<T> {
    propagation::euler_parameters_rk4_step(&q, t, h, omega)
}

/// `propagation::exponential_step`.
pub fn exponential_step<T: Scalar>(e: Cols<T>, t: T, h: T, omega: impl Fn(T) -> V3<T>) -> Cols<T> {
    Cols(propagation::exponential_step(&e.0, t, h, omega))
}

/// `propagation::rkmk4_step`.
pub fn rkmk4_step<T: Scalar>(e: Cols<T>, t: T, h: T, omega: impl Fn(T) -> V3<T>) -> Cols<T> {
    Cols(propagation::rkmk4_step(&e.0, t, h, omega))
}

/// The data every input of an operation shares.
pub struct Fixed {
    pub b: V3,
    pub e_sr: Cols,
    pub e_sa: Cols,
    pub e_ab: Cols,
    pub e_br: Cols,
    pub q_sr: Q4,
    pub x_sr: PoseT,
    pub t: f64,
    pub dt: f64,
}

impl Fixed {
    #[must_use]
    pub fn new() -> Self {
        Self {
            b: plain::b(),
            e_sr: from_rows(plain::e(0)),
            e_sa: from_rows(plain::e(1)),
            e_ab: from_rows(plain::e(2)),
            e_br: from_rows(plain::e(3)),
            q_sr: plain::q(),
            x_sr: PoseT::new(matrix::from_rows(plain::e(0)), plain::b()),
            t: plain::T,
            dt: plain::DT,
        }
    }
}

impl Default for Fixed {
    fn default() -> Self {
        Self::new()
    }
}

/// Every element plus `z`: the feedback of a chain, as in `k_ours`.
#[inline(always)]
fn bump_v(c: V3, z: f64) -> V3 {
    c.map(|x| x + z)
}

#[inline(always)]
fn bump_m(m: Cols, z: f64) -> Cols {
    Cols(m.0.map(|r| r.map(|x| x + z)))
}

#[inline(always)]
fn bump_q(q: Q4, z: f64) -> Q4 {
    q.map(|x| x + z)
}

crate::ops! { "twin";
    dot: V3 => f64,
        gen |i| plain::v3(i),
        |d, p| col_dot(*p, d.b),
        fb |o, p| bump_v(p, o * 0.0);
    cross: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| col_cross(*p, d.b),
        fb |o, p| o;
    normalize: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| try_normalize(*p).unwrap_or_else(|_| *p),
        fb |o, p| o;
    mat_vec: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| tr_mul_col(d.e_sr, *p),
        fb |o, p| o;
    mat_t_vec: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| tr_mul_col(tr_transpose(d.e_sr), *p),
        fb |o, p| o;
    mat_mat: Cols => Cols,
        gen |i| from_rows(plain::rot(i)),
        |d, p| tr_mul_tr(d.e_sr, *p),
        fb |o, p| o;
    quat_rotate: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| euler_rotate(d.q_sr, *p),
        fb |o, p| o;
    quat_compose: Q4 => Q4,
        gen |i| plain::quat(i),
        |d, p| euler_mul(d.q_sr, *p),
        fb |o, p| o;
    quat_compose_left: Q4 => Q4,
        gen |i| plain::quat(i),
        |d, p| euler_mul(*p, d.q_sr),
        fb |o, p| o;
    quat_to_mat: Q4 => Cols,
        gen |i| plain::quat(i),
        |d, p| euler_to_transform(*p),
        fb |o, p| bump_q(p, o.0[0][0] * 0.0);
    mat_to_quat: Cols => Q4,
        gen |i| from_rows(plain::rot(i)),
        |d, p| euler_from_transform(*p),
        fb |o, p| bump_m(p, o[0] * 0.0);
    rodrigues: (V3, f64) => Cols,
        gen |i| (plain::v3(i), plain::angle(i)),
        |d, p| from_axis_angle(p.0, p.1).unwrap_or_else(|_| Cols(matrix::identity())),
        fb |o, p| {
            let z = o.0[0][0] * 0.0;
            (bump_v(p.0, z), p.1 + z)
        };
    rotvec_to_quat: V3 => Q4,
        gen |i| plain::v3(i),
        |d, p| euler_from_rotation_vector(*p).unwrap_or_else(|_| [1.0, 0.0, 0.0, 0.0]),
        fb |o, p| bump_v(p, o[0] * 0.0);
    direct_step: (Cols, f64) => Cols,
        gen |i| (from_rows(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| direct_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
    quat_rk4_step: (Q4, f64) => Q4,
        gen |i| (plain::quat(i), plain::T + plain::DT * i as f64),
        |d, p| euler_parameters_rk4_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
    exponential_step: (Cols, f64) => Cols,
        gen |i| (from_rows(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| exponential_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
    rkmk4_step: (Cols, f64) => Cols,
        gen |i| (from_rows(plain::rot(i)), plain::T + plain::DT * i as f64),
        |d, p| rkmk4_step(p.0, p.1, d.dt, plain::omega),
        fb |o, p| (o, p.1 + 0.001);
    pose_point: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| pose_apply(d.x_sr, *p),
        fb |o, p| o;
    pose_pose: PoseT => PoseT,
        gen |i| PoseT::new(matrix::from_rows(plain::rot(i)), plain::v3(i)),
        |d, p| pose_mul(d.x_sr, *p),
        fb |o, p| o;
    pose_inverse: PoseT => PoseT,
        gen |i| PoseT::new(matrix::from_rows(plain::rot(i)), plain::v3(i)),
        |d, p| pose_inverse(*p),
        fb |o, p| o;
    chain3: V3 => V3,
        gen |i| plain::v3(i),
        |d, p| tr_mul_col(d.e_sa, tr_mul_col(d.e_ab, tr_mul_col(d.e_br, *p))),
        fb |o, p| o;
    twist_exp: [f64; 6] => PoseT,
        gen |i| six(i),
        |d, p| {
            let (r, t) = twist::exp_twist(p, d.dt);
            PoseT::new(r, t)
        },
        fb |o, p| p.map(|v| v + o.0[0][0] * 0.0);
    twist_shift: [f64; 6] => [f64; 6],
        gen |i| six(i),
        |d, p| twist::shift_twist(p, &d.b),
        fb |o, p| o;
}

/// The i-th twist as [ω̄, v̄], the tagged benchmark's inputs.
fn six(i: usize) -> [f64; 6] {
    let (w, v) = (plain::v3(i), plain::v3(i + 1));
    [w[0], w[1], w[2], v[0], v[1], v[2]]
}
