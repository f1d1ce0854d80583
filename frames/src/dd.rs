//! Just enough double-double arithmetic for the last digits of
//! [`Geodetic::try_from_ecef`](crate::Geodetic::try_from_ecef).
//!
//! A [`Dd`] is the unevaluated sum `hi + lo` of two `f64` with
//! |lo| ≤ ulp(hi)/2: about 106 significant bits. The error-free
//! transformations are Knuth's two-sum and Dekker's two-product with
//! Veltkamp's split (T.J. Dekker, "A floating-point technique for extending
//! the available precision", Numer. Math. 18, 224–242, 1971), which need no
//! fused multiply-add and so work in `no_std` without a maths library. The
//! split is exact for |x| < 2^996; every operand here is below 10^47.

use num_traits::Float;

/// `hi + lo`, with |lo| ≤ ulp(hi)/2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Dd {
    pub(crate) hi: f64,
    pub(crate) lo: f64,
}

/// s + e = a + b exactly, s = fl(a + b) (Knuth).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// s + e = a + b exactly, for |a| ≥ |b| (Dekker).
#[inline]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// hi + lo = x with hi, lo of at most 26 significant bits each (Veltkamp).
#[inline]
fn split(x: f64) -> (f64, f64) {
    const FACTOR: f64 = 134_217_729.0; // 2^27 + 1
    let t = FACTOR * x;
    let hi = t - (t - x);
    (hi, x - hi)
}

/// p + e = a · b exactly, p = fl(a · b) (Dekker), barring underflow.
#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}

impl Dd {
    #[inline]
    pub(crate) const fn from_f64(x: f64) -> Self {
        Self { hi: x, lo: 0.0 }
    }

    #[inline]
    fn renormalise(hi: f64, lo: f64) -> Self {
        let (hi, lo) = quick_two_sum(hi, lo);
        Self { hi, lo }
    }

    /// a · b, exact.
    #[inline]
    pub(crate) fn product(a: f64, b: f64) -> Self {
        let (p, e) = two_prod(a, b);
        Self { hi: p, lo: e }
    }

    /// self + other, with a relative error of a few units of 2^-106.
    #[inline]
    pub(crate) fn add(self, other: Self) -> Self {
        let (s, e) = two_sum(self.hi, other.hi);
        let (t, f) = two_sum(self.lo, other.lo);
        let (s, e) = quick_two_sum(s, e + t);
        Self::renormalise(s, e + f)
    }

    #[inline]
    pub(crate) fn neg(self) -> Self {
        Self {
            hi: -self.hi,
            lo: -self.lo,
        }
    }

    #[inline]
    pub(crate) fn sub(self, other: Self) -> Self {
        self.add(other.neg())
    }

    /// self · b.
    #[inline]
    pub(crate) fn mul_f64(self, b: f64) -> Self {
        let (p, e) = two_prod(self.hi, b);
        Self::renormalise(p, e + self.lo * b)
    }

    /// self / other, by one Newton correction of the `f64` quotient.
    #[inline]
    pub(crate) fn div(self, other: Self) -> Self {
        let q1 = self.hi / other.hi;
        let r = self.sub(other.mul_f64(q1));
        let q2 = r.hi / other.hi;
        let r = r.sub(other.mul_f64(q2));
        let q3 = r.hi / other.hi;
        let (q1, q2) = quick_two_sum(q1, q2);
        Self { hi: q1, lo: q2 }.add(Self::from_f64(q3))
    }

    /// √self, for self ≥ 0, by one Newton correction of the `f64` root
    /// (Karp and Markstein).
    #[inline]
    pub(crate) fn sqrt(self) -> Self {
        if self.hi <= 0.0 {
            return Self::from_f64(0.0);
        }
        let x = Float::sqrt(self.hi);
        let residual = self.sub(Self::product(x, x));
        Self::renormalise(x, residual.hi / (2.0 * x))
    }

    /// The nearest `f64` (hi, once renormalised).
    #[inline]
    pub(crate) fn to_f64(self) -> f64 {
        self.hi + self.lo
    }
}

#[cfg(test)]
mod tests {
    use super::Dd;

    #[test]
    fn products_and_roots_are_exact_to_the_last_bits() {
        // (1 + 2^-30)^2 = 1 + 2^-29 + 2^-60: the last term is lost in f64.
        let eps30 = 1.0 / 1_073_741_824.0; // 2^-30
        let x = 1.0 + eps30;
        let sq = Dd::product(x, x);
        assert_eq!(sq.hi, 1.0 + 2.0 * eps30);
        assert_eq!(sq.lo, eps30 * eps30);
        let root = sq.sqrt();
        assert_eq!(root.hi, x);
        assert!(root.lo < 1e-31 && root.lo > -1e-31);
        let q = Dd::from_f64(1.0).div(Dd::from_f64(3.0));
        let back = q.mul_f64(3.0).sub(Dd::from_f64(1.0));
        let b = back.to_f64();
        assert!(b < 1e-31 && b > -1e-31);
    }
}
