// A function that wants a body velocity in FRD does not take one in FLU.
use hassenpflug::kinematics::Velocity;
use hassenpflug_frames::{Flu, Frd, Ned};

hassenpflug_frames::site! {
    pub Airfield = "airfield";
}

hassenpflug_frames::body! {
    pub Aircraft = "aircraft";
}

fn sideslip(_v: Velocity<Frd<Aircraft>, Ned<Airfield>>) -> f64 {
    0.0
}

fn main() {
    let v_flu = Velocity::<Flu<Aircraft>, Ned<Airfield>>::new(50.0, 2.0, 0.0);
    let _beta = sideslip(v_flu);
}
