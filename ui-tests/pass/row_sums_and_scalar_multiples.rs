// Rows of one base form a vector space: x̲_s + u̲_s, x̲_s − u̲_s, −x̲_s, k x̲_s, x̲_s / k.
use hassenpflug::Row;

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let x_s = Row::<S>::new(1.0, 2.0, 3.0);
    let u_s = Row::<S>::new(4.0, 5.0, 6.0);

    let sum: Row<S> = x_s + u_s;
    assert_eq!(sum, Row::new(5.0, 7.0, 9.0));
    let difference: Row<S> = u_s - x_s;
    assert_eq!(difference, Row::new(3.0, 3.0, 3.0));
    let negated: Row<S> = -x_s;
    assert_eq!(negated, Row::new(-1.0, -2.0, -3.0));
    let scaled: Row<S> = x_s * 2.0;
    assert_eq!(scaled, Row::new(2.0, 4.0, 6.0));
    let scaled_left: Row<S> = 2.0 * x_s;
    assert_eq!(scaled_left, scaled);
    let divided: Row<S> = u_s / 2.0;
    assert_eq!(divided, Row::new(2.0, 2.5, 3.0));

    let mut y_s = x_s;
    y_s += u_s;
    y_s -= x_s;
    y_s *= 2.0;
    y_s /= 4.0;
    assert_eq!(y_s, Row::new(2.0, 2.5, 3.0));

    let total: Row<S> = [x_s, u_s].into_iter().sum();
    assert_eq!(total, sum);
}
