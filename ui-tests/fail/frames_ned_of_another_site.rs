// The NED base of one site is not the NED base of another: north at the tower
// is not north at the airfield, so E^ecef_ned(airfield) does not apply to a
// column in ned(tower).
use hassenpflug::{Column, Transform};
use hassenpflug_frames::{Ecef, LocalLevel, Ned};

hassenpflug_frames::site! {
    pub Airfield = "airfield" at (52.0, 4.5, 0.0);
    pub Tower = "tower" at (52.01, 4.5, 0.0);
}

fn main() {
    let e_ecef_ned: Transform<Ecef, Ned<Airfield>> = LocalLevel::<Airfield>::fixed().ecef_from_ned();
    let v_tower = Column::<Ned<Tower>>::new(1.0, 0.0, 0.0);
    let _v = e_ecef_ned * v_tower;
}
