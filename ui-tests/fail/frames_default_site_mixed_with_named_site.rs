// Plain `Ned` is the NED base of the default site `Here`; a column in the NED
// base of a declared site is not one.
use hassenpflug::Column;
use hassenpflug_frames::Ned;

hassenpflug_frames::site! {
    pub Airfield = "airfield";
}

fn main() {
    let there = Column::<Ned<Airfield>>::new(0.0, 5.0, 0.0);
    let _here: Column<Ned> = there;
}
