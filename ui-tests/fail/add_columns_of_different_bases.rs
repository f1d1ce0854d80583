// x̄^s + x̄^r is meaningless: only columns expressed in the same base add.
use hassenpflug::Column;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let x_r = Column::<R>::new(1.0, 2.0, 3.0);
    let _sum = x_s + x_r;
}
