// q relative to r, then r relative to s: a twist of q relative to s is
// not the first link.
use hassenpflug::kinematics::Twist;
use hassenpflug::Point;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

fn main() {
    let r_in_s = Twist::<R, R, S>::zero();
    let q_in_s = Twist::<R, Q, S>::zero();
    let _ = r_in_s.compose(q_in_s, Point::new(0.0, 0.0, 1.0));
}
