//! The conversions to and from mint, nalgebra and glam on libFuzzer's
//! inputs (`support/src/interop_check.rs`, which `tests/interop.rs` runs
//! on random bytes too).
#![no_main]

use hassenpflug_test_support::interop_check;

libfuzzer_sys::fuzz_target!(|data: &[u8]| interop_check::check(data));
