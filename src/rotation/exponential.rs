//! The exponential map R̄ = e^{ϑã} (2.6)–(2.8), its inverse, and
//! infinitesimal rotations (2.20)–(2.24).

use super::AxisAngleError;
use crate::kernel::{matrix, rotation};
use crate::{Column, Rotation, Scalar, Tensor};

impl<S, T: Scalar> Rotation<S, T> {
    /// The exponential map R̄ = e^{ϑã} (2.8) of the rotation vector ϑā:
    /// the rotation through ϑ = ‖ϑā‖ about ā.
    ///
    /// Closed form, exact down to tiny and zero angles: the zero vector gives
    /// the identity, a vector of length 10⁻³⁰⁰ gives I + ϑã to the last bit
    /// (a subnormal length to within 2⁻¹⁰⁷⁴, where ϑ/2 rounds), and nothing
    /// divides 0 by 0 or loses digits to 1 − cos ϑ. Every element is within
    /// 4 ε of the exact rotation for ‖ū‖ ≤ π, and within 4 ε (1 + ‖ū‖/π)
    /// beyond: there ϑ = ‖ū‖ itself is rounded, by up to half an ulp of ϑ,
    /// and the elements move with it (measured 2.73 ε and 2.13 ε (1 + ϑ/π)
    /// in `f64`, `tests/accuracy.rs`; 7.95 ε at ‖ū‖ = 11.35, a worst case
    /// kept in `tests/data/accuracy_worst_cases.txt`; up to ‖ū‖ = 10⁶, at
    /// most 0.83 of the bound, `tests/rotations.rs`).
    ///
    /// A vector with a NaN or infinite element, or one whose length ϑ
    /// overflows (elements near the largest finite number), gives a matrix
    /// of NaN; use [`try_exp`](Self::try_exp) for an error instead.
    ///
    /// ```
    /// use hassenpflug::{Column, Rotation};
    /// hassenpflug::frame! { pub S = "s"; }
    /// let tiny = Rotation::<S>::exp(Column::new(0.0, 0.0, 1e-300));
    /// assert_eq!(tiny.to_rows()[1][0], 1e-300);
    /// assert_eq!(tiny.log().to_array(), [0.0, 0.0, 1e-300]);
    /// ```
    #[must_use]
    pub fn exp(rotation_vector: Column<S, T>) -> Self {
        Self::from_data(rotation::exp(rotation_vector.components))
    }

    /// As [`exp`](Self::exp), with an error for a NaN or infinite element,
    /// or for a norm beyond the range of `T` (three elements near `T::MAX`).
    ///
    /// # Errors
    /// [`AxisAngleError::NonFiniteRotationVector`].
    pub fn try_exp(rotation_vector: Column<S, T>) -> Result<Self, AxisAngleError> {
        if rotation_vector.norm().is_finite() {
            Ok(Self::exp(rotation_vector))
        } else {
            Err(AxisAngleError::NonFiniteRotationVector)
        }
    }

    /// The rotation vector ϑā with ϑ ∈ [0, π]: the inverse of
    /// [`exp`](Self::exp), from [`axis_angle`](Self::axis_angle).
    ///
    /// Within 8 ε relative of the exact rotation vector, tiny angles and π
    /// included. At exactly π both ±πā are logarithms; which one you get is
    /// not specified.
    #[must_use]
    pub fn log(self) -> Column<S, T> {
        Column::from_data(rotation::log(&self.columns))
    }

    /// The series (2.7), I + ϑã + (ϑã)²/2! + … + (ϑã)ⁿ⁻¹/(n − 1)!, summed to
    /// `terms` terms: the paper's derivation of the exponential map, for
    /// teaching. It converges to [`exp`](Self::exp) for every angle, slowly
    /// for large ones, and is not exactly orthonormal when truncated; use
    /// `exp` for computing.
    #[must_use]
    pub fn exp_series(rotation_vector: Column<S, T>, terms: u32) -> Tensor<S, S, T> {
        Tensor::from_data(matrix::exp_series(rotation_vector.as_array(), terms))
    }

    /// The first-order rotation ΔR̄ ≈ I + Δϑ ã (2.20) of a small rotation
    /// vector Δϑā. Its error against [`exp`](Self::exp) is ½Δϑ² and it is not
    /// orthonormal: it is the paper's argument that infinitesimal rotations
    /// add and commute (2.22)–(2.24), not a way to build a rotation.
    #[must_use]
    pub fn first_order(rotation_vector: Column<S, T>) -> Tensor<S, S, T> {
        Tensor::from_data(matrix::first_order(rotation_vector.as_array()))
    }
}
