//! The products of points and poses. The table is in [`super`].

use core::ops::{Add, Mul, Sub};

use crate::kernel::{pose as kernel, vector};
use crate::{Column, Point, Pose, Scalar};

/// r̄^a − p̄^a = x̄^a: the displacement from one point to another.
impl<A, T: Scalar> Sub for Point<A, T> {
    type Output = Column<A, T>;
    #[inline]
    fn sub(self, other: Self) -> Column<A, T> {
        Column::from_data(vector::sub(self.components, other.components))
    }
}

/// r̄^a + x̄^a: a point moved by a displacement.
impl<A, T: Scalar> Add<Column<A, T>> for Point<A, T> {
    type Output = Point<A, T>;
    #[inline]
    fn add(self, x: Column<A, T>) -> Point<A, T> {
        Point::from_data(vector::add(self.components, x.components))
    }
}

/// x̄^a + r̄^a, as above.
impl<A, T: Scalar> Add<Point<A, T>> for Column<A, T> {
    type Output = Point<A, T>;
    #[inline]
    fn add(self, p: Point<A, T>) -> Point<A, T> {
        Point::from_data(vector::add(self.components, p.components))
    }
}

/// r̄^a − x̄^a: a point moved back by a displacement.
impl<A, T: Scalar> Sub<Column<A, T>> for Point<A, T> {
    type Output = Point<A, T>;
    #[inline]
    fn sub(self, x: Column<A, T>) -> Point<A, T> {
        Point::from_data(vector::sub(self.components, x.components))
    }
}

/// (E^s_r, r̄^s_{O_r}) · r̄^r = E^s_r r̄^r + r̄^s_{O_r}: a point of frame r,
/// measured in frame s.
impl<S, R, T: Scalar> Mul<Point<R, T>> for Pose<S, R, T> {
    type Output = Point<S, T>;
    #[inline]
    fn mul(self, p: Point<R, T>) -> Point<S, T> {
        let (e, o) = self.parts();
        Point::from_data(kernel::apply(&e, &o, &p.components))
    }
}

/// (E^s_r, r̄^s_{O_r}) · x̄^r = E^s_r x̄^r: a free vector turns, it does not
/// move.
impl<S, R, T: Scalar> Mul<Column<R, T>> for Pose<S, R, T> {
    type Output = Column<S, T>;
    #[inline]
    fn mul(self, x: Column<R, T>) -> Column<S, T> {
        Column::from_data(crate::kernel::matrix::mul_vec(
            &self.parts().0,
            &x.components,
        ))
    }
}

/// The pose of r in s times the pose of q in r: the pose of q in s,
/// (E^s_r E^r_q, E^s_r r̄^r_{O_q} + r̄^s_{O_r}).
impl<S, R, Q, T: Scalar> Mul<Pose<R, Q, T>> for Pose<S, R, T> {
    type Output = Pose<S, Q, T>;
    #[inline]
    fn mul(self, other: Pose<R, Q, T>) -> Pose<S, Q, T> {
        let ((e1, o1), (e2, o2)) = (self.parts(), other.parts());
        let (e, o) = kernel::compose((&e1, &o1), (&e2, &o2));
        Pose::from_parts(e, o)
    }
}

/// D · r̄^s = R̄ r̄^s + t̄: a point moved within frame s.
impl<S, T: Scalar> Mul<Point<S, T>> for crate::pose::RigidMotion<S, T> {
    type Output = Point<S, T>;
    #[inline]
    fn mul(self, p: Point<S, T>) -> Point<S, T> {
        let (r, t) = self.parts();
        Point::from_data(kernel::apply(&r, &t, &p.components))
    }
}

/// D · x̄^s = R̄ x̄^s: a vector turned, not moved.
impl<S, T: Scalar> Mul<Column<S, T>> for crate::pose::RigidMotion<S, T> {
    type Output = Column<S, T>;
    #[inline]
    fn mul(self, x: Column<S, T>) -> Column<S, T> {
        Column::from_data(crate::kernel::matrix::mul_vec(
            &self.parts().0,
            &x.components,
        ))
    }
}

/// D₂ · D₁: first D₁, then D₂, (R̄₂R̄₁, R̄₂t̄₁ + t̄₂).
impl<S, T: Scalar> Mul for crate::pose::RigidMotion<S, T> {
    type Output = Self;
    #[inline]
    fn mul(self, first: Self) -> Self {
        let ((r2, t2), (r1, t1)) = (self.parts(), first.parts());
        let (r, t) = kernel::compose((&r2, &t2), (&r1, &t1));
        Self::from_parts(r, t)
    }
}
