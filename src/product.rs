//! The product table: `*` is the notation's `·`, defined exactly where the
//! adjacent indices contract, with the result type the notation gives.
//!
//! | left | right | result | equation |
//! |---|---|---|---|
//! | `Row<A>` | `Column<A>` | scalar | (1.5b) |
//! | `Column<A>` | `Row<B>` | `Tensor<A, B>` | (1.6) |
//! | `Tensor<A, B>`, `Transform<A, B>` | `Column<B>` | `Column<A>` | (1.13) |
//! | `Row<A>` | `Tensor<A, B>`, `Transform<A, B>` | `Row<B>` | |
//! | `Row<A>` | `Rotation<A>` | `Row<A>` | |
//! | `Tensor<A, B>` | `Tensor<B, C>` | `Tensor<A, C>` | |
//! | `Transform<A, B>` | `Transform<B, C>` | `Transform<A, C>` | (2.17) |
//! | `Transform`, `Rotation` | `Tensor`, either side | `Tensor` with the outer indices | change of base |
//! | `Rotation<A>` | `Column<A>`, `Rotation<A>` | `Column<A>`, `Rotation<A>` | (1.19), (2.16) |
//!
//! Every other pairing is a compile error that names both types.

use core::marker::PhantomData;
use core::ops::Mul;

use crate::impls::{matrix, vector};
use crate::mat3;
use crate::{Column, Rotation, Row, Scalar, Tensor, Transform};

/// x̄^a · k: a scalar multiple, in the same base.
impl<A, T: Scalar> Mul<T> for Column<A, T> {
    type Output = Column<A, T>;
    #[inline]
    fn mul(self, k: T) -> Column<A, T> {
        Column {
            components: vector::scale(self.components, k),
            base: PhantomData,
        }
    }
}

/// x̲_a · k: a scalar multiple, in the same base.
impl<A, T: Scalar> Mul<T> for Row<A, T> {
    type Output = Row<A, T>;
    #[inline]
    fn mul(self, k: T) -> Row<A, T> {
        Row {
            components: vector::scale(self.components, k),
            base: PhantomData,
        }
    }
}

/// X^a_b · k: a scalar multiple, in the same bases.
impl<A, B, T: Scalar> Mul<T> for Tensor<A, B, T> {
    type Output = Tensor<A, B, T>;
    #[inline]
    fn mul(self, k: T) -> Tensor<A, B, T> {
        Tensor {
            columns: matrix::scale(self.columns, k),
            bases: PhantomData,
        }
    }
}

/// x̲_a · ū^a: the scalar product (1.5b).
impl<A, T: Scalar> Mul<Column<A, T>> for Row<A, T> {
    type Output = T;
    #[inline]
    fn mul(self, u: Column<A, T>) -> T {
        mat3::dot(&self.components, &u.components)
    }
}

/// x̄^a · u̲_b: the dyad (1.6), a `Tensor<A, B>`.
impl<A, B, T: Scalar> Mul<Row<B, T>> for Column<A, T> {
    type Output = Tensor<A, B, T>;
    #[inline]
    fn mul(self, u: Row<B, T>) -> Tensor<A, B, T> {
        Tensor {
            columns: mat3::outer(&u.components, &self.components),
            bases: PhantomData,
        }
    }
}

/// X^a_b · x̄^b = x̄^a.
impl<A, B, T: Scalar> Mul<Column<B, T>> for Tensor<A, B, T> {
    type Output = Column<A, T>;
    #[inline]
    fn mul(self, x: Column<B, T>) -> Column<A, T> {
        Column {
            components: mat3::vec_mul(&x.components, &self.columns),
            base: PhantomData,
        }
    }
}

/// x̲_a · X^a_b = x̲_b.
impl<A, B, T: Scalar> Mul<Tensor<A, B, T>> for Row<A, T> {
    type Output = Row<B, T>;
    #[inline]
    fn mul(self, m: Tensor<A, B, T>) -> Row<B, T> {
        Row {
            components: mat3::mul_vec(&m.columns, &self.components),
            base: PhantomData,
        }
    }
}

/// X^a_b · Y^b_c = Z^a_c.
impl<A, B, C, T: Scalar> Mul<Tensor<B, C, T>> for Tensor<A, B, T> {
    type Output = Tensor<A, C, T>;
    #[inline]
    fn mul(self, other: Tensor<B, C, T>) -> Tensor<A, C, T> {
        Tensor {
            columns: mat3::mul(&other.columns, &self.columns),
            bases: PhantomData,
        }
    }
}

/// E^s_r · x̄^r = x̄^s (1.13).
impl<A, B, T: Scalar> Mul<Column<B, T>> for Transform<A, B, T> {
    type Output = Column<A, T>;
    #[inline]
    fn mul(self, x: Column<B, T>) -> Column<A, T> {
        Column {
            components: mat3::vec_mul(&x.components, &self.columns),
            base: PhantomData,
        }
    }
}

/// x̲_s · E^s_r = x̲_r.
impl<A, B, T: Scalar> Mul<Transform<A, B, T>> for Row<A, T> {
    type Output = Row<B, T>;
    #[inline]
    fn mul(self, e: Transform<A, B, T>) -> Row<B, T> {
        Row {
            components: mat3::mul_vec(&e.columns, &self.components),
            base: PhantomData,
        }
    }
}

/// E^s_r · E^r_q = E^s_q (2.17).
impl<A, B, C, T: Scalar> Mul<Transform<B, C, T>> for Transform<A, B, T> {
    type Output = Transform<A, C, T>;
    #[inline]
    fn mul(self, e: Transform<B, C, T>) -> Transform<A, C, T> {
        Transform {
            columns: mat3::mul(&e.columns, &self.columns),
            bases: PhantomData,
        }
    }
}

/// E^s_r · X^r_b = X^s_b: a change of the tensor's upper base.
impl<A, B, C, T: Scalar> Mul<Tensor<B, C, T>> for Transform<A, B, T> {
    type Output = Tensor<A, C, T>;
    #[inline]
    fn mul(self, x: Tensor<B, C, T>) -> Tensor<A, C, T> {
        Tensor {
            columns: mat3::mul(&x.columns, &self.columns),
            bases: PhantomData,
        }
    }
}

/// X^a_s · E^s_r = X^a_r: a change of the tensor's lower base.
impl<A, B, C, T: Scalar> Mul<Transform<B, C, T>> for Tensor<A, B, T> {
    type Output = Tensor<A, C, T>;
    #[inline]
    fn mul(self, e: Transform<B, C, T>) -> Tensor<A, C, T> {
        Tensor {
            columns: mat3::mul(&e.columns, &self.columns),
            bases: PhantomData,
        }
    }
}

/// R̄ · x̄^s = x̄_R^s (1.19).
impl<A, T: Scalar> Mul<Column<A, T>> for Rotation<A, T> {
    type Output = Column<A, T>;
    #[inline]
    fn mul(self, x: Column<A, T>) -> Column<A, T> {
        Column {
            components: mat3::vec_mul(&x.components, &self.columns),
            base: PhantomData,
        }
    }
}

/// R̄₂ · R̄₁ (2.16): first R̄₁, then R̄₂.
impl<A, T: Scalar> Mul<Rotation<A, T>> for Rotation<A, T> {
    type Output = Self;
    #[inline]
    fn mul(self, first: Self) -> Self {
        Self {
            columns: mat3::mul(&first.columns, &self.columns),
            bases: PhantomData,
        }
    }
}

/// x̲_s · R̄ = [R̄ᵀ · x̄^s]ᵀ.
impl<A, T: Scalar> Mul<Rotation<A, T>> for Row<A, T> {
    type Output = Row<A, T>;
    #[inline]
    fn mul(self, r: Rotation<A, T>) -> Row<A, T> {
        Row {
            components: mat3::mul_vec(&r.columns, &self.components),
            base: PhantomData,
        }
    }
}

/// R^s_s · X^s_b = Y^s_b.
impl<A, B, T: Scalar> Mul<Tensor<A, B, T>> for Rotation<A, T> {
    type Output = Tensor<A, B, T>;
    #[inline]
    fn mul(self, x: Tensor<A, B, T>) -> Tensor<A, B, T> {
        Tensor {
            columns: mat3::mul(&x.columns, &self.columns),
            bases: PhantomData,
        }
    }
}

/// X^a_s · R^s_s = Y^a_s.
impl<A, B, T: Scalar> Mul<Rotation<B, T>> for Tensor<A, B, T> {
    type Output = Tensor<A, B, T>;
    #[inline]
    fn mul(self, r: Rotation<B, T>) -> Tensor<A, B, T> {
        Tensor {
            columns: mat3::mul(&r.columns, &self.columns),
            bases: PhantomData,
        }
    }
}
