//! Euler (symmetric) parameters: section 4.2 of the paper, (4.2)–(4.14).
//!
//! The unit quaternion (q0, q̄) of a transformation E^s_r, tagged with the
//! same two bases and composing the same way.

use core::fmt;

use crate::frame::Tags;
use crate::impls::tagged;
pub use crate::kernel::error::EulerParametersError;
use crate::kernel::quaternion as quaternion_kernel;
use crate::kinematics::AngularVelocity;
use crate::{AxisAngleError, Column, Frame, Notation, Rotation, Scalar, Transform};

/// The Euler parameters (q0, q̄) of the transformation E^s_r (4.2):
/// q0 = cos(ϑ/2), q̄ = sin(ϑ/2) ā, a unit quaternion with q0² + q̲·q̄ = 1
/// (4.6), scalar first as in the paper.
///
/// They compose like the transformations they stand for,
/// `EulerParameters<S, R> * EulerParameters<R, Q> = EulerParameters<S, Q>`
/// (the Hamilton product, matching E^s_r · E^r_q), and the conjugate (4.4)
/// is `EulerParameters<R, S>`.
///
/// **Component order.** Every constructor and accessor of four numbers
/// says its order in its name; none takes a bare array.
/// [`to_wxyz`](Self::to_wxyz) and [`try_from_wxyz`](Self::try_from_wxyz) are
/// `[q0, q1, q2, q3]`, scalar first, as the paper, Eigen's constructor and
/// Drake. glam, SciPy, ROS and nalgebra's storage are scalar last,
/// `[x, y, z, w]`: [`to_xyzw`](Self::to_xyzw) and
/// [`try_from_xyzw`](Self::try_from_xyzw).
///
/// **Sign.** (q0, q̄) and (−q0, −q̄) give the same E^s_r (4.7). The
/// constructors from a rotation (`identity`, `try_from_axis_angle`,
/// `try_exp`, `from_transform`) return the canonical one:
/// q0 > 0, or, for a half turn (q0 = 0), the first non-zero of q1, q2, q3
/// positive. `try_from_wxyz`, `try_from_xyzw` and `try_normalize_wxyz`/`_xyzw`
/// keep the sign you give them, and a product the sign it comes out with;
/// [`canonical`](Self::canonical) restores it.
///
/// ```
/// use hassenpflug::{Column, EulerParameters, Transform};
/// use core::f64::consts::FRAC_PI_2;
/// hassenpflug::frame! { pub S = "s"; pub R = "r"; }
/// let q = EulerParameters::<S, R>::try_from_axis_angle(Column::e3(), FRAC_PI_2)?;
/// let x_s = q.rotate(Column::<R>::e1()); // E^s_r · x̄^r
/// assert!((x_s - Column::e2()).norm() < 2.0 * f64::EPSILON);
/// let e_sr: Transform<S, R> = q.to_transform();
/// assert!((e_sr * Column::e1() - x_s).norm() < 2.0 * f64::EPSILON);
/// # Ok::<(), hassenpflug::AxisAngleError>(())
/// ```
pub struct EulerParameters<S, R, T = f64> {
    pub(crate) q: [T; 4],
    pub(crate) tags: Tags<(S, R)>,
}

/// The rate q̇ = (q̇0, q̇̄) of Euler parameters (4.13).
pub struct EulerParametersRate<S, R, T = f64> {
    q: [T; 4],
    tags: Tags<(S, R)>,
}

/// The scalar-first and scalar-last views of four components.
macro_rules! four_components {
    ($ty:ident) => {
        impl<S, R, T> $ty<S, R, T> {
            /// The components `[q0, q1, q2, q3]`, scalar first (`[w, x, y,
            /// z]`: the paper, nalgebra, Eigen's constructor).
            #[must_use]
            #[inline]
            pub fn to_wxyz(self) -> [T; 4] {
                self.q
            }

            /// The components `[q1, q2, q3, q0]`, scalar last (glam, SciPy,
            /// ROS `[x, y, z, w]`).
            #[must_use]
            #[inline]
            pub fn to_xyzw(self) -> [T; 4] {
                let [q0, q1, q2, q3] = self.q;
                [q1, q2, q3, q0]
            }
        }
    };
}

tagged!(EulerParameters<S, R>, q: [T; 4]);
tagged!(EulerParametersRate<S, R>, q: [T; 4]);
four_components!(EulerParameters);
four_components!(EulerParametersRate);

impl<S, R, T> EulerParameters<S, R, T> {
    /// The parameters `[q0, q1, q2, q3]` (scalar first, `[w, x, y, z]`),
    /// taken on trust as a unit quaternion.
    ///
    /// For values you have just computed as unit; prefer
    /// [`try_from_wxyz`](Self::try_from_wxyz).
    #[must_use]
    #[inline]
    pub const fn from_wxyz_unchecked(q: [T; 4]) -> Self {
        Self::from_data(q)
    }
}

impl<S, R, T> EulerParametersRate<S, R, T> {
    /// The rate `[q̇0, q̇1, q̇2, q̇3]`, scalar first.
    #[must_use]
    #[inline]
    pub const fn from_wxyz(q: [T; 4]) -> Self {
        Self::from_data(q)
    }
}

impl<S, R, T: Scalar> EulerParameters<S, R, T> {
    /// The default tolerance of [`try_from_wxyz`](Self::try_from_wxyz) on
    /// |q0² + q̲·q̄ − 1|: [`TOLERANCE_IN_EPSILON`](crate::TOLERANCE_IN_EPSILON) · ε.
    #[must_use]
    pub fn tolerance() -> T {
        crate::kernel::scalar::default_tolerance()
    }

    /// The parameters `[q0, q1, q2, q3]` (scalar first, `[w, x, y, z]`), if they are finite
    /// and of unit norm within [`tolerance`](Self::tolerance) (4.6). Within
    /// 4 ε of unit (parameters this crate made, a few products of them)
    /// they are kept bit for bit; farther, they are divided by their norm,
    /// since at 128 ε from unit their E^s_r (4.3) would be about four times
    /// as far from orthonormal, outside
    /// [`Transform::try_from_rows`](crate::Transform::try_from_rows)'
    /// tolerance. The sign is kept as given.
    ///
    /// # Errors
    /// [`EulerParametersError::NotFinite`] or [`EulerParametersError::NotUnit`].
    pub fn try_from_wxyz(q: [T; 4]) -> Result<Self, EulerParametersError<T>> {
        match quaternion_kernel::check_unit(&q) {
            Ok(()) => Ok(Self::from_data(quaternion_kernel::nearly_unit(q))),
            Err(e) => Err(e),
        }
    }

    /// As [`try_from_wxyz`](Self::try_from_wxyz) (normalised as it is), from
    /// the scalar-last order `[q1, q2, q3, q0]` (`[x, y, z, w]`: glam,
    /// SciPy, ROS, Eigen's `coeffs()`).
    ///
    /// # Errors
    /// As `try_from_wxyz`; `index` counts in the order given.
    pub fn try_from_xyzw(xyzw: [T; 4]) -> Result<Self, EulerParametersError<T>> {
        match quaternion_kernel::from_xyzw(xyzw) {
            Ok(q) => Ok(Self::from_data(quaternion_kernel::nearly_unit(q))),
            Err(e) => Err(e),
        }
    }

    /// The unit quaternion along `[q0, q1, q2, q3]` (scalar first), of any
    /// non-zero length: the repair for parameters that drifted off (4.6).
    /// The sign is kept, so that an integration that renormalises each
    /// step does not jump between q and −q.
    ///
    /// # Errors
    /// [`EulerParametersError::NotFinite`] or [`EulerParametersError::Zero`].
    pub fn try_normalize_wxyz(q: [T; 4]) -> Result<Self, EulerParametersError<T>> {
        match quaternion_kernel::normalize(q) {
            Ok(q) => Ok(Self::from_data(q)),
            Err(e) => Err(e),
        }
    }

    /// As [`try_normalize_wxyz`](Self::try_normalize_wxyz), from the
    /// scalar-last order `[q1, q2, q3, q0]` (`[x, y, z, w]`).
    ///
    /// # Errors
    /// As `try_normalize_wxyz`; `index` counts in the order given.
    pub fn try_normalize_xyzw(xyzw: [T; 4]) -> Result<Self, EulerParametersError<T>> {
        // Checked in the order given, so that `index` counts in it.
        if let Some(index) = xyzw.iter().position(|x| !x.is_finite()) {
            return Err(EulerParametersError::NotFinite { index });
        }
        let [x, y, z, w] = xyzw;
        match quaternion_kernel::normalize([w, x, y, z]) {
            Ok(q) => Ok(Self::from_data(q)),
            Err(e) => Err(e),
        }
    }

    /// True when every component is finite: false only for parameters made
    /// from NaN or infinite input (an attitude step given a NaN ω̄, say).
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.q.iter().all(|x| x.is_finite())
    }

    /// The identity, (1, 0̄): E^s_r = I.
    #[must_use]
    pub fn identity() -> Self {
        Self::from_wxyz_unchecked(quaternion_kernel::identity())
    }

    /// q0 = cos(ϑ/2), q̄ = sin(ϑ/2) ā (4.2): the parameters of E^s_r = R̄(ϑ, ā),
    /// canonical (q0 ≥ 0).
    ///
    /// # Errors
    /// As [`Rotation::try_from_axis_angle`]: a zero or non-finite axis, a
    /// non-finite angle.
    pub fn try_from_axis_angle(axis: Column<S, T>, angle: T) -> Result<Self, AxisAngleError> {
        match quaternion_kernel::from_axis_angle(axis.components, angle) {
            Ok(q) => Ok(Self::from_data(q)),
            Err(e) => Err(e),
        }
    }

    /// As [`try_from_axis_angle`](Self::try_from_axis_angle), the angle in
    /// degrees (converted once, x · π/180).
    ///
    /// # Errors
    /// As `try_from_axis_angle`.
    pub fn try_from_axis_angle_degrees(
        axis: Column<S, T>,
        degrees: T,
    ) -> Result<Self, AxisAngleError> {
        Self::try_from_axis_angle(axis, degrees.to_radians())
    }

    /// The parameters of e^{ũ} (2.8) for the rotation vector ū = ϑā:
    /// q0 = cos(ϑ/2), q̄ = (sin(ϑ/2) / ϑ) ū (4.2) with ϑ = ‖ū‖, canonical
    /// (q0 ≥ 0). The same rotation as [`Rotation::exp`], without the matrix;
    /// the zero vector gives the identity and a tiny one (ū/2 to the last
    /// bit) loses nothing. ‖q‖ is within 2 ε of 1 in `f64` and in `f32`
    /// (measured 1.50 ε in each over 10⁶ rotation vectors of lengths
    /// 10⁻³⁰ to 10³⁰, and 1.75 ε and 1.67 ε over the whole exponent range,
    /// `tests/contracts.rs`).
    ///
    /// One norm, one `sin_cos` and one division: cheaper than
    /// `try_from_axis_angle(ū, ū.norm())`, which normalises ū first.
    ///
    /// # Errors
    /// [`AxisAngleError::NonFiniteRotationVector`].
    ///
    /// ```
    /// use hassenpflug::{Column, EulerParameters};
    /// hassenpflug::frame! { pub S; pub R; }
    /// let half_turn = EulerParameters::<S, R>::try_exp(Column::new(0.0, 0.0, core::f64::consts::PI))?;
    /// assert!(half_turn.to_wxyz()[0].abs() < 1e-16);
    /// assert_eq!(half_turn.to_wxyz()[3], 1.0);
    /// # Ok::<(), hassenpflug::rotation::AxisAngleError>(())
    /// ```
    pub fn try_exp(rotation_vector: Column<S, T>) -> Result<Self, AxisAngleError> {
        match quaternion_kernel::from_rotation_vector(rotation_vector.components) {
            Ok(q) => Ok(Self::from_data(q)),
            Err(e) => Err(e),
        }
    }

    /// The parameters of E^s_r by the parameter selection of (4.8)–(4.11),
    /// the chosen column normalised as Markley (2008) does; canonical.
    ///
    /// (4.11) is garbled in the text conversion; the four columns used are
    /// 4q_i·(q0, q1, q2, q3) from (4.8) and (4.9), for an i whose
    /// 4q_i² (4q0² = 1 + E11 + E22 + E33, 4q1² = 1 + E11 − E22 − E33, and
    /// so on) is at least 1. Two comparisons of the diagonal find one (Day
    /// 2015), where the largest of the four would take three.
    /// Every component is within 3 ε of the exact parameters of a rotation
    /// (`tests/euler_parameters.rs`).
    #[must_use]
    pub fn from_transform(e: Transform<S, R, T>) -> Self {
        Self::from_data(quaternion_kernel::from_matrix_canonical(&e.columns))
    }

    /// E^s_r = I + 2q0 q̃ + 2 q̃·q̃ (4.3) of q/‖q‖, in the homogeneous element
    /// form of (4.5) over q·q: E_ii = (q0² + q_i² − q_j² − q_k²)/q·q,
    /// E_ij = 2(q_i q_j ∓ q0 q_k)/q·q. For unit q it is (4.5) as printed;
    /// for parameters of any norm it is the rotation they stand for, so
    /// parameters normalised in floating point lose nothing to their last
    /// bits: every element within 2.5 ε of exact (measured 1.65 ε in `f64`,
    /// 1.77 ε in `f32`, `tests/accuracy.rs`; SciPy's formulas on the same
    /// inputs 2.35 ε). "Any norm" is any whose square q·q is a normal
    /// number, 10⁻¹⁵⁴ < ‖q‖ < 10¹⁵⁴ in `f64` (10⁻¹⁹ < ‖q‖ < 10¹⁹ in `f32`),
    /// where the same bound holds (measured 2.03 ε and 1.95 ε over 10^±150
    /// and 10^±18, `parameters_of_any_norm_keep_the_bounds`); beyond, q·q
    /// underflows or overflows and the elements are not to be trusted.
    #[must_use]
    pub fn to_transform(self) -> Transform<S, R, T> {
        Transform::from_data(quaternion_kernel::to_matrix(&self.q))
    }

    /// The rotation R̄ = E^s_r (1.21) in base s, as [`Transform::to_rotation`].
    #[must_use]
    pub fn to_rotation(self) -> Rotation<S, T> {
        self.to_transform().to_rotation()
    }

    /// The conjugate (q0, −q̄): the parameters of E^r_s = E^s_r(q0, −q̄) (4.4).
    #[must_use]
    pub fn conjugate(self) -> EulerParameters<R, S, T> {
        EulerParameters::from_wxyz_unchecked(quaternion_kernel::conjugate(&self.q))
    }

    /// The inverse, which for unit parameters is the conjugate (4.4).
    #[must_use]
    pub fn inverse(self) -> EulerParameters<R, S, T> {
        self.conjugate()
    }

    /// The same rotation with the canonical sign (4.7): q0 > 0, or for a half
    /// turn the first non-zero of q1, q2, q3 positive.
    #[must_use]
    pub fn canonical(self) -> Self {
        Self::from_wxyz_unchecked(quaternion_kernel::canonical(self.q))
    }

    /// E^s_r · x̄^r: the matrix of [`to_transform`](Self::to_transform)
    /// applied to x̄^r, each element of the result within 3 ε ‖x̄^r‖ of
    /// exact for parameters of any norm whose square is a normal number, as
    /// for `to_transform` (measured 2.17 ε in `f64`, 2.23 ε in `f32`, and
    /// 2.35 ε and 2.10 ε at norms across that range; SciPy's `apply` on the
    /// same inputs 2.79 ε). The shorter
    /// x̄ + 2q0 (q̄ × x̄) + 2 q̄ × (q̄ × x̄) takes q·q = 1 and was within
    /// 4.95 ε only (`benches/README.md`, item 20).
    #[must_use]
    pub fn rotate(self, x: Column<R, T>) -> Column<S, T> {
        Column::from_data(quaternion_kernel::rotate(&self.q, &x.components))
    }

    /// q0² + q̲·q̄ − 1: how far the parameters have drifted from (4.6).
    #[must_use]
    pub fn norm_error(self) -> T {
        quaternion_kernel::norm_error(&self.q)
    }

    /// The angle ϑ ∈ [0, π] of the rotation, 2 atan2(‖q̄‖, |q0|).
    #[must_use]
    pub fn angle(self) -> T {
        quaternion_kernel::angle(&self.q)
    }

    /// The angle of the rotation that takes `self` to `other`, in [0, π].
    #[must_use]
    pub fn angle_to(self, other: Self) -> T {
        quaternion_kernel::angle_to(&self.q, &other.q)
    }

    /// The geodesic from `self` (t = 0) to `other` (t = 1), turning at a
    /// constant rate about a fixed axis: spherical linear interpolation of
    /// the parameters along the shorter arc (Shoemake 1985). A NaN or
    /// infinite t gives NaN parameters, as [`Rotation::slerp`] gives a NaN
    /// matrix; so does a t so far outside [0, 1] (beyond about 1/ε) that
    /// the two weights cancel, where no answer has any digits left.
    #[must_use]
    pub fn slerp(self, other: Self, t: T) -> Self {
        Self::from_wxyz_unchecked(quaternion_kernel::slerp(&self.q, &other.q, t))
    }

    /// q̇ = ½ [0, −ω̲_r; ω̄^r, −ω̃^r_r] · q (4.13), from the angular velocity
    /// of r relative to s in r.
    #[must_use]
    pub fn derivative_from_turning(
        self,
        omega: AngularVelocity<R, R, S, T>,
    ) -> EulerParametersRate<S, R, T> {
        self.rate(omega.to_array(), -T::one())
    }

    /// q̇ = ½ [0, −ω̲_s; ω̄^s, +ω̃^s_s] · q (4.13), from the angular velocity
    /// of r relative to s in s.
    #[must_use]
    pub fn derivative_from_reference(
        self,
        omega: AngularVelocity<S, R, S, T>,
    ) -> EulerParametersRate<S, R, T> {
        self.rate(omega.to_array(), T::one())
    }

    /// (4.13) with `sign` on the ω̃ term: −1 for ω̄^r, +1 for ω̄^s.
    fn rate(self, w: [T; 3], sign: T) -> EulerParametersRate<S, R, T> {
        EulerParametersRate::from_data(quaternion_kernel::rate(&self.q, &w, sign))
    }

    /// [q0 q̲] · [q̇0; q̇̄] (4.14): zero for a rate that keeps (4.6).
    #[must_use]
    pub fn constraint_rate(self, rate: EulerParametersRate<S, R, T>) -> T {
        quaternion_kernel::dot4(&self.q, &rate.q)
    }
}

/// Batches, as [`crate::batch`] describes.
impl<S, R, T: Scalar> EulerParameters<S, R, T> {
    /// x̄^s_i = E^s_r · x̄^r_i for every column of `input`, with E^s_r formed
    /// once from the parameters by (4.3) and then applied as a matrix. Each
    /// result has the same bits as `self.rotate(input[i])`.
    ///
    /// # Panics
    /// If the two slices differ in length.
    #[inline]
    #[track_caller]
    pub fn rotate_slice(&self, input: &[Column<R, T>], output: &mut [Column<S, T>]) {
        self.to_transform().apply_to_slice(input, output);
    }
}

impl<S, R, T: Scalar> Default for EulerParameters<S, R, T> {
    /// The identity (1, 0̄).
    fn default() -> Self {
        Self::identity()
    }
}

impl<S: Frame, R: Frame, T: fmt::Display> fmt::Display for EulerParameters<S, R, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.fmt_named(Self::SYMBOL, f)
    }
}

impl<S: Frame, R: Frame, T: fmt::Display> Notation for EulerParameters<S, R, T> {
    const SYMBOL: &'static str = "q";
    /// `q_sr = [q0, q1, q2, q3]`: the parameters of E^s_r.
    fn fmt_named(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{symbol}_{}{} = ", S::NAME, R::NAME)?;
        crate::notation::write_list(f, &self.q)
    }

    const LATEX_SYMBOL: &'static str = "q";
    /// `q_{sr} = \begin{bmatrix} q_0 \\ q_1 \\ q_2 \\ q_3 \end{bmatrix}`
    fn fmt_latex(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{symbol}_{{")?;
        crate::notation::write_latex_base(f, S::NAME)?;
        crate::notation::write_latex_base(f, R::NAME)?;
        f.write_str("}")?;
        crate::notation::write_latex_column(f, &self.q)
    }
}
