//! The conversions of `hassenpflug::interop` (features `mint`, `nalgebra`,
//! `glam`) on numbers from arbitrary bytes: each `TryFrom` accepts exactly
//! what the checked constructor accepts for the same numbers read by (row,
//! column), never panics, and what it accepts converts back to the same
//! numbers. Run by `fuzz/fuzz_targets/interop.rs` and, on random bytes,
//! by `tests/interop.rs`.

#![allow(dead_code)]

use hassenpflug::{EulerParameters, Pose, Transform};
use nalgebra as na;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

/// Nine numbers from the bytes (8 each; zeros past the end), made of
/// raw bits, small integers and a rotation's elements.
fn numbers(data: &[u8]) -> [f64; 16] {
    core::array::from_fn(|n| {
        let mut b = [0u8; 8];
        for (k, byte) in b.iter_mut().enumerate() {
            *byte = data.get(8 * n + k).copied().unwrap_or(0);
        }
        match b[0] % 4 {
            0 => f64::from_bits(u64::from_le_bytes(b)),
            1 => f64::from(b[1] as i8) / 64.0,
            2 => {
                [0.0, 1.0, -1.0, 0.5, f64::NAN, f64::INFINITY, 1e-300, 1e300][usize::from(b[1] % 8)]
            }
            _ => (f64::from(b[1]) * 0.0245).cos(),
        }
    })
}

pub fn check(data: &[u8]) {
    let x = numbers(data);
    let rows: [[f64; 3]; 3] = core::array::from_fn(|i| core::array::from_fn(|j| x[3 * i + j]));
    let expected = Transform::<S, R>::try_from_rows(rows);
    // nalgebra's Matrix3::new takes rows; its storage is by columns.
    let m = na::Matrix3::new(
        rows[0][0], rows[0][1], rows[0][2], rows[1][0], rows[1][1], rows[1][2], rows[2][0],
        rows[2][1], rows[2][2],
    );
    let got = Transform::<S, R>::try_from(m);
    assert_eq!(got, expected);
    assert_eq!(
        Transform::<S, R>::try_from(na::Rotation3::from_matrix_unchecked(m)),
        expected
    );
    let g = glam::DMat3::from_cols_array_2d(&core::array::from_fn(|j| {
        core::array::from_fn(|i| rows[i][j])
    }));
    assert_eq!(Transform::<S, R>::try_from(g), expected);
    let mint_rows = mint::RowMatrix3::from(rows);
    assert_eq!(Transform::<S, R>::try_from(mint_rows), expected);
    if let Ok(e) = got {
        assert_eq!(na::Matrix3::from(e), m);
        assert_eq!(glam::DMat3::from(e), g);
    }
    let q = [x[9], x[10], x[11], x[12]];
    let expected = EulerParameters::<S, R>::try_from_wxyz(q);
    let nq = na::UnitQuaternion::new_unchecked(na::Quaternion::new(q[0], q[1], q[2], q[3]));
    assert_eq!(EulerParameters::<S, R>::try_from(nq), expected);
    let gq = glam::DQuat::from_xyzw(q[1], q[2], q[3], q[0]);
    assert_eq!(EulerParameters::<S, R>::try_from(gq), expected);
    let mq = mint::Quaternion {
        v: mint::Vector3 {
            x: q[1],
            y: q[2],
            z: q[3],
        },
        s: q[0],
    };
    assert_eq!(EulerParameters::<S, R>::try_from(mq), expected);
    let affine = glam::DAffine3::from_mat3_translation(g, glam::DVec3::new(x[13], x[14], x[15]));
    match Pose::<S, R>::try_from(affine) {
        Ok(pose) => {
            assert!(pose.is_finite());
            assert_eq!(glam::DAffine3::from(pose), affine);
        }
        Err(_) => assert!(
            Transform::<S, R>::try_from(g).is_err()
                || !(x[13].is_finite() && x[14].is_finite() && x[15].is_finite())
        ),
    }
}
