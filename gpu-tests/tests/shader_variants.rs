//! The comparison shaders of `gpu-tests/tests/common/shader_variants.rs`
//! (the naive cosine-space formula, the crate's module on builtin `pow`,
//! the main-path module of `gpu-tests/examples/shader_cost.rs`) parse and
//! validate with naga, and their source rewrites fail loudly when what they
//! replace is missing.

#[path = "common/shader_variants.rs"]
mod shader_variants;

use shader_variants::{
    builtin_pow_variant, main_path_variant, replace_function_body, replace_once, NAIVE_WGSL,
};

/// Parses and validates `source` with every validation flag, naming
/// `what` in the failure.
fn validate(what: &str, source: &str) -> naga::Module {
    let module = naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|e| panic!("{what}: {}", e.emit_to_string(source)));
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .unwrap_or_else(|e| panic!("{what}: {}", e.emit_to_string(source)));
    module
}

/// A compute entry point calling all three of the crate's lights, with
/// their parameters in uniform buffers, for a module that holds them.
const CRATE_LIGHTS_ENTRY: &str = "
    @group(0) @binding(0) var<uniform> spot: SpotLight;
    @group(0) @binding(1) var<uniform> cylinder: CylinderLight;
    @group(0) @binding(2) var<uniform> point_light: PointLight;
    @group(0) @binding(3) var<storage, read> points: array<vec4<f32>>;
    @group(0) @binding(4) var<storage, read_write> out: array<f32>;
    @compute @workgroup_size(64)
    fn main(@builtin(global_invocation_id) id: vec3<u32>) {
        if (id.x >= arrayLength(&out)) { return; }
        let p = points[id.x].xyz;
        out[id.x] = spot_intensity(spot, p) + cylinder_intensity(cylinder, p)
            + point_intensity(point_light, p);
    }";

#[test]
fn naive_shader_validates_alone_and_with_the_crate_module() {
    let entry = "
        @group(0) @binding(0) var<uniform> naive: NaiveSpot;
        @group(0) @binding(1) var<storage, read> points: array<vec4<f32>>;
        @group(0) @binding(2) var<storage, read_write> out: array<f32>;
        @compute @workgroup_size(64)
        fn main(@builtin(global_invocation_id) id: vec3<u32>) {
            if (id.x >= arrayLength(&out)) { return; }
            out[id.x] = naive_spot_intensity(naive, points[id.x].xyz);
        }";
    validate("naive.wgsl", &format!("{NAIVE_WGSL}\n{entry}"));
    // Beside the crate's module: no name clashes.
    validate(
        "naive.wgsl with the crate's module",
        &format!("{}\n{NAIVE_WGSL}\n{entry}", spotlight::shader::WGSL),
    );
}

#[test]
fn naive_spot_struct_is_three_rows_matching_its_bytes() {
    let module = validate("naive.wgsl", NAIVE_WGSL);
    let (_, ty) = module
        .types
        .iter()
        .find(|(_, ty)| ty.name.as_deref() == Some("NaiveSpot"))
        .expect("naive.wgsl declares NaiveSpot");
    let naga::TypeInner::Struct { members, span } = &ty.inner else {
        panic!("NaiveSpot is a struct");
    };
    assert_eq!(*span, 48);
    let offsets: Vec<(&str, u32)> = members
        .iter()
        .map(|m| (m.name.as_deref().unwrap(), m.offset))
        .collect();
    assert_eq!(
        offsets,
        [
            ("location", 0),
            ("cos_radius", 12),
            ("axis", 16),
            ("cos_falloff", 28),
            ("tightness", 32),
            ("fade_distance", 36),
            ("fade_power", 40),
            ("fade_kind", 44),
        ]
    );
    let spot = shader_variants::NaiveSpot::from_povray(
        [0.0, 4.0, 0.0],
        [0.0; 3],
        [30.0, 45.0, 7.3],
        [5.0, 2.0],
    );
    let bytes = spot.to_bytes();
    let word = |i: usize| u32::from_ne_bytes(bytes[4 * i..4 * i + 4].try_into().unwrap());
    assert_eq!(f32::from_bits(word(3)), 30f64.to_radians().cos() as f32);
    assert_eq!(f32::from_bits(word(5)), -1.0); // axis.y
    assert_eq!(f32::from_bits(word(7)), 45f64.to_radians().cos() as f32);
    assert_eq!(f32::from_bits(word(8)), 7.3);
    assert_eq!(word(11), 1); // classic fade
}

#[test]
fn builtin_pow_variant_validates_and_replaces_all_three_functions() {
    let variant = builtin_pow_variant();
    validate(
        "builtin-pow variant",
        &format!("{variant}\n{CRATE_LIGHTS_ENTRY}"),
    );
    assert_ne!(variant, spotlight::shader::WGSL);
    // Each replaced body is the builtin one, and the polynomials they
    // called are no longer called from them.
    for (header, builtin) in [
        ("fn spotlight_pow_one_minus(", "pow(max(1.0 - v"),
        (
            "fn spotlight_pow_one_minus_near(",
            "pow(1.0 - min(v, 0.5), t)",
        ),
        (
            "fn spotlight_fade_power(",
            "exp2(clamp(f.power * (log2(y) + extra)",
        ),
    ] {
        let start = variant.find(header).unwrap();
        let body = &variant[start..start + variant[start..].find("\n}").unwrap()];
        assert!(body.contains(builtin), "{header}: {body}");
        assert!(!body.contains("spotlight_poly_"), "{header}: {body}");
        assert!(!body.contains("spotlight_log2_parts"), "{header}: {body}");
    }
}

#[test]
fn main_path_variants_validate() {
    for (what, source) in [
        (
            "main path of the crate's module",
            main_path_variant(spotlight::shader::WGSL),
        ),
        (
            "main path of the builtin-pow variant",
            main_path_variant(&builtin_pow_variant()),
        ),
    ] {
        // spotlight_offset's one rare-branch condition.
        assert_eq!(source.matches("if (false) {").count(), 1, "{what}");
        validate(what, &format!("{source}\n{CRATE_LIGHTS_ENTRY}"));
    }
}

#[test]
#[should_panic(expected = "expected one function `spotlight_no_such_function`")]
fn replacing_a_missing_function_panics() {
    replace_function_body(
        spotlight::shader::WGSL,
        "fn spotlight_no_such_function(v: f32) -> f32",
        "return v;",
    );
}

#[test]
#[should_panic(expected = "has the function's signature changed?")]
fn replacing_a_function_with_another_signature_panics() {
    replace_function_body(
        spotlight::shader::WGSL,
        "fn spotlight_pow_one_minus(v: f32, t: f32) -> f32",
        "return v;",
    );
}

#[test]
#[should_panic(expected = "found it 0 times")]
fn replacing_missing_text_panics() {
    replace_once(
        spotlight::shader::WGSL,
        "if (no_such_condition) {",
        "if (false) {",
        "test",
    );
}

#[test]
fn function_body_replacement_skips_braces_in_comments() {
    let source = "fn a() -> f32 {\n    // } not the end\n    /* { nor } */\n    return 1.0;\n}\nfn b() -> f32 { return 2.0; }\n";
    let replaced = replace_function_body(source, "fn a() -> f32", "    return 3.0;");
    assert_eq!(
        replaced,
        "fn a() -> f32 {\n    return 3.0;\n}\nfn b() -> f32 { return 2.0; }\n"
    );
}
