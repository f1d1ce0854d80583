//! The untagged twin: the library's own kernels, copied from `src/mat3.rs`,
//! `src/rotation/quaternion_kernel.rs`, `src/rotation/axis_angle.rs`,
//! `src/rotation/exponential.rs`, `src/vector.rs`,
//! `src/euler_parameters.rs` and `src/attitude.rs`, on plain `[T; 3]`,
//! `[[T; 3]; 3]` and `[T; 4]`: the same arithmetic in the same order, generic
//! over the same `Scalar` and instantiated at `f64`, with no frame tags.
//!
//! If the tagged library ever costs an instruction more than this, the tags
//! are not free; `zero-cost-guard.sh` checks exactly that. Keep the two in
//! step: a change of a kernel in `src/` is a change here.

use hassenpflug::Scalar;

pub type V3<T = f64> = [T; 3];
pub type M3<T = f64> = [[T; 3]; 3];
pub type Q4<T = f64> = [T; 4];

/// A `Transform` or `Rotation` without its tags: the matrix stored by its
/// columns, `Cols(c)` with `c[j][i]` = E_{i+1, j+1}, as the library stores it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cols<T = f64>(pub M3<T>);

/// `from_rows_unchecked`: the columns of the matrix with these rows.
#[inline]
pub fn from_rows<T: Scalar>(rows: M3<T>) -> Cols<T> {
    Cols(transpose(&rows))
}

/// `to_rows`.
#[inline]
pub fn to_rows<T: Scalar>(e: Cols<T>) -> M3<T> {
    transpose(&e.0)
}

/// `scalar::lit`: an `f64` constant in `T`.
#[allow(clippy::unwrap_used)]
fn lit<T: Scalar>(x: f64) -> T {
    T::from(x).unwrap_or_else(T::nan)
}

// ---- src/mat3.rs -----------------------------------------------------------

#[inline]
pub fn dot<T: Scalar>(a: &V3<T>, b: &V3<T>) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
pub fn cross<T: Scalar>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline]
pub fn zip<T: Copy, const N: usize>(a: [T; N], b: [T; N], f: impl Fn(T, T) -> T) -> [T; N] {
    core::array::from_fn(|i| f(a[i], b[i]))
}

#[inline]
pub fn zip_m<T: Copy>(a: M3<T>, b: M3<T>, f: impl Fn(T, T) -> T) -> M3<T> {
    core::array::from_fn(|i| zip(a[i], b[i], &f))
}

#[inline]
pub fn map_m<T: Copy>(a: M3<T>, f: impl Fn(T) -> T) -> M3<T> {
    a.map(|row| row.map(&f))
}

#[inline]
pub fn identity<T: Scalar>() -> M3<T> {
    let (o, l) = (T::zero(), T::one());
    [[l, o, o], [o, l, o], [o, o, l]]
}

#[inline]
pub fn transpose<T: Copy>(m: &M3<T>) -> M3<T> {
    [
        [m[0][0], m[1][0], m[2][0]],
        [m[0][1], m[1][1], m[2][1]],
        [m[0][2], m[1][2], m[2][2]],
    ]
}

#[inline]
pub fn mul_vec<T: Scalar>(m: &M3<T>, v: &V3<T>) -> V3<T> {
    [dot(&m[0], v), dot(&m[1], v), dot(&m[2], v)]
}

#[inline]
pub fn vec_mul<T: Scalar>(v: &V3<T>, m: &M3<T>) -> V3<T> {
    core::array::from_fn(|j| v[0] * m[0][j] + v[1] * m[1][j] + v[2] * m[2][j])
}

#[inline]
pub fn mul<T: Scalar>(a: &M3<T>, b: &M3<T>) -> M3<T> {
    core::array::from_fn(|i| vec_mul(&a[i], b))
}

#[inline]
pub fn det<T: Scalar>(m: &M3<T>) -> T {
    dot(&m[0], &cross(&m[1], &m[2]))
}

#[inline]
pub fn cofactor<T: Scalar>(m: &M3<T>) -> M3<T> {
    [
        cross(&m[1], &m[2]),
        cross(&m[2], &m[0]),
        cross(&m[0], &m[1]),
    ]
}

#[inline]
pub fn tilde<T: Scalar>(x: &V3<T>) -> M3<T> {
    let o = T::zero();
    [[o, -x[2], x[1]], [x[2], o, -x[0]], [-x[1], x[0], o]]
}

// ---- src/product.rs and src/transform.rs: the operators, by value ----------

/// `Transform * Column` (and `Rotation * Column`), (1.13): the columns
/// scaled by x̄'s elements and summed.
#[inline]
pub fn tr_mul_col<T: Scalar>(e: Cols<T>, x: V3<T>) -> V3<T> {
    vec_mul(&x, &e.0)
}

/// `Transform * Transform`, (2.17), on columns: (A·B)ᵀ = Bᵀ·Aᵀ.
#[inline]
pub fn tr_mul_tr<T: Scalar>(a: Cols<T>, b: Cols<T>) -> Cols<T> {
    Cols(mul(&b.0, &a.0))
}

/// `Transform::transpose`, (1.15).
#[inline]
pub fn tr_transpose<T: Scalar>(e: Cols<T>) -> Cols<T> {
    Cols(transpose(&e.0))
}

// ---- src/vector.rs and src/impls.rs: Column, by value as the API takes it ----

/// `Column * k` (src/product.rs).
#[inline]
pub fn col_scale<T: Scalar>(a: V3<T>, k: T) -> V3<T> {
    a.map(|x| x * k)
}

/// `Column / k` (vector_space!).
#[inline]
pub fn col_div<T: Scalar>(a: V3<T>, k: T) -> V3<T> {
    a.map(|x| x / k)
}

/// `Column + Column` (vector_space!).
#[inline]
pub fn col_add<T: Scalar>(a: V3<T>, b: V3<T>) -> V3<T> {
    zip(a, b, |a, b| a + b)
}

/// `Column::dot`.
#[inline]
pub fn col_dot<T: Scalar>(a: V3<T>, b: V3<T>) -> T {
    dot(&a, &b)
}

/// `Column::cross`.
#[inline]
pub fn col_cross<T: Scalar>(a: V3<T>, b: V3<T>) -> V3<T> {
    cross(&a, &b)
}

/// `Column::is_finite`.
#[inline]
pub fn is_finite<T: Scalar>(a: V3<T>) -> bool {
    a.iter().all(|x| x.is_finite())
}

/// `Column::norm_squared`.
#[inline]
pub fn norm_squared<T: Scalar>(a: V3<T>) -> T {
    col_dot(a, a)
}

/// `Column::norm`.
#[inline]
pub fn norm<T: Scalar>(a: V3<T>) -> T {
    let n2 = norm_squared(a);
    if well_scaled(n2) {
        return n2.sqrt();
    }
    norm_rescaled(a)
}

#[cold]
fn norm_rescaled<T: Scalar>(c: V3<T>) -> T {
    if c.iter().any(|x| x.is_nan()) {
        return T::nan();
    }
    let m = c.iter().fold(T::zero(), |m, x| m.max(x.abs()));
    if m == T::zero() || m.is_infinite() {
        return m;
    }
    m * norm_squared(col_div(c, m)).sqrt()
}

/// Why a column could not be normalised (`NormalizeError`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NormalizeError {
    Zero,
    NotFinite,
}

/// `mat3::well_scaled`.
#[inline]
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn well_scaled<T: Scalar>(squares: T) -> bool {
    // `!(x > max)` rather than `x <= max`: the first test has already failed
    // NaN, and this form compares with the constant in memory.
    squares > T::min_positive_value() / T::epsilon() && !(squares > T::max_value())
}

/// `mat3::well_scaled_branch_free`.
#[inline]
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn well_scaled_branch_free<T: Scalar>(squares: T) -> bool {
    (squares > T::min_positive_value() / T::epsilon()) & !(squares > T::max_value())
}

/// `Column::try_normalize_slice`: `Err((index, error, refused))`.
pub fn try_normalize_slice<T: Scalar>(
    input: &[V3<T>],
    output: &mut [V3<T>],
) -> Result<(), (usize, NormalizeError, usize)> {
    assert_eq!(input.len(), output.len());
    let mut all_well_scaled = true;
    for (x, y) in input.iter().zip(output.iter_mut()) {
        let n2 = dot(x, x);
        all_well_scaled &= well_scaled_branch_free(n2);
        *y = col_div(*x, n2.sqrt());
    }
    if all_well_scaled {
        return Ok(());
    }
    let mut refused: Option<(usize, NormalizeError, usize)> = None;
    for (index, (x, y)) in input.iter().zip(output.iter_mut()).enumerate() {
        if well_scaled(dot(x, x)) {
            continue;
        }
        match try_normalize(*x) {
            Ok(unit) => *y = unit,
            Err(error) => {
                *y = *x;
                refused.get_or_insert((index, error, 0)).2 += 1;
            }
        }
    }
    refused.map_or(Ok(()), Err)
}

/// `Column::try_normalize`.
#[inline]
pub fn try_normalize<T: Scalar>(a: V3<T>) -> Result<V3<T>, NormalizeError> {
    let n2 = norm_squared(a);
    if well_scaled(n2) {
        return Ok(col_div(a, n2.sqrt()));
    }
    try_normalize_rescaled(a)
}

#[inline(always)]
fn try_normalize_rescaled<T: Scalar>(a: V3<T>) -> Result<V3<T>, NormalizeError> {
    if !is_finite(a) {
        return Err(NormalizeError::NotFinite);
    }
    let m = a.iter().fold(T::zero(), |m, x| m.max(x.abs()));
    if m == T::zero() {
        return Err(NormalizeError::Zero);
    }
    let scaled = col_div(a, m);
    Ok(col_div(scaled, norm(scaled)))
}

// ---- src/rotation/axis_angle.rs -------------------------------------------

/// `AxisAngleError`, as far as these kernels need it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AxisAngleError {
    ZeroAxis,
    NonFiniteAxis,
    NonFiniteAngle,
    NonFiniteRotationVector,
    NonFiniteRate,
}

/// `Rotation::from_axis_angle` (`axis_angle::from_axis_angle`).
#[inline(always)]
pub fn from_axis_angle<T: Scalar>(axis: V3<T>, angle: T) -> Result<Cols<T>, AxisAngleError> {
    match try_normalize(axis) {
        Ok(unit) => {
            let rows = rodrigues(unit, angle);
            if rows[0][0].is_nan() {
                Err(AxisAngleError::NonFiniteAngle)
            } else {
                Ok(from_rows(rows))
            }
        }
        Err(_) if !angle.is_finite() => Err(AxisAngleError::NonFiniteAngle),
        Err(NormalizeError::Zero) => Err(AxisAngleError::ZeroAxis),
        Err(NormalizeError::NotFinite) => Err(AxisAngleError::NonFiniteAxis),
    }
}

/// `Rotation::rodrigues`.
#[inline]
pub fn rodrigues<T: Scalar>(a: V3<T>, angle: T) -> M3<T> {
    // From the half angle: sin ϑ = 2sc, 1 − cos ϑ = 2s² and
    // cos ϑ = (c − s)(c + s), each to a few ulps relative, with no
    // division and no branch on the way to the elements.
    let (s, c) = (angle * lit(0.5)).sin_cos();
    let one = T::one();
    let two = one + one;
    let sin = two * s * c;
    let versine = two * s * s;
    let cos = (c - s) * (c + s);
    let [a1, a2, a3] = a;
    let squares = [a1 * a1, a2 * a2, a3 * a3];
    // For ϑ ≤ π/2 (1 − cos ϑ ≤ 1) both terms of cos ϑ + (1 − cos ϑ) aᵢ² are
    // ≥ 0, so that form cancels nothing for any aᵢ: one test instead of
    // three. (Written `!(v > 1)`, it compares with 1 in memory; a NaN takes
    // either form to NaN.)
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    let diagonal = if !(versine > one) {
        squares.map(|x| cos + versine * x)
    } else {
        core::array::from_fn(|i| {
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            if squares[i] < lit(0.5) {
                cos + versine * squares[i]
            } else {
                one - versine * (squares[j] + squares[k])
            }
        })
    };
    let (s1, s2, s3) = (a1 * sin, a2 * sin, a3 * sin);
    let (v12, v13, v23) = (
        versine * (a1 * a2),
        versine * (a1 * a3),
        versine * (a2 * a3),
    );
    [
        [diagonal[0], v12 - s3, v13 + s2],
        [v12 + s3, diagonal[1], v23 - s1],
        [v13 - s2, v23 + s1, diagonal[2]],
    ]
}

// ---- src/rotation/exponential.rs ------------------------------------------

/// `Rotation::exp` (`exponential::exp`).
#[inline(always)]
pub fn exp<T: Scalar>(u: V3<T>) -> M3<T> {
    let n2 = dot(&u, &u);
    if well_scaled(n2) {
        let angle = n2.sqrt();
        return rodrigues(u.map(|x| x / angle), angle);
    }
    exp_rescaled(u[0], u[1], u[2])
}

#[cold]
#[inline(never)]
fn exp_rescaled<T: Scalar>(u1: T, u2: T, u3: T) -> M3<T> {
    let u = [u1, u2, u3];
    match try_normalize(u) {
        Ok(axis) => rodrigues(axis, norm(u)),
        Err(NormalizeError::Zero) => identity(),
        Err(NormalizeError::NotFinite) => [[T::nan(); 3]; 3],
    }
}

// ---- src/rotation/quaternion_kernel.rs ------------------------------------

/// `quaternion_kernel::from_matrix`.
pub fn quaternion_from_matrix<T: Scalar>(columns: &M3<T>) -> Q4<T> {
    quaternion_from_matrix_signed(
        columns,
        |q| {
            if q[0] < T::zero() {
                q.map(|c| -c)
            } else {
                q
            }
        },
    )
}

/// `quaternion_kernel::from_matrix_signed`.
#[inline(always)]
fn quaternion_from_matrix_signed<T: Scalar>(
    columns: &M3<T>,
    sign: impl Fn(Q4<T>) -> Q4<T>,
) -> Q4<T> {
    let m = |i: usize, j: usize| columns[j][i];
    let one = T::one();
    let column = if m(2, 2) <= T::zero() {
        if m(0, 0) >= m(1, 1) {
            [
                m(2, 1) - m(1, 2),
                one + m(0, 0) - m(1, 1) - m(2, 2),
                m(0, 1) + m(1, 0),
                m(0, 2) + m(2, 0),
            ]
        } else {
            [
                m(0, 2) - m(2, 0),
                m(0, 1) + m(1, 0),
                one - m(0, 0) + m(1, 1) - m(2, 2),
                m(1, 2) + m(2, 1),
            ]
        }
    } else if m(0, 0) + m(1, 1) >= T::zero() {
        return unit4([
            one + (m(0, 0) + m(1, 1)) + m(2, 2),
            m(2, 1) - m(1, 2),
            m(0, 2) - m(2, 0),
            m(1, 0) - m(0, 1),
        ]);
    } else {
        [
            m(1, 0) - m(0, 1),
            m(0, 2) + m(2, 0),
            m(1, 2) + m(2, 1),
            one - m(0, 0) - m(1, 1) + m(2, 2),
        ]
    };
    sign(unit4(column))
}

/// `quaternion_kernel::unit`.
#[inline(always)]
fn unit4<T: Scalar>(c: Q4<T>) -> Q4<T> {
    let norm = ((c[0] * c[0] + c[1] * c[1]) + (c[2] * c[2] + c[3] * c[3])).sqrt();
    c.map(|x| x / norm)
}

/// `quaternion_kernel::to_matrix`.
#[inline]
pub fn quaternion_to_matrix<T: Scalar>(q: &Q4<T>) -> M3<T> {
    let [q0, q1, q2, q3] = *q;
    let one = T::one();
    let (d1, d2, d3) = (q1 + q1, q2 + q2, q3 + q3);
    let (xx, yy, zz) = (q1 * d1, q2 * d2, q3 * d3);
    let (xy, xz, yz) = (q1 * d2, q1 * d3, q2 * d3);
    let (wx, wy, wz) = (q0 * d1, q0 * d2, q0 * d3);
    [
        [one - (yy + zz), xy - wz, xz + wy],
        [xy + wz, one - (xx + zz), yz - wx],
        [xz - wy, yz + wx, one - (xx + yy)],
    ]
}

// ---- src/euler_parameters.rs ----------------------------------------------

fn dot4<T: Scalar>(a: &Q4<T>, b: &Q4<T>) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

/// `EulerParameters::canonical`.
pub fn canonical<T: Scalar>(q: Q4<T>) -> Q4<T> {
    // One comparison of q0 decides the usual case.
    if q[0] > T::zero() {
        return q;
    }
    if q[0] < T::zero() {
        return q.map(|c| -c);
    }
    let leading = q.iter().copied().find(|x| *x != T::zero());
    match leading {
        Some(x) if x < T::zero() => q.map(|c| -c),
        _ => q,
    }
}

/// `EulerParameters::from_transform`.
pub fn euler_from_transform<T: Scalar>(e: Cols<T>) -> Q4<T> {
    quaternion_from_matrix_signed(&e.0, canonical)
}

/// `EulerParameters::to_transform`.
pub fn euler_to_transform<T: Scalar>(q: Q4<T>) -> Cols<T> {
    from_rows(quaternion_to_matrix(&q))
}

/// `EulerParameters::from_axis_angle`.
pub fn euler_from_axis_angle<T: Scalar>(axis: V3<T>, angle: T) -> Result<Q4<T>, AxisAngleError> {
    if !angle.is_finite() {
        return Err(AxisAngleError::NonFiniteAngle);
    }
    let a = try_normalize(axis).map_err(|e| match e {
        NormalizeError::Zero => AxisAngleError::ZeroAxis,
        NormalizeError::NotFinite => AxisAngleError::NonFiniteAxis,
    })?;
    let (sin, cos) = (angle * lit(0.5)).sin_cos();
    let [a1, a2, a3] = a;
    Ok(canonical([cos, sin * a1, sin * a2, sin * a3]))
}

/// `EulerParameters::from_rotation_vector`.
#[inline]
pub fn euler_from_rotation_vector<T: Scalar>(u: V3<T>) -> Result<Q4<T>, AxisAngleError> {
    let n2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    let (cos, k) = if well_scaled(n2) {
        let angle = n2.sqrt();
        let (sin, cos) = (angle * lit(0.5)).sin_cos();
        (cos, sin / angle)
    } else {
        half_angle_rescaled(u)?
    };
    Ok(half_angle_parameters(u, cos, k))
}

#[inline]
fn half_angle_parameters<T: Scalar>(u: V3<T>, cos: T, k: T) -> Q4<T> {
    let k = if cos < T::zero() { -k } else { k };
    [cos.abs(), k * u[0], k * u[1], k * u[2]]
}

#[cold]
fn half_angle_rescaled<T: Scalar>(u: V3<T>) -> Result<(T, T), AxisAngleError> {
    let angle = norm(u);
    if !angle.is_finite() {
        return Err(AxisAngleError::NonFiniteRotationVector);
    }
    if angle < T::epsilon().sqrt() {
        return Ok((T::one(), lit(0.5)));
    }
    let (sin, cos) = (angle * lit(0.5)).sin_cos();
    Ok((cos, sin / angle))
}

/// `EulerParameters::rotate`.
pub fn euler_rotate<T: Scalar>(q: Q4<T>, x: V3<T>) -> V3<T> {
    let [q0, q1, q2, q3] = q;
    let v = [q1, q2, q3];
    let two = lit::<T>(2.0);
    let t = col_scale(col_cross(v, x), two);
    col_add(col_add(x, col_scale(t, q0)), col_cross(v, t))
}

/// `EulerParameters * EulerParameters`, the Hamilton product.
#[inline]
pub fn euler_mul<T: Scalar>(a: Q4<T>, b: Q4<T>) -> Q4<T> {
    let [a0, a1, a2, a3] = a;
    let [b0, b1, b2, b3] = b;
    [
        b0 * a0 - b1 * a1 - b3 * a3 - b2 * a2,
        b0 * a1 + b1 * a0 + b3 * a2 - b2 * a3,
        b0 * a2 + b1 * a3 - b3 * a1 + b2 * a0,
        b0 * a3 - b1 * a2 + b3 * a0 + b2 * a1,
    ]
}

/// `EulerParametersError`, as far as `normalize` needs it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EulerParametersError<T> {
    NotFinite { index: usize },
    NotUnit { deviation: T, tolerance: T },
    Zero,
}

/// `EulerParameters::normalize` (`normalized`).
#[inline]
pub fn euler_normalize<T: Scalar>(q: Q4<T>) -> Result<Q4<T>, EulerParametersError<T>> {
    let n2 = dot4(&q, &q);
    if well_scaled(n2) {
        let norm = n2.sqrt();
        return Ok(q.map(|x| x / norm));
    }
    euler_normalize_rescaled(q)
}

#[cold]
fn euler_normalize_rescaled<T: Scalar>(q: Q4<T>) -> Result<Q4<T>, EulerParametersError<T>> {
    if let Some(index) = q.iter().position(|x| !x.is_finite()) {
        return Err(EulerParametersError::NotFinite { index });
    }
    let scale = q.iter().fold(T::zero(), |m, x| m.max(x.abs()));
    if scale == T::zero() {
        return Err(EulerParametersError::Zero);
    }
    let scaled = q.map(|x| x / scale);
    let norm = dot4(&scaled, &scaled).sqrt();
    Ok(scaled.map(|x| x / norm))
}

/// `EulerParameters::derivative_from_body`.
pub fn euler_derivative_from_body<T: Scalar>(q: Q4<T>, omega: V3<T>) -> Q4<T> {
    euler_rate(q, omega, -T::one())
}

/// `EulerParameters::rate`.
fn euler_rate<T: Scalar>(q: Q4<T>, w: V3<T>, sign: T) -> Q4<T> {
    let [q0, q1, q2, q3] = q;
    let h = col_scale(w, lit::<T>(0.5));
    let qv = [q1, q2, q3];
    let [v1, v2, v3] = col_add(col_scale(h, q0), col_scale(col_cross(h, qv), sign));
    [-col_dot(h, qv), v1, v2, v3]
}

// ---- src/attitude.rs --------------------------------------------------------

#[inline]
fn samples<T: Scalar>(omega: &impl Fn(T) -> V3<T>, t: T, h: T) -> [V3<T>; 3] {
    let half = lit::<T>(0.5);
    [omega(t), omega(t + h * half), omega(t + h)].map(|w| w)
}

#[inline]
fn matrix_rate<T: Scalar>(e: &M3<T>, w: &V3<T>) -> M3<T> {
    [cross(&e[0], w), cross(&e[1], w), cross(&e[2], w)]
}

/// `attitude::direct_step`.
pub fn direct_step<T: Scalar>(e: Cols<T>, t: T, h: T, omega: impl Fn(T) -> V3<T>) -> Cols<T> {
    let half = lit::<T>(0.5);
    let [w0, w_mid, w1] = samples(&omega, t, h);
    let y = to_rows(e);
    let add = |a: &M3<T>, b: &M3<T>, k: T| zip_m(*a, *b, |x, y| x + k * y);
    let k1 = matrix_rate(&y, &w0);
    let k2 = matrix_rate(&add(&y, &k1, h * half), &w_mid);
    let k3 = matrix_rate(&add(&y, &k2, h * half), &w_mid);
    let k4 = matrix_rate(&add(&y, &k3, h), &w1);
    let sixth = h / lit(6.0);
    let next: M3<T> = core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            y[i][j] + sixth * (k1[i][j] + (k2[i][j] + k3[i][j]) * lit(2.0) + k4[i][j])
        })
    });
    let inverse_t = inverse_transpose(&next);
    let polished = newton_average(&next, &inverse_t);
    if (det(&polished) - T::one()).abs() <= lit::<T>(8.0) * T::epsilon() {
        return from_rows(polished);
    }
    far_from_the_rotations(polished)
}

/// `attitude::far_from_the_rotations`, through the library's
/// `orthonormalize` (the same iteration; never reached by the benchmarks).
#[cold]
#[inline(never)]
fn far_from_the_rotations<T: Scalar>(polished: M3<T>) -> Cols<T> {
    from_rows(
        match hassenpflug::Transform::<(), (), T>::orthonormalize(polished) {
            Ok(q) => q.to_rows(),
            Err(_) => [[T::nan(); 3]; 3],
        },
    )
}

#[inline]
pub fn polar_step<T: Scalar>(m: &M3<T>) -> M3<T> {
    newton_average(m, &inverse_transpose(m))
}

/// `attitude::inverse_transpose`.
#[inline(always)]
fn inverse_transpose<T: Scalar>(m: &M3<T>) -> M3<T> {
    let c = cofactor(m);
    // det M expanded along the second column, Σᵢ Mᵢ₂ Cᵢ₂, on the cofactors
    // at hand: any row or column would do; this one vectorises best.
    let det = m[0][1] * c[0][1] + m[1][1] * c[1][1] + m[2][1] * c[2][1];
    let inverse_det = T::one() / det;
    map_m(c, |c| c * inverse_det)
}

/// `attitude::newton_average`.
#[inline(always)]
fn newton_average<T: Scalar>(m: &M3<T>, inverse_t: &M3<T>) -> M3<T> {
    zip_m(*m, *inverse_t, |a, b| lit::<T>(0.5) * (a + b))
}

/// `attitude::euler_parameters_rk4_step`.
pub fn euler_parameters_rk4_step<T: Scalar>(
    q: Q4<T>,
    t: T,
    h: T,
    omega: impl Fn(T) -> V3<T>,
) -> Q4<T> {
    let half = lit::<T>(0.5);
    let (w0, w_mid, w1) = (omega(t), omega(t + h * half), omega(t + h));
    let y = q;
    let f = |y: Q4<T>, w: V3<T>| euler_derivative_from_body(y, w);
    let add = |a: Q4<T>, b: Q4<T>, k: T| -> Q4<T> { core::array::from_fn(|i| a[i] + k * b[i]) };
    let k1 = f(y, w0);
    let k2 = f(add(y, k1, h * half), w_mid);
    let k3 = f(add(y, k2, h * half), w_mid);
    let k4 = f(add(y, k3, h), w1);
    let sixth = h / lit(6.0);
    let next: Q4<T> =
        core::array::from_fn(|i| y[i] + sixth * (k1[i] + (k2[i] + k3[i]) * lit(2.0) + k4[i]));
    match euler_normalize(next) {
        Ok(q) => q,
        Err(_) => [T::nan(); 4],
    }
}

/// `attitude::exponential_step`.
pub fn exponential_step<T: Scalar>(e: Cols<T>, t: T, h: T, omega: impl Fn(T) -> V3<T>) -> Cols<T> {
    let w = omega(t + h * lit(0.5));
    right_multiply_by_exp(e, col_scale(w, h))
}

#[inline(always)]
fn right_multiply_by_exp<T: Scalar>(e: Cols<T>, u: V3<T>) -> Cols<T> {
    let step = transpose(&exp(u));
    Cols(polar_step(&mul(&step, &e.0)))
}

#[inline]
fn dexp_inverse<T: Scalar>(u: &V3<T>, w: &V3<T>) -> V3<T> {
    let uxw = cross(u, w);
    let uxuxw = cross(u, &uxw);
    core::array::from_fn(|i| w[i] + lit::<T>(0.5) * uxw[i] + uxuxw[i] / lit(12.0))
}

/// `attitude::rkmk4_step`.
pub fn rkmk4_step<T: Scalar>(e: Cols<T>, t: T, h: T, omega: impl Fn(T) -> V3<T>) -> Cols<T> {
    let half = lit::<T>(0.5);
    let [w0, w_mid, w1] = samples(&omega, t, h);
    let scale = |v: &V3<T>, k: T| v.map(|x| x * k);
    let k1 = w0;
    let k2 = dexp_inverse(&scale(&k1, h * half), &w_mid);
    let k3 = dexp_inverse(&scale(&k2, h * half), &w_mid);
    let k4 = dexp_inverse(&scale(&k3, h), &w1);
    let sixth = h / lit(6.0);
    let u: V3<T> = core::array::from_fn(|i| sixth * (k1[i] + (k2[i] + k3[i]) * lit(2.0) + k4[i]));
    right_multiply_by_exp(e, u)
}
