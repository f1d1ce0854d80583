// x̲_s · x̄^r: a scalar product needs the row and the column in the same base.
use hassenpflug::{Column, Row};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_s = Row::<S>::new(1.0, 2.0, 3.0);
    let u_r = Column::<R>::new(1.0, 2.0, 3.0);
    let _scalar = x_s * u_r;
}
