// Rotation<A> * Rotation<A> = Rotation<A>: R̄ = R̄₂ · R̄₁, first R̄₁ then R̄₂ (2.16).
use hassenpflug::{Column, Rotation};

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let quarter_3 =
        Rotation::<S>::try_from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
            .expect("a quarter turn about ē_3 is a rotation matrix");
    let quarter_1 =
        Rotation::<S>::try_from_rows([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
            .expect("a quarter turn about ē_1 is a rotation matrix");
    let half: Rotation<S> = quarter_3 * quarter_3;
    assert_eq!(
        half.to_rows(),
        [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    );
    // Right to left: first about ē_1 (ē_2 -> ē_3), then about ē_3 (ē_3 stays).
    let both: Rotation<S> = quarter_3 * quarter_1;
    assert_eq!(both * Column::e2(), Column::<S>::e3());
    assert_eq!(both * Column::e2(), quarter_3 * (quarter_1 * Column::e2()));
    let undone: Rotation<S> = quarter_3.transpose() * quarter_3;
    assert_eq!(undone, Rotation::identity());
}
