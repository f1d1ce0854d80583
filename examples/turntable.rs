//! A bead in a radial groove of a turntable: the transport theorem (3.12) and
//! its second-order form, checked against finite differences in the room.
//!
//! The room is base s, the turntable base r; r turns about ē_3 at the constant
//! rate Ω, so E^s_r(t) = R̄(Ωt ē_3). The bead slides in the groove along ē_1 of r:
//! x̄^r(t) = (r0 + A sin νt, 0, 0).
//!
//! Then the same bead on a table whose axis is off the room's origin and
//! whose rate grows, r̄^r_P = (ρ₀ + ut, 0, 0.1) at c̄ = (2, 1, 0): its
//! velocity and acceleration in the room from the table's `Twist` and
//! `SpatialAcceleration`, v̄^s_P = v̄^s_{O_r} + E^s_r (ṙ^r_P + ω̃^r r̄^r_P)
//! and the Coriolis, Euler and centripetal terms, beside central finite
//! differences of the closed-form path.
//!
//! Run with `cargo run --example turntable`.

use hassenpflug::kinematics::{
    Acceleration, AngularAcceleration, AngularVelocity, SpatialAcceleration, TimeStep, Twist,
    Velocity,
};
use hassenpflug::{Column, Notation, Point, Pose, Rotation, Transform};

hassenpflug::frame! {
    /// The room: stationary.
    pub S = "s";
    /// The turntable: turns relative to the room.
    pub R = "r";
}

const OMEGA: f64 = 2.0; // Ω, rad/s: the turntable's rate
const R0: f64 = 0.5; // mean distance of the bead from the axis
const AMP: f64 = 0.2; // A: amplitude of the bead's oscillation in the groove
const NU: f64 = 3.0; // ν, rad/s: its frequency

/// E^s_r(t): r is s turned through Ωt about ē_3.
fn e_sr(t: f64) -> Transform<S, R> {
    Transform::from_rotation(Rotation::about_e3(OMEGA * t))
}

/// x̄^r(t): the bead's position on the turntable.
fn x_r(t: f64) -> Column<R> {
    Column::new(R0 + AMP * (NU * t).sin(), 0.0, 0.0)
}

/// ẋ^r(t): the apparent velocity, d/dt of the components in r.
fn xdot_r(t: f64) -> Velocity<R, R> {
    Velocity::new(AMP * NU * (NU * t).cos(), 0.0, 0.0)
}

/// ẍ^r(t): the apparent acceleration.
fn xddot_r(t: f64) -> Acceleration<R, R> {
    Acceleration::new(-AMP * NU * NU * (NU * t).sin(), 0.0, 0.0)
}

/// x̄^s(t) = E^s_r(t) · x̄^r(t) (3.11): the bead seen from the room.
fn x_s(t: f64) -> Column<S> {
    e_sr(t) * x_r(t)
}

fn main() {
    // ω̄^r: the angular velocity of r relative to s, expressed in r. Ω is
    // constant, so the angular acceleration is zero.
    let w = AngularVelocity::<R, R, S>::new(0.0, 0.0, OMEGA);
    let w_dot = AngularAcceleration::<R, R, S>::zero();
    println!("Turntable: Ω = {OMEGA} rad/s about ē_3; bead at x̄^r = (r0 + A sin νt, 0, 0)");
    println!(
        "  r0 = {R0}, A = {AMP}, ν = {NU} rad/s\n  {:.4}\n",
        w.named("ω")
    );

    // Central differences of x̄^s with step h. Writing x̄^s in the plane as
    // the complex number r0 e^{iΩt} + (A/2i)(e^{i(Ω+ν)t} − e^{i(Ω−ν)t}) shows
    // that its k-th derivative is at most M_k = (r0 + A)(Ω + ν)^k. Taylor's
    // theorem bounds the truncation error by h²/6 · M_3 (velocity) and
    // h²/12 · M_4 (acceleration); rounding adds about δ/h and 4δ/h², with δ a
    // few ulps of |x̄^s| (δ = 16 ε (r0 + A)).
    let h = 1e-3;
    let dt = TimeStep(h);
    let m = |k: i32| (R0 + AMP) * (OMEGA + NU).powi(k);
    let delta = 16.0 * f64::EPSILON * (R0 + AMP);
    let v_bound = h * h / 6.0 * m(3) + delta / h;
    let a_bound = h * h / 12.0 * m(4) + 4.0 * delta / (h * h);

    for t in [0.3, 0.7, 1.9] {
        println!("── t = {t} s ──────────────────────────────────────────");
        let (x, v_app, a_app) = (x_r(t), xdot_r(t), xddot_r(t));
        println!("  {:.4}", x.named("x"));
        println!("  {:.4}   apparent velocity", v_app.named("x"));
        println!("  {:.4}   apparent acceleration", a_app.named("x"));

        // (3.12): ẋ^r + ω̃^r_r · x̄^r is the velocity taken in s, expressed in r.
        let v_in_r: Velocity<R, S> = v_app.transport(x, w);
        // The acceleration taken in s: ẍ^r + 2 ω̄ × ẋ^r + ω̄̇ × x̄ + ω̄ × (ω̄ × x̄).
        let a_in_r: Acceleration<R, S> = a_app.transport(x, v_app, w, w_dot);
        let coriolis = w.cross(v_app.to_column()) * 2.0;
        let centripetal = w.cross(w.cross(x));
        println!(
            "  {:.4}   velocity taken in the room, in r",
            v_in_r.named("x")
        );
        println!(
            "  {:.4}   acceleration taken in the room, in r",
            a_in_r.named("x")
        );
        println!(
            "    {:.4}   Coriolis 2ω̄×ẋ^r: the sideways push of the groove wall on the moving bead",
            coriolis.named("a_Cor")
        );
        println!(
            "    {:.4}   centripetal ω̄×(ω̄×x̄): points to the axis, −Ω² times the distance",
            centripetal.named("a_cen")
        );

        // Into the room base: ẋ^s = E^s_r · [ẋ^r + ω̃^r_r · x̄^r] (3.12).
        let e = e_sr(t);
        let v_s: Velocity<S, S> = e * v_in_r;
        let a_s: Acceleration<S, S> = e * a_in_r;
        println!("  {:.4}", v_s.named("x"));
        println!("  {:.4}", a_s.named("x"));

        // The same from positions alone: central differences of x̄^s.
        let (before, now, after) = (x_s(t - h), x_s(t), x_s(t + h));
        let v_fd: Velocity<S, S> = (after - before) / TimeStep(2.0 * h);
        let a_fd: Acceleration<S, S> = ((after - now) / dt - (now - before) / dt) / dt;
        let (v_err, a_err) = ((v_s - v_fd).norm(), (a_s - a_fd).norm());
        println!("  finite differences, h = {h}:");
        println!("    |ẋ^s − Δx̄^s/2h|   = {v_err:.2e}  (bound {v_bound:.2e})");
        println!("    |ẍ^s − Δ²x̄^s/h²|  = {a_err:.2e}  (bound {a_bound:.2e})");
        assert!(v_err < v_bound, "velocity off by {v_err:e}");
        assert!(a_err < a_bound, "acceleration off by {a_err:e}");

        // What goes wrong without (3.12): E^s_r · ẋ^r is only the apparent
        // velocity turned into s, a Velocity<S, R>, not ẋ^s.
        let naive: Velocity<S, R> = e * v_app;
        let miss = (naive.to_column() - v_fd.to_column()).norm();
        println!("    E^s_r·ẋ^r misses ẋ^s by {miss:.4} = Ω|x̄^r|: the term ω̃ x̄ of (3.12)\n");
        assert!((miss - OMEGA * x.norm()).abs() < v_bound);

        // The types keep the two velocities apart. This line does not compile
        // (mismatched types: expected `Derivative<R, R, ..>`, found
        // `Derivative<S, S, ..>`):
        // let nonsense = v_app + v_s; // ẋ^r + ẋ^s
    }
    off_axis();
}

hassenpflug::frame! {
    /// The room, for the table off its origin.
    pub Room = "room";
    /// The turntable off the room's origin: ē₃ its axis, the rod along ē₁.
    pub Table = "table";
}

const CENTRE: [f64; 3] = [2.0, 1.0, 0.0];
const OMEGA0: f64 = 1.5; // ω₀, rad/s
const ALPHA: f64 = 0.4; // α, rad/s²
const RHO0: f64 = 0.2; // ρ₀, m
const U: f64 = 0.3; // u, m/s: the bead's speed along the rod

fn angle(t: f64) -> f64 {
    0.25 + OMEGA0 * t + 0.5 * ALPHA * t * t
}

fn table_in_room(t: f64) -> Pose<Room, Table> {
    Pose::new(
        Transform::from_rotation(Rotation::about_e3(angle(t))),
        Point::from_array(CENTRE),
    )
}

fn bead(t: f64) -> Point<Table> {
    Point::new(RHO0 + U * t, 0.0, 0.1)
}

/// The bead in the room, in closed form.
fn path(t: f64) -> [f64; 3] {
    (table_in_room(t) * bead(t)).to_array()
}

/// The same bead on a table whose axis is off the room's origin, and
/// speeding up: the table's twist, its spatial acceleration, and each term.
fn off_axis() {
    let t = 1.0;
    let omega = OMEGA0 + ALPHA * t;
    let twist =
        Twist::<Table, Table, Room>::new(AngularVelocity::new(0.0, 0.0, omega), Velocity::zero());
    let acceleration = SpatialAcceleration::<Table, Table, Room>::new(
        AngularAcceleration::new(0.0, 0.0, ALPHA),
        Acceleration::zero(),
    );
    let e = table_in_room(t).transform();
    let apparent = Velocity::<Table, Table>::new(U, 0.0, 0.0);
    let v: Velocity<Room, Room> = e * twist.velocity_of(bead(t), apparent);
    let a: Acceleration<Room, Room> =
        e * twist.acceleration_of(bead(t), apparent, Acceleration::zero(), acceleration);

    let r = bead(t).to_column();
    let w = Column::<Table>::new(0.0, 0.0, omega);
    let w_dot = Column::<Table>::new(0.0, 0.0, ALPHA);
    let apparent_column = Column::<Table>::new(U, 0.0, 0.0);
    println!("\n── Off the axis: the table's centre at {CENTRE:?} m, ω = ω₀ + αt ──");
    println!("The bead at t = {t} s, the table turning at {omega:.2} rad/s");
    println!("  {:.6}", table_in_room(t));
    println!("  position {:.6}", (table_in_room(t) * bead(t)).named("r"));
    println!("  velocity {:.6}", v.named("r"));
    println!("  acceleration {:.6}", a.named("r"));
    println!("    of which, in the room:");
    println!(
        "      Coriolis    2ω×ṙ     {:.6}",
        e * (w.cross(apparent_column) * 2.0)
    );
    println!("      Euler       ω̇×r      {:.6}", e * w_dot.cross(r));
    println!("      centripetal ω×(ω×r)  {:.6}", e * w.cross(w.cross(r)));

    // Central differences of the closed-form path, h = 2⁻¹⁰ s.
    let h = 1.0 / 1024.0;
    let (m, p) = (path(t - h), path(t + h));
    let c = path(t);
    let fd_v: [f64; 3] = core::array::from_fn(|i| (p[i] - m[i]) / (2.0 * h));
    let fd_a: [f64; 3] = core::array::from_fn(|i| (p[i] - 2.0 * c[i] + m[i]) / (h * h));
    let apart = |x: [f64; 3], y: [f64; 3]| (0..3).fold(0.0f64, |d, i| d.max((x[i] - y[i]).abs()));
    let dv = apart(v.to_array(), fd_v);
    let da = apart(a.to_array(), fd_a);
    println!("Central differences of the path (h = 2⁻¹⁰ s), second order:");
    println!("  velocity {fd_v:.6?}, {dv:.2e} m/s from the twist's");
    println!("  acceleration {fd_a:.6?}, {da:.2e} m/s² from the twist's");
    // The truncation error of both stencils is h²/6 |x⃛| and h²/12 |x⁽⁴⁾|,
    // about 10⁻⁶ here; the formulas agree to that.
    assert!(dv < 1e-5 && da < 1e-5, "the twist disagrees with the path");
}
