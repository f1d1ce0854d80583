//! The printed notation: `Display` in Unicode and the LaTeX rendering, for
//! every type, as exact strings.

use hassenpflug::kinematics::{
    AngularAcceleration, AngularVelocity, Derivative, Order0, Order3, TensorRate, Velocity,
};
use hassenpflug::{Column, EulerParameters, Notation, Rotation, Row, Tensor, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Ned = "ned";
}

const M: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];

#[test]
fn columns_and_rows() {
    let x = Column::<S>::new(1.0, -2.0, 0.5);
    assert_eq!(x.to_string(), "x\u{304}^s = [1, -2, 0.5]");
    assert_eq!(
        format!("{:.1}", x.named("u")),
        "u\u{304}^s = [1.0, -2.0, 0.5]"
    );
    assert_eq!(format!("{}", x.named("x_R")), "x\u{304}_R^s = [1, -2, 0.5]");
    // A stem of more than one letter: a joining bar (U+0305) over each, so
    // that the bar spans the whole name, and not over a subscript.
    assert_eq!(
        format!("{}", x.named("tip")),
        "t\u{305}i\u{305}p\u{305}^s = [1, -2, 0.5]"
    );
    assert_eq!(
        format!("{}", x.named("tip_2")),
        "t\u{305}i\u{305}p\u{305}_2^s = [1, -2, 0.5]"
    );
    assert_eq!(
        format!(
            "{}",
            hassenpflug::Point::<S>::new(1.0, -2.0, 0.5).named("tip")
        ),
        "t\u{305}i\u{305}p\u{305}^s = [1, -2, 0.5]"
    );
    assert_eq!(
        x.latex().to_string(),
        r"\overline{x}^{s} = \begin{bmatrix} 1 \\ -2 \\ 0.5 \end{bmatrix}"
    );
    let row: Row<S> = x.transpose();
    assert_eq!(row.to_string(), "x\u{332}_s = [1, -2, 0.5]");
    assert_eq!(
        row.named("tip").to_string(),
        "t\u{332}i\u{332}p\u{332}_s = [1, -2, 0.5]"
    );
    assert_eq!(
        row.latex().to_string(),
        r"\underline{x}_{s} = \begin{bmatrix} 1 & -2 & 0.5 \end{bmatrix}"
    );
}

#[test]
fn tensors_transformations_rotations() {
    let t = Tensor::<S, R>::from_rows(M);
    assert_eq!(t.to_string(), "X^s_r = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]");
    assert_eq!(
        t.latex().to_string(),
        r"\underline{\overline{X}}^{s}_{r} = \begin{bmatrix} 1 & 0 & 0 \\ 0 & 0 & -1 \\ 0 & 1 & 0 \end{bmatrix}"
    );
    let tilde = Column::<S>::new(1.0, 2.0, 3.0).tilde();
    assert_eq!(
        tilde.latex_named(r"\tilde{x}").to_string(),
        r"\underline{\overline{\tilde{x}}}^{s}_{s} = \begin{bmatrix} 0 & -3 & 2 \\ 3 & 0 & -1 \\ -2 & 1 & 0 \end{bmatrix}"
    );
    let e = Transform::<Ned, R>::try_from_rows(M).unwrap();
    assert_eq!(
        e.to_string(),
        "E^ned_r = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]"
    );
    assert!(e
        .latex()
        .to_string()
        .starts_with(r"\underline{\overline{E}}^{\mathrm{ned}}_{r} = \begin{bmatrix} 1 & 0 & 0"));
    let r = Rotation::<S>::try_from_rows(M).unwrap();
    assert_eq!(r.to_string(), "R^s_s = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]");
    assert!(r
        .latex()
        .to_string()
        .starts_with(r"\underline{\overline{R}}^{s}_{s} = "));
    assert_eq!(
        format!("{:5.2}", r.named("Q")),
        "Q^s_s = [[ 1.00,  0.00,  0.00], [ 0.00,  0.00, -1.00], [ 0.00,  1.00,  0.00]]"
    );
}

#[test]
fn kinematic_quantities() {
    let v = Velocity::<R, R>::new(1.0, 0.0, 0.0);
    assert_eq!(v.to_string(), "x\u{307}\u{304}^r = [1, 0, 0]");
    // The dot on the first letter, the bar over all of them.
    assert_eq!(
        v.named("tip").to_string(),
        "t\u{307}\u{305}i\u{305}p\u{305}^r = [1, 0, 0]"
    );
    assert_eq!(
        v.latex().to_string(),
        r"\dot{\overline{x}}^{r} = \begin{bmatrix} 1 \\ 0 \\ 0 \end{bmatrix}"
    );
    let turned = Transform::<S, R>::identity() * v;
    assert_eq!(
        turned.to_string(),
        "x\u{307}\u{304}^s (taken in r) = [1, 0, 0]"
    );
    assert_eq!(
        turned.latex().to_string(),
        r"\underline{\overline{E}}^{s}_{r} \dot{\overline{x}}^{r} = \begin{bmatrix} 1 \\ 0 \\ 0 \end{bmatrix}"
    );
    let a = Derivative::<S, S, hassenpflug::kinematics::Order2>::new(0.0, 1.0, 0.0);
    assert!(a
        .latex()
        .to_string()
        .starts_with(r"\ddot{\overline{x}}^{s} = "));
    let d = Derivative::<S, S, Order0>::new(0.0, 1.0, 0.0);
    assert!(d.latex().to_string().starts_with(r"\overline{x}^{s} = "));
    let jerk = Derivative::<S, S, Order3>::new(0.0, 1.0, 0.0);
    assert_eq!(jerk.to_string(), "x\u{304}^s_(3) = [0, 1, 0]");
    assert!(jerk
        .latex()
        .to_string()
        .starts_with(r"\overline{x}^{(3)}^{s}"));

    let w = AngularVelocity::<R, R, S>::new(0.0, 0.0, 2.0);
    assert_eq!(w.to_string(), "\u{3c9}\u{304}_rs^r = [0, 0, 2]");
    assert_eq!(
        w.latex().to_string(),
        r"\overline{\omega}_{rs}^{r} = \begin{bmatrix} 0 \\ 0 \\ 2 \end{bmatrix}"
    );
    let dw = AngularAcceleration::<S, R, S>::new(0.0, 0.0, 2.0);
    assert_eq!(dw.to_string(), "\u{3c9}\u{307}\u{304}_rs^s = [0, 0, 2]");
    assert!(dw
        .latex()
        .to_string()
        .starts_with(r"\dot{\overline{\omega}}_{rs}^{s} = "));

    let rate = TensorRate::<S, R, hassenpflug::kinematics::Order1>::from_rows(M);
    assert_eq!(
        rate.named("Ė").to_string(),
        "Ė^s_r = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]"
    );
    assert!(rate
        .latex_named(r"\dot{E}")
        .to_string()
        .starts_with(r"\underline{\overline{\dot{E}}}^{s}_{r} = \begin{bmatrix} 1 & 0 & 0"));
}

#[test]
fn euler_parameters() {
    let q = EulerParameters::<S, R>::try_from_wxyz([0.5, 0.5, 0.5, 0.5]).unwrap();
    assert_eq!(q.to_string(), "q_sr = [0.5, 0.5, 0.5, 0.5]");
    assert_eq!(
        q.latex().to_string(),
        r"q_{sr} = \begin{bmatrix} 0.5 \\ 0.5 \\ 0.5 \\ 0.5 \end{bmatrix}"
    );
}

/// `Debug` names each base by its `Frame::NAME` (its symbol, here "s"
/// and "r"), an order by its name, and leaves the scalar out.
#[test]
fn debug_names_the_bases() {
    assert_eq!(
        format!("{:?}", Column::<S>::new(1.0, 2.0, 3.0)),
        "Column<s>([1.0, 2.0, 3.0])"
    );
    assert_eq!(
        format!("{:?}", Column::<S, f32>::new(1.0, 2.0, 3.0)),
        "Column<s>([1.0, 2.0, 3.0])"
    );
    assert!(format!("{:?}", Transform::<S, R>::identity()).starts_with("Transform<s, r>(["));
    assert!(
        format!("{:?}", EulerParameters::<S, R>::identity()).starts_with("EulerParameters<s, r>([")
    );
    let velocity = hassenpflug::kinematics::Velocity::<S, S>::of_components(Column::zero());
    assert_eq!(
        format!(
            "{:?}",
            velocity.retag::<S, R, hassenpflug::kinematics::Order2>()
        ),
        "Derivative<s, r, Order2>([0.0, 0.0, 0.0])"
    );
    let batch = hassenpflug::batch::Columns::<Ned, 2>::from_columns(&[Column::e1(); 2]);
    assert!(
        format!("{batch:?}").starts_with("Columns<ned, 2>("),
        "{batch:?}"
    );
}
