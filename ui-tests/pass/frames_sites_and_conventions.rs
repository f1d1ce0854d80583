// A site with its coordinates, one known at run time; several sites relate
// through ECEF; the exact constants chain as the notation reads.
use hassenpflug::{Column, Point, Transform};
use hassenpflug_frames::{Ecef, Enu, Flu, Frd, Geodetic, LocalLevel, Ned, Optical};

hassenpflug_frames::site! {
    pub Airfield = "airfield" at (52.0, 4.5, 0.0);
    pub Tower = "tower";
}

hassenpflug_frames::body! {
    pub Aircraft = "aircraft";
}

fn main() {
    let airfield = LocalLevel::<Airfield>::fixed();
    let v_ned = Column::<Ned<Airfield>>::new(10.0, 0.0, -1.0);
    let v_enu: Column<Enu<Airfield>> = Enu::FROM_NED * v_ned;
    let v_ecef: Column<Ecef> = airfield.ecef_from_enu() * v_enu;
    let again: Column<Ecef> = airfield.ecef_from_ned() * v_ned;
    assert!((v_ecef - again).norm() < 1e-14);

    // A run-time site, bound by the escape hatch.
    let tower = LocalLevel::<Tower>::assume_at(Geodetic::try_from_degrees(52.001, 4.501, 0.0).unwrap());
    let e: Transform<Ned<Airfield>, Ned<Tower>> = airfield.ned_from_ecef() * tower.ecef_from_ned();
    let _x: Column<Ned<Airfield>> = e * Column::<Ned<Tower>>::new(1.0, 0.0, 0.0);

    // A point at the tower, seen from the airfield.
    let p: Point<Ned<Airfield>> = airfield.ned_of(tower.origin());
    assert!((airfield.ecef_of_ned(p) - tower.origin()).norm() < 1e-8);

    // Body and camera: E^frd_optical = E^frd_flu · E^flu_optical.
    let e_frd_optical: Transform<Frd<Aircraft>, Optical<Aircraft>> = Frd::FROM_FLU * Flu::FROM_OPTICAL;
    assert_eq!(e_frd_optical, Frd::FROM_OPTICAL);
}
