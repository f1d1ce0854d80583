// x̲_s − x̲_r is meaningless: only rows expressed in the same base subtract.
use hassenpflug::Row;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_s = Row::<S>::new(1.0, 2.0, 3.0);
    let x_r = Row::<R>::new(1.0, 2.0, 3.0);
    let _difference = x_s - x_r;
}
