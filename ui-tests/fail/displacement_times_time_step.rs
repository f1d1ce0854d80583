// Δx̄·Δt has no meaning here: a displacement is of order 0 and there is no order −1.
use hassenpflug::kinematics::{Derivative, TimeStep, Order0};

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let step = Derivative::<S, S, Order0>::new(0.1, 0.0, 0.0);
    let _below = step * TimeStep(0.5);
}
