//! ECEF ↔ NED and ECEF ↔ ENU at a geodetic latitude and longitude: the
//! local axes point to the right ECEF directions.

use hassenpflug::{Column, Transform};
use hassenpflug_frames::earth::wgs84::{SEMI_MAJOR_AXIS as A, SEMI_MINOR_AXIS as B};
use hassenpflug_frames::{Ecef, Enu, Geodetic, LocalLevel, Ned};

hassenpflug_frames::site! {
    /// The site the local level is taken at.
    pub Here = "here";
    /// One site.
    pub Airfield = "airfield";
    /// Another.
    pub Tower = "tower";
}

fn at(lat_deg: f64, lon_deg: f64) -> LocalLevel<Here> {
    LocalLevel::assume_at(Geodetic::try_from_degrees(lat_deg, lon_deg, 0.0).unwrap())
}

fn close(a: Column<Ecef>, b: Column<Ecef>, tol: f64) -> bool {
    (a - b).norm() <= tol
}

#[test]
fn at_the_origin_of_latitude_and_longitude() {
    let e: Transform<Ecef, Ned<Here>> = at(0.0, 0.0).ecef_from_ned();
    // Exactly: north = +z, east = +y, down = −x.
    assert_eq!(e * Column::<Ned<Here>>::e1(), Column::new(0.0, 0.0, 1.0));
    assert_eq!(e * Column::<Ned<Here>>::e2(), Column::new(0.0, 1.0, 0.0));
    assert_eq!(e * Column::<Ned<Here>>::e3(), Column::new(-1.0, 0.0, 0.0));
    let e: Transform<Ecef, Enu<Here>> = at(0.0, 0.0).ecef_from_enu();
    assert_eq!(e * Column::<Enu<Here>>::e1(), Column::new(0.0, 1.0, 0.0));
    assert_eq!(e * Column::<Enu<Here>>::e2(), Column::new(0.0, 0.0, 1.0));
    assert_eq!(e * Column::<Enu<Here>>::e3(), Column::new(1.0, 0.0, 0.0));
}

#[test]
fn at_other_places() {
    let tol = 2e-16;
    // 90° east on the equator: east is −x, down is −y.
    let e: Transform<Ecef, Ned<Here>> = at(0.0, 90.0).ecef_from_ned();
    assert!(close(
        e * Column::<Ned<Here>>::e2(),
        Column::new(-1.0, 0.0, 0.0),
        tol
    ));
    assert!(close(
        e * Column::<Ned<Here>>::e3(),
        Column::new(0.0, -1.0, 0.0),
        tol
    ));
    // The north pole, on the reference meridian: down is −z, north is −x
    // (towards the meridian's far side), east is +y.
    let e: Transform<Ecef, Ned<Here>> = at(90.0, 0.0).ecef_from_ned();
    assert!(close(
        e * Column::<Ned<Here>>::e3(),
        Column::new(0.0, 0.0, -1.0),
        tol
    ));
    assert!(close(
        e * Column::<Ned<Here>>::e1(),
        Column::new(-1.0, 0.0, 0.0),
        tol
    ));
    assert!(close(
        e * Column::<Ned<Here>>::e2(),
        Column::new(0.0, 1.0, 0.0),
        tol
    ));
    // The south pole: down is +z.
    let e: Transform<Ecef, Ned<Here>> = at(-90.0, 0.0).ecef_from_ned();
    assert!(close(
        e * Column::<Ned<Here>>::e3(),
        Column::new(0.0, 0.0, 1.0),
        tol
    ));
    // The antimeridian: east is −y.
    let e: Transform<Ecef, Ned<Here>> = at(0.0, 180.0).ecef_from_ned();
    assert!(close(
        e * Column::<Ned<Here>>::e2(),
        Column::new(0.0, -1.0, 0.0),
        tol
    ));
}

#[test]
fn down_is_the_ellipsoid_normal_and_north_is_along_the_meridian() {
    for lat in [-89.0, -60.0, -23.5, 0.0, 1e-6, 45.0, 80.0, 89.9] {
        for lon in [-179.0, -90.0, 0.0, 33.3, 120.0, 180.0] {
            let g = at(lat, lon);
            let e: Transform<Ecef, Ned<Here>> = g.ecef_from_ned();
            let [x, y, z] = g.origin().to_array();
            // The outward normal of x²/a² + y²/a² + z²/b² = 1 is its gradient.
            let normal = Column::<Ecef>::new(x / (A * A), y / (A * A), z / (B * B));
            let up = normal / normal.norm();
            assert!(
                close(e * Column::<Ned<Here>>::e3(), -up, 1e-15),
                "{lat}, {lon}"
            );
            // North: the direction the surface point moves as φ grows.
            let dphi = 1e-4;
            let ahead = Geodetic::try_from_degrees(lat + dphi, lon, 0.0)
                .unwrap()
                .to_ecef();
            let behind = Geodetic::try_from_degrees(lat - dphi, lon, 0.0)
                .unwrap()
                .to_ecef();
            let along = ahead - behind;
            let north = along / along.norm();
            assert!(
                close(e * Column::<Ned<Here>>::e1(), north, 1e-9),
                "{lat}, {lon}"
            );
            // East: the direction the point moves as λ grows.
            let ahead = Geodetic::try_from_degrees(lat, lon + dphi, 0.0)
                .unwrap()
                .to_ecef();
            let behind = Geodetic::try_from_degrees(lat, lon - dphi, 0.0)
                .unwrap()
                .to_ecef();
            let along = ahead - behind;
            let east = along / along.norm();
            assert!(
                close(e * Column::<Ned<Here>>::e2(), east, 1e-9),
                "{lat}, {lon}"
            );
        }
    }
}

#[test]
fn enu_and_ned_agree_through_the_exact_constant() {
    for (lat, lon) in [
        (0.0, 0.0),
        (52.0, 4.5),
        (-33.9, 151.2),
        (90.0, 0.0),
        (-12.0, -180.0),
    ] {
        let g = at(lat, lon);
        let ned: Transform<Ecef, Ned<Here>> = g.ecef_from_ned();
        let enu: Transform<Ecef, Enu<Here>> = g.ecef_from_enu();
        // Multiplying by a signed permutation only moves and negates: exact.
        assert_eq!(ned * <Ned<Here>>::FROM_ENU, enu);
        assert_eq!(enu * <Enu<Here>>::FROM_NED, ned);
        assert_eq!(g.ned_from_ecef(), ned.transpose());
        let enu_from_ecef: Transform<Enu<Here>, Ecef> = g.enu_from_ecef();
        assert_eq!(enu_from_ecef, enu.transpose());
    }
}

#[test]
fn every_local_level_transformation_is_a_rotation() {
    for lat in (-90..=90).step_by(5) {
        for lon in (-180..=180).step_by(15) {
            let g = at(f64::from(lat), f64::from(lon));
            let e: Transform<Ecef, Ned<Here>> = g.ecef_from_ned();
            assert!(
                e.orthonormality_error() <= 4.0 * f64::EPSILON,
                "{lat}, {lon}"
            );
            assert!(
                (e.determinant() - 1.0).abs() <= 4.0 * f64::EPSILON,
                "{lat}, {lon}"
            );
            assert!(Transform::<Ecef, Ned<Here>>::try_from_rows(e.to_rows()).is_ok());
        }
    }
}

#[test]
fn two_sites_relate_through_ecef() {
    // From the tower's NED to the airfield's NED, 0.01° to the north.
    let airfield =
        LocalLevel::<Airfield>::assume_at(Geodetic::try_from_degrees(52.0, 4.5, 0.0).unwrap());
    let tower =
        LocalLevel::<Tower>::assume_at(Geodetic::try_from_degrees(52.01, 4.5, 0.0).unwrap());
    let e: Transform<Ned<Airfield>, Ned<Tower>> = airfield.ned_from_ecef() * tower.ecef_from_ned();
    // The tower's down is tilted slightly towards the airfield's north...
    let down = e * Column::<Ned<Tower>>::e3();
    let tilt = 0.01_f64.to_radians();
    assert!((down.to_array()[0] - -tilt.sin()).abs() < 1e-15, "{down}");
    // ...and its east is the airfield's east.
    let east = e * Column::<Ned<Tower>>::e2();
    assert!(
        (east - Column::<Ned<Airfield>>::e2()).norm() < 1e-15,
        "{east}"
    );
}

#[test]
fn a_position_in_the_local_level() {
    // 1 km above the airfield is 1 km up in its ENU, 1 km "down" negative.
    let airfield =
        LocalLevel::<Airfield>::assume_at(Geodetic::try_from_degrees(52.0, 4.5, 0.0).unwrap());
    let above = Geodetic::try_from_degrees(52.0, 4.5, 1_000.0).unwrap();
    let offset = above.to_ecef() - airfield.origin();
    let d: Column<Ned<Airfield>> = airfield.ned_from_ecef() * offset;
    assert!((d - Column::new(0.0, 0.0, -1_000.0)).norm() < 1e-9, "{d}");
}
