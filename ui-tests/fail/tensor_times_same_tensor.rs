// X^s_r · X^s_r: the inner indices r and s do not cancel (only X^s_r · Y^r_q does).
use hassenpflug::Tensor;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_sr = Tensor::<S, R>::zero();
    let _y = x_sr * x_sr;
}
