// There is no default site: two parts of a program that both left the site
// out would share one NED base, and one would read the other's columns with
// its own matrix. `Ned` names its site, always.
use hassenpflug::Column;
use hassenpflug_frames::Ned;

fn main() {
    let _wind: Column<Ned> = Column::new(-5.0, 0.0, 0.0);
}
