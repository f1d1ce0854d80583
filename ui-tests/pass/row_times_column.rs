// Row<A> * Column<A> = scalar: x̲_s · ū^s = x1 u1 + x2 u2 + x3 u3 (1.5b).
use hassenpflug::{Column, Row};

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let x_s = Row::<S>::new(1.0, 2.0, 3.0);
    let u_s = Column::<S>::new(4.0, 5.0, 6.0);
    let scalar: f64 = x_s * u_s;
    assert_eq!(scalar, 32.0);
    assert_eq!(scalar, u_s.dot(x_s.transpose()));
}
