//! The distance between two rotations and the geodesic between them.

use crate::kernel::rotation;
use crate::{Rotation, Scalar};

impl<S, T: Scalar> Rotation<S, T> {
    /// The angle of the rotation that takes `self` to `other`: the angle of
    /// R̄₁ · R̄₀ᵀ, in [0, π]. It is the geodesic distance between the two on
    /// the rotation group, and 0 only when they are equal.
    #[must_use]
    pub fn angle_to(self, other: Self) -> T {
        rotation::angle_to(&self.columns, &other.columns)
    }

    /// The rotation a fraction `t` of the way from `self` (t = 0) to `other`
    /// (t = 1) along the geodesic: R̄(t) = e^{t·log(R̄₁·R̄₀ᵀ)} · R̄₀, turning at
    /// a constant rate about a fixed axis (spherical linear interpolation).
    /// Values of `t` outside [0, 1] extrapolate along the same geodesic.
    ///
    /// When the two rotations are a half turn apart there are two shortest
    /// paths; which is taken is not specified. A NaN or infinite t gives a
    /// NaN matrix, and so does a t whose product with the log overflows.
    #[must_use]
    pub fn slerp(self, other: Self, t: T) -> Self {
        Self::from_data(rotation::slerp(&self.columns, &other.columns, t))
    }
}
