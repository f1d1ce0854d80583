// A function that wants a body velocity in FRD does not take one in FLU.
use hassenpflug::kinematics::Velocity;
use hassenpflug_frames::{Flu, Frd, Ned};

hassenpflug_frames::site! {
    pub Airfield = "airfield";
}

fn sideslip(_v: Velocity<Frd, Ned<Airfield>>) -> f64 {
    0.0
}

fn main() {
    let v_flu = Velocity::<Flu, Ned<Airfield>>::new(50.0, 2.0, 0.0);
    let _beta = sideslip(v_flu);
}
