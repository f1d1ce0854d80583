//! The conversions to and from mint, nalgebra and glam on libFuzzer's
//! inputs (`tests/common/interop_check.rs`, which `tests/interop.rs` runs
//! on random bytes too).
#![no_main]

#[path = "../../tests/common/interop_check.rs"]
mod interop_check;

libfuzzer_sys::fuzz_target!(|data: &[u8]| interop_check::check(data));
