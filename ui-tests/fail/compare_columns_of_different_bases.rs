// x̄^s == x̄^r compares numbers in different bases: equal numbers are not equal vectors.
use hassenpflug::Column;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let x_r = Column::<R>::new(1.0, 2.0, 3.0);
    let _same = x_s == x_r;
}
