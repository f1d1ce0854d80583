//! Conversions to and from other crates' types (features `mint`,
//! `nalgebra`, `glam`), so that a value can go to a solver or a renderer
//! and come back without losing its bases.
//!
//! - **The bases come from the target type.** Into this crate, the
//!   conversion names the bases by the type it produces:
//!   `Transform::<Ned, Frd>::try_from(m)`, `Column::<Ned>::from(v)`. Out of
//!   it, the peer's type has no bases and the tags are dropped.
//! - **The storage order is right by construction.** Every matrix is read
//!   and written element by element, by (row, column), from the peer's own
//!   accessors, never through an array whose order would have to be
//!   remembered: nalgebra and glam store by columns, and
//!   `Transform::try_from_rows(m.into())` of a nalgebra matrix would read
//!   its transpose. Only the conversions here are offered for matrices.
//! - **Rotations are checked where the source does not guarantee one**: a
//!   general matrix by [`Transform::try_from_rows`](crate::Transform::try_from_rows) (`TryFrom`), Euler
//!   parameters by [`EulerParameters::try_from_wxyz`](crate::EulerParameters::try_from_wxyz) even from a peer's
//!   unit quaternion (which can be built unchecked), a pose's rotation as
//!   the matrix it gives.
//! - **Quaternions**: every peer here uses Hamilton's product with the
//!   vector part i, j, k; they store it differently (nalgebra
//!   `[i, j, k, w]`, glam `(x, y, z, w)`, mint `{v, s}`), and the
//!   conversions read the parts by name. This crate's order is scalar
//!   first, `[q0, q1, q2, q3]` = (w, i, j, k).
//!
//! | this crate | mint | nalgebra | glam (f64, f32) |
//! |---|---|---|---|
//! | `Column<A>` | `Vector3` | `Vector3` | `DVec3`, `Vec3` |
//! | `Point<A>` | `Point3` | `Point3` | (a `DVec3`: [`Point::from_column`](crate::Point::from_column) of the column) |
//! | `Tensor<A, B>` | `RowMatrix3`, `ColumnMatrix3` | `Matrix3` | `DMat3`, `Mat3` |
//! | `Transform<S, R>` (checked) | `RowMatrix3`, `ColumnMatrix3` | `Matrix3`, `Rotation3` | `DMat3`, `Mat3` |
//! | `EulerParameters<S, R>` (checked) | `Quaternion` | `UnitQuaternion` | `DQuat`, `Quat` |
//! | `Pose<S, R>` (checked) | — | `Isometry3` | `DAffine3` |
//!
//! A nalgebra `Isometry3` maps points of its local frame r to its parent
//! s, r̄^s = R̄ r̄^r + t̄: it is the pose X^s_r, `Pose<S, R>`. A glam
//! `DAffine3` likewise, with its `matrix3` checked as a rotation.

#[cfg(feature = "mint")]
mod mint_impls {
    use crate::{Column, EulerParameters, EulerParametersError, Point, RotationMatrixError};
    use crate::{Scalar, Tensor, Transform};

    impl<A, T: Scalar> From<mint::Vector3<T>> for Column<A, T> {
        fn from(v: mint::Vector3<T>) -> Self {
            Column::new(v.x, v.y, v.z)
        }
    }

    impl<A, T: Scalar> From<Column<A, T>> for mint::Vector3<T> {
        fn from(c: Column<A, T>) -> Self {
            let [x, y, z] = c.to_array();
            mint::Vector3 { x, y, z }
        }
    }

    impl<A, T: Scalar> From<mint::Point3<T>> for Point<A, T> {
        fn from(p: mint::Point3<T>) -> Self {
            Point::new(p.x, p.y, p.z)
        }
    }

    impl<A, T: Scalar> From<Point<A, T>> for mint::Point3<T> {
        fn from(p: Point<A, T>) -> Self {
            let [x, y, z] = p.to_array();
            mint::Point3 { x, y, z }
        }
    }

    fn rows_of_row_matrix<T: Copy>(m: &mint::RowMatrix3<T>) -> [[T; 3]; 3] {
        [m.x, m.y, m.z].map(|r| [r.x, r.y, r.z])
    }

    fn rows_of_column_matrix<T: Copy>(m: &mint::ColumnMatrix3<T>) -> [[T; 3]; 3] {
        let c = [m.x, m.y, m.z].map(|c| [c.x, c.y, c.z]);
        core::array::from_fn(|i| core::array::from_fn(|j| c[j][i]))
    }

    fn row_matrix<T: Copy>(r: [[T; 3]; 3]) -> mint::RowMatrix3<T> {
        let v = |r: [T; 3]| mint::Vector3 {
            x: r[0],
            y: r[1],
            z: r[2],
        };
        mint::RowMatrix3 {
            x: v(r[0]),
            y: v(r[1]),
            z: v(r[2]),
        }
    }

    fn column_matrix<T: Copy>(r: [[T; 3]; 3]) -> mint::ColumnMatrix3<T> {
        let col = |j: usize| mint::Vector3 {
            x: r[0][j],
            y: r[1][j],
            z: r[2][j],
        };
        mint::ColumnMatrix3 {
            x: col(0),
            y: col(1),
            z: col(2),
        }
    }

    impl<A, B, T: Scalar> From<mint::RowMatrix3<T>> for Tensor<A, B, T> {
        fn from(m: mint::RowMatrix3<T>) -> Self {
            Tensor::from_rows(rows_of_row_matrix(&m))
        }
    }

    impl<A, B, T: Scalar> From<mint::ColumnMatrix3<T>> for Tensor<A, B, T> {
        fn from(m: mint::ColumnMatrix3<T>) -> Self {
            Tensor::from_rows(rows_of_column_matrix(&m))
        }
    }

    impl<A, B, T: Scalar> From<Tensor<A, B, T>> for mint::RowMatrix3<T> {
        fn from(t: Tensor<A, B, T>) -> Self {
            row_matrix(t.to_rows())
        }
    }

    impl<A, B, T: Scalar> From<Tensor<A, B, T>> for mint::ColumnMatrix3<T> {
        fn from(t: Tensor<A, B, T>) -> Self {
            column_matrix(t.to_rows())
        }
    }

    impl<S, R, T: Scalar> TryFrom<mint::RowMatrix3<T>> for Transform<S, R, T> {
        type Error = RotationMatrixError<T>;
        fn try_from(m: mint::RowMatrix3<T>) -> Result<Self, Self::Error> {
            Transform::try_from_rows(rows_of_row_matrix(&m))
        }
    }

    impl<S, R, T: Scalar> TryFrom<mint::ColumnMatrix3<T>> for Transform<S, R, T> {
        type Error = RotationMatrixError<T>;
        fn try_from(m: mint::ColumnMatrix3<T>) -> Result<Self, Self::Error> {
            Transform::try_from_rows(rows_of_column_matrix(&m))
        }
    }

    impl<S, R, T: Scalar> From<Transform<S, R, T>> for mint::RowMatrix3<T> {
        fn from(e: Transform<S, R, T>) -> Self {
            row_matrix(e.to_rows())
        }
    }

    impl<S, R, T: Scalar> From<Transform<S, R, T>> for mint::ColumnMatrix3<T> {
        fn from(e: Transform<S, R, T>) -> Self {
            column_matrix(e.to_rows())
        }
    }

    /// mint's quaternion, `{v: (x, y, z), s}`, read as Hamilton's
    /// s + x i + y j + z k: q0 = s.
    impl<S, R, T: Scalar> TryFrom<mint::Quaternion<T>> for EulerParameters<S, R, T> {
        type Error = EulerParametersError<T>;
        fn try_from(q: mint::Quaternion<T>) -> Result<Self, Self::Error> {
            EulerParameters::try_from_wxyz([q.s, q.v.x, q.v.y, q.v.z])
        }
    }

    impl<S, R, T: Scalar> From<EulerParameters<S, R, T>> for mint::Quaternion<T> {
        fn from(q: EulerParameters<S, R, T>) -> Self {
            let [s, x, y, z] = q.to_wxyz();
            mint::Quaternion {
                v: mint::Vector3 { x, y, z },
                s,
            }
        }
    }
}

#[cfg(feature = "nalgebra")]
mod nalgebra_impls {
    use nalgebra as na;

    use crate::{Column, EulerParameters, EulerParametersError, Point, Pose, PoseError};
    use crate::{RotationMatrixError, Scalar, Tensor, Transform};

    /// The rows of a nalgebra matrix, by (row, column): its storage is by
    /// columns, and this is the one place that reads it.
    fn rows<T: Scalar + na::RealField>(m: &na::Matrix3<T>) -> [[T; 3]; 3] {
        core::array::from_fn(|i| core::array::from_fn(|j| m[(i, j)]))
    }

    fn matrix<T: Scalar + na::RealField>(r: [[T; 3]; 3]) -> na::Matrix3<T> {
        na::Matrix3::from_fn(|i, j| r[i][j])
    }

    impl<A, T: Scalar + na::RealField> From<na::Vector3<T>> for Column<A, T> {
        fn from(v: na::Vector3<T>) -> Self {
            Column::new(v.x, v.y, v.z)
        }
    }

    impl<A, T: Scalar + na::RealField> From<Column<A, T>> for na::Vector3<T> {
        fn from(c: Column<A, T>) -> Self {
            let [x, y, z] = c.to_array();
            na::Vector3::new(x, y, z)
        }
    }

    impl<A, T: Scalar + na::RealField> From<na::Point3<T>> for Point<A, T> {
        fn from(p: na::Point3<T>) -> Self {
            Point::new(p.x, p.y, p.z)
        }
    }

    impl<A, T: Scalar + na::RealField> From<Point<A, T>> for na::Point3<T> {
        fn from(p: Point<A, T>) -> Self {
            let [x, y, z] = p.to_array();
            na::Point3::new(x, y, z)
        }
    }

    impl<A, B, T: Scalar + na::RealField> From<na::Matrix3<T>> for Tensor<A, B, T> {
        fn from(m: na::Matrix3<T>) -> Self {
            Tensor::from_rows(rows(&m))
        }
    }

    impl<A, B, T: Scalar + na::RealField> From<Tensor<A, B, T>> for na::Matrix3<T> {
        fn from(t: Tensor<A, B, T>) -> Self {
            matrix(t.to_rows())
        }
    }

    impl<S, R, T: Scalar + na::RealField> TryFrom<na::Matrix3<T>> for Transform<S, R, T> {
        type Error = RotationMatrixError<T>;
        fn try_from(m: na::Matrix3<T>) -> Result<Self, Self::Error> {
            Transform::try_from_rows(rows(&m))
        }
    }

    /// A `Rotation3` can be built from any matrix (`from_matrix_unchecked`),
    /// so it is checked too.
    impl<S, R, T: Scalar + na::RealField> TryFrom<na::Rotation3<T>> for Transform<S, R, T> {
        type Error = RotationMatrixError<T>;
        fn try_from(m: na::Rotation3<T>) -> Result<Self, Self::Error> {
            Transform::try_from_rows(rows(m.matrix()))
        }
    }

    impl<S, R, T: Scalar + na::RealField> From<Transform<S, R, T>> for na::Matrix3<T> {
        fn from(e: Transform<S, R, T>) -> Self {
            matrix(e.to_rows())
        }
    }

    impl<S, R, T: Scalar + na::RealField> From<Transform<S, R, T>> for na::Rotation3<T> {
        fn from(e: Transform<S, R, T>) -> Self {
            na::Rotation3::from_matrix_unchecked(matrix(e.to_rows()))
        }
    }

    /// nalgebra's quaternion is Hamilton's w + i i + j j + k k, stored
    /// `[i, j, k, w]`; read by name, q0 = w.
    impl<S, R, T: Scalar + na::RealField> TryFrom<na::UnitQuaternion<T>> for EulerParameters<S, R, T> {
        type Error = EulerParametersError<T>;
        fn try_from(q: na::UnitQuaternion<T>) -> Result<Self, Self::Error> {
            let q = q.into_inner();
            EulerParameters::try_from_wxyz([q.w, q.i, q.j, q.k])
        }
    }

    impl<S, R, T: Scalar + na::RealField> From<EulerParameters<S, R, T>> for na::UnitQuaternion<T> {
        fn from(q: EulerParameters<S, R, T>) -> Self {
            let [w, i, j, k] = q.to_wxyz();
            na::UnitQuaternion::new_unchecked(na::Quaternion::new(w, i, j, k))
        }
    }

    /// An `Isometry3` is the pose X^s_r: r̄^s = R̄ r̄^r + t̄. Its rotation, a
    /// unit quaternion that can be built unchecked, is checked as the
    /// rotation matrix it gives; the error is a [`PoseError::Rotation`].
    impl<S, R, T: Scalar + na::RealField> TryFrom<na::Isometry3<T>> for Pose<S, R, T> {
        type Error = PoseError<T>;
        fn try_from(x: na::Isometry3<T>) -> Result<Self, Self::Error> {
            let e = Transform::<S, R, T>::try_from(x.rotation.to_rotation_matrix())
                .map_err(PoseError::Rotation)?;
            let t = x.translation.vector;
            if let Some(row) = [t.x, t.y, t.z].iter().position(|v| !v.is_finite()) {
                return Err(PoseError::NotFinite { row, column: 3 });
            }
            Ok(Pose::new(e, Point::new(t.x, t.y, t.z)))
        }
    }

    impl<S, R, T: Scalar + na::RealField> From<Pose<S, R, T>> for na::Isometry3<T> {
        fn from(x: Pose<S, R, T>) -> Self {
            let q: na::UnitQuaternion<T> = EulerParameters::from_transform(x.transform()).into();
            let [a, b, c] = x.origin().to_array();
            na::Isometry3::from_parts(na::Translation3::new(a, b, c), q)
        }
    }
}

#[cfg(feature = "glam")]
mod glam_impls {
    use crate::{Column, EulerParameters, EulerParametersError, Point, Pose, PoseError};
    use crate::{RotationMatrixError, Tensor, Transform};

    macro_rules! glam_impls {
        ($t:ty, $vec:ty, $mat:ty, $quat:ty, $affine:ty) => {
            impl<A> From<$vec> for Column<A, $t> {
                fn from(v: $vec) -> Self {
                    Column::new(v.x, v.y, v.z)
                }
            }

            impl<A> From<Column<A, $t>> for $vec {
                fn from(c: Column<A, $t>) -> Self {
                    <$vec>::from_array(c.to_array())
                }
            }

            impl<A, B> From<$mat> for Tensor<A, B, $t> {
                fn from(m: $mat) -> Self {
                    Tensor::from_rows(glam_rows(&m))
                }
            }

            impl<A, B> From<Tensor<A, B, $t>> for $mat {
                fn from(x: Tensor<A, B, $t>) -> Self {
                    <$mat>::from_cols_array_2d(&transpose(x.to_rows()))
                }
            }

            impl<S, R> TryFrom<$mat> for Transform<S, R, $t> {
                type Error = RotationMatrixError<$t>;
                fn try_from(m: $mat) -> Result<Self, Self::Error> {
                    Transform::try_from_rows(glam_rows(&m))
                }
            }

            impl<S, R> From<Transform<S, R, $t>> for $mat {
                fn from(e: Transform<S, R, $t>) -> Self {
                    <$mat>::from_cols_array_2d(&transpose(e.to_rows()))
                }
            }

            /// glam's quaternion is Hamilton's w + x i + y j + z k, stored
            /// `(x, y, z, w)`; read by name, q0 = w.
            impl<S, R> TryFrom<$quat> for EulerParameters<S, R, $t> {
                type Error = EulerParametersError<$t>;
                fn try_from(q: $quat) -> Result<Self, Self::Error> {
                    EulerParameters::try_from_wxyz([q.w, q.x, q.y, q.z])
                }
            }

            impl<S, R> From<EulerParameters<S, R, $t>> for $quat {
                fn from(q: EulerParameters<S, R, $t>) -> Self {
                    let [w, x, y, z] = q.to_wxyz();
                    <$quat>::from_xyzw(x, y, z, w)
                }
            }

            /// An affine map r̄^s = M r̄^r + t̄ is the pose X^s_r when M is a
            /// rotation, which is checked.
            impl<S, R> TryFrom<$affine> for Pose<S, R, $t> {
                type Error = PoseError<$t>;
                fn try_from(x: $affine) -> Result<Self, Self::Error> {
                    let m: $mat = x.matrix3.into();
                    let e = Transform::<S, R, $t>::try_from_rows(glam_rows(&m))
                        .map_err(PoseError::Rotation)?;
                    let t = x.translation;
                    if let Some(row) = [t.x, t.y, t.z].iter().position(|v| !v.is_finite()) {
                        return Err(PoseError::NotFinite { row, column: 3 });
                    }
                    Ok(Pose::new(e, Point::new(t.x, t.y, t.z)))
                }
            }

            impl<S, R> From<Pose<S, R, $t>> for $affine {
                fn from(x: Pose<S, R, $t>) -> Self {
                    let m: $mat = x.transform().into();
                    let [a, b, c] = x.origin().to_array();
                    <$affine>::from_mat3_translation(m, <$vec>::new(a, b, c))
                }
            }
        };
    }

    /// The rows of a glam matrix, by (row, column): glam stores by columns
    /// (`col(j)[i]` is row i, column j), and this is the one place that
    /// reads it.
    fn glam_rows<M: Columns>(m: &M) -> [[M::Scalar; 3]; 3] {
        let c = m.columns();
        core::array::from_fn(|i| core::array::from_fn(|j| c[j][i]))
    }

    fn transpose<T: Copy>(r: [[T; 3]; 3]) -> [[T; 3]; 3] {
        core::array::from_fn(|i| core::array::from_fn(|j| r[j][i]))
    }

    trait Columns {
        type Scalar: Copy;
        fn columns(&self) -> [[Self::Scalar; 3]; 3];
    }

    impl Columns for glam::DMat3 {
        type Scalar = f64;
        fn columns(&self) -> [[f64; 3]; 3] {
            self.to_cols_array_2d()
        }
    }

    impl Columns for glam::Mat3 {
        type Scalar = f32;
        fn columns(&self) -> [[f32; 3]; 3] {
            self.to_cols_array_2d()
        }
    }

    glam_impls!(f64, glam::DVec3, glam::DMat3, glam::DQuat, glam::DAffine3);
    glam_impls!(f32, glam::Vec3, glam::Mat3, glam::Quat, glam::Affine3A);
}
