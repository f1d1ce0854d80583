//! An aircraft on approach to an airfield: its velocity in the airfield's
//! North-East-Down base, carried to ECEF and then, through the transport
//! theorem (3.12), to the Earth-centred inertial base.
//!
//! - The airfield's NED base is fixed to the Earth, so the derivative of the
//!   aircraft's NED components is its velocity taken in ECEF:
//!   ω_{ned,ecef} = 0 in (3.12), and E^ecef_ned carries it to ECEF.
//! - ECEF turns relative to ECI at ω = 7.292115 × 10⁻⁵ rad/s about ē_3, so
//!   the velocity taken in ECI is the velocity taken in ECEF plus ω × x̄
//!   (3.12), with x̄ from the Earth's centre; E^eci_ecef at the Earth
//!   rotation angle then expresses it in ECI.
//!
//! Run with `cargo run --example flight`.

use hassenpflug::kinematics::{AngularVelocity, TimeStep, Velocity};
use hassenpflug::{Column, Notation, Point, Transform};
use hassenpflug_frames::earth::{self, Eci, EARTH_ROTATION};
use hassenpflug_frames::{Ecef, Geodetic, LocalLevel, Ned};

hassenpflug_frames::site! {
    /// The airfield (Amsterdam Schiphol, roughly; ellipsoidal height):
    /// the origin of the local level (the runway threshold, say).
    pub Airfield = "airfield" at (52.3086, 4.7639, 40.0);
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let airfield = LocalLevel::<Airfield>::fixed();
    let e_ecef_ned: Transform<Ecef, Ned<Airfield>> = airfield.ecef_from_ned();
    let o_site: Point<Ecef> = airfield.origin();
    println!("The airfield at {:.4}", airfield.geodetic());
    println!("  {:.3}", o_site.named("O"));
    println!("  {:.6}\n", e_ecef_ned);

    // The aircraft: 8 km south-west of the threshold and 600 m above its
    // tangent plane (645 m above the ellipsoid: the Earth curves away by
    // 5 m over 8 km), flying north-east at 70 m/s over the ground and
    // descending at 3.7 m/s (a 3° glide path). A position is a point: the
    // site's pose X^ecef_ned = (E^ecef_ned, r̄^ecef_O) moves it to ECEF.
    let r_ned = Point::<Ned<Airfield>>::new(-5_656.854, -5_656.854, -600.0);
    let p_ecef: Point<Ecef> = airfield.ecef_of_ned(r_ned);
    let aircraft = Geodetic::try_from_ecef(p_ecef)?;
    println!("The aircraft at {aircraft:.6}");
    println!("  {:.3}   relative to the airfield", r_ned.named("r"));
    println!("  {:.3}\n", p_ecef);
    // (3.12) wants the position as a vector from the centre of the turning
    // base, ECEF's origin: r̄^ecef_P − r̄^ecef_{O_ecef}.
    let x_ecef: Column<Ecef> = p_ecef - Point::origin();

    // ẋ^ned: the derivative of the aircraft's NED components, taken in ned.
    let xdot_ned = Velocity::<Ned<Airfield>, Ned<Airfield>>::new(49.497, 49.497, 3.668);
    // The airfield does not turn relative to the Earth: (3.12) with ω = 0
    // makes it the velocity taken in ECEF, with the same numbers.
    let fixed = AngularVelocity::<Ned<Airfield>, Ned<Airfield>, Ecef>::zero();
    let v_ned: Velocity<Ned<Airfield>, Ecef> = xdot_ned.transport(r_ned.to_column(), fixed);
    // E^ecef_ned: the same velocity, expressed in ECEF.
    let v_ecef: Velocity<Ecef, Ecef> = e_ecef_ned * v_ned;
    println!("Velocity relative to the Earth");
    println!("  {v_ned:.3}");
    println!("  {v_ecef:.3}   = E^ecef_ned · ẋ^ned");
    println!("  |v| = {:.3} m/s\n", v_ecef.norm());

    // The Earth rotation angle at 2026-06-21 12:00 UT1, 9668 days after J2000.
    let theta = earth::rotation_angle(earth::DaysSinceJ2000::try_new(9_668.0)?);
    let e_eci_ecef: Transform<Eci, Ecef> = earth::eci_from_ecef(theta);
    println!("The Earth: θ = {theta:.9} rad ({:.4}°)", theta.to_degrees());
    println!("  {:.11}", EARTH_ROTATION);
    println!("  {e_eci_ecef:.6}\n");

    // (3.12): the velocity taken in ECI, expressed in ECEF, then in ECI.
    let v_inertial_in_ecef: Velocity<Ecef, Eci> = v_ecef.transport(x_ecef, EARTH_ROTATION);
    let v_eci: Velocity<Eci, Eci> = e_eci_ecef * v_inertial_in_ecef;
    let x_eci: Column<Eci> = e_eci_ecef * x_ecef;
    println!("Velocity relative to the stars (ECI)");
    println!("  {v_inertial_in_ecef:.3}   = ẋ + ω̄ × x̄ (3.12)");
    println!("  {v_eci:.3}   = E^eci_ecef · (ẋ + ω̄ × x̄)");
    println!("  {:.3}", x_eci);
    println!(
        "  |v| = {:.3} m/s: the Earth's surface carries the aircraft east at {:.3} m/s",
        v_eci.norm(),
        EARTH_ROTATION.cross(x_ecef).norm()
    );

    // Check: differentiate x̄^eci(t) = E^eci_ecef(θ + ωt) · (x̄^ecef + v t)
    // numerically.
    let w = earth::wgs84::ANGULAR_VELOCITY;
    let x_eci_at = |t: f64| earth::eci_from_ecef(theta + w * t) * (x_ecef + v_ecef.to_column() * t);
    let h = 0.5;
    let fd: Velocity<Eci, Eci> = (x_eci_at(h) - x_eci_at(-h)) / TimeStep(2.0 * h);
    let difference = (fd - v_eci).norm();
    println!("\nA central difference of x̄^eci(t) agrees to {difference:.1e} m/s.");
    assert!(
        difference < 1e-5,
        "the transport theorem disagrees by {difference} m/s"
    );
    Ok(())
}
