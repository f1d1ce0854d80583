//! A lidar return, from the lidar through the aircraft's body frame and the
//! NED frame of an airfield to ECEF and geodetic coordinates, and back.
//!
//! Each link is a pose, X^s_r = (E^s_r, r̄^s_{O_r}): r̄^s_P = E^s_r r̄^r_P +
//! r̄^s_{O_r}, and the chain is the product of the links as the notation
//! reads:
//!
//! r̄^ecef_P = X^ecef_ned · X^ned_frd · X^frd_lidar · r̄^lidar_P,
//!
//! where X^ecef_ned is the airfield's local level (its origin at the
//! airfield), X^ned_frd the aircraft's attitude and position in it, and
//! X^frd_lidar the lidar's mounting on the airframe. Every base in the
//! chain is a type: a link in the wrong order, a point of another frame,
//! or an ECEF position rotated into NED without the airfield's origin, does
//! not compile.
//!
//! Run with `cargo run --example sensor_chain`.

use hassenpflug::{Column, Notation, Point, Pose, Rotation, Transform};
use hassenpflug_frames::{AzElRange, Ecef, Enu, Frd, Geodetic, LocalLevel, Ned};

hassenpflug::frame! {
    /// The lidar: ē_1 along its boresight, ē_2 to its right, ē_3 down.
    pub Lidar = "lidar";
}

hassenpflug_frames::body! {
    /// The aircraft, which owns its FRD base.
    pub Aircraft = "aircraft";
}

hassenpflug_frames::site! {
    /// The airfield (Amsterdam Schiphol, roughly; ellipsoidal height): the
    /// origin of the local level.
    pub Airfield = "airfield" at (52.3086, 4.7639, 40.0);
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // X^ecef_ned: the airfield's NED frame in ECEF.
    let airfield = LocalLevel::<Airfield>::fixed();
    let x_ecef_ned: Pose<Ecef, Ned<Airfield>> = airfield.pose_ned();
    println!("The airfield at {:.4}", airfield.geodetic());
    println!("  {:.3}\n", x_ecef_ned);

    // X^ned_frd: the aircraft 2 km north and 1.5 km east of the airfield,
    // 300 m up, heading 30°, pitched up 2°, banked 5° right (yaw, pitch,
    // roll: E^ned_frd = R̄₃(ψ) R̄₂(θ) R̄₁(φ)).
    let (yaw, pitch, roll) = (30f64.to_radians(), 2f64.to_radians(), 5f64.to_radians());
    let e_ned_frd: Transform<Ned<Airfield>, Frd<Aircraft>> = Transform::from_rotation(
        Rotation::about_e3(yaw) * Rotation::about_e2(pitch) * Rotation::about_e1(roll),
    );
    let x_ned_frd = Pose::new(
        e_ned_frd,
        Point::<Ned<Airfield>>::new(2_000.0, 1_500.0, -300.0),
    );
    println!("The aircraft");
    println!("  {:.4}\n", x_ned_frd);

    // X^frd_lidar: the lidar 3 m ahead of the body origin and 0.5 m below,
    // looking forward and 20° down.
    let e_frd_lidar: Transform<Frd<Aircraft>, Lidar> =
        Transform::from_rotation(Rotation::about_e2(-20f64.to_radians()));
    let x_frd_lidar = Pose::new(e_frd_lidar, Point::<Frd<Aircraft>>::new(3.0, 0.0, 0.5));
    println!("The lidar's mounting");
    println!("  {:.4}\n", x_frd_lidar);

    // A return 850 m along the boresight, a little to the right: the top
    // of a mast, as it turns out, 37 m above the airfield's level.
    let r_lidar = Point::<Lidar>::new(850.0, 12.0, 0.0);
    println!("The return");
    println!("  {:.3}", r_lidar.named("r"));

    // Link by link, each base named by its type.
    let r_frd: Point<Frd<Aircraft>> = x_frd_lidar * r_lidar;
    let r_ned: Point<Ned<Airfield>> = x_ned_frd * r_frd;
    let r_ecef: Point<Ecef> = x_ecef_ned * r_ned;
    let geodetic = Geodetic::try_from_ecef(r_ecef)?;
    println!("  {:.3}", r_frd.named("r"));
    println!("  {:.3}", r_ned.named("r"));
    println!("  {:.3}", r_ecef.named("r"));
    println!("  {geodetic:.7}");
    let look: AzElRange<Enu<Airfield>> = airfield.try_look_at(r_ecef)?;
    println!("  {look:.3}\n");

    // The whole chain as one pose, X^ecef_lidar = X^ecef_ned · X^ned_frd · X^frd_lidar.
    let x_ecef_lidar: Pose<Ecef, Lidar> = x_ecef_ned * x_ned_frd * x_frd_lidar;
    let by_chain = x_ecef_lidar * r_lidar;
    println!(
        "One pose for the chain: {:.3} nm from the link-by-link point",
        (by_chain - r_ecef).norm() * 1e9
    );

    // And back: geodetic → ECEF → NED (from the airfield's origin) → body →
    // lidar. Each inverse is Xᵀ: (E^r_s, −E^r_s r̄^s_{O_r}).
    let back_ecef: Point<Ecef> = geodetic.to_ecef();
    let back_ned: Point<Ned<Airfield>> = airfield.ned_of(back_ecef);
    let back_frd: Point<Frd<Aircraft>> = x_ned_frd.inverse() * back_ned;
    let back_lidar: Point<Lidar> = x_frd_lidar.inverse() * back_frd;
    println!("Back to the lidar");
    println!("  {:.6}", back_lidar.named("r"));
    let round_trip = (back_lidar - r_lidar).norm();
    let through_ecef = (airfield.ned_of(r_ecef) - r_ned).norm();
    println!(
        "  round trip through geodetic coordinates: {:.3} nm (φ, λ and h rounded to f64, \
         and the ECEF elements: half a unit in their last place is 0.47 nm)",
        round_trip * 1e9
    );
    println!("  NED → ECEF → NED alone: {:.3} nm", through_ecef * 1e9);
    // The direction of the return, a vector, turns without moving.
    let boresight: Column<Ecef> = x_ecef_lidar * Column::<Lidar>::new(1.0, 0.0, 0.0);
    println!("  the boresight in ECEF: {:.6}", boresight);
    assert!(round_trip < 1e-8, "the round trip is off by {round_trip} m");
    assert!(
        through_ecef < 1e-9,
        "NED → ECEF → NED is off by {through_ecef} m"
    );
    Ok(())
}
