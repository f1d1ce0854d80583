// X^s_r · X^s_r: the inner frames (r and s) do not meet.
use hassenpflug::Pose;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_sr = Pose::<S, R>::identity();
    let _wrong = x_sr * x_sr;
}
