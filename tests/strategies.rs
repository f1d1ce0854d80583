//! The exported strategies (feature `proptest`): rotations uniform on
//! SO(3), checked against the Haar measure's law of the angle,
//! P(ϑ ≤ t) = (t − sin t)/π, by a Kolmogorov–Smirnov test, and the mean
//! of every element (0 under Haar); every value passes the checked
//! constructors.
//!
//! Run with `cargo test --features proptest --test strategies`.
#![cfg(feature = "proptest")]

use core::f64::consts::PI;

use hassenpflug::strategies;
use hassenpflug::{EulerParameters, Rotation, Transform};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{TestRng, TestRunner};

hassenpflug::frame! {
    pub Ned = "ned";
    pub Frd = "frd";
}

fn sample<V, St: Strategy<Value = V>>(strategy: St, n: usize) -> Vec<V> {
    let mut runner = TestRunner::new_with_rng(
        proptest::test_runner::Config::default(),
        TestRng::deterministic_rng(proptest::test_runner::RngAlgorithm::ChaCha),
    );
    (0..n)
        .map(|_| strategy.new_tree(&mut runner).unwrap().current())
        .collect()
}

#[test]
fn rotations_are_uniform_on_so3() {
    const N: usize = 20_000;
    let rotations: Vec<Rotation<Ned>> = sample(strategies::rotation::<Ned>(), N);
    let mut angles: Vec<f64> = rotations.iter().map(|r| r.axis_angle().1).collect();
    angles.sort_by(f64::total_cmp);
    // Kolmogorov–Smirnov against F(t) = (t − sin t)/π.
    let d = angles
        .iter()
        .enumerate()
        .map(|(i, &t)| {
            let f = (t - t.sin()) / PI;
            (f - i as f64 / N as f64)
                .abs()
                .max((f - (i + 1) as f64 / N as f64).abs())
        })
        .fold(0.0f64, f64::max);
    // The 1 % critical value is 1.63/√N; the seed is fixed, so this is
    // one draw, not a flaky test.
    let critical = 1.63 / (N as f64).sqrt();
    println!("KS distance of the angle {d:.4} (1 % critical {critical:.4})");
    assert!(d < critical, "KS {d} ≥ {critical}");
    // Under Haar every element has mean 0 and variance 1/3: the means of
    // N draws are within 4σ = 4/√(3N).
    for i in 0..3 {
        for j in 0..3 {
            let mean = rotations.iter().map(|r| r.to_rows()[i][j]).sum::<f64>() / N as f64;
            assert!(
                mean.abs() < 4.0 / (3.0 * N as f64).sqrt(),
                "mean of ({i}, {j}): {mean}"
            );
        }
    }
}

#[test]
fn every_value_passes_the_checked_constructors() {
    for e in sample(strategies::transform::<Ned, Frd>(), 2000) {
        assert!(Transform::<Ned, Frd>::try_from_rows(e.to_rows()).is_ok());
    }
    for q in sample(strategies::euler_parameters::<Ned, Frd>(), 2000) {
        assert!(EulerParameters::<Ned, Frd>::try_from_wxyz(q.to_wxyz()).is_ok());
    }
    for x in sample(strategies::pose::<Ned, Frd>(100.0), 2000) {
        assert!(x.is_finite());
        assert!(x.origin().to_array().iter().all(|v| v.abs() <= 100.0));
    }
    for m in sample(strategies::rigid_motion::<Ned>(5.0), 500) {
        assert!(m.translation().norm() <= 5.0 * 3f64.sqrt());
    }
    for p in sample(strategies::point::<Ned>(-2.0), 500) {
        assert!(p.to_array().iter().all(|v| v.abs() <= 2.0));
    }
    for w in sample(strategies::angular_velocity::<Frd, Frd, Ned>(3.0), 500) {
        assert!(w.to_array().iter().all(|v| v.abs() <= 3.0));
    }
    for x in sample(strategies::twist::<Frd, Frd, Ned>(3.0, 10.0), 500) {
        let a = x.to_array();
        assert!(a[..3].iter().all(|v| v.abs() <= 3.0) && a[3..].iter().all(|v| v.abs() <= 10.0));
    }
    for x in sample(
        strategies::spatial_acceleration::<Frd, Frd, Ned>(1.0, 9.81),
        500,
    ) {
        let a = x.to_array();
        assert!(a[..3].iter().all(|v| v.abs() <= 1.0) && a[3..].iter().all(|v| v.abs() <= 9.81));
    }
    for j in sample(strategies::joint::<Ned, Frd>(2.0), 500) {
        assert!((j.axis().norm() - 1.0).abs() <= 4.0 * f64::EPSILON);
        assert!(j.pose(0.7).is_finite());
    }
}
