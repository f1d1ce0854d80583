// Two aircraft in one program: the wingman's FRD velocity is not the
// lead's, though both are "FRD over NED".
use hassenpflug::kinematics::Velocity;
use hassenpflug_frames::{Frd, Ned};

hassenpflug_frames::site! {
    pub Airfield = "airfield";
}

hassenpflug_frames::body! {
    pub Lead = "lead";
    pub Wingman = "wingman";
}

fn angle_of_attack(v: Velocity<Frd<Lead>, Ned<Airfield>>) -> f64 {
    let [u, _, w] = v.to_array();
    w.atan2(u)
}

fn main() {
    let v = Velocity::<Frd<Wingman>, Ned<Airfield>>::new(80.0, 0.0, 3.0);
    let _alpha = angle_of_attack(v);
}
