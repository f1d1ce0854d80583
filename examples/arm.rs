//! Forward kinematics of a three-link arm, in the notation: the pose of
//! each link in the one before it, chained to the pose of the tool in the
//! base, and the tool tip moved from the tool's frame to the base's. The
//! same chain multiplied out as plain 4×4 matrices checks the answer.
//!
//! Then the arm moving: each joint's twist from its rate, carried down
//! the chain to the tool (`Twist::chain`), the tool tip's velocity, and
//! the geometric Jacobian J with ξ = J q̇, checked against central finite
//! differences of the forward kinematics.
//!
//! `cargo run --example arm`

use hassenpflug::kinematics::{Jacobian, Joint, JointRate, Twist};
use hassenpflug::{Column, Notation, Point, Pose, Rotation, Transform};

hassenpflug::frame! {
    /// The base, fixed to the ground: ē_3 up.
    pub Base = "b";
    /// The first link, turning about the base's ē_3 (the waist).
    pub Link1 = "1";
    /// The second link, turning about link 1's ē_2 (the shoulder).
    pub Link2 = "2";
    /// The tool, turning about link 2's ē_2 (the elbow).
    pub Tool = "t";
}

/// The homogeneous matrix of a rotation about ē_axis by `angle` followed
/// by an offset, built by hand from sines and cosines: the independent
/// check.
fn homogeneous(axis: usize, angle: f64, offset: [f64; 3]) -> [[f64; 4]; 4] {
    let (s, c) = angle.sin_cos();
    let mut m = [[0.0; 4]; 4];
    let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
    m[axis][axis] = 1.0;
    m[i][i] = c;
    m[j][j] = c;
    m[i][j] = -s;
    m[j][i] = s;
    for k in 0..3 {
        m[k][3] = offset[k];
    }
    m[3][3] = 1.0;
    m
}

fn product(a: [[f64; 4]; 4], b: [[f64; 4]; 4]) -> [[f64; 4]; 4] {
    core::array::from_fn(|i| core::array::from_fn(|j| (0..4).map(|k| a[i][k] * b[k][j]).sum()))
}

fn main() {
    // Joint angles (rad) and link lengths (m).
    let (waist, shoulder, elbow) = (0.6, -0.4, 1.1);
    let (height, upper, fore) = (0.30, 0.45, 0.40);

    // The pose of each link in the one before: where its joint is, and how
    // the joint has turned it.
    let x_b1 = Pose::<Base, Link1>::new(
        Transform::from_rotation(Rotation::about_e3(waist)),
        Point::new(0.0, 0.0, height),
    );
    let x_12 = Pose::<Link1, Link2>::new(
        Transform::from_rotation(Rotation::about_e2(shoulder)),
        Point::new(0.0, 0.0, 0.0),
    );
    let x_2t = Pose::<Link2, Tool>::new(
        Transform::from_rotation(Rotation::about_e2(elbow)),
        Point::new(upper, 0.0, 0.0),
    );
    // X^b_t = X^b_1 · X^1_2 · X^2_t: the indices chain; any other order
    // does not compile.
    let x_bt: Pose<Base, Tool> = x_b1 * x_12 * x_2t;
    let tip_t = Point::<Tool>::new(fore, 0.0, 0.0);
    let tip_b: Point<Base> = x_bt * tip_t;
    // The tool's pointing direction, a vector: it turns, it does not move.
    let pointing: Column<Base> = x_bt * Column::<Tool>::e1();

    let h = product(
        product(
            homogeneous(2, waist, [0.0, 0.0, height]),
            homogeneous(1, shoulder, [0.0; 3]),
        ),
        homogeneous(1, elbow, [upper, 0.0, 0.0]),
    );
    let by_matrices: [f64; 3] = core::array::from_fn(|i| h[i][0] * fore + h[i][3]);
    let error = (tip_b - Point::new(by_matrices[0], by_matrices[1], by_matrices[2])).norm();

    println!("Forward kinematics of a three-link arm");
    println!("  joints: waist {waist} rad, shoulder {shoulder} rad, elbow {elbow} rad");
    println!("  {x_bt:.4}");
    println!("  tool tip   {tip_b:.6} m");
    println!("  pointing   {:.6}", pointing.named("e_t1"));
    println!("  the same chain as plain 4×4 matrices: {by_matrices:.6?}");
    println!("  difference {error:.1e} m");
    // Back again: the tip in the tool's own frame.
    let back = x_bt.inverse() * tip_b;
    println!(
        "  tip back in the tool's frame {back:.6}, error {:.1e} m",
        (back - tip_t).norm()
    );
    assert!(error <= 4.0 * f64::EPSILON, "{error:e}");
    assert!((back - tip_t).norm() <= 4.0 * f64::EPSILON);
    moving();
}

/// The three joints, as the poses above: the waist about the base's ē₃,
/// 0.30 m up; the shoulder about link 1's ē₂; the elbow about link 2's
/// ē₂, at the end of the 0.45 m upper arm.
fn joints() -> (Joint<Base, Link1>, Joint<Link1, Link2>, Joint<Link2, Tool>) {
    (
        Joint::try_revolute(
            Pose::from_translation(Point::new(0.0, 0.0, 0.30)),
            Column::e3(),
        )
        .unwrap(),
        Joint::try_revolute(Pose::identity(), Column::e2()).unwrap(),
        Joint::try_revolute(
            Pose::from_translation(Point::new(0.45, 0.0, 0.0)),
            Column::e2(),
        )
        .unwrap(),
    )
}

/// The tool's pose in the base at the joint angles `q`, and its twist
/// relative to the base, in the tool, at the joint rates `rates`.
fn tool(q: [f64; 3], rates: [f64; 3]) -> (Pose<Base, Tool>, Twist<Tool, Tool, Base>) {
    let (waist, shoulder, elbow) = joints();
    let (x_b1, x_12, x_2t) = (waist.pose(q[0]), shoulder.pose(q[1]), elbow.pose(q[2]));
    // Link by link: the twist of 1 rel. b, of 2 rel. b, of t rel. b, each
    // in its own link; a joint's rate is typed by its two frames.
    let v1: Twist<Link1, Link1, Base> = waist.twist(JointRate::new(rates[0]));
    let v2: Twist<Link2, Link2, Base> = v1.chain(x_12, shoulder.twist(JointRate::new(rates[1])));
    let vt: Twist<Tool, Tool, Base> = v2.chain(x_2t, elbow.twist(JointRate::new(rates[2])));
    (x_b1 * x_12 * x_2t, vt)
}

fn moving() {
    let q = [0.6, -0.4, 1.1];
    let rates = [0.5, -0.8, 1.2];
    let tip = Point::<Tool>::new(0.40, 0.0, 0.0);
    let (x_bt, vt) = tool(q, rates);
    let e_bt = x_bt.transform();
    // The tip's velocity taken in the base, and the tool's twist in the base.
    let v_tip = e_bt * vt.velocity_of_fixed(tip);
    let in_base: Twist<Base, Tool, Base> = e_bt * vt;

    // The geometric Jacobian: the tool's twist (in the base, at the tool's
    // origin) per unit rate of each joint.
    let unit = |k: usize| core::array::from_fn(|i| f64::from(u8::from(i == k)));
    let jacobian = Jacobian::<Base, Tool, Base, 3>::from_columns(core::array::from_fn(|k| {
        e_bt * tool(q, unit(k)).1
    }));
    let by_jacobian = jacobian.twist(rates);

    // Central differences of the forward kinematics along q(t) = q + q̇ t.
    let h = 1e-5;
    let at = |t: f64| {
        let (x, _) = tool(core::array::from_fn(|i| q[i] + rates[i] * t), [0.0; 3]);
        (x * tip).to_array()
    };
    let (m, p) = (at(-h), at(h));
    let fd: [f64; 3] = core::array::from_fn(|i| (p[i] - m[i]) / (2.0 * h));
    let apart = (0..3).fold(0.0f64, |d, i| d.max((v_tip.to_array()[i] - fd[i]).abs()));
    let j_apart = (0..6).fold(0.0f64, |d, i| {
        d.max((by_jacobian.to_array()[i] - in_base.to_array()[i]).abs())
    });

    println!("\nThe arm moving: joint rates {rates:?} rad/s");
    println!(
        "  the tool's twist in the base, [ω̄, v̄ of its origin]: {:.6?}",
        in_base.to_array()
    );
    println!("  tip velocity {:.6}", v_tip.named("r"));
    println!("  central differences of the forward kinematics (h = 1e-5 s): {fd:.6?}");
    println!("  difference {apart:.1e} m/s (truncation h² |r⃛|/6 and rounding ε/h, about 1e-10)");
    println!("  geometric Jacobian J (rows ω₁ ω₂ ω₃ v₁ v₂ v₃, one column per joint):");
    for row in jacobian.to_rows() {
        println!("    {row:9.5?}");
    }
    println!("  J q̇ against the chain's twist: {j_apart:.1e}");
    assert!(apart <= 1e-9, "{apart:e}");
    assert!(j_apart <= 16.0 * f64::EPSILON, "{j_apart:e}");
}
