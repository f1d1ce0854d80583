#!/usr/bin/env python3
"""Writes tests/data/mpmath_rodrigues.txt, the mpmath reference used by
tests/reference_check.rs to validate the double-double reference in
support/ (the crate hassenpflug-test-support).

Usage:  pip install mpmath && python3 tests/data/generate_mpmath_reference.py

Deterministic: a fixed seed and a SplitMix64 generator written here (the same
algorithm as support/src/reference.rs), so re-running gives an identical
file. Everything is computed with mp.dps = 60 from exact f64 inputs.

Record types (one per line, fields separated by single spaces; `#` starts a
comment line):

  R ax ay az angle  R00 .. R22  q0 q1 q2 q3
      Rotation about the direction of the f64 vector (ax, ay, az), normalised
      in mpmath, by `angle`:  R = I + sin(t) A + (1 - cos t) A A,
      A = [[0,-a3,a2],[a3,0,-a1],[-a2,a1,0]], row-major; and the Euler
      parameters q = [cos(t/2), sin(t/2) a] (scalar first).
  E vx vy vz  R00 .. R22
      Exponential map exp(v) = R(v/|v|, |v|) (identity for v = 0).
  S x  sin(x) cos(x)

Inputs are written with float.hex() (exact). Every reference value x is
written as two f64, hi and lo, with repr() (which round-trips exactly through
Rust's str::parse::<f64>): hi = x rounded to nearest, lo = (x - hi) rounded to
nearest, so hi + lo is within ~2^-107 |x| of the mpmath value.
"""

import math
import struct
import os
from fractions import Fraction

import mpmath
from mpmath import mp, mpf

mp.dps = 60

SEED = 0x48415353454E5046  # "HASSENPF"
MASK = (1 << 64) - 1
PI = math.pi  # the f64 nearest pi

class SplitMix64:
    def __init__(self, seed):
        self.state = seed & MASK

    def next_u64(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return z ^ (z >> 31)

    def next_f64(self):
        return (self.next_u64() >> 11) * 2.0**-53

    def uniform(self, lo, hi):
        return lo + (hi - lo) * self.next_f64()

    def below(self, n):
        return self.next_u64() % n

def pow10_neg(k):
    return float("1e-%d" % k)  # correctly rounded

def ulps_from(x, steps):

    bits = struct.unpack("<q", struct.pack("<d", x))[0] + steps
    return struct.unpack("<d", struct.pack("<q", bits))[0]

def normalize_f64(v):
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return [x / n for x in v]

def random_axis(rng):
    while True:
        v = [rng.uniform(-1.0, 1.0) for _ in range(3)]
        n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
        if 1e-4 < n2 <= 1.0:
            return normalize_f64(v)

COORDINATE_AXES = [
    [1.0, 0.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, -1.0, 0.0],
    [0.0, 0.0, 1.0],
    [0.0, 0.0, -1.0],
]

MIXED_SIGN_DIRECTIONS = [
    [1.0, -1.0, 0.0],
    [-1.0, 1.0, 0.0],
    [1.0, 0.0, -1.0],
    [0.0, -1.0, 1.0],
    [1.0, 1.0, 1.0],
    [1.0, -1.0, 1.0],
    [-1.0, -1.0, 1.0],
    [1.0, 2.0, -3.0],
    [-3.0, 1.0, 2.0],
    [2.0, -3.0, -1.0],
    [1.0, 1e-8, -1e-8],
    [-1e-12, 1.0, 1e-12],
]

# Axes that are not unit at all (the reference normalises them).
RAW_AXES = [
    [1.0, -1.0, 0.0],
    [3.0, 0.0, -4.0],
    [-2.0, 5.0, 7.0],
    [1e-200, -1e-200, 3e-200],
    [1e200, 2e200, -1e200],
    [5e-324, 0.0, -5e-324],
    [0.0, 1e-310, 0.0],
    [1.0, 1e-300, -1e-300],
]

# ---------------------------------------------------------------- mpmath part

def hi_lo(x):
    """The mpf x as (hi, lo): hi = round(x), lo = round(x - hi), exactly."""
    man, exp = x.man_exp  # man_exp gives the magnitude only
    f = Fraction(man) * Fraction(2) ** exp
    if x < 0:
        f = -f
    hi = float(f)  # correctly rounded (integer true division)
    lo = float(f - Fraction(hi))
    return hi, lo

def fmt_value(x):
    hi, lo = hi_lo(x)
    return "%r %r" % (hi, lo)

def unit(v):
    w = [mpf(x) for x in v]
    n = mpmath.sqrt(w[0] ** 2 + w[1] ** 2 + w[2] ** 2)
    return [x / n for x in w], n

def rodrigues(a, t):
    """R = I + sin t A + (1 - cos t) A A, literally (A A by matrix product).

    1 - cos t is evaluated as 2 sin^2(t/2), which is exact algebra but keeps
    full relative precision for tiny t even at 60 digits."""
    A = [
        [mpf(0), -a[2], a[1]],
        [a[2], mpf(0), -a[0]],
        [-a[1], a[0], mpf(0)],
    ]
    AA = [[sum(A[i][k] * A[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    s = mpmath.sin(t)
    omc = 2 * mpmath.sin(t / 2) ** 2
    return [
        [(1 if i == j else 0) + s * A[i][j] + omc * AA[i][j] for j in range(3)]
        for i in range(3)
    ]

def quaternion(a, t):
    return [mpmath.cos(t / 2)] + [mpmath.sin(t / 2) * x for x in a]

def r_record(axis, angle):
    a, _ = unit(axis)
    t = mpf(angle)
    R = rodrigues(a, t)
    q = quaternion(a, t)
    fields = ["R"] + [float.hex(x) for x in axis] + [float.hex(angle)]
    fields += [fmt_value(x) for row in R for x in row]
    fields += [fmt_value(x) for x in q]
    return " ".join(fields)

def e_record(v):
    if all(x == 0.0 for x in v):
        R = [[mpf(1 if i == j else 0) for j in range(3)] for i in range(3)]
    else:
        a, t = unit(v)
        R = rodrigues(a, t)
    fields = ["E"] + [float.hex(x) for x in v]
    fields += [fmt_value(x) for row in R for x in row]
    return " ".join(fields)

def s_record(x):
    t = mpf(x)
    return " ".join(["S", float.hex(x), fmt_value(mpmath.sin(t)), fmt_value(mpmath.cos(t))])

# ---------------------------------------------------------------- the cases

def main():
    rng = SplitMix64(SEED)
    mixed = [normalize_f64(d) for d in MIXED_SIGN_DIRECTIONS]

    def axis_of(i):
        """Cycles random / mixed-sign / coordinate axes."""
        kind = i % 3
        if kind == 0:
            return random_axis(rng)
        if kind == 1:
            return mixed[rng.below(len(mixed))]
        return COORDINATE_AXES[rng.below(len(COORDINATE_AXES))]

    lines = []
    lines.append("# mpmath reference for tests/reference_check.rs; mp.dps = 60.")
    lines.append("# Generated by tests/data/generate_mpmath_reference.py (see its docstring")
    lines.append("# for the format). Do not edit by hand.")

    # --- R records: rotation matrix and quaternion from axis and angle.
    r_cases = []
    # uniform angles in [0, pi)
    for i in range(60):
        r_cases.append((axis_of(i), rng.uniform(0.0, PI)))
    # pi - 10^-k, k = 2..16, each with the three axis kinds
    for k in range(2, 17):
        for i in range(3):
            r_cases.append((axis_of(i), PI - pow10_neg(k)))
    # exactly pi and its f64 neighbours
    for steps in (-2, -1, 0, 1, 2):
        for i in range(4):
            r_cases.append((axis_of(i), ulps_from(PI, steps)))
    # tiny angles 10^-k
    tiny_ks = list(range(1, 21)) + list(range(25, 301, 10)) + [150, 151, 299, 300]
    for n, k in enumerate(sorted(set(tiny_ks))):
        r_cases.append((axis_of(n), pow10_neg(k)))
    # below 1e-300: smallest normal, a subnormal, the smallest subnormal
    for n, t in enumerate([2.2250738585072014e-308, 1e-310, 5e-324]):
        r_cases.append((axis_of(n), t))
    # zero
    for i in range(3):
        r_cases.append((axis_of(i), 0.0))
    # wide angles (negative and beyond pi) exercising the argument reduction
    for i in range(15):
        r_cases.append((axis_of(i), rng.uniform(-4.0 * PI, 4.0 * PI)))
    # non-unit axes, normalised by the reference
    for i, axis in enumerate(RAW_AXES):
        angle = [rng.uniform(0.0, PI), PI, 1e-9, PI - 1e-7][i % 4]
        r_cases.append((list(axis), angle))

    # --- E records: exponential map of a rotation vector.
    e_cases = [[0.0, 0.0, 0.0]]
    for i, theta in enumerate(
        [1.0, 0.5, 2.0, 3.0, PI, ulps_from(PI, -1), PI - 1e-8, PI - 1e-12]
        + [pow10_neg(k) for k in (1, 4, 8, 12, 16, 20, 50, 100, 150, 155, 200, 250, 290, 300)]
    ):
        a = axis_of(i)
        e_cases.append([theta * x for x in a])
    for i in range(10):
        a = axis_of(i)
        theta = rng.uniform(0.0, PI)
        e_cases.append([theta * x for x in a])
    e_cases += [
        [1e-300, -2e-300, 3e-300],
        [-1e-305, 0.0, 1e-306],
        [5e-324, 0.0, 0.0],
        [5e-324, -5e-324, 1e-323],
        [2.2250738585072014e-308, 0.0, -2.2250738585072014e-308],
        [3.0, -4.0, 0.0],
        [0.0, 0.0, -PI],
    ]

    # --- S records: sin and cos, including the f64 nearest k pi/2 and neighbours.
    s_cases = [0.0, 5e-324, 1e-310, 1e-300, 1e-200, 1e-151, 1e-150, 1e-149, 1e-100]
    s_cases += [pow10_neg(k) for k in (1, 2, 4, 8, 12, 16, 17, 20, 30)]
    s_cases += [0.5, 0.7853981633974483, 0.7853981633974484, 1.0, 2.0, 3.0]
    for k in range(1, 9):
        c = float(mpf(k) * mp.pi / 2)  # f64 nearest k pi / 2
        for steps in (-1, 0, 1):
            x = ulps_from(c, steps)
            s_cases += [x, -x]
    for _ in range(20):
        s_cases.append(rng.uniform(-4.0 * PI, 4.0 * PI))
    s_cases += [100.0, 1000.0, 12345.678, 1e6]

    for axis, angle in r_cases:
        lines.append(r_record(axis, angle))
    for v in e_cases:
        lines.append(e_record(v))
    for x in s_cases:
        lines.append(s_record(x))

    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "mpmath_rodrigues.txt")
    with open(out, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote %s: %d R, %d E, %d S records" % (out, len(r_cases), len(e_cases), len(s_cases)))

if __name__ == "__main__":
    main()
