//! The contracts of the `twist` family (`support/src/contracts.rs`, which
//! the stable tests run too) on libFuzzer's inputs.
#![no_main]

use hassenpflug_test_support::contracts;

libfuzzer_sys::fuzz_target!(|data: &[u8]| contracts::twist(data));
