//! Joints of a serial chain and its geometric Jacobian: the twist of a
//! link from its joint's rate, carried down the chain to the tool.

use crate::frame::Tags;
use crate::impls::tagged;
use crate::kernel;
use crate::kernel::error::AxisAngleError;
use crate::kinematics::{AngularVelocity, Twist, Velocity};
use crate::pose::RigidMotion;
use crate::{Column, Pose, Rotation, Scalar};

/// What a joint does along its axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// It turns the child about the axis, through the child's origin.
    Revolute,
    /// It slides the child along the axis.
    Prismatic,
}

/// The rate q̇ of the joint between parent p and child c (rad per unit
/// time for a revolute joint, length per unit time for a prismatic one):
/// the joint is named by its two frames, so one joint's rate is not
/// another's.
pub struct JointRate<P, C, T = f64> {
    pub(crate) rate: [T; 1],
    pub(crate) tags: Tags<(P, C)>,
}

tagged!(@no_approx JointRate<P, C>, rate: [T; 1]);

impl<P, C, T: Copy> JointRate<P, C, T> {
    /// q̇ of the joint between p and c.
    #[must_use]
    pub const fn new(rate: T) -> Self {
        Self::from_data([rate])
    }

    /// The number.
    #[must_use]
    pub const fn value(self) -> T {
        self.rate[0]
    }
}

/// A joint between parent frame p and child frame c: at joint coordinate
/// q the child's pose in the parent is
///
/// X^p_c(q) = X^p_c(0) · (R̄(ā, q), 0̄) (revolute) or
/// X^p_c(0) · (I, ā q) (prismatic),
///
/// with the unit axis ā in c, and the child's twist relative to the
/// parent, in c, is (ā q̇, 0̄) or (0̄, ā q̇).
///
/// ```
/// use hassenpflug::kinematics::{Joint, JointRate};
/// use hassenpflug::{Column, Point, Pose};
/// hassenpflug::frame! { pub Base = "b"; pub Link = "1"; }
/// // A waist joint 0.3 m above the base, turning about ē₃.
/// let waist = Joint::try_revolute(Pose::<Base, Link>::from_translation(Point::new(0.0, 0.0, 0.3)), Column::e3())?;
/// let x = waist.pose(core::f64::consts::FRAC_PI_2);
/// assert!((x * Point::<Link>::new(1.0, 0.0, 0.0) - Point::new(0.0, 1.0, 0.3)).norm() < 1e-15);
/// let twist = waist.twist(JointRate::new(2.0));
/// assert_eq!(twist.angular().to_array(), [0.0, 0.0, 2.0]);
/// # Ok::<(), hassenpflug::AxisAngleError>(())
/// ```
pub struct Joint<P, C, T = f64> {
    home: Pose<P, C, T>,
    axis: [T; 3],
    kind: JointKind,
}

impl<P, C, T: Copy> Clone for Joint<P, C, T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<P, C, T: Copy> Copy for Joint<P, C, T> {}

impl<P: crate::Frame, C: crate::Frame, T: core::fmt::Debug> core::fmt::Debug for Joint<P, C, T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Joint")
            .field("parent", &P::NAME)
            .field("child", &C::NAME)
            .field("kind", &self.kind)
            .field("axis", &self.axis)
            .field("home", &self.home)
            .finish()
    }
}

impl<P, C, T: PartialEq> PartialEq for Joint<P, C, T> {
    fn eq(&self, other: &Self) -> bool {
        self.kind == other.kind && self.axis == other.axis && self.home == other.home
    }
}

impl<P, C, T: Scalar> Joint<P, C, T> {
    /// A revolute joint: at q = 0 the child is at `home`; it turns about
    /// `axis` (in c, normalised here unless it is unit within 4 ε, when it
    /// is kept bit for bit) through the child's origin.
    ///
    /// # Errors
    /// [`AxisAngleError::ZeroAxis`] or [`AxisAngleError::NonFiniteAxis`].
    pub fn try_revolute(home: Pose<P, C, T>, axis: Column<C, T>) -> Result<Self, AxisAngleError> {
        Self::try_new(home, axis, JointKind::Revolute)
    }

    /// A prismatic joint: at q = 0 the child is at `home`; it slides along
    /// `axis` (in c, normalised as for [`try_revolute`](Self::try_revolute)).
    ///
    /// # Errors
    /// [`AxisAngleError::ZeroAxis`] or [`AxisAngleError::NonFiniteAxis`].
    pub fn try_prismatic(home: Pose<P, C, T>, axis: Column<C, T>) -> Result<Self, AxisAngleError> {
        Self::try_new(home, axis, JointKind::Prismatic)
    }

    fn try_new(
        home: Pose<P, C, T>,
        axis: Column<C, T>,
        kind: JointKind,
    ) -> Result<Self, AxisAngleError> {
        let unit = kernel::vector::unit_axis(axis.components, T::zero())?;
        // An axis already unit to rounding (one this crate normalised, read
        // back from a record) is kept bit for bit.
        let a = axis.components;
        let off = (kernel::vector::dot(&a, &a) - T::one()).abs();
        let four_eps = T::epsilon() * crate::kernel::scalar::lit(4.0);
        let axis = if off <= four_eps { a } else { unit };
        Ok(Self { home, axis, kind })
    }

    /// The unit axis, in c.
    #[must_use]
    pub fn axis(&self) -> Column<C, T> {
        Column::from_data(self.axis)
    }

    /// Revolute or prismatic.
    #[must_use]
    pub fn kind(&self) -> JointKind {
        self.kind
    }

    /// X^p_c(0): the child's pose at joint coordinate 0.
    #[must_use]
    pub fn home(&self) -> Pose<P, C, T> {
        self.home
    }

    /// X^p_c(q): the child's pose in the parent at joint coordinate `q`.
    #[must_use]
    pub fn pose(&self, q: T) -> Pose<P, C, T> {
        let motion = match self.kind {
            JointKind::Revolute => RigidMotion::from_rotation(Rotation::from_data(
                kernel::rotation::rodrigues(self.axis, q),
            )),
            JointKind::Prismatic => RigidMotion::from_translation(Column::from_data(
                kernel::vector::scale(self.axis, q),
            )),
        };
        self.home * Pose::<C, C, T>::from_motion(motion)
    }

    /// The child's twist relative to the parent, in c, at the joint rate
    /// `rate`: (ā q̇, 0̄) for a revolute joint, (0̄, ā q̇) for a prismatic one.
    #[must_use]
    pub fn twist(&self, rate: JointRate<P, C, T>) -> Twist<C, C, P, T> {
        let along = kernel::vector::scale(self.axis, rate.rate[0]);
        let zero = [T::zero(); 3];
        match self.kind {
            JointKind::Revolute => {
                Twist::new(AngularVelocity::from_data(along), Velocity::from_data(zero))
            }
            JointKind::Prismatic => {
                Twist::new(AngularVelocity::from_data(zero), Velocity::from_data(along))
            }
        }
    }
}

impl<R, S, T: Scalar> Twist<R, R, S, T> {
    /// One link down a chain: the twist of the next frame q relative to s,
    /// in q, from this twist of r relative to s, the pose of q in r and the
    /// twist of q relative to r (in q, as [`Joint::twist`] gives it):
    /// E^q_r (compose of E^r_q ξ_qr at O_q). The indices chain; a link
    /// given out of order does not compile.
    #[must_use]
    pub fn chain<Q>(self, x_rq: Pose<R, Q, T>, q_rel_r: Twist<Q, Q, R, T>) -> Twist<Q, Q, S, T> {
        let e_rq = x_rq.transform();
        let composed = self.compose(e_rq * q_rel_r, x_rq.origin());
        e_rq.transpose() * composed
    }
}

/// The geometric Jacobian of a chain of `N` joints: its columns are the
/// twists of r relative to s, in e, per unit rate of each joint, so that
/// the twist at the rates q̇ is J q̇ = Σ q̇ₖ Jₖ. The rates are in the chain's
/// order, from the base.
pub struct Jacobian<E, R, S, const N: usize, T = f64> {
    columns: [Twist<E, R, S, T>; N],
}

impl<E, R, S, const N: usize, T: Copy> Clone for Jacobian<E, R, S, N, T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<E, R, S, const N: usize, T: Copy> Copy for Jacobian<E, R, S, N, T> {}

impl<E, R, S, const N: usize, T: Scalar> Jacobian<E, R, S, N, T> {
    /// The Jacobian with these columns, each the twist per unit rate of
    /// one joint.
    #[must_use]
    pub fn from_columns(columns: [Twist<E, R, S, T>; N]) -> Self {
        Self { columns }
    }

    /// The columns.
    #[must_use]
    pub fn columns(&self) -> [Twist<E, R, S, T>; N] {
        self.columns
    }

    /// J q̇: the twist at the joint rates `rates` (in the chain's order).
    #[must_use]
    pub fn twist(&self, rates: [T; N]) -> Twist<E, R, S, T> {
        let mut sum = [T::zero(); 6];
        for (column, rate) in self.columns.iter().zip(rates) {
            for (s, x) in sum.iter_mut().zip(column.data) {
                *s = *s + x * rate;
            }
        }
        Twist::from_data(sum)
    }

    /// The 6 × N matrix, by rows: ω̄ above v̄.
    #[must_use]
    pub fn to_rows(&self) -> [[T; N]; 6] {
        core::array::from_fn(|i| core::array::from_fn(|k| self.columns[k].data[i]))
    }
}
