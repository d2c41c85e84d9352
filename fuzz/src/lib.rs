//! What the fuzz targets share: the references of `tests/common` and the
//! targets' bodies, `tests/fuzz_checks` (also replayed on stable Rust by
//! `tests/fuzz_corpus.rs`). Each target in `fuzz_targets/` is one call of
//! a `checks::…::check`.

// The references each load `tests/common/rng.rs` and `vector.rs` as
// their own modules, as they do in the test targets.
#![allow(clippy::duplicate_mod)]

#[path = "../../tests/common/mod.rs"]
pub mod common;

#[path = "../../tests/common/sweep.rs"]
pub mod sweep;

#[path = "../../tests/common/fade.rs"]
pub mod fade;

#[path = "../../tests/common/emission.rs"]
pub mod emission_ref;

#[path = "../../tests/common/compat.rs"]
pub mod compat_ref;

#[macro_use]
#[path = "../../tests/common/compat_types.rs"]
mod compat_types;

#[path = "../../tests/fuzz_checks/mod.rs"]
pub mod checks;
