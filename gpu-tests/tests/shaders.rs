//! The shader module and its translations, without a GPU: naga parses and
//! validates `spotlight::shader::WGSL` (alone, with its structs in uniform
//! and storage buffers, and with the `LightSet` walk); lays its structs out
//! as the table of `src/shader/layout.rs`, which the main crate's unit
//! tests hold the `#[repr(C)]` structs to; the committed GLSL, HLSL and MSL
//! translations (`src/shaders/generated/`) are exactly what naga makes of
//! the current WGSL (`gpu-tests/tests/common/translate.rs`, which
//! `scripts/shader-translations.sh` runs to write them); and each declares
//! the public names.

#[path = "../../src/shader/layout.rs"]
mod layout;
#[path = "common/shader_variants.rs"]
mod shader_variants; // for its `parse`, naga's parse and full validation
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

/// The WGSL structs' member names, offsets and sizes, as naga lays them
/// out, are the layout table's (and so the `#[repr(C)]` structs', which
/// the main crate's `rust_structs_match_the_layout_table` holds to the
/// same table); and the module validates with every struct in a uniform
/// buffer (WGSL's uniform layout rules are the stricter ones: 16-byte
/// alignment of nested structs) and in a storage buffer.
#[test]
fn wgsl_structs_match_the_layout_table() {
    let module = naga::front::wgsl::parse_str(shader::WGSL).expect("the WGSL parses");
    let mut layouter = naga::proc::Layouter::default();
    layouter.update(module.to_ctx()).unwrap();
    let mut seen = 0;
    for (handle, ty) in module.types.iter() {
        let (Some(name), naga::TypeInner::Struct { members, span }) = (&ty.name, &ty.inner) else {
            continue;
        };
        let Some(expected) = layout::GPU_STRUCTS.iter().find(|s| s.name == name) else {
            continue;
        };
        seen += 1;
        assert_eq!(*span as usize, expected.size, "{name}: size");
        assert_eq!(
            layouter[handle].size as usize, expected.size,
            "{name}: size"
        );
        let wgsl: Vec<(&str, usize)> = members
            .iter()
            .map(|m| (m.name.as_deref().unwrap(), m.offset as usize))
            .collect();
        assert_eq!(wgsl, expected.members, "{name}: members and offsets");
    }
    assert_eq!(seen, layout::GPU_STRUCTS.len(), "every struct was compared");

    // The same structs in uniform and storage buffers validate.
    let uses = "
        @group(0) @binding(0) var<uniform> u_spot: SpotLight;
        @group(0) @binding(1) var<uniform> u_cylinder: CylinderLight;
        @group(0) @binding(2) var<uniform> u_point: PointLight;
        @group(0) @binding(3) var<storage, read> s_spots: array<SpotLight>;
        @group(0) @binding(4) var<storage, read_write> out: array<f32>;
        @compute @workgroup_size(1)
        fn main() {
            let p = vec3<f32>(1.0, 2.0, 3.0);
            out[0] = spot_intensity(u_spot, p) + cylinder_intensity(u_cylinder, p)
                + point_intensity(u_point, p) + spot_intensity(s_spots[1], p);
        }";
    let source = format!("{}\n{uses}", shader::WGSL);
    shader_variants::parse(&source);
}

#[test]
fn the_light_set_walk_validates() {
    let source = format!(
        "{}\n{}\n{}",
        shader::WGSL,
        shader::LIGHT_SET_WGSL,
        "@group(0) @binding(0) var<storage, read> spotlight_set: array<SpotlightSetEntry>;
        @group(0) @binding(1) var<storage, read_write> out: array<vec4<f32>>;
        @compute @workgroup_size(1)
        fn main() { out[0] = vec4<f32>(light_set_shade(vec3<f32>(1.0), vec3<f32>(0.0, 1.0, 0.0)), 0.0); }"
    );
    shader_variants::parse(&source);
}

#[test]
fn committed_translations_are_current() {
    let translations = translate::translations().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(translations.len(), 4);
    let root = std::path::Path::new(translate::ROOT);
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
    let root = std::path::Path::new(translate::ROOT);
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
