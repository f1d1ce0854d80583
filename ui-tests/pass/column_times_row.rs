// Column<A> * Row<B> = Tensor<A, B>: the dyad x̄^s · u̲_r = X^s_r (1.6).
use hassenpflug::{Column, Row, Tensor};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let u_r = Row::<R>::new(4.0, 5.0, 6.0);
    let dyad: Tensor<S, R> = x_s * u_r;
    assert_eq!(
        dyad.to_rows(),
        [[4.0, 5.0, 6.0], [8.0, 10.0, 12.0], [12.0, 15.0, 18.0]]
    );
    assert_eq!(dyad, x_s.dyad(u_r.transpose()));
}
