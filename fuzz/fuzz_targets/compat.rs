//! The `compat` target: see `tests/fuzz_checks/compat.rs` for what it decodes
//! and asserts.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| spotlight_fuzz::checks::compat::check(data));
