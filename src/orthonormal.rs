//! The checks that make a matrix a transformation E^s_r or a rotation R̄:
//! finite, orthonormal (1.12), (1.15), of determinant +1; and the repair of a
//! matrix that has drifted from them.

pub use crate::kernel::error::RotationMatrixError;
use crate::scalar::Scalar;

/// The default tolerance of [`Transform::try_from_rows`](crate::Transform::try_from_rows)
/// and [`Rotation::try_from_rows`](crate::Rotation::try_from_rows), in
/// multiples of the scalar's machine epsilon ε.
///
/// A matrix passes when every element of E·Eᵀ − I is within
/// `TOLERANCE_IN_EPSILON · ε` (2.8 × 10⁻¹⁴ for `f64`, 1.5 × 10⁻⁵ for `f32`)
/// and its determinant is within twice that of +1.
///
/// Rounding grows with every product, like a random walk:
/// `tests/transformations.rs` holds every product of n ≤ 200 random
/// rotations within (12√n + 4) ε, in `f32` and in `f64`, and every product
/// of up to 50 passes this check (over its 1,000 chains, the worst f64
/// product of 50 measured 42 ε and of 200, 83 ε). Longer chains, and a
/// matrix read from six-decimal text, want
/// [`try_orthonormalize`](crate::Transform::try_orthonormalize).
pub const TOLERANCE_IN_EPSILON: u32 = crate::kernel::scalar::TOLERANCE_IN_EPSILON;

/// The default tolerance [`TOLERANCE_IN_EPSILON`] · ε in the scalar type `T`.
#[must_use]
pub fn default_tolerance<T: Scalar>() -> T {
    crate::kernel::scalar::default_tolerance()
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
                Self::from_data($crate::kernel::matrix::from_rows(rows))
            }

            /// The rows `[[E11, E12, E13], [E21, ..], [E31, ..]]`.
            #[must_use]
            #[inline]
            pub fn to_rows(self) -> [[T; 3]; 3] {
                $crate::kernel::matrix::to_rows(self.columns)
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
                match $crate::kernel::orthonormal::check(
                    &$crate::kernel::matrix::from_rows(rows),
                    tolerance,
                ) {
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
            /// however far from orthonormal, at any scale and with the same
            /// answer at every power-of-two scale (10³⁰⁰ · E as well as
            /// diag(1, 1, 10⁻²⁰)); the result passes `try_from_rows`. A
            /// matrix so ill-conditioned that the iteration cannot keep its
            /// orientation (σ_min/σ_max near ε or below) gets the rotation
            /// that maximises tr(Qᵀ M) instead, from the quaternion
            /// eigenvector (Horn 1987; Bar-Itzhack 2000): the same polar
            /// factor, which always comes out a rotation.
            ///
            /// The result is the polar factor of a matrix within 8 ε ‖M‖_F
            /// of M: H = Qᵀ M is symmetric and positive semi-definite to
            /// that (measured 1.57 ε ‖M‖_F, against a double-double
            /// polar factor in `support/src/contracts.rs`). Every inverse
            /// in the iteration is formed from compensated 2×2 minors, so
            /// that two nearly parallel columns do not tilt it. Hence a
            /// direction in which M is well determined (σ₁ ≫ σ₂) is kept to
            /// a few ε whatever σ₂ and σ₃; and since the polar factor of
            /// M = U diag(σ₁, σ₂, σ₃) Vᵀ is determined to about
            /// ε σ₁/(σ₂ + σ₃) (Higham 2008, "Functions of Matrices", 8.1),
            /// every element is within 8 ε (1 + σ₁/(σ₂ + σ₃)) of it
            /// (measured at 0.057 of that).
            ///
            /// # Errors
            /// [`NotFinite`](crate::RotationMatrixError::NotFinite) for a NaN
            /// or infinite element, [`Degenerate`](crate::RotationMatrixError::Degenerate)
            /// for a reflection or a matrix too nearly singular to have an
            /// orientation: det M within 8 ε of zero relative to the
            /// magnitudes of its six products, or, relative to the cube of
            /// its largest element, below the smallest normal number. No
            /// other error.
            pub fn try_orthonormalize(
                rows: [[T; 3]; 3],
            ) -> Result<Self, $crate::RotationMatrixError<T>> {
                match $crate::kernel::orthonormal::nearest_rotation(
                    &$crate::kernel::matrix::from_rows(rows),
                    $crate::orthonormal::default_tolerance(),
                ) {
                    Ok(columns) => Ok(Self::from_data(columns)),
                    Err(e) => Err(e),
                }
            }

            /// True when every element is finite: false only for a matrix
            /// built from NaN or infinite input (an attitude step given a
            /// NaN ω̄, say), never for one that passed a check.
            #[must_use]
            pub fn is_finite(self) -> bool {
                $crate::kernel::matrix::is_finite(&self.columns)
            }

            /// max |(E·Eᵀ − I)_ij|: how far the matrix has drifted from
            /// orthonormal (0 up to rounding for an exact rotation).
            #[must_use]
            pub fn orthonormality_error(self) -> T {
                $crate::kernel::orthonormal::orthonormality_error(&self.columns)
            }

            /// The determinant (+1 up to rounding).
            #[must_use]
            #[inline]
            pub fn determinant(self) -> T {
                $crate::kernel::matrix::det(&self.columns)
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
