// x̄^s × ū^r: the vector product needs both columns in the same base.
use hassenpflug::Column;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let u_r = Column::<R>::new(1.0, 2.0, 3.0);
    let _cross = x_s.cross(u_r);
}
