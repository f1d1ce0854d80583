//! The accuracy table: every operation's largest error, in multiples of
//! the scalar's ε, measured against a double-double reference
//! (`support/src/reference.rs`, itself checked against mpmath) on random
//! inputs and on the committed worst cases, for `f64` and `f32` from one
//! body, each row checked against the bound its docs state. The book's
//! accuracy page (`docs/src/accuracy.md`) is this table;
//! `cargo test --release --test accuracy -- --nocapture` prints it.
//!
//! Errors are taken against the exact result of the inputs as given: for
//! Euler parameters, of q/‖q‖ (the rotation they stand for, whatever their
//! rounding); for a matrix, of its nearest rotation (its polar factor,
//! computed here in double-double by Newton's iteration).

use hassenpflug_test_support as common;

use std::fmt::Write as _;

use common::double_double::Dd;
use common::reference::{self, DdMat3, DdQuat};
use common::scalar::TestScalar;
use common::SplitMix64;
use hassenpflug::{Column, EulerParameters, Rotation, Transform};

hassenpflug::frame! { S; R; Q; }

/// The scalars measured: `support/src/scalar.rs`'s, with each one's name.
trait Real: TestScalar {
    const NAME: &'static str;
}

impl Real for f64 {
    const NAME: &'static str = "f64";
}

impl Real for f32 {
    const NAME: &'static str = "f32";
}

fn eps<T: Real>() -> f64 {
    T::EPS
}

fn dd<const N: usize, T: Real>(x: [T; N]) -> [Dd; N] {
    x.map(|v| Dd::from(v.f64()))
}

/// E x̄ in double-double for the exact E, and ‖x̄‖.
fn exact_product<T: Real>(exact_e: &DdMat3, x: [T; 3]) -> ([Dd; 3], f64) {
    let xd = dd(x);
    let exact_x: [Dd; 3] = core::array::from_fn(|i| {
        exact_e[i][0] * xd[0] + exact_e[i][1] * xd[1] + exact_e[i][2] * xd[2]
    });
    let size = x.iter().map(|v| v.f64().powi(2)).sum::<f64>().sqrt();
    (exact_x, size)
}

/// q / ‖q‖ in double-double.
fn unit(q: DdQuat) -> DdQuat {
    let n = (q[0].sqr() + q[1].sqr() + q[2].sqr() + q[3].sqr()).sqrt();
    q.map(|x| x / n)
}

/// The Hamilton product a ⊗ b in double-double.
fn hamilton(a: DdQuat, b: DdQuat) -> DdQuat {
    let [a0, a1, a2, a3] = a;
    let [b0, b1, b2, b3] = b;
    [
        a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
        a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
        a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
        a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
    ]
}

/// The polar factor of `m` in double-double (scaled Newton iteration).
fn polar(m: [[f64; 3]; 3]) -> DdMat3 {
    common::dd_algebra::polar_factor(m).expect("a matrix near a rotation")
}

fn max_diff<const N: usize, T: Real>(got: &[T; N], exact: &[Dd; N]) -> f64 {
    got.iter()
        .zip(exact)
        .map(|(g, e)| (Dd::from(g.f64()) - *e).abs().to_f64())
        .fold(0.0, f64::max)
}

fn max_diff_mat<T: Real>(got: &[[T; 3]; 3], exact: &DdMat3) -> f64 {
    (0..3)
        .map(|i| max_diff(&got[i], &exact[i]))
        .fold(0.0, f64::max)
}

/// A random 4-vector normalised in `T`: Euler parameters as a program has
/// them, ‖q‖ within a few ε of 1.
fn parameters<T: Real>(rng: &mut SplitMix64) -> [T; 4] {
    loop {
        let q: [T; 4] = core::array::from_fn(|_| T::of(rng.uniform(-1.0, 1.0)));
        if let Ok(p) = EulerParameters::<S, R, T>::try_normalize_wxyz(q) {
            if q.iter().map(|x| x.f64().powi(2)).sum::<f64>() > 0.01 {
                return p.to_wxyz();
            }
        }
    }
}

/// SciPy 1.17's `Rotation.as_matrix` on scalar-first parameters, its
/// formulas re-implemented here (`scipy/spatial/transform/_rotation.pyx`,
/// `_compute_matrix`, after `from_quat` has divided by the norm): the peer
/// on the same inputs.
fn scipy_matrix(q: [f64; 4]) -> [[f64; 3]; 3] {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let [w, x, y, z] = q.map(|c| c / n);
    let (x2, y2, z2, w2) = (x * x, y * y, z * z, w * w);
    let (xy, zw, xz, yw, yz, xw) = (x * y, z * w, x * z, y * w, y * z, x * w);
    [
        [x2 - y2 - z2 + w2, 2.0 * (xy - zw), 2.0 * (xz + yw)],
        [2.0 * (xy + zw), -x2 + y2 - z2 + w2, 2.0 * (yz - xw)],
        [2.0 * (xz - yw), 2.0 * (yz + xw), -x2 - y2 + z2 + w2],
    ]
}

/// SciPy 1.17's `Rotation.from_matrix` (Markley's method: the largest of
/// E11, E22, E33 and the trace picks the column), scalar first, its
/// formulas re-implemented here as [`scipy_matrix`]'s.
fn scipy_from_matrix(m: [[f64; 3]; 3]) -> [f64; 4] {
    let trace = m[0][0] + m[1][1] + m[2][2];
    let decision = [m[0][0], m[1][1], m[2][2], trace];
    let mut choice = 0;
    for k in 1..4 {
        if decision[k] > decision[choice] {
            choice = k;
        }
    }
    let mut quat = [0.0; 4]; // x, y, z, w
    if choice != 3 {
        let (i, j, k) = (choice, (choice + 1) % 3, (choice + 2) % 3);
        quat[i] = 1.0 - decision[3] + 2.0 * m[i][i];
        quat[j] = m[j][i] + m[i][j];
        quat[k] = m[k][i] + m[i][k];
        quat[3] = m[k][j] - m[j][k];
    } else {
        quat[0] = m[2][1] - m[1][2];
        quat[1] = m[0][2] - m[2][0];
        quat[2] = m[1][0] - m[0][1];
        quat[3] = 1.0 + decision[3];
    }
    let n = (quat[0] * quat[0] + quat[1] * quat[1] + quat[2] * quat[2] + quat[3] * quat[3]).sqrt();
    let [x, y, z, w] = quat.map(|c| c / n);
    [w, x, y, z]
}

/// SciPy 1.17's `Rotation.apply`: the matrix of [`scipy_matrix`] times x̄.
fn scipy_apply(q: [f64; 4], x: [f64; 3]) -> [f64; 3] {
    let m = scipy_matrix(q);
    core::array::from_fn(|i| m[i][0] * x[0] + m[i][1] * x[1] + m[i][2] * x[2])
}

/// SciPy 1.17's `Rotation.__mul__`: the Hamilton product of the stored
/// (normalised) parameters, normalised again.
fn scipy_compose(q: [f64; 4], p: [f64; 4]) -> [f64; 4] {
    let unit = |q: [f64; 4]| {
        let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
        q.map(|c| c / n)
    };
    let ([w1, x1, y1, z1], [w2, x2, y2, z2]) = (unit(q), unit(p));
    // _compose_quat: (w1 v2 + w2 v1 + v1 × v2, w1 w2 − v1 · v2).
    let v = [
        w1 * x2 + w2 * x1 + (y1 * z2 - z1 * y2),
        w1 * y2 + w2 * y1 + (z1 * x2 - x1 * z2),
        w1 * z2 + w2 * z1 + (x1 * y2 - y1 * x2),
    ];
    let w = w1 * w2 - (x1 * x2 + y1 * y2 + z1 * z2);
    unit([w, v[0], v[1], v[2]])
}

/// The rows of a rotation rounded to `T`, from a random axis and angle.
fn e_of<T: Real>(rng: &mut SplitMix64) -> [[T; 3]; 3] {
    let axis = [
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0) + 1e-3,
    ];
    let angle = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
    reference::rodrigues(axis, angle).map(|r| r.map(|x| T::of(x.to_f64())))
}

/// The unit quaternion of a rotation, q0 ≥ 0, in double-double: the
/// largest of 4q_i² picks the column (Shepperd 1978).
fn quaternion_of(m: &DdMat3) -> DdQuat {
    let t = [
        Dd::ONE + m[0][0] + m[1][1] + m[2][2],
        Dd::ONE + m[0][0] - m[1][1] - m[2][2],
        Dd::ONE - m[0][0] + m[1][1] - m[2][2],
        Dd::ONE - m[0][0] - m[1][1] + m[2][2],
    ];
    let mut i = 0;
    for k in 1..4 {
        if t[k] > t[i] {
            i = k;
        }
    }
    let c = match i {
        0 => [
            t[0],
            m[2][1] - m[1][2],
            m[0][2] - m[2][0],
            m[1][0] - m[0][1],
        ],
        1 => [
            m[2][1] - m[1][2],
            t[1],
            m[0][1] + m[1][0],
            m[0][2] + m[2][0],
        ],
        2 => [
            m[0][2] - m[2][0],
            m[0][1] + m[1][0],
            t[2],
            m[1][2] + m[2][1],
        ],
        _ => [
            m[1][0] - m[0][1],
            m[0][2] + m[2][0],
            m[1][2] + m[2][1],
            t[3],
        ],
    };
    let q = unit(c);
    if q[0] < Dd::ZERO {
        q.map(|x| -x)
    } else {
        q
    }
}

/// The rotation vector 2 atan2(‖q̄‖, q0) q̄/‖q̄‖ of a unit quaternion.
fn log_of(q: DdQuat) -> [Dd; 3] {
    let s = (q[1].sqr() + q[2].sqr() + q[3].sqr()).sqrt();
    if s.is_zero() {
        return [Dd::ZERO; 3];
    }
    let angle = Dd::atan2(s, q[0]) * 2.0;
    [q[1] / s * angle, q[2] / s * angle, q[3] / s * angle]
}

/// One row of the table: the operation, the largest error measured in ε
/// for each scalar, and the bound each is checked against.
struct Row {
    operation: &'static str,
    /// The operation as the book writes it, its notation typeset.
    book: &'static str,
    f64: f64,
    f32: f64,
    bound: f64,
    scipy: Option<f64>,
}

/// The largest error of each measured operation in `T`, in ε of `T`.
fn measure<T: Real>(cases: usize) -> [f64; 14] {
    // One generator for each group of rows, so that a row added to one
    // group leaves the inputs, and the figures, of the others as they are.
    let mut rng = SplitMix64::new(0x5EED_ACC0);
    let mut rng_exp = SplitMix64::new(0x5EED_ACC7);
    let mut rng_column = SplitMix64::new(0x5EED_ACC9);
    let mut rng_matrix = SplitMix64::new(0x5EED_ACCB);
    let mut rng_vector = SplitMix64::new(0x5EED_ACCD);
    let mut rng_axis = SplitMix64::new(0x5EED_ACC5);
    let mut worst = [0.0f64; 14];
    for _ in 0..cases {
        let q = parameters::<T>(&mut rng);
        let p = parameters::<T>(&mut rng);
        let exact_q = unit(dd(q));
        // 0: E(q) for q normalised in T.
        let e = EulerParameters::<S, R, T>::from_wxyz_unchecked(q).to_transform();
        let exact_e = reference::quaternion_to_matrix(exact_q);
        worst[0] = worst[0].max(max_diff_mat(&e.to_rows(), &exact_e) / eps::<T>());
        if T::NAME == "f64" {
            let peer = scipy_matrix(q.map(TestScalar::f64));
            SCIPY[0].with(|w| w.set(w.get().max(max_diff_mat(&peer, &exact_e) / f64::EPSILON)));
        }
        // 1: E(q) · x̄, the error over ‖x̄‖.
        let x: [T; 3] = core::array::from_fn(|_| T::of(rng.uniform(-1.0, 1.0)));
        let rotated = EulerParameters::<S, R, T>::from_wxyz_unchecked(q)
            .rotate(Column::from_array(x))
            .to_array();
        let (exact_x, size) = exact_product(&exact_e, x);
        worst[1] = worst[1].max(max_diff(&rotated, &exact_x) / (size * eps::<T>()));
        if T::NAME == "f64" {
            let peer = scipy_apply(q.map(TestScalar::f64), x.map(TestScalar::f64));
            SCIPY[1].with(|w| {
                w.set(
                    w.get()
                        .max(max_diff(&peer, &exact_x) / (size * f64::EPSILON)),
                )
            });
        }
        // 2: q ⊗ p against the product of the normalised rotations, and
        // 3: against the exact product of the inputs as given.
        let product = (EulerParameters::<S, R, T>::from_wxyz_unchecked(q)
            * EulerParameters::<R, Q, T>::from_wxyz_unchecked(p))
        .to_wxyz();
        let exact_product = hamilton(exact_q, unit(dd(p)));
        worst[2] = worst[2].max(max_diff(&product, &exact_product) / eps::<T>());
        if T::NAME == "f64" {
            let peer = scipy_compose(q.map(TestScalar::f64), p.map(TestScalar::f64));
            SCIPY[2].with(|w| w.set(w.get().max(max_diff(&peer, &exact_product) / f64::EPSILON)));
        }
        // 6: the product normalised, as SciPy's is: the difference of the
        // two rows above is that normalisation.
        let normalised = EulerParameters::<S, Q, T>::try_normalize_wxyz(product)
            .unwrap()
            .to_wxyz();
        worst[6] = worst[6].max(max_diff(&normalised, &exact_product) / eps::<T>());
        let exact_of_inputs = hamilton(dd(q), dd(p));
        worst[3] = worst[3].max(max_diff(&product, &exact_of_inputs) / eps::<T>());
        // 4: matrix → q → matrix, against the input's polar factor.
        let rows = e.to_rows();
        let back = EulerParameters::from_transform(e).to_transform().to_rows();
        let exact_polar = polar(rows.map(|r| r.map(TestScalar::f64)));
        worst[4] = worst[4].max(max_diff_mat(&back, &exact_polar) / eps::<T>());
        if T::NAME == "f64" {
            let wide = rows.map(|r| r.map(TestScalar::f64));
            let peer = scipy_matrix(scipy_from_matrix(wide));
            SCIPY[4].with(|w| {
                w.set(
                    w.get()
                        .max(max_diff_mat(&peer, &exact_polar) / f64::EPSILON),
                )
            });
        }
        // 7: exp(ū) for ‖ū‖ ≤ π, and 8: for π < ‖ū‖ ≤ 4π, where the
        // rounding of ϑ = ‖ū‖ itself enters, relative to (1 + ϑ/π).
        let direction: [f64; 3] = core::array::from_fn(|_| rng_exp.uniform(-1.0, 1.0));
        let length = rng_exp.uniform(0.0, 4.0 * std::f64::consts::PI);
        let scale = length / direction.iter().map(|v| v * v).sum::<f64>().sqrt();
        let u: [T; 3] = direction.map(|v| T::of(v * scale));
        let norm = u.iter().map(|v| v.f64().powi(2)).sum::<f64>().sqrt();
        if norm > 0.0 {
            let got = Rotation::<S, T>::exp(Column::from_array(u)).to_rows();
            let exact = reference::exp_map(u.map(TestScalar::f64));
            let error = max_diff_mat(&got, &exact) / eps::<T>();
            if norm <= std::f64::consts::PI {
                worst[7] = worst[7].max(error);
            } else {
                worst[8] = worst[8].max(error / (1.0 + norm / std::f64::consts::PI));
            }
        }
        // 9: ‖x̄‖ relative, 10: x̄/‖x̄‖, for columns of any scale.
        // The reference is taken of the column scaled by 2⁻ᵉ (exact), where
        // double-double keeps all its digits.
        let e = (rng_column.uniform(-1.0, 1.0) * f64::from(T::MAX_BINARY_EXP)).round() as i32;
        let mantissas: [f64; 3] = core::array::from_fn(|_| rng_column.uniform(-1.0, 1.0));
        let column: [T; 3] = mantissas.map(|m| T::of(m * 2f64.powi(e)));
        let scaled = column.map(|v| Dd::from(v.f64() * 2f64.powi(-e)));
        let exact_norm = scaled.iter().map(|v| v.sqr()).sum::<Dd>().sqrt();
        if exact_norm.to_f64() > 0.0 {
            let norm = Column::<S, T>::from_array(column).norm().f64() * 2f64.powi(-e);
            let relative = (Dd::from(norm) - exact_norm).abs().to_f64() / exact_norm.to_f64();
            worst[9] = worst[9].max(relative / eps::<T>());
            let unit = Column::<S, T>::from_array(column)
                .try_normalize()
                .unwrap()
                .to_array();
            let exact_unit = scaled.map(|v| v / exact_norm);
            worst[10] = worst[10].max(max_diff(&unit, &exact_unit) / eps::<T>());
        }
        // 11: from_transform against the parameters of the polar factor,
        // 12: log against its rotation vector, relative to the angle.
        let rows = e_of(&mut rng_matrix);
        let exact_rotation = polar(rows.map(|r| r.map(TestScalar::f64)));
        let exact_q = quaternion_of(&exact_rotation);
        let t = Transform::<S, R, T>::from_rows_unchecked(rows);
        let q = EulerParameters::from_transform(t).to_wxyz();
        let minus = exact_q.map(|x| -x);
        worst[11] = worst[11].max(max_diff(&q, &exact_q).min(max_diff(&q, &minus)) / eps::<T>());
        let log = Rotation::<S, T>::from_rows_unchecked(rows).log().to_array();
        let exact_log = log_of(exact_q);
        let angle = (exact_log[0].sqr() + exact_log[1].sqr() + exact_log[2].sqr())
            .sqrt()
            .to_f64();
        if angle > 0.0 && angle < 3.1 {
            worst[12] = worst[12].max(max_diff(&log, &exact_log) / (angle * eps::<T>()));
        }
        // 13: EulerParameters::try_exp against (4.2) at the exact length.
        let u = Column::<S, T>::from_array(core::array::from_fn(|_| {
            T::of(rng_vector.uniform(-3.0, 3.0))
        }));
        let q = EulerParameters::<S, R, T>::try_exp(u).unwrap().to_wxyz();
        let exact = reference::exp_map_quaternion(u.to_array().map(TestScalar::f64));
        let minus = exact.map(|x| -x);
        worst[13] = worst[13].max(max_diff(&q, &exact).min(max_diff(&q, &minus)) / eps::<T>());
        // 5: R(ā, ϑ) from an axis and an angle in [−π, π].
        let axis: [T; 3] = core::array::from_fn(|_| T::of(rng_axis.uniform(-1.0, 1.0)));
        let angle = T::of(rng_axis.uniform(-std::f64::consts::PI, std::f64::consts::PI));
        if let Ok(r) = Rotation::<S, T>::try_from_axis_angle(Column::from_array(axis), angle) {
            let exact = reference::rodrigues(axis.map(TestScalar::f64), angle.f64());
            worst[5] = worst[5].max(max_diff_mat(&r.to_rows(), &exact) / eps::<T>());
        }
    }
    worst
}

/// SciPy's largest error on the same inputs, per row (f64).
type Worst = std::thread::LocalKey<std::cell::Cell<f64>>;

thread_local! {
    static SCIPY_0: std::cell::Cell<f64> = const { std::cell::Cell::new(0.0) };
    static SCIPY_1: std::cell::Cell<f64> = const { std::cell::Cell::new(0.0) };
    static SCIPY_2: std::cell::Cell<f64> = const { std::cell::Cell::new(0.0) };
    static SCIPY_4: std::cell::Cell<f64> = const { std::cell::Cell::new(0.0) };
}

static SCIPY: [&Worst; 5] = [&SCIPY_0, &SCIPY_1, &SCIPY_2, &SCIPY_2, &SCIPY_4];

#[test]
fn the_accuracy_table() {
    let cases = if cfg!(debug_assertions) {
        20_000
    } else {
        200_000
    };
    let w64 = measure::<f64>(cases);
    let w32 = measure::<f32>(cases);
    let rows = [
        Row {
            operation: "E(q), q normalised in the scalar (`to_transform`)",
            book: "<span class=\"math\">\\underline{\\overline{E}}(q)</span>, <span class=\"math\">q</span> normalised in the scalar (`to_transform`)",
            f64: w64[0],
            f32: w32[0],
            bound: 2.5,
            scipy: Some(SCIPY[0].with(|w| w.get())),
        },
        Row {
            operation: "E(q) · x̄, error / ‖x̄‖ (`rotate`)",
            book: "<span class=\"math\">\\underline{\\overline{E}}(q)\\cdot\\overline{x}</span>, error / <span class=\"math\">\\lVert\\overline{x}\\rVert</span> (`rotate`)",
            f64: w64[1],
            f32: w32[1],
            bound: 3.0,
            scipy: Some(SCIPY[1].with(|w| w.get())),
        },
        Row {
            operation: "q ⊗ p, against the product of q/‖q‖ and p/‖p‖",
            book: "<span class=\"math\">q\\otimes p</span>, against the product of <span class=\"math\">q/\\lVert q\\rVert</span> and <span class=\"math\">p/\\lVert p\\rVert</span>",
            f64: w64[2],
            f32: w32[2],
            bound: 2.5,
            // Not normalised: the exact product of the inputs, whose norm
            // is theirs; the row below normalises, as SciPy does.
            scipy: None,
        },
        Row {
            operation: "q ⊗ p normalised after, as SciPy's, against the same",
            book: "<span class=\"math\">q\\otimes p</span> normalised after, as SciPy's, against the same",
            f64: w64[6],
            f32: w32[6],
            bound: 1.5,
            scipy: Some(SCIPY[2].with(|w| w.get())),
        },
        Row {
            operation: "q ⊗ p, against the exact product of q and p",
            book: "<span class=\"math\">q\\otimes p</span>, against the exact product of <span class=\"math\">q</span> and <span class=\"math\">p</span>",
            f64: w64[3],
            f32: w32[3],
            bound: 1.5,
            scipy: None,
        },
        Row {
            operation: "matrix → q → matrix, against the polar factor",
            book: "matrix → <span class=\"math\">q</span> → matrix, against the polar factor",
            f64: w64[4],
            f32: w32[4],
            bound: 3.0,
            scipy: Some(SCIPY[4].with(|w| w.get())),
        },
        Row {
            operation: "e^{ũ}, ‖ū‖ ≤ π (`Rotation::exp`)",
            book: "<span class=\"math\">e^{\\underline{\\overline{\\tilde{u}}}}</span>, <span class=\"math\">\\lVert\\overline{u}\\rVert \\leq \\pi</span> (`Rotation::exp`)",
            f64: w64[7],
            f32: w32[7],
            bound: 4.0,
            scipy: None,
        },
        Row {
            operation: "e^{ũ}, π < ‖ū‖ ≤ 4π, over 1 + ‖ū‖/π",
            book: "<span class=\"math\">e^{\\underline{\\overline{\\tilde{u}}}}</span>, <span class=\"math\">\\pi \\lt \\lVert\\overline{u}\\rVert \\leq 4\\pi</span>, over <span class=\"math\">1 + \\lVert\\overline{u}\\rVert/\\pi</span>",
            f64: w64[8],
            f32: w32[8],
            bound: 4.0,
            scipy: None,
        },
        Row {
            operation: "‖x̄‖ relative, any scale (`Column::norm`)",
            book: "<span class=\"math\">\\lVert\\overline{x}\\rVert</span> relative, any scale (`Column::norm`)",
            f64: w64[9],
            f32: w32[9],
            bound: 1.5,
            scipy: None,
        },
        Row {
            operation: "x̄/‖x̄‖, any scale (`Column::try_normalize`)",
            book: "<span class=\"math\">\\overline{x}/\\lVert\\overline{x}\\rVert</span>, any scale (`Column::try_normalize`)",
            f64: w64[10],
            f32: w32[10],
            bound: 2.0,
            scipy: None,
        },
        Row {
            operation: "matrix → q, against the polar factor's (`from_transform`)",
            book: "matrix → <span class=\"math\">q</span>, against the polar factor's (`from_transform`)",
            f64: w64[11],
            f32: w32[11],
            bound: 3.0,
            scipy: None,
        },
        Row {
            operation: "log R̄ relative to ϑ, ϑ < 3.1 (`Rotation::log`)",
            book: "<span class=\"math\">\\log\\underline{\\overline{R}}</span> relative to <span class=\"math\">\\vartheta</span>, <span class=\"math\">\\vartheta \\lt 3.1</span> (`Rotation::log`)",
            f64: w64[12],
            f32: w32[12],
            bound: 8.0,
            scipy: None,
        },
        Row {
            operation: "ū → q, at the exact ‖ū‖ (`EulerParameters::try_exp`)",
            book: "<span class=\"math\">\\overline{u}\\to q</span>, at the exact <span class=\"math\">\\lVert\\overline{u}\\rVert</span> (`EulerParameters::try_exp`)",
            f64: w64[13],
            f32: w32[13],
            bound: 3.0,
            scipy: None,
        },
        Row {
            operation: "R̄(ā, ϑ), −π ≤ ϑ ≤ π (`Rotation::try_from_axis_angle`)",
            book: "<span class=\"math\">\\underline{\\overline{R}}(\\overline{a}, \\vartheta)</span>, <span class=\"math\">-\\pi \\leq \\vartheta \\leq \\pi</span> (`Rotation::try_from_axis_angle`)",
            f64: w64[5],
            f32: w32[5],
            bound: 4.0,
            scipy: None,
        },
    ];
    let mut table = String::from(
        "| operation | f64, ε | f32, ε | bound, ε | SciPy's formulas, same inputs, f64, ε |\n|---|---:|---:|---:|---:|\n",
    );
    for row in &rows {
        writeln!(
            table,
            "| {} | {:.2} | {:.2} | {:.1} | {} |",
            row.operation,
            row.f64,
            row.f32,
            row.bound,
            row.scipy.map_or("–".to_owned(), |x| format!("{x:.2}"))
        )
        .unwrap();
    }
    println!("{cases} cases each\n\n{table}");
    let mut book = String::new();
    for (row, line) in rows.iter().zip(table.lines().skip(2)) {
        let figures = line.split_once(" | ").unwrap().1;
        writeln!(book, "| {} | {figures}", row.book).unwrap();
    }

    // The book's page states this table: the same figures from the
    // release run (200,000 cases), and none exceeded in a debug run (the
    // first 20,000 of the same cases).
    let page = include_str!("../docs/src/accuracy.md");
    let stated: Vec<&str> = page
        .lines()
        .filter(|l| l.starts_with("| ") && !l.contains(" ε") && l.matches(" | ").count() == 4)
        .collect();
    let measured: Vec<&str> = book.lines().collect();
    let on_page: Vec<&str> = stated
        .into_iter()
        .filter(|l| !l.starts_with("| operation"))
        .collect();
    assert_eq!(
        on_page.len(),
        measured.len(),
        "the page's table has {} rows, the test {}",
        on_page.len(),
        measured.len()
    );
    for (page_row, row) in on_page.iter().zip(&measured) {
        if cfg!(debug_assertions) {
            let figures = |r: &str| -> Vec<f64> {
                r.split(" | ")
                    .skip(1)
                    .take(2)
                    .map(|x| x.trim().parse().unwrap())
                    .collect()
            };
            let (p, m) = (figures(page_row), figures(row));
            assert!(
                m[0] <= p[0] && m[1] <= p[1],
                "{row} exceeds the page's {page_row}"
            );
        } else {
            assert_eq!(page_row, row, "docs/src/accuracy.md is out of date");
        }
    }
    // At or below the peer on every row it has, on the same inputs; the
    // normalised product is there to show where the two differ (the
    // normalisation), not as an operation of this library's.
    for row in rows.iter().filter(|r| !r.operation.starts_with("q ⊗ p")) {
        if let Some(peer) = row.scipy {
            assert!(
                row.f64 <= peer,
                "{}: {} ε against SciPy's {} ε",
                row.operation,
                row.f64,
                peer
            );
        }
    }
    for row in rows {
        assert!(
            row.f64 <= row.bound && row.f32 <= row.bound,
            "{}: {} ε (f64), {} ε (f32) > {} ε",
            row.operation,
            row.f64,
            row.f32,
            row.bound
        );
    }
}

/// The committed worst cases (`tests/data/accuracy_worst_cases.txt`): the
/// inputs where a bound was found broken or nearly so, each checked
/// against the bound its row states.
#[test]
fn the_worst_cases_keep_their_bounds() {
    let text = include_str!("data/accuracy_worst_cases.txt");
    let mut checked = 0;
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let fields: Vec<&str> = line.split_whitespace().collect();
        let x: Vec<f64> = fields[1..].iter().map(|v| v.parse().unwrap()).collect();
        match fields[0] {
            "exp" => {
                let u = [x[0], x[1], x[2]];
                let norm = u.iter().map(|v| v * v).sum::<f64>().sqrt();
                let got = Rotation::<S>::exp(Column::from_array(u)).to_rows();
                let error = max_diff_mat(&got, &reference::exp_map(u)) / f64::EPSILON;
                let pi = std::f64::consts::PI;
                let bound = if norm <= pi {
                    4.0
                } else {
                    4.0 * (1.0 + norm / pi)
                };
                assert!(error <= bound, "exp {u:?}: {error} ε > {bound} ε");
                println!("exp {u:?}: {error:.2} ε (bound {bound:.1})");
            }
            "to_transform" => {
                let q = [x[0], x[1], x[2], x[3]];
                let got = EulerParameters::<S, R>::from_wxyz_unchecked(q).to_transform();
                let error = max_diff_mat(
                    &got.to_rows(),
                    &reference::quaternion_to_matrix(unit(dd(q))),
                ) / f64::EPSILON;
                assert!(error <= 2.5, "E({q:?}): {error} ε");
                println!("to_transform {q:?}: {error:.2} ε");
            }
            other => panic!("unknown case {other}"),
        }
        checked += 1;
    }
    assert!(checked >= 2);
    let _ = Transform::<S, R>::identity();
}

/// E(q) and rotation by q for parameters of any norm whose square is a
/// normal number: [`parameters`] scaled by m·10^k, m in [0.5, 2], |k| up
/// to 150 (`f64`) or 18 (`f32`), against E(q/‖q‖) in double-double, within
/// the bounds of unit parameters (2.5 ε and 3 ε ‖x̄‖).
fn measure_any_norm<T: Real>(cases: usize) -> (f64, f64) {
    let mut rng = SplitMix64::new(0xA110_FA11);
    let (mut matrix, mut rotated) = (0.0f64, 0.0f64);
    for _ in 0..cases {
        let k = (rng.uniform(0.0, 1.0) * f64::from(2 * (T::MAX_DECADE / 2) + 1)) as i32
            - (T::MAX_DECADE / 2);
        let factor = rng.uniform(0.5, 2.0) * 10f64.powi(k);
        let q = parameters::<T>(&mut rng).map(|c| T::of(c.f64() * factor));
        let exact_e = reference::quaternion_to_matrix(unit(dd(q)));
        let e = EulerParameters::<S, R, T>::from_wxyz_unchecked(q).to_transform();
        matrix = matrix.max(max_diff_mat(&e.to_rows(), &exact_e) / eps::<T>());
        let x: [T; 3] = core::array::from_fn(|_| T::of(rng.uniform(-1.0, 1.0)));
        let got = EulerParameters::<S, R, T>::from_wxyz_unchecked(q)
            .rotate(Column::from_array(x))
            .to_array();
        let (exact_x, size) = exact_product(&exact_e, x);
        rotated = rotated.max(max_diff(&got, &exact_x) / (size * eps::<T>()));
    }
    (matrix, rotated)
}

#[test]
fn parameters_of_any_norm_keep_the_bounds() {
    let cases = if cfg!(debug_assertions) {
        20_000
    } else {
        200_000
    };
    for (name, (matrix, rotated)) in [
        ("f64", measure_any_norm::<f64>(cases)),
        ("f32", measure_any_norm::<f32>(cases)),
    ] {
        println!("any norm, {name}: E(q) {matrix:.2} ε, rotate {rotated:.2} ε ‖x̄‖");
        assert!(matrix <= 2.5, "{name}: E(q) {matrix} ε");
        assert!(rotated <= 3.0, "{name}: rotate {rotated} ε");
    }
}

/// ‖x̄‖ and x̄/‖x̄‖ over the whole range of T: columns m·2ᵉ, m in [−1, 1]
/// per element, e from below the subnormals (2⁻¹⁰⁷⁴ in `f64`) to the top
/// (a norm just under the largest finite number), against the exact norm
/// of the column as given. Returns the worst relative error of a normal
/// norm in ε, the worst absolute error of a subnormal one in units of the
/// smallest subnormal, and the worst element error of the unit column in ε.
fn measure_whole_range<T: Real>(cases: usize) -> (f64, f64, f64) {
    let mut rng = SplitMix64::new(0x0DD5_CA1E);
    // (p, the precision, and the exponents of the smallest subnormal and
    // of the largest power of two below the largest finite number.)
    let p = -(T::EPS.log2() as i32) + 1;
    let (tiny_exp, top_exp) = (T::TINY.log2() as i32, T::MAX_BINARY_EXP_FINITE);
    let min_normal = T::TINY * 2f64.powi(p - 1);
    let (mut normal, mut subnormal, mut unit) = (0.0f64, 0.0f64, 0.0f64);
    let mut seen = [0usize; 2];
    for _ in 0..cases {
        // The top of the range: |m| ≤ 1 per element, so ‖x̄‖ < √3·2ᵉ stays
        // finite for e ≤ top_exp − 1.
        let e =
            tiny_exp + 20 + (rng.uniform(0.0, 1.0) * f64::from(top_exp - 1 - tiny_exp - 20)) as i32;
        let column: [T; 3] = core::array::from_fn(|_| {
            let m = rng.uniform(-1.0, 1.0);
            T::of(m * 2f64.powi(e))
        });
        // Exact in double-double after scaling by 2⁻ᵉ (no element is lost:
        // each is an f64 times a power of two).
        // 2ᵏ in two factors, each finite for every k used here.
        let times_two_to = |x: f64, k: i32| x * 2f64.powi(k / 2) * 2f64.powi(k - k / 2);
        let scaled = column.map(|v| Dd::from(times_two_to(v.f64(), -e)));
        let exact = scaled.iter().map(|v| v.sqr()).sum::<Dd>().sqrt();
        if exact.to_f64() == 0.0 {
            continue;
        }
        let got = times_two_to(Column::<S, T>::from_array(column).norm().f64(), -e);
        let error = (Dd::from(got) - exact).abs().to_f64();
        let exact_norm = times_two_to(exact.to_f64(), e);
        if exact_norm >= min_normal {
            normal = normal.max(error / exact.to_f64() / T::EPS);
            seen[0] += 1;
        } else {
            subnormal = subnormal.max(times_two_to(error, e) / T::TINY);
            seen[1] += 1;
        }
        let u = Column::<S, T>::from_array(column)
            .try_normalize()
            .unwrap()
            .to_array();
        let exact_unit = scaled.map(|v| v / exact);
        unit = unit.max(max_diff(&u, &exact_unit) / T::EPS);
    }
    assert!(seen[0] > cases / 2 && seen[1] > 0, "{}: {seen:?}", T::NAME);
    (normal, subnormal, unit)
}

/// The norm's documented bounds hold from the smallest subnormal to the
/// largest finite number: 1.5 ε relative where ‖x̄‖ is normal, and within
/// twice the smallest subnormal where it is subnormal; `try_normalize`
/// within 2 ε everywhere.
#[test]
fn norm_and_normalize_over_the_whole_range() {
    let cases = if cfg!(debug_assertions) {
        20_000
    } else {
        200_000
    };
    for (name, (normal, subnormal, unit)) in [
        ("f64", measure_whole_range::<f64>(cases)),
        ("f32", measure_whole_range::<f32>(cases)),
    ] {
        println!(
            "whole range, {name}: ‖x̄‖ {normal:.2} ε (normal), {subnormal:.2} of the smallest subnormal (subnormal); x̄/‖x̄‖ {unit:.2} ε"
        );
        assert!(normal <= 1.5, "{name}: ‖x̄‖ {normal} ε");
        // Half a subnormal ulp from the last rounding, and 1.5 ε relative
        // before it, which below the normals is less than 1.5 of them.
        assert!(
            subnormal <= 2.0,
            "{name}: subnormal ‖x̄‖ off by {subnormal} of the smallest"
        );
        assert!(unit <= 2.0, "{name}: x̄/‖x̄‖ {unit} ε");
    }
}
