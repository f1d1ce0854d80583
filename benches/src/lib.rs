//! Side-by-side kernels: hassenpflug, its untagged twin, glam and nalgebra,
//! all `f64`, each operation in three forms.
//!
//! - `single`: one operation on inputs behind `black_box`, returned to a
//!   `black_box`: what one call costs in a program.
//! - `batch`: the operation on 256 different inputs (L1-resident), written to
//!   an output array: throughput.
//! - `chain`: 256 operations, each on the previous result: latency.
//!
//! Each (implementation, operation, form) is one `#[inline(never)]` function,
//! `hassenpflug_benches::<impl>::<op>::{single, batch, chain}`, the unit that
//! the instruction counts (`src/main.rs count`, under callgrind) measure.

#![allow(clippy::needless_range_loop, clippy::type_complexity)]

pub mod batch_api;
pub mod k_glam;
pub mod k_na;
pub mod k_ours;
pub mod k_proposed;
pub mod k_twin;
pub mod plain;

/// The size of a batch and the length of a chain.
pub const N: usize = 256;

/// The three forms of every operation.
pub const FORMS: [&str; 3] = ["single", "batch", "chain"];

/// The input and the output of a batch in one allocation, aligned to a
/// cache line (64 bytes; unaligned, a quarter to a half of the 32-byte
/// loads of a vectorised loop straddle two lines), 1 KiB apart:
/// the output starts 3 KiB past a 4 KiB boundary relative to an input of a
/// whole number of KiB. Placed at random, a store to the output and a later
/// load of the input can share the low 12 bits of their addresses, and the
/// core then stalls the load ("4K aliasing"): one allocation measured 3×
/// slower than another for the same kernel. Every batch here is laid out
/// the same way, so that no implementation is measured in a worse place.
#[repr(C, align(64))]
pub struct Pair<I, O> {
    /// The inputs.
    pub input: I,
    pad: [u8; 1024],
    /// The outputs.
    pub output: O,
}

impl<I, O> Pair<I, O> {
    /// The pair on the heap.
    #[must_use]
    pub fn boxed(input: I, output: O) -> Box<Self> {
        Box::new(Self {
            input,
            pad: [0; 1024],
            output,
        })
    }
}

/// A prepared benchmark: owns its inputs and runs the kernel `iters` times.
pub type Runner = Box<dyn FnMut(u64)>;

/// One operation of one implementation.
pub struct Entry {
    /// `ours`, `twin`, `glam`, `nalgebra`, `proposed`.
    pub imp: &'static str,
    /// The operation's name (the same in every implementation).
    pub op: &'static str,
    /// Operations counted per call of each form: 1, N, N.
    pub prepare: [fn() -> Runner; 3],
    /// The results of `single` on each of the N inputs, as plain numbers
    /// (matrices by rows, scalar-first quaternions with q0 ≥ 0).
    pub check: fn() -> Vec<f64>,
    /// The addresses of the three kernels: two kernels at one address are
    /// one machine code (rustc merges identical functions), which is how a
    /// tagged kernel and its untagged twin usually end up.
    pub kernels: fn() -> [usize; 3],
}

impl Entry {
    /// Operations per call of form `f` (an index into [`FORMS`]).
    #[must_use]
    pub fn ops_per_call(f: usize) -> u64 {
        if f == 0 {
            1
        } else {
            N as u64
        }
    }
}

/// Every entry of every implementation, in a fixed order.
#[must_use]
pub fn entries() -> Vec<&'static Entry> {
    let mut v: Vec<&'static Entry> = Vec::new();
    for table in [
        k_ours::ENTRIES,
        k_twin::ENTRIES,
        k_glam::ENTRIES,
        k_na::ENTRIES,
        k_proposed::ENTRIES,
    ] {
        v.extend(table.iter());
    }
    v
}

/// The output of a kernel as plain numbers, for the cross-check.
pub trait ToPlain {
    /// Row-major for matrices, scalar first (and canonical sign) for
    /// quaternions.
    fn to_plain(&self) -> Vec<f64>;
}

fn quat_plain(w: f64, x: f64, y: f64, z: f64) -> Vec<f64> {
    let s = if w < 0.0 { -1.0 } else { 1.0 };
    vec![s * w, s * x, s * y, s * z]
}

impl<A> ToPlain for hassenpflug::pose::RigidMotion<A> {
    fn to_plain(&self) -> Vec<f64> {
        hassenpflug::Pose::<A, A>::from_motion(*self).to_plain()
    }
}
impl<E, R, S> ToPlain for hassenpflug::kinematics::Twist<E, R, S> {
    fn to_plain(&self) -> Vec<f64> {
        self.to_array().to_vec()
    }
}
impl ToPlain for [f64; 6] {
    fn to_plain(&self) -> Vec<f64> {
        self.to_vec()
    }
}
impl ToPlain for [glam::DVec3; 2] {
    fn to_plain(&self) -> Vec<f64> {
        self.iter().flat_map(|v| v.to_array()).collect()
    }
}
impl ToPlain for [nalgebra::Vector3<f64>; 2] {
    fn to_plain(&self) -> Vec<f64> {
        self.iter().flat_map(|v| [v.x, v.y, v.z]).collect()
    }
}
impl ToPlain for f64 {
    fn to_plain(&self) -> Vec<f64> {
        vec![*self]
    }
}
impl ToPlain for [f64; 3] {
    fn to_plain(&self) -> Vec<f64> {
        self.to_vec()
    }
}
impl ToPlain for [[f64; 3]; 3] {
    fn to_plain(&self) -> Vec<f64> {
        self.iter().flatten().copied().collect()
    }
}
impl ToPlain for crate::k_twin::Cols {
    fn to_plain(&self) -> Vec<f64> {
        crate::k_twin::to_rows(*self).to_plain()
    }
}
impl ToPlain for [f64; 4] {
    fn to_plain(&self) -> Vec<f64> {
        quat_plain(self[0], self[1], self[2], self[3])
    }
}
impl<A> ToPlain for hassenpflug::Column<A> {
    fn to_plain(&self) -> Vec<f64> {
        self.to_array().to_vec()
    }
}
impl<A, B> ToPlain for hassenpflug::Transform<A, B> {
    fn to_plain(&self) -> Vec<f64> {
        self.to_rows().to_plain()
    }
}
impl<A> ToPlain for hassenpflug::Rotation<A> {
    fn to_plain(&self) -> Vec<f64> {
        self.to_rows().to_plain()
    }
}
impl<A, B> ToPlain for hassenpflug::EulerParameters<A, B> {
    fn to_plain(&self) -> Vec<f64> {
        self.to_wxyz().to_plain()
    }
}
impl<A> ToPlain for hassenpflug::Point<A> {
    fn to_plain(&self) -> Vec<f64> {
        self.to_array().to_vec()
    }
}
/// A pose as the rows of E then the origin.
impl<A, B> ToPlain for hassenpflug::Pose<A, B> {
    fn to_plain(&self) -> Vec<f64> {
        let mut v = self.transform().to_rows().to_plain();
        v.extend(self.origin().to_array());
        v
    }
}
impl ToPlain for crate::k_twin::PoseT {
    fn to_plain(&self) -> Vec<f64> {
        let [c0, c1, c2, o] = self.0;
        let mut v = hassenpflug::kernel::matrix::to_rows([c0, c1, c2]).to_plain();
        v.extend(o);
        v
    }
}
impl ToPlain for glam::DAffine3 {
    fn to_plain(&self) -> Vec<f64> {
        let mut v = self.matrix3.to_plain();
        v.extend(self.translation.to_array());
        v
    }
}
impl ToPlain for nalgebra::Point3<f64> {
    fn to_plain(&self) -> Vec<f64> {
        vec![self.x, self.y, self.z]
    }
}
impl ToPlain for nalgebra::Isometry3<f64> {
    fn to_plain(&self) -> Vec<f64> {
        let mut v = self.rotation.to_rotation_matrix().to_plain();
        v.extend([self.translation.x, self.translation.y, self.translation.z]);
        v
    }
}
impl ToPlain for glam::DVec3 {
    fn to_plain(&self) -> Vec<f64> {
        self.to_array().to_vec()
    }
}
impl ToPlain for glam::DMat3 {
    fn to_plain(&self) -> Vec<f64> {
        self.transpose().to_cols_array().to_vec()
    }
}
impl ToPlain for glam::DQuat {
    fn to_plain(&self) -> Vec<f64> {
        quat_plain(self.w, self.x, self.y, self.z)
    }
}
impl ToPlain for nalgebra::Vector3<f64> {
    fn to_plain(&self) -> Vec<f64> {
        vec![self.x, self.y, self.z]
    }
}
impl ToPlain for nalgebra::Matrix3<f64> {
    fn to_plain(&self) -> Vec<f64> {
        (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| self[(i, j)])
            .collect()
    }
}
impl ToPlain for nalgebra::Rotation3<f64> {
    fn to_plain(&self) -> Vec<f64> {
        self.matrix().to_plain()
    }
}
impl ToPlain for nalgebra::UnitQuaternion<f64> {
    fn to_plain(&self) -> Vec<f64> {
        quat_plain(self.w, self.i, self.j, self.k)
    }
}

/// Generates, for each operation of one implementation, a module with the
/// kernel in its three `#[inline(never)]` forms and its [`Entry`], and the
/// implementation's table `ENTRIES`.
///
/// Each operation is `name: P => O, gen |i| input, |d, p| body, fb |o, p| next;`:
/// the primary input type, the output type, the i-th input, the operation on
/// the fixed data `d: &Fixed` and an input `p: &P`, and how a chain feeds
/// the result back into the next input (a real data dependence: `x + y * 0.0`
/// is not folded away in IEEE arithmetic).
#[macro_export]
macro_rules! ops {
    ($imp:literal; $(
        $op:ident : $P:ty => $O:ty,
        gen |$gi:ident| $gen:expr,
        |$d:ident, $p:ident| $body:expr,
        fb |$fo:ident, $fp:ident| $fb:expr;
    )*) => {
        $(
            #[allow(unused_variables, clippy::all)]
            pub mod $op {
                use super::*;
                use core::hint::black_box;
                use $crate::N;

                #[inline(always)]
                fn op($d: &Fixed, $p: &$P) -> $O {
                    $body
                }

                #[inline(always)]
                fn fb($fo: $O, $fp: $P) -> $P {
                    $fb
                }

                /// The i-th input.
                pub fn gen($gi: usize) -> $P {
                    $gen
                }

                /// One operation.
                #[inline(never)]
                pub fn single(d: &Fixed, p: &$P) -> $O {
                    op(d, p)
                }

                /// N independent operations.
                #[inline(never)]
                pub fn batch(d: &Fixed, p: &[$P; N], out: &mut [$O; N]) {
                    for i in 0..N {
                        out[i] = op(d, &p[i]);
                    }
                }

                /// N dependent operations; the last result is written to `out`.
                #[inline(never)]
                pub fn chain(d: &Fixed, p: &$P, out: &mut $O) {
                    let mut p = *p;
                    let mut o = op(d, &p);
                    for _ in 1..N {
                        p = fb(o, p);
                        o = op(d, &p);
                    }
                    *out = o;
                }

                fn prepare_single() -> $crate::Runner {
                    let d = Fixed::new();
                    let p = gen(0);
                    Box::new(move |iters| {
                        for _ in 0..iters {
                            black_box(single(black_box(&d), black_box(&p)));
                        }
                    })
                }

                fn prepare_batch() -> $crate::Runner {
                    let d = Fixed::new();
                    let p: [$P; N] = core::array::from_fn(gen);
                    let out: [$O; N] = core::array::from_fn(|i| op(&d, &p[i]));
                    let mut pair = $crate::Pair::boxed(p, out);
                    Box::new(move |iters| {
                        let pair = &mut *pair;
                        for _ in 0..iters {
                            batch(black_box(&d), black_box(&pair.input), black_box(&mut pair.output));
                        }
                    })
                }

                fn prepare_chain() -> $crate::Runner {
                    let d = Fixed::new();
                    let p = gen(0);
                    let mut out = op(&d, &p);
                    Box::new(move |iters| {
                        for _ in 0..iters {
                            chain(black_box(&d), black_box(&p), black_box(&mut out));
                        }
                    })
                }

                fn check() -> Vec<f64> {
                    // Every one of the N inputs of the batch, one after another.
                    let d = Fixed::new();
                    (0..N)
                        .flat_map(|i| $crate::ToPlain::to_plain(&single(&d, &gen(i))))
                        .collect()
                }

                fn kernels() -> [usize; 3] {
                    [
                        single as fn(&Fixed, &$P) -> $O as usize,
                        batch as fn(&Fixed, &[$P; N], &mut [$O; N]) as usize,
                        chain as fn(&Fixed, &$P, &mut $O) as usize,
                    ]
                }

                /// This operation's entry.
                pub const ENTRY: $crate::Entry = $crate::Entry {
                    imp: $imp,
                    op: stringify!($op),
                    prepare: [prepare_single, prepare_batch, prepare_chain],
                    check,
                    kernels,
                };
            }
        )*

        /// Every operation of this implementation.
        pub const ENTRIES: &[$crate::Entry] = &[$($op::ENTRY),*];
    };
}
