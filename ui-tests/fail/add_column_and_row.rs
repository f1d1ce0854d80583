// x̄^s + x̲_s: a column and a row do not add, even in the same base.
use hassenpflug::{Column, Row};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let u_s = Row::<S>::new(1.0, 2.0, 3.0);
    let _sum = x_s + u_s;
}
