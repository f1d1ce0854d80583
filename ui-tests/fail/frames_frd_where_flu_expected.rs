// E^optical_flu takes FLU components; a column in FRD (right, down) is not one.
use hassenpflug::Column;
use hassenpflug_frames::{Frd, Optical};

hassenpflug_frames::body! {
    pub Drone = "drone";
}

fn main() {
    let thrust_frd = Column::<Frd<Drone>>::new(1.0, 0.0, 0.0);
    let _in_camera: Column<Optical<Drone>> = Optical::FROM_FLU * thrust_frd;
}
