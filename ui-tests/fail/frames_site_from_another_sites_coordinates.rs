// A fixed site's local level comes from its own constants: the tower's
// local level is not the airfield's, and a geodetic point does not make a
// site's bases (that takes `LocalLevel::assume_at`, the named escape hatch).
use hassenpflug::Transform;
use hassenpflug_frames::{Ecef, Geodetic, LocalLevel, Ned};

hassenpflug_frames::site! {
    pub Airfield = "airfield" at (52.0, 4.5, 0.0);
    pub Tower = "tower" at (52.01, 4.5, 0.0);
}

fn main() {
    let _airfield: LocalLevel<Airfield> = LocalLevel::<Tower>::fixed();
    let tower = Geodetic::try_from_degrees(52.01, 4.5, 0.0).unwrap();
    let _e: Transform<Ecef, Ned<Airfield>> = tower.ecef_from_ned::<Airfield>();
}
