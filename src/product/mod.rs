//! The product table: `*` is the notation's `·`, defined exactly where the
//! adjacent indices contract, with the result type the notation gives.
//! Every product between two types of this crate is here, and nowhere
//! else: [`algebra`](self) for sections 1, 2 and 4, `kinematics` for
//! section 3, `pose` for points and poses. Every other pairing is a compile error that names both types.
//!
//! `T` is the scalar; `N` a derivative's order, `N − 1` and `N + 1` its
//! neighbours (`Order0` … `Order4`).
//!
//! | left | right | result | equation |
//! |---|---|---|---|
//! | `Row<A>` | `Column<A>` | `T` | x̲_a · ū^a (1.5b) |
//! | `Column<A>` | `Row<B>` | `Tensor<A, B>` | x̄^a · u̲_b, the dyad (1.6) |
//! | `Tensor<A, B>` | `Column<B>` | `Column<A>` | X^a_b · x̄^b |
//! | `Row<A>` | `Tensor<A, B>` | `Row<B>` | x̲_a · X^a_b |
//! | `Tensor<A, B>` | `Tensor<B, C>` | `Tensor<A, C>` | X^a_b · Y^b_c |
//! | `Transform<A, B>` | `Column<B>` | `Column<A>` | E^s_r · x̄^r = x̄^s (1.13) |
//! | `Row<A>` | `Transform<A, B>` | `Row<B>` | x̲_s · E^s_r = x̲_r |
//! | `Transform<A, B>` | `Transform<B, C>` | `Transform<A, C>` | E^s_r · E^r_q = E^s_q, (1.13) twice |
//! | `Transform<A, B>` | `Tensor<B, C>` | `Tensor<A, C>` | E^s_r · X^r_b, a change of base |
//! | `Tensor<A, B>` | `Transform<B, C>` | `Tensor<A, C>` | X^a_s · E^s_r, a change of base |
//! | `Rotation<A>` | `Column<A>` | `Column<A>` | R̄ · x̄^s = x̄_R^s (1.19) |
//! | `Rotation<A>` | `Rotation<A>` | `Rotation<A>` | R̄₂ · R̄₁ (2.16), (2.17) |
//! | `Row<A>` | `Rotation<A>` | `Row<A>` | x̲_s · R̄ |
//! | `Rotation<A>` | `Tensor<A, B>` | `Tensor<A, B>` | R^s_s · X^s_b |
//! | `Tensor<A, B>` | `Rotation<B>` | `Tensor<A, B>` | X^a_s · R^s_s |
//! | `EulerParameters<A, B>` | `EulerParameters<B, C>` | `EulerParameters<A, C>` | q_sr ⊗ q_rq = q_sq, E(q_sr ⊗ q_rq) = E^s_r · E^r_q (4.3) |
//! | `Point<A>` | `- Point<A>` | `Column<A>` | r̄^a − p̄^a, a displacement |
//! | `Point<A>` | `± Column<A>` | `Point<A>` | r̄^a ± x̄^a (and `Column<A> + Point<A>`) |
//! | `Pose<S, R>` | `Point<R>` | `Point<S>` | r̄^s = E^s_r r̄^r + r̄^s_{O_r} |
//! | `Pose<S, R>` | `Column<R>` | `Column<S>` | x̄^s = E^s_r x̄^r: vectors turn, they do not move |
//! | `Pose<S, R>` | `Pose<R, Q>` | `Pose<S, Q>` | (E^s_r E^r_q, E^s_r r̄^r_{O_q} + r̄^s_{O_r}) |
//! | `RigidMotion<S>` | `Point<S>` | `Point<S>` | R̄ r̄^s + t̄, a point moved within s |
//! | `RigidMotion<S>` | `Column<S>` | `Column<S>` | R̄ x̄^s |
//! | `RigidMotion<S>` | `RigidMotion<S>` | `RigidMotion<S>` | D₂ · D₁, first D₁ |
//! | `Column<A>` | `T` | `Column<A>` | x̄^a k |
//! | `Row<A>` | `T` | `Row<A>` | x̲_a k |
//! | `Tensor<A, B>` | `T` | `Tensor<A, B>` | X^a_b k |
//! | `Derivative<A, W, N>` | `T` | `Derivative<A, W, N>` | a multiple of a derivative |
//! | `Derivative<A, W, N>` | `TimeStep` | `Derivative<A, W, N − 1>` | ẋ Δt, a displacement |
//! | `Derivative<A, W, N>` | `/ TimeStep` | `Derivative<A, W, N + 1>` | a finite difference |
//! | `Column<A>` | `/ TimeStep` | `Derivative<A, A, Order1>` | Δx̄^a / Δt = ẋ^a |
//! | `Column<A>` | `+ Derivative<A, A, Order0>` | `Column<A>` | x̄^a + ẋ^a Δt (either order) |
//! | `Transform<A, B>` | `Derivative<B, W, N>` | `Derivative<A, W, N>` | E^s_r · ẋ^r (3.12) |
//! | `Rotation<A>` | `Derivative<A, W, N>` | `Derivative<A, W, N>` | R̄ · ẋ |
//! | `TensorRate<A, B, N>` | `T` | `TensorRate<A, B, N>` | a multiple of a rate |
//! | `Transform<A, B>` | `TensorRate<B, C, N>` | `TensorRate<A, C, N>` | Ė^s_r = E^s_r · ω̃^r_r (3.10) |
//! | `TensorRate<A, B, N>` | `Transform<B, C>` | `TensorRate<A, C, N>` | Ė^s_r = ω̃^s_s · E^s_r (3.9) |
//! | `TensorRate<A, B, N>` | `TimeStep` | `TensorRate<A, B, N − 1>` | Ė Δt |
//! | `Transform<A, B>` | `AngularVelocity<B, R, S>` | `AngularVelocity<A, R, S>` | E^s_r · ω̄^r = ω̄^s (3.16) |
//! | `AngularVelocity<E, R, S>` | `T`, `/ T` | `AngularVelocity<E, R, S>` | ω̄ k, ω̄ / k |
//! | `AngularVelocity<E, R, S>` | `TimeStep` | `Column<E>` | ω̄ Δt = Δϑ̄ (3.2), (3.8) |
//! | `Transform<A, B>` | `AngularAcceleration<B, R, S>` | `AngularAcceleration<A, R, S>` | E^s_r · ω̄̇^r |
//! | `AngularAcceleration<E, R, S>` | `T`, `/ T` | `AngularAcceleration<E, R, S>` | ω̄̇ k, ω̄̇ / k |
//! | `AngularAcceleration<E, R, S>` | `TimeStep` | `AngularVelocity<E, R, S>` | ω̄̇ Δt = Δω̄ |
//! | `Transform<A, B>` | `Twist<B, R, S>` | `Twist<A, R, S>` | (E^s_r ω̄^r, E^s_r v̄^r): a twist expressed in another base |
//! | `Transform<A, B>` | `SpatialAcceleration<B, R, S>` | `SpatialAcceleration<A, R, S>` | (E^s_r ω̄̇^r, E^s_r ā^r) |
//!
//! Sums and differences within one set of bases, negation and `k * x` for
//! `f32` and `f64` are in the types' own files; so are the sums of angular
//! velocities, which chain like their subscripts, ω_qr + ω_rs = ω_qs.
//! `tests/products.rs` exercises every row of this table against the same
//! product computed element by element, and fails when a row is added here
//! without a test or a test has no row.

mod algebra;
mod kinematics;
mod pose;
