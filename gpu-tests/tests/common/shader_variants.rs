//! Comparison shaders for the crate's WGSL module, test-only:
//!
//! - [`NAIVE_WGSL`] (`gpu-tests/tests/shaders/naive.wgsl`): POV-Ray's
//!   spotlight in cosine space with the builtin `pow`, as a renderer
//!   author would first write it, and [`NaiveSpot`], its parameters;
//! - [`builtin_pow_variant`]: the crate's own module with its power and
//!   fade functions rewritten onto the GPU builtins `pow`, `exp2` and
//!   `log2`, so the versine formulation can be weighed apart from the
//!   polynomials;
//! - [`main_path_variant`]: a module with the point-dependent rescaling of
//!   `spotlight_offset` switched off, for counting the common path alone.
//! - [`light_constant`]: a light's `gpu_params().to_bytes()` as a WGSL
//!   `const` of its struct (checked bit for bit against naga's reading of
//!   it), so a shader can be compiled with the light's shape known:
//!   `gpu-tests/examples/shader_cost.rs` counts the SPIR-V of such
//!   shaders, `gpu-tests/examples/gpu_branches.rs` times them against the
//!   light read from a storage buffer.
//!
//! Every rewrite is textual and checked: it panics, naming what it looked
//! for, unless the text it replaces occurs exactly once, so a change in
//! `src/shaders/spotlight.wgsl` breaks it loudly instead of leaving it to
//! measure or test something else.
//!
//! Used from a test target (or an example) as
//!
//! ```ignore
//! #[path = "common/shader_variants.rs"]
//! mod shader_variants;
//! ```
#![allow(dead_code)]

use std::collections::BTreeMap;

/// The naive cosine-space spotlight: `struct NaiveSpot` and
/// `fn naive_spot_intensity(light: NaiveSpot, point: vec3<f32>) -> f32`.
/// Self-contained (it does not need the crate's module).
pub const NAIVE_WGSL: &str = include_str!("../shaders/naive.wgsl");

/// The parameters of the naive shader's `NaiveSpot`, computed the way a
/// renderer would: the cosines once, in `f64`, rounded to `f32`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NaiveSpot {
    pub location: [f32; 3],
    pub cos_radius: f32,
    pub axis: [f32; 3],
    pub cos_falloff: f32,
    pub tightness: f32,
    pub fade_distance: f32,
    pub fade_power: f32,
    /// 0: none, 1: classic, 2: inverse power.
    pub fade_kind: u32,
}

/// Below this `|D0|` POV-Ray 3.7 does not apply the classic fade.
const POVRAY_MIN_FADE_DISTANCE: f64 = 1e-10;

impl NaiveSpot {
    /// A spotlight from POV-Ray's parameters (angles in degrees), with
    /// POV-Ray 3.8's fade rule: `n > 0` and `|D0| > 1e-10` is the classic
    /// fade, `n > 0` and `D0 == 0` the inverse power, anything else none.
    pub fn from_povray(
        location: [f32; 3],
        point_at: [f32; 3],
        [radius_deg, falloff_deg, tightness]: [f64; 3],
        [fade_distance, fade_power]: [f64; 2],
    ) -> Self {
        let d: [f64; 3] = std::array::from_fn(|i| f64::from(point_at[i]) - f64::from(location[i]));
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let fade_kind = if fade_power > 0.0 && fade_distance.abs() > POVRAY_MIN_FADE_DISTANCE {
            1
        } else if fade_power > 0.0 && fade_distance == 0.0 {
            2
        } else {
            0
        };
        NaiveSpot {
            location,
            cos_radius: radius_deg.to_radians().cos() as f32,
            axis: d.map(|c| (c / len) as f32),
            cos_falloff: falloff_deg.to_radians().cos() as f32,
            tightness: tightness as f32,
            fade_distance: fade_distance as f32,
            fade_power: fade_power as f32,
            fade_kind,
        }
    }

    /// The struct's 48 bytes in the WGSL member order, each 32-bit word in
    /// the machine's byte order (as the crate's `to_bytes` writes them).
    pub fn to_bytes(self) -> [u8; 48] {
        let [lx, ly, lz] = self.location;
        let [ax, ay, az] = self.axis;
        let words = [
            lx.to_bits(),
            ly.to_bits(),
            lz.to_bits(),
            self.cos_radius.to_bits(),
            ax.to_bits(),
            ay.to_bits(),
            az.to_bits(),
            self.cos_falloff.to_bits(),
            self.tightness.to_bits(),
            self.fade_distance.to_bits(),
            self.fade_power.to_bits(),
            self.fade_kind,
        ];
        let mut bytes = [0; 48];
        for (chunk, word) in bytes.chunks_exact_mut(4).zip(words) {
            chunk.copy_from_slice(&word.to_ne_bytes());
        }
        bytes
    }
}

/// `source` with the one occurrence of `from` replaced by `to`.
///
/// # Panics
/// Unless `from` occurs exactly once; the message names `what`.
pub fn replace_once(source: &str, from: &str, to: &str, what: &str) -> String {
    let count = source.matches(from).count();
    assert!(
        count == 1,
        "shader variant: {what}: expected `{from}` exactly once in the WGSL, found it {count} times"
    );
    source.replacen(from, to, 1)
}

/// `source` with the body of the function declared by `signature` (its
/// whole header up to the opening brace, e.g.
/// `fn f(x: f32) -> f32`) replaced by `body`.
///
/// # Panics
/// Unless the signature, and a declaration of a function of that name,
/// occur exactly once each; or if the body's braces do not balance.
pub fn replace_function_body(source: &str, signature: &str, body: &str) -> String {
    let name = signature
        .strip_prefix("fn ")
        .and_then(|rest| rest.split('(').next())
        .unwrap_or_else(|| panic!("shader variant: `{signature}` is not a WGSL function header"));
    let declarations = source.matches(&format!("fn {name}(")).count();
    assert!(
        declarations == 1,
        "shader variant: expected one function `{name}` in the WGSL, found {declarations}"
    );
    let header = format!("{signature} {{");
    let count = source.matches(&header).count();
    assert!(
        count == 1,
        "shader variant: expected the header `{header}` exactly once in the WGSL, found it {count} times \
         (has the function's signature changed?)"
    );
    let open = source.find(&header).unwrap() + header.len();
    let close = open
        + matching_brace(&source[open..])
            .unwrap_or_else(|| panic!("shader variant: the body of `{name}` has no closing brace"));
    format!(
        "{}\n{}\n{}",
        &source[..open],
        body.trim_end(),
        &source[close..]
    )
}

/// The byte offset in `text` of the `}` closing a block whose `{` came just
/// before `text`, skipping `//` and `/* */` comments.
fn matching_brace(text: &str) -> Option<usize> {
    let bytes = text.as_bytes();
    let mut depth = 1usize;
    let mut i = 0;
    while i < bytes.len() {
        match (bytes[i], bytes.get(i + 1)) {
            (b'/', Some(b'/')) => {
                i += text[i..].find('\n').unwrap_or(text.len() - i);
            }
            (b'/', Some(b'*')) => {
                i += text[i..].find("*/")? + 1;
            }
            (b'{', _) => depth += 1,
            (b'}', _) => {
                depth -= 1;
                if depth == 0 {
                    return Some(i);
                }
            }
            _ => {}
        }
        i += 1;
    }
    None
}

/// The crate's module ([`spotlight::shader::WGSL`]) with the GPU's builtin
/// `pow`, `exp2` and `log2` in place of its own polynomials. Three function
/// bodies are replaced, each with the clamps that keep the builtin's
/// argument in its defined range (WGSL leaves `pow(x, y)` undefined for
/// `x < 0`, and `x == 0` with `y <= 0`), so the result is never NaN:
///
/// - `spotlight_pow_one_minus(v, t, fast)`, `(1 − v)^t` for `v` in [0, 1]:
///   `pow(max(1 − v, 2^-64), t)` (the original's own floor on `1 − v`);
/// - `spotlight_pow_one_minus_near(v, t, fast)`, the same for `v` up to
///   1/2: `pow(1 − min(v, 1/2), t)` (the original's own cap on `v`);
/// - `spotlight_fade_power(f, y, extra)`, `(y · 2^extra)^power`:
///   `exp2(clamp(power · (log2 y + extra), −64, 64))`, in [2^-64, 2^64] as
///   the original (`y` is positive and normal there).
///
/// Everything else (the versine, the band, the integer multiply chain, the
/// fade's formula, the early-outs) is the crate's. The tier flag is then
/// ignored: both tiers are the same code.
///
/// # Panics
/// If one of the three functions is not found exactly once with the
/// signature above (see [`replace_function_body`]).
pub fn builtin_pow_variant() -> String {
    builtin_pow_variant_of(spotlight::shader::WGSL)
}

/// [`builtin_pow_variant`] of another version of the crate's module (a
/// candidate rewrite being measured).
///
/// # Panics
/// As [`builtin_pow_variant`].
pub fn builtin_pow_variant_of(source: &str) -> String {
    let source = replace_function_body(
        source,
        "fn spotlight_pow_one_minus(v: f32, t: f32, fast: bool) -> f32",
        "    // builtin-pow variant (gpu-tests/tests/common/shader_variants.rs).
    return pow(max(1.0 - v, SPOTLIGHT_FLUSH_VALUE), t);",
    );
    let source = replace_function_body(
        &source,
        "fn spotlight_pow_one_minus_near(v: f32, t: f32, fast: bool) -> f32",
        "    // builtin-pow variant (gpu-tests/tests/common/shader_variants.rs).
    return pow(1.0 - min(v, 0.5), t);",
    );
    replace_function_body(
        &source,
        "fn spotlight_fade_power(f: SpotlightFade, y: f32, extra: f32) -> f32",
        "    // builtin-pow variant (gpu-tests/tests/common/shader_variants.rs).
    return exp2(clamp(f.power * (log2(y) + extra), SPOTLIGHT_FLUSH, -SPOTLIGHT_FLUSH));",
    )
}

/// `source` (the crate's module or [`builtin_pow_variant`]) with the rare
/// branch of `spotlight_offset` forced off: the recomputation (and
/// rescaling) of offsets whose squared length leaves [2^-100, 2^100],
/// non-finite and overflowed ones included. The condition becomes `false`,
/// so the offset is always the plain `point − location` with shift 0. Only
/// for measuring the common path: the result is wrong for such points.
///
/// # Panics
/// If the condition is not found exactly once.
pub fn main_path_variant(source: &str) -> String {
    replace_once(
        source,
        "if (!(dist2 >= SPOTLIGHT_MIN_DIST_SQ && dist2 <= SPOTLIGHT_MAX_DIST_SQ)) {",
        "if (false) {",
        "the rescaling branch of spotlight_offset",
    )
}

// --- the light as a WGSL constant -----------------------------------------------

/// Parses and validates WGSL, panicking with naga's report.
pub fn parse(source: &str) -> (naga::Module, naga::valid::ModuleInfo) {
    let module = naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|e| panic!("WGSL does not parse:\n{}", e.emit_to_string(source)));
    let info = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .unwrap_or_else(|e| panic!("WGSL does not validate:\n{}", e.emit_to_string(source)));
    (module, info)
}

pub fn find_type(module: &naga::Module, name: &str) -> naga::Handle<naga::Type> {
    module
        .types
        .iter()
        .find(|(_, ty)| ty.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no WGSL type {name}"))
        .0
}

/// A WGSL constructor expression for the value of type `ty` whose 32-bit
/// words start at word `at` of `words`: f32 and u32 scalars, vec3<f32> and
/// structs of them (what the lights' structs hold).
pub fn wgsl_value(
    module: &naga::Module,
    ty: naga::Handle<naga::Type>,
    words: &[u32],
    at: usize,
) -> String {
    use naga::{Scalar, TypeInner, VectorSize};
    let scalar = |s: Scalar, word: u32| match s {
        Scalar::F32 => {
            let x = f32::from_bits(word);
            assert!(x.is_finite(), "a light parameter is not finite: {x}");
            // Rust prints the shortest decimal that reads back as the same
            // f32; the `f` suffix makes WGSL read it as f32 directly.
            format!("{x:?}f")
        }
        Scalar::U32 => format!("{word}u"),
        other => panic!("unexpected scalar {other:?} in a light struct"),
    };
    match &module.types[ty].inner {
        TypeInner::Scalar(s) => scalar(*s, words[at]),
        TypeInner::Vector {
            size: VectorSize::Tri,
            scalar: s,
        } => format!(
            "vec3<f32>({}, {}, {})",
            scalar(*s, words[at]),
            scalar(*s, words[at + 1]),
            scalar(*s, words[at + 2])
        ),
        TypeInner::Struct { members, span } => {
            assert!(
                at + *span as usize / 4 <= words.len(),
                "the bytes are shorter than the struct"
            );
            let fields: Vec<String> = members
                .iter()
                .map(|m| wgsl_value(module, m.ty, words, at + m.offset as usize / 4))
                .collect();
            format!(
                "{}({})",
                module.types[ty].name.as_deref().unwrap(),
                fields.join(", ")
            )
        }
        other => panic!("unexpected type {other:?} in a light struct"),
    }
}

/// The words at their offsets (in words) that the constant expression
/// `expr` of naga's module holds, from word `at` on: the read-back that
/// checks the constructor.
pub fn constant_words(
    module: &naga::Module,
    ty: naga::Handle<naga::Type>,
    expr: naga::Handle<naga::Expression>,
    at: usize,
    out: &mut BTreeMap<usize, u32>,
) {
    use naga::{Expression, Literal, TypeInner};
    match &module.global_expressions[expr] {
        Expression::Literal(Literal::F32(x)) => {
            out.insert(at, x.to_bits());
        }
        Expression::Literal(Literal::U32(x)) => {
            out.insert(at, *x);
        }
        Expression::Constant(c) => constant_words(module, ty, module.constants[*c].init, at, out),
        Expression::Compose { components, .. } => match &module.types[ty].inner {
            TypeInner::Struct { members, .. } => {
                for (m, &c) in members.iter().zip(components) {
                    constant_words(module, m.ty, c, at + m.offset as usize / 4, out);
                }
            }
            TypeInner::Vector { .. } => {
                for (i, &c) in components.iter().enumerate() {
                    constant_words(module, ty, c, at + i, out);
                }
            }
            other => panic!("unexpected composite {other:?}"),
        },
        other => panic!("unexpected constant expression {other:?}"),
    }
}

/// The WGSL declaration `const {name}: {ty} = {ty}(…);` of the light whose
/// bytes (e.g. `gpu_params().to_bytes()`) have the layout of the WGSL
/// struct `ty` in `module_source`: each 32-bit word, decoded at the member
/// offsets naga computes, becomes a literal (f32 in its shortest exact
/// decimal, u32 as is). The constant is then read back from naga's module
/// of `module_source` + the declaration and checked against the bytes,
/// word for word, bit for bit.
///
/// # Panics
/// If `module_source` (or it with the declaration) does not validate, if
/// `ty` is not a struct of f32, u32 and vec3<f32> members (nested structs
/// allowed) of exactly `bytes.len()` bytes, if an f32 word is not finite,
/// or if the read-back differs.
pub fn light_constant(module_source: &str, name: &str, ty: &str, bytes: &[u8]) -> String {
    let (module, _) = parse(module_source);
    let handle = find_type(&module, ty);
    let naga::TypeInner::Struct { span, .. } = module.types[handle].inner else {
        panic!("{ty} is not a struct");
    };
    assert_eq!(
        span as usize,
        bytes.len(),
        "{ty}: the bytes are the struct's size"
    );
    let words: Vec<u32> = bytes
        .chunks_exact(4)
        .map(|c| u32::from_ne_bytes(c.try_into().unwrap()))
        .collect();
    let declaration = format!(
        "const {name}: {ty} = {};",
        wgsl_value(&module, handle, &words, 0)
    );

    // Read the constant back from naga and compare every word.
    let (module, _) = parse(&format!("{module_source}\n{declaration}"));
    let (_, constant) = module
        .constants
        .iter()
        .find(|(_, c)| c.name.as_deref() == Some(name))
        .expect("the constant is declared");
    let mut read = BTreeMap::new();
    constant_words(&module, constant.ty, constant.init, 0, &mut read);
    let expected: BTreeMap<usize, u32> = words.iter().copied().enumerate().collect();
    assert_eq!(
        read, expected,
        "{ty}: the WGSL constant holds the bytes exactly"
    );
    declaration
}
