//! The products of sections 1, 2 and 4: columns, rows, tensors,
//! transformations, rotations and Euler parameters. The table is in
//! [`super`].

use core::ops::Mul;

use crate::kernel::{matrix, quaternion, vector};
use crate::{Column, EulerParameters, Rotation, Row, Scalar, Tensor, Transform};

/// x̄^a · k: a scalar multiple, in the same base.
impl<A, T: Scalar> Mul<T> for Column<A, T> {
    type Output = Column<A, T>;
    #[inline]
    fn mul(self, k: T) -> Column<A, T> {
        Column::from_data(vector::scale(self.components, k))
    }
}

/// x̲_a · k: a scalar multiple, in the same base.
impl<A, T: Scalar> Mul<T> for Row<A, T> {
    type Output = Row<A, T>;
    #[inline]
    fn mul(self, k: T) -> Row<A, T> {
        Row::from_data(vector::scale(self.components, k))
    }
}

/// X^a_b · k: a scalar multiple, in the same bases.
impl<A, B, T: Scalar> Mul<T> for Tensor<A, B, T> {
    type Output = Tensor<A, B, T>;
    #[inline]
    fn mul(self, k: T) -> Tensor<A, B, T> {
        Tensor::from_data(matrix::scale(self.columns, k))
    }
}

/// x̲_a · ū^a: the scalar product (1.5b).
impl<A, T: Scalar> Mul<Column<A, T>> for Row<A, T> {
    type Output = T;
    #[inline]
    fn mul(self, u: Column<A, T>) -> T {
        vector::dot(&self.components, &u.components)
    }
}

/// x̄^a · u̲_b: the dyad (1.6), a `Tensor<A, B>`.
impl<A, B, T: Scalar> Mul<Row<B, T>> for Column<A, T> {
    type Output = Tensor<A, B, T>;
    #[inline]
    fn mul(self, u: Row<B, T>) -> Tensor<A, B, T> {
        Tensor::from_data(matrix::outer(&self.components, &u.components))
    }
}

/// X^a_b · x̄^b = x̄^a.
impl<A, B, T: Scalar> Mul<Column<B, T>> for Tensor<A, B, T> {
    type Output = Column<A, T>;
    #[inline]
    fn mul(self, x: Column<B, T>) -> Column<A, T> {
        Column::from_data(matrix::mul_vec(&self.columns, &x.components))
    }
}

/// x̲_a · X^a_b = x̲_b.
impl<A, B, T: Scalar> Mul<Tensor<A, B, T>> for Row<A, T> {
    type Output = Row<B, T>;
    #[inline]
    fn mul(self, m: Tensor<A, B, T>) -> Row<B, T> {
        Row::from_data(matrix::transpose_mul_vec(&m.columns, &self.components))
    }
}

/// X^a_b · Y^b_c = Z^a_c.
impl<A, B, C, T: Scalar> Mul<Tensor<B, C, T>> for Tensor<A, B, T> {
    type Output = Tensor<A, C, T>;
    #[inline]
    fn mul(self, other: Tensor<B, C, T>) -> Tensor<A, C, T> {
        Tensor::from_data(matrix::mul(&self.columns, &other.columns))
    }
}

/// E^s_r · x̄^r = x̄^s (1.13).
impl<A, B, T: Scalar> Mul<Column<B, T>> for Transform<A, B, T> {
    type Output = Column<A, T>;
    #[inline]
    fn mul(self, x: Column<B, T>) -> Column<A, T> {
        Column::from_data(matrix::mul_vec(&self.columns, &x.components))
    }
}

/// x̲_s · E^s_r = x̲_r.
impl<A, B, T: Scalar> Mul<Transform<A, B, T>> for Row<A, T> {
    type Output = Row<B, T>;
    #[inline]
    fn mul(self, e: Transform<A, B, T>) -> Row<B, T> {
        Row::from_data(matrix::transpose_mul_vec(&e.columns, &self.components))
    }
}

/// E^s_r · E^r_q = E^s_q: (1.13) applied twice.
impl<A, B, C, T: Scalar> Mul<Transform<B, C, T>> for Transform<A, B, T> {
    type Output = Transform<A, C, T>;
    #[inline]
    fn mul(self, e: Transform<B, C, T>) -> Transform<A, C, T> {
        Transform::from_data(matrix::mul(&self.columns, &e.columns))
    }
}

/// E^s_r · X^r_b = X^s_b: a change of the tensor's upper base.
impl<A, B, C, T: Scalar> Mul<Tensor<B, C, T>> for Transform<A, B, T> {
    type Output = Tensor<A, C, T>;
    #[inline]
    fn mul(self, x: Tensor<B, C, T>) -> Tensor<A, C, T> {
        Tensor::from_data(matrix::mul(&self.columns, &x.columns))
    }
}

/// X^a_s · E^s_r = X^a_r: a change of the tensor's lower base.
impl<A, B, C, T: Scalar> Mul<Transform<B, C, T>> for Tensor<A, B, T> {
    type Output = Tensor<A, C, T>;
    #[inline]
    fn mul(self, e: Transform<B, C, T>) -> Tensor<A, C, T> {
        Tensor::from_data(matrix::mul(&self.columns, &e.columns))
    }
}

/// R̄ · x̄^s = x̄_R^s (1.19).
impl<A, T: Scalar> Mul<Column<A, T>> for Rotation<A, T> {
    type Output = Column<A, T>;
    #[inline]
    fn mul(self, x: Column<A, T>) -> Column<A, T> {
        Column::from_data(matrix::mul_vec(&self.columns, &x.components))
    }
}

/// R̄₂ · R̄₁ (2.16), (2.17): first R̄₁, then R̄₂.
impl<A, T: Scalar> Mul<Rotation<A, T>> for Rotation<A, T> {
    type Output = Self;
    #[inline]
    fn mul(self, first: Self) -> Self {
        Self::from_data(matrix::mul(&self.columns, &first.columns))
    }
}

/// x̲_s · R̄ = [R̄ᵀ · x̄^s]ᵀ.
impl<A, T: Scalar> Mul<Rotation<A, T>> for Row<A, T> {
    type Output = Row<A, T>;
    #[inline]
    fn mul(self, r: Rotation<A, T>) -> Row<A, T> {
        Row::from_data(matrix::transpose_mul_vec(&r.columns, &self.components))
    }
}

/// R^s_s · X^s_b = Y^s_b.
impl<A, B, T: Scalar> Mul<Tensor<A, B, T>> for Rotation<A, T> {
    type Output = Tensor<A, B, T>;
    #[inline]
    fn mul(self, x: Tensor<A, B, T>) -> Tensor<A, B, T> {
        Tensor::from_data(matrix::mul(&self.columns, &x.columns))
    }
}

/// X^a_s · R^s_s = Y^a_s.
impl<A, B, T: Scalar> Mul<Rotation<B, T>> for Tensor<A, B, T> {
    type Output = Tensor<A, B, T>;
    #[inline]
    fn mul(self, r: Rotation<B, T>) -> Tensor<A, B, T> {
        Tensor::from_data(matrix::mul(&self.columns, &r.columns))
    }
}

/// q_sr ⊗ q_rq = q_sq: the Hamilton product, so that
/// E(q_sr ⊗ q_rq) = E^s_r · E^r_q.
impl<S, R, Q, T: Scalar> Mul<EulerParameters<R, Q, T>> for EulerParameters<S, R, T> {
    type Output = EulerParameters<S, Q, T>;
    #[inline]
    fn mul(self, other: EulerParameters<R, Q, T>) -> Self::Output {
        EulerParameters::from_data(quaternion::hamilton(&self.q, &other.q))
    }
}
