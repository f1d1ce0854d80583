// ẋ^r + ẋ^s is meaningless: different bases, and derivatives taken in different bases.
use hassenpflug::kinematics::Velocity;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let xdot_r = Velocity::<R, R>::new(1.0, 0.0, 0.0);
    let xdot_s = Velocity::<S, S>::new(0.0, 1.0, 0.0);
    let _sum = xdot_r + xdot_s;
}
