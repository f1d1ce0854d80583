//! Frames that move: twists, spatial accelerations, and the velocity and
//! acceleration of a point of a moving frame.
//!
//! The equations are in [`Twist`]'s documentation.

use crate::frame::Tags;
use crate::impls::tagged;
use crate::kernel;
use crate::kinematics::{
    Acceleration, AngularAcceleration, AngularVelocity, Order1, TensorRate, TimeStep, Velocity,
};
use crate::pose::RigidMotion;
use crate::{Column, Point, Pose, Scalar};

/// The twist (spatial velocity) of frame r relative to frame s, expressed
/// in base e: ω̄ of r relative to s, and the velocity v̄ of r's origin O_r
/// taken in s.
///
/// Frame r moves in frame s: its axes turn at ω̄ (of r relative to s) and
/// its origin O_r moves at v̄_{O_r}, the velocity taken in s. A point P at
/// r̄^r_P from O_r, moving in r at ṙ^r_P, has the velocity taken in s
///
/// <div class="math">
/// \overline{v}^{s}_{P} = \overline{v}^{s}_{O_r} + \underline{\overline{E}}^{s}_{r}\left(\dot{\overline{r}}^{r}_{P} + \underline{\overline{\tilde{\omega}}}^{r}\,\overline{r}^{r}_{P}\right)
/// </div>
///
/// (the transport theorem (3.12) for r̄_P, plus the origin's motion), and
/// the acceleration
///
/// <div class="math">
/// \overline{a}^{s}_{P} = \overline{a}^{s}_{O_r} + \underline{\overline{E}}^{s}_{r}\left(\ddot{\overline{r}}^{r}_{P} + 2\,\underline{\overline{\tilde{\omega}}}^{r}\dot{\overline{r}}^{r}_{P} + \dot{\underline{\overline{\tilde{\omega}}}}^{r}\overline{r}^{r}_{P} + \underline{\overline{\tilde{\omega}}}^{r}\underline{\overline{\tilde{\omega}}}^{r}\overline{r}^{r}_{P}\right)
/// </div>
///
/// with the Coriolis, Euler and centripetal terms. A [`Twist<E, R, S>`] is
/// the pair (ω̄, v̄_{O_r}) expressed in base e; a
/// [`SpatialAcceleration<E, R, S>`] the pair (ω̄̇, ā_{O_r}). The methods
/// that need a point's position take it as a [`Point<R>`] and so are on
/// the twist expressed in r, `Twist<R, R, S>` (the body twist): a point of
/// another frame does not compile. Change the expressed base first with
/// `E^r_e * twist`.
///
/// A constant twist moves the frame along a screw (Chasles): over Δt,
/// with u = ω̄Δt and θ = ‖u‖, the frame's displacement in its own base is
///
/// <div class="math">
/// \underline{\overline{R}} = e^{\underline{\overline{\tilde{u}}}}, \qquad
/// \overline{t} = \left(\underline{\overline{I}} + \frac{1 - \cos\theta}{\theta^2}\underline{\overline{\tilde{u}}} + \frac{\theta - \sin\theta}{\theta^3}\underline{\overline{\tilde{u}}}^2\right)\overline{v}\,\Delta t,
/// </div>
///
/// [`Twist::exp`], and [`Twist::try_from_motion`] is its inverse.
///
/// | method | result |
/// |---|---|
/// | [`Twist::new`], [`angular`](Twist::angular), [`linear`](Twist::linear) | (ω̄, v̄_{O_r}) and back |
/// | `Transform<F, E> * Twist<E, R, S>` | `Twist<F, R, S>`, a change of expressed base |
/// | [`velocity_of`](Twist::velocity_of), [`velocity_of_fixed`](Twist::velocity_of_fixed) | v̄_P of a point of r, taken in s |
/// | [`acceleration_of`](Twist::acceleration_of) | ā_P of a point of r, taken in s |
/// | [`shift`](Twist::shift) | the twist of a frame q fixed in r, at O_q (Drake's `Shift`) |
/// | [`compose`](Twist::compose) | twist of q rel. s from q rel. r and r rel. s |
/// | [`compose_acceleration`](Twist::compose_acceleration) | the same for spatial accelerations, with the 2ω̄ × v̄ term |
/// | [`exp`](Twist::exp), [`try_from_motion`](Twist::try_from_motion) | the screw motion over Δt, and back |
/// | [`try_screw`](Twist::try_screw) | its axis, point, pitch and magnitude ([`Screw`]) |
/// | [`Pose::rate`](crate::Pose::rate), [`from_pose_rate`](Twist::from_pose_rate) | Ẋ = (E ω̃, E v̄) from the twist, and back |
/// | [`Pose::step`](crate::Pose::step) | X^s_r(t + Δt) = X^s_r(t) · e^{ξ Δt} |
/// | [`Pose::step_rk4`](crate::Pose::step_rk4) | the same for a twist that varies, fourth order (Munthe-Kaas) |
///
/// ```
/// use hassenpflug::kinematics::{AngularVelocity, Twist, Velocity};
/// use hassenpflug::Point;
/// hassenpflug::frame! { pub Room = "room"; pub Table = "table"; }
/// // A table turning at 2 rad/s about its ē_3, its centre at rest.
/// let twist = Twist::<Table, Table, Room>::new(
///     AngularVelocity::new(0.0, 0.0, 2.0),
///     Velocity::zero(),
/// );
/// // A point 0.5 m out on the table's ē_1 moves at 1 m/s along ē_2.
/// let v = twist.velocity_of_fixed(Point::new(0.5, 0.0, 0.0));
/// assert_eq!(v.to_array(), [0.0, 1.0, 0.0]);
/// ```
pub struct Twist<E, R, S, T = f64> {
    /// [ω̄, v̄].
    pub(crate) data: [T; 6],
    pub(crate) tags: Tags<(R, S, E)>,
}

/// Ẋ^s_r: the rate of the orientation, Ė^s_r, and of the origin,
/// ṙ^s_{O_r} taken in s ([`Pose::rate`](crate::Pose::rate)).
pub type PoseRate<S, R, T = f64> = (TensorRate<S, R, Order1, T>, Velocity<S, S, T>);

/// The spatial acceleration of frame r relative to frame s, expressed in
/// base e: ω̄̇ of r relative to s, and the acceleration ā of r's origin
/// taken in s.
pub struct SpatialAcceleration<E, R, S, T = f64> {
    /// [ω̄̇, ā].
    pub(crate) data: [T; 6],
    pub(crate) tags: Tags<(R, S, E)>,
}

tagged!(Twist<E, R, S>, data: [T; 6]);
tagged!(SpatialAcceleration<E, R, S>, data: [T; 6]);

fn halves<T: Copy>(x: [T; 6]) -> ([T; 3], [T; 3]) {
    ([x[0], x[1], x[2]], [x[3], x[4], x[5]])
}

fn joined<T: Copy>(a: [T; 3], b: [T; 3]) -> [T; 6] {
    [a[0], a[1], a[2], b[0], b[1], b[2]]
}

/// The methods a twist and a spatial acceleration share: the pair from
/// its halves, zero, each half, the six numbers, finiteness and the named
/// escape hatch.
macro_rules! pair {
    ($ty:ident, $angular:ident, $linear:ident, $what:literal, $new:literal, $zero:literal, $a:literal, $l:literal, $array:literal) => {
        impl<E, R, S, T: Scalar> $ty<E, R, S, T> {
            #[doc = $new]
            #[must_use]
            pub fn new(angular: $angular<E, R, S, T>, linear: $linear<E, S, T>) -> Self {
                Self::from_data(joined(angular.components, linear.components))
            }

            #[doc = $zero]
            #[must_use]
            pub fn zero() -> Self {
                Self::from_data([T::zero(); 6])
            }

            #[doc = $a]
            #[must_use]
            pub fn angular(self) -> $angular<E, R, S, T> {
                $angular::from_data(halves(self.data).0)
            }

            #[doc = $l]
            #[must_use]
            pub fn linear(self) -> $linear<E, S, T> {
                $linear::from_data(halves(self.data).1)
            }

            #[doc = $array]
            #[must_use]
            pub fn to_array(self) -> [T; 6] {
                self.data
            }

            /// True when every element is finite.
            #[must_use]
            pub fn is_finite(self) -> bool {
                self.data.iter().all(|x| x.is_finite())
            }

            #[doc = ::core::concat!("The same numbers as the ", $what, " of p relative to q, expressed in f: the named escape hatch, for one computed outside the types.")]
            #[must_use]
            pub fn retag<F, P, Q>(self) -> $ty<F, P, Q, T> {
                $ty::from_data(self.data)
            }
        }
    };
}

pair!(
    Twist, AngularVelocity, Velocity, "twist",
    "(ω̄, v̄_{O_r}): the angular velocity of r relative to s and the velocity of r's origin taken in s, both expressed in e.",
    "Nothing moves.",
    "ω̄ of r relative to s, in e.",
    "v̄ of r's origin, taken in s, in e.",
    "`[ω₁, ω₂, ω₃, v₁, v₂, v₃]`."
);
pair!(
    SpatialAcceleration, AngularAcceleration, Acceleration, "spatial acceleration",
    "(ω̄̇, ā_{O_r}): the angular acceleration of r relative to s and the acceleration of r's origin taken in s, both expressed in e.",
    "Nothing accelerates.",
    "ω̄̇ of r relative to s, in e.",
    "ā of r's origin, taken in s, in e.",
    "`[ω̇₁, ω̇₂, ω̇₃, a₁, a₂, a₃]`."
);

impl<R, S, T: Scalar> Twist<R, R, S, T> {
    /// The body twist from the pose and its rate, the inverse of
    /// [`Pose::rate`]: ω̄^r the axial column of E^r_s Ė^s_r (its
    /// skew-symmetric part: a rate that is not tangent to the rotations
    /// loses the rest), v̄^r = E^r_s ṙ^s_{O_r}.
    #[must_use]
    pub fn from_pose_rate(
        pose: Pose<S, R, T>,
        e_dot: TensorRate<S, R, Order1, T>,
        origin_rate: Velocity<S, S, T>,
    ) -> Self {
        let e_rs = pose.transform().transpose();
        let omega = (e_rs * e_dot).axial();
        Twist::new(
            AngularVelocity::from_data(omega.components),
            e_rs * origin_rate,
        )
    }
}

impl<R, S, T: Scalar> Twist<R, R, S, T> {
    /// The velocity taken in s of the point at `p` (from O_r, in r) that
    /// moves in r at `apparent` (ṙ^r_P): v̄_{O_r} + ṙ^r_P + ω̄ × r̄^r_P, in
    /// r. `E^s_r *` it is v̄^s_P.
    #[must_use]
    pub fn velocity_of(self, p: Point<R, T>, apparent: Velocity<R, R, T>) -> Velocity<R, S, T> {
        let (omega, v) = halves(self.data);
        Velocity::from_data(kernel::twist::point_velocity(
            &v,
            &omega,
            &p.components,
            &apparent.components,
        ))
    }

    /// The velocity taken in s of the point fixed in r at `p`:
    /// v̄_{O_r} + ω̄ × r̄^r_P, in r.
    #[must_use]
    pub fn velocity_of_fixed(self, p: Point<R, T>) -> Velocity<R, S, T> {
        self.velocity_of(p, Velocity::zero())
    }

    /// The acceleration taken in s of the point at `p` moving in r at
    /// `apparent` and accelerating at `apparent_acceleration` (r̈^r_P), when
    /// r moves with this twist and `acceleration`: ā_{O_r} + r̈ + 2ω̄ × ṙ +
    /// ω̄̇ × r̄ + ω̄ × (ω̄ × r̄), in r ([`Twist`]).
    #[must_use]
    pub fn acceleration_of(
        self,
        p: Point<R, T>,
        apparent: Velocity<R, R, T>,
        apparent_acceleration: Acceleration<R, R, T>,
        acceleration: SpatialAcceleration<R, R, S, T>,
    ) -> Acceleration<R, S, T> {
        let (omega, _) = halves(self.data);
        let (omega_dot, a) = halves(acceleration.data);
        let relative = kernel::kinematics::transport_acceleration(
            apparent_acceleration.components,
            &p.components,
            &apparent.components,
            &omega,
            &omega_dot,
        );
        Acceleration::from_data(kernel::vector::add(a, relative))
    }

    /// The twist of a frame q fixed in r whose origin is at `origin_of_q`
    /// (in r): the same ω̄, and v̄_{O_q} = v̄_{O_r} + ω̄ × r̄^r_{O_q} (Drake's
    /// `SpatialVelocity::Shift`). Still expressed in r; q is taken to be
    /// fixed in r, which the types cannot check.
    #[must_use]
    pub fn shift<Q>(self, origin_of_q: Point<R, T>) -> Twist<R, Q, S, T> {
        Twist::from_data(kernel::twist::shift_twist(
            &self.data,
            &origin_of_q.components,
        ))
    }

    /// The twist of frame q relative to s from that of q relative to r
    /// (`q_in_r`, expressed in r) and this one, with q's origin at
    /// `origin_of_q` (in r): ω̄_qs = ω̄_qr + ω̄_rs and
    /// v̄_{O_q} = v̄_{O_r} + v̄_{O_q in r} + ω̄_rs × r̄^r_{O_q}. The bases
    /// chain as angular velocities do: q rel. r, then r rel. s.
    #[must_use]
    pub fn compose<Q>(
        self,
        q_in_r: Twist<R, Q, R, T>,
        origin_of_q: Point<R, T>,
    ) -> Twist<R, Q, S, T> {
        let (omega_rs, v_r) = halves(self.data);
        let (omega_qr, v_q_in_r) = halves(q_in_r.data);
        Twist::from_data(joined(
            kernel::vector::add(omega_qr, omega_rs),
            kernel::twist::point_velocity(&v_r, &omega_rs, &origin_of_q.components, &v_q_in_r),
        ))
    }

    /// The spatial acceleration of frame q relative to s from that of q
    /// relative to r (`q_in_r`, `q_acceleration_in_r`, expressed in r) and
    /// of r relative to s (this twist and `acceleration`), with q's origin
    /// at `origin_of_q` (in r): the composition for moving frames (Drake's
    /// `ComposeWithMovingFrameAcceleration`),
    ///
    /// ω̄̇_qs = ω̄̇_qr + ω̄̇_rs + ω̄_rs × ω̄_qr,
    /// ā_{O_q} = ā_{O_r} + ā_{O_q in r} + 2 ω̄_rs × v̄_{O_q in r} + ω̄̇_rs × r̄ + ω̄_rs × (ω̄_rs × r̄),
    ///
    /// with r̄ = r̄^r_{O_q}: the Coriolis term needs r's twist, which is why
    /// this is a method of it.
    #[must_use]
    pub fn compose_acceleration<Q>(
        self,
        acceleration: SpatialAcceleration<R, R, S, T>,
        q_in_r: Twist<R, Q, R, T>,
        q_acceleration_in_r: SpatialAcceleration<R, Q, R, T>,
        origin_of_q: Point<R, T>,
    ) -> SpatialAcceleration<R, Q, S, T> {
        let (omega_rs, _) = halves(self.data);
        let (alpha_rs, a_r) = halves(acceleration.data);
        let (omega_qr, v_q) = halves(q_in_r.data);
        let (alpha_qr, a_q) = halves(q_acceleration_in_r.data);
        let alpha = kernel::vector::add(
            kernel::vector::add(alpha_qr, alpha_rs),
            kernel::vector::cross(&omega_rs, &omega_qr),
        );
        let relative = kernel::kinematics::transport_acceleration(
            a_q,
            &origin_of_q.components,
            &v_q,
            &omega_rs,
            &alpha_rs,
        );
        SpatialAcceleration::from_data(joined(alpha, kernel::vector::add(a_r, relative)))
    }

    /// The screw motion of this constant twist over `dt`: frame r's
    /// displacement in its own base, (R̄, t̄) = (e^{(ω̄Δt)~}, V v̄Δt)
    /// ([`Twist`]). Below θ = 1 the coefficients of V are summed as
    /// series; a zero twist gives the identity. Against the screw motion in
    /// double-double, at angles from 0 and 10⁻³⁰⁰ to π and 5
    /// (`tests/twists.rs`): every element of R̄ within 4 ε (measured
    /// 2.85 ε), of t̄ within 2 ε (1 + θ) ‖v̄Δt‖ (measured 0.76).
    #[must_use]
    pub fn exp(self, dt: TimeStep<T>) -> RigidMotion<R, T> {
        let (r, t) = kernel::twist::exp_twist(&self.data, dt.0);
        RigidMotion::from_parts(r, t)
    }

    /// The constant twist whose screw motion over `dt` is `motion`, the
    /// inverse of [`exp`](Self::exp): ω̄Δt = log R̄ (angle in [0, π]; at a
    /// half turn, one of the two), v̄Δt = V⁻¹ t̄ with
    /// V⁻¹ = I − ½ũ + (1 − (θ/2) cot(θ/2))/θ² ũ² (its series below θ = 1).
    /// `try_from_motion(exp(ξ))` is ξ within 4 ε (1 + θ + ‖v̄Δt‖) per
    /// element of ξΔt below θ = π − 10⁻³ (measured 2.4); nearer π the
    /// axis of the rotation is itself ill-conditioned.
    ///
    /// # Errors
    /// [`TwistError::TimeStep`] if `dt` is zero, NaN or infinite;
    /// [`TwistError::NotFinite`] if the motion has a NaN or infinite element.
    pub fn try_from_motion(
        motion: RigidMotion<R, T>,
        dt: TimeStep<T>,
    ) -> Result<Self, TwistError<T>> {
        if dt.0 == T::zero() || !dt.0.is_finite() {
            return Err(TwistError::TimeStep(dt.0));
        }
        let (r, t) = motion.parts();
        if !kernel::matrix::is_finite(&r) || !kernel::vector::is_finite(&t) {
            return Err(TwistError::NotFinite);
        }
        let (omega, v) = kernel::twist::log(&r, &t, dt.0);
        Ok(Self::from_data(joined(omega, v)))
    }
}

/// The screw of a twist (Chasles): the line it turns about and slides
/// along, in the moving frame r. With ω̄ ≠ 0̄: the direction ŝ = ω̄/‖ω̄‖,
/// the point of the line nearest O_r, q̄ = ω̄ × v̄/‖ω̄‖², the pitch
/// h = ω̄·v̄/‖ω̄‖² (length per radian) and the magnitude ‖ω̄‖; a pure
/// translation (ω̄ = 0̄) has the direction v̄/‖v̄‖, q̄ = 0̄, an infinite pitch
/// and the magnitude ‖v̄‖. Over Δt the frame turns by ‖ω̄‖Δt about the line
/// and slides h‖ω̄‖Δt along it.
pub struct Screw<R, T = f64> {
    /// ŝ, unit.
    pub axis: Column<R, T>,
    /// q̄, the point of the line nearest the frame's origin.
    pub point: Point<R, T>,
    /// h: the slide per radian of turn (infinite for a pure translation).
    pub pitch: T,
    /// ‖ω̄‖, or ‖v̄‖ for a pure translation.
    pub magnitude: T,
}

impl<R, T: Copy> Clone for Screw<R, T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<R, T: Copy> Copy for Screw<R, T> {}

impl<R, T: PartialEq> PartialEq for Screw<R, T> {
    fn eq(&self, other: &Self) -> bool {
        self.axis == other.axis
            && self.point == other.point
            && self.pitch == other.pitch
            && self.magnitude == other.magnitude
    }
}

impl<R: crate::Frame, T: core::fmt::Debug> core::fmt::Debug for Screw<R, T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Screw")
            .field("axis", &self.axis)
            .field("point", &self.point)
            .field("pitch", &self.pitch)
            .field("magnitude", &self.magnitude)
            .finish()
    }
}

impl<R, S, T: Scalar> Twist<R, R, S, T> {
    /// The screw of this twist, or `None` for the zero twist (no line), one
    /// with a NaN or infinite element, or one whose magnitude (‖ω̄‖, or ‖v̄‖
    /// for a pure translation) overflows. For a tiny ‖ω̄‖ the line's point
    /// and the pitch can be beyond the range: infinite, not wrong.
    #[must_use]
    pub fn try_screw(self) -> Option<Screw<R, T>> {
        if !self.is_finite() {
            return None;
        }
        let (omega, v) = halves(self.data);
        let w = kernel::vector::norm(&omega);
        if !w.is_finite() {
            return None;
        }
        if w == T::zero() {
            let speed = kernel::vector::norm(&v);
            if !speed.is_finite() {
                return None;
            }
            return kernel::vector::try_normalize(v).ok().map(|axis| Screw {
                axis: Column::from_data(axis),
                point: Point::origin(),
                pitch: T::infinity(),
                magnitude: speed,
            });
        }
        // Normalised at any scale (ω̄/‖ω̄‖ is not unit for subnormal ω̄).
        let Ok(axis) = kernel::vector::try_normalize(omega) else {
            return None;
        };
        // On the unit axis, so that ‖ω̄‖² does not overflow.
        let point = kernel::vector::div(kernel::vector::cross(&axis, &v), w);
        let pitch = kernel::vector::dot(&axis, &v) / w;
        Some(Screw {
            axis: Column::from_data(axis),
            point: Point::from_data(point),
            pitch,
            magnitude: w,
        })
    }
}

impl<S, R, T: Scalar> Pose<S, R, T> {
    /// Ẋ^s_r from the body twist: Ė^s_r = E^s_r ω̃^r (3.10) and
    /// ṙ^s_{O_r} = E^s_r v̄^r, the origin's velocity taken in s.
    #[must_use]
    pub fn rate(self, twist: Twist<R, R, S, T>) -> PoseRate<S, R, T> {
        let e = self.transform();
        (e * twist.angular().tilde(), e * twist.linear())
    }

    /// The pose of frame r a time `dt` later, when it moves with the
    /// constant body twist `twist`: X^s_r(t + Δt) = X^s_r(t) · e^{ξΔt}, the
    /// screw motion [`Twist::exp`] applied in r, then one Newton step
    /// ½(E + E⁻ᵀ) of the polar decomposition on the orientation, which keeps
    /// it orthonormal over any number of steps (2 ε after 10⁴ steps,
    /// `tests/twists.rs`; 180 ε without it).
    #[must_use]
    pub fn step(self, twist: Twist<R, R, S, T>, dt: TimeStep<T>) -> Self {
        let moved = self * Pose::<R, R, T>::from_motion(twist.exp(dt));
        // One Newton step of the polar decomposition, as the attitude
        // integrators take (`propagation`): the products' rounding would
        // otherwise drift the orientation from orthonormal, linearly.
        let e = kernel::orthonormal::polar_step(&moved.transform().columns);
        Pose::new(crate::Transform::from_data(e), moved.origin())
    }

    /// The pose a time `dt` after `t` when frame r moves with the body
    /// twist `twist_at(τ)`, by the fourth-order Munthe-Kaas step:
    /// X(t + Δt) = X(t) · e^{u} with u from the twists at t, t + Δt/2 and
    /// t + Δt, each corrected by dexp⁻¹ to third order (Munthe-Kaas 1999).
    /// The pose stays a pose (one exponential and one polar step per step,
    /// as [`step`](Self::step)); the error per step is O(Δt⁵)
    /// (`tests/twists.rs` measures the order against a closed-form motion:
    /// the error falls 16-fold per halving of Δt).
    #[must_use]
    pub fn step_rk4(
        self,
        twist_at: impl Fn(T) -> Twist<R, R, S, T>,
        t: T,
        dt: TimeStep<T>,
    ) -> Self {
        let h = dt.0;
        let half: T = crate::kernel::scalar::lit(0.5);
        let xi = [
            twist_at(t).data,
            twist_at(t + h * half).data,
            twist_at(t + h).data,
        ];
        let u = kernel::twist::munthe_kaas_increment(xi, h);
        self.step(Twist::from_data(u), TimeStep(T::one()))
    }
}

pub use crate::kernel::error::TwistError;
