//! The documented contracts of every fallible entry point
//! (`support/src/contracts.rs`), on stable: a deterministic sweep of
//! special values in every slot (sampled, since the products are too big
//! to enumerate), the eight reproducers of the bad-input campaign, and a
//! replay of the committed fuzz corpus (`tests/data/corpus/<family>/`),
//! so that every input the fuzzers kept is checked by CI.

use hassenpflug_test_support as common;

use common::contracts::{self, lit, Real, FAMILIES, SPECIAL};
use common::SplitMix64;

/// A special value of `SPECIAL`, drawn by the shared SplitMix64.
fn special<T: Real>(mix: &mut SplitMix64) -> T {
    lit(*mix.pick(&SPECIAL))
}

/// Matrices whose nine elements are special values, and rotations with
/// one, two or three elements replaced by one.
fn special_matrices<T: Real>(n: usize, seed: u64) -> Vec<[[T; 3]; 3]> {
    let mut mix = SplitMix64::new(seed);
    let rotation: [[T; 3]; 3] = [
        [lit(0.36), lit(0.48), lit(-0.8)],
        [lit(-0.8), lit(0.6), lit(0.0)],
        [lit(0.48), lit(0.64), lit(0.6)],
    ];
    (0..n)
        .map(|k| {
            if k % 2 == 0 {
                core::array::from_fn(|_| core::array::from_fn(|_| special(&mut mix)))
            } else {
                let mut m = rotation;
                for _ in 0..=(k / 2) % 3 {
                    let i = (mix.next_u64() % 9) as usize;
                    m[i / 3][i % 3] = special(&mut mix);
                }
                m
            }
        })
        .collect()
}

#[test]
fn special_values_in_every_slot_of_a_matrix() {
    for m in special_matrices::<f64>(40_000, 1) {
        contracts::rotation_matrix_for(m);
        contracts::inverse_for(m);
    }
    for m in special_matrices::<f32>(40_000, 2) {
        contracts::rotation_matrix_for(m);
        contracts::inverse_for(m);
    }
}

/// Bytes that make the decoders pick special values in every slot: a mode
/// byte of 1 (special) before each index.
fn special_bytes(mix: &mut SplitMix64, len: usize) -> Vec<u8> {
    (0..len)
        .map(|i| {
            if i % 2 == 0 {
                if mix.next_u64().is_multiple_of(5) {
                    (mix.next_u64() % 256) as u8
                } else {
                    1
                }
            } else {
                (mix.next_u64() % 256) as u8
            }
        })
        .collect()
}

#[test]
fn special_values_in_every_family() {
    let mut mix = SplitMix64::new(3);
    for (name, family) in FAMILIES {
        for _ in 0..20_000 {
            let bytes = special_bytes(&mut mix, 160);
            if std::panic::catch_unwind(|| family(&bytes)).is_err() {
                panic!("{name}: contract broken by {bytes:?}");
            }
        }
    }
}

#[test]
fn random_bytes_in_every_family() {
    let mut mix = SplitMix64::new(4);
    for (name, family) in FAMILIES {
        for _ in 0..20_000 {
            let bytes: Vec<u8> = (0..200).map(|_| (mix.next_u64() % 256) as u8).collect();
            if std::panic::catch_unwind(|| family(&bytes)).is_err() {
                panic!("{name}: contract broken by {bytes:?}");
            }
        }
    }
}

#[test]
fn the_committed_corpus_keeps_every_contract() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/corpus");
    let mut replayed = 0;
    for (name, family) in FAMILIES {
        let Ok(dir) = std::fs::read_dir(root.join(name)) else {
            continue;
        };
        for entry in dir {
            let path = entry.unwrap().path();
            let bytes = std::fs::read(&path).unwrap();
            if std::panic::catch_unwind(|| family(&bytes)).is_err() {
                panic!("{name}: contract broken by {}", path.display());
            }
            replayed += 1;
        }
    }
    println!("replayed {replayed} corpus inputs");
}

/// The eight results of the bad-input campaign (issue 17) that broke what
/// the docs promised, each now within its contract.
mod reproducers {
    use hassenpflug::{Column, Rotation, RotationMatrixError, Tensor, Transform};
    use hassenpflug_frames::{Ecef, Geodetic};

    hassenpflug::frame! { S; R; }

    #[test]
    fn one_a_unit_axis_at_subnormal_angles() {
        let r = Rotation::<S>::try_from_rows([[1., 1e-320, 1e-320], [0., 1., 0.], [0., 0., 1.]])
            .unwrap();
        let (axis, _) = r.axis_angle();
        assert!(
            (axis.norm_squared() - 1.0).abs() <= 2.0 * f64::EPSILON,
            "{axis:?}"
        );
        let q = Rotation::<S, f32>::try_orthonormalize([
            [1., 1e-45, 1e-45],
            [0., 1., 0.],
            [0., 0., 1.],
        ])
        .unwrap();
        let (axis, _) = q.axis_angle();
        assert!(
            (axis.norm_squared() - 1.0).abs() <= 2.0 * f32::EPSILON,
            "{axis:?}"
        );
    }

    #[test]
    fn two_and_three_inverses_of_rows_of_any_scales() {
        let diag = |a: f64, b: f64, c: f64| [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]];
        let inverse = Tensor::<S, R>::from_rows(diag(1e-160, 1e-160, 1.0)).try_inverse();
        assert_eq!(inverse.unwrap().to_rows(), diag(1e160, 1e160, 1.0));
        let inverse = Tensor::<S, R>::from_rows(diag(1e300, 1e300, 1e-10)).try_inverse();
        assert_eq!(
            inverse.unwrap().to_rows(),
            diag(1.0 / 1e300, 1.0 / 1e300, 1e10)
        );
    }

    #[test]
    fn four_and_six_orthonormalize_does_not_depend_on_the_scale() {
        let diag = |a: f64, b: f64, c: f64| [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]];
        let unit = Transform::<S, R>::try_orthonormalize(diag(1.0, 1.0, 1e-30)).unwrap();
        let small = Transform::<S, R>::try_orthonormalize(diag(1e-100, 1e-100, 1e-130)).unwrap();
        assert_eq!(unit, small);
        assert_eq!(unit, Transform::identity());
        let f = |a: f32, b: f32, c: f32| [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]];
        let small = Transform::<S, R, f32>::try_orthonormalize(f(1e-11, 1e-11, 1e-31)).unwrap();
        assert_eq!(small, Transform::identity());
        // Nearly singular f32 matrices of either orientation: the same
        // answer at every power-of-two scale.
        for (k, m) in [
            [[1.0f32, 2.0, 3.0], [2.0, 4.0, 6.000001], [1.0, 0.5, 0.25]],
            [[1.0, 1.0, 0.0], [1.0, 1.000001, 0.0], [0.0, 0.0, -1e-6]],
            [[3.0, 1e-7, 2.0], [6.0, 2e-7, 4.0000005], [1.0, 1.0, 1.0]],
        ]
        .into_iter()
        .enumerate()
        {
            // The same rotation, or the same refusal (whose determinant, in
            // f32, underflows at the smaller scales).
            let kind = |r: Result<Transform<S, R, f32>, RotationMatrixError<f32>>| {
                r.map(|q| q.to_rows())
                    .map_err(|e| matches!(e, RotationMatrixError::Degenerate { .. }))
            };
            let base = kind(Transform::<S, R, f32>::try_orthonormalize(m));
            for e in -120..=120 {
                let s = 2f32.powi(e / 2) * 2f32.powi(e - e / 2);
                let scaled = m.map(|r| r.map(|x| x * s));
                assert_eq!(
                    kind(Transform::<S, R, f32>::try_orthonormalize(scaled)),
                    base,
                    "matrix {k} at 2^{e}"
                );
            }
        }
    }

    #[test]
    fn five_ill_conditioned_matrices_give_a_rotation() {
        for m in [
            [
                [1e20, 0.0, -1e-20],
                [1.001e20, 1e-40, -1e-20],
                [-1e20, -1.0, -1.0],
            ],
            [
                [1e20, 0.0, -1e-10],
                [1e20 * (1.0 + 1e-9), 1e-20, -1e-10],
                [-1e20, -1.0, -1.0],
            ],
        ] {
            let q = Transform::<S, R>::try_orthonormalize(m).unwrap();
            assert!(Transform::<S, R>::try_from_rows(q.to_rows()).is_ok());
            // The well-determined direction: the first column, M's own
            // first column (which dominates M by 10²⁰) normalised.
            let first = Column::<S>::new(m[0][0], m[1][0], m[2][0])
                .try_normalize()
                .unwrap();
            assert!(
                (q.column(0) - first).norm() <= 4.0 * f64::EPSILON,
                "{:?}",
                q.to_rows()
            );
        }
    }

    /// The polar factor of R₁·diag(1, σ₂, σ₃)·R₂ is R₁·R₂; it is determined
    /// to about ε/(σ₂ + σ₃) (Higham 2008, "Functions of Matrices", 8.1), and
    /// orthonormalize keeps within 8 times that.
    #[test]
    fn seven_accuracy_within_the_conditioning_of_the_polar_factor() {
        let r1 = Rotation::<S>::try_from_axis_angle(Column::new(0.3, -0.5, 0.8), 1.1).unwrap();
        let r2 = Rotation::<S>::try_from_axis_angle(Column::new(-0.7, 0.2, 0.4), 2.3).unwrap();
        let exact = r1 * r2;
        let mut worst: f64 = 0.0;
        for e3 in (0..=14).step_by(2) {
            for e2 in 0..=e3 {
                let (s2, s3) = (10f64.powi(-e2), 10f64.powi(-e3));
                let d = Rotation::<S>::from_rows_unchecked([
                    [1.0, 0.0, 0.0],
                    [0.0, s2, 0.0],
                    [0.0, 0.0, s3],
                ]);
                let m = (r1 * d * r2).to_rows();
                let bound = 8.0 * f64::EPSILON * (1.0 + 1.0 / (s2 + s3));
                match Rotation::<S>::try_orthonormalize(m) {
                    Ok(q) => {
                        let error = q.angle_to(exact);
                        worst = worst.max(error / bound);
                        assert!(
                            error <= bound,
                            "σ₂ 1e-{e2}, σ₃ 1e-{e3}: {error:e} > {bound:e}"
                        );
                    }
                    // Refused only where det M = σ₂σ₃ is within its rounding.
                    Err(_) => assert!(s2 * s3 < 1e-14, "σ₂ 1e-{e2}, σ₃ 1e-{e3} refused"),
                }
            }
        }
        println!("worst error / bound: {worst:.3}");
    }

    #[test]
    fn eight_geodetic_latitude_for_a_tiny_z() {
        let x = hassenpflug::Point::<Ecef>::new(20000.0, 0.0, 1.6e-153);
        let g = Geodetic::try_from_ecef(x).unwrap();
        let back = g.to_ecef();
        assert!(
            (back - x).norm() <= 8.0 * f64::EPSILON * 6_378_137.0,
            "{back:?}"
        );
        let on_plane = Geodetic::try_from_ecef(hassenpflug::Point::new(20000.0, 0.0, 0.0)).unwrap();
        assert!((g.latitude() - on_plane.latitude()).abs() <= 1e-15);
        assert_eq!(g.height(), on_plane.height());
    }
}

/// The norm of `EulerParameters::try_exp` is within 2 ε of 1,
/// as its docs say, in `f64` and in `f32`, over rotation vectors of
/// lengths 10⁻³⁰ to 10³⁰.
#[test]
fn from_rotation_vector_is_unit_within_two_epsilon() {
    use hassenpflug::{Column, EulerParameters};
    hassenpflug::frame! { S; R; }
    let mut mix = SplitMix64::new(5);
    let mut unit = || mix.signed();
    // ||q| − 1| of f32 parameters, the norm taken exactly in f64, in f32's ε.
    let deviation32 = |q: [f32; 4]| {
        let n = q.iter().map(|&x| f64::from(x).powi(2)).sum::<f64>().sqrt();
        (n - 1.0).abs() / f64::from(f32::EPSILON)
    };
    let (mut worst64, mut worst32) = (0.0f64, 0.0f64);
    for _ in 0..1_000_000 {
        let s = 10f64.powf(unit() * 30.0);
        let u = [unit() * s, unit() * s, unit() * s];
        let q = EulerParameters::<S, R>::try_exp(Column::from_array(u)).unwrap();
        // |q| − 1 from |q|² − 1, which the f64 sum rounds by ε at most.
        worst64 = worst64.max((q.norm_error() / 2.0).abs() / f64::EPSILON);
        let v = u.map(|x| x as f32);
        let q = EulerParameters::<S, R, f32>::try_exp(Column::from_array(v)).unwrap();
        worst32 = worst32.max(deviation32(q.to_wxyz()));
    }
    println!("max ||q| − 1|: f64 {worst64:.2} ε, f32 {worst32:.2} ε");
    assert!(worst64 <= 2.0 && worst32 <= 2.0, "{worst64} {worst32}");
    // Over the whole exponent range of each scalar, the largest lengths
    // included, where sin(ϑ/2)/ϑ is subnormal (ϑ > 2¹⁰²² in f64, 2¹²⁶ in
    // f32): the fuzzer found ‖q‖ − 1 = −2.25 ε at ū = (−1.68·10³⁰⁸, 0, 0)
    // before the axis was taken first there.
    let (mut worst64, mut worst32, mut huge) = (0.0f64, 0.0f64, 0);
    for _ in 0..1_000_000 {
        let e = unit();
        let u = [unit(), unit(), unit()].map(|x| x * 2f64.powf(e * 1024.0));
        if let Ok(q) = EulerParameters::<S, R>::try_exp(Column::from_array(u)) {
            worst64 = worst64.max((q.norm_error() / 2.0).abs() / f64::EPSILON);
            huge += usize::from(Column::<S>::from_array(u).norm() > 2f64.powi(1022));
        }
        let v = [unit(), unit(), unit()].map(|x| (x * 2f64.powf(e * 128.0)) as f32);
        if let Ok(q) = EulerParameters::<S, R, f32>::try_exp(Column::from_array(v)) {
            worst32 = worst32.max(deviation32(q.to_wxyz()));
        }
    }
    println!("over the whole range ({huge} f64 lengths beyond 2^1022): f64 {worst64:.2} ε, f32 {worst32:.2} ε");
    assert!(huge > 100, "{huge}");
    assert!(worst64 <= 2.0 && worst32 <= 2.0, "{worst64} {worst32}");
}
