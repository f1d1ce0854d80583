// ẍ^s + ẋ^s is meaningless: derivatives of different order do not add.
use hassenpflug::kinematics::{Acceleration, Velocity};

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let a_s = Acceleration::<S, S>::new(0.0, 0.0, -9.81);
    let v_s = Velocity::<S, S>::new(1.0, 0.0, 0.0);
    let _sum = a_s + v_s;
}
