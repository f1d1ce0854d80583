//! Many columns at once, stored as a structure of arrays: the first
//! elements of N columns in one array, the second in another, the third
//! in a third, so that E · x̄ runs as whole-register multiply-adds.

use super::error::NormalizeSliceError;
use super::matrix::{self, M3};
use super::scalar::Scalar;
use super::vector::{self, V3};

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

/// x̄_i / ‖x̄_i‖ for every column of a slice, in two passes: the first
/// divides every column by √(x²) without a branch, which vectorises, and
/// notes whether every x² was well scaled; only if one was not does the
/// second redo those columns as [`vector::try_normalize`] does. A refused
/// column is copied unchanged. `get` and `put` read and write a column of
/// the caller's element type, so that a slice of tagged columns and one of
/// plain arrays share this one body.
///
/// # Errors
/// The first refused column and the count.
#[inline(always)]
pub fn try_normalize_slice<X: Copy, T: Scalar>(
    input: &[X],
    output: &mut [X],
    get: impl Fn(&X) -> V3<T>,
    put: impl Fn(V3<T>) -> X,
) -> Result<(), NormalizeSliceError> {
    let mut all_well_scaled = true;
    for (x, y) in input.iter().zip(output.iter_mut()) {
        let (unit, well_scaled) = vector::normalize_unchecked(get(x));
        all_well_scaled &= well_scaled;
        *y = put(unit);
    }
    if all_well_scaled {
        return Ok(());
    }
    let mut refused: Option<NormalizeSliceError> = None;
    for (index, (x, y)) in input.iter().zip(output.iter_mut()).enumerate() {
        let c = get(x);
        if vector::well_scaled(vector::dot(&c, &c)) {
            continue;
        }
        match vector::try_normalize(c) {
            Ok(unit) => *y = put(unit),
            Err(fault) => {
                *y = *x;
                refused
                    .get_or_insert(NormalizeSliceError {
                        index,
                        error: fault,
                        refused: 0,
                    })
                    .refused += 1;
            }
        }
    }
    refused.map_or(Ok(()), Err)
}
