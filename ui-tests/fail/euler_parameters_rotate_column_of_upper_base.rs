// q_sr turns components from r into s (E^s_r · x̄^r): a column in s is the wrong input.
use hassenpflug::{Column, EulerParameters};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let q_sr = EulerParameters::<S, R>::identity();
    let x_s = Column::<S>::new(1.0, 0.0, 0.0);
    let _y = q_sr.rotate(x_s);
}
