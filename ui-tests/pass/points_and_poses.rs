// Points and poses where the frames meet.
use hassenpflug::{Column, Point, Pose, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

fn main() {
    let x_sr = Pose::<S, R>::new(Transform::identity(), Point::new(1.0, 0.0, 0.0));
    let x_rq = Pose::<R, Q>::from_translation(Point::new(0.0, 1.0, 0.0));
    let x_sq: Pose<S, Q> = x_sr * x_rq;
    let p: Point<S> = x_sq * Point::<Q>::origin();
    let d: Column<S> = p - Point::<S>::origin();
    let v: Column<S> = x_sq * Column::<Q>::e1();
    let back: Point<Q> = x_sq.inverse() * p;
    assert_eq!(d.to_array(), [1.0, 1.0, 0.0]);
    assert_eq!(v, Column::e1());
    assert_eq!(back, Point::origin());
}
