//! The frames' records (feature `serde`): round trips bit for bit through
//! JSON and postcard, and refusal of another site, of numbers the checked
//! constructors refuse, and of NaN.
//!
//! Run with `cargo test -p hassenpflug-frames --features serde --test serde`.
#![cfg(feature = "serde")]

use core::fmt::Debug;

use hassenpflug::Point;
use hassenpflug_frames::earth::{DaysSinceJ2000, JulianDate};
use hassenpflug_frames::{AzElRange, Ecef, Enu, Geodetic, LocalLevel, Ned};
use serde::de::DeserializeOwned;
use serde::Serialize;

hassenpflug_frames::site! {
    pub Tower = "tower" at (52.0, 4.5, 10.0);
    pub Radar = "radar";
}

fn round_trip<V: Serialize + DeserializeOwned + Debug + PartialEq>(v: V) {
    let text = serde_json::to_string(&v).unwrap();
    let back: V = serde_json::from_str(&text).unwrap();
    assert_eq!(format!("{back:?}"), format!("{v:?}"), "{text}");
    let back: V = postcard::from_bytes(&postcard::to_stdvec(&v).unwrap()).unwrap();
    assert_eq!(format!("{back:?}"), format!("{v:?}"));
}

#[test]
fn round_trips() {
    let tower = LocalLevel::<Tower>::fixed();
    for i in 0..500 {
        let t = f64::from(i);
        let g = Geodetic::try_new(
            (0.0031 * t).sin() * 1.5,
            0.1 * t - 25.0,
            1e3 * (0.7 * t).cos(),
        )
        .unwrap();
        round_trip(g);
        let p: Point<Ecef> = g.to_ecef();
        round_trip(tower.try_look_at(p).unwrap());
        round_trip(DaysSinceJ2000::try_new(0.37 * t - 91.3).unwrap());
        round_trip(JulianDate::try_from_parts(2_460_000.5, 0.001 * t).unwrap());
    }
    round_trip(Geodetic::try_new(core::f64::consts::FRAC_PI_2, -0.0, 5e-324).unwrap());
    // A run-time site's position, saved and bound again by the escape
    // hatch (a fixed site is never rebound: it has `fixed()`).
    let radar = LocalLevel::<Radar>::assume_at(tower.geodetic());
    let text = serde_json::to_string(&radar.geodetic()).unwrap();
    let again = LocalLevel::<Radar>::assume_at(serde_json::from_str(&text).unwrap());
    assert_eq!(
        again.ecef_from_ned().to_rows(),
        tower.ecef_from_ned().to_rows()
    );
    let _: Point<Ned<Radar>> = again.ned_of(tower.origin());
}

fn refused<V: DeserializeOwned + Debug>(json: &str) -> String {
    serde_json::from_str::<V>(json).unwrap_err().to_string()
}

#[test]
fn refusals() {
    let look = AzElRange::<Enu<Tower>>::try_from_degrees(45.0, 10.0, 1200.0).unwrap();
    let text = serde_json::to_string(&look).unwrap();
    assert!(
        text.starts_with(r#"{"frame":"enu(tower)","az_el_range":["#),
        "{text}"
    );
    let e = refused::<AzElRange<Enu<Radar>>>(&text);
    assert!(
        e.contains(r#"the record's "frame" is "enu(tower)", this type's is "enu(radar)""#),
        "{e}"
    );
    let e = refused::<AzElRange<Enu<Tower>>>(r#"{"frame":"enu(tower)","az_el_range":[0,2,1]}"#);
    assert!(e.contains("not an elevation: 2 rad"), "{e}");
    let e = refused::<AzElRange<Enu<Tower>>>(r#"{"frame":"enu(tower)","az_el_range":[0,0,-1]}"#);
    assert!(e.contains("not a range"), "{e}");
    let e = refused::<Geodetic>(r#"{"datum":"WGS 84","lat_lon_h":[2.0,0,0]}"#);
    assert!(
        e.contains("Geodetic: not a geodetic latitude: 2 rad"),
        "{e}"
    );
    let e = refused::<Geodetic>(r#"{"datum":"ED 50","lat_lon_h":[0.9,0,0]}"#);
    assert!(
        e.contains(r#""datum" is "ED 50", this type's is "WGS 84""#),
        "{e}"
    );
    // A Julian date saved as days since J2000.0 is refused by its size.
    let e = refused::<DaysSinceJ2000>(r#"{"time_scale":"UT1","days_since_j2000":[2460000.5]}"#);
    assert!(e.contains("JulianDate"), "{e}");
    let e = refused::<JulianDate>(r#"{"time_scale":"UTC","julian_date_parts":[2460000.5,0]}"#);
    assert!(
        e.contains(r#""time_scale" is "UTC", this type's is "UT1""#),
        "{e}"
    );
    // NaN: JSON has none, and a binary record that holds one is refused.
    assert!(refused::<Geodetic>(r#"{"datum":"WGS 84","lat_lon_h":[null,0,0]}"#).contains("null"));
    let mut bytes = postcard::to_stdvec(&Geodetic::try_new(0.5, 0.25, 0.0).unwrap()).unwrap();
    let at = bytes
        .windows(8)
        .position(|w| w == 0.25f64.to_le_bytes())
        .unwrap();
    bytes[at..at + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    assert!(postcard::from_bytes::<Geodetic>(&bytes).is_err());
}

use hassenpflug_test_support::deserialize;

/// Every deserialiser of both crates on the committed fuzz corpus
/// (`tests/data/corpus/deserialize/`) and on random bytes, with
/// `hassenpflug_test_support::deserialize`'s checks, which the fuzz target
/// `deserialize` runs too.
#[test]
fn every_deserialiser_on_the_corpus_and_random_bytes() {
    let root =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/corpus/deserialize");
    let mut replayed = 0;
    for entry in std::fs::read_dir(&root).unwrap() {
        let bytes = std::fs::read(entry.unwrap().path()).unwrap();
        deserialize::check(&bytes);
        replayed += 1;
    }
    assert!(replayed > 10, "{replayed} corpus inputs");
    let mut state = 0x0dd_b17e5u64;
    for len in 0..4000usize {
        let bytes: Vec<u8> = (0..len % 200)
            .map(|_| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (state >> 56) as u8
            })
            .collect();
        deserialize::check(&bytes);
    }
}
