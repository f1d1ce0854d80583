// E^s_r·ẋ^r is not ẋ^s: turning the apparent velocity into s leaves out ω̃^r_r·x̄^r of (3.12).
use hassenpflug::kinematics::Velocity;
use hassenpflug::Transform;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let e_sr = Transform::<S, R>::identity();
    let xdot_r = Velocity::<R, R>::new(1.0, 0.0, 0.0);
    let _v: Velocity<S, S> = e_sr * xdot_r;
}
