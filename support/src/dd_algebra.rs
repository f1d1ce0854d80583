//! Reference linear algebra in double-double ([`Dd`], ~2⁻¹⁰⁴): the polar
//! factor of a 3×3 matrix, the eigen decomposition of a symmetric 4×4
//! matrix and Davenport's q-method built on it. The contracts compare the
//! library's `f64` and `f32` answers with these; their own error is
//! 2⁻¹⁰⁴ times the problem's conditioning, far below the bounds checked.
//!
//! Matrices are by rows, `m[i][j]`, here.

// A check that a NaN must fail is written `!(x > limit)`.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::double_double::Dd;
pub use crate::reference::{mat_mul as mul, mat_to_f64 as to_f64, transpose, DdMat3 as Dd3};

/// A symmetric 4×4 matrix in double-double, by rows.
pub type Dd4 = [[Dd; 4]; 4];

/// The exact `f64` matrix as double-double.
pub fn from_f64(m: [[f64; 3]; 3]) -> Dd3 {
    m.map(|row| row.map(Dd::from_f64))
}

pub fn frobenius(a: &Dd3) -> Dd {
    a.iter().flatten().map(|x| x.sqr()).sum::<Dd>().sqrt()
}

/// The cofactor matrix, C_ij = (−1)^{i+j} times the minor of a_ij, so
/// that A⁻ᵀ = C / det A.
pub fn cofactor(a: &Dd3) -> Dd3 {
    let minor = |i: usize, j: usize| {
        let (r0, r1) = ((i + 1) % 3, (i + 2) % 3);
        let (c0, c1) = ((j + 1) % 3, (j + 2) % 3);
        // Cyclic indices carry the sign (−1)^{i+j} themselves.
        a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0]
    };
    core::array::from_fn(|i| core::array::from_fn(|j| minor(i, j)))
}

pub fn det(a: &Dd3) -> Dd {
    let c = cofactor(a);
    (0..3).map(|j| a[0][j] * c[0][j]).sum()
}

/// The orthogonal polar factor Q of M = Q·H (H symmetric positive
/// definite), by Newton's iteration X ← ½(γX + γ⁻¹X⁻ᵀ) with Higham's
/// scaling γ = √(‖X⁻¹‖/‖X‖) while far from converged, every step in
/// double-double, from M scaled by a power of two (exactly) to a largest
/// element near 1. `None` if det M ≤ 0 in double-double or the iteration
/// does not settle to 10⁻³⁰ within 100 steps (M so ill-conditioned,
/// σ_min/σ_max below about 10⁻²⁸, that even double-double loses it).
pub fn polar_factor(m: [[f64; 3]; 3]) -> Option<Dd3> {
    let largest = m.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
    if !(largest > 0.0 && largest.is_finite()) {
        return None;
    }
    let k = largest.log2().floor() as i32;
    let mut x = from_f64(m).map(|row| row.map(|v| v.ldexp(-k)));
    if !(det(&x) > Dd::ZERO) {
        return None;
    }
    let mut scaling = true;
    for _ in 0..100 {
        let d = det(&x);
        if !(d > Dd::ZERO) || !d.is_finite() {
            return None;
        }
        let inverse_t = cofactor(&x).map(|row| row.map(|c| c / d));
        let gamma = if scaling {
            (frobenius(&inverse_t) / frobenius(&x)).sqrt()
        } else {
            Dd::ONE
        };
        let next: Dd3 = core::array::from_fn(|i| {
            core::array::from_fn(|j| (gamma * x[i][j] + inverse_t[i][j] / gamma) * 0.5)
        });
        let step = frobenius(&core::array::from_fn(|i| {
            core::array::from_fn(|j| next[i][j] - x[i][j])
        }));
        x = next;
        if step < Dd::from_f64(1e-3) {
            scaling = false;
        }
        if step < Dd::from_f64(1e-30) {
            return Some(x);
        }
    }
    None
}

/// The eigenvalues of a symmetric `k` and its unit eigenvectors,
/// `vectors[i]` belonging to `values[i]`, by cyclic Jacobi rotations in
/// double-double until every off-diagonal element is below 10⁻⁶⁴ of the
/// diagonal's size (at most 60 sweeps).
pub fn symmetric_eigen(k: &Dd4) -> ([Dd; 4], [[Dd; 4]; 4]) {
    let mut a = *k;
    let mut v: Dd4 =
        core::array::from_fn(|i| core::array::from_fn(|j| Dd::from_f64(f64::from(i == j))));
    for _ in 0..60 {
        let off: Dd = (0..4)
            .flat_map(|p| (p + 1..4).map(move |q| (p, q)))
            .map(|(p, q)| a[p][q].sqr())
            .sum();
        let diagonal: Dd = (0..4).map(|i| a[i][i].sqr()).sum();
        if !(off > diagonal * 1e-128) {
            break;
        }
        // An element below 10⁻⁴⁰ of the matrix's size moves nothing at
        // double-double precision; near the subnormals its rotation
        // would divide by it.
        let negligible = (off + diagonal).sqrt() * 1e-40;
        for p in 0..4 {
            for q in p + 1..4 {
                if a[p][q].abs() <= negligible {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (a[p][q] * 2.0);
                let sign = if theta < Dd::ZERO { -1.0 } else { 1.0 };
                let t = if theta.hi.abs() > 1e150 {
                    Dd::ONE / (theta * 2.0)
                } else {
                    sign / (theta.abs() + (theta.sqr() + 1.0).sqrt())
                };
                let c = Dd::ONE / (t.sqr() + 1.0).sqrt();
                let s = t * c;
                for row in &mut a {
                    let (x, y) = (row[p], row[q]);
                    row[p] = c * x - s * y;
                    row[q] = s * x + c * y;
                }
                let (rp, rq) = (a[p], a[q]);
                for r in 0..4 {
                    a[p][r] = c * rp[r] - s * rq[r];
                    a[q][r] = s * rp[r] + c * rq[r];
                }
                for row in &mut v {
                    let (x, y) = (row[p], row[q]);
                    row[p] = c * x - s * y;
                    row[q] = s * x + c * y;
                }
            }
        }
    }
    let values = core::array::from_fn(|i| a[i][i]);
    let vectors = core::array::from_fn(|i| core::array::from_fn(|r| v[r][i]));
    (values, vectors)
}

/// Davenport's q-method in double-double for B = Σ wᵢ r̄ᵢ b̄ᵢᵀ (by rows):
/// tr(E(q)ᵀ B) = q̲ K q with K = [[t, −āᵀ], [−ā, B + Bᵀ − t I]],
/// t = tr B, ā = (B₂₃ − B₃₂, B₃₁ − B₁₃, B₁₂ − B₂₁) (from E(q) as in
/// `reference::quaternion_to_matrix`, (4.3)); the optimal E(q), the top eigenvalue λ₁ and the gap
/// λ₁ − λ₂ to the next.
pub fn q_method(b: &Dd3) -> (Dd3, Dd, Dd) {
    let t = b[0][0] + b[1][1] + b[2][2];
    let a = [b[1][2] - b[2][1], b[2][0] - b[0][2], b[0][1] - b[1][0]];
    let k: Dd4 = core::array::from_fn(|i| {
        core::array::from_fn(|j| match (i, j) {
            (0, 0) => t,
            (0, j) => -a[j - 1],
            (i, 0) => -a[i - 1],
            (i, j) => {
                let s = b[i - 1][j - 1] + b[j - 1][i - 1];
                if i == j {
                    s - t
                } else {
                    s
                }
            }
        })
    });
    let (values, vectors) = symmetric_eigen(&k);
    let mut order = [0, 1, 2, 3];
    order.sort_by(|&x, &y| {
        values[y]
            .partial_cmp(&values[x])
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    let q = vectors[order[0]];
    let n = q.iter().map(|x| x.sqr()).sum::<Dd>().sqrt();
    (
        crate::reference::quaternion_to_matrix(q.map(|x| x / n)),
        values[order[0]],
        values[order[0]] - values[order[1]],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    fn close(a: &Dd3, b: &Dd3, tolerance: f64) -> bool {
        (0..9).all(|n| (a[n / 3][n % 3] - b[n / 3][n % 3]).abs() < Dd::from_f64(tolerance))
    }

    /// The polar factor of R·H for an exact rotation R and a symmetric
    /// positive definite H is R, to 10⁻³⁰.
    #[test]
    fn polar_factor_of_a_rotation_times_a_symmetric_matrix() {
        let r = from_f64([[0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]]);
        let h = from_f64([[2.0, 0.5, 0.0], [0.5, 1.0, 0.25], [0.0, 0.25, 3.0]]);
        let q = polar_factor(to_f64(&mul(&r, &h))).unwrap();
        assert!(close(&q, &r, 1e-30), "{q:?}");
    }

    /// Two routes to one answer: for det B > 0 the rotation maximising
    /// tr(Eᵀ B) (the q-method's) is the polar factor of B.
    #[test]
    fn q_method_is_the_polar_factor_of_b() {
        let mut rng = SplitMix64::new(29);
        let mut checked = 0;
        for _ in 0..200 {
            let b: [[f64; 3]; 3] =
                core::array::from_fn(|_| core::array::from_fn(|_| rng.next_f64() * 2.0 - 1.0));
            let Some(polar) = polar_factor(b) else {
                continue;
            };
            let (e, _, gap) = q_method(&from_f64(b));
            assert!(gap > Dd::ZERO);
            assert!(close(&e, &polar, 1e-26), "{b:?}: {e:?} {polar:?}");
            checked += 1;
        }
        assert!(checked > 50, "{checked}");
    }

    /// B = Σ r̄ b̄ᵀ of two exact pairs turned by an exact rotation: the
    /// q-method gives that rotation, with λ₁ = Σw = 2.
    #[test]
    fn q_method_recovers_an_exact_rotation() {
        let e = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];
        let mut b = [[Dd::ZERO; 3]; 3];
        for m in [[1.0, 0.0, 0.0], [0.0, 0.6, 0.8]] {
            let r: [f64; 3] = core::array::from_fn(|i| (0..3).map(|j| e[i][j] * m[j]).sum());
            for i in 0..3 {
                for j in 0..3 {
                    b[i][j] += Dd::from_prod(r[i], m[j]);
                }
            }
        }
        let (q, lambda, gap) = q_method(&b);
        // λ₁ = Σ r̄·E b̄ = |b̄₁|² + |b̄₂|², with 0.6² + 0.8² in f64.
        let expected = Dd::ONE + Dd::from_prod(0.6, 0.6) + Dd::from_prod(0.8, 0.8);
        assert!(close(&q, &from_f64(e), 1e-30), "{q:?}");
        assert!((lambda - expected).abs() < Dd::from_f64(1e-30));
        assert!(gap > Dd::from_f64(0.5));
    }
}
