// ẋ^s + x̄^s is meaningless: a velocity and a position are of different order and do not add.
use hassenpflug::kinematics::Velocity;
use hassenpflug::Column;

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let v_s = Velocity::<S, S>::new(0.1, 0.2, 0.3);
    let _sum = v_s + x_s;
}
