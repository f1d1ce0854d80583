// A set of observations shares its two frames: one measured in the star
// tracker's base does not go with ones measured in the body's.
use hassenpflug::wahba::{self, Observation};
use hassenpflug::Column;

hassenpflug::frame! {
    pub Inertial = "n";
    pub Body = "b";
    pub Tracker = "t";
}

fn main() {
    let r = Column::<Inertial>::new(1.0, 0.0, 0.0);
    let in_body = Observation::try_new(r, Column::<Body>::new(0.0, 1.0, 0.0), 1.0).unwrap();
    let in_tracker = Observation::try_new(r, Column::<Tracker>::new(0.0, 0.0, 1.0), 1.0).unwrap();
    let _ = wahba::q_method(&[in_body, in_tracker]);
}
