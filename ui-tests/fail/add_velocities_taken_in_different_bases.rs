// ẋ^s + E^s_r·ẋ^r is meaningless: derivatives taken in different bases do not add, (3.12) bridges them.
use hassenpflug::kinematics::Velocity;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let taken_in_s = Velocity::<S, S>::new(1.0, 0.0, 0.0);
    let taken_in_r = Velocity::<S, R>::new(0.0, 1.0, 0.0);
    let _sum = taken_in_s + taken_in_r;
}
