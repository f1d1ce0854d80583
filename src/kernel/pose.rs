//! Rigid transformations on plain arrays: a rotation matrix by columns and
//! a translation, (E, ō), mapping p̄ to E·p̄ + ō.

use super::matrix::{self, M3};
use super::scalar::Scalar;
use super::vector::{self, V3};

/// E · p̄ + ō.
#[inline]
#[must_use]
pub fn apply<T: Scalar>(e: &M3<T>, origin: &V3<T>, p: &V3<T>) -> V3<T> {
    vector::add(matrix::mul_vec(e, p), *origin)
}

/// (E₁, ō₁) ∘ (E₂, ō₂) = (E₁E₂, E₁ō₂ + ō₁).
#[inline]
#[must_use]
pub fn compose<T: Scalar>(
    (e1, o1): (&M3<T>, &V3<T>),
    (e2, o2): (&M3<T>, &V3<T>),
) -> (M3<T>, V3<T>) {
    (matrix::mul(e1, e2), apply(e1, o1, o2))
}

/// (E, ō)⁻¹ = (Eᵀ, −Eᵀō).
#[inline]
#[must_use]
pub fn inverse<T: Scalar>(e: &M3<T>, origin: &V3<T>) -> (M3<T>, V3<T>) {
    (
        matrix::transpose(*e),
        vector::neg(matrix::transpose_mul_vec(e, origin)),
    )
}

/// The 4×4 homogeneous matrix [E ō; 0 1], by rows.
#[inline]
#[must_use]
pub fn to_homogeneous<T: Scalar>(e: &M3<T>, origin: &V3<T>) -> [[T; 4]; 4] {
    let rows = matrix::to_rows(*e);
    let (o, l) = (T::zero(), T::one());
    [
        [rows[0][0], rows[0][1], rows[0][2], origin[0]],
        [rows[1][0], rows[1][1], rows[1][2], origin[1]],
        [rows[2][0], rows[2][1], rows[2][2], origin[2]],
        [o, o, o, l],
    ]
}
