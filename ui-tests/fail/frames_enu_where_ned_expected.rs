// E^ecef_ned takes NED components; ENU components (east first, up last) are
// another base.
use hassenpflug::{Column, Transform};
use hassenpflug_frames::{Ecef, Enu, LocalLevel, Ned};

hassenpflug_frames::site! {
    pub Airfield = "airfield" at (52.0, 4.5, 0.0);
}

fn main() {
    let e_ecef_ned: Transform<Ecef, Ned<Airfield>> = LocalLevel::<Airfield>::fixed().ecef_from_ned();
    let v_enu = Column::<Enu<Airfield>>::new(3.0, 4.0, 0.0);
    let _v = e_ecef_ned * v_enu;
}
