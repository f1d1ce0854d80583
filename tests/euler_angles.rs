//! Euler angles, all 24 sequences (12 axis sequences × intrinsic and
//! extrinsic):
//!
//! - a random rotation E, its angles, and the rotation rebuilt from them:
//!   every element within 4 ε of E away from gimbal lock, within 8 ε at
//!   and near it (the middle angle 10⁻⁸ rad and closer to its lock);
//! - the angles in their documented ranges, and at lock exactly the third
//!   angle 0;
//! - the rotation of given angles against each sequence's product of
//!   elementary rotations written out independently (and the aerospace
//!   direction-cosine matrix in closed form), and SciPy's documented
//!   example;
//! - beside SciPy's `as_euler` (its algorithm re-implemented here, with its
//!   gimbal-lock threshold of 10⁻⁷) on the same inputs.

use hassenpflug_test_support as common;

use common::SplitMix64;
use core::f64::consts::{FRAC_PI_2, PI};

use hassenpflug::euler_angles::{Axis, Convention, EulerAngles, EulerAnglesError, Sequence};
use hassenpflug::{EulerParameters, Transform};

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

const EPS: f64 = f64::EPSILON;

/// The shared SplitMix64 (`hassenpflug_test_support`), with this file's
/// draws (`rng.0` for its own).
struct Rng(SplitMix64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(SplitMix64::new(seed))
    }

    /// A random rotation, uniform enough, orthonormal to the last bits
    /// (`orthonormalize`'s polar factor of E(q)): the f64 matrix nearest a
    /// rotation that can be had, so that what is measured is the angles'
    /// error, not the input's own distance from a rotation.
    fn transform(&mut self) -> Transform<S, R> {
        let q = [0; 4].map(|_| self.0.uniform(-1.0, 1.0));
        let e = EulerParameters::<S, R>::try_normalize_wxyz(q)
            .unwrap()
            .to_transform();
        Transform::try_orthonormalize(e.to_rows()).unwrap()
    }
}

fn max_diff(a: Transform<S, R>, b: Transform<S, R>) -> f64 {
    let (a, b) = (a.to_rows(), b.to_rows());
    (0..9).fold(0.0, |m, n| m.max((a[n / 3][n % 3] - b[n / 3][n % 3]).abs()))
}

/// The lock value of the middle angle: 0 and π for a proper sequence,
/// ±π/2 for a Tait–Bryan one.
fn locks(sequence: Sequence) -> [f64; 2] {
    if sequence.is_proper() {
        [0.0, PI]
    } else {
        [-FRAC_PI_2, FRAC_PI_2]
    }
}

fn in_range(sequence: Sequence, a: [f64; 3]) -> bool {
    let middle = if sequence.is_proper() {
        (0.0..=PI).contains(&a[1])
    } else {
        (-FRAC_PI_2..=FRAC_PI_2).contains(&a[1])
    };
    middle && (-PI..=PI).contains(&a[0]) && (-PI..=PI).contains(&a[2])
}

#[test]
fn twenty_four_sequences_rebuild_the_rotation() {
    assert_eq!(Sequence::ALL.len(), 24);
    let mut rng = Rng::new(0xe01e_7a11);
    let mut worst_away = 0.0f64;
    let mut worst_near = 0.0f64;
    for sequence in Sequence::ALL {
        // Away from lock: random rotations.
        for _ in 0..20_000 {
            let e = rng.transform();
            let angles = EulerAngles::from_transform(e, sequence);
            let a = angles.angles();
            assert!(in_range(sequence, a), "{sequence}: {a:?}");
            let rebuilt = angles.to_transform();
            let d = max_diff(rebuilt, e) / EPS;
            let [l0, l1] = locks(sequence);
            let distance = (a[1] - l0).abs().min((a[1] - l1).abs());
            if distance > 1e-6 {
                worst_away = worst_away.max(d);
                assert!(d <= 4.0, "{sequence}: {d} ε at {a:?}");
            }
        }
        // At and near lock: the middle angle at its lock and 10⁻⁸ … 10⁻¹⁶
        // from it, the others random.
        for lock in locks(sequence) {
            for offset in [0.0, 1e-8, -1e-8, 1e-10, 1e-12, -1e-14, 1e-16, 3e-300] {
                for _ in 0..500 {
                    let middle = lock + offset;
                    let given = [rng.0.uniform(-PI, PI), middle, rng.0.uniform(-PI, PI)];
                    let e = EulerAngles::<S, R>::try_new(sequence, given)
                        .unwrap()
                        .to_transform();
                    let angles = EulerAngles::from_transform(e, sequence);
                    assert!(
                        in_range(sequence, angles.angles()),
                        "{sequence}: {:?}",
                        angles.angles()
                    );
                    let d = max_diff(angles.to_transform(), e) / EPS;
                    worst_near = worst_near.max(d);
                    assert!(d <= 8.0, "{sequence} at {middle}: {d} ε");
                }
            }
        }
    }
    println!("rebuilt from the angles: {worst_away:.2} ε away from lock, {worst_near:.2} ε at and near it");
}

/// Between "away" and "near" (issue 29: 5.0 ε at 10⁻⁶ rad from lock,
/// beyond the 4 ε then promised "away from lock"): the middle angle in
/// bands 10⁻ᵏ … 10¹⁻ᵏ rad from its lock, k = 1 … 7, every sequence, the
/// others random. Read from the elements (more than 0.05 rad from lock)
/// within 4 ε; from the Euler parameters (nearer) within the 8 ε of the
/// near-lock column (measured 5.75 ε, at 10⁻⁵ … 10⁻⁴ rad).
#[test]
fn between_away_and_near_lock() {
    let mut rng = Rng::new(0x29e0_1e25);
    let mut worst = [0.0f64; 7];
    for sequence in Sequence::ALL {
        for lock in locks(sequence) {
            for (band, k) in (1..=7).enumerate() {
                let offset = 10f64.powi(-k) * if lock > 0.0 { -1.0 } else { 1.0 };
                for _ in 0..400 {
                    let scale = rng.0.uniform(1.0, 10.0);
                    let given = [
                        rng.0.uniform(-PI, PI),
                        lock + offset * scale,
                        rng.0.uniform(-PI, PI),
                    ];
                    let Ok(angles) = EulerAngles::<S, R>::try_new(sequence, given) else {
                        continue;
                    };
                    let e = angles.to_transform();
                    let back = EulerAngles::from_transform(e, sequence);
                    let d = max_diff(back.to_transform(), e) / EPS;
                    worst[band] = worst[band].max(d);
                    assert!(d <= 8.0, "{sequence} at {:?}: {d} ε", given);
                }
            }
        }
    }
    println!("10⁻¹ … 10⁻⁷ rad from lock: {worst:.2?} ε");
    assert!(worst[0] <= 4.0, "0.1 to 1 rad from lock: {} ε", worst[0]);
}

/// At lock exactly the third angle, as the sequence names it, is 0.
#[test]
fn at_gimbal_lock_the_third_angle_is_zero() {
    // Matrices exactly at lock: the middle turn written with exact zeros and
    // ones (sin and cos of π/2 or π are not exact in f64), the outer two
    // turned by random angles; each product element is then a single
    // product or exactly zero where the lock makes it so.
    let exact_turn = |axis: usize, lock: f64| -> [[f64; 3]; 3] {
        let (s, c) = if lock == 0.0 {
            (0.0, 1.0)
        } else if lock == PI {
            (0.0, -1.0)
        } else if lock > 0.0 {
            (1.0, 0.0)
        } else {
            (-1.0, 0.0)
        };
        match axis {
            0 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
            1 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
            _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
        }
    };
    let mut rng = Rng::new(0x0010_c4ed);
    for sequence in Sequence::ALL {
        let axes = sequence.axes().map(|a| a as usize);
        let mut hits = 0;
        for lock in locks(sequence) {
            for _ in 0..50 {
                let (alpha, gamma) = (rng.0.uniform(-PI, PI), rng.0.uniform(-PI, PI));
                let middle = exact_turn(axes[1], lock);
                let (first, third) = (elementary(axes[0], alpha), elementary(axes[2], gamma));
                let m = match sequence.convention() {
                    Convention::Intrinsic => mul(mul(first, middle), third),
                    Convention::Extrinsic => mul(mul(third, middle), first),
                };
                let e = Transform::<S, R>::from_rows_unchecked(m);
                for angles in [
                    EulerAngles::from_transform(e, sequence),
                    EulerAngles::from_euler_parameters(
                        EulerParameters::from_transform(e),
                        sequence,
                    ),
                ] {
                    let a = angles.angles();
                    assert!(
                        max_diff(angles.to_transform(), e) <= 8.0 * EPS,
                        "{sequence}: {a:?}"
                    );
                    if a[1] == lock {
                        hits += 1;
                        assert_eq!(a[2], 0.0, "{sequence} at lock {lock}: {a:?}");
                    }
                }
            }
        }
        // Most land on the lock exactly; every sequence has some that do.
        assert!(hits >= 50, "{sequence}: {hits} of 200 exactly at lock");
    }
    // The identity is at lock for every proper sequence: all three 0.
    for sequence in Sequence::ALL.into_iter().filter(|s| s.is_proper()) {
        let a = EulerAngles::from_transform(Transform::<S, R>::identity(), sequence).angles();
        assert_eq!(a.map(f64::abs), [0.0; 3], "{sequence}");
    }
}

/// R_k(α) written out, and each sequence's product of them in its order:
/// an independent statement of the module's equations.
fn elementary(axis: usize, angle: f64) -> [[f64; 3]; 3] {
    let (s, c) = angle.sin_cos();
    match axis {
        0 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        1 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    }
}

fn mul(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    core::array::from_fn(|i| core::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

#[test]
fn the_rotation_of_given_angles_is_the_product_of_the_turns() {
    let mut rng = Rng::new(0x00dd_ba11);
    for sequence in Sequence::ALL {
        let axes = sequence.axes().map(|a| match a {
            Axis::E1 => 0,
            Axis::E2 => 1,
            Axis::E3 => 2,
        });
        for _ in 0..2000 {
            let a = [
                rng.0.uniform(-PI, PI),
                rng.0.uniform(-PI, PI),
                rng.0.uniform(-PI, PI),
            ];
            let [r1, r2, r3] = [0, 1, 2].map(|n| elementary(axes[n], a[n]));
            let expected = match sequence.convention() {
                Convention::Intrinsic => mul(mul(r1, r2), r3),
                Convention::Extrinsic => mul(mul(r3, r2), r1),
            };
            let got = EulerAngles::<S, R>::try_new(sequence, a)
                .unwrap()
                .to_transform();
            let d = max_diff(got, Transform::from_rows_unchecked(expected));
            assert!(d <= 4.0 * EPS, "{sequence}: {d}");
        }
    }
    // The aerospace direction-cosine matrix C^n_b in closed form (e.g.
    // Stevens and Lewis, "Aircraft Control and Simulation", eq. 1.3-20).
    for _ in 0..2000 {
        let (psi, theta, phi) = (
            rng.0.uniform(-PI, PI),
            rng.0.uniform(-1.5, 1.5),
            rng.0.uniform(-PI, PI),
        );
        let (sps, cps) = psi.sin_cos();
        let (sth, cth) = theta.sin_cos();
        let (sph, cph) = phi.sin_cos();
        let dcm = [
            [
                cth * cps,
                sph * sth * cps - cph * sps,
                cph * sth * cps + sph * sps,
            ],
            [
                cth * sps,
                sph * sth * sps + cph * cps,
                cph * sth * sps - sph * cps,
            ],
            [-sth, sph * cth, cph * cth],
        ];
        let got = EulerAngles::<S, R>::try_yaw_pitch_roll(psi, theta, phi)
            .unwrap()
            .to_transform();
        assert!(max_diff(got, Transform::from_rows_unchecked(dcm)) <= 4.0 * EPS);
    }
}

/// SciPy 1.17.1 on the example of its documentation,
/// `Rotation.from_euler('zyx', [90, 45, 30], degrees=True).as_quat()`
/// (lower case is extrinsic there; scalar last): printed by SciPy as
/// `[0.43045933 0.09229596 0.70105738 0.56098553]`, and to 17 digits below.
#[test]
fn scipy_from_euler_example() {
    let sequence =
        Sequence::try_new([Axis::E3, Axis::E2, Axis::E1], Convention::Extrinsic).unwrap();
    let angles = [90f64, 45.0, 30.0].map(f64::to_radians);
    let q = EulerAngles::<S, R>::try_new(sequence, angles)
        .unwrap()
        .to_euler_parameters()
        .to_wxyz();
    let [x, y, z, w] = SCIPY_ZYX_90_45_30;
    let expected = [w, x, y, z];
    let sign = q[0].signum();
    for (got, want) in q.iter().zip(expected) {
        assert!((sign * got - want).abs() <= 2.0 * EPS, "{q:?}");
    }
    let back = EulerAngles::from_euler_parameters(
        EulerParameters::<S, R>::try_from_wxyz(q).unwrap(),
        sequence,
    );
    for (got, want) in back.angles().iter().zip(angles) {
        assert!((got - want).abs() <= 4.0 * EPS, "{:?}", back.angles());
    }
}

/// The sequence SciPy names `name` (upper case intrinsic, lower extrinsic).
fn scipy_sequence(name: &str) -> Sequence {
    let axis = |c: char| match c.to_ascii_lowercase() {
        'x' => Axis::E1,
        'y' => Axis::E2,
        _ => Axis::E3,
    };
    let c: Vec<char> = name.chars().collect();
    let order = if c[0].is_ascii_uppercase() {
        Convention::Intrinsic
    } else {
        Convention::Extrinsic
    };
    Sequence::try_new([axis(c[0]), axis(c[1]), axis(c[2])], order).unwrap()
}

/// Beside SciPy 1.17.1's `as_euler` on the same Euler parameters
/// (`tests/data/scipy_as_euler.txt`: 40 random and 40 near-lock rotations
/// per sequence, SciPy's angles to 17 digits): both sets of angles
/// rebuilt by `to_transform` and compared with E(q). SciPy sets the third
/// angle to 0 within 10⁻⁷ of lock, which costs it up to 10⁻⁷ there.
#[test]
fn beside_scipy_as_euler_on_the_same_inputs() {
    let text = include_str!("data/scipy_as_euler.txt");
    let (mut ours, mut theirs, mut count) = ([0.0f64; 2], [0.0f64; 2], [0usize; 2]);
    for (n, line) in text.lines().filter(|l| !l.starts_with('#')).enumerate() {
        let f: Vec<&str> = line.split_whitespace().collect();
        let sequence = scipy_sequence(f[0]);
        let x: Vec<f64> = f[1..].iter().map(|v| v.parse().unwrap()).collect();
        let q = EulerParameters::<S, R>::try_from_wxyz([x[0], x[1], x[2], x[3]]).unwrap();
        let e = q.to_transform();
        let scipy = EulerAngles::<S, R>::try_new(sequence, [x[4], x[5], x[6]]).unwrap();
        // The second 40 of each sequence's 80 are the near-lock ones.
        let k = usize::from(n % 80 >= 40);
        count[k] += 1;
        for mine in [
            EulerAngles::from_euler_parameters(q, sequence),
            EulerAngles::from_transform(e, sequence),
        ] {
            assert!(
                in_range(sequence, mine.angles()),
                "{sequence}: {:?}",
                mine.angles()
            );
            ours[k] = ours[k].max(max_diff(mine.to_transform(), e) / EPS);
        }
        theirs[k] = theirs[k].max(max_diff(scipy.to_transform(), e) / EPS);
    }
    assert_eq!(count, [960, 960]);
    println!(
        "beside SciPy, rebuilt rotation's worst element error against E(q): random {:.2} ε (SciPy {:.2} ε); \
         10⁻¹²–10⁻⁸ rad from lock {:.2} ε (SciPy {:.3e} ε)",
        ours[0], theirs[0], ours[1], theirs[1]
    );
    assert!(ours[1] <= 8.0 && ours[1] < theirs[1], "{ours:?} {theirs:?}");
    assert!(ours[0] <= theirs[0] + 0.5, "{ours:?} {theirs:?}");
}

#[test]
fn bad_input_is_refused() {
    assert_eq!(
        Sequence::try_new([Axis::E1, Axis::E1, Axis::E2], Convention::Intrinsic),
        Err(EulerAnglesError::RepeatedAxis { position: 0 })
    );
    assert_eq!(
        Sequence::try_new([Axis::E1, Axis::E2, Axis::E2], Convention::Extrinsic),
        Err(EulerAnglesError::RepeatedAxis { position: 1 })
    );
    assert_eq!(
        EulerAngles::<S, R>::try_new(Sequence::YAW_PITCH_ROLL, [0.0, f64::NAN, 0.0]),
        Err(EulerAnglesError::NotFinite { index: 1 })
    );
    assert_eq!(
        EulerAngles::<S, R>::try_yaw_pitch_roll(f64::INFINITY, 0.0, 0.0),
        Err(EulerAnglesError::NotFinite { index: 0 })
    );
    assert!(EulerAnglesError::NotFinite { index: 2 }
        .to_string()
        .contains("angle 2"));
    let text = format!(
        "{:?}",
        EulerAngles::<S, R>::try_yaw_pitch_roll(0.1, 0.2, 0.3).unwrap()
    );
    assert!(
        // The bases by their symbols, `frame! { S = "s"; R = "r"; }`.
        text.starts_with("EulerAngles<s, r>(intrinsic z-y-x, [0.1, 0.2, 0.3])"),
        "{text}"
    );
}

/// SciPy 1.17.1, `from_euler('zyx', [90, 45, 30], degrees=True).as_quat()`.
const SCIPY_ZYX_90_45_30: [f64; 4] = [
    0.43045933457687935,
    0.09229595564125731,
    0.7010573846499778,
    0.560985526796931,
];

/// Matrices that are rotations only to within their own η (E(q) of
/// parameters normalised in f64, η up to about 3 ε): the angles reproduce
/// them within 4 ε + 40 η, since near lock the elements the angles are
/// read from carry η to the others (up to η/|cos β| ≤ 20 η for each of
/// the first and third angles).
#[test]
fn matrices_a_few_eps_from_orthonormal() {
    let mut rng = Rng::new(0x00e7_a5e5);
    let mut worst = 0.0f64;
    for sequence in Sequence::ALL {
        for n in 0..20_000 {
            let q = [0; 4].map(|_| rng.0.uniform(-1.0, 1.0));
            let e = if n % 2 == 0 {
                EulerParameters::<S, R>::try_normalize_wxyz(q)
                    .unwrap()
                    .to_transform()
            } else {
                // Near lock: 10⁻¹ … 10⁻⁹ from it.
                let lock = locks(sequence)[n % 4 / 2];
                let offset =
                    10f64.powf(rng.0.uniform(-9.0, -1.0)) * if lock > 0.0 { -1.0 } else { 1.0 };
                let given = [
                    rng.0.uniform(-PI, PI),
                    lock + offset,
                    rng.0.uniform(-PI, PI),
                ];
                let exact = EulerAngles::<S, R>::try_new(sequence, given)
                    .unwrap()
                    .to_euler_parameters();
                EulerParameters::<S, R>::try_normalize_wxyz(exact.to_wxyz())
                    .unwrap()
                    .to_transform()
            };
            let eta = e
                .orthonormality_error()
                .max(e.transpose().orthonormality_error());
            let d = max_diff(EulerAngles::from_transform(e, sequence).to_transform(), e);
            worst = worst.max((d - 4.0 * EPS) / eta.max(EPS));
        }
    }
    println!("a few ε from orthonormal: error − 4 ε ≤ {worst:.2} η");
    assert!(worst <= 40.0, "{worst} η");
}

/// `to_transform` in `f32` where an element's products cancel (issue 29:
/// intrinsic y-x-y (−2.4074803e-36, −70234860000.0, 1.0963853e-26) gave an
/// element 0.527 ulp from the product of the rounded sines and cosines,
/// beyond the half ulp then promised): within the half ulp plus the
/// pair's own rounding, 16 ε² of the products' size, as the doc now says,
/// checked against the product formed exactly, in `f32` and in `f64`.
#[test]
fn to_transform_where_the_products_cancel() {
    let y_x_y = Sequence::try_new([Axis::E2, Axis::E1, Axis::E2], Convention::Intrinsic).unwrap();
    let angles = [-2.4074803e-36f32, -70234860000.0, 1.0963853e-26];
    common::contracts::to_transform_is_the_rounded_product(y_x_y, angles);
    common::contracts::to_transform_is_the_rounded_product(y_x_y, angles.map(f64::from));
}

/// Angles in degrees, as a data sheet gives them: the quarter and half
/// turns come out as the `f64` nearest π/2 and π (so that gimbal lock at a
/// pitch of 90° is lock), and any angle's rotation is within 4 ε of the
/// rotation at the exact x · π/180, formed in double-double; `to_degrees`
/// comes back within an ulp of the degrees given.
#[test]
fn angles_in_degrees() {
    use common::double_double::Dd;
    let ypr = Sequence::YAW_PITCH_ROLL;
    let lock = EulerAngles::<S, R>::try_from_degrees(ypr, [30.0, 90.0, -180.0]).unwrap();
    assert_eq!(lock.angles(), [PI / 6.0, FRAC_PI_2, -PI]);
    let mut rng = SplitMix64::new(30);
    for _ in 0..10_000 {
        let degrees: [f64; 3] = core::array::from_fn(|_| rng.uniform(-720.0, 720.0));
        let a = EulerAngles::<S, R>::try_from_degrees(ypr, degrees).unwrap();
        let exact: [f64; 3] = degrees.map(|d| (Dd::from(d) * Dd::PI / 180.0).to_f64());
        let by_radians = EulerAngles::<S, R>::try_new(ypr, exact).unwrap();
        let e = a.to_transform().to_rows();
        let f = by_radians.to_transform().to_rows();
        let apart = (0..9).fold(0.0f64, |w, n| {
            w.max((e[n / 3][n % 3] - f[n / 3][n % 3]).abs())
        });
        // Each rotation is within 4 ε of its exact one, and they differ by
        // the angles' own difference; x · π/180 is within an ulp of each.
        let moved: f64 = a
            .angles()
            .iter()
            .zip(exact)
            .map(|(x, y)| (x - y).abs())
            .sum();
        let ulp = |x: f64| 2f64.powi(x.abs().log2().floor() as i32) * f64::EPSILON;
        assert!(a
            .angles()
            .iter()
            .zip(exact)
            .all(|(x, y)| (x - y).abs() <= ulp(y)));
        assert!(
            apart <= 8.0 * f64::EPSILON + moved,
            "{degrees:?}: {apart:e}"
        );
        for (back, given) in a.to_degrees().iter().zip(degrees) {
            assert!(
                (back - given).abs() <= 2.0 * f64::EPSILON * given.abs(),
                "{back} {given}"
            );
        }
    }
    assert_eq!(
        EulerAngles::<S, R>::try_from_degrees(ypr, [0.0, f64::NAN, 0.0]),
        Err(EulerAnglesError::NotFinite { index: 1 })
    );
    let a = EulerAngles::<S, R, f32>::try_from_degrees(ypr, [45.0, -90.0, 180.0]).unwrap();
    assert_eq!(
        a.angles(),
        [
            core::f32::consts::FRAC_PI_4,
            -core::f32::consts::FRAC_PI_2,
            core::f32::consts::PI
        ]
    );
}
