//! Double-double arithmetic, used as a high-precision reference in the
//! accuracy tests.
//!
//! A [`Dd`] is the unevaluated sum `hi + lo` of two `f64` with
//! `hi == fl(hi + lo)` (so `|lo| <= ulp(hi) / 2`), which carries about 106
//! significant bits (~32 decimal digits). The algorithms are the classical
//! ones of Dekker, Knuth and the QD library (Hida, Li, Bailey): the
//! error-free transformations [`two_sum`] and [`two_prod`] (the latter via
//! the fused multiply-add `f64::mul_add`), the "accurate" addition, and
//! Newton-corrected division and square root. Correctness matters here, not
//! speed.
//!
//! Accuracy (validated against mpmath by `tests/reference_check.rs`):
//! `+ - * /` and `sqrt` have a relative error of a few units of 2^-106
//! (~1.2e-32); `sin`/`cos` have a relative error below ~1e-31 for
//! `|x| <= 1e6` (the argument reduction uses π/2 to 212 bits), including
//! arguments that are the `f64` nearest to a multiple of π/2.
//!
//! Limits: like any double-double, the low part becomes subnormal for
//! values below ~1e-292, so the *relative* precision degrades there (the
//! absolute error stays below ~1e-323). Overflow, infinities and NaN are not
//! handled specially.

#![allow(dead_code)]

use std::cmp::Ordering;
use std::fmt;
use std::iter::Sum;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// Error-free sum: returns `(s, e)` with `s = fl(a + b)` and `s + e == a + b`
/// exactly (barring overflow).
#[inline]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// Error-free sum for `|a| >= |b|` (or `a == 0`).
#[inline]
pub fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let e = b - (s - a);
    (s, e)
}

/// Error-free product: returns `(p, e)` with `p = fl(a * b)` and
/// `p + e == a * b` exactly, provided `a * b` does not underflow (the fused
/// multiply-add `mul_add` computes the rounding error exactly).
#[inline]
pub fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let e = a.mul_add(b, -p);
    (p, e)
}

/// `2^k` as an `f64`, for `-1022 <= k <= 1023`.
pub fn pow2(k: i32) -> f64 {
    assert!((-1022..=1023).contains(&k), "pow2({k}) out of range");
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// `x * 2^k`, exact whenever the result is representable (scales in steps
/// of at most 2^±1000, so intermediate results never lose bits).
pub fn ldexp(mut x: f64, mut k: i32) -> f64 {
    while k > 1000 {
        x *= pow2(1000);
        k -= 1000;
    }
    while k < -1000 {
        x *= pow2(-1000);
        k += 1000;
    }
    x * pow2(k)
}

/// Parses a hexadecimal float as written by Python's `float.hex()`, e.g.
/// `-0x1.921fb54442d18p+1`, `0x0.0p+0`, `0x0.0000000000001p-1022`, exactly.
pub fn parse_hex_f64(s: &str) -> f64 {
    let (negative, t) = match s.strip_prefix('-') {
        Some(t) => (true, t),
        None => (false, s.strip_prefix('+').unwrap_or(s)),
    };
    let t = t
        .strip_prefix("0x")
        .unwrap_or_else(|| panic!("hex float {s:?} lacks 0x"));
    let (mantissa, exponent) = t
        .split_once('p')
        .unwrap_or_else(|| panic!("hex float {s:?} lacks p"));
    let exponent: i32 = exponent
        .parse()
        .unwrap_or_else(|_| panic!("hex float {s:?}: bad exponent"));
    let (int_part, frac_part) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    assert!(
        int_part.len() + frac_part.len() <= 14,
        "hex float {s:?}: too many digits"
    );
    let mut m: u64 = 0;
    for c in int_part.chars().chain(frac_part.chars()) {
        let d = c
            .to_digit(16)
            .unwrap_or_else(|| panic!("hex float {s:?}: bad digit {c:?}"));
        m = m * 16 + u64::from(d);
    }
    assert!(m < (1 << 53), "hex float {s:?}: mantissa too wide");
    // m < 2^53 converts exactly; ldexp is exact for representable results.
    let v = ldexp(m as f64, exponent - 4 * frac_part.len() as i32);
    if negative {
        -v
    } else {
        v
    }
}

/// A double-double number `hi + lo`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Dd {
    pub hi: f64,
    pub lo: f64,
}

/// π/2 as four non-overlapping `f64` (212 bits), for argument reduction.
/// These are half of π = 0x1.921fb54442d18p+1 + 0x1.1a62633145c07p-53
/// − 0x1.f1976b7ed8fbcp-109 + 0x1.4cf98e804177dp-163.
const FRAC_PI_2_PARTS: [f64; 4] = [
    f64::from_bits(0x3ff9_21fb_5444_2d18), //  0x1.921fb54442d18p+0
    f64::from_bits(0x3c91_a626_3314_5c07), //  0x1.1a62633145c07p-54
    f64::from_bits(0xb91f_1976_b7ed_8fbc), // -0x1.f1976b7ed8fbcp-110
    f64::from_bits(0x35b4_cf98_e804_177d), //  0x1.4cf98e804177dp-164
];

/// Below this magnitude, `sin x = x` and `cos x = 1` to double-double
/// precision (x^2/6 < 2^-106 already for |x| < 1e-16).
const TINY: f64 = 1e-150;

/// Number of terms of the Taylor series on |r| <= π/4: the first omitted
/// terms are below (π/4)^32 / 32! ~ 1e-39 relative.
const TAYLOR_TERMS: usize = 16;

impl Dd {
    pub const ZERO: Dd = Dd { hi: 0.0, lo: 0.0 };
    pub const ONE: Dd = Dd { hi: 1.0, lo: 0.0 };
    /// π = 0x1.921fb54442d18p+1 + 0x1.1a62633145c07p-53.
    pub const PI: Dd = Dd {
        hi: f64::from_bits(0x4009_21fb_5444_2d18),
        lo: f64::from_bits(0x3ca1_a626_3314_5c07),
    };
    /// π/2 = 0x1.921fb54442d18p+0 + 0x1.1a62633145c07p-54.
    pub const FRAC_PI_2: Dd = Dd {
        hi: f64::from_bits(0x3ff9_21fb_5444_2d18),
        lo: f64::from_bits(0x3c91_a626_3314_5c07),
    };

    /// Builds `hi + lo`, renormalising (any two `f64` are accepted).
    pub fn new(hi: f64, lo: f64) -> Dd {
        let (hi, lo) = two_sum(hi, lo);
        Dd { hi, lo }
    }

    /// Exact conversion from `f64`.
    pub const fn from_f64(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    /// The exact product of two `f64` as a double-double.
    pub fn from_prod(a: f64, b: f64) -> Dd {
        let (hi, lo) = two_prod(a, b);
        Dd { hi, lo }
    }

    /// The exact sum of two `f64` as a double-double.
    pub fn from_sum(a: f64, b: f64) -> Dd {
        let (hi, lo) = two_sum(a, b);
        Dd { hi, lo }
    }

    /// Rounds to the nearest `f64` (ties to even): since `hi == fl(hi + lo)`
    /// for a normalised value, `hi + lo` is the correctly rounded result.
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    pub fn abs(self) -> Dd {
        if self.hi < 0.0 || (self.hi == 0.0 && self.lo < 0.0) {
            -self
        } else {
            self
        }
    }

    pub fn is_zero(self) -> bool {
        self.hi == 0.0
    }

    pub fn is_finite(self) -> bool {
        self.hi.is_finite() && self.lo.is_finite()
    }

    /// `self * 2^k`, exact unless the result under- or overflows.
    pub fn ldexp(self, k: i32) -> Dd {
        Dd {
            hi: ldexp(self.hi, k),
            lo: ldexp(self.lo, k),
        }
    }

    /// `self^2`.
    pub fn sqr(self) -> Dd {
        let (p1, mut p2) = two_prod(self.hi, self.hi);
        p2 += 2.0 * self.hi * self.lo;
        p2 += self.lo * self.lo;
        let (hi, lo) = quick_two_sum(p1, p2);
        Dd { hi, lo }
    }

    /// Square root (Newton iterations in double-double from the `f64` root).
    /// Negative input gives NaN, zero gives zero.
    pub fn sqrt(self) -> Dd {
        if self.hi == 0.0 {
            return Dd::ZERO;
        }
        if self.hi < 0.0 {
            return Dd::from_f64(f64::NAN);
        }
        let mut s = Dd::from_f64(self.hi.sqrt());
        for _ in 0..2 {
            s = s + (self - s.sqr()) / (s * 2.0);
        }
        s
    }

    /// Sine and cosine. The argument is reduced by π/2 (212-bit constant,
    /// exact multiples) to |r| <= ~π/4, then Taylor series are summed.
    /// Accurate to ~1e-31 relative for |x| <= 1e6.
    pub fn sin_cos(self) -> (Dd, Dd) {
        if self.hi.abs() < TINY {
            return (self, Dd::ONE);
        }
        let k = (self.hi / FRAC_PI_2_PARTS[0]).round();
        let mut r = self;
        if k != 0.0 {
            for p in FRAC_PI_2_PARTS {
                r -= Dd::from_prod(k, p);
            }
        }
        let (s, c) = sin_cos_taylor(r);
        match (k.rem_euclid(4.0)) as u8 {
            0 => (s, c),
            1 => (c, -s),
            2 => (-s, -c),
            _ => (-c, s),
        }
    }

    pub fn sin(self) -> Dd {
        self.sin_cos().0
    }

    pub fn cos(self) -> Dd {
        self.sin_cos().1
    }

    /// Four-quadrant arctangent of `y / x`, in (−π, π]: the `f64` estimate
    /// `t0 = atan2(y, x)` is corrected by `atan(tan(φ − t0))`, where
    /// `tan(φ − t0) = (y cos t0 − x sin t0) / (x cos t0 + y sin t0)`.
    pub fn atan2(y: Dd, x: Dd) -> Dd {
        if x.is_zero() && y.is_zero() {
            return Dd::ZERO;
        }
        let t0 = Dd::from_f64(y.hi.atan2(x.hi));
        let (s, c) = t0.sin_cos();
        let t = (y * c - x * s) / (x * c + y * s);
        // |t| ~ 1e-16, so atan t = t - t^3/3 to far below 2^-106 relative.
        t0 + (t - t * t.sqr() / 3.0)
    }
}

/// sin and cos on |r| <= ~π/4 by Taylor series (Horner in double-double),
/// written as `r + r * P(r^2)` and `1 + Q(r^2)` so the leading terms are exact.
fn sin_cos_taylor(r: Dd) -> (Dd, Dd) {
    if r.hi.abs() < TINY {
        return (r, Dd::ONE);
    }
    // inv_fact[n] = 1/n!
    let mut inv_fact = [Dd::ONE; 2 * TAYLOR_TERMS + 2];
    for n in 1..inv_fact.len() {
        inv_fact[n] = inv_fact[n - 1] / (n as f64);
    }
    let r2 = r.sqr();
    let mut p = Dd::ZERO;
    let mut q = Dd::ZERO;
    for n in (1..=TAYLOR_TERMS).rev() {
        let sign = if n % 2 == 1 { -1.0 } else { 1.0 };
        p = (p + inv_fact[2 * n + 1] * sign) * r2;
        q = (q + inv_fact[2 * n] * sign) * r2;
    }
    (r + r * p, Dd::ONE + q)
}

impl From<f64> for Dd {
    fn from(x: f64) -> Dd {
        Dd::from_f64(x)
    }
}

impl fmt::Display for Dd {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:e} {:+e}", self.hi, self.lo)
    }
}

impl PartialOrd for Dd {
    fn partial_cmp(&self, other: &Dd) -> Option<Ordering> {
        match self.hi.partial_cmp(&other.hi)? {
            Ordering::Equal => self.lo.partial_cmp(&other.lo),
            ord => Some(ord),
        }
    }
}

impl Neg for Dd {
    type Output = Dd;
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Add for Dd {
    type Output = Dd;
    /// The accurate ("IEEE") double-double addition: relative error
    /// <= ~2 * 2^-106 of the exact sum, even under cancellation.
    fn add(self, b: Dd) -> Dd {
        let (s1, s2) = two_sum(self.hi, b.hi);
        let (t1, t2) = two_sum(self.lo, b.lo);
        let (s1, s2) = quick_two_sum(s1, s2 + t1);
        let (hi, lo) = quick_two_sum(s1, s2 + t2);
        Dd { hi, lo }
    }
}

impl Add<f64> for Dd {
    type Output = Dd;
    fn add(self, b: f64) -> Dd {
        let (s1, s2) = two_sum(self.hi, b);
        let (hi, lo) = quick_two_sum(s1, s2 + self.lo);
        Dd { hi, lo }
    }
}

impl Sub for Dd {
    type Output = Dd;
    fn sub(self, b: Dd) -> Dd {
        self + (-b)
    }
}

impl Sub<f64> for Dd {
    type Output = Dd;
    fn sub(self, b: f64) -> Dd {
        self + (-b)
    }
}

impl Mul for Dd {
    type Output = Dd;
    fn mul(self, b: Dd) -> Dd {
        let (p1, mut p2) = two_prod(self.hi, b.hi);
        p2 += self.hi * b.lo + self.lo * b.hi;
        let (hi, lo) = quick_two_sum(p1, p2);
        Dd { hi, lo }
    }
}

impl Mul<f64> for Dd {
    type Output = Dd;
    fn mul(self, b: f64) -> Dd {
        let (p1, mut p2) = two_prod(self.hi, b);
        p2 += self.lo * b;
        let (hi, lo) = quick_two_sum(p1, p2);
        Dd { hi, lo }
    }
}

impl Div for Dd {
    type Output = Dd;
    /// Long division with three quotient digits (accurate to ~2^-106).
    fn div(self, b: Dd) -> Dd {
        let q1 = self.hi / b.hi;
        let mut r = self - b * q1;
        let q2 = r.hi / b.hi;
        r -= b * q2;
        let q3 = r.hi / b.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        Dd { hi, lo } + q3
    }
}

impl Div<f64> for Dd {
    type Output = Dd;
    fn div(self, b: f64) -> Dd {
        let q1 = self.hi / b;
        let (p1, p2) = two_prod(q1, b);
        let (s, e) = two_sum(self.hi, -p1);
        let e = e + self.lo - p2;
        let q2 = (s + e) / b;
        let (hi, lo) = quick_two_sum(q1, q2);
        Dd { hi, lo }
    }
}

macro_rules! f64_lhs {
    ($($trait:ident $method:ident),*) => {$(
        impl $trait<Dd> for f64 {
            type Output = Dd;
            fn $method(self, b: Dd) -> Dd {
                Dd::from_f64(self).$method(b)
            }
        }
    )*};
}
f64_lhs!(Add add, Sub sub, Mul mul, Div div);

macro_rules! assign_ops {
    ($($trait:ident $method:ident $op:ident),*) => {$(
        impl $trait for Dd {
            fn $method(&mut self, b: Dd) {
                *self = (*self).$op(b);
            }
        }
        impl $trait<f64> for Dd {
            fn $method(&mut self, b: f64) {
                *self = (*self).$op(b);
            }
        }
    )*};
}
assign_ops!(
    AddAssign add_assign add,
    SubAssign sub_assign sub,
    MulAssign mul_assign mul,
    DivAssign div_assign div
);

impl Sum for Dd {
    fn sum<I: Iterator<Item = Dd>>(iter: I) -> Dd {
        iter.fold(Dd::ZERO, |a, b| a + b)
    }
}
