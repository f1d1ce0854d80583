// The velocity of a point taken in r (its apparent velocity) and one taken
// in s do not add, though both are expressed in r.
use hassenpflug::kinematics::{Twist, Velocity};
use hassenpflug::Point;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let twist = Twist::<R, R, S>::zero();
    let apparent = Velocity::<R, R>::new(0.0, 1.0, 0.0);
    let absolute = twist.velocity_of(Point::new(1.0, 0.0, 0.0), apparent);
    let _ = apparent + absolute;
}
