//! Many columns at once, stored as a structure of arrays: the first
//! elements of N columns in one array, the second in another, the third
//! in a third, so that E · x̄ runs as whole-register multiply-adds.

use super::matrix::{self, M3};
use super::scalar::Scalar;

/// N columns by their elements: column i is `[x[i], y[i], z[i]]`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C)]
pub struct Soa<T, const N: usize> {
    /// The first elements.
    pub x: [T; N],
    /// The second elements.
    pub y: [T; N],
    /// The third elements.
    pub z: [T; N],
}

/// M · x̄_i for each of the N columns: each column's three elements are
/// read once and its three results written once, and each result is the
/// row's dot product in the order of [`matrix::mul_vec`]; the loop has no
/// shuffles, so the vectoriser runs it four columns to an AVX2 register.
#[inline(always)]
pub fn mul_vec<T: Scalar, const N: usize>(m: &M3<T>, input: &Soa<T, N>, output: &mut Soa<T, N>) {
    let rows = matrix::to_rows(*m);
    let (x, y, z) = (&input.x, &input.y, &input.z);
    let (ox, oy, oz) = (&mut output.x, &mut output.y, &mut output.z);
    let row = |r: &[T; 3], i: usize| r[0] * x[i] + r[1] * y[i] + r[2] * z[i];
    for i in 0..N {
        ox[i] = row(&rows[0], i);
        oy[i] = row(&rows[1], i);
        oz[i] = row(&rows[2], i);
    }
}

/// As [`mul_vec`], by fused multiply-adds where the build has them (`std`
/// and the `fma` target feature): each dot product rounded twice instead
/// of five times.
#[inline(always)]
pub fn mul_vec_fused<T: Scalar, const N: usize>(
    m: &M3<T>,
    input: &Soa<T, N>,
    output: &mut Soa<T, N>,
) {
    #[cfg(all(feature = "std", target_feature = "fma"))]
    {
        let rows = matrix::to_rows(*m);
        let (x, y, z) = (&input.x, &input.y, &input.z);
        let (ox, oy, oz) = (&mut output.x, &mut output.y, &mut output.z);
        let row = |r: &[T; 3], i: usize| r[2].mul_add(z[i], r[1].mul_add(y[i], r[0] * x[i]));
        for i in 0..N {
            ox[i] = row(&rows[0], i);
            oy[i] = row(&rows[1], i);
            oz[i] = row(&rows[2], i);
        }
    }
    #[cfg(not(all(feature = "std", target_feature = "fma")))]
    mul_vec(m, input, output);
}
