//! The public errors of the crate, each defined once, here, free of frame
//! tags: the kernel returns them and the typed layer re-exports them where
//! its users look for them (`hassenpflug::NormalizeError`,
//! `hassenpflug::wahba::WahbaError`, ...). A wrapper error either prints
//! its cause or returns it from `source()`, never both, so that a reporter
//! walking the chain prints each message once.

use core::fmt;

/// Why a column could not be normalised to unit length.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum NormalizeError {
    /// Every element is zero: the column has no direction.
    Zero,
    /// An element is NaN or infinite.
    NotFinite,
}

impl fmt::Display for NormalizeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Zero => "cannot normalise a zero column: it has no direction",
            Self::NotFinite => "cannot normalise a column with a NaN or infinite element",
        })
    }
}

impl core::error::Error for NormalizeError {}

/// Why [`Column::try_normalize_slice`](crate::Column::try_normalize_slice) could not normalise every column.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct NormalizeSliceError {
    /// The first column that could not be normalised.
    pub index: usize,
    /// Why not.
    pub error: NormalizeError,
    /// How many columns could not be normalised, the first included. Each
    /// of them was copied to the output unchanged.
    pub refused: usize,
}

impl fmt::Display for NormalizeSliceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "column {} of the batch could not be normalised ({} column{} not normalised)",
            self.index,
            self.refused,
            if self.refused == 1 { "" } else { "s" }
        )
    }
}

impl core::error::Error for NormalizeSliceError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        Some(&self.error)
    }
}

/// Why an axis and an angle (or a rotation vector) do not make a rotation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum AxisAngleError {
    /// The axis is the zero column: it has no direction.
    ZeroAxis,
    /// An element of the axis is NaN or infinite.
    NonFiniteAxis,
    /// The angle is NaN or infinite.
    NonFiniteAngle,
    /// An element of the rotation vector is NaN or infinite, or its norm,
    /// the angle, is beyond the range of the scalar.
    NonFiniteRotationVector,
    /// The rate of the angle or of the axis is NaN or infinite, or (from an
    /// angular velocity, (3.18)–(3.20)) comes out beyond the range of the
    /// scalar.
    NonFiniteRate,
}

impl fmt::Display for AxisAngleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::ZeroAxis => "the rotation axis is zero: it has no direction",
            Self::NonFiniteAxis => "the rotation axis has a NaN or infinite element",
            Self::NonFiniteAngle => "the rotation angle is NaN or infinite",
            Self::NonFiniteRotationVector => {
                "the rotation vector has a NaN or infinite element or an infinite norm"
            }
            Self::NonFiniteRate => {
                "the rate of the angle or of the axis is NaN or infinite, or beyond the range"
            }
        })
    }
}

impl core::error::Error for AxisAngleError {}

impl AxisAngleError {
    /// The error of an axis that cannot be normalised.
    #[inline]
    pub(crate) fn of_axis(error: NormalizeError) -> Self {
        match error {
            NormalizeError::Zero => Self::ZeroAxis,
            NormalizeError::NotFinite => Self::NonFiniteAxis,
        }
    }
}

/// Why (3.20) cannot give the rate of the axis.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum AxisRateError<T> {
    /// The angle is within the singularity of (3.20) at ϑ = 0, ±2π:
    /// |sin(ϑ/2)| is below [`axis_rate_threshold`](crate::kinematics::axis_rate_threshold).
    Singular {
        /// The angle given.
        angle: T,
        /// |sin(ϑ/2)| must be at least this.
        threshold: T,
    },
    /// The axis or the angle is not usable.
    AxisAngle(AxisAngleError),
    /// The angular velocity has a NaN or infinite element.
    NonFiniteAngularVelocity,
}

impl<T: fmt::Display + fmt::LowerExp> fmt::Display for AxisRateError<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Singular { angle, threshold } => write!(
                f,
                "(3.20) is singular at angle {angle}: |sin(ϑ/2)| is below {threshold:e}, \
                 so the rate of the axis is undefined"
            ),
            Self::AxisAngle(_) => f.write_str("(3.20) cannot use the axis or the angle given"),
            Self::NonFiniteAngularVelocity => {
                f.write_str("the angular velocity has a NaN or infinite element")
            }
        }
    }
}

impl<T> From<AxisAngleError> for AxisRateError<T> {
    #[inline]
    fn from(error: AxisAngleError) -> Self {
        Self::AxisAngle(error)
    }
}

impl<T: fmt::Debug + fmt::Display + fmt::LowerExp> core::error::Error for AxisRateError<T> {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            Self::AxisAngle(e) => Some(e),
            _ => None,
        }
    }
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
    /// `try_orthonormalize` was given a matrix whose determinant is not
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
                 exceeds the tolerance {tolerance:e}; if it is a rotation written with a few \
                 decimals (four leave about 1e-4), `try_orthonormalize` gives the nearest rotation"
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

/// Why an array is not a set of Euler parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum EulerParametersError<T> {
    /// Component `index` (0 for q0) is NaN or infinite.
    NotFinite {
        /// The first offending component, in the order given.
        index: usize,
    },
    /// q0² + q̲·q̄ is not 1 within the tolerance (4.6).
    NotUnit {
        /// q0² + q̲·q̄ − 1.
        deviation: T,
        /// The largest |deviation| accepted.
        tolerance: T,
    },
    /// Every component is zero: there is nothing to normalise.
    Zero,
}

impl<T: fmt::Display + fmt::LowerExp> fmt::Display for EulerParametersError<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFinite { index } => {
                write!(f, "not Euler parameters: component {index} is NaN or infinite")
            }
            Self::NotUnit {
                deviation,
                tolerance,
            } => write!(
                f,
                "not Euler parameters: q0² + q̲·q̄ − 1 = {deviation:e} exceeds the tolerance {tolerance:e} (4.6); \
                 `EulerParameters::try_normalize_wxyz` gives the unit parameters along them"
            ),
            Self::Zero => f.write_str("cannot normalise Euler parameters that are all zero"),
        }
    }
}

impl<T: fmt::Debug + fmt::Display + fmt::LowerExp> core::error::Error for EulerParametersError<T> {}

/// Why a 4×4 matrix is not the homogeneous form of a pose.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum PoseError<T> {
    /// The element in `row`, `column` (from 0) is the first, by rows, that
    /// is NaN or infinite.
    NotFinite {
        /// Its row.
        row: usize,
        /// Its column.
        column: usize,
    },
    /// The bottom row is not [0 0 0 1]: `deviation` is the largest
    /// difference from it.
    BottomRow {
        /// max |row₄ − [0 0 0 1]|.
        deviation: T,
    },
    /// The upper-left 3×3 block is not a rotation; the cause says why.
    Rotation(RotationMatrixError<T>),
}

impl<T: fmt::Display + fmt::LowerExp> fmt::Display for PoseError<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFinite { row, column } => write!(
                f,
                "not a pose: element ({row}, {column}) is NaN or infinite"
            ),
            Self::BottomRow { deviation } => write!(
                f,
                "not a pose: the bottom row is {deviation:e} from [0 0 0 1]"
            ),
            Self::Rotation(_) => {
                f.write_str("not a pose: the upper-left 3×3 block is not a rotation")
            }
        }
    }
}

impl<T: fmt::Debug + fmt::Display + fmt::LowerExp + 'static> core::error::Error for PoseError<T> {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            Self::Rotation(e) => Some(e),
            _ => None,
        }
    }
}

/// Why a sequence or three angles are not Euler angles.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum EulerAnglesError {
    /// The axes at `position` and `position + 1` (from 0) are the same:
    /// two turns about one axis are one turn.
    RepeatedAxis {
        /// The first of the two.
        position: usize,
    },
    /// The angle at `index` (from 0) is NaN or infinite.
    NotFinite {
        /// Its index.
        index: usize,
    },
}

impl fmt::Display for EulerAnglesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::RepeatedAxis { position } => write!(
                f,
                "not an Euler-angle sequence: axes {position} and {} are the same",
                position + 1
            ),
            Self::NotFinite { index } => {
                write!(f, "not Euler angles: angle {index} is NaN or infinite")
            }
        }
    }
}

impl core::error::Error for EulerAnglesError {}

/// Why observations give no attitude (or an input is not one).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum WahbaError<T> {
    /// A direction is NaN, infinite or zero: `measured` says which of the
    /// two.
    Direction {
        /// True for the measured direction, false for the reference.
        measured: bool,
    },
    /// The weight is NaN, infinite, zero or negative.
    Weight(T),
    /// Fewer observations than the solver needs.
    TooFew {
        /// How many were given.
        given: usize,
        /// How many the solver needs.
        needed: usize,
    },
    /// Every direction lies along one line (within `sine`, the largest
    /// |b̄₀ × b̄ᵢ|, or of the references): the turn about it is free.
    Parallel {
        /// The largest sine between two of the directions.
        sine: T,
    },
    /// The optimum is not unique: the two largest eigenvalues of
    /// Davenport's K differ by `gap` only.
    NotUnique {
        /// λ₁ − λ₂.
        gap: T,
    },
}

impl<T: fmt::Display + fmt::LowerExp> fmt::Display for WahbaError<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Direction { measured } => write!(
                f,
                "not an observation: the {} direction is NaN, infinite or zero",
                if *measured { "measured" } else { "reference" }
            ),
            Self::Weight(w) => write!(f, "not an observation: weight {w} is not finite and positive"),
            Self::TooFew { given, needed } => write!(
                f,
                "no attitude: {given} observations, and it takes {needed} that are not parallel"
            ),
            Self::Parallel { sine } => write!(
                f,
                "no attitude: the directions lie along one line (largest sine between them {sine:e}), \
                 so the turn about it is free"
            ),
            Self::NotUnique { gap } => write!(
                f,
                "no unique attitude: the optimum is degenerate (eigenvalue gap {gap:e})"
            ),
        }
    }
}

impl<T: fmt::Debug + fmt::Display + fmt::LowerExp> core::error::Error for WahbaError<T> {}

/// Why a rigid motion has no twist over a time step
/// ([`Twist::try_from_motion`](crate::kinematics::Twist::try_from_motion)).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum TwistError<T> {
    /// The time step (given) is zero, NaN or infinite: no rate follows.
    TimeStep(T),
    /// An element of the motion is NaN or infinite.
    NotFinite,
}

impl<T: fmt::Display + fmt::LowerExp> fmt::Display for TwistError<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::TimeStep(dt) => {
                write!(f, "no twist: the time step {dt:e} is zero, NaN or infinite")
            }
            Self::NotFinite => f.write_str("no twist: the motion has a NaN or infinite element"),
        }
    }
}

impl<T: fmt::Debug + fmt::Display + fmt::LowerExp> core::error::Error for TwistError<T> {}
