//! The arithmetic of the crate on plain arrays: no frame tags, and no
//! type of the typed layer. Every tagged method takes its data out, calls
//! a function here, and wraps the result; the benchmarks' untagged twin
//! calls the same functions, so that the zero-cost guard measures the tags
//! and nothing else.
//!
//! - Columns are `[T; 3]` ([`vector::V3`]), Euler parameters `[T; 4]`
//!   scalar first ([`quaternion::Q4`]).
//! - Matrices are `[[T; 3]; 3]` **by columns** ([`matrix::M3`]): `m[j][i]`
//!   is the element (i + 1, j + 1), the storage of the tagged matrices.
//! - Failures are the crate's public errors, defined once in [`error`]
//!   (they carry no tags) and re-exported by the typed layer.
//!
//! Nothing here imports anything from outside `kernel`. It is public only
//! under `--cfg hassenpflug_internals`, for the benchmarks, and is not part of the
//! semver promise.

pub mod batch;
pub mod compensated;
pub mod eigen;
pub mod error;
pub mod euler;
pub mod kinematics;
pub mod matrix;
pub mod orthonormal;
pub mod pose;
pub mod propagation;
pub mod quaternion;
pub mod rotation;
pub mod scalar;
pub mod twist;
pub mod vector;
pub mod wahba;
