//! Attitude determination from vector observations: Wahba's problem,
//! with the frames in the types.
//!
//! A vehicle measures directions in its body base b (a star tracker's
//! stars, the Sun, the magnetic field, gravity) whose directions in a
//! reference base n it knows (a catalogue, an ephemeris, a field model).
//! Each pair, an [`Observation<N, B>`], says r̄ᵢ^n = E^n_b b̄ᵢ^b up to
//! noise, and the attitude E^n_b is the rotation that minimises Wahba's
//! loss (G. Wahba, SIAM Review 7(3), 1965)
//!
//! <div class="math">
//! L(\underline{\overline{E}}^{n}_{b}) = \tfrac12 \sum_i w_i \left|\overline{r}^{n}_i - \underline{\overline{E}}^{n}_{b}\,\overline{b}^{b}_i\right|^2
//! = \sum_i w_i - \operatorname{tr}\!\left(\underline{\overline{E}}^{n\,T}_{b} B\right),
//! \qquad B = \sum_i w_i\,\overline{r}^{n}_i\,\overline{b}^{b\,T}_i .
//! </div>
//!
//! The solvers, each returning an [`Attitude<N, B>`] (E^n_b, its Euler
//! parameters, the loss and the covariance):
//!
//! | solver | method | source |
//! |---|---|---|
//! | [`q_method`] | the top eigenvector of Davenport's K | P. B. Davenport (1968); Markley and Crassidis, *Fundamentals of Spacecraft Attitude Determination and Control* (2014), 5.5 |
//! | [`quest`] | λ_max by Newton, then the Gibbs vector, with sequential rotations near 180° | M. D. Shuster and S. D. Oh, J. Guidance 4(1), 1981 |
//! | [`svd`] | B = U Σ Vᵀ, E = U diag(1, 1, det U det V) Vᵀ | F. L. Markley, J. Astronaut. Sci. 36(3), 1988 |
//! | [`triad`] | the frame of two observations, the first matched exactly | H. D. Black, AIAA J. 2(7), 1964 |
//!
//! The covariance of the small-angle error δθ̄^b (E^n_b estimated =
//! E^n_b · (I + δθ̃)) is F⁻¹ with F = Σ wᵢ (I − b̄ᵢ b̄ᵢᵀ) when each weight is
//! 1/σᵢ² of a measurement whose noise is σᵢ per axis across its direction
//! (Shuster, J. Astronaut. Sci. 38(3), 1990; Markley and Crassidis 5.61).
//!
//! And [`try_shortest_rotation`], the rotation taking one direction to another,
//! and [`register`], the pose between two frames from matched points
//! (Horn 1987, by the same eigenvector, so a reflection never comes out).
//!
//! What cannot be determined is an error that says why: fewer than two
//! observations, directions all along one line (the turn about it is
//! free), an optimum that is not unique.
//!
//! ```
//! use hassenpflug::wahba::{self, Observation};
//! use hassenpflug::{Column, Rotation, Transform};
//! hassenpflug::frame! { pub Inertial = "n"; pub Body = "b"; }
//! let truth: Transform<Inertial, Body> = Transform::from_rotation(Rotation::about_e3(0.4));
//! let stars = [Column::<Inertial>::new(1.0, 0.0, 0.0), Column::new(0.0, 1.0, 0.0), Column::new(0.0, 0.6, 0.8)];
//! let seen: Vec<Observation<Inertial, Body>> = stars
//!     .iter()
//!     .map(|&r| Observation::try_new(r, truth.transpose() * r, 1.0))
//!     .collect::<Result<_, _>>()?;
//! let found = wahba::q_method(&seen)?;
//! assert!(found.transform().to_rotation().angle_to(truth.to_rotation()) < 1e-15);
//! # Ok::<(), hassenpflug::wahba::WahbaError<f64>>(())
//! ```

use core::fmt;

pub use crate::kernel::error::WahbaError;
use crate::kernel::scalar::{self, lit};
use crate::kernel::wahba as kernel;
use crate::kernel::{quaternion, vector};
use crate::{Column, EulerParameters, Frame, Point, Pose, Rotation, Scalar, Tensor, Transform};

/// One observation: the unit direction r̄^n known in the reference base n,
/// the same direction b̄^b measured in the body base b, and its weight
/// (1/σ² for the covariance to be the estimate's).
pub struct Observation<N, B, T = f64> {
    reference: Column<N, T>,
    measured: Column<B, T>,
    weight: T,
}

impl<N, B, T: Copy> Clone for Observation<N, B, T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<N, B, T: Copy> Copy for Observation<N, B, T> {}

impl<N: Frame, B: Frame, T: fmt::Debug + Scalar> fmt::Debug for Observation<N, B, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Observation")
            .field("reference", &self.reference)
            .field("measured", &self.measured)
            .field("weight", &self.weight)
            .finish()
    }
}

impl<N, B, T: Scalar> Observation<N, B, T> {
    /// The pair (r̄^n, b̄^b) with weight w; both directions are normalised.
    ///
    /// # Errors
    /// [`WahbaError::Direction`] for a zero, NaN or infinite direction,
    /// [`WahbaError::Weight`] for a weight that is not finite and positive.
    pub fn try_new(
        reference: Column<N, T>,
        measured: Column<B, T>,
        weight: T,
    ) -> Result<Self, WahbaError<T>> {
        let reference = reference
            .try_normalize()
            .map_err(|_| WahbaError::Direction { measured: false })?;
        let measured = measured
            .try_normalize()
            .map_err(|_| WahbaError::Direction { measured: true })?;
        if !(weight > T::zero() && weight.is_finite()) {
            return Err(WahbaError::Weight(weight));
        }
        Ok(Self {
            reference,
            measured,
            weight,
        })
    }

    /// r̄^n, unit.
    #[must_use]
    pub fn reference(&self) -> Column<N, T> {
        self.reference
    }

    /// b̄^b, unit.
    #[must_use]
    pub fn measured(&self) -> Column<B, T> {
        self.measured
    }

    /// The weight.
    #[must_use]
    pub fn weight(&self) -> T {
        self.weight
    }
}

/// An attitude from observations: E^n_b, Wahba's loss there, and the
/// covariance of its error in b.
pub struct Attitude<N, B, T = f64> {
    transform: Transform<N, B, T>,
    loss: T,
    covariance: Tensor<B, B, T>,
}

impl<N, B, T: Copy> Clone for Attitude<N, B, T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<N, B, T: Copy> Copy for Attitude<N, B, T> {}

impl<N: Frame, B: Frame, T: fmt::Debug + Scalar> fmt::Debug for Attitude<N, B, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Attitude")
            .field("transform", &self.transform)
            .field("loss", &self.loss)
            .field("covariance", &self.covariance)
            .finish()
    }
}

impl<N, B, T: Scalar> Attitude<N, B, T> {
    /// E^n_b: body components to reference components.
    #[must_use]
    pub fn transform(&self) -> Transform<N, B, T> {
        self.transform
    }

    /// The Euler parameters of E^n_b.
    #[must_use]
    pub fn euler_parameters(&self) -> EulerParameters<N, B, T> {
        EulerParameters::from_transform(self.transform)
    }

    /// Wahba's loss at the answer, ½ Σ wᵢ |r̄ᵢ − E b̄ᵢ|², summed directly
    /// (not Σ w − λ_max, which cancels).
    #[must_use]
    pub fn loss(&self) -> T {
        self.loss
    }

    /// F⁻¹, F = Σ wᵢ (I − b̄ᵢ b̄ᵢᵀ): the covariance of the small-angle error
    /// δθ̄^b, rad², when each weight is 1/σᵢ² (module docs).
    ///
    /// Symmetric and positive semi-definite: F is formed without
    /// cancellation (the diagonal of I − b̄b̄ᵀ as the other elements'
    /// squares) and from weights near the largest number by a power of two,
    /// and where F is within rounding of singular, so that its computed
    /// inverse would not be positive semi-definite, every element is
    /// infinite (an unbounded error about some axis). Nearly parallel
    /// directions δ apart give variances up to (1 + cos²δ)/sin²δ, within
    /// 16 ε (`tests/wahba.rs`, δ = 10⁻⁴ to 10⁻¹²).
    #[must_use]
    pub fn covariance(&self) -> Tensor<B, B, T> {
        self.covariance
    }
}

/// The answer from the rotation E (by columns): the loss summed directly,
/// the covariance from the information of the measured directions.
fn finish<N, B, T: Scalar>(
    observations: &[Observation<N, B, T>],
    e: [[T; 3]; 3],
) -> Attitude<N, B, T> {
    let transform = Transform::from_data(e);
    let mut loss = T::zero();
    let mut information = [[T::zero(); 3]; 3];
    for o in observations {
        let d = (o.reference - transform * o.measured).to_array();
        let squares = vector::dot(&d, &d);
        let mut term = o.weight * squares * lit(0.5);
        if term.is_infinite() {
            // w·|d|² can overflow where ½w·|d|² does not.
            term = o.weight * lit(0.5) * squares;
        }
        loss = loss + term;
        kernel::add_to_information(&mut information, &o.measured.to_array(), o.weight);
    }
    // Weights near the largest number overflow F, although F⁻¹ is
    // representable: then F is formed from the weights over a power of two
    // near the largest, and its inverse divided by it.
    let mut k = 0;
    if information.iter().flatten().any(|x| !x.is_finite()) {
        k = scalar::exponent(max_weight(observations));
        information = [[T::zero(); 3]; 3];
        for o in observations {
            let w = scalar::times_power_of_two(o.weight, -k);
            kernel::add_to_information(&mut information, &o.measured.to_array(), w);
        }
    }
    // F within rounding of singular has an inverse that is no covariance
    // (negative variances, from rounding): that is an unbounded one.
    let covariance = match crate::kernel::matrix::try_inverse(&information) {
        Some(p) if kernel::is_positive_semidefinite(&p) => {
            Tensor::from_data(p.map(|c| c.map(|x| scalar::times_power_of_two(x, -k))))
        }
        _ => Tensor::from_rows([[T::infinity(); 3]; 3]),
    };
    Attitude {
        transform,
        loss,
        covariance,
    }
}

/// B = Σ wᵢ r̄ᵢ b̄ᵢᵀ, after the checks every solver makes: at least
/// `needed` observations, not all along one line.
fn profile<N, B, T: Scalar>(
    observations: &[Observation<N, B, T>],
    needed: usize,
) -> Result<[[T; 3]; 3], WahbaError<T>> {
    if observations.len() < needed {
        return Err(WahbaError::TooFew {
            given: observations.len(),
            needed,
        });
    }
    // The largest sine between the first direction and any other, in
    // each base.
    let spread = |first: [T; 3], all: &mut dyn Iterator<Item = [T; 3]>| {
        all.fold(T::zero(), |m, x| {
            m.max(vector::norm(&vector::cross(&first, &x)))
        })
    };
    let (r0, b0) = (
        observations[0].reference.to_array(),
        observations[0].measured.to_array(),
    );
    let sine_r = spread(r0, &mut observations.iter().map(|o| o.reference.to_array()));
    let sine_b = spread(b0, &mut observations.iter().map(|o| o.measured.to_array()));
    let sine = sine_r.min(sine_b);
    if sine <= lit::<T>(16.0) * T::epsilon() {
        return Err(WahbaError::Parallel { sine });
    }
    // B / Σw: the same optimum, and no overflow in QUEST's quartic
    // whatever the weights' scale. A sum that overflows (weights near the
    // largest number) is taken over the weights divided by a power of two
    // near the largest; otherwise the division is by 1, and exact.
    let mut total = weight_sum(observations);
    let mut k = 0;
    if !total.is_finite() {
        k = scalar::exponent(max_weight(observations));
        total = observations.iter().fold(T::zero(), |s, o| {
            s + scalar::times_power_of_two(o.weight, -k)
        });
    }
    let mut b = [[T::zero(); 3]; 3];
    for o in observations {
        kernel::add_to_profile(
            &mut b,
            &o.reference.to_array(),
            &o.measured.to_array(),
            scalar::times_power_of_two(o.weight, -k) / total,
        );
    }
    Ok(b)
}

fn max_weight<N, B, T: Scalar>(observations: &[Observation<N, B, T>]) -> T {
    observations.iter().fold(T::zero(), |m, o| m.max(o.weight))
}

/// [`WahbaError::NotUnique`] unless the optimum's gap (between K's top
/// eigenvalues, or σ₂ + d σ₃) is above the rounding of a problem of size
/// `scale`, 16 ε · scale.
fn unique<T: Scalar>(gap: T, scale: T) -> Result<(), WahbaError<T>> {
    if gap.is_nan() || gap <= lit::<T>(16.0) * T::epsilon() * scale {
        return Err(WahbaError::NotUnique { gap });
    }
    Ok(())
}

fn weight_sum<N, B, T: Scalar>(observations: &[Observation<N, B, T>]) -> T {
    observations.iter().fold(T::zero(), |s, o| s + o.weight)
}

/// Davenport's q-method: E^n_b = E(q) for the unit eigenvector q of the
/// largest eigenvalue of K (q̲ K q = tr(E(q)ᵀ B)), by Jacobi's method,
/// then one Newton step on SO(3) for tr(Eᵀ B), which takes off the
/// eigensolver's rounding: on noise-free observations whose first two
/// directions are at least 30° apart, every element within 8 ε of the
/// truth (`tests/wahba.rs`; measured 2.88 ε, and 16.5 ε without the step
/// when it was added). The attitude from nearer directions is worse
/// conditioned, its error growing as ε over the sine of their angle
/// (8.1 ε was found at 24°, issue 29). On any input, every element is
/// within 16 ε (1 + 1/gap) of the optimum computed in double-double from
/// the same observations, gap = λ₁ − λ₂ of K for B/Σw
/// (`support/src/contracts.rs`; measured 3.44 ε (1 + 1/gap)), and it
/// refuses as not unique only where that gap is below 32 ε.
///
/// # Errors
/// [`WahbaError::TooFew`] below two observations, [`WahbaError::Parallel`]
/// if they are all along one line, [`WahbaError::NotUnique`] if the two
/// largest eigenvalues of K (of B/Σw) are within 16 ε of each other.
pub fn q_method<N, B, T: Scalar>(
    observations: &[Observation<N, B, T>],
) -> Result<Attitude<N, B, T>, WahbaError<T>> {
    let b = profile(observations, 2)?;
    let (q, gap) = kernel::q_method(&b);
    unique(gap, T::one())?;
    Ok(finish(
        observations,
        quaternion::to_matrix(&kernel::polish(&q, &b)),
    ))
}

/// QUEST (Shuster and Oh 1981): λ_max of K by Newton's method from Σw,
/// then the Gibbs vector, with sequential rotations near 180°, and the
/// same Newton step as [`q_method`] (within 8 ε on noise-free
/// observations; measured 3.5 ε, and 33 ε without the step).
///
/// This runs the q-method's eigensolver too, for the gap that decides
/// uniqueness, and checks QUEST against its eigenvector: where Newton's
/// iteration from Σw settles on the wrong root (very unequal weights,
/// nearly parallel references: issue 29 found 0.029 rad at a weight ratio
/// of 10⁻⁸), QUEST's parameters are more than 4 ε (1 + 1/gap) from the
/// eigenvector's or fall short of its value q̲ K q by more than 16 ε, and
/// the eigenvector is used. So the answer is
/// [`q_method`]'s to within the conditioning of the problem, ε / gap
/// (`tests/wahba.rs`, `quest_is_the_q_method_at_unequal_weights`): every
/// element within 16 ε (1 + 1/gap) of the double-double q-method's
/// (`support/src/contracts.rs`; measured 4.20 ε (1 + 1/gap), where 64 ε
/// in this check had let 0.023 rad through at a gap of 8·10⁻¹³).
///
/// # Errors
/// As [`q_method`].
pub fn quest<N, B, T: Scalar>(
    observations: &[Observation<N, B, T>],
) -> Result<Attitude<N, B, T>, WahbaError<T>> {
    let b = profile(observations, 2)?;
    let (eigenvector, gap) = kernel::q_method(&b);
    unique(gap, T::one())?;
    let q = kernel::quest(&b, T::one());
    // ‖q − p‖ for the nearer sign: half the angle between the two.
    let distance = |sign: T| {
        (0..4)
            .fold(T::zero(), |sum, i| {
                let d = q[i] - sign * eigenvector[i];
                sum + d * d
            })
            .sqrt()
    };
    let apart = distance(T::one()).min(distance(-T::one()));
    let tolerance = lit::<T>(4.0) * T::epsilon() * (T::one() + T::one() / gap);
    // And it must reach K's largest eigenvalue, q̲ K q = tr(E(q)ᵀ B), to
    // rounding (B is over Σw, so λ_max ≤ 1): near the uniqueness threshold
    // the distance alone allows any answer.
    let k = crate::kernel::eigen::trace_form(&b);
    let reaches = kernel::trace_value(&k, &q)
        >= kernel::trace_value(&k, &eigenvector) - lit::<T>(16.0) * T::epsilon();
    let q = if apart <= tolerance && reaches {
        q
    } else {
        eigenvector
    };
    Ok(finish(
        observations,
        quaternion::to_matrix(&kernel::polish(&q, &b)),
    ))
}

/// Markley's SVD method: B = U Σ Vᵀ, E^n_b = U diag(1, 1, det U det V) Vᵀ.
/// Every element within 16 ε (1 + 1/gap) of the double-double q-method's
/// optimum, gap = 2(σ₂ + d σ₃) (measured 1.18 ε (1 + 1/gap)).
///
/// # Errors
/// As [`q_method`]; not unique when σ₂ + d σ₃ of B/Σw is within 16 ε of
/// 0 (d = det U det V).
pub fn svd<N, B, T: Scalar>(
    observations: &[Observation<N, B, T>],
) -> Result<Attitude<N, B, T>, WahbaError<T>> {
    let b = profile(observations, 2)?;
    let (e, gap) = kernel::svd_method(&b);
    unique(gap, T::one())?;
    Ok(finish(observations, e))
}

/// TRIAD: the frame of two observations, the first matched exactly (give
/// it the more accurate one), E^n_b = [t̄₁ t̄₂ t̄₃]ⁿ [t̄₁ t̄₂ t̄₃]ᵇᵀ with
/// t̄₁ = first, t̄₂ ∝ first × second, t̄₃ = t̄₁ × t̄₂.
///
/// # Errors
/// [`WahbaError::Parallel`] if the two are parallel in either base.
pub fn triad<N, B, T: Scalar>(
    first: Observation<N, B, T>,
    second: Observation<N, B, T>,
) -> Result<Attitude<N, B, T>, WahbaError<T>> {
    let pair = [first, second];
    profile(&pair, 2)?;
    let r = [first.reference.to_array(), second.reference.to_array()];
    let m = [first.measured.to_array(), second.measured.to_array()];
    let e = kernel::triad(r, m).ok_or(WahbaError::Parallel { sine: T::zero() })?;
    Ok(finish(&pair, e))
}

/// The shortest rotation R̄ in base s taking the direction `from` to the
/// direction `to` (both normalised first): about from × to, through the
/// angle between them, from the half-angle form (|a + b|/2, |a − b|/2 n̂),
/// which keeps its digits for nearly opposite directions; exactly
/// opposite ones turn through π about a perpendicular of `from`.
///
/// # Errors
/// [`WahbaError::Direction`] for a zero, NaN or infinite direction
/// (`measured` is true for `to`).
pub fn try_shortest_rotation<S, T: Scalar>(
    from: Column<S, T>,
    to: Column<S, T>,
) -> Result<Rotation<S, T>, WahbaError<T>> {
    let a = from
        .try_normalize()
        .map_err(|_| WahbaError::Direction { measured: false })?;
    let b = to
        .try_normalize()
        .map_err(|_| WahbaError::Direction { measured: true })?;
    let q = kernel::between(&a.to_array(), &b.to_array());
    Ok(EulerParameters::<S, S, T>::from_wxyz_unchecked(q).to_rotation())
}

/// One point seen in two frames: (r̄^s, r̄^r).
pub type MatchedPoints<S, R, T = f64> = (Point<S, T>, Point<R, T>);

/// The pose X^s_r from points matched in the two frames, (r̄ᵢ^s, r̄ᵢ^r):
/// the rotation that best turns the centred r points onto the centred s
/// points (Horn, "Closed-form solution of absolute orientation using unit
/// quaternions", JOSA A 4(4), 1987: the q-method of their cross-covariance,
/// so a reflection never comes out, where the plain SVD of Kabsch would
/// need its sign fixed), and the origin r̄^s_{O_r} = c̄^s − E c̄^r from the
/// centroids.
///
/// The answer does not depend on the unit of length: points whose
/// coordinates or spread lie beyond 2^±200 are rescaled by a power of two
/// first (exactly), so a set scaled by 2ᵏ gives the same rotation, within
/// 8 ε, and its origin scaled by 2ᵏ, for every k whose points are normal
/// numbers (`tests/wahba.rs`, `registration_is_the_same_at_every_power_of_two_scale`:
/// k from −1000 to 1000, measured 0.26 ε and 0.5 ε).
///
/// # Errors
/// [`WahbaError::TooFew`] below three points, [`WahbaError::NotUnique`]
/// if they lie on one line (the turn about it is free), and
/// [`WahbaError::Direction`] for a NaN or infinite point.
pub fn register<S, R, T: Scalar>(
    pairs: &[MatchedPoints<S, R, T>],
) -> Result<Pose<S, R, T>, WahbaError<T>> {
    if pairs.len() < 3 {
        return Err(WahbaError::TooFew {
            given: pairs.len(),
            needed: 3,
        });
    }
    if pairs.iter().any(|(s, r)| !s.is_finite() || !r.is_finite()) {
        return Err(WahbaError::Direction { measured: false });
    }
    // A rotation does not depend on the unit of length: coordinates far
    // outside the range where the profile's squares and the eigensolver's
    // products stay normal are first brought to unit size by a power of
    // two (exact), the points for their sums, then the centred points for
    // the profile. Inside that range nothing is rescaled, so the bits of
    // every ordinary registration are as they were.
    let (low, high) = (
        scalar::times_power_of_two(T::one(), -RESCALE_BEYOND),
        scalar::times_power_of_two(T::one(), RESCALE_BEYOND),
    );
    let largest = pairs.iter().fold(T::zero(), |m, (s, r)| {
        m.max(vector::largest_abs(&s.to_array()))
            .max(vector::largest_abs(&r.to_array()))
    });
    let k_points = if largest > high {
        scalar::exponent(largest)
    } else {
        0
    };
    let scaled = |x: [T; 3], k: i32| x.map(|v| scalar::times_power_of_two(v, -k));
    let n = T::from(pairs.len()).unwrap_or_else(T::nan);
    let (mut cs, mut cr) = ([T::zero(); 3], [T::zero(); 3]);
    for (s, r) in pairs {
        cs = vector::add(cs, scaled(s.to_array(), k_points));
        cr = vector::add(cr, scaled(r.to_array(), k_points));
    }
    let (cs, cr) = (vector::div(cs, n), vector::div(cr, n));
    let centred = |(s, r): &MatchedPoints<S, R, T>| {
        (
            vector::sub(scaled(s.to_array(), k_points), cs),
            vector::sub(scaled(r.to_array(), k_points), cr),
        )
    };
    let spread = pairs.iter().fold(T::zero(), |m, pair| {
        let (ds, dr) = centred(pair);
        m.max(vector::largest_abs(&ds))
            .max(vector::largest_abs(&dr))
    });
    let k_spread = if spread > T::zero() && (spread < low || spread > high) {
        scalar::exponent(spread)
    } else {
        0
    };
    let mut b = [[T::zero(); 3]; 3];
    let mut size = T::zero();
    for pair in pairs {
        let (ds, dr) = centred(pair);
        let (ds, dr) = (scaled(ds, k_spread), scaled(dr, k_spread));
        kernel::add_to_profile(&mut b, &ds, &dr, T::one());
        size = size + vector::dot(&ds, &ds) + vector::dot(&dr, &dr);
    }
    let (q, gap) = kernel::q_method(&b);
    unique(gap, size)?;
    let e: Transform<S, R, T> =
        Transform::from_data(quaternion::to_matrix(&kernel::polish(&q, &b)));
    let origin = vector::sub(cs, (e * Column::from_array(cr)).to_array());
    let origin = origin.map(|v| scalar::times_power_of_two(v, k_points));
    Ok(Pose::new(e, Point::from_array(origin)))
}

/// Coordinates of magnitude beyond 2^±this are rescaled by `register`:
/// its profile holds their squares and the eigensolver multiplies those
/// again, which must stay normal numbers.
const RESCALE_BEYOND: i32 = 200;
