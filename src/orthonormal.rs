//! The checks that make a matrix a transformation E^s_r or a rotation R̄:
//! finite, orthonormal (1.12), (1.15), of determinant +1; and the repair of a
//! matrix that has drifted from them.

use core::fmt;

use crate::mat3::{self, M3};
use crate::scalar::{lit, Scalar};

/// The default tolerance of [`Transform::try_from_rows`](crate::Transform::try_from_rows)
/// and [`Rotation::try_from_rows`](crate::Rotation::try_from_rows), in
/// multiples of the scalar's machine epsilon ε.
///
/// A matrix passes when every element of E·Eᵀ − I is within
/// `TOLERANCE_IN_EPSILON · ε` (2.8 × 10⁻¹⁴ for `f64`, 1.5 × 10⁻⁵ for `f32`)
/// and its determinant is within twice that of +1.
///
/// A single rotation built by this crate is within about 12 ε; rounding
/// grows with every product, and over 20,000 random chains the worst
/// product of 50 rotations measured 46 ε and of 200 rotations 112 ε
/// (`tests/transformations.rs`). Longer chains, and a matrix read from
/// six-decimal text, want [`orthonormalize`](crate::Transform::orthonormalize).
pub const TOLERANCE_IN_EPSILON: u32 = 128;

/// The default tolerance [`TOLERANCE_IN_EPSILON`] · ε in the scalar type `T`.
#[must_use]
pub fn default_tolerance<T: Scalar>() -> T {
    lit::<T>(f64::from(TOLERANCE_IN_EPSILON)) * T::epsilon()
}

/// Why a matrix is not a transformation E^s_r (or a rotation R̄).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum RotationMatrixError<T> {
    /// The element in `row`, `column` (from 0) is NaN or infinite.
    NotFinite {
        /// The row of the first offending element.
        row: usize,
        /// Its column.
        column: usize,
    },
    /// The rows are not orthonormal: the largest element of |E·Eᵀ − I| is
    /// `deviation`, more than `tolerance`.
    NotOrthonormal {
        /// max |(E·Eᵀ − I)_ij|.
        deviation: T,
        /// The largest deviation accepted.
        tolerance: T,
    },
    /// The rows are orthonormal but the determinant is not +1: −1 means the
    /// matrix is a reflection (a left-handed base).
    NotProper {
        /// det E.
        determinant: T,
        /// The largest |det E − 1| accepted.
        tolerance: T,
    },
    /// `orthonormalize` was given a matrix whose determinant is not
    /// positive beyond its own rounding error: a reflection (det < 0), or a
    /// matrix so nearly singular that rounding decides its orientation
    /// (or, relative to its largest element, below the smallest normal
    /// number).
    Degenerate {
        /// det M.
        determinant: T,
    },
}

impl<T: fmt::Display + fmt::LowerExp> fmt::Display for RotationMatrixError<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFinite { row, column } => write!(
                f,
                "not a rotation matrix: element ({row}, {column}) is NaN or infinite"
            ),
            Self::NotOrthonormal {
                deviation,
                tolerance,
            } => write!(
                f,
                "not a rotation matrix: rows not orthonormal, max |E·Eᵀ − I| = {deviation:e} \
                 exceeds the tolerance {tolerance:e}"
            ),
            Self::NotProper {
                determinant,
                tolerance,
            } => write!(
                f,
                "not a rotation matrix: determinant {determinant} is not +1 within {tolerance:e} \
                 (−1 is a reflection)"
            ),
            Self::Degenerate { determinant } => write!(
                f,
                "cannot orthonormalize: determinant {determinant:e} is not positive \
                 beyond its rounding error (a reflection, or too nearly singular)"
            ),
        }
    }
}

impl<T: fmt::Debug + fmt::Display + fmt::LowerExp> core::error::Error for RotationMatrixError<T> {}

/// max |(M·Mᵀ − I)_ij|: how far the rows of `m` are from orthonormal.
pub(crate) fn orthonormality_error<T: Scalar>(m: &M3<T>) -> T {
    let gram = mat3::mul(m, &mat3::transpose(m));
    let identity = mat3::identity::<T>();
    let mut worst = T::zero();
    for i in 0..3 {
        for j in 0..3 {
            let d = (gram[i][j] - identity[i][j]).abs();
            if not_within(d, worst) {
                worst = d;
            }
        }
    }
    worst
}

/// Checks that `m` is a rotation matrix within `tolerance`.
pub(crate) fn check<T: Scalar>(m: &M3<T>, tolerance: T) -> Result<(), RotationMatrixError<T>> {
    check_finite(m)?;
    let deviation = orthonormality_error(m);
    if not_within(deviation, tolerance) {
        return Err(RotationMatrixError::NotOrthonormal {
            deviation,
            tolerance,
        });
    }
    let determinant = mat3::det(m);
    let det_tolerance = tolerance + tolerance;
    if not_within((determinant - T::one()).abs(), det_tolerance) {
        return Err(RotationMatrixError::NotProper {
            determinant,
            tolerance: det_tolerance,
        });
    }
    Ok(())
}

/// The rotation nearest to `m` in the Frobenius norm: the orthogonal factor
/// of the polar decomposition m = Q·H, by Newton's iteration
/// Q ← ½(γQ + γ⁻¹Q⁻ᵀ) with Higham's scaling γ (Higham 1986, "Computing the
/// polar decomposition — with applications", SIAM J. Sci. Stat. Comput. 7).
pub(crate) fn nearest_rotation<T: Scalar>(m: &M3<T>) -> Result<M3<T>, RotationMatrixError<T>> {
    check_finite(m)?;
    let largest = mat3::largest_abs(m.iter().flatten());
    if largest == T::zero() {
        return Err(RotationMatrixError::Degenerate {
            determinant: T::zero(),
        });
    }
    // The polar factor does not depend on the scale. Far out of range,
    // divided by its largest element, so that no product below overflows or
    // underflows; in range, as it is, and so bit for bit as before.
    let start = if in_range(largest) {
        *m
    } else {
        mat3::map_m(*m, |x| x / largest)
    };
    if !clearly_positive(&start) {
        return Err(RotationMatrixError::Degenerate {
            determinant: mat3::det(m),
        });
    }
    let size = mat3::frobenius(&start);
    let half: T = lit(0.5);
    let mut q = mat3::map_m(start, |x| x / size);
    let mut scaling = true;
    for _ in 0..64 {
        if scaling {
            // γ·q below does not depend on q's scale; this keeps det q in
            // range when q is far from orthonormal (diag(1, 1, 10⁻³⁰⁰)).
            let largest = mat3::largest_abs(q.iter().flatten());
            if !in_range(largest) {
                q = mat3::map_m(q, |x| x / largest);
            }
        }
        let det = mat3::det(&q);
        let inverse_t = mat3::map_m(mat3::cofactor(&q), |c| c / det);
        let gamma = if scaling {
            (mat3::frobenius(&inverse_t) / mat3::frobenius(&q)).sqrt()
        } else {
            T::one()
        };
        let next = mat3::zip_m(q, inverse_t, |a, b| half * (gamma * a + b / gamma));
        let step = mat3::frobenius(&mat3::zip_m(next, q, |a, b| a - b));
        q = next;
        if step < lit(1e-2) {
            scaling = false;
        }
        // Quadratic convergence: a step this small means the next is at the
        // rounding level, so one more iteration finishes.
        if step <= T::epsilon().sqrt() * lit(1e-2) {
            let det = mat3::det(&q);
            let inverse_t = mat3::map_m(mat3::cofactor(&q), |c| c / det);
            q = mat3::zip_m(q, inverse_t, |a, b| half * (a + b));
            break;
        }
    }
    check(&q, default_tolerance())?;
    Ok(q)
}

/// Whether a product of three elements of at most `largest` stays well
/// inside the range: largest³ neither overflows nor comes near the
/// subnormals.
fn in_range<T: Scalar>(largest: T) -> bool {
    let sixteen: T = lit(16.0);
    largest < T::max_value().cbrt() / sixteen && largest > T::min_positive_value().cbrt() * sixteen
}

/// Whether det m is positive beyond its own rounding error. The
/// determinant m₁ · (m₂ × m₃) is a sum of six products of three elements;
/// each is rounded a few times, so the computed sum is within about
/// 5u = 2.5 ε of the exact one times the sum of the products' magnitudes
/// (Higham 2002, "Accuracy and Stability of Numerical Algorithms", 3.1).
/// Below 8 ε times that sum the sign is noise: the matrix is so nearly
/// singular that rounding decides its orientation. Relative to its largest
/// element L, det m must also be at least the smallest normal number
/// (det m ≥ MIN_POSITIVE · L³), which keeps the iteration's inverse finite.
fn clearly_positive<T: Scalar>(m: &M3<T>) -> bool {
    let determinant = mat3::det(m);
    let a = mat3::map_m(*m, T::abs);
    let magnitude = a[0][0] * (a[1][1] * a[2][2] + a[1][2] * a[2][1])
        + a[0][1] * (a[1][2] * a[2][0] + a[1][0] * a[2][2])
        + a[0][2] * (a[1][0] * a[2][1] + a[1][1] * a[2][0]);
    let largest = mat3::largest_abs(m.iter().flatten());
    determinant > lit::<T>(8.0) * T::epsilon() * magnitude
        && determinant >= T::min_positive_value() * largest * largest * largest
}

/// True when `x > limit` or either is NaN: a NaN never passes a check.
fn not_within<T: PartialOrd>(x: T, limit: T) -> bool {
    !matches!(
        x.partial_cmp(&limit),
        Some(core::cmp::Ordering::Less | core::cmp::Ordering::Equal)
    )
}

fn check_finite<T: Scalar>(m: &M3<T>) -> Result<(), RotationMatrixError<T>> {
    for (row, r) in m.iter().enumerate() {
        if let Some(column) = r.iter().position(|x| !x.is_finite()) {
            return Err(RotationMatrixError::NotFinite { row, column });
        }
    }
    Ok(())
}

/// The checked and unchecked constructors, and the accessors, shared by
/// [`Transform`](crate::Transform) and [`Rotation`](crate::Rotation).
macro_rules! rotation_matrix_api {
    ($ty:ident < $($tag:ident),+ >, $symbol:literal) => {
        impl<$($tag,)+ T: Copy> $ty<$($tag,)+ T> {
            #[doc = concat!("The matrix ", $symbol, " with the given rows, taken on trust.")]
            ///
            /// For rows you have just computed from a rotation (a product of
            /// rotations, a formula that is orthonormal by construction). The
            /// rows are not checked: a matrix that is not a rotation makes
            /// every later result wrong. Prefer `try_from_rows`.
            #[must_use]
            #[inline]
            pub const fn from_rows_unchecked(rows: [[T; 3]; 3]) -> Self {
                Self::from_data($crate::mat3::transposed(rows))
            }

            /// The matrix with the given stored columns, taken on trust.
            #[inline]
            pub(crate) const fn from_data(columns: [[T; 3]; 3]) -> Self {
                Self {
                    columns,
                    bases: core::marker::PhantomData,
                }
            }

            /// The rows `[[E11, E12, E13], [E21, ..], [E31, ..]]`.
            #[must_use]
            #[inline]
            pub fn to_rows(self) -> [[T; 3]; 3] {
                $crate::mat3::transposed(self.columns)
            }
        }

        impl<$($tag,)+ T: $crate::Scalar> $ty<$($tag,)+ T> {
            #[doc = concat!("The matrix ", $symbol, " with the given rows, if they form a rotation.")]
            ///
            /// Checks, in every build profile, that every element is finite,
            /// that max |(E·Eᵀ − I)_ij| ≤ [`TOLERANCE_IN_EPSILON`](crate::TOLERANCE_IN_EPSILON) · ε
            /// and that |det E − 1| is within twice that.
            ///
            /// # Errors
            /// A [`RotationMatrixError`](crate::RotationMatrixError) that names
            /// the failed check and the amount by which it failed.
            pub fn try_from_rows(
                rows: [[T; 3]; 3],
            ) -> Result<Self, $crate::RotationMatrixError<T>> {
                Self::try_from_rows_within(rows, $crate::orthonormal::default_tolerance())
            }

            /// As `try_from_rows`, with your own `tolerance` on
            /// max |(E·Eᵀ − I)_ij| (and twice it on |det E − 1|).
            ///
            /// The tolerance is yours to choose well: a NaN one accepts
            /// nothing (every matrix is `NotOrthonormal`), and one of 1 or
            /// more accepts matrices that are no rotation (a reflection has
            /// |det E − 1| = 2). Rounding needs a few ε, text with n
            /// significant digits about 10⁻ⁿ.
            ///
            /// # Errors
            /// As `try_from_rows`.
            pub fn try_from_rows_within(
                rows: [[T; 3]; 3],
                tolerance: T,
            ) -> Result<Self, $crate::RotationMatrixError<T>> {
                match $crate::orthonormal::check(&rows, tolerance) {
                    Ok(()) => Ok(Self::from_rows_unchecked(rows)),
                    Err(e) => Err(e),
                }
            }

            #[doc = concat!("The rotation nearest to `rows`, as ", $symbol, ": the repair for a matrix that has drifted.")]
            ///
            /// The orthogonal factor Q of the polar decomposition M = Q·H
            /// (Newton's iteration with Higham's scaling), which minimises
            /// ‖Q − M‖ in the Frobenius norm. Any finite matrix whose
            /// determinant is positive beyond its rounding error is accepted,
            /// however far from orthonormal and at any scale
            /// (10³⁰⁰ · E as well as diag(1, 1, 10⁻²⁰)); the result passes
            /// `try_from_rows`.
            ///
            /// # Errors
            /// [`NotFinite`](crate::RotationMatrixError::NotFinite) for a NaN
            /// or infinite element, [`Degenerate`](crate::RotationMatrixError::Degenerate)
            /// for a reflection or a matrix too nearly singular to have an
            /// orientation (det M within 8 ε of zero relative to the
            /// magnitudes of its six products).
            pub fn orthonormalize(
                rows: [[T; 3]; 3],
            ) -> Result<Self, $crate::RotationMatrixError<T>> {
                match $crate::orthonormal::nearest_rotation(&rows) {
                    Ok(rows) => Ok(Self::from_rows_unchecked(rows)),
                    Err(e) => Err(e),
                }
            }

            /// True when every element is finite: false only for a matrix
            /// built from NaN or infinite input (an attitude step given a
            /// NaN ω̄, say), never for one that passed a check.
            #[must_use]
            pub fn is_finite(self) -> bool {
                $crate::impls::matrix::is_finite(&self.columns)
            }

            /// max |(E·Eᵀ − I)_ij|: how far the matrix has drifted from
            /// orthonormal (0 up to rounding for an exact rotation).
            #[must_use]
            pub fn orthonormality_error(self) -> T {
                $crate::orthonormal::orthonormality_error(&$crate::mat3::transposed(self.columns))
            }

            /// The determinant (+1 up to rounding).
            #[must_use]
            #[inline]
            pub fn determinant(self) -> T {
                $crate::mat3::det(&$crate::mat3::transposed(self.columns))
            }
        }

        impl<$($tag,)+ T> core::ops::Index<(usize, usize)> for $ty<$($tag,)+ T> {
            type Output = T;
            /// The element E_{i+1, j+1}.
            #[inline]
            fn index(&self, (i, j): (usize, usize)) -> &T {
                &self.columns[j][i]
            }
        }
    };
}
pub(crate) use rotation_matrix_api;
