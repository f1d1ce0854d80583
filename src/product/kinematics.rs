//! The products of section 3: derivatives, rate tensors, angular
//! velocities and accelerations, with transformations, rotations, scalars
//! and time steps. The table is in [`super`].

use core::ops::{Add, Div, Mul};

use crate::kernel::{matrix, vector};
use crate::kinematics::{
    AngularAcceleration, AngularVelocity, Derivative, Lower, Order0, Order1, Raise,
    SpatialAcceleration, TensorRate, TimeStep, Twist,
};
use crate::{Column, Rotation, Scalar, Transform};

/// A scalar multiple of a derivative: the order stays.
impl<A, W, N, T: Scalar> Mul<T> for Derivative<A, W, N, T> {
    type Output = Self;
    #[inline]
    fn mul(self, k: T) -> Self {
        Self::from_data(vector::scale(self.components, k))
    }
}

/// (d^N x/dt^N) · Δt = d^(N−1) x/dt^(N−1) over the step: the order drops.
impl<A, W, N: Lower, T: Scalar> Mul<TimeStep<T>> for Derivative<A, W, N, T> {
    type Output = Derivative<A, W, N::Down, T>;
    #[inline]
    fn mul(self, dt: TimeStep<T>) -> Self::Output {
        Derivative::from_data(vector::scale(self.components, dt.0))
    }
}

/// (d^N x/dt^N) / Δt: a finite difference of derivatives; the order rises.
impl<A, W, N: Raise, T: Scalar> Div<TimeStep<T>> for Derivative<A, W, N, T> {
    type Output = Derivative<A, W, N::Up, T>;
    #[inline]
    fn div(self, dt: TimeStep<T>) -> Self::Output {
        Derivative::from_data(vector::div(self.components, dt.0))
    }
}

/// Δx̄^a / Δt: the finite difference of a column's components in base a is a
/// velocity taken in a.
impl<A, T: Scalar> Div<TimeStep<T>> for Column<A, T> {
    type Output = Derivative<A, A, Order1, T>;
    #[inline]
    fn div(self, dt: TimeStep<T>) -> Self::Output {
        Derivative::from_data(vector::div(self.components, dt.0))
    }
}

/// x̄^a + Δx̄^a: a column advanced by a displacement taken in its own base
/// (for example ẋ^a · Δt).
impl<A, T: Scalar> Add<Derivative<A, A, Order0, T>> for Column<A, T> {
    type Output = Column<A, T>;
    #[inline]
    fn add(self, step: Derivative<A, A, Order0, T>) -> Column<A, T> {
        Column::from_data(vector::add(self.components, step.components))
    }
}

/// Δx̄^a + x̄^a, as above.
impl<A, T: Scalar> Add<Column<A, T>> for Derivative<A, A, Order0, T> {
    type Output = Column<A, T>;
    #[inline]
    fn add(self, x: Column<A, T>) -> Column<A, T> {
        Column::from_data(vector::add(self.components, x.components))
    }
}

/// E^s_a · (d^N x/dt^N, expressed in a) = the same derivative expressed in
/// s: the base it was taken in does not change.
impl<A, B, W, N, T: Scalar> Mul<Derivative<B, W, N, T>> for Transform<A, B, T> {
    type Output = Derivative<A, W, N, T>;
    #[inline]
    fn mul(self, d: Derivative<B, W, N, T>) -> Self::Output {
        Derivative::from_data(matrix::mul_vec(&self.columns, &d.components))
    }
}

/// R̄ · (a derivative in base a): the vector turned within a.
impl<A, W, N, T: Scalar> Mul<Derivative<A, W, N, T>> for Rotation<A, T> {
    type Output = Derivative<A, W, N, T>;
    #[inline]
    fn mul(self, d: Derivative<A, W, N, T>) -> Self::Output {
        Derivative::from_data(matrix::mul_vec(&self.columns, &d.components))
    }
}

/// A scalar multiple of a rate tensor: the order stays.
impl<A, B, N, T: Scalar> Mul<T> for TensorRate<A, B, N, T> {
    type Output = Self;
    #[inline]
    fn mul(self, k: T) -> Self {
        Self::from_data(matrix::scale(self.columns, k))
    }
}

/// E^a_b · X^b_c (rate N) = X^a_c (rate N): Ė^s_r = E^s_r · ω̃^r_r (3.10).
impl<A, B, C, N, T: Scalar> Mul<TensorRate<B, C, N, T>> for Transform<A, B, T> {
    type Output = TensorRate<A, C, N, T>;
    #[inline]
    fn mul(self, x: TensorRate<B, C, N, T>) -> Self::Output {
        TensorRate::from_data(matrix::mul(&self.columns, &x.columns))
    }
}

/// X^a_b (rate N) · E^b_c = X^a_c (rate N): Ė^s_r = ω̃^s_s · E^s_r (3.9).
impl<A, B, C, N, T: Scalar> Mul<Transform<B, C, T>> for TensorRate<A, B, N, T> {
    type Output = TensorRate<A, C, N, T>;
    #[inline]
    fn mul(self, e: Transform<B, C, T>) -> Self::Output {
        TensorRate::from_data(matrix::mul(&self.columns, &e.columns))
    }
}

/// X (rate N) · Δt: the change over the step, of order N − 1.
impl<A, B, N: Lower, T: Scalar> Mul<TimeStep<T>> for TensorRate<A, B, N, T> {
    type Output = TensorRate<A, B, N::Down, T>;
    #[inline]
    fn mul(self, dt: TimeStep<T>) -> Self::Output {
        TensorRate::from_data(matrix::scale(self.columns, dt.0))
    }
}

/// The products an angular velocity and an angular acceleration share.
macro_rules! three_base_products {
    ($ty:ident) => {
        /// E^f_e · ω̄^e = ω̄^f: the same vector expressed in another base.
        impl<A, B, P, Q, T: Scalar> Mul<$ty<B, P, Q, T>> for Transform<A, B, T> {
            type Output = $ty<A, P, Q, T>;
            #[inline]
            fn mul(self, w: $ty<B, P, Q, T>) -> Self::Output {
                $ty::from_data(matrix::mul_vec(&self.columns, &w.components))
            }
        }

        /// A scalar multiple, with the same bases.
        impl<E, R, S, T: Scalar> Mul<T> for $ty<E, R, S, T> {
            type Output = Self;
            #[inline]
            fn mul(self, k: T) -> Self {
                Self::from_data(vector::scale(self.components, k))
            }
        }

        /// Each element divided by a scalar, with the same bases.
        impl<E, R, S, T: Scalar> Div<T> for $ty<E, R, S, T> {
            type Output = Self;
            #[inline]
            fn div(self, k: T) -> Self {
                Self::from_data(vector::div(self.components, k))
            }
        }
    };
}

three_base_products!(AngularVelocity);
three_base_products!(AngularAcceleration);

/// The products of the six-element pairs (twist, spatial acceleration).
macro_rules! pair_products {
    ($ty:ident) => {
        /// E^f_e · (ω̄^e, v̄^e) = (ω̄^f, v̄^f): the same pair expressed in
        /// another base, each half turned.
        impl<A, B, P, Q, T: Scalar> Mul<$ty<B, P, Q, T>> for Transform<A, B, T> {
            type Output = $ty<A, P, Q, T>;
            #[inline]
            fn mul(self, x: $ty<B, P, Q, T>) -> Self::Output {
                let d = x.data;
                let w = matrix::mul_vec(&self.columns, &[d[0], d[1], d[2]]);
                let v = matrix::mul_vec(&self.columns, &[d[3], d[4], d[5]]);
                $ty::from_data([w[0], w[1], w[2], v[0], v[1], v[2]])
            }
        }
    };
}

pair_products!(Twist);
pair_products!(SpatialAcceleration);

/// ω̄ · Δt = Δϑ̄ (3.2), (3.8): the rotation vector of base r relative to s
/// over a step short enough for ω to be constant, in base e.
impl<E, R, S, T: Scalar> Mul<TimeStep<T>> for AngularVelocity<E, R, S, T> {
    type Output = Column<E, T>;
    #[inline]
    fn mul(self, dt: TimeStep<T>) -> Column<E, T> {
        Column::from_data(vector::scale(self.components, dt.0))
    }
}

/// ω̇ · Δt = Δω: the change of angular velocity over the step.
impl<E, R, S, T: Scalar> Mul<TimeStep<T>> for AngularAcceleration<E, R, S, T> {
    type Output = AngularVelocity<E, R, S, T>;
    #[inline]
    fn mul(self, dt: TimeStep<T>) -> Self::Output {
        AngularVelocity::from_data(vector::scale(self.components, dt.0))
    }
}
