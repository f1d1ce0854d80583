//! `serde` for the frames' value types (feature `serde`), as
//! `hassenpflug`'s records: the fixed fields are checked against the
//! target type, the numbers as the type's constructor checks them, and a
//! NaN or infinite number is neither saved nor loaded.
//!
//! | type | record |
//! |---|---|
//! | [`Geodetic`] | `{"datum": "WGS 84", "lat_lon_h": [φ, λ, h]}` (radians, radians, metres), checked by [`Geodetic::try_new`] |
//! | [`AzElRange<F>`] | `{"frame": "enu(tower)", "az_el_range": [α, β, ρ]}` (radians, radians, metres), checked by [`AzElRange::try_new`] |
//! | [`DaysSinceJ2000`] | `{"time_scale": "UT1", "days_since_j2000": [d]}`, checked by [`DaysSinceJ2000::try_new`] |
//! | [`JulianDate`] | `{"time_scale": "UT1", "julian_date_parts": [day, fraction]}`, checked by [`JulianDate::try_from_parts`] |
//!
//! A [`LocalLevel`](crate::LocalLevel) is not loaded from a file: binding
//! a site to coordinates is `LocalLevel::assume_at`, the named escape
//! hatch. Save its [`geodetic`](crate::LocalLevel::geodetic) and call
//! `assume_at` with what you load, or declare the site with its
//! coordinates.
//!
//! ```
//! # #[cfg(feature = "serde")] {
//! use hassenpflug_frames::Geodetic;
//! let g = Geodetic::try_from_degrees(52.0, 4.5, 10.0).unwrap();
//! let text = serde_json::to_string(&g).unwrap();
//! assert!(text.starts_with(r#"{"datum":"WGS 84","lat_lon_h":[0.9075712110370514,"#));
//! assert_eq!(serde_json::from_str::<Geodetic>(&text).unwrap(), g);
//! let e = serde_json::from_str::<Geodetic>(r#"{"datum":"WGS 84","lat_lon_h":[2.0,0,0]}"#);
//! assert!(e.unwrap_err().to_string().contains("not a geodetic latitude"));
//! # }
//! ```

use hassenpflug::serde_impls::{load, save, Expected};
use hassenpflug::Frame;
use serde::{de, Deserialize, Deserializer, Serialize, Serializer};

use crate::earth::{DaysSinceJ2000, JulianDate};
use crate::look::AzElRange;
use crate::Geodetic;

fn refused<E: de::Error>(type_name: &'static str, error: impl core::fmt::Display) -> E {
    E::custom(format_args!("{type_name}: {error}"))
}

fn finite<const N: usize>(x: &[f64; N]) -> bool {
    x.iter().all(|v| v.is_finite())
}

impl Serialize for Geodetic {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let data = [self.latitude(), self.longitude(), self.height()];
        let fields = [("datum", Expected::Name("WGS 84"))];
        save(
            serializer,
            "Geodetic",
            &fields,
            "lat_lon_h",
            &data,
            finite(&data),
        )
    }
}

impl<'de> Deserialize<'de> for Geodetic {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let fields = [("datum", Expected::Name("WGS 84"))];
        let [lat, lon, h]: [f64; 3] =
            load(deserializer, "Geodetic", &fields, &["datum", "lat_lon_h"])?;
        Geodetic::try_new(lat, lon, h).map_err(|e| refused("Geodetic", e))
    }
}

impl<F: Frame> Serialize for AzElRange<F> {
    fn serialize<Se: Serializer>(&self, serializer: Se) -> Result<Se::Ok, Se::Error> {
        let data = [self.azimuth(), self.elevation(), self.range()];
        let fields = [("frame", Expected::Name(F::NAME))];
        save(
            serializer,
            "AzElRange",
            &fields,
            "az_el_range",
            &data,
            finite(&data),
        )
    }
}

impl<'de, F: Frame> Deserialize<'de> for AzElRange<F> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let fields = [("frame", Expected::Name(F::NAME))];
        let [az, el, range]: [f64; 3] = load(
            deserializer,
            "AzElRange",
            &fields,
            &["frame", "az_el_range"],
        )?;
        AzElRange::try_new(az, el, range).map_err(|e| refused("AzElRange", e))
    }
}

impl Serialize for DaysSinceJ2000 {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let data = [self.days()];
        let fields = [("time_scale", Expected::Name("UT1"))];
        save(
            serializer,
            "DaysSinceJ2000",
            &fields,
            "days_since_j2000",
            &data,
            finite(&data),
        )
    }
}

impl<'de> Deserialize<'de> for DaysSinceJ2000 {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let fields = [("time_scale", Expected::Name("UT1"))];
        let keys = &["time_scale", "days_since_j2000"];
        let [days]: [f64; 1] = load(deserializer, "DaysSinceJ2000", &fields, keys)?;
        DaysSinceJ2000::try_new(days).map_err(|e| refused("DaysSinceJ2000", e))
    }
}

impl Serialize for JulianDate {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let (day, fraction) = self.parts();
        let data = [day, fraction];
        let fields = [("time_scale", Expected::Name("UT1"))];
        save(
            serializer,
            "JulianDate",
            &fields,
            "julian_date_parts",
            &data,
            finite(&data),
        )
    }
}

impl<'de> Deserialize<'de> for JulianDate {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let fields = [("time_scale", Expected::Name("UT1"))];
        let keys = &["time_scale", "julian_date_parts"];
        let [day, fraction]: [f64; 2] = load(deserializer, "JulianDate", &fields, keys)?;
        JulianDate::try_from_parts(day, fraction).map_err(|e| refused("JulianDate", e))
    }
}
