// r̄^s − p̄^r: positions measured from different origins do not subtract.
use hassenpflug::Point;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let p_s = Point::<S>::new(1.0, 2.0, 3.0);
    let p_r = Point::<R>::new(1.0, 2.0, 3.0);
    let _wrong = p_s - p_r;
}
