// The velocity of a point of r: a point measured from s's origin is not
// one (it would need the pose of r in s first).
use hassenpflug::kinematics::Twist;
use hassenpflug::Point;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let twist = Twist::<R, R, S>::zero();
    let in_the_room = Point::<S>::new(2.0, 0.0, 0.0);
    let _ = twist.velocity_of_fixed(in_the_room);
}
