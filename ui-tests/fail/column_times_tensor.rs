// x̄^s · X^s_r: the column's upper index cannot meet the tensor's upper index.
use hassenpflug::{Column, Tensor};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let y_sr = Tensor::<S, R>::zero();
    let _z = x_s * y_sr;
}
