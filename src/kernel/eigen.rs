//! The eigen decomposition of a symmetric 4×4 matrix by cyclic Jacobi
//! rotations (Golub & Van Loan, "Matrix Computations", 4th ed., 8.5): what
//! the rotation that maximises tr(Qᵀ M) comes from, the quaternion form of
//! the nearest rotation (Horn 1987; Bar-Itzhack 2000; Davenport's q-method
//! for Wahba's problem).

use super::matrix::M3;
use super::scalar::{lit, Scalar};

/// A symmetric 4×4 matrix, `k[i][j]`.
pub type K4<T> = [[T; 4]; 4];

/// The eigenvalues of a symmetric `k` and its eigenvectors, `vectors[i]`
/// the unit eigenvector of `values[i]`. Each value is within a few ε of
/// the largest |eigenvalue| of the exact one (Jacobi's methods are
/// backward stable); the sweeps stop when every off-diagonal element is
/// below ε² of the diagonal's size, or after 32.
#[must_use]
pub fn symmetric_eigen<T: Scalar>(k: &K4<T>) -> ([T; 4], [[T; 4]; 4]) {
    let mut a = *k;
    let mut v: [[T; 4]; 4] = core::array::from_fn(|i| {
        core::array::from_fn(|j| if i == j { T::one() } else { T::zero() })
    });
    for _ in 0..32 {
        let off = (0..4)
            .flat_map(|p| (p + 1..4).map(move |q| (p, q)))
            .fold(T::zero(), |s, (p, q)| s + a[p][q] * a[p][q]);
        let diagonal = (0..4).fold(T::zero(), |s, i| s + a[i][i] * a[i][i]);
        // Not `off <= …`: a NaN stops the sweeps too.
        let tiny = T::epsilon() * T::epsilon() * T::epsilon() * T::epsilon() * diagonal;
        if off.partial_cmp(&tiny) != Some(core::cmp::Ordering::Greater) {
            break;
        }
        for p in 0..4 {
            for q in p + 1..4 {
                if a[p][q] == T::zero() {
                    continue;
                }
                // The rotation in the (p, q) plane that zeroes a[p][q]:
                // t = tan φ, the smaller root of t² + 2θt − 1 = 0.
                let theta = (a[q][q] - a[p][p]) / (lit::<T>(2.0) * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + T::one()).sqrt());
                let t = if theta.is_infinite() { T::zero() } else { t };
                let c = T::one() / (t * t + T::one()).sqrt();
                let s = t * c;
                for row in &mut a {
                    let (arp, arq) = (row[p], row[q]);
                    row[p] = c * arp - s * arq;
                    row[q] = s * arp + c * arq;
                }
                let (rp, rq) = (a[p], a[q]);
                for r in 0..4 {
                    a[p][r] = c * rp[r] - s * rq[r];
                    a[q][r] = s * rp[r] + c * rq[r];
                }
                for row in &mut v {
                    let (vp, vq) = (row[p], row[q]);
                    row[p] = c * vp - s * vq;
                    row[q] = s * vp + c * vq;
                }
            }
        }
    }
    let values = core::array::from_fn(|i| a[i][i]);
    let vectors = core::array::from_fn(|i| core::array::from_fn(|r| v[r][i]));
    (values, vectors)
}

/// K of a 3×3 `m` (by columns), with q̲ K q = tr(E(q)ᵀ m) for unit q:
/// K = [[t, −āᵀ], [−ā, m + mᵀ − t I]], t = tr m,
/// ā = (m₂₃ − m₃₂, m₃₁ − m₁₃, m₁₂ − m₂₁). Its top eigenvector is the rotation
/// that maximises tr(Qᵀ m): the nearest rotation to m (Bar-Itzhack), the
/// answer to Wahba's problem for m = B (Davenport), to absolute
/// orientation for the points' cross-covariance (Horn).
#[must_use]
pub fn trace_form<T: Scalar>(m: &M3<T>) -> K4<T> {
    let e = |i: usize, j: usize| m[j][i];
    let t = e(0, 0) + e(1, 1) + e(2, 2);
    let a = [e(1, 2) - e(2, 1), e(2, 0) - e(0, 2), e(0, 1) - e(1, 0)];
    core::array::from_fn(|i| {
        core::array::from_fn(|j| match (i, j) {
            (0, 0) => t,
            (0, j) => -a[j - 1],
            (i, 0) => -a[i - 1],
            (i, j) => {
                let s = e(i - 1, j - 1) + e(j - 1, i - 1);
                if i == j {
                    s - t
                } else {
                    s
                }
            }
        })
    })
}

/// The unit eigenvector of the largest eigenvalue of a symmetric `k`.
#[must_use]
pub fn top_eigenvector<T: Scalar>(k: &K4<T>) -> [T; 4] {
    let (values, vectors) = symmetric_eigen(k);
    let mut best = 0;
    for i in 1..4 {
        if values[i] > values[best] {
            best = i;
        }
    }
    vectors[best]
}
