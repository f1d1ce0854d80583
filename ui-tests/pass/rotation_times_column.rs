// Rotation<A> * Column<A> = Column<A>: R̄ · x̄^s = x̄_R^s, the vector moved within s (1.19).
use hassenpflug::{Column, Rotation};

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let rot_s = Rotation::<S>::try_from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
        .expect("a quarter turn is a rotation matrix");
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let moved: Column<S> = rot_s * x_s;
    assert_eq!(moved, Column::new(-2.0, 1.0, 3.0));
    assert_eq!(rot_s * Column::e1(), Column::<S>::e2());
}
