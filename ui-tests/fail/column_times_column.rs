// x̄^s · ū^s: two upper indices do not contract (write x̲_s · ū^s, or x̄^s.dot(ū^s)).
use hassenpflug::Column;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let u_s = Column::<S>::new(1.0, 2.0, 3.0);
    let _product = x_s * u_s;
}
