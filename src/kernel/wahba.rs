//! Wahba's problem on plain arrays: the rotation E that minimises
//! ½ Σ wᵢ |r̄ᵢ − E b̄ᵢ|², equivalently maximises tr(Eᵀ B) with the attitude
//! profile matrix B = Σ wᵢ r̄ᵢ b̄ᵢᵀ; its solvers, the covariance of its
//! error, and the shortest rotation between two directions.

use super::compensated;
use super::matrix::{self, M3};
use super::quaternion::{self, Q4};
use super::scalar::{lit, Scalar};
use super::vector::{self, V3};

/// B += w r̄ b̄ᵀ: one observation's term of the attitude profile matrix
/// B = Σ wᵢ r̄ᵢ b̄ᵢᵀ, by columns.
pub fn add_to_profile<T: Scalar>(b: &mut M3<T>, r: &V3<T>, m: &V3<T>, w: T) {
    for (j, column) in b.iter_mut().enumerate() {
        for (i, x) in column.iter_mut().enumerate() {
            *x = *x + w * r[i] * m[j];
        }
    }
}

/// F += w (I − b̄ b̄ᵀ): one observation's term of the Fisher information of
/// the small-angle attitude error in base b, when w = 1/σ² (Shuster 1990).
/// For a unit b̄, I − b̄ b̄ᵀ = −b̃ b̃, whose diagonal is the sum of the other
/// two elements' squares: written so, it has no cancellation (1 − b₁² of
/// a b̄ near ē₁ is 0 in rounding, and two nearly parallel directions then
/// made F indefinite and the covariance's variances negative).
pub fn add_to_information<T: Scalar>(f: &mut M3<T>, m: &V3<T>, w: T) {
    for (j, column) in f.iter_mut().enumerate() {
        for (i, x) in column.iter_mut().enumerate() {
            let term = if i == j {
                let (k, l) = ((i + 1) % 3, (i + 2) % 3);
                m[k] * m[k] + m[l] * m[l]
            } else {
                -(m[i] * m[j])
            };
            *x = *x + w * term;
        }
    }
}

/// Whether the symmetric matrix `p` (by columns) is positive semi-definite
/// to rounding: the pivots of its LDLᵀ factorisation are none of them
/// negative beyond 64 ε of the variance they come from, and a zero pivot
/// has a zero column below it to rounding.
#[must_use]
pub fn is_positive_semidefinite<T: Scalar>(p: &M3<T>) -> bool {
    let tolerance = lit::<T>(64.0) * T::epsilon();
    let mut a = *p;
    for k in 0..3 {
        let d = a[k][k];
        if d < -tolerance * p[k][k].abs() || d.is_nan() {
            return false;
        }
        for i in k + 1..3 {
            if d <= T::zero() {
                // A zero pivot: what remains of its column must vanish.
                if a[k][i].abs() > tolerance * (p[i][i].abs() * p[k][k].abs()).sqrt() {
                    return false;
                }
                continue;
            }
            let l = a[k][i] / d;
            let pivot_column = a[k];
            for (j, column) in a.iter_mut().enumerate().take(i + 1).skip(k + 1) {
                column[i] = column[i] - l * pivot_column[j];
            }
        }
    }
    true
}

/// Davenport's q-method: the unit eigenvector of K's largest eigenvalue,
/// with the gap to the next (0 when the optimum is not unique).
#[must_use]
pub fn q_method<T: Scalar>(b: &M3<T>) -> (Q4<T>, T) {
    let (values, vectors) = super::eigen::symmetric_eigen(&super::eigen::trace_form(b));
    let mut order = [0, 1, 2, 3];
    order.sort_unstable_by(|&x, &y| {
        values[y]
            .partial_cmp(&values[x])
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    let q = vectors[order[0]];
    let n = quaternion::dot4(&q, &q).sqrt();
    (q.map(|x| x / n), values[order[0]] - values[order[1]])
}

/// One Newton step on SO(3) for tr(Eᵀ B), from the unit `q`: with
/// E = E(q) · e^{θ̃} and M = E(q)ᵀ B, tr(Eᵀ B) ≈ tr M − θ̄·m̄ + ½ θ̄ᵀ H θ̄,
/// m̄ = (M₂₃ − M₃₂, M₃₁ − M₁₃, M₁₂ − M₂₁), H = ½(M + Mᵀ) − tr M · I, so
/// θ̄ = H⁻¹ m̄, and q ⊗ (1, θ̄/2) normalised. From an answer already
/// within rounding of the optimum it removes the rounding an eigensolver
/// or a Gibbs vector leaves; `q` itself where H is singular.
#[must_use]
pub fn polish<T: Scalar>(q: &Q4<T>, b: &M3<T>) -> Q4<T> {
    let e = quaternion::to_matrix(q);
    let m = matrix::mul(&matrix::transpose(e), b);
    let x = |i: usize, j: usize| m[j][i];
    let gradient = [x(1, 2) - x(2, 1), x(2, 0) - x(0, 2), x(0, 1) - x(1, 0)];
    let t = matrix::trace(&m);
    let mut h = matrix::symmetric_part(&m);
    for (i, column) in h.iter_mut().enumerate() {
        column[i] = column[i] - t;
    }
    let Some(inverse) = matrix::try_inverse(&h) else {
        return *q;
    };
    let theta = matrix::mul_vec(&inverse, &gradient);
    if !vector::is_finite(&theta) || vector::norm(&theta) > lit(1e-3) {
        return *q;
    }
    let half = lit::<T>(0.5);
    let step = [T::one(), theta[0] * half, theta[1] * half, theta[2] * half];
    let p = quaternion::hamilton(q, &step);
    let n = quaternion::dot4(&p, &p).sqrt();
    p.map(|v| v / n)
}

/// q̲ K q = tr(E(q)ᵀ B) for K = [`trace_form`](super::eigen::trace_form)(B):
/// the value a unit q reaches, K's largest eigenvalue at the optimum.
#[must_use]
pub fn trace_value<T: Scalar>(k: &super::eigen::K4<T>, q: &Q4<T>) -> T {
    let kq: Q4<T> = core::array::from_fn(|i| (0..4).fold(T::zero(), |s, j| s + k[i][j] * q[j]));
    quaternion::dot4(q, &kq)
}

/// QUEST (Shuster and Oh, "Three-axis attitude determination from vector
/// observations", J. Guidance 4(1), 1981): λ_max by Newton's method on
/// K's characteristic polynomial from λ = Σ wᵢ, then the Gibbs vector
/// ȳ = [(λ + σ) I − S]⁻¹ z̄ and q = (1, ȳ)/√(1 + ȳ²). Near 180°, where
/// ȳ grows without bound, the method of sequential rotations: the problem
/// is solved for the references turned by π about ē_1, ē_2 or ē_3 (the
/// one that keeps q0 largest) and the turn taken back off.
#[must_use]
pub fn quest<T: Scalar>(b: &M3<T>, weight_sum: T) -> Q4<T> {
    // The value each candidate reaches, q̲ K q = tr(E(q)ᵀ B), rules out
    // one the Gibbs formula got wrong (it gives the identity whenever the
    // turned B is symmetric, optimal or not): only candidates within
    // rounding of λ_max compete, and among them the best conditioned (the
    // largest |q0| of its own problem) wins. The value alone cannot choose:
    // it is quadratic in the error, blind to 10⁻⁸ rad.
    let k = super::eigen::trace_form(b);
    let value = |q: &Q4<T>| trace_value(&k, q);
    let mut candidates: [Option<(T, T, Q4<T>)>; 4] = [None; 4];
    let mut lambda_max = T::nan();
    for axis in 0..4 {
        // Turning every reference by π about ē_axis is B ↦ R(π) B: the
        // rows other than the axis's change sign.
        let mut turned = *b;
        if axis > 0 {
            for column in turned.iter_mut() {
                for (i, x) in column.iter_mut().enumerate() {
                    if i != axis - 1 {
                        *x = -*x;
                    }
                }
            }
        }
        let (q, conditioning, lambda) = quest_unrotated(&turned, weight_sum);
        if axis == 0 {
            lambda_max = lambda;
        }
        // The solution for R(π)B is R(π)E, so E's parameters are
        // (0, −ē_axis) ⊗ those found.
        let q = if axis == 0 {
            q
        } else {
            let mut turn = [T::zero(); 4];
            turn[axis] = -T::one();
            quaternion::hamilton(&turn, &q)
        };
        candidates[axis] = Some((value(&q), conditioning, q));
        // Far from 180° the plain solution is well conditioned.
        if axis == 0 && conditioning > lit(0.1) {
            break;
        }
    }
    let floor = lambda_max - lit::<T>(64.0) * T::epsilon() * weight_sum;
    let mut best: Option<(T, Q4<T>)> = None;
    for (v, conditioning, q) in candidates.into_iter().flatten() {
        if v >= floor && best.is_none_or(|(c, _)| conditioning > c) {
            best = Some((conditioning, q));
        }
    }
    match best {
        Some((_, q)) => q,
        // No candidate reached λ_max (B degenerate beyond what the callers
        // refuse): the eigenvector itself.
        None => q_method(b).0,
    }
}

/// QUEST without sequential rotations: its answer, |q0| of it (how far
/// from the 180° singularity), and λ_max.
fn quest_unrotated<T: Scalar>(b: &M3<T>, weight_sum: T) -> (Q4<T>, T, T) {
    let e = |i: usize, j: usize| b[j][i];
    let sigma = e(0, 0) + e(1, 1) + e(2, 2);
    let s: M3<T> = matrix::add(*b, matrix::transpose(*b));
    let z = [e(1, 2) - e(2, 1), e(2, 0) - e(0, 2), e(0, 1) - e(1, 0)];
    // The characteristic equation of K, in Shuster's form:
    // (λ² − a)(λ² − b) − cλ + c σ − d = 0, with
    // a = σ² − κ, b = σ² + z̄·z̄, c = Δ + z̄ᵀ S z̄, d = z̄ᵀ S² z̄,
    // κ = tr adj S, Δ = det S.
    let adj = matrix::adjugate(&s);
    let kappa = matrix::trace(&adj);
    let delta = matrix::det(&s);
    let sz = matrix::mul_vec(&s, &z);
    let zz = vector::dot(&z, &z);
    let a = sigma * sigma - kappa;
    let bb = sigma * sigma + zz;
    let c = delta + vector::dot(&z, &sz);
    let d = vector::dot(&sz, &sz);
    let f = |l: T| (l * l - a) * (l * l - bb) - c * l + c * sigma - d;
    let df = |l: T| lit::<T>(2.0) * l * (lit::<T>(2.0) * l * l - a - bb) - c;
    let mut lambda = weight_sum;
    for _ in 0..20 {
        let step = f(lambda) / df(lambda);
        if !step.is_finite() {
            break;
        }
        lambda = lambda - step;
        if step.abs() <= T::epsilon() * weight_sum {
            break;
        }
    }
    // (λ + σ) I − S, and its solution by the adjugate (no division until
    // the end): ȳ = −adj(M) z̄ / det M, q ∝ (det M, −adj(M) z̄).
    let mut m = matrix::neg(s);
    for (i, column) in m.iter_mut().enumerate() {
        column[i] = column[i] + lambda + sigma;
    }
    // K q = λ q for K = [[σ, −z̄ᵀ], [−z̄, S − σI]] (the form of
    // `davenport`): [(λ + σ) I − S] q̄ = −z̄ q0.
    let y = matrix::mul_vec(&matrix::adjugate(&m), &z);
    let q = [matrix::det(&m), -y[0], -y[1], -y[2]];
    let n = quaternion::dot4(&q, &q).sqrt();
    let q = q.map(|x| x / n);
    (q, q[0].abs(), lambda)
}

/// The rotation maximising tr(Eᵀ B) by the SVD of B (Markley, "Attitude
/// determination using vector observations and the singular value
/// decomposition", J. Astronaut. Sci. 36(3), 1988): B = U Σ Vᵀ,
/// E = U diag(1, 1, det U det V) Vᵀ, and σ₂ + det U det V σ₃, which is 0
/// when the optimum is not unique.
///
/// The SVD is one-sided Jacobi (Hestenes): V orthogonalises the columns
/// of B V = [σ₁u₁ σ₂u₂ σ₃u₃]. Only u₁ and u₂ are needed, and since
/// U diag(1, 1, det U det V) = [u₁ u₂ det V (u₁ × u₂)], the result is
/// E = u₁v₁ᵀ + u₂v₂ᵀ + det V (u₁ × u₂) v₃ᵀ, orthonormal however small σ₂
/// and σ₃ are.
#[must_use]
pub fn svd_method<T: Scalar>(b: &M3<T>) -> (M3<T>, T) {
    let (a, v) = jacobi_columns(b);
    let sigma = [0, 1, 2].map(|k| vector::norm(&a[k]));
    let u0 = vector::try_normalize(a[0]).unwrap_or([T::one(), T::zero(), T::zero()]);
    // u₂ ⊥ u₁ by construction to rounding; taken off again, and replaced
    // by a perpendicular when σ₂ is below the rounding of σ₁.
    let along = vector::scale(u0, vector::dot(&a[1], &u0));
    let u1 = if sigma[1] > T::epsilon() * sigma[0] {
        vector::try_normalize(vector::sub(a[1], along)).unwrap_or_else(|_| perpendicular(&u0))
    } else {
        perpendicular(&u0)
    };
    let u2 = vector::cross(&u0, &u1);
    let det_v = matrix::det(&v);
    // det U: the sign of the third column of B V along u₁ × u₂.
    let det_u = if vector::dot(&a[2], &u2) < T::zero() {
        -T::one()
    } else {
        T::one()
    };
    let third = vector::scale(u2, det_v.signum());
    let mut e = [[T::zero(); 3]; 3];
    for (u, k) in [(u0, 0), (u1, 1), (third, 2)] {
        for (j, column) in e.iter_mut().enumerate() {
            for (i, x) in column.iter_mut().enumerate() {
                *x = *x + u[i] * v[k][j];
            }
        }
    }
    (e, sigma[1] + det_u * det_v.signum() * sigma[2])
}

/// The columns of B V, ordered by their norms (largest first), and V (by
/// columns), from one-sided Jacobi rotations.
fn jacobi_columns<T: Scalar>(b: &M3<T>) -> (M3<T>, M3<T>) {
    let mut a = *b;
    let mut v = matrix::identity::<T>();
    for _ in 0..60 {
        let mut rotated = false;
        for p in 0..3 {
            for q in p + 1..3 {
                let alpha = vector::dot(&a[p], &a[p]);
                let beta = vector::dot(&a[q], &a[q]);
                let gamma = vector::dot(&a[p], &a[q]);
                if gamma == T::zero() || gamma.abs() <= T::epsilon() * (alpha * beta).sqrt() {
                    continue;
                }
                rotated = true;
                let zeta = (beta - alpha) / (lit::<T>(2.0) * gamma);
                let t = zeta.signum() / (zeta.abs() + (T::one() + zeta * zeta).sqrt());
                let c = T::one() / (T::one() + t * t).sqrt();
                let s = c * t;
                let rotate = |x: &mut M3<T>| {
                    let (cp, cq) = (x[p], x[q]);
                    x[p] = core::array::from_fn(|i| c * cp[i] - s * cq[i]);
                    x[q] = core::array::from_fn(|i| s * cp[i] + c * cq[i]);
                };
                rotate(&mut a);
                rotate(&mut v);
            }
        }
        if !rotated {
            break;
        }
    }
    let norms = [0, 1, 2].map(|k| vector::dot(&a[k], &a[k]));
    let mut order = [0, 1, 2];
    order.sort_unstable_by(|&x, &y| {
        norms[y]
            .partial_cmp(&norms[x])
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    (order.map(|k| a[k]), order.map(|k| v[k]))
}

/// A unit vector perpendicular to the unit `a`: a × ē_k for the axis k
/// along which `a` is smallest, normalised.
#[must_use]
pub fn perpendicular<T: Scalar>(a: &V3<T>) -> V3<T> {
    let mut k = 0;
    for i in 1..3 {
        if a[i].abs() < a[k].abs() {
            k = i;
        }
    }
    let mut e = [T::zero(); 3];
    e[k] = T::one();
    vector::try_normalize(vector::cross(a, &e)).unwrap_or(e)
}

/// TRIAD (Black 1964; Shuster and Oh 1981): the frame of the first pair and
/// the normal to both, in each base: E = [t̄₁ t̄₂ t̄₃]_n [t̄₁ t̄₂ t̄₃]_bᵀ with
/// t̄₁ = r̄₁, t̄₂ = r̄₁ × r̄₂ / |r̄₁ × r̄₂|, t̄₃ = t̄₁ × t̄₂. The first pair is
/// matched exactly.
#[must_use]
pub fn triad<T: Scalar>(r: [V3<T>; 2], b: [V3<T>; 2]) -> Option<M3<T>> {
    let frame = |x: [V3<T>; 2]| -> Option<M3<T>> {
        let t1 = x[0];
        // The compensated cross product: for nearly parallel directions the
        // plain one is off by ε absolute, and t̄₂ would not be ⊥ t̄₁.
        let t2 = vector::try_normalize(compensated::cross(&x[0], &x[1])).ok()?;
        Some([t1, t2, vector::cross(&t1, &t2)])
    };
    let (n, m) = (frame(r)?, frame(b)?);
    Some(matrix::mul(&n, &matrix::transpose(m)))
}

/// The shortest rotation taking the unit `a` to the unit `b`: about
/// a × b through the angle between them, as Euler parameters
/// q ∝ (1 + a·b, a × b), and for opposite directions (1 + a·b = 0, where
/// the axis is any perpendicular of a) about the perpendicular of a along
/// its smallest component, through π.
#[must_use]
pub fn between<T: Scalar>(a: &V3<T>, b: &V3<T>) -> Q4<T> {
    let x = compensated::cross(a, b);
    // 1 + a·b loses its digits near −1; |a + b| and |a − b| do not: the
    // half-angle form (cos ϑ/2, sin ϑ/2 n̂) from them.
    let plus = vector::norm(&vector::add(*a, *b));
    let minus = vector::norm(&vector::sub(*a, *b));
    // cos(ϑ/2) = |a + b|/2, sin(ϑ/2) = |a − b|/2 for unit a, b. Where
    // a × b is zero in floating point, a and b are parallel or opposite to
    // rounding (opposite exactly when a + b = 0): any axis perpendicular
    // to a then serves, and the half-angle form still gives the turn,
    // about none for parallel ones and about π for opposite ones.
    let n = vector::try_normalize(x).unwrap_or_else(|_| perpendicular(a));
    let half = lit::<T>(0.5);
    let s = minus * half;
    [plus * half, s * n[0], s * n[1], s * n[2]]
}
