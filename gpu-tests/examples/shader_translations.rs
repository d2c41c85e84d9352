//! Writes naga's GLSL 4.50, GLSL ES 3.00, HLSL and MSL translations of
//! `spotlight::shader::WGSL` into the main crate's `src/shaders/generated/`
//! (what `spotlight::shader::GLSL_450`, `GLSL_ES_300`, `HLSL` and `MSL`
//! include). Run by `scripts/shader-translations.sh`, which also validates
//! them; `gpu-tests/tests/shaders.rs` fails while the committed files are
//! stale.
//!
//! ```text
//! cargo run -p spotlight-gpu-tests --example shader_translations
//! ```
//!
//! The translation itself is in `gpu-tests/tests/common/translate.rs`,
//! which the test shares.

#[path = "../tests/common/translate.rs"]
mod translate;

use std::process::ExitCode;

fn main() -> ExitCode {
    let translations = match translate::translations() {
        Ok(t) => t,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let dir = std::path::Path::new(translate::ROOT).join(translate::DIR);
    if let Err(e) = std::fs::create_dir_all(&dir) {
        eprintln!("error: {}: {e}", dir.display());
        return ExitCode::FAILURE;
    }
    for t in translations {
        let path = dir.join(t.file);
        let unchanged = std::fs::read_to_string(&path).is_ok_and(|old| old == t.text);
        if unchanged {
            println!("{}/{}: unchanged", translate::DIR, t.file);
            continue;
        }
        if let Err(e) = std::fs::write(&path, &t.text) {
            eprintln!("error: {}: {e}", path.display());
            return ExitCode::FAILURE;
        }
        println!("{}/{}: written", translate::DIR, t.file);
    }
    ExitCode::SUCCESS
}
