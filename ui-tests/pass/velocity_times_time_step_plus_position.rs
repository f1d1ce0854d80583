// ẋ^s·Δt is a displacement (order 0) and adds to x̄^s; Δx̄^s/Δt is a velocity taken in s.
use hassenpflug::kinematics::{Acceleration, Derivative, TimeStep, Velocity, Order0};
use hassenpflug::Column;

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let dt = TimeStep(0.5);
    let x0 = Column::<S>::new(1.0, 2.0, 3.0);
    let v = Velocity::<S, S>::new(2.0, 0.0, -2.0);
    let step: Derivative<S, S, Order0> = v * dt;
    let x1: Column<S> = x0 + step;
    assert_eq!(x1, Column::new(2.0, 2.0, 2.0));

    // back again: the finite difference is a velocity taken in s
    let v_back: Velocity<S, S> = (x1 - x0) / dt;
    assert_eq!(v_back, v);

    // an acceleration times Δt changes a velocity; over Δt it is a velocity
    let g = Acceleration::<S, S>::new(0.0, 0.0, -10.0);
    let v1: Velocity<S, S> = v + g * dt;
    assert_eq!(v1.to_array(), [2.0, 0.0, -7.0]);
    let g_back: Acceleration<S, S> = (v1 - v) / dt;
    assert_eq!(g_back, g);

    // a plain scalar keeps the order
    let twice: Velocity<S, S> = v * 2.0;
    assert_eq!(twice.to_array(), [4.0, 0.0, -4.0]);
}
