//! Every deserialiser on libFuzzer's inputs (`support/src/deserialize.rs`,
//! which `frames/tests/serde.rs` runs on the committed corpus too).
#![no_main]

use hassenpflug_test_support::deserialize;

libfuzzer_sys::fuzz_target!(|data: &[u8]| deserialize::check(data));
