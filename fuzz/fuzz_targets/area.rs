//! The `area` target: see `tests/fuzz_checks/area.rs` for what it decodes
//! and asserts.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| spotlight_fuzz::checks::area::check(data));
