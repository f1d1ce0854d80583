//! The distance between two rotations and the geodesic between them.

use crate::mat3::{self, M3};
use crate::{Rotation, Scalar};

impl<S, T: Scalar> Rotation<S, T> {
    /// The angle of the rotation that takes `self` to `other`: the angle of
    /// R̄₁ · R̄₀ᵀ, in [0, π]. It is the geodesic distance between the two on
    /// the rotation group, and 0 only when they are equal.
    #[must_use]
    pub fn angle_to(self, other: Self) -> T {
        // The columns of R̄₁ · R̄₀ᵀ are the rows of R̄₀ · R̄₁ᵀ.
        super::quaternion_kernel::axis_angle(&mat3::mul(
            &mat3::transposed(self.columns),
            &other.columns,
        ))
        .1
    }

    /// The rotation a fraction `t` of the way from `self` (t = 0) to `other`
    /// (t = 1) along the geodesic: R̄(t) = e^{t·log(R̄₁·R̄₀ᵀ)} · R̄₀, turning at
    /// a constant rate about a fixed axis (spherical linear interpolation).
    /// Values of `t` outside [0, 1] extrapolate along the same geodesic.
    ///
    /// When the two rotations are a half turn apart there are two shortest
    /// paths; which is taken is not specified.
    #[must_use]
    pub fn slerp(self, other: Self, t: T) -> Self {
        Self::from_data(mat3::transposed(slerp(
            &mat3::transposed(self.columns),
            &mat3::transposed(other.columns),
            t,
        )))
    }
}

/// [`Rotation::slerp`] on the rows: e^{t·log(R̄₁·R̄₀ᵀ)} · R̄₀, computed with
/// the untagged `Rotation<()>`, once for each scalar type.
fn slerp<T: Scalar>(from: &M3<T>, to: &M3<T>, t: T) -> M3<T> {
    let (from, to) = (
        Rotation::<(), T>::from_rows_unchecked(*from),
        Rotation::<(), T>::from_rows_unchecked(*to),
    );
    let step = (to * from.transpose()).log();
    (Rotation::exp(step * t) * from).to_rows()
}
