// One site needs no site at all; several sites relate through ECEF; the exact
// constants chain as the notation reads.
use hassenpflug::{Column, Transform};
use hassenpflug_frames::{Ecef, Enu, Flu, Frd, Geodetic, Ned, Optical};

hassenpflug_frames::site! {
    pub Airfield = "airfield";
    pub Tower = "tower";
}

fn main() {
    // Single site: plain Ned and Enu.
    let origin = Geodetic::from_degrees(52.0, 4.5, 0.0).unwrap();
    let v_ned = Column::<Ned>::new(10.0, 0.0, -1.0);
    let v_enu: Column<Enu> = Enu::FROM_NED * v_ned;
    let v_ecef: Column<Ecef> = origin.ecef_from_enu() * v_enu;
    let again: Column<Ecef> = origin.ecef_from_ned() * v_ned;
    assert!((v_ecef - again).norm() < 1e-14);

    // Two sites: NED at the tower to NED at the airfield, through ECEF.
    let airfield = Geodetic::from_degrees(52.0, 4.5, 0.0).unwrap();
    let tower = Geodetic::from_degrees(52.001, 4.501, 0.0).unwrap();
    let e: Transform<Ned<Airfield>, Ned<Tower>> = airfield.ned_from_ecef() * tower.ecef_from_ned();
    let _x: Column<Ned<Airfield>> = e * Column::<Ned<Tower>>::new(1.0, 0.0, 0.0);

    // Body and camera: E^frd_optical = E^frd_flu · E^flu_optical.
    let e_frd_optical: Transform<Frd, Optical> = Frd::FROM_FLU * Flu::FROM_OPTICAL;
    assert_eq!(e_frd_optical, Frd::FROM_OPTICAL);
}
