//! Every deserialiser on libFuzzer's inputs (`tests/common/deserialize.rs`,
//! which `tests/serde.rs` runs on the committed corpus too).
#![no_main]

#[path = "../../tests/common/deserialize.rs"]
mod deserialize;

libfuzzer_sys::fuzz_target!(|data: &[u8]| deserialize::check(data));
