//! Forward kinematics of a three-link arm, in the notation: the pose of
//! each link in the one before it, chained to the pose of the tool in the
//! base, and the tool tip moved from the tool's frame to the base's. The
//! same chain multiplied out as plain 4×4 matrices checks the answer.
//!
//! `cargo run --example arm`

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
}
