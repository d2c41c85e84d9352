//! What one evaluation of the WGSL lights costs, in SPIR-V instructions
//! after `spirv-opt -O`, for each light shape and accuracy tier, against
//! the naive cosine-space formula and against the crate's own module on
//! the builtin `pow`.
//!
//! ```text
//! cargo run -p spotlight-gpu-tests --example shader_cost [-- [--keep DIR] [--no-loop-bounding] [--wgsl FILE]]
//! scripts/shader-cost.sh            (installs spirv-tools if needed)
//! ```
//!
//! Prints a Markdown table and the issue's targets to stdout. `--keep DIR`
//! also writes each configuration's WGSL, and its SPIR-V before and after
//! optimisation with `spirv-dis` listings, into `DIR`.
//! `--no-loop-bounding` turns off naga's loop-bounding counter (which wgpu
//! turns on), to see what it costs the integer tightness's multiply loop.
//! `--wgsl FILE` measures another version of the crate's module (a
//! candidate rewrite of `spotlight.wgsl` followed by the polynomials)
//! in place of `spotlight::shader::WGSL`; the builtin-pow and main-path
//! variants are then made from it.
//!
//! # Method
//!
//! For each configuration:
//!
//! 1. The light is built with the crate's API and its `gpu_params()`
//!    bytes are decoded, word by word at the member offsets naga computes
//!    for the WGSL struct, into a WGSL constructor: `const COST_LIGHT:
//!    SpotLight = SpotLight(vec3<f32>(…), …);`. The decoded constant is
//!    read back from naga's module and checked against the bytes, bit for
//!    bit (`light_constant` of `gpu-tests/tests/common/shader_variants.rs`).
//! 2. The module under test (`spotlight::shader::WGSL`, or a variant of
//!    `gpu-tests/tests/common/shader_variants.rs`) gets one compute entry
//!    point, `cost_out[0] = spot_intensity(COST_LIGHT, cost_points[0].xyz)`,
//!    with the point read from a storage buffer (so nothing about the point is
//!    known) and the result written to another. naga validates it and
//!    writes SPIR-V 1.0 (`naga::back::spv`, default options: loops get
//!    naga's bounding counter, as under wgpu), and `spirv-opt -O` inlines
//!    every call, propagates the constant light into the code and removes
//!    the branches that the light's shape (band, power, fade, tier) rules
//!    out.
//! 3. The optimised binary is parsed here: in the entry point's function,
//!    every instruction from its `OpFunction` to its `OpFunctionEnd`
//!    counts once (a static count: both sides of every branch, a loop's
//!    body once), except `OpFunction`, `OpFunctionParameter`, `OpFunctionEnd`,
//!    `OpLabel` and the debug `OpLine`/`OpNoLine`. Branches, merges,
//!    `OpPhi`, loads, stores, composite extracts and `OpReturn` all count.
//!    No `OpFunctionCall` may remain (checked). The same count for an entry
//!    point that only copies `cost_points[0].x` to `cost_out[0]` (the
//!    "harness") is subtracted: the numbers are per evaluation.
//! 4. Hard builtins are the `OpExtInst`s of `GLSL.std.450` named in
//!    [`HARD_BUILTINS`] (exp/log/pow, square roots, the trigonometric
//!    family, and `Length`, `Distance`, `Normalize`, which hold a square
//!    root); divisions are `OpFDiv`.
//!
//! "Whole function" counts the module as it is. The rare, point-dependent
//! branches of `spotlight_offset` (coordinates from 2^100 on, squared
//! offsets outside [2^-100, 2^100]) cannot be removed by the optimiser, and
//! the program checks that they were not, by looking for the 2^±100
//! constants among the function's operands. "Main path" counts the module
//! with both conditions replaced by `false` (`main_path_variant`), which is
//! the code every ordinary point runs. The naive formula has no such
//! branches: its two counts are the same.
//!
//! Instruction counts are a proxy for cost, not a timing: a builtin `pow`
//! is one instruction here and several on the hardware, and a GPU
//! compiler's backend may fold further.

#[path = "../tests/common/shader_variants.rs"]
mod shader_variants;

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::Command;

use shader_variants::{
    builtin_pow_variant_of, light_constant, main_path_variant, parse, NaiveSpot, NAIVE_WGSL,
};
use spotlight::glam::Vec3;
use spotlight::{Accuracy, CylinderLight, PointLight, SpotLight};

/// The spotlights' location and target: a generic axis (no zero
/// component, so no product with the axis folds away).
const LOCATION: [f32; 3] = [1.0, 5.0, 2.0];
const POINT_AT: [f32; 3] = [0.0, 0.0, 0.0];
/// The smooth band of the main configurations, in degrees: falloff 45° has
/// the profile dark beyond u = 1 − cos 45° < 1/2 (the direct log2, power
/// path 3, for a real tightness), falloff 75° does not (the general log2,
/// path 2).
const RADIUS: f64 = 30.0;
const FALLOFFS: [f64; 2] = [45.0, 75.0];
const TIGHTNESSES: [f64; 4] = [0.0, 1.0, 7.3, 100.5];
/// The tightness of the ratio targets, and the classic fade's parameters.
const TARGET_TIGHTNESS: f64 = 7.3;
const FADE: [f64; 2] = [5.0, 2.0];
/// The cylinder's radius and falloff (POV-Ray's defaults), in scene units.
const CYLINDER: [f32; 2] = [0.75, 1.0];

/// The `GLSL.std.450` instructions counted as hard builtins, by number.
const HARD_BUILTINS: [(u32, &str); 23] = [
    (13, "Sin"),
    (14, "Cos"),
    (15, "Tan"),
    (16, "Asin"),
    (17, "Acos"),
    (18, "Atan"),
    (19, "Sinh"),
    (20, "Cosh"),
    (21, "Tanh"),
    (22, "Asinh"),
    (23, "Acosh"),
    (24, "Atanh"),
    (25, "Atan2"),
    (26, "Pow"),
    (27, "Exp"),
    (28, "Log"),
    (29, "Exp2"),
    (30, "Log2"),
    (31, "Sqrt"),
    (32, "InverseSqrt"),
    (66, "Length"),
    (67, "Distance"),
    (69, "Normalize"),
];

/// The bits of 2^100 and 2^-100, the thresholds of `spotlight_offset`'s
/// rare branch (`SPOTLIGHT_BIG`, `SPOTLIGHT_MAX_DIST_SQ`,
/// `SPOTLIGHT_MIN_DIST_SQ`).
const RARE_BRANCH_CONSTANTS: [u32; 2] = [0x7180_0000, 0x0d80_0000];

/// Which WGSL the configuration evaluates.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Module {
    /// `spotlight::shader::WGSL` (or the `--wgsl` file).
    Crate,
    /// `builtin_pow_variant()` (of the `--wgsl` file, if given).
    BuiltinPow,
    /// `gpu-tests/tests/shaders/naive.wgsl`.
    Naive,
}

impl Module {
    /// The whole module and its main-path variant.
    fn sources(self, crate_wgsl: &str) -> (String, String) {
        match self {
            Module::Crate => {
                let whole = crate_wgsl.to_string();
                let main = main_path_variant(&whole);
                (whole, main)
            }
            Module::BuiltinPow => {
                let whole = builtin_pow_variant_of(crate_wgsl);
                let main = main_path_variant(&whole);
                (whole, main)
            }
            Module::Naive => (NAIVE_WGSL.to_string(), NAIVE_WGSL.to_string()),
        }
    }
}

/// One row of the table.
struct Config {
    label: String,
    module: Module,
    /// The WGSL struct of the light and the function that evaluates it.
    ty: &'static str,
    function: &'static str,
    bytes: Vec<u8>,
    /// The naive row with the same tightness, band and fade, for the ratio
    /// (the naive rows carry their own key here).
    naive_key: Option<String>,
    /// The issue's target for this row: at most this ratio to the naive
    /// formula, and its name.
    target: Option<(f64, &'static str)>,
}

fn naive_key(tightness: f64, falloff: f64, fade: &str) -> String {
    format!("t{tightness} f{falloff} {fade}")
}

fn spot(tightness: f64, falloff: f64, accuracy: Accuracy, fade: Option<[f64; 2]>) -> Vec<u8> {
    let mut builder = SpotLight::builder(Vec3::from_array(LOCATION), Vec3::from_array(POINT_AT))
        .radius(RADIUS as f32)
        .falloff(falloff as f32)
        .tightness(tightness as f32)
        .accuracy(accuracy);
    if let Some([d, n]) = fade {
        builder = builder.fade(d as f32, n as f32);
    }
    builder
        .build()
        .expect("a valid spotlight")
        .gpu_params()
        .to_bytes()
        .to_vec()
}

fn tier_name(accuracy: Accuracy) -> &'static str {
    match accuracy {
        Accuracy::Precise => "precise",
        Accuracy::Fast => "fast",
    }
}

/// Every configuration of the table, in its order.
fn configs() -> Vec<Config> {
    let mut rows = Vec::new();
    let spot_row = |label: String, module, bytes, key, target| Config {
        label,
        module,
        ty: "SpotLight",
        function: "spot_intensity",
        bytes,
        naive_key: Some(key),
        target,
    };
    for falloff in FALLOFFS {
        for tightness in TIGHTNESSES {
            for accuracy in [Accuracy::Precise, Accuracy::Fast] {
                let target = if tightness == 0.0 {
                    Some((1.0, "at tightness 0, no more than the naive formula"))
                } else if tightness != TARGET_TIGHTNESS {
                    None
                } else if accuracy == Accuracy::Precise {
                    Some((
                        2.5,
                        "precise tier at most 2.5× the naive formula at tightness 7.3",
                    ))
                } else {
                    Some((
                        1.8,
                        "fast tier at most 1.8× the naive formula at tightness 7.3",
                    ))
                };
                rows.push(spot_row(
                    format!(
                        "spot {RADIUS}°/{falloff}° t={tightness}, {}",
                        tier_name(accuracy)
                    ),
                    Module::Crate,
                    spot(tightness, falloff, accuracy, None),
                    naive_key(tightness, falloff, "none"),
                    target,
                ));
            }
        }
    }
    for accuracy in [Accuracy::Precise, Accuracy::Fast] {
        rows.push(spot_row(
            format!(
                "spot {RADIUS}°/45° t={TARGET_TIGHTNESS}, classic fade {}/{}, {}",
                FADE[0],
                FADE[1],
                tier_name(accuracy)
            ),
            Module::Crate,
            spot(TARGET_TIGHTNESS, 45.0, accuracy, Some(FADE)),
            naive_key(TARGET_TIGHTNESS, 45.0, "classic"),
            None,
        ));
    }
    for accuracy in [Accuracy::Precise, Accuracy::Fast] {
        for fade in [None, Some(FADE)] {
            let mut builder =
                CylinderLight::builder(Vec3::from_array(LOCATION), Vec3::from_array(POINT_AT))
                    .radius(CYLINDER[0])
                    .falloff(CYLINDER[1])
                    .tightness(TARGET_TIGHTNESS as f32)
                    .accuracy(accuracy);
            if let Some([d, n]) = fade {
                builder = builder.fade(d as f32, n as f32);
            }
            rows.push(Config {
                label: format!(
                    "cylinder {}/{} t={TARGET_TIGHTNESS}, {}, {}",
                    CYLINDER[0],
                    CYLINDER[1],
                    if fade.is_some() {
                        "classic fade 5/2"
                    } else {
                        "no fade"
                    },
                    tier_name(accuracy)
                ),
                module: Module::Crate,
                ty: "CylinderLight",
                function: "cylinder_intensity",
                bytes: builder.build().unwrap().gpu_params().to_bytes().to_vec(),
                naive_key: None,
                target: None,
            });
        }
    }
    for accuracy in [Accuracy::Precise, Accuracy::Fast] {
        for (fade, name) in [
            (None, "no fade"),
            (Some(FADE), "classic fade 5/2"),
            (Some([0.0, FADE[1]]), "inverse-power fade 0/2"),
        ] {
            let mut builder = PointLight::builder(Vec3::from_array(LOCATION)).accuracy(accuracy);
            if let Some([d, n]) = fade {
                builder = builder.fade(d as f32, n as f32);
            }
            rows.push(Config {
                label: format!("point, {name}, {}", tier_name(accuracy)),
                module: Module::Crate,
                ty: "PointLight",
                function: "point_intensity",
                bytes: builder.build().unwrap().gpu_params().to_bytes().to_vec(),
                naive_key: None,
                target: None,
            });
        }
    }
    for falloff in FALLOFFS {
        for tightness in TIGHTNESSES {
            rows.push(spot_row(
                format!("builtin-pow variant: spot {RADIUS}°/{falloff}° t={tightness}"),
                Module::BuiltinPow,
                spot(tightness, falloff, Accuracy::Precise, None),
                naive_key(tightness, falloff, "none"),
                None,
            ));
        }
    }
    rows.push(spot_row(
        format!("builtin-pow variant: spot {RADIUS}°/45° t={TARGET_TIGHTNESS}, classic fade 5/2"),
        Module::BuiltinPow,
        spot(TARGET_TIGHTNESS, 45.0, Accuracy::Precise, Some(FADE)),
        naive_key(TARGET_TIGHTNESS, 45.0, "classic"),
        None,
    ));
    let naive = |tightness: f64, falloff: f64, fade: Option<[f64; 2]>| {
        NaiveSpot::from_povray(
            LOCATION,
            POINT_AT,
            [RADIUS, falloff, tightness],
            fade.unwrap_or([0.0, 0.0]),
        )
        .to_bytes()
        .to_vec()
    };
    let naive_row = |label: String, bytes, key| Config {
        label,
        module: Module::Naive,
        ty: "NaiveSpot",
        function: "naive_spot_intensity",
        bytes,
        naive_key: Some(key),
        target: None,
    };
    for falloff in FALLOFFS {
        for tightness in TIGHTNESSES {
            rows.push(naive_row(
                format!("naive: spot {RADIUS}°/{falloff}° t={tightness}"),
                naive(tightness, falloff, None),
                naive_key(tightness, falloff, "none"),
            ));
        }
    }
    rows.push(naive_row(
        format!("naive: spot {RADIUS}°/45° t={TARGET_TIGHTNESS}, classic fade 5/2"),
        naive(TARGET_TIGHTNESS, 45.0, Some(FADE)),
        naive_key(TARGET_TIGHTNESS, 45.0, "classic"),
    ));
    rows
}

// --- SPIR-V ------------------------------------------------------------------------

/// The storage buffers and the entry point around `body` (WGSL statements).
fn entry_point(body: &str) -> String {
    format!(
        "@group(0) @binding(0) var<storage, read> cost_points: array<vec4<f32>>;
@group(0) @binding(1) var<storage, read_write> cost_out: array<f32>;
@compute @workgroup_size(1)
fn main() {{
    {body}
}}"
    )
}

/// Where and how the SPIR-V is made.
struct Settings {
    /// The directory for the SPIR-V files.
    dir: PathBuf,
    /// Keep the files, with the WGSL and the listings.
    keep: bool,
    /// naga's `force_loop_bounding` (on by default, and under wgpu).
    loop_bounding: bool,
    /// The crate's module: `spotlight::shader::WGSL`, or a candidate.
    crate_wgsl: String,
}

/// naga's SPIR-V for the module's `main`, optimised by `spirv-opt -O`;
/// with `keep`, the binaries and their listings are written there too.
fn optimised_spirv(source: &str, settings: &Settings, slug: &str) -> Vec<u32> {
    let (dir, keep) = (&settings.dir, settings.keep);
    let (module, info) = parse(source);
    let mut options = naga::back::spv::Options {
        force_loop_bounding: settings.loop_bounding,
        ..Default::default()
    };
    // The same SPIR-V in debug and release builds of this program.
    options.flags.remove(naga::back::spv::WriterFlags::DEBUG);
    let pipeline = naga::back::spv::PipelineOptions {
        shader_stage: naga::ShaderStage::Compute,
        entry_point: "main".into(),
    };
    let words = naga::back::spv::write_vec(&module, &info, &options, Some(&pipeline))
        .expect("naga writes SPIR-V");
    let raw = dir.join(format!("{slug}.spv"));
    let opt = dir.join(format!("{slug}.opt.spv"));
    std::fs::write(
        &raw,
        words
            .iter()
            .flat_map(|w| w.to_le_bytes())
            .collect::<Vec<u8>>(),
    )
    .unwrap();
    run(Command::new("spirv-opt")
        .arg("-O")
        .arg(&raw)
        .arg("-o")
        .arg(&opt));
    if keep {
        std::fs::write(dir.join(format!("{slug}.wgsl")), source).unwrap();
        for file in [&raw, &opt] {
            let listing = file.with_extension("spvasm");
            run(Command::new("spirv-dis").arg(file).arg("-o").arg(listing));
        }
    }
    let bytes = std::fs::read(&opt).unwrap();
    if !keep {
        let _ = std::fs::remove_file(&raw);
        let _ = std::fs::remove_file(&opt);
    }
    bytes
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

fn run(command: &mut Command) {
    let status = command.status().unwrap_or_else(|e| {
        panic!("cannot run {command:?} ({e}); scripts/shader-cost.sh installs spirv-tools")
    });
    assert!(status.success(), "{command:?} failed");
}

/// One SPIR-V instruction: its opcode and the words after the first.
struct Instruction<'a> {
    opcode: u32,
    operands: &'a [u32],
}

const OP_EXT_INST_IMPORT: u32 = 11;
const OP_EXT_INST: u32 = 12;
const OP_ENTRY_POINT: u32 = 15;
const OP_TYPE_FLOAT: u32 = 22;
const OP_CONSTANT: u32 = 43;
const OP_FUNCTION: u32 = 54;
const OP_FUNCTION_PARAMETER: u32 = 55;
const OP_FUNCTION_END: u32 = 56;
const OP_FUNCTION_CALL: u32 = 57;
const OP_LINE: u32 = 8;
const OP_NO_LINE: u32 = 317;
const OP_LABEL: u32 = 248;
const OP_FDIV: u32 = 136;
const OP_VECTOR_SHUFFLE: u32 = 79;
const OP_COMPOSITE_EXTRACT: u32 = 81;
const OP_COMPOSITE_INSERT: u32 = 82;
const OP_LOAD: u32 = 61;
const OP_LOOP_MERGE: u32 = 246;
const OP_SELECTION_MERGE: u32 = 247;

/// The instructions of a SPIR-V binary after its 5-word header: each
/// starts with a word holding its word count (high half) and opcode (low).
fn instructions(words: &[u32]) -> Vec<Instruction<'_>> {
    assert_eq!(words.first(), Some(&0x0723_0203), "SPIR-V magic number");
    let mut out = Vec::new();
    let mut at = 5;
    while at < words.len() {
        let count = (words[at] >> 16) as usize;
        assert!(
            count >= 1 && at + count <= words.len(),
            "malformed SPIR-V at word {at}"
        );
        out.push(Instruction {
            opcode: words[at] & 0xffff,
            operands: &words[at + 1..at + count],
        });
        at += count;
    }
    out
}

/// A SPIR-V literal string (UTF-8, NUL-terminated, packed little-end first).
fn literal_string(words: &[u32]) -> String {
    let bytes: Vec<u8> = words
        .iter()
        .flat_map(|w| w.to_le_bytes())
        .take_while(|&b| b != 0)
        .collect();
    String::from_utf8(bytes).unwrap()
}

/// The operands of an instruction that are ids (not literals), for the
/// opcodes whose trailing literals could be mistaken for ids.
fn id_operands<'a>(i: &Instruction<'a>) -> &'a [u32] {
    let o = i.operands;
    match i.opcode {
        OP_COMPOSITE_EXTRACT => &o[2..3],
        OP_COMPOSITE_INSERT | OP_VECTOR_SHUFFLE => &o[2..4],
        OP_EXT_INST => &o[4..],
        OP_LOAD => &o[2..3],
        OP_SELECTION_MERGE => &o[..1],
        OP_LOOP_MERGE => &o[..2],
        _ => o,
    }
}

/// What one optimised entry point holds.
#[derive(Clone, Debug, Default)]
struct Counts {
    instructions: usize,
    hard: BTreeMap<&'static str, usize>,
    divisions: usize,
    /// Whether the function uses the 2^±100 thresholds of the rare branches.
    rare_branches: bool,
}

impl Counts {
    fn hard_total(&self) -> usize {
        self.hard.values().sum()
    }

    fn minus(&self, harness: &Counts) -> Counts {
        assert!(harness.hard.is_empty() && harness.divisions == 0);
        Counts {
            // At least 0: an evaluation that never reads the point (a
            // constant result) saves the harness's own load.
            instructions: self.instructions.saturating_sub(harness.instructions),
            ..self.clone()
        }
    }
}

fn count(words: &[u32]) -> Counts {
    let all = instructions(words);
    let glsl = all
        .iter()
        .find(|i| {
            i.opcode == OP_EXT_INST_IMPORT && literal_string(&i.operands[1..]) == "GLSL.std.450"
        })
        .map(|i| i.operands[0]);
    let entry = all
        .iter()
        .find(|i| i.opcode == OP_ENTRY_POINT && literal_string(&i.operands[2..]) == "main")
        .expect("an entry point named main")
        .operands[1];
    let floats: Vec<u32> = all
        .iter()
        .filter(|i| i.opcode == OP_TYPE_FLOAT && i.operands[1] == 32)
        .map(|i| i.operands[0])
        .collect();
    let rare: Vec<u32> = all
        .iter()
        .filter(|i| {
            i.opcode == OP_CONSTANT
                && floats.contains(&i.operands[0])
                && RARE_BRANCH_CONSTANTS.contains(&i.operands[2])
        })
        .map(|i| i.operands[1])
        .collect();
    let start = all
        .iter()
        .position(|i| i.opcode == OP_FUNCTION && i.operands[1] == entry)
        .expect("the entry point's function");
    let end = start
        + all[start..]
            .iter()
            .position(|i| i.opcode == OP_FUNCTION_END)
            .unwrap();
    let mut counts = Counts::default();
    for i in &all[start..end] {
        match i.opcode {
            OP_FUNCTION | OP_FUNCTION_PARAMETER | OP_LABEL | OP_LINE | OP_NO_LINE => continue,
            OP_FUNCTION_CALL => panic!("spirv-opt left a function call in the entry point"),
            OP_FDIV => counts.divisions += 1,
            OP_EXT_INST if Some(i.operands[2]) == glsl => {
                if let Some((_, name)) = HARD_BUILTINS.iter().find(|(n, _)| *n == i.operands[3]) {
                    *counts.hard.entry(name).or_default() += 1;
                }
            }
            _ => {}
        }
        counts.rare_branches |= id_operands(i).iter().any(|id| rare.contains(id));
        counts.instructions += 1;
    }
    counts
}

// --- the table -----------------------------------------------------------------------

struct Row {
    config: Config,
    main: Counts,
    whole: Counts,
}

fn hard_list(c: &Counts) -> String {
    if c.hard.is_empty() {
        return "0".into();
    }
    let names: Vec<String> = c
        .hard
        .iter()
        .map(|(name, n)| {
            if *n == 1 {
                name.to_string()
            } else {
                format!("{name} ×{n}")
            }
        })
        .collect();
    format!("{} ({})", c.hard_total(), names.join(", "))
}

/// main / whole, or one value when they agree.
fn both<T: PartialEq + std::fmt::Display>(main: T, whole: T) -> String {
    if main == whole {
        format!("{main}")
    } else {
        format!("{main} (whole: {whole})")
    }
}

fn main() {
    let mut keep: Option<PathBuf> = None;
    let mut loop_bounding = true;
    let mut crate_wgsl = spotlight::shader::WGSL.to_string();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--keep" => keep = Some(args.next().expect("--keep DIR").into()),
            "--no-loop-bounding" => loop_bounding = false,
            "--wgsl" => {
                let path = args.next().expect("--wgsl FILE");
                crate_wgsl = std::fs::read_to_string(&path)
                    .unwrap_or_else(|e| panic!("cannot read {path}: {e}"));
            }
            other => panic!(
                "unknown argument {other} (usage: shader_cost [--keep DIR] [--no-loop-bounding] [--wgsl FILE])"
            ),
        }
    }
    let settings = Settings {
        dir: keep.clone().unwrap_or_else(|| {
            std::env::temp_dir().join(format!("spotlight-shader-cost-{}", std::process::id()))
        }),
        keep: keep.is_some(),
        loop_bounding,
        crate_wgsl,
    };
    std::fs::create_dir_all(&settings.dir).unwrap();

    let harness_source = format!(
        "{}\n{}",
        settings.crate_wgsl,
        entry_point("cost_out[0] = cost_points[0].x;")
    );
    let harness = count(&optimised_spirv(&harness_source, &settings, "harness"));

    let mut rows = Vec::new();
    for (n, config) in configs().into_iter().enumerate() {
        let (whole_source, main_source) = config.module.sources(&settings.crate_wgsl);
        let constant = light_constant(&whole_source, "COST_LIGHT", config.ty, &config.bytes);
        let body = format!(
            "cost_out[0] = {}(COST_LIGHT, cost_points[0].xyz);",
            config.function
        );
        let measure = |source: &str, part: &str| {
            let source = format!("{source}\n{constant}\n{}", entry_point(&body));
            count(&optimised_spirv(
                &source,
                &settings,
                &format!("{n:02}-{part}"),
            ))
            .minus(&harness)
        };
        let whole = measure(&whole_source, "whole");
        let main = if config.module == Module::Naive {
            whole.clone()
        } else {
            measure(&main_source, "main")
        };
        assert!(
            !main.rare_branches,
            "{}: the main-path variant still has the rare branches",
            config.label
        );
        if config.module != Module::Naive {
            assert!(
                whole.rare_branches,
                "{}: spirv-opt removed the rare branches",
                config.label
            );
        }
        rows.push(Row {
            config,
            main,
            whole,
        });
    }
    if !settings.keep {
        let _ = std::fs::remove_dir(&settings.dir);
    }

    let naive: BTreeMap<String, (usize, usize)> = rows
        .iter()
        .filter(|r| r.config.module == Module::Naive)
        .map(|r| {
            (
                r.config.naive_key.clone().unwrap(),
                (r.main.instructions, r.whole.instructions),
            )
        })
        .collect();
    let ratio = |r: &Row| -> Option<(f64, f64)> {
        let &(main, whole) = naive.get(r.config.naive_key.as_ref()?)?;
        Some((
            r.main.instructions as f64 / main as f64,
            r.whole.instructions as f64 / whole as f64,
        ))
    };

    let mut out = String::new();
    writeln!(
        out,
        "SPIR-V instructions per evaluation after `spirv-opt -O` ({}), from naga 30's SPIR-V 1.0 ({}), the light a WGSL constant, the point from a storage buffer.",
        spirv_opt_version(),
        if settings.loop_bounding { "default options" } else { "default options but no loop bounding" }
    )
    .unwrap();
    writeln!(
        out,
        "Counted (statically: both sides of every branch, a loop's body once): every instruction of the entry point's function except OpFunction, OpFunctionParameter, OpFunctionEnd, OpLabel and OpLine, minus the {} of an entry point that only copies the point's x to the output.",
        harness.instructions
    )
    .unwrap();
    writeln!(
        out,
        "Main path: spotlight_offset's rescaling of points from 2^100 on and of squared offsets outside [2^-100, 2^100] forced off; whole function: the module as it is (spirv-opt keeps those branches: checked). Hard builtins are GLSL.std.450 Pow, Exp, Log, Exp2, Log2, Sqrt, InverseSqrt, Length, Distance, Normalize and the trigonometric family; divisions are OpFDiv. Ratios are to the naive cosine-space formula with the same tightness, band and fade.\n"
    )
    .unwrap();
    writeln!(out, "| configuration | main path | whole function | hard builtins | divisions | ratio to naive |").unwrap();
    writeln!(out, "|---|---:|---:|---|---:|---:|").unwrap();
    for r in &rows {
        let ratio = match (r.config.module, ratio(r)) {
            (Module::Naive, _) | (_, None) => "—".to_string(),
            (_, Some((main, whole))) => {
                if format!("{main:.2}") == format!("{whole:.2}") {
                    format!("{main:.2}×")
                } else {
                    format!("{main:.2}× (whole: {whole:.2}×)")
                }
            }
        };
        writeln!(
            out,
            "| {} | {} | {} | {} | {} | {} |",
            r.config.label,
            r.main.instructions,
            r.whole.instructions,
            both(hard_list(&r.main), hard_list(&r.whole)),
            both(r.main.divisions, r.whole.divisions),
            ratio
        )
        .unwrap();
    }
    writeln!(out, "\nTargets (main path; whole function in brackets):\n").unwrap();
    for r in &rows {
        let Some((limit, what)) = r.config.target else {
            continue;
        };
        let (main, whole) = ratio(r).expect("a target row has a naive row");
        let verdict = if main <= limit { "met" } else { "MISSED" };
        writeln!(
            out,
            "- {what}: {}: {main:.2}× ({whole:.2}×), {verdict}{}",
            r.config.label,
            if (main <= limit) != (whole <= limit) {
                " (not with the rare branches counted)"
            } else {
                ""
            }
        )
        .unwrap();
    }
    print!("{out}");
}

/// `spirv-opt --version`'s first line.
fn spirv_opt_version() -> String {
    let output = Command::new("spirv-opt")
        .arg("--version")
        .output()
        .expect("spirv-opt runs");
    // SPIRV-Tools has printed it on stdout or on stderr, by version.
    let text = [output.stdout, output.stderr].concat();
    String::from_utf8_lossy(&text)
        .lines()
        .next()
        .unwrap_or("spirv-opt")
        .trim()
        .to_string()
}
