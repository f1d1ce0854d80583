//! Euler angles: a transformation E^s_r as three turns about coordinate
//! axes, in any of the twelve sequences (six Tait–Bryan, such as z-y-x,
//! and six proper Euler, such as z-x-z), each intrinsic or extrinsic.
//!
//! With R_k(α) the turn through α about ē_k (2.3), an **intrinsic**
//! sequence (a, b, c) through (α, β, γ) turns about the axes of the frame
//! as turned so far, and an **extrinsic** one about the axes of s, which
//! stay put:
//!
//! <div class="math">
//! \text{intrinsic:}\ \underline{\overline{E}}^{s}_{r} = R_a(\alpha)\,R_b(\beta)\,R_c(\gamma),
//! \qquad
//! \text{extrinsic:}\ \underline{\overline{E}}^{s}_{r} = R_c(\gamma)\,R_b(\beta)\,R_a(\alpha).
//! </div>
//!
//! So the intrinsic (a, b, c) through (α, β, γ) is the extrinsic
//! (c, b, a) through (γ, β, α). The aerospace yaw ψ, pitch θ and roll φ
//! of a body r in its NED base s are the intrinsic z-y-x sequence,
//! E^ned_frd = R₃(ψ) R₂(θ) R₁(φ) ([`EulerAngles::try_yaw_pitch_roll`]).
//!
//! The angles of a rotation matrix ([`EulerAngles::from_transform`]) are
//! read from its elements, one atan2 each (Shuster and Markley, "General
//! formula for extracting the Euler angles", J. Guidance 29(1), 2006),
//! where the middle angle is more than 0.05 rad from gimbal lock; nearer,
//! and for Euler parameters ([`EulerAngles::from_euler_parameters`]), they
//! come from the parameters by the method of Bernardes and Viollet (PLoS
//! ONE 17(11): e0276302, 2022), the one SciPy's `as_euler` uses, with no
//! threshold: near lock the first and third angles are each ill-defined
//! but their sum or difference, all the rotation depends on there, is as
//! accurate as anywhere. The first and third angles are in [−π, π], the
//! second in [0, π] for a proper sequence and in [−π/2, π/2] for a
//! Tait–Bryan one. At gimbal lock as reported (the middle angle exactly 0,
//! π or ±π/2), only that sum or difference is defined: the **third angle
//! of the sequence as named is 0** (the roll of yaw–pitch–roll) and the
//! first carries the whole turn, as in SciPy.
//!
//! Accuracy, the rotation rebuilt from the extracted angles against the
//! input, every element, all 24 sequences, in `f64` (`tests/euler_angles.rs`):
//!
//! | input | more than 0.05 rad from lock | nearer: 0.05 to 10⁻⁸ rad | 10⁻⁸ rad and closer |
//! |---|---:|---:|---:|
//! | a rotation orthonormal to the last bits | 3.50 ε (bound 4 ε) | 5.75 ε (bound 8 ε) | 5.50 ε (bound 8 ε) |
//! | E(q) of Euler parameters, beside SciPy 1.17's `as_euler` on the same q | 5.00 ε (SciPy 5.00 ε) | | 4.47 ε (SciPy 8.1 × 10⁷ ε: it zeroes the third angle within 10⁻⁷ of lock) |
//!
//! (The middle column is `between_away_and_near_lock`; an independent
//! check found 5.0 ε at 10⁻⁶ rad in `f64` and 4.5 ε at 10⁻³ rad in `f32`,
//! issue 29, within its bound.)
//!
//! A matrix that is a rotation only to within η = max |E·Eᵀ − I| comes
//! back within 4 ε + 40 η: where the angles are read from elements, the
//! first and third each carry η over as up to η/|cos β| ≤ 20 η (measured
//! 9.8 η for E(q) near lock, 17 η in the contract sweep of
//! `tests/contracts.rs`). [`Transform::try_orthonormalize`] first if η is large.
//!
//! ```
//! use hassenpflug::euler_angles::{EulerAngles, Sequence};
//! use hassenpflug::{Column, Transform};
//! hassenpflug::frame! { pub Ned = "ned"; pub Frd = "frd"; }
//! // Heading 30°, nose 5° up, wings level.
//! let attitude = EulerAngles::<Ned, Frd>::try_yaw_pitch_roll(
//!     30f64.to_radians(), 5f64.to_radians(), 0.0)?;
//! let e: Transform<Ned, Frd> = attitude.to_transform();
//! // The nose, ē_1 of frd, points north-north-east and a little up (−down).
//! let nose: Column<Ned> = e * Column::<Frd>::e1();
//! assert!((nose.to_array()[2] + 5f64.to_radians().sin()).abs() < 1e-15);
//! // And back.
//! let [yaw, pitch, roll] = EulerAngles::from_transform(e, Sequence::YAW_PITCH_ROLL).angles();
//! assert!((yaw - 30f64.to_radians()).abs() < 1e-15 && roll.abs() < 1e-15);
//! # Ok::<(), hassenpflug::euler_angles::EulerAnglesError>(())
//! ```

use core::fmt;

use crate::frame::Tags;
pub use crate::kernel::error::EulerAnglesError;
use crate::kernel::euler;
use crate::{EulerParameters, Frame, Rotation, Scalar, Transform};

/// A coordinate axis ē_1, ē_2 or ē_3 (x, y, z).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// ē_1, x.
    E1,
    /// ē_2, y.
    E2,
    /// ē_3, z.
    E3,
}

impl Axis {
    const fn index(self) -> usize {
        match self {
            Axis::E1 => 0,
            Axis::E2 => 1,
            Axis::E3 => 2,
        }
    }

    const fn letter(self) -> char {
        match self {
            Axis::E1 => 'x',
            Axis::E2 => 'y',
            Axis::E3 => 'z',
        }
    }
}

/// Whether each turn is about an axis of the frame as turned so far
/// (intrinsic) or of the fixed frame s (extrinsic).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Convention {
    /// About the turned axes: E^s_r = R_a(α) R_b(β) R_c(γ).
    Intrinsic,
    /// About the fixed axes: E^s_r = R_c(γ) R_b(β) R_a(α).
    Extrinsic,
}

/// A sequence of three axes, no two consecutive ones equal, and whether it
/// is intrinsic or extrinsic: one of 24.
///
/// ```
/// use hassenpflug::euler_angles::{Axis, Convention, Sequence};
/// let zyx = Sequence::try_new([Axis::E3, Axis::E2, Axis::E1], Convention::Intrinsic)?;
/// assert_eq!(zyx, Sequence::YAW_PITCH_ROLL);
/// assert_eq!(zyx.to_string(), "intrinsic z-y-x");
/// assert!(Sequence::try_new([Axis::E3, Axis::E3, Axis::E1], Convention::Intrinsic).is_err());
/// assert_eq!(Sequence::ALL.len(), 24);
/// # Ok::<(), hassenpflug::euler_angles::EulerAnglesError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Sequence {
    axes: [Axis; 3],
    convention: Convention,
}

impl Sequence {
    /// The aerospace yaw ψ, pitch θ, roll φ: intrinsic z-y-x,
    /// E^ned_frd = R₃(ψ) R₂(θ) R₁(φ).
    pub const YAW_PITCH_ROLL: Sequence = Sequence {
        axes: [Axis::E3, Axis::E2, Axis::E1],
        convention: Convention::Intrinsic,
    };

    /// Every sequence: the six Tait–Bryan and six proper, intrinsic, then
    /// the same extrinsic.
    pub const ALL: [Sequence; 24] = {
        use Axis::{E1, E2, E3};
        const AXES: [[Axis; 3]; 12] = [
            [E1, E2, E3],
            [E1, E3, E2],
            [E2, E1, E3],
            [E2, E3, E1],
            [E3, E1, E2],
            [E3, E2, E1],
            [E1, E2, E1],
            [E1, E3, E1],
            [E2, E1, E2],
            [E2, E3, E2],
            [E3, E1, E3],
            [E3, E2, E3],
        ];
        let mut all = [Sequence::YAW_PITCH_ROLL; 24];
        let mut i = 0;
        while i < 12 {
            all[i] = Sequence {
                axes: AXES[i],
                convention: Convention::Intrinsic,
            };
            all[12 + i] = Sequence {
                axes: AXES[i],
                convention: Convention::Extrinsic,
            };
            i += 1;
        }
        all
    };

    /// The sequence of `axes`, intrinsic or extrinsic as `convention` says.
    ///
    /// # Errors
    /// [`EulerAnglesError::RepeatedAxis`] if two consecutive axes are equal.
    pub const fn try_new(
        axes: [Axis; 3],
        convention: Convention,
    ) -> Result<Self, EulerAnglesError> {
        if axes[0] as u8 == axes[1] as u8 {
            return Err(EulerAnglesError::RepeatedAxis { position: 0 });
        }
        if axes[1] as u8 == axes[2] as u8 {
            return Err(EulerAnglesError::RepeatedAxis { position: 1 });
        }
        Ok(Sequence { axes, convention })
    }

    /// The three axes, in the order named.
    #[must_use]
    pub const fn axes(self) -> [Axis; 3] {
        self.axes
    }

    /// Intrinsic or extrinsic.
    #[must_use]
    pub const fn convention(self) -> Convention {
        self.convention
    }

    /// A proper Euler sequence (the first axis is the third, z-x-z); else
    /// Tait–Bryan (three different axes, z-y-x).
    #[must_use]
    pub const fn is_proper(self) -> bool {
        self.axes[0] as u8 == self.axes[2] as u8
    }

    fn indices(self) -> [usize; 3] {
        self.axes.map(Axis::index)
    }

    fn extrinsic(self) -> bool {
        matches!(self.convention, Convention::Extrinsic)
    }
}

/// Prints `intrinsic z-y-x`.
impl fmt::Display for Sequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c] = self.axes.map(Axis::letter);
        let order = match self.convention {
            Convention::Intrinsic => "intrinsic",
            Convention::Extrinsic => "extrinsic",
        };
        write!(f, "{order} {a}-{b}-{c}")
    }
}

/// Three angles α, β, γ (radians) of a [`Sequence`], standing for the
/// transformation E^s_r (module docs for the equations).
///
/// | method | |
/// |---|---|
/// | [`try_new`](Self::try_new), [`try_yaw_pitch_roll`](Self::try_yaw_pitch_roll) | from angles, checked finite |
/// | [`from_transform`](Self::from_transform), [`from_euler_parameters`](Self::from_euler_parameters), [`from_rotation`](Self::from_rotation) | the angles of a rotation |
/// | [`to_transform`](Self::to_transform), [`to_euler_parameters`](Self::to_euler_parameters), [`to_rotation`](Self::to_rotation) | the rotation of the angles |
/// | [`angles`](Self::angles), [`sequence`](Self::sequence) | the numbers and their meaning |
pub struct EulerAngles<S, R, T = f64> {
    angles: [T; 3],
    sequence: Sequence,
    tags: Tags<(S, R)>,
}

impl<S, R, T: Copy> Clone for EulerAngles<S, R, T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<S, R, T: Copy> Copy for EulerAngles<S, R, T> {}

impl<S, R, T: PartialEq> PartialEq for EulerAngles<S, R, T> {
    fn eq(&self, other: &Self) -> bool {
        self.sequence == other.sequence && self.angles == other.angles
    }
}

impl<S: Frame, R: Frame, T: fmt::Debug> fmt::Debug for EulerAngles<S, R, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::frame::write_tagged(f, "EulerAngles", &[S::NAME, R::NAME])?;
        write!(f, "({}, {:?})", self.sequence, self.angles)
    }
}

impl<S, R, T: Scalar> EulerAngles<S, R, T> {
    /// The angles `[α, β, γ]` (radians) of `sequence`, as given.
    ///
    /// # Errors
    /// [`EulerAnglesError::NotFinite`] for a NaN or infinite angle.
    pub fn try_new(sequence: Sequence, angles: [T; 3]) -> Result<Self, EulerAnglesError> {
        if let Some(index) = angles.iter().position(|a| !a.is_finite()) {
            return Err(EulerAnglesError::NotFinite { index });
        }
        Ok(Self {
            angles,
            sequence,
            tags: Tags::default(),
        })
    }

    /// The angles `[α, β, γ]` of `sequence` in degrees, as a data sheet
    /// gives them: each converted to radians once (x · π/180, rounded
    /// once more; ±90° and ±180° come out as the `f64` nearest π/2 and π).
    ///
    /// ```
    /// use hassenpflug::euler_angles::{EulerAngles, Sequence};
    /// hassenpflug::frame! { pub Ned = "ned"; pub Frd = "frd"; }
    /// // Heading 045°, nose 10° up, banked 20° right.
    /// let a = EulerAngles::<Ned, Frd>::try_from_degrees(Sequence::YAW_PITCH_ROLL, [45.0, 10.0, 20.0])?;
    /// assert_eq!(a.angles()[0], core::f64::consts::FRAC_PI_4);
    /// let back = a.to_degrees();
    /// assert!((back[1] - 10.0).abs() < 4.0 * f64::EPSILON * 10.0);
    /// # Ok::<(), hassenpflug::euler_angles::EulerAnglesError>(())
    /// ```
    ///
    /// # Errors
    /// [`EulerAnglesError::NotFinite`] for a NaN or infinite angle.
    pub fn try_from_degrees(sequence: Sequence, degrees: [T; 3]) -> Result<Self, EulerAnglesError> {
        Self::try_new(sequence, degrees.map(T::to_radians))
    }

    /// Yaw ψ, pitch θ and roll φ (radians): the intrinsic z-y-x sequence,
    /// E^s_r = R₃(ψ) R₂(θ) R₁(φ), which for a body r in its NED base s is
    /// the aerospace convention.
    ///
    /// # Errors
    /// [`EulerAnglesError::NotFinite`] for a NaN or infinite angle.
    pub fn try_yaw_pitch_roll(yaw: T, pitch: T, roll: T) -> Result<Self, EulerAnglesError> {
        Self::try_new(Sequence::YAW_PITCH_ROLL, [yaw, pitch, roll])
    }

    /// The angles, in the order the sequence names their axes.
    #[must_use]
    pub fn angles(&self) -> [T; 3] {
        self.angles
    }

    /// The angles in degrees (x · 180/π each), in the order the sequence
    /// names their axes.
    #[must_use]
    pub fn to_degrees(&self) -> [T; 3] {
        self.angles.map(T::to_degrees)
    }

    /// The sequence the angles are of.
    #[must_use]
    pub fn sequence(&self) -> Sequence {
        self.sequence
    }

    /// E^s_r of the angles: R_a(α) R_b(β) R_c(γ) (intrinsic) or
    /// R_c(γ) R_b(β) R_a(α) (extrinsic), the products in double-double and
    /// each element rounded once, so within half a unit in its last place
    /// of the product of the rounded sines and cosines, plus the pair's
    /// own rounding, which is relative to the largest of the products an
    /// element sums: where those cancel it shows in `f32` (an element
    /// 0.527 ulp off was found for intrinsic y-x-y (−2.4074803e-36,
    /// −70234860000.0, 1.0963853e-26), issue 29); in `f64` no case beyond
    /// half an ulp is known.
    #[must_use]
    pub fn to_transform(self) -> Transform<S, R, T> {
        let m = euler::to_matrix(
            self.sequence.indices(),
            self.sequence.extrinsic(),
            self.angles,
        );
        Transform::from_data(m)
    }

    /// The rotation R̄ = E^s_r of the angles, as a rotation within s.
    #[must_use]
    pub fn to_rotation(self) -> Rotation<S, T> {
        self.to_transform().to_rotation()
    }

    /// The Euler parameters of the angles' E^s_r.
    #[must_use]
    pub fn to_euler_parameters(self) -> EulerParameters<S, R, T> {
        EulerParameters::from_transform(self.to_transform())
    }

    /// The angles of `sequence` of the rotation with Euler parameters `q`
    /// (module docs for the ranges and the choice at gimbal lock).
    #[must_use]
    pub fn from_euler_parameters(q: EulerParameters<S, R, T>, sequence: Sequence) -> Self {
        let angles = euler::from_quaternion(&q.to_wxyz(), sequence.indices(), sequence.extrinsic());
        Self {
            angles,
            sequence,
            tags: Tags::default(),
        }
    }

    /// The angles of `sequence` of E^s_r: from its elements away from
    /// gimbal lock, from its Euler parameters near it (module docs).
    /// Rebuilt by [`to_transform`](Self::to_transform), every element of a
    /// matrix orthonormal to the last bits comes back within 4 ε away from
    /// lock and within 8 ε at and near it (`tests/euler_angles.rs`, all 24
    /// sequences); one η from orthonormal within 4 ε + 40 η.
    #[must_use]
    pub fn from_transform(e: Transform<S, R, T>, sequence: Sequence) -> Self {
        let angles = euler::from_matrix(&e.columns, sequence.indices(), sequence.extrinsic());
        Self {
            angles,
            sequence,
            tags: Tags::default(),
        }
    }

    /// The angles of `sequence` of the rotation R̄ within s, taken as E^s_r.
    #[must_use]
    pub fn from_rotation(r: Rotation<S, T>, sequence: Sequence) -> Self {
        Self::from_transform(Transform::<S, S, T>::from_rotation(r).retag(), sequence)
    }
}
