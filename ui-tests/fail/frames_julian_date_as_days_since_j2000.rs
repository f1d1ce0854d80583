// The Earth rotation angle takes UT1 days since J2000.0; a Julian date is
// another time scale's origin (2 451 545 days earlier) and must be
// converted first, with `to_days_since_j2000`.
use hassenpflug_frames::earth::JulianDate;

fn main() {
    let jd = JulianDate::try_new(2_460_000.5).unwrap();
    let _theta = hassenpflug_frames::earth::rotation_angle(jd);
}
