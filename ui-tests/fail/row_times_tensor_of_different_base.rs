// x̲_s · X^r_q: the row's base s must meet the tensor's upper index r.
use hassenpflug::{Row, Tensor};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

fn main() {
    let x_s = Row::<S>::new(1.0, 2.0, 3.0);
    let y_rq = Tensor::<R, Q>::zero();
    let _z = x_s * y_rq;
}
