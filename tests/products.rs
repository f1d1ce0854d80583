//! Every row of the product table (`src/product/mod.rs`) exercised: the
//! result's type is the one the row names (each `let` is annotated), and
//! its elements are those of the same product computed element by element
//! here, by rows, in the notation's index order. The table itself is read
//! from the source, so a row without a test, or a test without a row,
//! fails.

use std::collections::BTreeSet;

use hassenpflug::kinematics::{
    Acceleration, AngularAcceleration, AngularVelocity, Derivative, Order0, Order1, Order2,
    TensorRate, TimeStep, Velocity,
};
use hassenpflug::{
    Column, EulerParameters, Point, Pose, RigidMotion, Rotation, Row, Tensor, Transform,
};

hassenpflug::frame! { A = "a"; B = "b"; C = "c"; P = "p"; Q = "q"; }

type M = [[f64; 3]; 3];

/// (X · Y)_ij = Σ_k X_ik Y_kj, summed k = 1, 2, 3.
fn mat_mat(x: M, y: M) -> M {
    core::array::from_fn(|i| {
        core::array::from_fn(|j| x[i][0] * y[0][j] + x[i][1] * y[1][j] + x[i][2] * y[2][j])
    })
}

/// (X · x̄)_i = Σ_k X_ik x_k.
fn mat_vec(x: M, v: [f64; 3]) -> [f64; 3] {
    core::array::from_fn(|i| x[i][0] * v[0] + x[i][1] * v[1] + x[i][2] * v[2])
}

/// (x̲ · X)_j = Σ_k x_k X_kj.
fn vec_mat(v: [f64; 3], x: M) -> [f64; 3] {
    core::array::from_fn(|j| v[0] * x[0][j] + v[1] * x[1][j] + v[2] * x[2][j])
}

fn scaled(v: [f64; 3], k: f64) -> [f64; 3] {
    v.map(|x| x * k)
}

fn scaled_m(m: M, k: f64) -> M {
    m.map(|r| r.map(|x| x * k))
}

const X: [f64; 3] = [0.3, -1.25, 2.5];
const Y: [f64; 3] = [-0.7, 0.125, 1.5];
const K: f64 = 0.37;
const TENSOR: M = [[1.5, -0.25, 3.0], [0.5, 2.0, -1.0], [-2.5, 0.75, 0.2]];
const TENSOR2: M = [[0.1, 0.9, -0.4], [1.1, -0.6, 0.3], [0.7, 0.2, -1.3]];

fn e<S, R>(k: u32) -> Transform<S, R> {
    let q =
        EulerParameters::<S, R>::try_normalize_wxyz([0.9, 0.1 * f64::from(k), -0.3, 0.2]).unwrap();
    q.to_transform()
}

/// Each exercised row of the table, by its left and right columns, with
/// the check that it computes what it says.
fn rows() -> Vec<(&'static str, &'static str, fn())> {
    vec![
        ("Row<A>", "Column<A>", || {
            let r: f64 = Row::<A>::from_array(X) * Column::<A>::from_array(Y);
            assert_eq!(r, X[0] * Y[0] + X[1] * Y[1] + X[2] * Y[2]);
        }),
        ("Column<A>", "Row<B>", || {
            let r: Tensor<A, B> = Column::<A>::from_array(X) * Row::<B>::from_array(Y);
            let want: M = core::array::from_fn(|i| core::array::from_fn(|j| X[i] * Y[j]));
            assert_eq!(r.to_rows(), want);
        }),
        ("Tensor<A, B>", "Column<B>", || {
            let r: Column<A> = Tensor::<A, B>::from_rows(TENSOR) * Column::<B>::from_array(X);
            assert_eq!(r.to_array(), mat_vec(TENSOR, X));
        }),
        ("Row<A>", "Tensor<A, B>", || {
            let r: Row<B> = Row::<A>::from_array(X) * Tensor::<A, B>::from_rows(TENSOR);
            assert_eq!(r.to_array(), vec_mat(X, TENSOR));
        }),
        ("Tensor<A, B>", "Tensor<B, C>", || {
            let r: Tensor<A, C> =
                Tensor::<A, B>::from_rows(TENSOR) * Tensor::<B, C>::from_rows(TENSOR2);
            assert_eq!(r.to_rows(), mat_mat(TENSOR, TENSOR2));
        }),
        ("Transform<A, B>", "Column<B>", || {
            let t = e::<A, B>(1);
            let r: Column<A> = t * Column::<B>::from_array(X);
            assert_eq!(r.to_array(), mat_vec(t.to_rows(), X));
        }),
        ("Row<A>", "Transform<A, B>", || {
            let t = e::<A, B>(1);
            let r: Row<B> = Row::<A>::from_array(X) * t;
            assert_eq!(r.to_array(), vec_mat(X, t.to_rows()));
        }),
        ("Transform<A, B>", "Transform<B, C>", || {
            let (t, u) = (e::<A, B>(1), e::<B, C>(2));
            let r: Transform<A, C> = t * u;
            assert_eq!(r.to_rows(), mat_mat(t.to_rows(), u.to_rows()));
        }),
        ("Transform<A, B>", "Tensor<B, C>", || {
            let t = e::<A, B>(1);
            let r: Tensor<A, C> = t * Tensor::<B, C>::from_rows(TENSOR);
            assert_eq!(r.to_rows(), mat_mat(t.to_rows(), TENSOR));
        }),
        ("Tensor<A, B>", "Transform<B, C>", || {
            let t = e::<B, C>(1);
            let r: Tensor<A, C> = Tensor::<A, B>::from_rows(TENSOR) * t;
            assert_eq!(r.to_rows(), mat_mat(TENSOR, t.to_rows()));
        }),
        ("Rotation<A>", "Column<A>", || {
            let rot = e::<A, B>(1).to_rotation();
            let r: Column<A> = rot * Column::<A>::from_array(X);
            assert_eq!(r.to_array(), mat_vec(rot.to_rows(), X));
        }),
        ("Rotation<A>", "Rotation<A>", || {
            let (r2, r1) = (e::<A, B>(1).to_rotation(), e::<A, B>(2).to_rotation());
            let r: Rotation<A> = r2 * r1;
            assert_eq!(r.to_rows(), mat_mat(r2.to_rows(), r1.to_rows()));
        }),
        ("Row<A>", "Rotation<A>", || {
            let rot = e::<A, B>(1).to_rotation();
            let r: Row<A> = Row::<A>::from_array(X) * rot;
            assert_eq!(r.to_array(), vec_mat(X, rot.to_rows()));
        }),
        ("Rotation<A>", "Tensor<A, B>", || {
            let rot = e::<A, B>(1).to_rotation();
            let r: Tensor<A, B> = rot * Tensor::<A, B>::from_rows(TENSOR);
            assert_eq!(r.to_rows(), mat_mat(rot.to_rows(), TENSOR));
        }),
        ("Tensor<A, B>", "Rotation<B>", || {
            let rot = e::<B, C>(1).to_rotation();
            let r: Tensor<A, B> = Tensor::<A, B>::from_rows(TENSOR) * rot;
            assert_eq!(r.to_rows(), mat_mat(TENSOR, rot.to_rows()));
        }),
        ("EulerParameters<A, B>", "EulerParameters<B, C>", || {
            let q = EulerParameters::<A, B>::try_normalize_wxyz([0.9, 0.1, -0.3, 0.2]).unwrap();
            let p = EulerParameters::<B, C>::try_normalize_wxyz([0.2, -0.5, 0.4, 0.7]).unwrap();
            let r: EulerParameters<A, C> = q * p;
            // E(q ⊗ p) = E(q) · E(p), element by element.
            let want = mat_mat(q.to_transform().to_rows(), p.to_transform().to_rows());
            let got = r.to_transform().to_rows();
            for i in 0..3 {
                for j in 0..3 {
                    assert!((got[i][j] - want[i][j]).abs() <= 8.0 * f64::EPSILON);
                }
            }
        }),
        ("Point<A>", "- Point<A>", || {
            let r: Column<A> = Point::<A>::from_array(X) - Point::<A>::from_array(Y);
            assert_eq!(r.to_array(), core::array::from_fn(|i| X[i] - Y[i]));
        }),
        ("Point<A>", "± Column<A>", || {
            let (p, x) = (Point::<A>::from_array(X), Column::<A>::from_array(Y));
            let (plus, minus, left): (Point<A>, Point<A>, Point<A>) = (p + x, p - x, x + p);
            let sum: [f64; 3] = core::array::from_fn(|i| X[i] + Y[i]);
            assert_eq!(plus.to_array(), sum);
            assert_eq!(left.to_array(), sum);
            assert_eq!(minus.to_array(), core::array::from_fn(|i| X[i] - Y[i]));
        }),
        ("Pose<S, R>", "Point<R>", || {
            let e = e::<A, B>(1);
            let pose = Pose::new(e, Point::<A>::from_array(Y));
            let r: Point<A> = pose * Point::<B>::from_array(X);
            let m = mat_vec(e.to_rows(), X);
            assert_eq!(r.to_array(), core::array::from_fn(|i| m[i] + Y[i]));
        }),
        ("Pose<S, R>", "Column<R>", || {
            let e = e::<A, B>(1);
            let pose = Pose::new(e, Point::<A>::from_array(Y));
            let r: Column<A> = pose * Column::<B>::from_array(X);
            assert_eq!(r.to_array(), mat_vec(e.to_rows(), X));
        }),
        ("Pose<S, R>", "Pose<R, Q>", || {
            let (e1, e2) = (e::<A, B>(1), e::<B, C>(2));
            let (p1, p2) = (
                Pose::new(e1, Point::from_array(X)),
                Pose::new(e2, Point::from_array(Y)),
            );
            let r: Pose<A, C> = p1 * p2;
            assert_eq!(r.transform().to_rows(), mat_mat(e1.to_rows(), e2.to_rows()));
            let m = mat_vec(e1.to_rows(), Y);
            assert_eq!(r.origin().to_array(), core::array::from_fn(|i| m[i] + X[i]));
        }),
        ("RigidMotion<S>", "Point<S>", || {
            let r = e::<A, B>(1).to_rotation();
            let d = RigidMotion::new(r, Column::<A>::from_array(Y));
            let p: Point<A> = d * Point::<A>::from_array(X);
            let m = mat_vec(r.to_rows(), X);
            assert_eq!(p.to_array(), core::array::from_fn(|i| m[i] + Y[i]));
        }),
        ("RigidMotion<S>", "Column<S>", || {
            let r = e::<A, B>(1).to_rotation();
            let d = RigidMotion::new(r, Column::<A>::from_array(Y));
            let x: Column<A> = d * Column::<A>::from_array(X);
            assert_eq!(x.to_array(), mat_vec(r.to_rows(), X));
        }),
        ("RigidMotion<S>", "RigidMotion<S>", || {
            let (r2, r1) = (e::<A, B>(1).to_rotation(), e::<A, B>(2).to_rotation());
            let (d2, d1) = (
                RigidMotion::new(r2, Column::<A>::from_array(X)),
                RigidMotion::new(r1, Column::<A>::from_array(Y)),
            );
            let d: RigidMotion<A> = d2 * d1;
            assert_eq!(d.rotation().to_rows(), mat_mat(r2.to_rows(), r1.to_rows()));
            let m = mat_vec(r2.to_rows(), Y);
            assert_eq!(
                d.translation().to_array(),
                core::array::from_fn(|i| m[i] + X[i])
            );
        }),
        ("Column<A>", "T", || {
            let r: Column<A> = Column::<A>::from_array(X) * K;
            assert_eq!(r.to_array(), scaled(X, K));
            assert_eq!((K * Column::<A>::from_array(X)).to_array(), scaled(X, K));
        }),
        ("Row<A>", "T", || {
            let r: Row<A> = Row::<A>::from_array(X) * K;
            assert_eq!(r.to_array(), scaled(X, K));
        }),
        ("Tensor<A, B>", "T", || {
            let r: Tensor<A, B> = Tensor::<A, B>::from_rows(TENSOR) * K;
            assert_eq!(r.to_rows(), scaled_m(TENSOR, K));
        }),
        ("Derivative<A, W, N>", "T", || {
            let r: Velocity<A, B> = Velocity::<A, B>::from_array(X) * K;
            assert_eq!(r.to_array(), scaled(X, K));
        }),
        ("Derivative<A, W, N>", "TimeStep", || {
            let r: Derivative<A, B, Order1> = Acceleration::<A, B>::from_array(X) * TimeStep(K);
            assert_eq!(r.to_array(), scaled(X, K));
        }),
        ("Derivative<A, W, N>", "/ TimeStep", || {
            let r: Derivative<A, B, Order2> = Velocity::<A, B>::from_array(X) / TimeStep(K);
            assert_eq!(r.to_array(), X.map(|x| x / K));
        }),
        ("Column<A>", "/ TimeStep", || {
            let r: Derivative<A, A, Order1> = Column::<A>::from_array(X) / TimeStep(K);
            assert_eq!(r.to_array(), X.map(|x| x / K));
        }),
        ("Column<A>", "+ Derivative<A, A, Order0>", || {
            let (x, d) = (
                Column::<A>::from_array(X),
                Derivative::<A, A, Order0>::from_array(Y),
            );
            let r: Column<A> = x + d;
            let l: Column<A> = d + x;
            let want: [f64; 3] = core::array::from_fn(|i| X[i] + Y[i]);
            assert_eq!((r.to_array(), l.to_array()), (want, want));
        }),
        ("Transform<A, B>", "Derivative<B, W, N>", || {
            let t = e::<A, B>(1);
            let r: Velocity<A, C> = t * Velocity::<B, C>::from_array(X);
            assert_eq!(r.to_array(), mat_vec(t.to_rows(), X));
        }),
        ("Rotation<A>", "Derivative<A, W, N>", || {
            let rot = e::<A, B>(1).to_rotation();
            let r: Velocity<A, C> = rot * Velocity::<A, C>::from_array(X);
            assert_eq!(r.to_array(), mat_vec(rot.to_rows(), X));
        }),
        ("TensorRate<A, B, N>", "T", || {
            let r: TensorRate<A, B, Order1> = TensorRate::<A, B, Order1>::from_rows(TENSOR) * K;
            assert_eq!(r.to_rows(), scaled_m(TENSOR, K));
        }),
        ("Transform<A, B>", "TensorRate<B, C, N>", || {
            let t = e::<A, B>(1);
            let r: TensorRate<A, C, Order1> = t * TensorRate::<B, C, Order1>::from_rows(TENSOR);
            assert_eq!(r.to_rows(), mat_mat(t.to_rows(), TENSOR));
        }),
        ("TensorRate<A, B, N>", "Transform<B, C>", || {
            let t = e::<B, C>(1);
            let r: TensorRate<A, C, Order1> = TensorRate::<A, B, Order1>::from_rows(TENSOR) * t;
            assert_eq!(r.to_rows(), mat_mat(TENSOR, t.to_rows()));
        }),
        ("TensorRate<A, B, N>", "TimeStep", || {
            let r: TensorRate<A, B, Order0> =
                TensorRate::<A, B, Order1>::from_rows(TENSOR) * TimeStep(K);
            assert_eq!(r.to_rows(), scaled_m(TENSOR, K));
        }),
        ("Transform<A, B>", "AngularVelocity<B, R, S>", || {
            let t = e::<A, B>(1);
            let r: AngularVelocity<A, P, Q> = t * AngularVelocity::<B, P, Q>::from_array(X);
            assert_eq!(r.to_array(), mat_vec(t.to_rows(), X));
        }),
        ("AngularVelocity<E, R, S>", "T, / T", || {
            let w = AngularVelocity::<A, P, Q>::from_array(X);
            let (r, s): (AngularVelocity<A, P, Q>, AngularVelocity<A, P, Q>) = (w * K, w / K);
            assert_eq!(
                (r.to_array(), s.to_array()),
                (scaled(X, K), X.map(|x| x / K))
            );
        }),
        ("AngularVelocity<E, R, S>", "TimeStep", || {
            let r: Column<A> = AngularVelocity::<A, P, Q>::from_array(X) * TimeStep(K);
            assert_eq!(r.to_array(), scaled(X, K));
        }),
        ("Transform<A, B>", "AngularAcceleration<B, R, S>", || {
            let t = e::<A, B>(1);
            let r: AngularAcceleration<A, P, Q> = t * AngularAcceleration::<B, P, Q>::from_array(X);
            assert_eq!(r.to_array(), mat_vec(t.to_rows(), X));
        }),
        ("AngularAcceleration<E, R, S>", "T, / T", || {
            let w = AngularAcceleration::<A, P, Q>::from_array(X);
            let (r, s): (AngularAcceleration<A, P, Q>, AngularAcceleration<A, P, Q>) =
                (w * K, w / K);
            assert_eq!(
                (r.to_array(), s.to_array()),
                (scaled(X, K), X.map(|x| x / K))
            );
        }),
        ("AngularAcceleration<E, R, S>", "TimeStep", || {
            let r: AngularVelocity<A, P, Q> =
                AngularAcceleration::<A, P, Q>::from_array(X) * TimeStep(K);
            assert_eq!(r.to_array(), scaled(X, K));
        }),
        ("Transform<A, B>", "Twist<B, R, S>", || {
            use hassenpflug::kinematics::Twist;
            let t = e::<A, B>(1);
            let x = Twist::<B, P, Q>::new(AngularVelocity::from_array(X), Velocity::from_array(Y));
            let r: Twist<A, P, Q> = t * x;
            let [w, v] = [mat_vec(t.to_rows(), X), mat_vec(t.to_rows(), Y)];
            assert_eq!(r.to_array(), [w[0], w[1], w[2], v[0], v[1], v[2]]);
        }),
        ("Transform<A, B>", "SpatialAcceleration<B, R, S>", || {
            use hassenpflug::kinematics::SpatialAcceleration;
            let t = e::<A, B>(2);
            let x = SpatialAcceleration::<B, P, Q>::new(
                AngularAcceleration::from_array(X),
                Acceleration::from_array(Y),
            );
            let r: SpatialAcceleration<A, P, Q> = t * x;
            let [w, v] = [mat_vec(t.to_rows(), X), mat_vec(t.to_rows(), Y)];
            assert_eq!(r.to_array(), [w[0], w[1], w[2], v[0], v[1], v[2]]);
        }),
    ]
}

/// The (left, right) cells of every row of the table in the source.
fn table() -> BTreeSet<(String, String)> {
    let source = include_str!("../src/product/mod.rs");
    source
        .lines()
        .filter_map(|line| line.strip_prefix("//! | `"))
        .map(|row| {
            let cells: Vec<&str> = row.split(" | ").collect();
            let cell = |s: &str| s.trim().trim_matches('`').replace("`, `", ", ");
            (cell(cells[0]), cell(cells[1]))
        })
        .collect()
}

#[test]
fn every_row_of_the_product_table_computes_what_it_says() {
    let rows = rows();
    for (_, _, check) in &rows {
        check();
    }
    let tested: BTreeSet<(String, String)> = rows
        .iter()
        .map(|(l, r, _)| ((*l).to_owned(), (*r).to_owned()))
        .collect();
    assert_eq!(tested.len(), rows.len(), "a row is tested twice");
    let table = table();
    let untested: Vec<_> = table.difference(&tested).collect();
    let unlisted: Vec<_> = tested.difference(&table).collect();
    assert!(
        untested.is_empty(),
        "rows of the table without a test: {untested:?}"
    );
    assert!(
        unlisted.is_empty(),
        "tests without a row in the table: {unlisted:?}"
    );
}
