//! Poses: the placement of one frame in another, (E^s_r, r̄^s_{O_r}), the
//! transformation between their bases together with the position of r's
//! origin in s. A pose moves points between frames and turns vectors.
//!
//! <div class="math">
//! \overline{r}^{s}_{P} = \underline{\overline{E}}^{s}_{r}\cdot\overline{r}^{r}_{P} + \overline{r}^{s}_{O_r}
//! \qquad
//! \overline{x}^{s} = \underline{\overline{E}}^{s}_{r}\cdot\overline{x}^{r}
//! \qquad
//! \left(\underline{\overline{E}}^{s}_{r}, \overline{r}^{s}_{O_r}\right)\cdot\left(\underline{\overline{E}}^{r}_{q}, \overline{r}^{r}_{O_q}\right) = \left(\underline{\overline{E}}^{s}_{r}\underline{\overline{E}}^{r}_{q},\; \underline{\overline{E}}^{s}_{r}\overline{r}^{r}_{O_q} + \overline{r}^{s}_{O_r}\right)
//! </div>
//!
//! The homogeneous form is the 4×4 matrix [E ō; 0̲ 1], which acts on
//! [r̄; 1] for a point and on [x̄; 0] for a vector. This is Drake's X_AB
//! (`RigidTransform`), nalgebra's `Isometry3` and sguaba's
//! `RigidBodyTransform`, with the frames in the type.

use core::fmt;

use crate::impls::tagged;
pub use crate::kernel::error::PoseError;
use crate::kernel::pose as kernel;
use crate::kernel::{matrix, orthonormal, vector};
use crate::notation::{display_by_notation, write_list, Notation};
use crate::{Frame, Point, Rotation, Scalar, Transform};

/// The pose of frame r in frame s: E^s_r and the position r̄^s_{O_r} of
/// r's origin in s. It maps `Point<R>` to `Point<S>` and `Column<R>` to
/// `Column<S>`, and chains as the notation's indices do.
///
/// | method or product | notation |
/// |---|---|
/// | [`new`](Self::new)`(e_sr, origin_of_r)` | (E^s_r, r̄^s_{O_r}) |
/// | [`from_transform`](Self::from_transform), [`from_translation`](Self::from_translation), [`identity`](Self::identity) | (E^s_r, 0̄), (I, r̄^s_{O_r}), (I, 0̄) |
/// | [`transform`](Self::transform), [`origin`](Self::origin) | E^s_r, r̄^s_{O_r} |
/// | [`inverse`](Self::inverse) | (E^r_s, −E^r_s r̄^s_{O_r}) |
/// | [`to_homogeneous`](Self::to_homogeneous), [`try_from_homogeneous`](Self::try_from_homogeneous) | [E ō; 0̲ 1] |
/// | [`interpolate`](Self::interpolate), [`angle_to`](Self::angle_to), [`distance`](Self::distance) | between two poses |
/// | `Pose<S, R> * Point<R>` | r̄^s = E^s_r r̄^r + r̄^s_{O_r} |
/// | `Pose<S, R> * Column<R>` | x̄^s = E^s_r x̄^r: a vector turns, it does not move |
/// | `Pose<S, R> * Pose<R, Q>` | the pose of q in s |
///
/// ```
/// use core::f64::consts::FRAC_PI_2;
/// use hassenpflug::{Column, Point, Pose, Rotation, Transform};
/// hassenpflug::frame! { pub World = "w"; pub Body = "b"; }
/// // The body is 10 m east of the world's origin, turned a quarter turn.
/// let e_wb = Transform::from_rotation(Rotation::about_e3(FRAC_PI_2));
/// let x_wb = Pose::<World, Body>::new(e_wb, Point::new(10.0, 0.0, 0.0));
/// let nose = Point::<Body>::new(1.0, 0.0, 0.0);
/// let p = x_wb * nose;                        // a point moves and turns
/// assert!((p - Point::new(10.0, 1.0, 0.0)).norm() < 1e-15);
/// let v = x_wb * Column::<Body>::new(1.0, 0.0, 0.0); // a vector only turns
/// assert!((v - Column::new(0.0, 1.0, 0.0)).norm() < 1e-15);
/// assert!(((x_wb.inverse() * p) - nose).norm() < 1e-15);
/// ```
pub struct Pose<S, R, T = f64> {
    /// [E | ō] by columns: the three columns of E, then the origin.
    pub(crate) data: [[T; 3]; 4],
    pub(crate) tags: crate::frame::Tags<(S, R)>,
}

tagged!(Pose<S, R>, data: [[T; 3]; 4]);
display_by_notation!(Pose<S, R>);

impl<S, R, T: Copy> Pose<S, R, T> {
    /// The columns of E and the origin.
    #[inline]
    pub(crate) fn parts(&self) -> ([[T; 3]; 3], [T; 3]) {
        let [c0, c1, c2, o] = self.data;
        ([c0, c1, c2], o)
    }

    #[inline]
    pub(crate) fn from_parts(e: [[T; 3]; 3], origin: [T; 3]) -> Self {
        let [c0, c1, c2] = e;
        Self::from_data([c0, c1, c2, origin])
    }

    /// The same numbers as the pose of q in p: an explicit escape hatch,
    /// as for [`Transform::retag`].
    #[must_use]
    #[inline]
    pub fn retag<P, Q>(self) -> Pose<P, Q, T> {
        Pose::from_data(self.data)
    }
}

impl<S, R, T: Scalar> Pose<S, R, T> {
    /// The pose (E^s_r, r̄^s_{O_r}) of frame r in frame s: r's axes are
    /// E^s_r's columns, its origin is at `origin_of_r` in s.
    #[must_use]
    #[inline]
    pub fn new(e_sr: Transform<S, R, T>, origin_of_r: Point<S, T>) -> Self {
        Self::from_parts(e_sr.columns, origin_of_r.components)
    }

    /// (E^s_r, 0̄): frames s and r share their origin.
    #[must_use]
    #[inline]
    pub fn from_transform(e_sr: Transform<S, R, T>) -> Self {
        Self::from_parts(e_sr.columns, vector::filled(T::zero()))
    }

    /// (I, r̄^s_{O_r}): frame r is frame s moved to `origin_of_r`, its axes
    /// parallel to s's.
    #[must_use]
    #[inline]
    pub fn from_translation(origin_of_r: Point<S, T>) -> Self {
        Self::from_parts(matrix::identity(), origin_of_r.components)
    }

    /// (I, 0̄): frame r is frame s.
    #[must_use]
    #[inline]
    pub fn identity() -> Self {
        Self::from_parts(matrix::identity(), vector::filled(T::zero()))
    }

    /// E^s_r.
    #[must_use]
    #[inline]
    pub fn transform(self) -> Transform<S, R, T> {
        Transform::from_data(self.parts().0)
    }

    /// r̄^s_{O_r}: the origin of frame r, in frame s.
    #[must_use]
    #[inline]
    pub fn origin(self) -> Point<S, T> {
        Point::from_data(self.parts().1)
    }

    /// The pose of s in r: (E^r_s, −E^r_s r̄^s_{O_r}).
    #[must_use]
    #[inline]
    pub fn inverse(self) -> Pose<R, S, T> {
        let (e, o) = self.parts();
        let (e, o) = kernel::inverse(&e, &o);
        Pose::from_parts(e, o)
    }

    /// The homogeneous matrix [E ō; 0̲ 1], by rows.
    #[must_use]
    #[inline]
    pub fn to_homogeneous(self) -> [[T; 4]; 4] {
        let (e, o) = self.parts();
        kernel::to_homogeneous(&e, &o)
    }

    /// The pose whose homogeneous matrix has these rows, if every element
    /// is finite, the bottom row is exactly [0 0 0 1] and the upper-left
    /// block passes [`Transform::try_from_rows`]. A round trip through
    /// [`to_homogeneous`](Self::to_homogeneous) is exact.
    ///
    /// # Errors
    /// [`PoseError::NotFinite`], [`PoseError::BottomRow`] (with the largest
    /// deviation) or [`PoseError::Rotation`] (with the block's own error).
    pub fn try_from_homogeneous(rows: [[T; 4]; 4]) -> Result<Self, PoseError<T>> {
        for (row, r) in rows.iter().enumerate() {
            if let Some(column) = r.iter().position(|x| !x.is_finite()) {
                return Err(PoseError::NotFinite { row, column });
            }
        }
        let bottom = [T::zero(), T::zero(), T::zero(), T::one()];
        let deviation = rows[3]
            .iter()
            .zip(bottom)
            .fold(T::zero(), |d, (x, b)| d.max((*x - b).abs()));
        if deviation != T::zero() {
            return Err(PoseError::BottomRow { deviation });
        }
        let block: [[T; 3]; 3] = core::array::from_fn(|i| [rows[i][0], rows[i][1], rows[i][2]]);
        match orthonormal::check(
            &matrix::from_rows(block),
            crate::kernel::scalar::default_tolerance(),
        ) {
            Ok(()) => Ok(Self::from_parts(
                matrix::from_rows(block),
                [rows[0][3], rows[1][3], rows[2][3]],
            )),
            Err(e) => Err(PoseError::Rotation(e)),
        }
    }

    /// True when every element is finite.
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.data.iter().all(vector::is_finite)
    }

    /// The pose a fraction `t` of the way from `self` (t = 0) to `other`
    /// (t = 1), decoupled: the rotation along its geodesic
    /// ([`Rotation::slerp`]) and the origin along the straight line
    /// between the two, each at constant rate. Exact at both ends (each
    /// half is computed from the nearer end).
    ///
    /// Decoupled rather than along the screw motion (the geodesic of SE(3)):
    /// the origin then moves on a straight line whatever the rotation, which
    /// is what a path of poses in a fixed frame usually wants, and the
    /// result does not depend on where frame r's origin is taken in the
    /// body for its path, only for its ends.
    #[must_use]
    pub fn interpolate(self, other: Self, t: T) -> Self {
        let ((e0, o0), (e1, o1)) = (self.parts(), other.parts());
        let r0 = Rotation::<S, T>::from_data(e0);
        let r1 = Rotation::<S, T>::from_data(e1);
        let half = T::one() / (T::one() + T::one());
        let rotation = if t <= half {
            r0.slerp(r1, t)
        } else {
            r1.slerp(r0, T::one() - t)
        };
        Self::from_parts(rotation.columns, vector::lerp(o0, o1, t))
    }

    /// The angle of the rotation between the two poses' bases, in [0, π]:
    /// the angle of E^s_{r₁} · E^{r₀}_s.
    #[must_use]
    pub fn angle_to(self, other: Self) -> T {
        let (e0, e1) = (self.parts().0, other.parts().0);
        crate::kernel::rotation::angle_to(&e0, &e1)
    }

    /// The distance between the two poses' origins, in frame s.
    #[must_use]
    pub fn distance(self, other: Self) -> T {
        self.origin().distance(other.origin())
    }
}

impl<S, R, T: Scalar> Default for Pose<S, R, T> {
    /// The identity: frame r is frame s.
    fn default() -> Self {
        Self::identity()
    }
}

impl<S: Frame, R: Frame, T: fmt::Display> Notation for Pose<S, R, T> {
    const SYMBOL: &'static str = "X";
    /// `X^s_r = [E | ō] = [[..], [..], [..]]`: the three rows of E^s_r with
    /// r̄^s_{O_r} beside them.
    fn fmt_named(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{symbol}^{}_{} = [", S::NAME, R::NAME)?;
        for i in 0..3 {
            if i > 0 {
                f.write_str(", ")?;
            }
            let row: [&T; 4] = core::array::from_fn(|j| &self.data[j][i]);
            write_list(f, &row)?;
        }
        f.write_str("]")
    }

    const LATEX_SYMBOL: &'static str = "X";
    /// `\underline{\overline{X}}^{s}_{r} = \begin{bmatrix} E & \overline{o} \\ 0 & 1 \end{bmatrix}`
    fn fmt_latex(&self, symbol: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\\underline{{\\overline{{{symbol}}}}}")?;
        crate::notation::write_latex_upper(f, S::NAME)?;
        crate::notation::write_latex_lower(f, R::NAME)?;
        let rows: [[&T; 4]; 3] =
            core::array::from_fn(|i| core::array::from_fn(|j| &self.data[j][i]));
        crate::notation::write_latex_matrix(f, &rows)
    }
}

/// An active rigid motion D = (R̄, t̄) within frame s: it moves a point to
/// R̄ · r̄^s + t̄ (first the rotation about s's origin, then the
/// translation) and turns a vector by R̄. It is to [`Pose`] what
/// [`Rotation`] is to [`Transform`]: where frame r is frame s moved by D
/// (its axes turned by R̄, its origin taken to t̄), the pose of r in s has
/// the same numbers, X^s_r = (E^s_r, r̄^s_{O_r}) = (R̄, t̄), and
/// [`Pose::from_motion`] and [`Pose::to_motion`] are the only, explicit,
/// bridge.
///
/// Motions compose as rotations do, right to left: D₂ · D₁ applies D₁
/// first, (R̄₂, t̄₂)·(R̄₁, t̄₁) = (R̄₂R̄₁, R̄₂t̄₁ + t̄₂).
///
/// ```
/// use core::f64::consts::FRAC_PI_2;
/// use hassenpflug::{Column, Point, Pose, Rotation};
/// use hassenpflug::pose::RigidMotion;
/// hassenpflug::frame! { pub S = "s"; pub R = "r"; }
/// let turn = RigidMotion::<S>::from_rotation(Rotation::about_e3(FRAC_PI_2));
/// let step = RigidMotion::<S>::from_translation(Column::new(1.0, 0.0, 0.0));
/// let p = Point::<S>::new(1.0, 0.0, 0.0);
/// // First the turn, then the step: (0, 1, 0) + (1, 0, 0).
/// assert!(((step * turn) * p - Point::new(1.0, 1.0, 0.0)).norm() < 1e-15);
/// // The frame r that s becomes under the motion has the same numbers.
/// let x_sr: Pose<S, R> = Pose::from_motion(step * turn);
/// assert!((x_sr * Point::<R>::new(1.0, 0.0, 0.0) - (step * turn) * p).norm() < 1e-15);
/// ```
pub struct RigidMotion<S, T = f64> {
    /// [R̄ | t̄] by columns.
    pub(crate) data: [[T; 3]; 4],
    pub(crate) tags: crate::frame::Tags<S>,
}

tagged!(RigidMotion<S>, data: [[T; 3]; 4]);

impl<S, T: Copy> RigidMotion<S, T> {
    #[inline]
    pub(crate) fn parts(&self) -> ([[T; 3]; 3], [T; 3]) {
        let [c0, c1, c2, t] = self.data;
        ([c0, c1, c2], t)
    }

    #[inline]
    pub(crate) fn from_parts(r: [[T; 3]; 3], t: [T; 3]) -> Self {
        let [c0, c1, c2] = r;
        Self::from_data([c0, c1, c2, t])
    }
}

impl<S, T: Scalar> RigidMotion<S, T> {
    /// (R̄, t̄): the rotation about s's origin, then the translation.
    #[must_use]
    #[inline]
    pub fn new(rotation: Rotation<S, T>, translation: crate::Column<S, T>) -> Self {
        Self::from_parts(rotation.columns, translation.components)
    }

    /// (R̄, 0̄).
    #[must_use]
    #[inline]
    pub fn from_rotation(rotation: Rotation<S, T>) -> Self {
        Self::from_parts(rotation.columns, vector::filled(T::zero()))
    }

    /// (I, t̄).
    #[must_use]
    #[inline]
    pub fn from_translation(translation: crate::Column<S, T>) -> Self {
        Self::from_parts(matrix::identity(), translation.components)
    }

    /// (I, 0̄): nothing moves.
    #[must_use]
    #[inline]
    pub fn identity() -> Self {
        Self::from_parts(matrix::identity(), vector::filled(T::zero()))
    }

    /// R̄.
    #[must_use]
    #[inline]
    pub fn rotation(self) -> Rotation<S, T> {
        Rotation::from_data(self.parts().0)
    }

    /// t̄, where the motion takes s's origin.
    #[must_use]
    #[inline]
    pub fn translation(self) -> crate::Column<S, T> {
        crate::Column::from_data(self.parts().1)
    }

    /// The motion that undoes this one, (R̄ᵀ, −R̄ᵀ t̄).
    #[must_use]
    #[inline]
    pub fn inverse(self) -> Self {
        let (r, t) = self.parts();
        let (r, t) = kernel::inverse(&r, &t);
        Self::from_parts(r, t)
    }
}

impl<S, R, T: Scalar> Pose<S, R, T> {
    /// X^s_r = (R̄, t̄): the pose of the frame r that frame s becomes under
    /// the motion D = (R̄, t̄), its axes turned by R̄ and its origin taken to
    /// t̄. The same numbers, as E^s_r = R̄ (1.21) for rotations.
    #[must_use]
    #[inline]
    pub fn from_motion(motion: RigidMotion<S, T>) -> Self {
        Self::from_data(motion.data)
    }

    /// The motion that takes frame s to frame r, the inverse of
    /// [`from_motion`](Self::from_motion).
    #[must_use]
    #[inline]
    pub fn to_motion(self) -> RigidMotion<S, T> {
        RigidMotion::from_data(self.data)
    }
}
