//! Batches of N = 256 E·x̄ through the library's batch API
//! (`hassenpflug::batch`), next to plain loops: the throughput figures.

use core::hint::black_box;

use hassenpflug::batch::Columns;
use hassenpflug::kernel::batch::Soa;
use hassenpflug::{Column, Transform};

use crate::k_ours::{R, S};
use crate::{plain, Pair, Runner, N};

/// A named batch: what it is, and how to prepare its runner.
pub type Variant = (&'static str, fn() -> Runner);

/// `Transform::apply_to_slice` on N columns (array of structures).
#[inline(never)]
pub fn ours_slice(e: &Transform<S, R>, x: &[Column<R>; N], out: &mut [Column<S>; N]) {
    e.apply_to_slice(x, out);
}

/// `Transform::apply_to_columns` on N columns (structure of arrays).
#[inline(never)]
pub fn ours_soa(e: &Transform<S, R>, x: &Columns<R, N>, out: &mut Columns<S, N>) {
    e.apply_to_columns(x, out);
}

/// `Transform::apply_to_columns_fused` on N columns (structure of arrays,
/// fused multiply-adds).
#[inline(never)]
pub fn ours_soa_fused(e: &Transform<S, R>, x: &Columns<R, N>, out: &mut Columns<S, N>) {
    e.apply_to_columns_fused(x, out);
}

/// Plain arrays, structure of arrays: the untagged twin of `ours_soa`.
#[inline(never)]
pub fn twin_soa(m: &[[f64; 3]; 3], x: &Soa<f64, N>, out: &mut Soa<f64, N>) {
    hassenpflug::kernel::batch::mul_vec(m, x, out);
}

/// As `twin_soa`, by the kernel's fused multiply-adds (the twin of
/// `ours_soa_fused`).
#[inline(never)]
pub fn twin_soa_fma(m: &[[f64; 3]; 3], x: &Soa<f64, N>, out: &mut Soa<f64, N>) {
    hassenpflug::kernel::batch::mul_vec_fused(m, x, out);
}

fn e() -> Transform<S, R> {
    Transform::try_from_rows(plain::e(0)).expect("a rotation")
}

fn columns() -> [Column<R>; N] {
    core::array::from_fn(|i| Column::from_array(plain::v3(i)))
}

fn soa() -> Soa<f64, N> {
    let element = |k: usize| core::array::from_fn(|i| plain::v3(i)[k]);
    Soa {
        x: element(0),
        y: element(1),
        z: element(2),
    }
}

fn zero_soa() -> Soa<f64, N> {
    Soa {
        x: [0.0; N],
        y: [0.0; N],
        z: [0.0; N],
    }
}

/// A runner of `kernel` on one input and one output, laid out as every
/// batch here is (`Pair`), both through `black_box` on every call.
fn runner<I: 'static, O: 'static>(
    input: I,
    output: O,
    kernel: impl Fn(&I, &mut O) + 'static,
) -> Runner {
    let mut pair = Pair::boxed(input, output);
    Box::new(move |iters| {
        let pair = &mut *pair;
        for _ in 0..iters {
            kernel(black_box(&pair.input), black_box(&mut pair.output));
        }
    })
}

fn prepare_slice() -> Runner {
    let e = e();
    runner(columns(), [Column::<S>::zero(); N], move |x, out| {
        ours_slice(black_box(&e), x, out);
    })
}

fn prepare_soa() -> Runner {
    let e = e();
    let x = Columns::<R, N>::from_columns(&columns());
    runner(x, Columns::<S, N>::zero(), move |x, out| {
        ours_soa(black_box(&e), x, out);
    })
}

fn prepare_soa_fused() -> Runner {
    let e = e();
    let x = Columns::<R, N>::from_columns(&columns());
    runner(x, Columns::<S, N>::zero(), move |x, out| {
        ours_soa_fused(black_box(&e), x, out);
    })
}

fn prepare_twin_soa() -> Runner {
    let m = hassenpflug::kernel::matrix::from_rows(plain::e(0));
    runner(soa(), zero_soa(), move |x, out| {
        twin_soa(black_box(&m), x, out)
    })
}

fn prepare_twin_soa_fma() -> Runner {
    let m = hassenpflug::kernel::matrix::from_rows(plain::e(0));
    runner(soa(), zero_soa(), move |x, out| {
        twin_soa_fma(black_box(&m), x, out);
    })
}

/// The batch variants of N E·x̄: a name and a runner of one batch per
/// iteration. The loops of `e * x` one at a time are the `batch` forms of
/// `mat_vec` in each implementation.
pub const VARIANTS: &[Variant] = &[
    (
        "ours: loop of e * x",
        crate::k_ours::mat_vec::ENTRY.prepare[1],
    ),
    ("ours: apply_to_slice", prepare_slice),
    ("ours: apply_to_columns (SoA)", prepare_soa),
    ("ours: apply_to_columns_fused (SoA, FMA)", prepare_soa_fused),
    ("twin: loop", crate::k_twin::mat_vec::ENTRY.prepare[1]),
    ("twin: SoA", prepare_twin_soa),
    ("twin: SoA, mul_add", prepare_twin_soa_fma),
    (
        "glam: loop of DMat3 * DVec3",
        crate::k_glam::mat_vec::ENTRY.prepare[1],
    ),
    (
        "nalgebra: loop of Rotation3 * Vector3",
        crate::k_na::mat_vec::ENTRY.prepare[1],
    ),
];

/// A check that the batch API gives the bits of `e * x`.
#[must_use]
pub fn agrees() -> bool {
    let (e, x) = (e(), columns());
    let mut slice = [Column::<S>::zero(); N];
    ours_slice(&e, &x, &mut slice);
    let mut out = Columns::<S, N>::zero();
    ours_soa(&e, &Columns::from_columns(&x), &mut out);
    (0..N).all(|i| slice[i] == e * x[i] && out.column(i) == e * x[i])
}

/// `Column::try_normalize_slice` on N columns.
#[inline(never)]
pub fn ours_normalize_slice(x: &[Column<R>; N], out: &mut [Column<R>; N]) {
    // Every input is well scaled: the second pass does not run.
    let _ = Column::try_normalize_slice(x, out);
}

/// The twin's `try_normalize_slice` on N columns.
#[inline(never)]
pub fn twin_normalize_slice(x: &[[f64; 3]; N], out: &mut [[f64; 3]; N]) {
    let _ = crate::k_twin::try_normalize_slice(x, out);
}

fn prepare_ours_normalize() -> Runner {
    runner(columns(), [Column::<R>::zero(); N], ours_normalize_slice)
}

fn prepare_twin_normalize() -> Runner {
    let x = core::array::from_fn::<_, N, _>(plain::v3);
    runner(x, [[0.0; 3]; N], twin_normalize_slice)
}

/// The variants of N checked normalisations: the loops of one
/// `try_normalize` at a time (the `batch` forms of `normalize`) and
/// `Column::try_normalize_slice` with its twin.
pub const NORMALIZE_VARIANTS: &[Variant] = &[
    (
        "ours: loop of try_normalize",
        crate::k_ours::normalize::ENTRY.prepare[1],
    ),
    ("ours: Column::try_normalize_slice", prepare_ours_normalize),
    ("twin: loop", crate::k_twin::normalize::ENTRY.prepare[1]),
    ("twin: try_normalize_slice", prepare_twin_normalize),
    (
        "glam: loop of try_normalize",
        crate::k_glam::normalize::ENTRY.prepare[1],
    ),
    (
        "nalgebra: loop of try_normalize(0.0)",
        crate::k_na::normalize::ENTRY.prepare[1],
    ),
];

/// A check that `Column::try_normalize_slice` and its twin give the bits of
/// `try_normalize`, on well-scaled columns and on every kind of column the
/// rescaling way takes.
#[must_use]
pub fn normalize_slice_agrees() -> bool {
    let mut x: Vec<[f64; 3]> = (0..N).map(plain::v3).collect();
    x.extend([
        [0.0, 0.0, 0.0],
        [1e-300, 0.0, -1e-300],
        [1e200, 1e200, 0.0],
        [f64::NAN, 1.0, 0.0],
        [f64::INFINITY, 0.0, 0.0],
        [3.0, 4.0, 0.0],
    ]);
    let mut twin_out = vec![[0.0; 3]; x.len()];
    let twin = crate::k_twin::try_normalize_slice(&x, &mut twin_out);
    let columns: Vec<Column<R>> = x.iter().map(|c| Column::from_array(*c)).collect();
    let mut ours_out = vec![Column::<R>::zero(); x.len()];
    let ours = Column::try_normalize_slice(&columns, &mut ours_out);
    let first_bad = x
        .iter()
        .position(|c| crate::k_twin::try_normalize(*c).is_err());
    let bits =
        |a: &[f64; 3], b: &[f64; 3]| a.iter().zip(b).all(|(p, q)| p.to_bits() == q.to_bits());
    ours.err().map(|e| e.index) == first_bad
        && twin.err().map(|e| e.0) == first_bad
        && x.iter().zip(&twin_out).zip(&ours_out).all(|((c, t), o)| {
            let want = crate::k_twin::try_normalize(*c).unwrap_or(*c);
            bits(&want, t) && bits(&want, &o.to_array())
        })
}
