// r̄^s + p̄^s is meaningless: positions do not add (their difference is a vector).
use hassenpflug::Point;

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let airfield = Point::<S>::new(1.0, 2.0, 3.0);
    let tower = Point::<S>::new(4.0, 5.0, 6.0);
    let _sum = airfield + tower;
}
