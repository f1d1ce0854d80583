// Columns of one base form a vector space: x̄^s + ū^s, x̄^s − ū^s, −x̄^s, k x̄^s, x̄^s / k.
use hassenpflug::Column;

hassenpflug::frame! {
    pub S = "s";
}

fn main() {
    let x_s = Column::<S>::new(1.0, 2.0, 3.0);
    let u_s = Column::<S>::new(4.0, 5.0, 6.0);

    let sum: Column<S> = x_s + u_s;
    assert_eq!(sum, Column::new(5.0, 7.0, 9.0));
    let difference: Column<S> = u_s - x_s;
    assert_eq!(difference, Column::new(3.0, 3.0, 3.0));
    let negated: Column<S> = -x_s;
    assert_eq!(negated, Column::new(-1.0, -2.0, -3.0));
    let scaled: Column<S> = x_s * 2.0;
    assert_eq!(scaled, Column::new(2.0, 4.0, 6.0));
    let scaled_left: Column<S> = 2.0 * x_s;
    assert_eq!(scaled_left, scaled);
    let divided: Column<S> = u_s / 2.0;
    assert_eq!(divided, Column::new(2.0, 2.5, 3.0));

    let mut y_s = x_s;
    y_s += u_s;
    y_s -= x_s;
    y_s *= 2.0;
    y_s /= 4.0;
    assert_eq!(y_s, Column::new(2.0, 2.5, 3.0));

    let total: Column<S> = [x_s, u_s, x_s].into_iter().sum();
    assert_eq!(total, Column::new(6.0, 9.0, 12.0));
    assert_eq!(Column::<S>::default(), Column::zero());

    // The same in f32.
    let x_f32 = Column::<S, f32>::new(1.0, 2.0, 3.0);
    let scaled_f32: Column<S, f32> = 2.0_f32 * x_f32 + x_f32;
    assert_eq!(scaled_f32, Column::new(3.0, 6.0, 9.0));
}
