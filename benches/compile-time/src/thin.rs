//! The thin-wrapper design, for comparison with the library in the
//! compile-time stress: the same tagged types and operations as far as the
//! stress files use them, each method one call of a kernel generic over the
//! scalar only (the library's own kernel, `hassenpflug::kernel`), so
//! that a new pair of tags instantiates only these one-line wrappers and
//! nothing beneath them.

#![allow(dead_code)]

use hassenpflug::kernel::{matrix, quaternion, vector};

use core::marker::PhantomData;

pub struct Column<A>([f64; 3], PhantomData<fn() -> A>);
pub struct Transform<A, B>([[f64; 3]; 3], PhantomData<fn() -> (A, B)>);
pub struct EulerParameters<A, B>([f64; 4], PhantomData<fn() -> (A, B)>);

impl<A> Clone for Column<A> {
    #[inline]
    fn clone(&self) -> Self {
        *self
    }
}
impl<A> Copy for Column<A> {}
impl<A, B> Clone for Transform<A, B> {
    #[inline]
    fn clone(&self) -> Self {
        *self
    }
}
impl<A, B> Copy for Transform<A, B> {}
impl<A, B> Clone for EulerParameters<A, B> {
    #[inline]
    fn clone(&self) -> Self {
        *self
    }
}
impl<A, B> Copy for EulerParameters<A, B> {}

impl<A> Column<A> {
    #[inline]
    pub fn new(a: f64, b: f64, c: f64) -> Self {
        Self([a, b, c], PhantomData)
    }
    #[inline]
    pub fn norm(self) -> f64 {
        vector::norm(&self.0)
    }
}

impl<A, B> Transform<A, B> {
    #[inline]
    pub fn from_rows_unchecked(m: [[f64; 3]; 3]) -> Self {
        Self(matrix::from_rows(m), PhantomData)
    }
    #[inline]
    pub fn identity() -> Self {
        Self(matrix::identity(), PhantomData)
    }
    #[inline]
    pub fn transpose(self) -> Transform<B, A> {
        Transform(matrix::transpose(self.0), PhantomData)
    }
    #[inline]
    pub fn determinant(self) -> f64 {
        matrix::det(&self.0)
    }
}

impl<A, B> EulerParameters<A, B> {
    #[inline]
    pub fn from_transform(e: Transform<A, B>) -> Self {
        Self(quaternion::from_matrix_canonical(&e.0), PhantomData)
    }
    #[inline]
    pub fn rotate(self, x: Column<B>) -> Column<A> {
        Column(quaternion::rotate(&self.0, &x.0), PhantomData)
    }
}

impl<A, B> core::ops::Mul<Column<B>> for Transform<A, B> {
    type Output = Column<A>;
    #[inline]
    fn mul(self, x: Column<B>) -> Column<A> {
        Column(matrix::mul_vec(&self.0, &x.0), PhantomData)
    }
}

impl<A, B, C> core::ops::Mul<Transform<B, C>> for Transform<A, B> {
    type Output = Transform<A, C>;
    #[inline]
    fn mul(self, e: Transform<B, C>) -> Transform<A, C> {
        Transform(matrix::mul(&self.0, &e.0), PhantomData)
    }
}

impl<A> core::ops::Add for Column<A> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self(vector::add(self.0, o.0), PhantomData)
    }
}

impl<A> core::ops::Sub for Column<A> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self(vector::sub(self.0, o.0), PhantomData)
    }
}

impl<A> core::ops::Mul<f64> for Column<A> {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        Self(vector::scale(self.0, k), PhantomData)
    }
}
