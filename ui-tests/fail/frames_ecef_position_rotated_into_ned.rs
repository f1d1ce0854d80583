// An ECEF position is a point, measured from the Earth's centre; E^ned_ecef
// alone would turn it into the site's axes without moving its origin to the
// site (636 m off in one case, thousands of kilometres in general). Only the
// site's pose, or `LocalLevel::to_ned`, takes a point.
use hassenpflug::Point;
use hassenpflug_frames::{Ecef, Geodetic, LocalLevel, Ned};

hassenpflug_frames::site! {
    pub Airfield = "airfield" at (52.0, 4.5, 0.0);
}

fn main() {
    let airfield = LocalLevel::<Airfield>::fixed();
    let tower: Point<Ecef> = Geodetic::try_from_degrees(52.001, 4.5, 30.0).unwrap().to_ecef();
    let _seen: Point<Ned<Airfield>> = airfield.ned_from_ecef() * tower;
}
