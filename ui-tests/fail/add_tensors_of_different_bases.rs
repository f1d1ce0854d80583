// X^s_s + X^r_r is meaningless: only tensors with the same indices add.
use hassenpflug::Tensor;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_ss = Tensor::<S, S>::identity();
    let x_rr = Tensor::<R, R>::identity();
    let _sum = x_ss + x_rr;
}
