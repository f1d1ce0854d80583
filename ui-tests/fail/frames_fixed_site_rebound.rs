// A fixed site's coordinates are constants of its type: its local level is
// `LocalLevel::fixed()`, and the escape hatch `assume_at`, which binds a
// site known only at run time, does not rebind it somewhere else.
use hassenpflug_frames::{Geodetic, LocalLevel};

hassenpflug_frames::site! {
    pub A = "a" at (52.0, 4.5, 0.0);
}

fn main() {
    let somewhere_else = Geodetic::try_from_degrees(40.0, -3.7, 650.0).unwrap();
    let _a = LocalLevel::<A>::assume_at(somewhere_else);
}
