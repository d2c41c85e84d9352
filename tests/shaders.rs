//! The shader module and its translations, without a GPU: naga parses and
//! validates `spotlight::shader::WGSL`; the committed GLSL, HLSL and MSL
//! translations (`src/shaders/generated/`) are exactly what naga makes of
//! the current WGSL (`tests/common/translate.rs`, which
//! `scripts/shader-translations.sh` runs to write them); and each declares
//! the public names.

#[path = "common/translate.rs"]
mod translate;

use spotlight::shader;

#[test]
fn naga_parses_and_validates_the_wgsl() {
    let module = naga::front::wgsl::parse_str(shader::WGSL)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(shader::WGSL)));
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    )
    .validate(&module)
    .unwrap_or_else(|e| panic!("{}", e.emit_to_string(shader::WGSL)));
    assert!(
        module.entry_points.is_empty(),
        "the module has no entry points"
    );
    assert!(
        module.global_variables.is_empty(),
        "the module has no bindings"
    );
    for name in translate::PUBLIC_NAMES {
        let is_type = module
            .types
            .iter()
            .any(|(_, t)| t.name.as_deref() == Some(name));
        let is_function = module
            .functions
            .iter()
            .any(|(_, f)| f.name.as_deref() == Some(name));
        assert!(is_type || is_function, "the WGSL declares {name}");
    }
}

#[test]
fn committed_translations_are_current() {
    let translations = translate::translations().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(translations.len(), 4);
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut stale = Vec::new();
    for t in &translations {
        let path = format!("{}/{}", translate::DIR, t.file);
        let committed = std::fs::read_to_string(root.join(&path)).unwrap_or_default();
        if committed != t.text {
            let line = committed
                .lines()
                .zip(t.text.lines())
                .position(|(a, b)| a != b)
                .unwrap_or_else(|| committed.lines().count().min(t.text.lines().count()));
            stale.push(format!("{path} (first difference on line {})", line + 1));
        }
    }
    assert!(
        stale.is_empty(),
        "stale shader translations: {}; run {} and commit the result",
        stale.join(", "),
        translate::SCRIPT
    );
}

#[test]
fn exposed_translations_are_the_committed_files() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for (name, text, file) in [
        ("GLSL_450", shader::GLSL_450, "spotlight.450.glsl"),
        ("GLSL_ES_300", shader::GLSL_ES_300, "spotlight.300es.glsl"),
        ("HLSL", shader::HLSL, "spotlight.hlsl"),
        ("MSL", shader::MSL, "spotlight.metal"),
    ] {
        let path = root.join(translate::DIR).join(file);
        let committed = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text, committed, "shader::{name} is {}", path.display());
    }
}

#[test]
fn translations_declare_the_public_names() {
    for (target, text) in [
        ("GLSL_450", shader::GLSL_450),
        ("GLSL_ES_300", shader::GLSL_ES_300),
        ("HLSL", shader::HLSL),
        ("MSL", shader::MSL),
    ] {
        // The code, not the header comment.
        let code: String = text
            .lines()
            .filter(|l| !l.trim_start().starts_with("//"))
            .collect::<Vec<_>>()
            .join("\n");
        for name in translate::PUBLIC_NAMES {
            assert!(
                translate::has_identifier(&code, name),
                "{target} declares {name}"
            );
        }
        for function in ["spot_intensity", "cylinder_intensity", "point_intensity"] {
            assert!(
                code.lines()
                    .any(|l| l.starts_with("float ") && l.contains(&format!(" {function}("))),
                "{target} defines {function} returning float"
            );
        }
        for ty in ["SpotLight", "CylinderLight", "PointLight"] {
            assert!(
                code.lines().any(|l| l == format!("struct {ty} {{")),
                "{target} defines struct {ty}"
            );
        }
        assert!(!code.contains("#version"), "{target}: no #version line");
        assert!(
            !code.contains("spotlight_translation_entry") && !code.contains("void main("),
            "{target}: no entry point"
        );
    }
}
