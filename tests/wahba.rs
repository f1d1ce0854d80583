//! Wahba's problem: the four solvers on noise-free observations (the true
//! attitude within 8 ε), on noisy ones (agreeing with each other, their
//! loss never above the truth's), the covariance against the scatter of
//! 10⁴ Monte Carlo runs, the degenerate cases, the shortest rotation and
//! point-set registration.

use hassenpflug_test_support as common;

use common::SplitMix64;
use hassenpflug::wahba::{self, Attitude, Observation, WahbaError};
use hassenpflug::{Column, EulerParameters, Point, Pose, Rotation, Transform};

hassenpflug::frame! {
    pub N = "n";
    pub B = "b";
}

const EPS: f64 = f64::EPSILON;
/// The bound on noise-free recovery, every element of E^n_b against the
/// truth: 8 ε.
const BOUND: f64 = 8.0;

/// The shared SplitMix64 (`hassenpflug_test_support`), with this file's
/// draws (`rng.0` for its own).
struct Rng(SplitMix64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(SplitMix64::new(seed))
    }

    fn unit<A>(&mut self) -> Column<A> {
        Column::new(self.0.gaussian(), self.0.gaussian(), self.0.gaussian())
            .try_normalize()
            .unwrap()
    }

    fn attitude(&mut self) -> Transform<N, B> {
        let q = [
            self.0.gaussian(),
            self.0.gaussian(),
            self.0.gaussian(),
            self.0.gaussian(),
        ];
        EulerParameters::<N, B>::try_normalize_wxyz(q)
            .unwrap()
            .to_transform()
    }
}

fn max_diff(a: Transform<N, B>, b: Transform<N, B>) -> f64 {
    let (a, b) = (a.to_rows(), b.to_rows());
    (0..9).fold(0.0, |m, n| m.max((a[n / 3][n % 3] - b[n / 3][n % 3]).abs()))
}

type Solver = fn(&[Observation<N, B>]) -> Result<Attitude<N, B>, WahbaError<f64>>;

const SOLVERS: [(&str, Solver); 3] = [
    ("q-method", wahba::q_method),
    ("QUEST", wahba::quest),
    ("SVD", wahba::svd),
];

/// References r̄ᵢ^n and the same directions in b, E^b_n r̄ᵢ^n exactly as
/// the f64 product gives them: the true attitude is E^n_b to rounding.
///
/// The first two are at least 30° apart: the attitude from nearly parallel
/// directions is ill-conditioned, its error ε / sin of their angle.
fn noise_free(rng: &mut Rng, truth: Transform<N, B>, count: usize) -> Vec<Observation<N, B>> {
    loop {
        let seen: Vec<Observation<N, B>> = (0..count)
            .map(|_| {
                let r: Column<N> = rng.unit();
                Observation::try_new(r, truth.transpose() * r, 0.5 + rng.0.open_unit()).unwrap()
            })
            .collect();
        if seen[0].reference().cross(seen[1].reference()).norm() >= 0.5 {
            return seen;
        }
    }
}

#[test]
fn noise_free_observations_give_the_true_attitude_within_8_eps() {
    let mut rng = Rng::new(0x03a7_5ca1);
    let mut worst = [0.0f64; 4];
    for n in 0..3000 {
        let truth = rng.attitude();
        let seen = noise_free(&mut rng, truth, 2 + n % 8);
        for (k, (name, solve)) in SOLVERS.iter().enumerate() {
            let found = solve(&seen).unwrap_or_else(|e| panic!("{name}: {e}"));
            let d = max_diff(found.transform(), truth) / EPS;
            worst[k] = worst[k].max(d);
            assert!(d <= BOUND, "{name}: {d} ε with {} observations", seen.len());
            assert!(
                found.loss() <= 64.0 * EPS * EPS * 10.0,
                "{name}: loss {}",
                found.loss()
            );
        }
        let found = wahba::triad(seen[0], seen[1]).unwrap();
        let d = max_diff(found.transform(), truth) / EPS;
        worst[3] = worst[3].max(d);
        assert!(d <= BOUND, "TRIAD: {d} ε");
    }
    println!(
        "noise free: q-method {:.2} ε, QUEST {:.2} ε, SVD {:.2} ε, TRIAD {:.2} ε",
        worst[0], worst[1], worst[2], worst[3]
    );
}

/// Rotations near 180°, where QUEST's Gibbs vector blows up and the
/// sequential rotations take over.
#[test]
fn near_half_turns_too() {
    let mut rng = Rng::new(0x0180_0180);
    let mut worst = 0.0f64;
    for _ in 0..500 {
        let axis: Column<N> = rng.unit();
        let angle = core::f64::consts::PI - 1e-9 * rng.0.open_unit();
        let truth: Transform<N, B> =
            Transform::<N, N>::from_rotation(Rotation::try_from_axis_angle(axis, angle).unwrap())
                .retag();
        let seen = noise_free(&mut rng, truth, 4);
        for (name, solve) in SOLVERS {
            let d = max_diff(solve(&seen).unwrap().transform(), truth) / EPS;
            worst = worst.max(d);
            assert!(d <= BOUND, "{name}: {d} ε near π");
        }
    }
    println!("near π: {worst:.2} ε");
}

/// Noise σ = 10⁻³ rad across each direction: the optimal solvers agree to
/// far below the noise (the literature: the q-method, QUEST and the SVD
/// method are the same estimator, differing by rounding and QUEST's
/// Newton iteration), TRIAD is worse, and no loss is above the truth's.
#[test]
fn with_noise_they_agree_and_beat_the_truth() {
    let mut rng = Rng::new(0x0000_0015e);
    let sigma = 1e-3;
    let mut spread = 0.0f64;
    for _ in 0..2000 {
        let truth = rng.attitude();
        let seen: Vec<Observation<N, B>> = (0..5)
            .map(|_| {
                let r: Column<N> = rng.unit();
                let b = truth.transpose() * r;
                let noise =
                    Column::<B>::new(rng.0.gaussian(), rng.0.gaussian(), rng.0.gaussian()) * sigma;
                Observation::try_new(r, b + noise - b * b.dot(noise), 1.0 / (sigma * sigma))
                    .unwrap()
            })
            .collect();
        let answers: Vec<Attitude<N, B>> = SOLVERS.iter().map(|(_, s)| s(&seen).unwrap()).collect();
        let truth_loss: f64 = seen
            .iter()
            .map(|o| 0.5 * o.weight() * (o.reference() - truth * o.measured()).norm_squared())
            .sum();
        for a in &answers {
            assert!(
                a.loss() <= truth_loss * (1.0 + 16.0 * EPS),
                "{} > {}",
                a.loss(),
                truth_loss
            );
            spread = spread.max(
                a.transform()
                    .to_rotation()
                    .angle_to(answers[0].transform().to_rotation()),
            );
        }
    }
    println!(
        "with noise σ = 1e-3: the three optimal solvers within {spread:.2e} rad of each other"
    );
    assert!(spread <= 16.0 * EPS, "{spread}");
}

/// The covariance F⁻¹ against the scatter of 10⁴ noisy runs.
#[test]
fn the_covariance_matches_monte_carlo() {
    let mut rng = Rng::new(0x0000_c0fa);
    let truth = rng.attitude();
    let references: Vec<Column<N>> = (0..4).map(|_| rng.unit()).collect();
    let sigmas = [1e-4, 2e-4, 5e-4, 1e-3];
    let runs = 10_000;
    let mut scatter = [[0.0f64; 3]; 3];
    let mut predicted = None;
    for _ in 0..runs {
        let seen: Vec<Observation<N, B>> = references
            .iter()
            .zip(sigmas)
            .map(|(&r, sigma)| {
                let b = truth.transpose() * r;
                let noise =
                    Column::<B>::new(rng.0.gaussian(), rng.0.gaussian(), rng.0.gaussian()) * sigma;
                Observation::try_new(r, b + noise - b * b.dot(noise), 1.0 / (sigma * sigma))
                    .unwrap()
            })
            .collect();
        let found = wahba::q_method(&seen).unwrap();
        // δθ̃ ≈ E_trueᵀ E_found − I (small angles), in b.
        let d = (truth.transpose() * found.transform()).to_rows();
        let dtheta = [
            0.5 * (d[2][1] - d[1][2]),
            0.5 * (d[0][2] - d[2][0]),
            0.5 * (d[1][0] - d[0][1]),
        ];
        for i in 0..3 {
            for j in 0..3 {
                scatter[i][j] += dtheta[i] * dtheta[j] / runs as f64;
            }
        }
        predicted.get_or_insert(found.covariance().to_rows());
    }
    let p = predicted.unwrap();
    let frobenius = |m: [[f64; 3]; 3]| m.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
    let diff: [[f64; 3]; 3] =
        core::array::from_fn(|i| core::array::from_fn(|j| scatter[i][j] - p[i][j]));
    let relative = frobenius(diff) / frobenius(p);
    println!(
        "covariance against 10⁴ Monte Carlo runs: {:.1} % (Frobenius)",
        100.0 * relative
    );
    assert!(relative <= 0.10, "{relative}");
}

#[test]
fn what_cannot_be_determined_says_why() {
    let e1 = Column::<N>::new(1.0, 0.0, 0.0);
    let one = [Observation::try_new(e1, Column::<B>::new(0.0, 1.0, 0.0), 1.0).unwrap()];
    assert_eq!(
        wahba::q_method(&one).unwrap_err(),
        WahbaError::TooFew {
            given: 1,
            needed: 2
        }
    );
    let parallel = [
        Observation::try_new(e1, Column::<B>::new(0.0, 1.0, 0.0), 1.0).unwrap(),
        Observation::try_new(e1 * -2.0, Column::<B>::new(0.0, -1.0, 0.0), 1.0).unwrap(),
    ];
    for (name, solve) in SOLVERS {
        assert!(
            matches!(solve(&parallel), Err(WahbaError::Parallel { .. })),
            "{name}"
        );
    }
    assert!(matches!(
        wahba::triad(parallel[0], parallel[1]),
        Err(WahbaError::Parallel { .. })
    ));
    // r̄ᵢ = ēᵢ seen as −ēᵢ: B = −I, and every half turn is optimal.
    let mirrored: Vec<Observation<N, B>> = (0..3)
        .map(|i| {
            let mut r = [0.0; 3];
            r[i] = 1.0;
            Observation::try_new(Column::from_array(r), -Column::from_array(r), 1.0).unwrap()
        })
        .collect();
    for (name, solve) in SOLVERS {
        assert!(
            matches!(solve(&mirrored), Err(WahbaError::NotUnique { .. })),
            "{name}: {:?}",
            solve(&mirrored)
        );
    }
    assert!(matches!(
        Observation::<N, B>::try_new(Column::zero(), e1.retag(), 1.0),
        Err(WahbaError::Direction { measured: false })
    ));
    assert!(matches!(
        Observation::<N, B>::try_new(e1, Column::new(f64::NAN, 0.0, 0.0), 1.0),
        Err(WahbaError::Direction { measured: true })
    ));
    assert_eq!(
        Observation::<N, B>::try_new(e1, e1.retag(), -1.0).unwrap_err(),
        WahbaError::Weight(-1.0)
    );
    assert!(WahbaError::<f64>::TooFew {
        given: 1,
        needed: 2
    }
    .to_string()
    .contains("1 observations"));
}

#[test]
fn the_shortest_rotation() {
    let mut rng = Rng::new(0x5407_7e57);
    for _ in 0..10_000 {
        let (a, b): (Column<N>, Column<N>) = (rng.unit(), rng.unit());
        let r = wahba::try_shortest_rotation(a, b).unwrap();
        assert!(
            (r * a - b).norm() <= 4.0 * EPS,
            "{}",
            (r * a - b).norm() / EPS
        );
        // Its axis is perpendicular to both: a × b is left alone (checked
        // where this test's own plain a × b has its digits).
        let n = a.cross(b);
        if n.norm() > 1e-3 {
            let size = n.norm();
            let n = n.try_normalize().unwrap();
            assert!((r * n - n).norm() <= 4.0 * EPS + 4.0 * EPS / size);
        }
        // Nearly opposite directions, and opposite ones exactly.
        let nearly = -a + a.cross(b).try_normalize().unwrap() * 1e-9;
        let r = wahba::try_shortest_rotation(a, nearly).unwrap();
        assert!((r * a - nearly.try_normalize().unwrap()).norm() <= 4.0 * EPS);
        let r = wahba::try_shortest_rotation(a, -a).unwrap();
        assert!((r * a + a).norm() <= 4.0 * EPS);
        assert!(r.orthonormality_error() <= 4.0 * EPS);
    }
    assert!(wahba::try_shortest_rotation(Column::<N>::zero(), Column::new(1.0, 0.0, 0.0)).is_err());
}

hassenpflug::frame! {
    pub Scan = "scan";
}

/// A rotation does not depend on the unit of length: the tetrahedron
/// (0, ē₁, ē₂, ē₃) scaled by 2ᵏ, turned by R̄₃(0.4) and moved by 2ᵏ·(3, −1, 2),
/// is registered to the same rotation within 8 ε and the same origin
/// within 8 ε of its size, for every k from −1000 to 1000 (issue 29: from
/// 10⁷⁷ to 10¹⁵⁰ and 10⁻⁹⁰ to 10⁻¹⁶⁰ it gave the identity).
#[test]
fn registration_is_the_same_at_every_power_of_two_scale() {
    let truth = Pose::<N, Scan>::new(
        Transform::from_rotation(Rotation::about_e3(0.4)),
        Point::new(3.0, -1.0, 2.0),
    );
    let unit = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ];
    let (mut worst_angle, mut worst_origin) = (0.0f64, 0.0f64);
    for k in -1000..=1000 {
        let scale = 2f64.powi(k);
        let pairs: Vec<(Point<N>, Point<Scan>)> = unit
            .iter()
            .map(|p| {
                let r = Point::<Scan>::from_array(p.map(|x| x * scale));
                let s = truth.transform() * r.to_column();
                let o = truth.origin().to_array().map(|x| x * scale);
                (Point::from_array(o) + s, r)
            })
            .collect();
        let found = wahba::register(&pairs).unwrap_or_else(|e| panic!("2^{k}: {e}"));
        let angle = found.angle_to(truth) / EPS;
        let origin_error = (found.origin().to_column() - truth.origin().to_column() * scale).norm()
            / (scale * EPS);
        assert!(angle <= 8.0, "2^{k}: {angle} ε from the rotation");
        assert!(origin_error <= 8.0, "2^{k}: origin {origin_error} ε off");
        worst_angle = worst_angle.max(angle);
        worst_origin = worst_origin.max(origin_error);
    }
    println!("registration at 2^-1000 .. 2^1000: angle {worst_angle:.2} ε, origin {worst_origin:.2} ε of the size");
}

#[test]
fn registration_recovers_the_pose() {
    let mut rng = Rng::new(0x000c_10d5);
    let mut worst = (0.0f64, 0.0f64);
    for n in 0..2000 {
        let e: Transform<N, Scan> = rng.attitude().retag();
        let origin = Point::<N>::new(
            rng.0.gaussian() * 10.0,
            rng.0.gaussian() * 10.0,
            rng.0.gaussian() * 10.0,
        );
        let truth = Pose::new(e, origin);
        let pairs: Vec<(Point<N>, Point<Scan>)> = (0..3 + n % 10)
            .map(|_| {
                let p = Point::<Scan>::new(rng.0.gaussian(), rng.0.gaussian(), rng.0.gaussian());
                (truth * p, p)
            })
            .collect();
        let found = wahba::register(&pairs).unwrap();
        worst = (
            worst.0.max(found.angle_to(truth) / EPS),
            worst.1.max(found.distance(truth) / EPS),
        );
        assert!(found.transform().determinant() > 0.0);
    }
    println!(
        "registration: angle {:.1} ε, origin {:.1} ε m",
        worst.0, worst.1
    );
    // 3 to 12 points drawn N(0, 1): with three, the centred points span a
    // plane only, and the angle's conditioning is that of their spread.
    assert!(worst.0 <= 2048.0 && worst.1 <= 2048.0, "{worst:?}");
    // A mirrored set: the best proper rotation, never a reflection.
    let pairs: Vec<(Point<N>, Point<Scan>)> = (0..6)
        .map(|_| {
            let p = [rng.0.gaussian(), rng.0.gaussian(), rng.0.gaussian()];
            (Point::new(-p[0], p[1], p[2]), Point::from_array(p))
        })
        .collect();
    let found = wahba::register(&pairs).unwrap();
    assert!((found.transform().determinant() - 1.0).abs() <= 4.0 * EPS);
    // Points on one line: the turn about it is free.
    let line: Vec<(Point<N>, Point<Scan>)> = (0..5)
        .map(|i| {
            (
                Point::new(f64::from(i), 0.0, 0.0),
                Point::new(0.0, f64::from(i), 0.0),
            )
        })
        .collect();
    assert!(matches!(
        wahba::register(&line),
        Err(WahbaError::NotUnique { .. })
    ));
    assert!(matches!(
        wahba::register(&line[..2]),
        Err(WahbaError::TooFew {
            given: 2,
            needed: 3
        })
    ));
}

/// Found by the fuzzer: two opposite directions that normalise to
/// components one ulp apart, so that a + b is not zero but a × b is. The
/// rotation must still be the half turn, not the identity.
#[test]
fn opposite_directions_that_round_apart() {
    let (a, b) = (
        Column::<N>::new(1e-160, 1e-160, 1e-160),
        Column::<N>::new(-1.92e69, -1.92e69, -1.92e69),
    );
    let r = wahba::try_shortest_rotation(a, b).unwrap();
    let (ua, ub) = (a.try_normalize().unwrap(), b.try_normalize().unwrap());
    assert!(
        (r * ua - ub).norm() <= 4.0 * EPS,
        "{}",
        (r * ua - ub).norm()
    );
    // And parallel ones that round apart: about no angle.
    let r = wahba::try_shortest_rotation(a, -b).unwrap();
    assert!((r * ua - ua).norm() <= 4.0 * EPS);
}

/// Weights whose sum overflows (issue 29: 2 × 10³⁰⁸ answered `NotUnique`
/// and TRIAD an infinite covariance): the optimum does not depend on the
/// weights' scale, and F⁻¹ = diag(1/w, 1/w, 1/(2w)) is representable
/// (subnormal), so every solver gives the identity and that covariance.
#[test]
fn weights_near_the_largest_number() {
    let tiny = f64::from_bits(1);
    for w in [1e307, 1e308, f64::MAX] {
        let pair = [
            Observation::<N, B>::try_new(Column::e1(), Column::e1(), w).unwrap(),
            Observation::<N, B>::try_new(Column::e2(), Column::e2(), w).unwrap(),
        ];
        let mut answers: Vec<(&str, Attitude<N, B>)> = SOLVERS
            .iter()
            .map(|(name, solve)| {
                (
                    *name,
                    solve(&pair).unwrap_or_else(|e| panic!("{name} at {w:e}: {e}")),
                )
            })
            .collect();
        answers.push(("TRIAD", wahba::triad(pair[0], pair[1]).unwrap()));
        let expected = [1.0 / w, 1.0 / w, 0.5 / w];
        for (name, a) in answers {
            assert!(
                max_diff(a.transform(), Transform::identity()) <= BOUND * EPS,
                "{name} at {w:e}: {:?}",
                a.transform()
            );
            let p = a.covariance().to_rows();
            for i in 0..3 {
                assert!(
                    (p[i][i] - expected[i]).abs() <= 8.0 * EPS * expected[i] + 4.0 * tiny,
                    "{name} at {w:e}: variance {i} is {:e}, not {:e}",
                    p[i][i],
                    expected[i]
                );
                for j in (0..3).filter(|j| *j != i) {
                    assert_eq!(p[i][j], 0.0, "{name} at {w:e}: ({i}, {j})");
                }
            }
        }
    }
}

/// Nearly parallel measured directions (issue 29: a variance of −2·10¹⁶):
/// F = (I − ē₁ē₁ᵀ) + (I − b̄b̄ᵀ) with b̄ = (cos δ, sin δ, 0) is positive
/// definite, det = sin²δ, and its inverse is (1 + cos²δ)/sin²δ, cos δ/sin δ
/// and 1 in the first block, ½ beside: every solver's covariance is that,
/// within 16 ε, at δ = 10⁻⁴, 10⁻⁸ and 10⁻¹², from every solver that answers.
#[test]
fn the_covariance_of_nearly_parallel_directions_is_positive_definite() {
    for delta in [1e-4, 1e-8, 1e-12] {
        let (s, c) = f64::sin_cos(delta);
        let b2 = Column::new(c, s, 0.0);
        let observations = [
            Observation::<N, B>::try_new(Column::e1(), Column::e1(), 1.0).unwrap(),
            Observation::<N, B>::try_new(Column::new(c, s, 0.0), b2, 1.0).unwrap(),
        ];
        let expected = [
            [(1.0 + c * c) / (s * s), c / s, 0.0],
            [c / s, 1.0, 0.0],
            [0.0, 0.0, 0.5],
        ];
        let mut answers: Vec<(&str, Attitude<N, B>)> = Vec::new();
        for (name, solve) in SOLVERS {
            match solve(&observations) {
                Ok(a) => answers.push((name, a)),
                Err(WahbaError::Parallel { .. } | WahbaError::NotUnique { .. }) => {}
                Err(e) => panic!("{name} at {delta:e}: {e}"),
            }
        }
        if let Ok(a) = wahba::triad(observations[0], observations[1]) {
            answers.push(("TRIAD", a));
        }
        // The three optimal solvers refuse the closest pairs (their gap is
        // within rounding); TRIAD answers every one.
        let needed = if delta >= 1e-4 { 4 } else { 1 };
        assert!(
            answers.len() >= needed,
            "{} answers at δ = {delta:e}",
            answers.len()
        );
        for (name, a) in answers {
            let p = a.covariance().to_rows();
            for i in 0..3 {
                for j in 0..3 {
                    let (x, want) = (p[i][j], expected[i][j]);
                    assert!(
                        (x - want).abs() <= 16.0 * EPS * want.abs(),
                        "{name} at δ = {delta:e}: ({i}, {j}) is {x:e}, not {want:e}"
                    );
                }
            }
        }
    }
}

/// QUEST where Newton's iteration from Σw settled on the wrong root
/// (issue 29): two noise-free observations, the second weighted 10⁻⁸ or
/// 10⁻¹² of the first, gave an attitude 0.029 rad (1.99 rad) from the
/// q-method's. QUEST is now the q-method's answer to within the problem's
/// conditioning, 64 ε over the weight ratio.
#[test]
fn quest_is_the_q_method_at_unequal_weights() {
    let r1 = Column::new(
        -0.45816793118244753,
        0.15780648292484237,
        0.8747452547930097,
    );
    let b1 = Column::new(
        -0.10823783799531994,
        -0.9788380458955538,
        0.17366821912334054,
    );
    let r2 = Column::new(
        0.9903052565618156,
        0.10904757013904538,
        -0.08604723280156486,
    );
    let b2 = Column::new(0.302526771387829, 0.33080155416896134, -0.8938947837150948);
    for w2 in [1e-4, 1e-8, 1e-12] {
        let observations = [
            Observation::<N, B>::try_new(r1, b1, 1.0).unwrap(),
            Observation::<N, B>::try_new(r2, b2, w2).unwrap(),
        ];
        let q = wahba::q_method(&observations).unwrap().transform();
        let quest = wahba::quest(&observations).unwrap().transform();
        let apart = q.to_rotation().angle_to(quest.to_rotation());
        assert!(
            apart <= 64.0 * EPS / w2,
            "weight {w2:e}: QUEST {apart:e} rad from the q-method"
        );
    }
}

/// QUEST's check against the eigenvector let too much through (issue 29,
/// found by the contract against the double-double q-method): with
/// nearly parallel references and a gap of 8·10⁻¹³ it accepted an
/// attitude 0.023 rad from the optimum, inside 64 ε (1 + 1/gap) on the
/// parameters but 85 times the problem's conditioning; at 8 ε, one 0.44
/// rad off at a gap of 37 ε, where the optimum is determined to 0.1 rad.
/// Now every solver is within 16 ε (1 + 1/gap) of the double-double
/// optimum on both.
#[test]
// The inputs' own bits, one of them 1/√2 rounded.
#[allow(clippy::approx_constant)]
fn every_solver_is_the_double_double_optimum_at_a_small_gap() {
    let cases = [
        [
            (
                [1.0, 1.861692225528343e-240, 6.4613533010627016e-192],
                [1.3785049288049534e-56, 2.13451764928e-6, 0.9999999999977218],
                1.4965438315403983,
            ),
            (
                [0.0, 6.027620079329959e-205, 1.0],
                [4.438025700478378e-233, 2.181137765297301e-168, 1.0],
                7670089.448454599,
            ),
        ],
        [
            (
                [-2.146141795947243e-101, 1.0, 0.0],
                [0.004897211039296265, 0.5943965510444651, 0.8041571720941628],
                5.32620911153e-312,
            ),
            (
                [
                    -0.7071067811865476,
                    -7.071067811865474e-41,
                    -0.7071067811865476,
                ],
                [-0.0, 0.7071067811865475, 0.7071067811865475],
                1.9117825008789064e-298,
            ),
        ],
    ];
    type Solver = fn(&[Observation<N, B>]) -> Result<Attitude<N, B>, WahbaError<f64>>;
    let solvers: [(&str, Solver); 3] = [
        ("q_method", wahba::q_method),
        ("quest", wahba::quest),
        ("svd", wahba::svd),
    ];
    for (k, case) in cases.iter().enumerate() {
        let observations = case.map(|(r, b, w)| {
            Observation::<N, B>::try_new(Column::from_array(r), Column::from_array(b), w).unwrap()
        });
        let (optimum, gap) = common::contracts::q_method_in_double_double(&observations);
        assert!(gap > 30.0 * EPS && gap < 1e-12, "case {k}: gap {gap:e}");
        for (name, solve) in solvers {
            let rows = solve(&observations).unwrap().transform().to_rows();
            let apart = (0..9).fold(0.0f64, |w, n| {
                w.max((rows[n / 3][n % 3] - optimum[n / 3][n % 3]).abs())
            });
            assert!(
                apart <= 16.0 * EPS * (1.0 + 1.0 / gap),
                "case {k}, {name}: {apart:e} from the optimum"
            );
        }
    }
}
