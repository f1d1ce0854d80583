//! The contracts of the `wahba` family (`tests/common/contracts.rs`, which
//! the stable tests run too) on libFuzzer's inputs.
#![no_main]

#[path = "../../tests/common/contracts.rs"]
mod contracts;

libfuzzer_sys::fuzz_target!(|data: &[u8]| contracts::wahba(data));
