//! The fuzz targets' corpora replayed on stable Rust, without libFuzzer:
//! every committed input of `fuzz/corpus-min/<target>/` (the minimised
//! corpus of the last campaign, `cargo fuzz cmin`) and of
//! `fuzz/crashes/<target>/` (every crash or violation ever found, kept)
//! through the same checks the targets run (`tests/fuzz_checks`).
//!
//! One test per target, so that a failure names it; each failure names
//! the file too. Replay one input with
//! `cargo +nightly fuzz run <target> <file>` from `fuzz/`'s parent.

// The references each load `tests/common/rng.rs` and `vector.rs` as
// their own modules, as they do in the other test targets.
#![allow(clippy::duplicate_mod)]

mod common;
#[allow(unused_imports)]
#[path = "common/compat.rs"]
mod compat_ref;
#[allow(unused_imports)]
#[path = "common/emission.rs"]
mod emission_ref;
#[path = "common/fade.rs"]
mod fade;
#[path = "common/sweep.rs"]
mod sweep;
#[macro_use]
#[path = "common/compat_types.rs"]
mod compat_types;
#[path = "fuzz_checks/mod.rs"]
mod fuzz_checks;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

/// The folders holding a target's kept inputs.
const FOLDERS: [&str; 2] = ["fuzz/corpus-min", "fuzz/crashes"];

/// Every kept input of `target`, sorted by path.
fn inputs(target: &str) -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<PathBuf> = FOLDERS
        .iter()
        .map(|folder| root.join(folder).join(target))
        .filter(|dir| dir.is_dir())
        .flat_map(|dir| std::fs::read_dir(dir).expect("a readable folder"))
        .map(|entry| entry.expect("a readable entry").path())
        .filter(|path| path.is_file())
        .collect();
    files.sort();
    files
}

/// Runs `target`'s check on each of its inputs; fails naming every input
/// that panicked.
fn replay(target: &str) {
    let (_, check) = fuzz_checks::TARGETS
        .iter()
        .find(|(name, _)| *name == target)
        .expect("a target of fuzz_checks");
    let files = inputs(target);
    let failed: Vec<String> = files
        .iter()
        .filter_map(|path| {
            let data = std::fs::read(path).expect("a readable input");
            catch_unwind(AssertUnwindSafe(|| check(&data)))
                .is_err()
                .then(|| path.display().to_string())
        })
        .collect();
    println!(
        "SUMMARY fuzz_corpus {target}: {} inputs, {} failed",
        files.len(),
        failed.len()
    );
    assert!(
        failed.is_empty(),
        "{target}: {} inputs failed:\n{}",
        failed.len(),
        failed.join("\n")
    );
}

#[test]
fn every_target_has_a_committed_corpus() {
    for (target, _) in fuzz_checks::TARGETS {
        assert!(!inputs(target).is_empty(), "{target}: no committed inputs");
    }
}

#[test]
fn evaluate_corpus_holds() {
    replay("evaluate");
}

#[test]
fn lights_corpus_holds() {
    replay("lights");
}

#[test]
fn emission_corpus_holds() {
    replay("emission");
}

#[test]
fn scene_corpus_holds() {
    replay("scene");
}

#[test]
fn compat_corpus_holds() {
    replay("compat");
}

#[test]
fn area_corpus_holds() {
    replay("area");
}
