// X^s_r · x̄^s: the lower index r of X^s_r must meet a column in base r.
use hassenpflug::{Column, Tensor};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_sr = Tensor::<S, R>::zero();
    let u_s = Column::<S>::new(1.0, 2.0, 3.0);
    let _y = x_sr * u_s;
}
