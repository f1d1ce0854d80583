//! Compensated arithmetic: products and sums carried as unevaluated pairs
//! hi + lo, for the few places where one rounding too many would show
//! (the rotation of Euler angles, the cross product of nearly parallel
//! directions).

use super::scalar::Scalar;
use super::vector::V3;

/// x·y exactly, as an unevaluated sum hi + lo (`mul_add` is a fused
/// multiply-add, exact in its one rounding, on every target).
#[must_use]
pub fn two_product<T: Scalar>(x: T, y: T) -> (T, T) {
    let hi = x * y;
    (hi, x.mul_add(y, -hi))
}

/// (hi, lo) + (hi, lo), to about 2⁻¹⁰⁶ relative (Knuth's two-sum, then
/// the low parts).
#[must_use]
pub fn two_sum<T: Scalar>(a: (T, T), b: (T, T)) -> (T, T) {
    let s = a.0 + b.0;
    let v = s - a.0;
    let e = (a.0 - (s - v)) + (b.0 - v);
    let lo = e + a.1 + b.1;
    let hi = s + lo;
    (hi, lo - (hi - s))
}

/// x · (hi, lo).
#[must_use]
pub fn scale<T: Scalar>(x: T, y: (T, T)) -> (T, T) {
    let (hi, lo) = two_product(x, y.0);
    (hi, lo + x * y.1)
}

/// x·y − u·v to within an ulp or so, whatever cancels (Kahan's difference
/// of products: the rounding error of u·v, recovered exactly, taken back
/// off).
#[must_use]
pub fn difference_of_products<T: Scalar>(x: T, y: T, u: T, v: T) -> T {
    let (w, lo) = two_product(u, v);
    x.mul_add(y, -w) - lo
}

/// a × b, each component to within an ulp or so of itself: for nearly
/// parallel or opposite directions the plain products cancel to an
/// absolute error of ε, which relative to |a × b| is large.
#[must_use]
pub fn cross<T: Scalar>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [
        difference_of_products(a[1], b[2], a[2], b[1]),
        difference_of_products(a[2], b[0], a[0], b[2]),
        difference_of_products(a[0], b[1], a[1], b[0]),
    ]
}
