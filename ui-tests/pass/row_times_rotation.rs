// Row<A> * Rotation<A> = Row<A>: x̲_s · R̄ = [R̄ᵀ · x̄^s]ᵀ.
use hassenpflug::{Rotation, Row};

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let rot_s = Rotation::<S>::try_from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
        .expect("a quarter turn is a rotation matrix");
    let x_s = Row::<S>::new(1.0, 2.0, 3.0);
    let y_s: Row<S> = x_s * rot_s;
    assert_eq!(y_s, Row::new(2.0, -1.0, 3.0));
    assert_eq!(y_s.transpose(), rot_s.transpose() * x_s.transpose());
}
