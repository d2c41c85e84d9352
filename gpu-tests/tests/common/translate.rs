//! The translations of `spotlight::shader::WGSL` into GLSL 4.50, GLSL ES
//! 3.00, HLSL and MSL, by naga: the one source of both
//! `gpu-tests/examples/shader_translations.rs` (which writes them into the
//! main crate's `src/shaders/generated/`) and `gpu-tests/tests/shaders.rs`
//! (which checks that the committed files are what this produces).
//! Included by path:
//!
//! ```text
//! #[path = "common/translate.rs"]
//! mod translate;
//! ```
//!
//! naga's HLSL and MSL backends write every function of a module with no
//! entry point. Its GLSL backend writes one entry point's shader and needs
//! that entry point, which the module does not have: the GLSL translations
//! are of the module with [`GLSL_ENTRY`] appended, and the `#version` line
//! and the entry point's `main` are then cut from the output.

use std::fmt::Write as _;

/// The main crate's root (this workspace's, one up from `gpu-tests/`):
/// what [`DIR`], [`SCRIPT`] and the workspace's Cargo.lock are relative to.
pub const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

/// Where the translations are committed, from [`ROOT`].
pub const DIR: &str = "src/shaders/generated";

/// The command that regenerates them.
pub const SCRIPT: &str = "scripts/shader-translations.sh";

/// The names a renderer uses: each translation declares them unchanged.
pub const PUBLIC_NAMES: [&str; 6] = [
    "SpotLight",
    "CylinderLight",
    "PointLight",
    "spot_intensity",
    "cylinder_intensity",
    "point_intensity",
];

/// The name of the entry point appended for the GLSL backend.
const ENTRY_NAME: &str = "spotlight_translation_entry";

/// The entry point appended for the GLSL backend: a fragment shader (GLSL
/// ES 3.00 has no compute shaders) with no inputs, outputs or bindings, so
/// that naga writes nothing of it outside its own `main`. It calls the
/// three functions, so that everything is reachable from it.
pub const GLSL_ENTRY: &str = "
@fragment
fn spotlight_translation_entry() {
    _ = spot_intensity(SpotLight(), vec3<f32>());
    _ = cylinder_intensity(CylinderLight(), vec3<f32>());
    _ = point_intensity(PointLight(), vec3<f32>());
}
";

/// One translated file.
pub struct Translation {
    /// The file's name, in [`DIR`].
    pub file: &'static str,
    /// Its text: a header comment, then naga's output.
    pub text: String,
}

/// The four translations of `spotlight::shader::WGSL`, or the first error
/// (naga's, in full), as text.
pub fn translations() -> Result<Vec<Translation>, String> {
    let wgsl = spotlight::shader::WGSL;
    let naga_version = naga_version()?;
    let (module, info) = parse_and_validate(wgsl)?;
    let with_entry = format!("{wgsl}{GLSL_ENTRY}");
    let (glsl_module, glsl_info) = parse_and_validate(&with_entry)?;

    let targets = [
        Target::Glsl450,
        Target::GlslEs300,
        Target::Hlsl,
        Target::Msl,
    ];
    let mut out = Vec::new();
    for target in targets {
        let body = match target {
            Target::Glsl450 | Target::GlslEs300 => {
                glsl(&glsl_module, &glsl_info, target.glsl_version())?
            }
            Target::Hlsl => hlsl(&module, &info)?,
            Target::Msl => msl(&module, &info)?,
        };
        let body = body.trim_end().to_owned() + "\n";
        let names = names(&module, &body, target)?;
        let text = format!("{}\n{body}", header(target, &naga_version, &names));
        out.push(Translation {
            file: target.file(),
            text,
        });
    }
    Ok(out)
}

#[derive(Clone, Copy)]
enum Target {
    Glsl450,
    GlslEs300,
    Hlsl,
    Msl,
}

impl Target {
    fn file(self) -> &'static str {
        match self {
            Target::Glsl450 => "spotlight.450.glsl",
            Target::GlslEs300 => "spotlight.300es.glsl",
            Target::Hlsl => "spotlight.hlsl",
            Target::Msl => "spotlight.metal",
        }
    }

    fn glsl_version(self) -> naga::back::glsl::Version {
        match self {
            Target::GlslEs300 => naga::back::glsl::Version::Embedded {
                version: 300,
                is_webgl: false,
            },
            _ => naga::back::glsl::Version::Desktop(450),
        }
    }
}

fn parse_and_validate(source: &str) -> Result<(naga::Module, naga::valid::ModuleInfo), String> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| {
        format!(
            "naga does not parse the WGSL:\n{}",
            e.emit_to_string(source)
        )
    })?;
    let info = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    )
    .validate(&module)
    .map_err(|e| {
        format!(
            "naga does not validate the WGSL:\n{}",
            e.emit_to_string(source)
        )
    })?;
    Ok((module, info))
}

/// The GLSL of the module, without its `#version` line and without the
/// appended entry point, which naga writes last, as `void main()`.
fn glsl(
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    version: naga::back::glsl::Version,
) -> Result<String, String> {
    use naga::back::glsl;
    let options = glsl::Options {
        version,
        writer_flags: glsl::WriterFlags::empty(),
        ..glsl::Options::default()
    };
    let pipeline = glsl::PipelineOptions {
        shader_stage: naga::ShaderStage::Fragment,
        entry_point: ENTRY_NAME.to_owned(),
        multiview: None,
    };
    let mut text = String::new();
    glsl::Writer::new(
        &mut text,
        module,
        info,
        &options,
        &pipeline,
        naga::proc::BoundsCheckPolicies::default(),
    )
    .and_then(|mut w| w.write())
    .map_err(|e| format!("naga's GLSL backend ({version}) fails: {e}"))?;

    let unexpected = |what: &str| {
        format!("naga's GLSL ({version}) output is not as the generator expects: {what}")
    };
    let (first, rest) = text.split_once('\n').unwrap_or((&text, ""));
    if !first.starts_with("#version ") {
        return Err(unexpected("it does not start with a #version line"));
    }
    let main = "\nvoid main() {\n";
    let at = match rest.match_indices(main).map(|(i, _)| i).collect::<Vec<_>>()[..] {
        [at] => at,
        _ => return Err(unexpected("not exactly one `void main() {` line")),
    };
    let (module_text, entry) = rest.split_at(at + 1);
    if !entry.trim_end().ends_with("\n}") || entry.trim_end().matches("\n}").count() != 1 {
        return Err(unexpected("more than the entry point after `void main()`"));
    }
    Ok(module_text.trim_start_matches('\n').to_owned())
}

fn hlsl(module: &naga::Module, info: &naga::valid::ModuleInfo) -> Result<String, String> {
    use naga::back::hlsl;
    let options = hlsl::Options {
        shader_model: hlsl::ShaderModel::V5_0,
        ..hlsl::Options::default()
    };
    // No entry point: every function.
    let pipeline = hlsl::PipelineOptions { entry_point: None };
    let mut text = String::new();
    hlsl::Writer::new(&mut text, &options, &pipeline)
        .write(module, info, None)
        .map_err(|e| format!("naga's HLSL backend fails: {e}"))?;
    Ok(text)
}

fn msl(module: &naga::Module, info: &naga::valid::ModuleInfo) -> Result<String, String> {
    use naga::back::msl;
    let options = msl::Options {
        lang_version: (1, 0),
        ..msl::Options::default()
    };
    let pipeline = msl::PipelineOptions::default();
    let (text, _) = msl::write_string(module, info, &options, &pipeline)
        .map_err(|e| format!("naga's MSL backend fails: {e}"))?;
    Ok(text)
}

/// The version of naga in the workspace's Cargo.lock (the one these tests
/// and the example link).
fn naga_version() -> Result<String, String> {
    let path = format!("{ROOT}/Cargo.lock");
    let lock = std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?;
    let versions: Vec<&str> = lock
        .split("[[package]]")
        .filter_map(|package| {
            let mut lines = package.lines().map(str::trim);
            lines.find(|l| *l == "name = \"naga\"")?;
            let version = lines.find(|l| l.starts_with("version = "))?;
            Some(version.trim_start_matches("version = ").trim_matches('"'))
        })
        .collect();
    match versions[..] {
        [version] => Ok(version.to_owned()),
        _ => Err(format!("{path}: not exactly one naga: {versions:?}")),
    }
}

/// Whether `text` holds `name` as a whole identifier.
pub fn has_identifier(text: &str, name: &str) -> bool {
    let is_ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    text.match_indices(name).any(|(at, _)| {
        let before = text[..at].chars().next_back();
        let after = text[at + name.len()..].chars().next();
        !before.is_some_and(is_ident) && !after.is_some_and(is_ident)
    })
}

/// What became of the module's names in a translation.
struct Names {
    /// (WGSL name, the translation's name), where naga changed it.
    renamed: Vec<(String, String)>,
    /// Names of the module's that the translation does not hold.
    missing: Vec<String>,
}

/// Which of the module's structs, struct members, constants and functions
/// a translation holds under another name (naga's namer appends `_` to
/// names that end in a digit or that the language reserves); an error if a
/// public name is not there unchanged.
fn names(module: &naga::Module, text: &str, target: Target) -> Result<Names, String> {
    let mut all: Vec<&str> = Vec::new();
    for (_, ty) in module.types.iter() {
        if let (Some(name), naga::TypeInner::Struct { members, .. }) = (&ty.name, &ty.inner) {
            all.push(name);
            all.extend(members.iter().filter_map(|m| m.name.as_deref()));
        }
    }
    all.extend(
        module
            .constants
            .iter()
            .filter_map(|(_, c)| c.name.as_deref()),
    );
    all.extend(
        module
            .functions
            .iter()
            .filter_map(|(_, f)| f.name.as_deref()),
    );
    let mut seen = std::collections::BTreeSet::new();
    all.retain(|name| seen.insert(*name));

    let mut names = Names {
        renamed: Vec::new(),
        missing: Vec::new(),
    };
    for name in all {
        if has_identifier(text, name) {
            continue;
        }
        let suffixed = format!("{name}_");
        if has_identifier(text, &suffixed) {
            names.renamed.push((name.to_owned(), suffixed));
        } else {
            names.missing.push(name.to_owned());
        }
    }
    for public in PUBLIC_NAMES {
        if !has_identifier(text, public) {
            return Err(format!(
                "{}: naga did not write `{public}` under that name",
                target.file()
            ));
        }
    }
    Ok(names)
}

/// Wraps prose at 76 columns into `// ` comment lines.
fn comment(out: &mut String, paragraph: &str) {
    let mut line = String::from("//");
    for word in paragraph.split_whitespace() {
        if line.len() + 1 + word.len() > 79 && line.len() > 2 {
            out.push_str(&line);
            out.push('\n');
            line = String::from("//");
        }
        line.push(' ');
        line.push_str(word);
    }
    out.push_str(&line);
    out.push('\n');
}

fn header(target: Target, naga_version: &str, names: &Names) -> String {
    let (language, usage, how) = match target {
        Target::Glsl450 => (
            "GLSL 4.50 (core)",
            "Use: insert this text right after your shader's `#version 450` \
             line (by concatenation or an #include-style preprocessor), in any \
             stage. It declares no inputs, outputs or bindings. The structs have \
             the same std140 and std430 layout as the crate's GpuSpotLight, \
             GpuCylinderLight and GpuPointLight, e.g. `layout(std140, binding = 0) \
             uniform Lights { SpotLight spot; };` filled with \
             `light.gpu_params().to_bytes()`, then `spot_intensity(spot, p)`.",
            "How: naga's GLSL backend translates one entry point and the module \
             has none, so the generator appends a fragment entry point without \
             inputs, outputs or bindings that calls the three functions, \
             translates, and cuts naga's `#version` line and that entry point's \
             `main` from the output.",
        ),
        Target::GlslEs300 => (
            "GLSL ES 3.00",
            "Use: insert this text right after your shader's `#version 300 es` \
             line (by concatenation or an #include-style preprocessor), in any \
             stage. It declares no inputs, outputs or bindings. It sets `precision \
             highp float;` and `precision highp int;` (the functions work on the \
             bits of highp floats); declare your own default precision after it \
             if you want another. The structs have the crate's GpuSpotLight, \
             GpuCylinderLight and GpuPointLight layout in std140 blocks, e.g. \
             `layout(std140) uniform Lights { SpotLight spot; };` filled with \
             `light.gpu_params().to_bytes()`, then `spot_intensity(spot, p)`. The \
             WGSL uses no frexp or ldexp (which ES 3.00 lacks): bit casts instead.",
            "How: naga's GLSL backend translates one entry point and the module \
             has none, so the generator appends a fragment entry point (ES 3.00 \
             has no compute shaders) without inputs, outputs or bindings that \
             calls the three functions, translates, and cuts naga's `#version` \
             line and that entry point's `main` from the output.",
        ),
        Target::Hlsl => (
            "HLSL (shader model 5.0 or later)",
            "Use: #include this file, or prepend it, in a shader of any stage. It \
             declares no resources or entry points. The structs have the crate's \
             GpuSpotLight, GpuCylinderLight and GpuPointLight layout in constant \
             buffers and structured buffers, e.g. `cbuffer Lights : register(b0) \
             { SpotLight spot; };` filled with `light.gpu_params().to_bytes()`, \
             then `spot_intensity(spot, p)`. `naga_f2i32` is naga's helper for a \
             float to int conversion that is defined out of range.",
            "How: naga's HLSL backend writes every function of a module with no \
             entry point; this is its output for the module as it is.",
        ),
        Target::Msl => (
            "Metal Shading Language (1.0 or later)",
            "Use: #include this file, or prepend it, in a Metal shader. It \
             declares no entry points; it includes <metal_stdlib> itself. The \
             structs hold their vec3 members as packed_float3, so that they have \
             the crate's GpuSpotLight, GpuCylinderLight and GpuPointLight layout \
             in buffers, e.g. `constant SpotLight& spot [[buffer(0)]]` filled with \
             `light.gpu_params().to_bytes()`, then `spot_intensity(spot, p)`. \
             `naga_f2i32` is naga's helper for a float to int conversion that is \
             defined out of range.",
            "How: naga's MSL backend writes every function of a module with no \
             entry point; this is its output for the module as it is.",
        ),
    };
    let mut out = String::new();
    comment(
        &mut out,
        &format!(
            "{}: the spotlight crate's WGSL module (spotlight::shader::WGSL: \
             src/shaders/spotlight.wgsl, then src/shaders/polynomials.wgsl) in \
             {language}, translated by naga {naga_version}.",
            target.file()
        ),
    );
    out.push_str("//\n");
    comment(
        &mut out,
        &format!(
            "GENERATED: do not edit. Regenerate with {SCRIPT} (which runs `cargo \
             run -p spotlight-gpu-tests --example shader_translations`); \
             gpu-tests/tests/shaders.rs fails while this file differs from what \
             the current WGSL and naga give."
        ),
    );
    out.push_str("//\n");
    comment(&mut out, usage);
    out.push_str("//\n");
    comment(&mut out, how);
    out.push_str("//\n");
    let mut text = String::from(
        "Names: the structs SpotLight, CylinderLight and PointLight and the \
         functions spot_intensity, cylinder_intensity and point_intensity keep \
         their WGSL names.",
    );
    if names.renamed.is_empty() {
        text.push_str(" So does every other name.");
    } else {
        text.push_str(
            " naga appends `_` to names that end in a digit or that the \
             language reserves:",
        );
        let renamed: Vec<String> = names
            .renamed
            .iter()
            .map(|(from, to)| format!("{from} is {to}"))
            .collect();
        write!(text, " {}.", renamed.join(", ")).unwrap();
        text.push_str(
            " (Member names do not change the layout.) Function parameters and \
             locals may be renamed too.",
        );
    }
    if !names.missing.is_empty() {
        write!(
            text,
            " Not in this translation: {}.",
            names.missing.join(", ")
        )
        .unwrap();
    }
    comment(&mut out, &text);
    out
}
