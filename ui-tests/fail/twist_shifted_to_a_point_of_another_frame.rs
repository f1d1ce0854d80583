// A twist's shift takes a point of its own moving frame r: a point
// measured in another frame q is not one.
use hassenpflug::kinematics::Twist;
use hassenpflug::Point;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

fn main() {
    let twist = Twist::<R, R, S>::zero();
    let tip = Point::<Q>::new(0.1, 0.0, 0.0);
    let _at_tip = twist.shift::<Q>(tip);
}
