// E^ecef_ned takes NED components; ENU components (east first, up last) are
// another base.
use hassenpflug::{Column, Transform};
use hassenpflug_frames::{Ecef, Enu, Geodetic, Ned};

fn main() {
    let origin = Geodetic::from_degrees(52.0, 4.5, 0.0).unwrap();
    let e_ecef_ned: Transform<Ecef, Ned> = origin.ecef_from_ned();
    let v_enu = Column::<Enu>::new(3.0, 4.0, 0.0);
    let _v = e_ecef_ned * v_enu;
}
